#include <talus/units.hpp>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <stdexcept>

namespace talus {
namespace {

const std::map<std::string, PhysicalUnit>& symbols() {
  // scale to SI, then powers of mass, length, time, angle.
  static const std::map<std::string, PhysicalUnit> table = {
      {"kg", {1.0, 1, 0, 0, 0}},     {"t", {1e3, 1, 0, 0, 0}},
      {"m", {1.0, 0, 1, 0, 0}},      {"cm", {1e-2, 0, 1, 0, 0}},
      {"mm", {1e-3, 0, 1, 0, 0}},    {"um", {1e-6, 0, 1, 0, 0}},
      {"km", {1e3, 0, 1, 0, 0}},     {"in", {0.0254, 0, 1, 0, 0}},
      {"ft", {0.3048, 0, 1, 0, 0}},  {"s", {1.0, 0, 0, 1, 0}},
      {"ms", {1e-3, 0, 0, 1, 0}},    {"us", {1e-6, 0, 0, 1, 0}},
      {"min", {60.0, 0, 0, 1, 0}},   {"h", {3600.0, 0, 0, 1, 0}},
      {"rad", {1.0, 0, 0, 0, 1}},    {"deg", {std::numbers::pi / 180.0, 0, 0, 0, 1}},
      {"N", {1.0, 1, 1, -2, 0}},     {"mN", {1e-3, 1, 1, -2, 0}},
      {"kN", {1e3, 1, 1, -2, 0}},    {"MN", {1e6, 1, 1, -2, 0}},
      {"Pa", {1.0, 1, -1, -2, 0}},   {"kPa", {1e3, 1, -1, -2, 0}},
      {"MPa", {1e6, 1, -1, -2, 0}},  {"GPa", {1e9, 1, -1, -2, 0}},
      {"J", {1.0, 1, 2, -2, 0}},     {"mJ", {1e-3, 1, 2, -2, 0}},
      {"kJ", {1e3, 1, 2, -2, 0}},    {"W", {1.0, 1, 2, -3, 0}},
      {"g", {9.80665, 0, 1, -2, 0}}, {"%", {0.01, 0, 0, 0, 0}},
      {"-", {1.0, 0, 0, 0, 0}},      {"1", {1.0, 0, 0, 0, 0}},
  };
  return table;
}

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// One factor "sym" or "sym^p" (p a signed integer).
std::optional<PhysicalUnit> parse_factor(const std::string& text) {
  std::string symbol = text;
  int power = 1;
  const size_t caret = text.find('^');
  if (caret != std::string::npos) {
    symbol = text.substr(0, caret);
    const std::string exponent = text.substr(caret + 1);
    char* end = nullptr;
    const long value = std::strtol(exponent.c_str(), &end, 10);
    if (exponent.empty() || *end != '\0') return std::nullopt;
    power = static_cast<int>(value);
  }
  const auto found = symbols().find(symbol);
  if (found == symbols().end()) return std::nullopt;
  PhysicalUnit unit = found->second;
  unit.scale = std::pow(unit.scale, power);
  unit.mass *= power, unit.length *= power, unit.time *= power, unit.angle *= power;
  return unit;
}

}  // namespace

bool PhysicalUnit::same_dimension(const PhysicalUnit& other) const {
  return mass == other.mass && length == other.length && time == other.time && angle == other.angle;
}

std::optional<PhysicalUnit> parse_unit(const std::string& raw) {
  const std::string text = trimmed(raw);
  PhysicalUnit total;
  if (text.empty()) return total;
  // Factors separated by '*', '.' (N.m) or '/'; everything after a '/' divides (as in m/s^2 or
  // kg/m/s^2: each '/' divides by the factor that follows it only).
  size_t start = 0;
  bool divide = false;
  while (start <= text.size()) {
    size_t stop = text.find_first_of("*./", start);
    if (stop == std::string::npos) stop = text.size();
    const std::string factor_text = trimmed(text.substr(start, stop - start));
    if (factor_text.empty()) return std::nullopt;
    const auto factor = parse_factor(factor_text);
    if (!factor) return std::nullopt;
    const double sign = divide ? -1.0 : 1.0;
    total.scale *= divide ? 1.0 / factor->scale : factor->scale;
    total.mass += sign * factor->mass, total.length += sign * factor->length;
    total.time += sign * factor->time, total.angle += sign * factor->angle;
    if (stop == text.size()) break;
    divide = text[stop] == '/';
    start = stop + 1;
  }
  return total;
}

double unit_conversion_factor(const std::string& from, const std::string& to) {
  const auto source = parse_unit(from);
  if (!source) throw std::invalid_argument("unknown unit '" + from + "'");
  const auto target = parse_unit(to);
  if (!target) throw std::invalid_argument("unknown unit '" + to + "'");
  if (!source->same_dimension(*target))
    throw std::invalid_argument("unit '" + from + "' cannot be converted to '" + to +
                                "' (another dimension)");
  return source->scale / target->scale;
}

}  // namespace talus
