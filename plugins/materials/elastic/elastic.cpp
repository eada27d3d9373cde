// Isotropic linear hypoelastic material (LS-DYNA *MAT_ELASTIC, type 001).
//
// sigma(n+1) = R sigma(n) R^T + C : delta_epsilon, where the element has already rotated the
// old stress into the current frame (Hughes-Winget incremental rotation of the Jaumann rate)
// and delta_epsilon is the strain increment in that frame. C is Hooke's isotropic tensor.
#include <talus/sdk/material.hpp>

#include <cmath>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::parameter;
using talus::sdk::required_parameter;

constexpr std::array<talus_card_field, 6> elastic_card_fields = {
    field(0, 10, "id"), field(0, 10, "density"),        field(0, 10, "E"),
    field(0, 10, "nu"), field(0, 10, nullptr) /* DA */, field(0, 10, nullptr) /* DB */};

struct Elastic {
  static constexpr const char* name = "elastic";
  static constexpr const char* doc =
      "Isotropic linear hypoelastic solid: Hooke's law on strain increments in a co-rotational "
      "frame (Jaumann rate, Hughes-Winget rotation).";
  enum Parameter { density = 0, youngs_modulus = 1, poisson_ratio = 2 };
  static constexpr std::array<talus_parameter, 3> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("E", "Young's modulus", "stress", {0.0, talus::sdk::no_upper_bound},
                         TALUS_PARAMETER_FITTABLE),
      parameter("nu", "Poisson's ratio", "-", 0.0, {-0.999, 0.4999}, TALUS_PARAMETER_FITTABLE)};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_ELASTIC", elastic_card_fields), keyword("*MAT_001", elastic_card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;

  /// Contact penalty stiffness: K = E / (3 (1 - 2 min(nu, 0.49))) (talus_material_properties).
  static double contact_bulk_modulus(const double* props) {
    return talus::sdk::bulk_modulus_from_youngs_modulus(props[youngs_modulus], props[poisson_ratio]);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density);
    const double e = points.prop(youngs_modulus);
    const double nu = points.prop(poisson_ratio);
    const double shear_modulus = e / (2.0 * (1.0 + nu));
    const double lame_lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const double plane_wave_modulus = lame_lambda + 2.0 * shear_modulus;
    const double* de = points.raw().strain_increment;
    const double* s_old = points.raw().stress_old;
    double* s_new = points.raw().stress_new;
    const int ld = points.ld();
    // Small-strain law: the reference density sets the wave speed, as in LS-DYNA.
    const double wave_speed = std::sqrt(plane_wave_modulus / rho);
    for (int i = 0; i < points.n(); ++i) {
      const double volumetric = de[0 * ld + i] + de[1 * ld + i] + de[2 * ld + i];
      const double lambda_trace = lame_lambda * volumetric;
      for (int c = 0; c < 3; ++c)
        s_new[c * ld + i] = s_old[c * ld + i] + lambda_trace + 2.0 * shear_modulus * de[c * ld + i];
      // Engineering shear increments: tau += G * gamma.
      for (int c = 3; c < 6; ++c) s_new[c * ld + i] = s_old[c * ld + i] + shear_modulus * de[c * ld + i];
      points.wave_speed(i) = wave_speed;
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.elastic", "1.0.0", Elastic)
