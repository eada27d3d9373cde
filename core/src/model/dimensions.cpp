#include <talus/dimensions.hpp>

#include <array>
#include <string>
#include <utility>

namespace talus {
namespace {

struct NamedDimension {
  std::string_view name;
  Dimension dimension;
};

// Powers of (mass, length, time); force = mass length / time^2.
constexpr std::array<NamedDimension, 26> dimensions = {{
    {"-", {0, 0, 0}},
    {"dimensionless", {0, 0, 0}},
    {"curve", {0, 0, 0}},
    {"mass", {1, 0, 0}},
    {"length", {0, 1, 0}},
    {"time", {0, 0, 1}},
    {"1/time", {0, 0, -1}},
    {"area", {0, 2, 0}},
    {"volume", {0, 3, 0}},
    {"density", {1, -3, 0}},
    {"velocity", {0, 1, -1}},
    {"acceleration", {0, 1, -2}},
    {"force", {1, 1, -2}},
    {"stress", {1, -1, -2}},
    {"energy", {1, 2, -2}},
    {"stiffness", {1, 0, -2}},     // force per length
    {"viscosity", {1, -1, -1}},    // stress times time
    {"damping", {1, 0, -1}},       // force per velocity (discrete dampers)
    {"angle", {0, 0, 0}},          // radians
    {"moment", {1, 2, -2}},        // force times length
    {"moment/angle", {1, 2, -2}},  // rotational stiffness
    {"time/length", {0, -1, 1}},   // per velocity (the contact friction decay DC)
    {"mass/length", {1, -1, 0}},   // a beam's mass per length
    {"mass/area", {1, -2, 0}},     // a shell's non-structural mass per area
    {"mass*length^2", {1, 2, 0}},  // rotational inertia
    {"length^4", {0, 4, 0}},       // second moment of area
}};

}  // namespace

std::optional<Dimension> dimension_of(std::string_view name) {
  for (const auto& entry : dimensions)
    if (entry.name == name) return entry.dimension;
  return std::nullopt;
}

const char* known_dimension_names() {
  static const std::string names = [] {
    std::string list;
    for (const auto& entry : dimensions) list += (list.empty() ? "" : ", ") + std::string(entry.name);
    return list;
  }();
  return names.c_str();
}

}  // namespace talus
