// Nonlinear elastic spring (LS-DYNA *MAT_SPRING_NONLINEAR_ELASTIC, type S04) for discrete
// elements: F = f(delta) g(d delta / dt), f the force-elongation curve LCD and g the optional
// curve LCR of a scale factor against the elongation rate (g = 1 without it), as the LS-DYNA
// Keyword Manual vol. II gives *MAT_S04 (MID LCD LCR), and a Talus field FFAIL, the force at
// failure (common/discrete_failure.hpp).
//
// The curve is read as PiecewiseLinear holds it: its first value below the first point, its last
// segment extended beyond the last. Time step: the stiffness is the curve's largest segment slope
// times |g|, the damping |f(delta) g'(rate)|, upper bounds of dF/d delta and dF/d rate.
#include "common/discrete_curves.hpp"
#include "common/discrete_failure.hpp"

#include <talus/sdk/material.hpp>

#include <cmath>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;

constexpr std::array<talus_card_field, 4> card_fields = {field(0, 10, "id"), field(0, 10, "LCD"),
                                                         field(0, 10, "LCR"), field(0, 10, "FFAIL")};

struct SpringNonlinearElastic {
  static constexpr const char* name = "spring_nonlinear_elastic";
  static constexpr const char* doc =
      "Nonlinear elastic spring (LS-DYNA *MAT_S04): force from the curve LCD of force against "
      "elongation, optionally scaled by the curve LCR of a factor against the elongation rate.";
  enum Parameter { force_curve = 0, rate_curve, failure_force, n_parameters };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      talus::sdk::required_parameter("LCD", "Load curve of force against elongation", "curve",
                                     {1.0, talus::sdk::no_upper_bound},
                                     TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      talus::sdk::parameter(
          "LCR", "Load curve of a scale factor on the force against the elongation rate; 0 none", "curve",
          0.0, {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      talus::discrete::failure_force_parameter()};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_SPRING_NONLINEAR_ELASTIC", card_fields), keyword("*MAT_S04", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_ELONGATION;

  static void update(talus::sdk::MaterialPoints& material_points) {
    const talus::sdk::ElongationPoints points(material_points);
    const auto force = talus::discrete::required_curve(points, points.prop(force_curve), "LCD");
    const double slope = talus::discrete::largest_slope(force);
    const bool scaled = points.prop(rate_curve) != 0.0;
    talus::sdk::PiecewiseLinear factor;
    if (scaled) factor = talus::discrete::required_curve(points, points.prop(rate_curve), "LCR");
    for (int i = 0; i < points.n(); ++i) {
      const double f = force.value(points.elongation(i));
      const double rate = points.elongation_rate(i);
      const double g = scaled ? factor.value(rate) : 1.0;
      points.set_force(i, f * g);
      talus::discrete::check_failure_force(material_points, points, i, f * g, points.prop(failure_force));
      points.stiffness(i) = slope * std::fabs(g);
      points.damping(i) = scaled ? std::fabs(f * factor.slope(rate)) : 0.0;
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.spring_nonlinear_elastic", "1.0.0", SpringNonlinearElastic)
