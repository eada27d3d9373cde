// A load curve from a two-column CSV file (see curve_table.hpp).
#include <talus/curve_table.hpp>

#include <talus/error.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace talus {
namespace {

/// The number `text` holds, blanks around it allowed, or nothing.
std::optional<double> number_in(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

Curve read_curve_table(const std::filesystem::path& file, int64_t id) {
  std::ifstream stream(file);
  if (!stream) throw InputError({file.string(), 0, 0}, "cannot read the curve table");
  std::vector<double> x, y;
  bool first_row = true;
  int line_number = 0;
  for (std::string line; std::getline(stream, line);) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
      continue;
    std::vector<std::string> items;
    std::stringstream fields(line);
    for (std::string item; std::getline(fields, item, ',');) items.push_back(item);
    const auto a = items.size() == 2 ? number_in(items[0]) : std::nullopt;
    const auto b = items.size() == 2 ? number_in(items[1]) : std::nullopt;
    const bool was_first = first_row;
    first_row = false;
    if (!a || !b) {
      if (was_first) continue;  // a header line
      throw InputError({file.string(), line_number, 0}, "expected two numbers x,y, found '" + line + "'");
    }
    if (!x.empty() && !(*a > x.back()))
      throw InputError({file.string(), line_number, 0},
                       "the abscissae of curve " + std::to_string(id) + " must increase strictly");
    x.push_back(*a);
    y.push_back(*b);
  }
  if (x.empty()) throw InputError({file.string(), line_number, 0}, "the curve table has no points");
  return Curve(id, x, y);
}

}  // namespace talus
