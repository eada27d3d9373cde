// The ligament spring of Blankevoort & Huiskes (1991), "Ligament-bone interaction in a
// three-dimensional model of the knee", J. Biomech. Eng. 113:263-269 (also Blankevoort, Kuiper,
// Huiskes & Grootenboer 1991, J. Biomech. 24:1019-1031), for discrete elements (a Talus card,
// *MAT_LIGAMENT_BLANKEVOORT: MID K EPSL EPSR LREF FAILS FFAIL).
//
// With the ligament's strain eps = (l - L0) / L0 from its zero-force (slack) length L0:
//   f = 0                          eps < 0          (slack: no compression)
//   f = k eps^2 / (4 eps_l)        0 <= eps <= 2 eps_l   (toe: quadratic)
//   f = k (eps - eps_l)            eps > 2 eps_l    (linear, stiffness k per unit strain)
// force and slope continuous at 2 eps_l. The reference strain eps_r is the strain at t = 0:
// L0 = L / (1 + eps_r), with L = LREF or the element's initial length l0, and the current
// length l = l0 + delta (delta the element's elongation, OFFSET included).
// Rupture: once eps >= FAILS (> 0) or f >= FFAIL (> 0) the point fails for good: f = 0 from then
// on and the discrete element is deleted (erosion).
// Time step: stiffness dF/d delta = k / L0 (the largest slope, of the linear region), no damping.
#include <talus/sdk/elongation.hpp>
#include <talus/sdk/material.hpp>

#include <cstdio>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;

constexpr std::array<talus_card_field, 7> card_fields = {
    field(0, 10, "id"),   field(0, 10, "K"),     field(0, 10, "EPSL"), field(0, 10, "EPSR"),
    field(0, 10, "LREF"), field(0, 10, "FAILS"), field(0, 10, "FFAIL")};

/// Blankevoort's force at strain eps for stiffness k and toe strain parameter eps_l.
double blankevoort_force(double eps, double k, double eps_l) {
  if (!(eps > 0.0)) return 0.0;
  if (eps <= 2.0 * eps_l) return 0.25 * k * eps * eps / eps_l;
  return k * (eps - eps_l);
}

struct LigamentBlankevoort {
  static constexpr const char* name = "ligament_blankevoort";
  static constexpr const char* doc =
      "Ligament spring of Blankevoort & Huiskes (1991): quadratic toe up to twice EPSL, then linear with "
      "stiffness K per unit strain; reference strain EPSR at t = 0; tension only; rupture at the strain "
      "FAILS or the force FFAIL (discrete elements).";
  enum Parameter {
    stiffness = 0,
    toe_strain,
    reference_strain,
    reference_length,
    failure_strain,
    failure_force,
    n_parameters
  };
  enum State { ligament_strain = 0, ruptured, n_state };
  static constexpr uint32_t fit = TALUS_PARAMETER_FITTABLE;
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      talus::sdk::required_parameter("K", "Stiffness of the linear region, force per unit strain", "force",
                                     {0.0, no_upper_bound}, fit),
      parameter("EPSL", "Strain parameter of the toe: the toe is quadratic up to 2 EPSL (Blankevoort: 0.03)",
                "-", 0.03, {0.0, no_upper_bound}, fit),
      parameter("EPSR", "Reference strain: the ligament's strain at t = 0, L0 = L / (1 + EPSR)", "-", 0.0,
                {-0.99, no_upper_bound}, fit),
      parameter("LREF", "Length at t = 0 of the ligament; 0: the element's initial length", "length", 0.0,
                {0.0, no_upper_bound}),
      parameter("FAILS", "Strain (from the slack length) at rupture; 0 none", "-", 0.0, {0.0, no_upper_bound},
                fit),
      parameter("FFAIL", "Force at rupture; 0 none", "force", 0.0, {0.0, no_upper_bound}, fit)};
  static constexpr std::array<talus_state_variable, n_state> state_variables = {
      talus::sdk::state_variable("ligament_strain", "Strain of the ligament from its slack length", "-", 0.0,
                                 TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("ruptured", "1 once the ligament has ruptured (FAILS or FFAIL)", "-", 0.0,
                                 TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      keyword("*MAT_LIGAMENT_BLANKEVOORT", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_ELONGATION;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    if (props[toe_strain] > 0.0) return TALUS_STATUS_OK;
    std::snprintf(message, capacity, "EPSL = %g must be greater than 0 (the toe ends at 2 EPSL)",
                  props[toe_strain]);
    return TALUS_STATUS_INVALID_INPUT;
  }

  static void update(talus::sdk::MaterialPoints& material_points) {
    const talus::sdk::ElongationPoints points(material_points);
    const double k = points.prop(stiffness), eps_l = points.prop(toe_strain);
    const double fails_at_strain = points.prop(failure_strain), fails_at_force = points.prop(failure_force);
    for (int i = 0; i < points.n(); ++i) {
      const double initial = points.reference_length(i);
      const double length = points.prop(reference_length) > 0.0 ? points.prop(reference_length) : initial;
      const double slack_length = length / (1.0 + points.prop(reference_strain));
      const double eps = (initial + points.elongation(i)) / slack_length - 1.0;
      const double force = blankevoort_force(eps, k, eps_l);
      const bool was_ruptured = points.state_old(ruptured, i) != 0.0;
      const bool rupture = was_ruptured || (fails_at_strain > 0.0 && eps >= fails_at_strain) ||
                           (fails_at_force > 0.0 && force >= fails_at_force);
      points.state_new(ligament_strain, i) = eps;
      points.state_new(ruptured, i) = rupture ? 1.0 : 0.0;
      points.set_force(i, rupture ? 0.0 : force);
      points.stiffness(i) = k / slack_length;
      points.damping(i) = 0.0;
      if (rupture && !was_ruptured) {
        points.failed(i) = 1;
        char reason[160];
        std::snprintf(reason, sizeof(reason), "ligament ruptured at strain %g (force %g)", eps, force);
        talus::sdk::write_message(material_points.raw().message, material_points.raw().message_capacity,
                                  reason);
      }
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.ligament_blankevoort", "1.0.0", LigamentBlankevoort)
