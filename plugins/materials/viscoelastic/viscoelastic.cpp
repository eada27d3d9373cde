// Linear viscoelastic solid with one exponential shear relaxation (LS-DYNA *MAT_VISCOELASTIC, 006).
//
// Shear relaxation modulus G(t) = G_inf + (G0 - G_inf) exp(-beta t); pressure is elastic with bulk
// modulus K. Hypoelastic, like LS-DYNA: the deviatoric stress is the convolution
//   s(t) = 2 int_0^t G(t - tau) de'/dtau dtau
// of the deviatoric strain rate in the co-rotational frame the element supplies. Splitting s into a
// long-term part 2 G_inf e' and a decaying part h, the decaying part follows the recursion
// (Herrmann & Peterson 1968; LS-DYNA Theory Manual, material 6)
//   h(n+1) = exp(-beta dt) h(n) + 2 (G0 - G_inf) (1 - exp(-beta dt)) / (beta dt) de',
// which is exact for a strain rate that is constant within the step. h is kept in state variables.
#include <talus/sdk/material.hpp>

#include <cmath>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::required_parameter;
using talus::sdk::state_variable;

// *MAT_VISCOELASTIC: MID RO BULK G0 GI BETA (one card of 10-wide fields).
constexpr std::array<talus_card_field, 6> card_fields = {field(0, 10, "id"),   field(0, 10, "density"),
                                                         field(0, 10, "BULK"), field(0, 10, "G0"),
                                                         field(0, 10, "GI"),   field(0, 10, "BETA")};

/// (1 - exp(-x)) / x, the weight of a step's strain increment in the decaying stress; 1 as x -> 0.
double step_weight(double x) {
  return x > 1e-12 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
}

struct Viscoelastic {
  /// Relations between parameters beyond their bounds (defined below the law).
  static int check_parameters(const double* props, char* message, uint32_t capacity);
  static constexpr const char* name = "viscoelastic";
  static constexpr const char* doc =
      "Linear viscoelastic solid (LS-DYNA 006): elastic bulk modulus, shear relaxation "
      "G(t) = GI + (G0 - GI) exp(-BETA t), hypoelastic with a recursive exponential update.";
  enum Parameter { density = 0, bulk_modulus = 1, short_time_shear = 2, long_time_shear = 3, decay = 4 };
  static constexpr std::array<talus_parameter, 5> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("BULK", "Elastic bulk modulus K", "stress", {0.0, no_upper_bound},
                         TALUS_PARAMETER_FITTABLE),
      required_parameter("G0", "Short-time (instantaneous) shear modulus G0 >= GI", "stress",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("GI", "Long-time (infinite) shear modulus GI <= G0", "stress", {0.0, no_upper_bound},
                         TALUS_PARAMETER_FITTABLE),
      required_parameter("BETA", "Decay constant beta of the shear relaxation", "1/time",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE)};
  // The decaying deviatoric stress h, tensor components in Voigt order, in the current frame: the
  // element turns it with the stress (TALUS_STATE_TENSOR).
  static constexpr std::array<talus_state_variable, 6> state_variables = {
      state_variable("decaying_stress_xx", "Relaxing part of the deviatoric stress, xx", "stress", 0.0,
                     TALUS_STATE_TENSOR),
      state_variable("decaying_stress_yy", "Relaxing part of the deviatoric stress, yy", "stress"),
      state_variable("decaying_stress_zz", "Relaxing part of the deviatoric stress, zz", "stress"),
      state_variable("decaying_stress_xy", "Relaxing part of the deviatoric stress, xy", "stress"),
      state_variable("decaying_stress_yz", "Relaxing part of the deviatoric stress, yz", "stress"),
      state_variable("decaying_stress_zx", "Relaxing part of the deviatoric stress, zx", "stress")};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {keyword("*MAT_VISCOELASTIC", card_fields),
                                                                    keyword("*MAT_006", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;

  /// Contact penalty stiffness: the bulk modulus BULK (talus_material_properties).
  static double contact_bulk_modulus(const double* props) { return props[bulk_modulus]; }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density);
    const double k = points.prop(bulk_modulus);
    const double g0 = points.prop(short_time_shear);
    const double g_inf = points.prop(long_time_shear);
    const double x = points.prop(decay) * points.dt();
    const double decay_factor = std::exp(-x);
    const double decaying_modulus_step = 2.0 * (g0 - g_inf) * step_weight(x);
    // Small-strain law: the instantaneous moduli and the reference density set the wave speed.
    const double wave_speed = std::sqrt((k + 4.0 / 3.0 * g0) / rho);
    for (int i = 0; i < points.n(); ++i) {
      // Tensor strain increment (half the engineering shear) and its deviator.
      double de[6];
      for (int c = 0; c < 6; ++c) de[c] = points.strain_increment(c, i) * (c < 3 ? 1.0 : 0.5);
      const double volumetric = de[0] + de[1] + de[2];
      for (int c = 0; c < 3; ++c) de[c] -= volumetric / 3.0;
      const double mean_old =
          (points.stress_old(0, i) + points.stress_old(1, i) + points.stress_old(2, i)) / 3.0;
      const double mean_new = mean_old + k * volumetric;
      for (int c = 0; c < 6; ++c) {
        const double h_old = points.state_old(c, i);
        const double h_new = decay_factor * h_old + decaying_modulus_step * de[c];
        // Old deviatoric stress minus its old decaying part is the long-term part, which grows
        // elastically with G_inf.
        const double deviatoric_old = points.stress_old(c, i) - (c < 3 ? mean_old : 0.0);
        const double deviatoric_new = deviatoric_old - h_old + 2.0 * g_inf * de[c] + h_new;
        points.stress_new(c, i) = deviatoric_new + (c < 3 ? mean_new : 0.0);
        points.state_new(c, i) = h_new;
      }
      points.wave_speed(i) = wave_speed;
    }
  }
};

int Viscoelastic::check_parameters(const double* props, char* message, uint32_t capacity) {
  const double g0 = props[Viscoelastic::short_time_shear], g_inf = props[Viscoelastic::long_time_shear];
  if (g_inf > g0) {
    const std::string reason = "the long-time shear modulus GI = " + std::to_string(g_inf) +
                               " exceeds the short-time modulus G0 = " + std::to_string(g0) +
                               "; relaxation needs GI <= G0";
    talus::sdk::write_message(message, capacity, reason.c_str());
    return TALUS_STATUS_INVALID_INPUT;
  }
  if (!(g0 > 0.0)) {
    talus::sdk::write_message(message, capacity, "the short-time shear modulus G0 must be positive");
    return TALUS_STATUS_INVALID_INPUT;
  }
  return TALUS_STATUS_OK;
}

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.viscoelastic", "1.0.0", Viscoelastic)
