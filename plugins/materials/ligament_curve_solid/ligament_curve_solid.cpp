// The curve-based ligament law on solids (a Talus card, *MAT_LIGAMENT_CURVE_SOLID): the solid
// counterpart of ligament_curve (discrete elements), built so that a solid ligament can swap
// between it and ligament_weiss by changing only the material card.
//
// Same uncoupled form as Weiss, Maker & Govindjee (1996) (plugins/materials/common/
// fibre_reinforced.hpp): W = C1 (I1~ - 3) + F2(lambda~) + K/2 (ln J)^2, but the fibre term comes
// from the ligament's force-elongation curve f (LCD) for a ligament of cross-section area A and
// reference length L, as a bundle of fibres along a0:
//   e = (lambda~ - 1 + PRESTR) L         the fibre bundle's elongation (pre-strain PRESTR at F = I),
//   dF2/dlambda~ = max(f(e), 0) / A      the nominal (first Piola-Kirchhoff) fibre stress, zero
//                                        for e <= 0 (no fibre stiffness in compression),
//   g = lambda~ dF2/dlambda~             the fibre stress of the Cauchy stress
//   sigma = 2 C1 / J dev(b~) + g / J dev(a (x) a) + K ln(J) / J I.
// F2 = (1 / (A L)) * integral of f de is the curve's work per unit reference volume, so the law
// is hyperelastic. With A = L = 1 the curve is nominal stress against fibre strain.
// Rupture: once e / L >= FAILS (> 0) or f(e) >= FFAIL (> 0) the point fails for good and carries
// no stress, and the element holding it is eroded (as ligament_weiss does).
#include "common/discrete_curves.hpp"
#include "common/fibre_reinforced.hpp"

#include <talus/sdk/curve.hpp>
#include <talus/sdk/material.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;
using talus::sdk::required_parameter;

// *MAT_LIGAMENT_CURVE_SOLID: MID RO C1 K LCD AREA LREF PRESTR / A1 A2 A3 FAILS FFAIL.
constexpr std::array<talus_card_field, 13> card_fields = {
    field(0, 10, "id"),      field(0, 10, "density"), field(0, 10, "C1"),      field(0, 10, "bulk_modulus"),
    field(0, 10, "LCD"),     field(0, 10, "AREA"),    field(0, 10, "LREF"),    field(0, 10, "PRESTR"),
    field(1, 10, "fibre_x"), field(1, 10, "fibre_y"), field(1, 10, "fibre_z"), field(1, 10, "FAILS"),
    field(1, 10, "FFAIL")};

struct LigamentCurveSolid {
  static constexpr const char* name = "ligament_curve_solid";
  static constexpr const char* doc =
      "Ligament on solids: nearly incompressible neo-Hookean matrix (as ligament_weiss) plus a fibre bundle "
      "whose stress is the force-elongation curve LCD over the area AREA at the reference length LREF, "
      "tension only, pre-strain PRESTR, rupture at the fibre strain FAILS or the force FFAIL.";
  enum Parameter {
    density = 0,
    c1,
    bulk_modulus,
    force_curve,
    area,
    reference_length,
    prestrain,
    fibre_x,
    fibre_y,
    fibre_z,
    failure_strain,
    failure_force,
    n_parameters
  };
  static constexpr uint32_t fit = TALUS_PARAMETER_FITTABLE;
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, fit),
      required_parameter("C1", "Matrix coefficient: W_matrix = C1 (I1~ - 3), shear modulus 2 C1", "stress",
                         {0.0, no_upper_bound}, fit),
      required_parameter("bulk_modulus", "Bulk modulus K of the volumetric term K/2 (ln J)^2", "stress",
                         {0.0, no_upper_bound}, fit),
      required_parameter("LCD",
                         "Load curve of the ligament's force against its elongation from the slack length "
                         "(toe region included)",
                         "curve", {1.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      required_parameter("AREA", "Cross-section area of the ligament the curve is for (reference frame)",
                         "area", {0.0, no_upper_bound}, fit),
      required_parameter("LREF", "Reference length of the ligament the curve is for (its slack length)",
                         "length", {0.0, no_upper_bound}, fit),
      parameter("PRESTR", "Fibre pre-strain at F = I, relative to LREF (e.g. 0.033 for 3.3 %)", "-", 0.0,
                {-1.0, no_upper_bound}, fit),
      talus::fibre::direction_parameters()[0],
      talus::fibre::direction_parameters()[1],
      talus::fibre::direction_parameters()[2],
      parameter("FAILS", "Fibre strain e / LREF at rupture; 0 none", "-", 0.0, {0.0, no_upper_bound}, fit),
      parameter("FFAIL", "Fibre force f(e) at rupture; 0 none", "force", 0.0, {0.0, no_upper_bound}, fit)};
  enum State { fibre_stretch_state = 0, failed_state, fibre_force_state, n_state };
  static constexpr std::array<talus_state_variable, n_state> state_variables = {
      talus::sdk::state_variable("fibre_stretch", "Fibre stretch |F a0| (not the deviatoric one)", "-", 1.0,
                                 TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("fibre_failure", "1 once the fibre has ruptured (FAILS or FFAIL)", "-", 0.0,
                                 TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("fibre_force", "Force of the fibre bundle max(f(e), 0) from the curve",
                                 "force", 0.0, TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      keyword("*MAT_LIGAMENT_CURVE_SOLID", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    // The curve is divided by the area and scaled by the length: neither may be zero.
    for (const int k : {static_cast<int>(area), static_cast<int>(reference_length)})
      if (!(props[k] > 0.0)) {
        std::snprintf(message, capacity, "%s = %g must be greater than 0",
                      parameters[static_cast<size_t>(k)].name, props[k]);
        return TALUS_STATUS_INVALID_INPUT;
      }
    return talus::fibre::check_direction(props + fibre_x, message, capacity);
  }

  /// Contact penalty stiffness: the matrix's bulk modulus K (talus_material_properties).
  static double contact_bulk_modulus(const double* props) { return props[bulk_modulus]; }
  static void update(talus::sdk::MaterialPoints& points) {
    talus::sdk::PiecewiseLinear force;
    const auto curve_id = static_cast<int64_t>(points.prop(force_curve));
    if (!talus::sdk::fetch_curve(curve_id, force))
      points.fail(0, "LCD: load curve " + std::to_string(curve_id) + " is not defined");
    const double largest_slope = talus::discrete::largest_slope(force);
    const double rho0 = points.prop(density), matrix_c1 = points.prop(c1), k = points.prop(bulk_modulus);
    const double bundle_area = points.prop(area), length = points.prop(reference_length);
    const double fails_at_strain = points.prop(failure_strain), fails_at_force = points.prop(failure_force);
    const talus::fibre::Direction direction(points, fibre_x);
    bool reported = false;
    for (int i = 0; i < points.n(); ++i) {
      const talus::fibre::Kinematics kinematics(points, i, direction);
      const double stretch = kinematics.deviatoric_stretch;
      const double elongation = (stretch - 1.0 + points.prop(prestrain)) * length;
      const double bundle_force = elongation > 0.0 ? std::max(force.value(elongation), 0.0) : 0.0;
      const bool ruptures = (fails_at_strain > 0.0 && elongation >= fails_at_strain * length) ||
                            (fails_at_force > 0.0 && bundle_force >= fails_at_force);
      const bool was_failed = points.state_old(failed_state, i) != 0.0;
      const bool failed = was_failed || ruptures;
      points.state_new(fibre_stretch_state, i) = kinematics.stretch;
      points.state_new(failed_state, i) = failed ? 1.0 : 0.0;
      points.state_new(fibre_force_state, i) = failed ? 0.0 : bundle_force;
      points.failed(i) = failed ? 1 : 0;
      if (failed && !was_failed && !reported) {
        char reason[160];
        std::snprintf(reason, sizeof(reason), "ligament fibre ruptured at strain %g (force %g)",
                      elongation / length, bundle_force);
        talus::sdk::write_message(points.raw().message, points.raw().message_capacity, reason);
        reported = true;
      }
      // g = lambda~ f / A and a bound of its slope f / A + lambda~ L max|f'| / A.
      talus::fibre::FibreResponse fibre;
      fibre.stress = stretch * bundle_force / bundle_area;
      fibre.slope = (bundle_force + stretch * length * largest_slope) / bundle_area;
      talus::fibre::write_stress_and_wave_speed(points, i, kinematics, fibre, matrix_c1, k, rho0, failed);
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.ligament_curve_solid", "1.0.0", LigamentCurveSolid)
