// Failure by force of discrete-element springs: a Talus field FFAIL appended to the LS-DYNA
// spring cards (which have no failure field of their own; failure by elongation is the
// section's FD). The spring fails when its force reaches FFAIL (> 0, in tension) or falls to
// FFAIL (< 0, in compression); the discrete element is then deleted (erosion).
#pragma once

#include <talus/sdk/elongation.hpp>
#include <talus/sdk/schema.hpp>

#include <cstdio>

namespace talus::discrete {

constexpr talus_parameter failure_force_parameter() {
  return talus::sdk::parameter(
      "FFAIL",
      "Force at failure (a Talus field): > 0 in tension, < 0 in compression, 0 none; "
      "the element is then deleted",
      "force", 0.0, {talus::sdk::no_lower_bound, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE);
}

/// Flags point i failed when `force` has reached the limit, with the reason in the message.
inline void check_failure_force(const talus::sdk::MaterialPoints& material_points,
                                const talus::sdk::ElongationPoints& points, int i, double force,
                                double limit) {
  if (!((limit > 0.0 && force >= limit) || (limit < 0.0 && force <= limit))) return;
  points.failed(i) = 1;
  char reason[128];
  std::snprintf(reason, sizeof(reason), "force %g reached FFAIL = %g", force, limit);
  talus::sdk::write_message(material_points.raw().message, material_points.raw().message_capacity, reason);
}

}  // namespace talus::discrete
