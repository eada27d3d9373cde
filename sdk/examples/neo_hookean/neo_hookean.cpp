// Example material plugin: compressible neo-Hookean solid on the deformation gradient.
//
// Cauchy stress (Bonet & Wood, "Nonlinear Continuum Mechanics for Finite Element Analysis",
// 2nd ed., eq. 6.28):   sigma = (mu / J) (b - I) + (lambda ln J / J) I,   b = F F^T, J = det F,
// with lambda = K - 2 mu / 3 from the small-strain bulk modulus K.
//
// This file is written as a third party would write it: it includes only the SDK headers and
// is built with find_package(TalusSDK) + talus_add_plugin() (see CMakeLists.txt).
#include <talus/sdk/material.hpp>

#include <cmath>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::required_parameter;

// *MAT_NEO_HOOKEAN (a Talus card; LS-DYNA has no plain neo-Hookean): MID RO G K.
constexpr std::array<talus_card_field, 4> card_fields = {
    field(0, 10, "id"), field(0, 10, "density"), field(0, 10, "shear_modulus"), field(0, 10, "bulk_modulus")};

struct NeoHookean {
  static constexpr const char* name = "neo_hookean";
  static constexpr const char* doc =
      "Compressible neo-Hookean hyperelastic solid, sigma = mu/J (b - I) + lambda ln(J)/J I "
      "(Bonet & Wood 2008, eq. 6.28); an SDK example on the deformation gradient.";
  enum Parameter { density = 0, shear_modulus = 1, bulk_modulus = 2 };
  static constexpr std::array<talus_parameter, 3> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("shear_modulus", "Initial shear modulus mu", "stress",
                         {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("bulk_modulus", "Initial bulk modulus K (lambda = K - 2 mu / 3)", "stress",
                         {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE)};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {keyword("*MAT_NEO_HOOKEAN", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  /// The bulk modulus the contact penalty stiffness takes (talus_material_properties).
  static double contact_bulk_modulus(const double* props) { return props[bulk_modulus]; }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density);
    const double mu = points.prop(shear_modulus);
    const double lambda = points.prop(bulk_modulus) - 2.0 * mu / 3.0;
    for (int i = 0; i < points.n(); ++i) {
      double f[3][3];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) f[r][s] = points.deformation_gradient(r, s, i);
      const double j = f[0][0] * (f[1][1] * f[2][2] - f[1][2] * f[2][1]) -
                       f[0][1] * (f[1][0] * f[2][2] - f[1][2] * f[2][0]) +
                       f[0][2] * (f[1][0] * f[2][1] - f[1][1] * f[2][0]);
      if (!(j > 0.0))
        points.fail(i, "det F = " + std::to_string(j) + " is not positive (the element inverted)");
      auto b = [&f](int r, int s) { return f[r][0] * f[s][0] + f[r][1] * f[s][1] + f[r][2] * f[s][2]; };
      const double log_j = std::log(j);
      const double pressure_term = lambda * log_j / j;
      points.stress_new(talus::sdk::xx, i) = mu / j * (b(0, 0) - 1.0) + pressure_term;
      points.stress_new(talus::sdk::yy, i) = mu / j * (b(1, 1) - 1.0) + pressure_term;
      points.stress_new(talus::sdk::zz, i) = mu / j * (b(2, 2) - 1.0) + pressure_term;
      points.stress_new(talus::sdk::xy, i) = mu / j * b(0, 1);
      points.stress_new(talus::sdk::yz, i) = mu / j * b(1, 2);
      points.stress_new(talus::sdk::zx, i) = mu / j * b(2, 0);
      // Dilatational wave speed from the current tangent moduli (Bonet & Wood eq. 6.30):
      // lambda' = lambda / J, mu' = (mu - lambda ln J) / J, rho = rho0 / J.
      double modulus = (lambda + 2.0 * (mu - lambda * log_j)) / j;
      if (!(modulus > 0.0)) modulus = lambda + 2.0 * mu;
      points.wave_speed(i) = std::sqrt(modulus * j / rho);
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.examples.neo_hookean", "1.0.0", NeoHookean)
