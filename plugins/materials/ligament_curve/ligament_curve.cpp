// Nonlinear elastic ligament by force-elongation curve, with pre-strain and rupture, for discrete
// elements (a Talus card, *MAT_LIGAMENT_CURVE: MID LCD LREF PRESTR FAILE FAILS).
//
// The ligament's curve LCD gives the force against the elongation of the ligament from its
// slack (zero-force) length, toe region included, as human body models tabulate it (e.g. the
// VIVA+ knee ligaments, after van Dommelen et al. 2005). With l0 the element's initial length,
// L = LREF (or l0 when LREF = 0) the reference length of the strains and delta the element's
// elongation (OFFSET of *ELEMENT_DISCRETE included):
//   e = delta + PRESTR L           the ligament's elongation (pre-strain at t = 0: PRESTR),
//   F = max(f(e), 0)               a ligament carries no compression (slack below its toe),
// as VIVA+ shifts its curves by the pretension length PRESTR L (curve offset OFFA).
// Rupture: once e >= FAILE (an elongation, when > 0) or e / L >= FAILS (a strain, when > 0)
// the point fails for good: F = 0 from then on and the element is deleted (erosion).
// Time step: stiffness = the curve's largest segment slope, no damping.
#include "common/discrete_curves.hpp"

#include <talus/sdk/material.hpp>

#include <algorithm>
#include <cstdio>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;

constexpr std::array<talus_card_field, 6> card_fields = {field(0, 10, "id"),    field(0, 10, "LCD"),
                                                         field(0, 10, "LREF"),  field(0, 10, "PRESTR"),
                                                         field(0, 10, "FAILE"), field(0, 10, "FAILS")};

struct LigamentCurve {
  static constexpr const char* name = "ligament_curve";
  static constexpr const char* doc =
      "Nonlinear elastic ligament by force-elongation curve LCD (toe region from the curve), tension only, "
      "with pre-strain PRESTR and rupture at the elongation FAILE or the strain FAILS (discrete elements).";
  enum Parameter {
    force_curve = 0,
    reference_length,
    prestrain,
    failure_elongation,
    failure_strain,
    n_parameters
  };
  enum State { ligament_elongation = 0, ruptured, n_state };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      talus::sdk::required_parameter(
          "LCD",
          "Load curve of the ligament's force against its elongation from the slack "
          "length (toe region included)",
          "curve", {1.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      parameter("LREF", "Reference length of PRESTR and FAILS; 0: the element's initial length", "length",
                0.0, {0.0, no_upper_bound}),
      parameter("PRESTR", "Pre-strain at t = 0, relative to the reference length (e.g. 0.033 for 3.3 %)", "-",
                0.0, {-1.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("FAILE", "Elongation of the ligament at rupture; 0 none", "length", 0.0,
                {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("FAILS", "Strain of the ligament at rupture, relative to the reference length; 0 none", "-",
                0.0, {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE)};
  static constexpr std::array<talus_state_variable, n_state> state_variables = {
      talus::sdk::state_variable("ligament_elongation", "Elongation of the ligament from its slack length e",
                                 "length", 0.0, TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("ruptured", "1 once the ligament has ruptured (FAILE or FAILS)", "-", 0.0,
                                 TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      keyword("*MAT_LIGAMENT_CURVE", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_ELONGATION;

  static void update(talus::sdk::MaterialPoints& material_points) {
    const talus::sdk::ElongationPoints points(material_points);
    const auto force = talus::discrete::required_curve(points, points.prop(force_curve), "LCD");
    const double slope = talus::discrete::largest_slope(force);
    const double failure_elongation_value = points.prop(failure_elongation);
    const double failure_strain_value = points.prop(failure_strain);
    for (int i = 0; i < points.n(); ++i) {
      const double length =
          points.prop(reference_length) > 0.0 ? points.prop(reference_length) : points.reference_length(i);
      const double e = points.elongation(i) + points.prop(prestrain) * length;
      points.state_new(ligament_elongation, i) = e;
      const bool rupture = points.state_old(ruptured, i) != 0.0 ||
                           (failure_elongation_value > 0.0 && e >= failure_elongation_value) ||
                           (failure_strain_value > 0.0 && e >= failure_strain_value * length);
      points.state_new(ruptured, i) = rupture ? 1.0 : 0.0;
      points.set_force(i, rupture ? 0.0 : std::max(force.value(e), 0.0));
      points.stiffness(i) = slope;
      points.damping(i) = 0.0;
      if (rupture && points.state_old(ruptured, i) == 0.0) {
        points.failed(i) = 1;
        char reason[160];
        std::snprintf(reason, sizeof(reason), "ligament ruptured at elongation %g (strain %g)", e,
                      e / length);
        talus::sdk::write_message(material_points.raw().message, material_points.raw().message_capacity,
                                  reason);
      }
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.ligament_curve", "1.0.0", LigamentCurve)
