// Ogden rubber with Prony-series viscoelasticity on the deformation gradient (LS-DYNA
// *MAT_OGDEN_RUBBER, 077_O, N = 0 form).
//
// Hyperelastic part (Ogden 1972; LS-DYNA Theory Manual, material 77), per reference volume:
//   W = sum_a sum_p (mu_p / alpha_p) (lb_a^alpha_p - 1) + K (J - 1 - ln J),
// lb_a = J^(-1/3) lambda_a the deviatoric principal stretches, up to 8 terms p. The initial shear
// modulus is G = 1/2 sum_p mu_p alpha_p; K = 2 G (1 + nu) / (3 (1 - 2 nu)). Cauchy stress:
//   sigma = (1/J) sum_a tau_a n_a n_a^T + K (1 - 1/J) 1,
//   tau_a = sum_p mu_p (lb_a^alpha_p - 1/3 sum_b lb_b^alpha_p),
// with n_a the eigenvectors of b = F F^T (talus/sdk/symmetric_eigen.hpp).
//
// Viscoelastic part (LS-DYNA's convolution in S and E, Theory Manual material 77; the recursive
// update of Simo 1987 / Holzapfel 2000, sec. 6.10): for each Prony term i, a second Piola-Kirchhoff
// stress driven by the isochoric Green strain Eb = (J^(-2/3) C - 1) / 2,
//   H_i(t) = int_0^t 2 G_i exp(-beta_i (t - s)) dEb/ds ds,
//   H_i(n+1) = exp(-beta_i dt) H_i(n) + 2 G_i (1 - exp(-beta_i dt)) / (beta_i dt) (Eb(n+1) - Eb(n)),
// exact for Eb linear in the step. The Cauchy overstress is the deviator of (1/J) F (sum_i H_i) F^T,
// so the Prony terms add no pressure; in small strain they add sum_i G_i exp(-beta_i t) to G(t).
// H_i and Eb(n) live in state variables; both are invariant under a rotation of F.
#include <talus/sdk/symmetric_eigen.hpp>
#include "ogden_schema.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace {

namespace ogden = talus::materials::ogden;
using talus::sdk::keyword;
using Matrix = std::array<std::array<double, 3>, 3>;

/// (1 - exp(-x)) / x, the weight of a step's strain increment in a Prony stress; 1 as x -> 0.
double step_weight(double x) {
  return x > 1e-12 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
}

double initial_shear_modulus(const double* props) {
  double twice = 0.0;
  for (int p = 0; p < ogden::max_terms; ++p)
    twice += props[ogden::first_mu + p] * props[ogden::first_alpha + p];
  return 0.5 * twice;
}

struct OgdenRubber {
  /// Relations between parameters beyond their bounds (defined below the law).
  static int check_parameters(const double* props, char* message, uint32_t capacity);
  static constexpr const char* name = "ogden_rubber";
  static constexpr const char* doc =
      "Ogden rubber (LS-DYNA 077_O, N = 0): up to 8 terms mu_p, alpha_p on the deviatoric principal "
      "stretches, K (J - 1 - ln J) volumetric term from PR, up to 6 Prony terms on the deviatoric part.";
  static constexpr const auto& parameters = ogden::parameters;
  static constexpr const auto& state_variables = ogden::state_variables;
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_OGDEN_RUBBER", ogden::card_fields), keyword("*MAT_077_O", ogden::card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  /// Contact penalty stiffness: K = E / (3 (1 - 2 min(nu, 0.49))) with the small-strain
  /// E = 2 G (1 + nu), G = 1/2 sum MUi ALPHAi (talus_material_properties).
  static double contact_bulk_modulus(const double* props) {
    const double nu = props[ogden::poisson_ratio];
    return talus::sdk::bulk_modulus_from_youngs_modulus(2.0 * initial_shear_modulus(props) * (1.0 + nu), nu);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double* props = points.raw().props;
    const double rho = props[ogden::density];
    const double nu = props[ogden::poisson_ratio];
    const double shear_modulus = initial_shear_modulus(props);
    const double bulk_modulus = shear_modulus * 2.0 * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu));
    int n_terms = 0;  // terms up to the last nonzero modulus
    for (int p = 0; p < ogden::max_terms; ++p)
      if (props[ogden::first_mu + p] != 0.0) n_terms = p + 1;
    // Per Prony term: decay over the step and weight of the step's strain increment.
    double decay[ogden::max_prony_terms], increment_modulus[ogden::max_prony_terms];
    for (int r = 0; r < ogden::max_prony_terms; ++r) {
      const double x = props[ogden::first_prony_decay + r] * points.dt();
      decay[r] = std::exp(-x);
      increment_modulus[r] = 2.0 * props[ogden::first_prony_modulus + r] * step_weight(x);
    }
    double prony_modulus_sum = 0.0;
    for (int r = 0; r < ogden::max_prony_terms; ++r)
      prony_modulus_sum += props[ogden::first_prony_modulus + r];

    for (int i = 0; i < points.n(); ++i) {
      Matrix f;
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) f[r][s] = points.deformation_gradient(r, s, i);
      const double j = f[0][0] * (f[1][1] * f[2][2] - f[1][2] * f[2][1]) -
                       f[0][1] * (f[1][0] * f[2][2] - f[1][2] * f[2][0]) +
                       f[0][2] * (f[1][0] * f[2][1] - f[1][1] * f[2][0]);
      if (!(j > 0.0))
        points.fail(i, "det F = " + std::to_string(j) + " is not positive (the element inverted)");
      const double isochoric_scale = std::pow(j, -2.0 / 3.0);
      Matrix b_bar;  // J^(-2/3) F F^T
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s)
          b_bar[r][s] = isochoric_scale * (f[r][0] * f[s][0] + f[r][1] * f[s][1] + f[r][2] * f[s][2]);
      const auto eigen = talus::sdk::symmetric_eigen(b_bar);

      // Deviatoric principal Kirchhoff stresses; lb_a^alpha = (lb_a^2)^(alpha/2).
      double tau[3] = {0.0, 0.0, 0.0};
      double deviatoric_tangent = 0.0;  // sum_p (2/3) |mu_p alpha_p| max_a lb_a^alpha_p, see below
      for (int p = 0; p < n_terms; ++p) {
        const double mu = props[ogden::first_mu + p], alpha = props[ogden::first_alpha + p];
        if (mu == 0.0) continue;
        double powers[3];
        for (int a = 0; a < 3; ++a) powers[a] = std::pow(std::max(eigen.values[a], 0.0), 0.5 * alpha);
        const double mean = (powers[0] + powers[1] + powers[2]) / 3.0;
        for (int a = 0; a < 3; ++a) tau[a] += mu * (powers[a] - mean);
        deviatoric_tangent += 2.0 / 3.0 * std::fabs(mu * alpha) * std::max({powers[0], powers[1], powers[2]});
      }
      Matrix sigma{};
      for (int r = 0; r < 3; ++r)
        for (int s = r; s < 3; ++s) {
          double value = 0.0;
          for (int a = 0; a < 3; ++a) value += tau[a] * eigen.vectors[r][a] * eigen.vectors[s][a];
          sigma[r][s] = value / j;
        }
      const double pressure_term = bulk_modulus * (1.0 - 1.0 / j);

      // Prony terms on the isochoric Green strain.
      const int rows[6] = {0, 1, 2, 0, 1, 2}, columns[6] = {0, 1, 2, 1, 2, 0};
      double green[6], green_increment[6];
      for (int c = 0; c < 6; ++c) {
        const int r = rows[c], s = columns[c];
        const double c_bar = isochoric_scale * (f[0][r] * f[0][s] + f[1][r] * f[1][s] + f[2][r] * f[2][s]);
        green[c] = 0.5 * (c_bar - (r == s ? 1.0 : 0.0));
        green_increment[c] = green[c] - points.state_old(ogden::first_green_strain + c, i);
        points.state_new(ogden::first_green_strain + c, i) = green[c];
      }
      double overstress_voigt[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      for (int r = 0; r < ogden::max_prony_terms; ++r)
        for (int c = 0; c < 6; ++c) {
          const int k = ogden::first_prony_stress + 6 * r + c;
          const double h = decay[r] * points.state_old(k, i) + increment_modulus[r] * green_increment[c];
          points.state_new(k, i) = h;
          overstress_voigt[c] += h;
        }
      double overstress_norm = 0.0;  // Frobenius norm of the Cauchy overstress
      if (prony_modulus_sum > 0.0) {
        const Matrix s_visc = {{{overstress_voigt[0], overstress_voigt[3], overstress_voigt[5]},
                                {overstress_voigt[3], overstress_voigt[1], overstress_voigt[4]},
                                {overstress_voigt[5], overstress_voigt[4], overstress_voigt[2]}}};
        Matrix push{};  // (1/J) F S F^T
        for (int r = 0; r < 3; ++r)
          for (int s = r; s < 3; ++s) {
            double value = 0.0;
            for (int k = 0; k < 3; ++k)
              for (int l = 0; l < 3; ++l) value += f[r][k] * s_visc[k][l] * f[s][l];
            push[r][s] = value / j;
          }
        const double mean = (push[0][0] + push[1][1] + push[2][2]) / 3.0;
        for (int r = 0; r < 3; ++r)
          for (int s = r; s < 3; ++s) {
            const double deviator = push[r][s] - (r == s ? mean : 0.0);
            sigma[r][s] += deviator;
            overstress_norm += (r == s ? 1.0 : 2.0) * deviator * deviator;
          }
        overstress_norm = std::sqrt(overstress_norm);
      }
      for (int c = 0; c < 6; ++c) {
        const int r = std::min(rows[c], columns[c]), s = std::max(rows[c], columns[c]);
        points.stress_new(c, i) = sigma[r][s] + (c < 3 ? pressure_term : 0.0);
      }
      // Wave speed c^2 = M / rho, rho = rho0 / J, with M bounding the longitudinal modulus
      // M_a = d sigma_a / d ln lambda_a along each principal direction n_a of b (the acoustic
      // tensor's n_a n_a component, initial-stress term included), term by term:
      //  - volumetric U(J) = K (J - 1 - ln J): M = J U''(J) = K / J exactly (larger than K under
      //    compression, which the small-strain K missed);
      //  - Ogden terms: sigma_a = tau_a / J with J = lambda_1 lambda_2 lambda_3, so
      //    M_a = (d tau_a / d ln lambda_a - tau_a) / J; with d ln lb_b / d ln lambda_a = delta_ab - 1/3,
      //    d tau_a / d ln lambda_a = sum_p mu_p alpha_p (4/9 lb_a^alpha_p + 1/9 sum_(b != a) lb_b^alpha_p),
      //    at most sum_p (2/3) |mu_p alpha_p| max_b lb_b^alpha_p in size (exact, 4/3 G, at F = I);
      //  - Prony terms, instantaneous part: dH_i = 2 G_i w_i dEb with w_i <= 1 and
      //    dEb_bb = lb_b^2 (delta_ab - 1/3) d ln lambda_a, pushed forward and deviated:
      //    (2 G_i w_i / J)(4 lambda_a^2 lb_a^2 + sum_(b != a) lambda_b^2 lb_b^2) / 9, at most
      //    (4/3) G_i max_b (lambda_b^2 lb_b^2) / J with lambda_b^2 lb_b^2 = J^(2/3) lb_b^4;
      //  - the stored overstress, carried by F F^T / J: at most 3 times its norm (2 from F .. F^T,
      //    1 from 1/J).
      const double largest_bar = std::max({eigen.values[0], eigen.values[1], eigen.values[2]});
      const double prony_stretch = std::pow(j, 2.0 / 3.0) * largest_bar * largest_bar;
      const double largest_tau = std::max({std::fabs(tau[0]), std::fabs(tau[1]), std::fabs(tau[2])});
      const double modulus =
          (bulk_modulus + deviatoric_tangent + largest_tau + 4.0 / 3.0 * prony_modulus_sum * prony_stretch) /
              j +
          3.0 * overstress_norm;
      points.wave_speed(i) = std::sqrt(modulus * j / rho);
    }
  }
};

int OgdenRubber::check_parameters(const double* props, char* message, uint32_t capacity) {
  auto refuse = [&](const std::string& reason) {
    talus::sdk::write_message(message, capacity, reason.c_str());
    return static_cast<int>(TALUS_STATUS_INVALID_INPUT);
  };
  for (int p = 0; p < ogden::max_terms; ++p)
    if (props[ogden::first_mu + p] != 0.0 && props[ogden::first_alpha + p] == 0.0)
      return refuse("MU" + std::to_string(p + 1) + " is set but ALPHA" + std::to_string(p + 1) +
                    " is 0; an Ogden term needs a nonzero exponent");
  const double shear_modulus = initial_shear_modulus(props);
  if (!(shear_modulus > 0.0))
    return refuse("the initial shear modulus 1/2 sum MUi ALPHAi = " + std::to_string(shear_modulus) +
                  " must be positive (give at least MU1 and ALPHA1)");
  return TALUS_STATUS_OK;
}

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.ogden_rubber", "1.0.0", OgdenRubber)
