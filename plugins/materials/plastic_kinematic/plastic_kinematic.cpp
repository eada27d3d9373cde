// Bilinear elastic-plastic solid with mixed isotropic/kinematic hardening, Cowper-Symonds rate
// effects and failure by effective plastic strain (LS-DYNA *MAT_PLASTIC_KINEMATIC, type 003).
//
// Hypoelastic on strain increments in the co-rotational frame the element gives. J2 plasticity
// with linear mixed hardening, integrated by radial return (Simo & Hughes 1998, box 3.2): with
// plastic modulus Ep = E Et / (E - Et), the yield radius grows by beta Ep eps_p (scaled by the
// Cowper-Symonds factor k) and the back stress alpha moves by (1 - beta) 2/3 Ep dgamma n, so
//   dgamma = (q_trial - k (SIGY + beta Ep eps_p)) / (3G + (1 - beta) Ep + k beta Ep),
// where q_trial is the von Mises norm of the trial deviator relative to alpha.
#include "../common/j2_plasticity.hpp"

#include <talus/sdk/material.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;
using talus::sdk::required_parameter;
using namespace talus::plasticity;

constexpr uint32_t fittable = TALUS_PARAMETER_FITTABLE;

constexpr std::array<talus_card_field, 11> card_fields = {
    // Card 1: MID RO E PR SIGY ETAN BETA; card 2: SRC SRP FS VP
    field(0, 10, "id"),   field(0, 10, "density"), field(0, 10, "E"),    field(0, 10, "nu"),
    field(0, 10, "SIGY"), field(0, 10, "ETAN"),    field(0, 10, "BETA"), field(1, 10, "SRC"),
    field(1, 10, "SRP"),  field(1, 10, "FS"),      field(1, 10, "VP")};

struct PlasticKinematic {
  static constexpr const char* name = "plastic_kinematic";
  static constexpr const char* doc =
      "Bilinear elastic-plastic solid (J2, radial return) with mixed isotropic/kinematic hardening "
      "(BETA), Cowper-Symonds rate scaling of the yield stress and failure at an effective plastic "
      "strain (LS-DYNA *MAT_003).";
  enum Parameter {
    density = 0,
    youngs_modulus,
    poisson_ratio,
    initial_yield_stress,
    tangent_modulus,
    hardening_mix,
    cowper_symonds_c,
    cowper_symonds_p,
    failure_strain,
    viscoplastic
  };
  enum State { effective_plastic_strain = 0, first_back_stress = 1, n_state = 7 };
  static constexpr std::array<talus_parameter, 10> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, fittable),
      required_parameter("E", "Young's modulus", "stress", {0.0, no_upper_bound}, fittable),
      parameter("nu", "Poisson's ratio", "-", 0.0, {-0.999, 0.4999}, fittable),
      required_parameter("SIGY", "Initial yield stress", "stress", {0.0, no_upper_bound}, fittable),
      parameter("ETAN", "Tangent modulus after yield, Et < E", "stress", 0.0, {0.0, no_upper_bound},
                fittable),
      parameter("BETA", "Hardening mix: 0 kinematic, 1 isotropic, in between mixed", "-", 0.0, {0.0, 1.0},
                fittable),
      parameter("SRC", "Cowper-Symonds strain rate parameter C; 0: no rate effect", "1/time", 0.0,
                {0.0, no_upper_bound}, fittable),
      parameter("SRP", "Cowper-Symonds exponent P; 0: no rate effect", "-", 0.0, {0.0, no_upper_bound},
                fittable),
      parameter("FS", "Effective plastic strain at which the point fails and its element is deleted; 0: none",
                "-", 0.0, {0.0, no_upper_bound}, fittable),
      parameter("VP", "Rate formulation: 0 scales the yield stress (the only one supported)", "-", 0.0,
                {0.0, 0.0}, TALUS_PARAMETER_INTEGER)};
  static constexpr std::array<talus_state_variable, n_state> state_variables = {
      talus::sdk::state_variable("effective_plastic_strain",
                                 "Accumulated effective (von Mises) plastic strain", "-", 0.0,
                                 TALUS_STATE_OUTPUT),
      // The back stress is a tensor in the current frame: the element turns it with the stress.
      talus::sdk::state_variable("back_stress_xx", "Back stress (kinematic hardening), xx", "stress", 0.0,
                                 TALUS_STATE_TENSOR),
      talus::sdk::state_variable("back_stress_yy", "Back stress (kinematic hardening), yy", "stress"),
      talus::sdk::state_variable("back_stress_zz", "Back stress (kinematic hardening), zz", "stress"),
      talus::sdk::state_variable("back_stress_xy", "Back stress (kinematic hardening), xy", "stress"),
      talus::sdk::state_variable("back_stress_yz", "Back stress (kinematic hardening), yz", "stress"),
      talus::sdk::state_variable("back_stress_zx", "Back stress (kinematic hardening), zx", "stress")};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_PLASTIC_KINEMATIC", card_fields), keyword("*MAT_003", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    auto refuse = [&](const char* why) {
      talus::sdk::write_message(message, capacity, why);
      return static_cast<int>(TALUS_STATUS_INVALID_INPUT);
    };
    if (!(props[youngs_modulus] > 0.0)) return refuse("E must be > 0");
    if (!(props[initial_yield_stress] > 0.0)) return refuse("SIGY must be > 0");
    if (!(props[tangent_modulus] < props[youngs_modulus]))
      return refuse("ETAN must be below E (the plastic modulus E*ETAN/(E-ETAN) would be infinite)");
    if ((props[cowper_symonds_c] > 0.0) != (props[cowper_symonds_p] > 0.0))
      return refuse("give both Cowper-Symonds SRC and SRP, or neither");
    return TALUS_STATUS_OK;
  }

  /// Contact penalty stiffness: K = E / (3 (1 - 2 min(nu, 0.49))) (talus_material_properties).
  static double contact_bulk_modulus(const double* props) {
    return talus::sdk::bulk_modulus_from_youngs_modulus(props[youngs_modulus], props[poisson_ratio]);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density), e = points.prop(youngs_modulus),
                 et = points.prop(tangent_modulus);
    const Elasticity elasticity(e, points.prop(poisson_ratio));
    const double g3 = 3.0 * elasticity.shear_modulus;
    const double plastic_modulus = e * et / (e - et);
    const double beta = points.prop(hardening_mix), sigy = points.prop(initial_yield_stress);
    const double fail_strain = points.prop(failure_strain);
    const double c = points.prop(cowper_symonds_c), p = points.prop(cowper_symonds_p);
    const double wave_speed = std::sqrt(elasticity.plane_wave_modulus / rho);
    bool reported = false;
    for (int i = 0; i < points.n(); ++i) {
      points.wave_speed(i) = wave_speed;
      points.failed(i) = 0;
      const double eps_old = points.state_old(effective_plastic_strain, i);
      Voigt6 back{};
      for (int k = 0; k < 6; ++k) back[k] = points.state_old(first_back_stress + k, i);
      if (fail_strain > 0.0 && eps_old >= fail_strain) {  // failed before: carries nothing
        for (int k = 0; k < 6; ++k) {
          points.stress_new(k, i) = 0.0;
          points.state_new(first_back_stress + k, i) = back[k];
        }
        points.state_new(effective_plastic_strain, i) = eps_old;
        points.failed(i) = 1;
        continue;
      }
      Voigt6 old_stress{}, increment{};
      for (int k = 0; k < 6; ++k) {
        old_stress[k] = points.stress_old(k, i);
        increment[k] = points.strain_increment(k, i);
      }
      const Voigt6 trial = elasticity.trial_stress(old_stress, increment);
      const Voigt6 s = deviator(trial);
      Voigt6 relative{};
      for (int k = 0; k < 6; ++k) relative[k] = s[k] - back[k];
      const double q = von_mises_of_deviator(relative);
      const double factor = cowper_symonds_factor(equivalent_strain_rate(increment, points.dt()), c, p);
      const double radius = factor * (sigy + beta * plastic_modulus * eps_old);
      double eps = eps_old;
      Voigt6 stress = trial;
      if (q > radius) {
        const double dg =
            (q - radius) / (g3 + (1.0 - beta) * plastic_modulus + factor * beta * plastic_modulus);
        eps = eps_old + dg;
        // Flow direction n = 3/2 xi / q (so that 2/3 n:n = 1 in von Mises terms).
        const double pressure = mean(trial);
        for (int k = 0; k < 6; ++k) {
          const double direction = 1.5 * relative[k] / q;
          const double deviatoric = s[k] - 2.0 / 3.0 * g3 * dg * direction;  // s - 2G dg n
          stress[k] = deviatoric + (k < 3 ? pressure : 0.0);
          back[k] += (1.0 - beta) * 2.0 / 3.0 * plastic_modulus * dg * direction;
        }
      }
      for (int k = 0; k < 6; ++k) {
        points.stress_new(k, i) = stress[k];
        points.state_new(first_back_stress + k, i) = back[k];
      }
      points.state_new(effective_plastic_strain, i) = eps;
      talus::plasticity::flag_failure(points, i, eps, fail_strain, "FS", reported);
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.plastic_kinematic", "1.0.0", PlasticKinematic)
