// Transversely isotropic hyperelastic ligament and tendon law of Weiss, Maker & Govindjee (1996),
// "Finite element implementation of incompressible, transversely isotropic hyperelasticity",
// Comput. Methods Appl. Mech. Engrg. 135:107-128, on the deformation gradient.
//
// Uncoupled strain energy W = C1 (I1~ - 3) + F2(lambda~) + K/2 (ln J)^2, with the deviatoric
// fibre stretch lambda~ = J^(-1/3) |F a0| along the unit fibre direction a0 and
//   lambda~ dF2/dlambda~ = 0                                  lambda~ <= 1 (no fibre compression)
//                        = C3 (exp(C4 (lambda~ - 1)) - 1)      1 < lambda~ < lambda*  (toe)
//                        = C5 lambda~ + C6                     lambda~ >= lambda*     (linear)
// with C6 = C3 (exp(C4 (lambda* - 1)) - 1) - C5 lambda* for continuity at lambda*.
// Cauchy stress (a = F a0 / |F a0|, dev X = X - tr(X)/3 I, b~ = J^(-2/3) F F^T):
//   sigma = 2 C1 / J dev(b~) + 1/J dev(g(lambda~) a (x) a) + K ln(J) / J I,   g = lambda~ dF2/dlambda~.
// The form of F2 and C6 is the one FEBio implements for its "trans iso Mooney-Rivlin" fibre
// (FEUncoupledFiberExpLinear); see README.md.
#include "common/fibre_reinforced.hpp"

#include <talus/sdk/material.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::required_parameter;

// *MAT_LIGAMENT_WEISS (a Talus card): MID RO C1 C3 C4 C5 XLAM K / A1 A2 A3 FAILSF.
constexpr std::array<talus_card_field, 12> card_fields = {
    field(0, 10, "id"),          field(0, 10, "density"),      field(0, 10, "C1"),
    field(0, 10, "C3"),          field(0, 10, "C4"),           field(0, 10, "C5"),
    field(0, 10, "lambda_star"), field(0, 10, "bulk_modulus"), field(1, 10, "fibre_x"),
    field(1, 10, "fibre_y"),     field(1, 10, "fibre_z"),      field(1, 10, "failure_stretch")};

/// Fibre stress g = lambda~ dF2/dlambda~ and its slope dg/dlambda~.
talus::fibre::FibreResponse fibre_response(double stretch, double c3, double c4, double c5,
                                           double lambda_star) {
  if (!(stretch > 1.0)) return {};
  if (stretch < lambda_star) {
    const double growth = std::exp(c4 * (stretch - 1.0));
    return {c3 * (growth - 1.0), c3 * c4 * growth};
  }
  const double c6 = c3 * (std::exp(c4 * (lambda_star - 1.0)) - 1.0) - c5 * lambda_star;
  return {c5 * stretch + c6, c5};
}

struct LigamentWeiss {
  static constexpr const char* name = "ligament_weiss";
  static constexpr const char* doc =
      "Transversely isotropic hyperelastic ligament/tendon (Weiss, Maker & Govindjee 1996): neo-Hookean "
      "matrix, fibres with an exponential toe and a linear region, no fibre stiffness in compression, "
      "K/2 (ln J)^2 volumetric term; fails when the fibre stretch reaches failure_stretch.";
  enum Parameter {
    density = 0,
    c1,
    c3,
    c4,
    c5,
    lambda_star,
    bulk_modulus,
    fibre_x,
    fibre_y,
    fibre_z,
    failure_stretch
  };
  static constexpr uint32_t fit = TALUS_PARAMETER_FITTABLE;
  static constexpr std::array<talus_parameter, 11> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, talus::sdk::no_upper_bound}, fit),
      required_parameter("C1", "Matrix coefficient: W_matrix = C1 (I1~ - 3), shear modulus 2 C1", "stress",
                         {0.0, talus::sdk::no_upper_bound}, fit),
      required_parameter("C3", "Scale of the exponential toe-region fibre stress", "stress",
                         {0.0, talus::sdk::no_upper_bound}, fit),
      required_parameter("C4", "Rate of the exponential toe region (per unit fibre stretch)", "-",
                         {0.0, talus::sdk::no_upper_bound}, fit),
      required_parameter("C5", "Modulus of the linear fibre region", "stress",
                         {0.0, talus::sdk::no_upper_bound}, fit),
      required_parameter("lambda_star",
                         "Fibre stretch where the toe region ends and the linear region starts", "-",
                         {1.0, talus::sdk::no_upper_bound}, fit),
      required_parameter("bulk_modulus", "Bulk modulus K of the volumetric term K/2 (ln J)^2", "stress",
                         {0.0, talus::sdk::no_upper_bound}, fit),
      talus::fibre::direction_parameters()[0],
      talus::fibre::direction_parameters()[1],
      talus::fibre::direction_parameters()[2],
      talus::sdk::parameter("failure_stretch", "Fibre stretch |F a0| at which the point fails; 0: never", "-",
                            0.0, {0.0, talus::sdk::no_upper_bound}, fit)};
  enum State { fibre_stretch_state = 0, failed_state = 1 };
  static constexpr std::array<talus_state_variable, 2> state_variables = {
      talus::sdk::state_variable("fibre_stretch", "Fibre stretch |F a0| (not the deviatoric one)", "-", 1.0,
                                 TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("fibre_failure", "1 once the fibre stretch has reached failure_stretch", "-",
                                 0.0, TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      keyword("*MAT_LIGAMENT_WEISS", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    if (talus::fibre::check_direction(props + fibre_x, message, capacity) != TALUS_STATUS_OK)
      return TALUS_STATUS_INVALID_INPUT;
    if (props[failure_stretch] != 0.0 && !(props[failure_stretch] > 1.0)) {
      std::snprintf(message, capacity, "failure_stretch = %g must be 0 (no failure) or greater than 1",
                    props[failure_stretch]);
      return TALUS_STATUS_INVALID_INPUT;
    }
    return TALUS_STATUS_OK;
  }

  /// Contact penalty stiffness: the matrix's bulk modulus K (talus_material_properties).
  static double contact_bulk_modulus(const double* props) { return props[bulk_modulus]; }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho0 = points.prop(density), matrix_c1 = points.prop(c1), k = points.prop(bulk_modulus);
    const double toe_scale = points.prop(c3), toe_rate = points.prop(c4), linear_modulus = points.prop(c5);
    const double toe_end = points.prop(lambda_star), fails_at = points.prop(failure_stretch);
    const talus::fibre::Direction direction(points, fibre_x);
    for (int i = 0; i < points.n(); ++i) {
      const talus::fibre::Kinematics kinematics(points, i, direction);
      const double stretch = kinematics.stretch;
      const bool failed = points.state_old(failed_state, i) != 0.0 || (fails_at > 0.0 && stretch >= fails_at);
      points.state_new(fibre_stretch_state, i) = stretch;
      points.state_new(failed_state, i) = failed ? 1.0 : 0.0;
      points.failed(i) = failed ? 1 : 0;
      const talus::fibre::FibreResponse fibre =
          fibre_response(kinematics.deviatoric_stretch, toe_scale, toe_rate, linear_modulus, toe_end);
      talus::fibre::write_stress_and_wave_speed(points, i, kinematics, fibre, matrix_c1, k, rho0, failed);
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.ligament_weiss", "1.0.0", LigamentWeiss)
