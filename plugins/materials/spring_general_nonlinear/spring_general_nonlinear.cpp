// Nonlinear spring with loading and unloading curves (LS-DYNA *MAT_SPRING_GENERAL_NONLINEAR,
// type S06: MID LCDL LCDU BETA TYI CYI) for discrete elements.
//
// Loading follows the curve L = LCDL of force against elongation. The spring remembers the
// largest elongation reached in tension, d_max >= 0, and in compression, d_min <= 0. Inside that
// range it is on its unloading path, the curve U = LCDU scaled to meet the loading curve at the
// turning point:
//   delta >= d_max or delta <= d_min:   F = L(delta)            (loading; the memory follows)
//   0 <= delta < d_max:                 F = U(delta) L(d_max) / U(d_max)
//   d_min < delta < 0:                  F = U(delta) L(d_min) / U(d_min)
// so unloading and reloading run along the same path (elastic hysteresis, no creep), which meets
// L at the turning point and passes through (0, 0). The keyword manual gives the curves' roles
// but no formula that could be checked here, so this scaling is Talus's form (see README).
// BETA, TYI and CYI (hardening and initial yield forces of the manual's yield option) are not
// supported and must be blank. Both curves must pass through (0, 0). A Talus field FFAIL after
// them is the force at failure (common/discrete_failure.hpp).
// Time step: stiffness = max(largest slope of L, largest slope of U times the scale).
#include "common/discrete_curves.hpp"
#include "common/discrete_failure.hpp"

#include <talus/sdk/material.hpp>

#include <algorithm>
#include <cmath>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;

constexpr std::array<talus_card_field, 7> card_fields = {
    field(0, 10, "id"),  field(0, 10, "LCDL"), field(0, 10, "LCDU"), field(0, 10, "BETA"),
    field(0, 10, "TYI"), field(0, 10, "CYI"),  field(0, 10, "FFAIL")};

struct SpringGeneralNonlinear {
  static constexpr const char* name = "spring_general_nonlinear";
  static constexpr const char* doc =
      "Nonlinear spring with loading curve LCDL and unloading curve LCDU (LS-DYNA *MAT_S06): unloading and "
      "reloading along LCDU scaled to meet LCDL at the largest elongation reached.";
  enum Parameter {
    loading_curve = 0,
    unloading_curve,
    beta,
    tension_yield,
    compression_yield,
    failure_force,
    n_parameters
  };
  enum State { largest_elongation = 0, smallest_elongation, n_state };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      talus::sdk::required_parameter("LCDL", "Load curve of force against elongation for loading", "curve",
                                     {1.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      talus::sdk::required_parameter("LCDU", "Load curve of force against elongation for unloading", "curve",
                                     {1.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      parameter("BETA", "Hardening parameter of the yield option; not supported, must be 0 (blank)", "-", 0.0,
                {0.0, 0.0}),
      parameter("TYI", "Initial yield force in tension; not supported, must be 0 (blank)", "force", 0.0,
                {0.0, 0.0}),
      parameter("CYI", "Initial yield force in compression; not supported, must be 0 (blank)", "force", 0.0,
                {0.0, 0.0}),
      talus::discrete::failure_force_parameter()};
  static constexpr std::array<talus_state_variable, n_state> state_variables = {
      talus::sdk::state_variable("largest_elongation", "Largest elongation reached in tension, d_max >= 0",
                                 "length", 0.0, TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("smallest_elongation",
                                 "Smallest elongation reached in compression, d_min <= 0", "length", 0.0,
                                 TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_SPRING_GENERAL_NONLINEAR", card_fields), keyword("*MAT_S06", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_ELONGATION;

  static void update(talus::sdk::MaterialPoints& material_points) {
    const talus::sdk::ElongationPoints points(material_points);
    const auto loading = talus::discrete::required_curve(points, points.prop(loading_curve), "LCDL");
    const auto unloading = talus::discrete::required_curve(points, points.prop(unloading_curve), "LCDU");
    double scale = 0.0;
    for (int64_t k = 0; k < loading.n; ++k) scale = std::max(scale, std::fabs(loading.y[k]));
    if (std::fabs(loading.value(0.0)) > 1e-12 * scale || std::fabs(unloading.value(0.0)) > 1e-12 * scale)
      points.fail(0, "LCDL and LCDU must give zero force at zero elongation");
    const double loading_slope = talus::discrete::largest_slope(loading);
    const double unloading_slope = talus::discrete::largest_slope(unloading);
    for (int i = 0; i < points.n(); ++i) {
      const double delta = points.elongation(i);
      double d_max = points.state_old(largest_elongation, i),
             d_min = points.state_old(smallest_elongation, i);
      double force = 0.0, ratio = 0.0;
      if (delta >= d_max || delta <= d_min) {
        force = loading.value(delta);
        d_max = std::max(d_max, delta);
        d_min = std::min(d_min, delta);
      } else {
        const double turning = delta >= 0.0 ? d_max : d_min;
        const double at_turning = unloading.value(turning);
        if (at_turning == 0.0) points.fail(i, "LCDU gives zero force where unloading starts");
        ratio = loading.value(turning) / at_turning;
        force = ratio * unloading.value(delta);
      }
      points.state_new(largest_elongation, i) = d_max;
      points.state_new(smallest_elongation, i) = d_min;
      points.set_force(i, force);
      talus::discrete::check_failure_force(material_points, points, i, force, points.prop(failure_force));
      // The next step may turn to the other path: bound both slopes.
      auto turning_ratio = [&](double turning) {
        const double at_turning = unloading.value(turning);
        return at_turning != 0.0 ? std::fabs(loading.value(turning) / at_turning) : 0.0;
      };
      const double largest_ratio = std::max({std::fabs(ratio), turning_ratio(d_max), turning_ratio(d_min)});
      points.stiffness(i) = std::max(loading_slope, unloading_slope * largest_ratio);
      points.damping(i) = 0.0;
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.spring_general_nonlinear", "1.0.0", SpringGeneralNonlinear)
