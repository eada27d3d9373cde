// Mooney-Rivlin rubber on the deformation gradient (LS-DYNA *MAT_MOONEY-RIVLIN_RUBBER, 027).
//
// Strain energy per reference volume, in the invariants I, II, III of C = F^T F, as in the LS-DYNA
// Theory Manual (material 27):
//   W = A (I - 3) + B (II - 3) + C (III^-2 - 1) + D (III - 1)^2,
//   C = A / 2 + B,   D = [A (5 nu - 2) + B (11 nu - 5)] / [2 (1 - 2 nu)].
// C makes the reference state stress free; D makes the small-strain bulk modulus
// K = 2 G (1 + nu) / (3 (1 - 2 nu)) with shear modulus G = 2 (A + B). The Cauchy stress is
//   sigma = (2 / J) [(W_I + I W_II) b - W_II b^2 + III W_III 1],   b = F F^T, J = det F
// (Holzapfel 2000, eq. 6.112 with I3 = J^2). Near incompressibility (nu -> 0.5) D grows like
// 1 / (1 - 2 nu), but J^2 - 1 is formed from J directly, so the pressure stays accurate.
#include <talus/sdk/material.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_lower_bound;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;
using talus::sdk::required_parameter;

// *MAT_MOONEY-RIVLIN_RUBBER: MID RO PR A B REF / SGL SW ST LCID.
constexpr std::array<talus_card_field, 10> card_fields = {
    field(0, 10, "id"), field(0, 10, "density"), field(0, 10, "nu"),  field(0, 10, "A"),
    field(0, 10, "B"),  field(0, 10, "REF"),     field(1, 10, "SGL"), field(1, 10, "SW"),
    field(1, 10, "ST"), field(1, 10, "LCID")};

/// The largest eigenvalue of the symmetric b with trace i1 and tr(b^2) = trace_of_square, in
/// closed form (trigonometric solution of the characteristic cubic, Smith 1961): with
/// q = i1 / 3, p = sqrt(tr((b - q 1)^2) / 6) and r = det(b - q 1) / (2 p^3),
/// lambda_max = q + 2 p cos(acos(r) / 3). Rotation-invariant, unlike a row-sum bound.
double largest_eigenvalue(const double (&b)[3][3], double i1, double trace_of_square) {
  const double q = i1 / 3.0;
  const double p = std::sqrt(std::max(trace_of_square - i1 * i1 / 3.0, 0.0) / 6.0);
  if (!(p > 1e-12 * q)) return q;
  const double m[3][3] = {
      {b[0][0] - q, b[0][1], b[0][2]}, {b[1][0], b[1][1] - q, b[1][2]}, {b[2][0], b[2][1], b[2][2] - q}};
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const double r = std::clamp(det / (2.0 * p * p * p), -1.0, 1.0);
  return q + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

struct MooneyRivlin {
  /// Relations between parameters beyond their bounds (defined below the law).
  static int check_parameters(const double* props, char* message, uint32_t capacity);
  static constexpr const char* name = "mooney_rivlin";
  static constexpr const char* doc =
      "Mooney-Rivlin rubber (LS-DYNA 027): W = A(I-3) + B(II-3) + C(III^-2 - 1) + D(III-1)^2 with "
      "C, D from A, B and Poisson's ratio; on the deformation gradient.";
  enum Parameter {
    density = 0,
    poisson_ratio,
    a_constant,
    b_constant,
    reference_geometry,
    gauge_length,
    specimen_width,
    specimen_thickness,
    fit_curve
  };
  static constexpr std::array<talus_parameter, 9> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("nu", "Poisson's ratio; 0.49 to 0.49999 for rubber and tissue", "-", {0.0, 0.49999},
                         TALUS_PARAMETER_FITTABLE),
      required_parameter("A", "Mooney-Rivlin constant A (C10) of the first invariant", "stress",
                         {no_lower_bound, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("B", "Mooney-Rivlin constant B (C01) of the second invariant", "stress", 0.0,
                {no_lower_bound, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("REF", "Reference geometry from *INITIAL_FOAM_REFERENCE_GEOMETRY; not supported, must be 0",
                "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
      parameter("SGL",
                "Specimen gauge length for fitting A, B to LCID; curve fitting is not supported, must be 0",
                "length", 0.0, {0.0, 0.0}),
      parameter("SW", "Specimen width for fitting A, B to LCID; curve fitting is not supported, must be 0",
                "length", 0.0, {0.0, 0.0}),
      parameter("ST",
                "Specimen thickness for fitting A, B to LCID; curve fitting is not supported, must be 0",
                "length", 0.0, {0.0, 0.0}),
      parameter("LCID", "Force-elongation curve to fit A, B to; curve fitting is not supported, give A and B",
                "curve", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER | TALUS_PARAMETER_CURVE)};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_MOONEY-RIVLIN_RUBBER", card_fields), keyword("*MAT_027", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  /// Contact penalty stiffness: K = E / (3 (1 - 2 min(nu, 0.49))) with the small-strain
  /// E = 2 G (1 + nu), G = 2 (A + B) (talus_material_properties).
  static double contact_bulk_modulus(const double* props) {
    const double shear_modulus = 2.0 * (props[a_constant] + props[b_constant]);
    const double nu = props[poisson_ratio];
    return talus::sdk::bulk_modulus_from_youngs_modulus(2.0 * shear_modulus * (1.0 + nu), nu);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density);
    const double nu = points.prop(poisson_ratio);
    const double a = points.prop(a_constant), b_coefficient = points.prop(b_constant);
    const double c = 0.5 * a + b_coefficient;
    const double d = (a * (5.0 * nu - 2.0) + b_coefficient * (11.0 * nu - 5.0)) / (2.0 * (1.0 - 2.0 * nu));
    for (int i = 0; i < points.n(); ++i) {
      double f[3][3];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) f[r][s] = points.deformation_gradient(r, s, i);
      const double j = f[0][0] * (f[1][1] * f[2][2] - f[1][2] * f[2][1]) -
                       f[0][1] * (f[1][0] * f[2][2] - f[1][2] * f[2][0]) +
                       f[0][2] * (f[1][0] * f[2][1] - f[1][1] * f[2][0]);
      if (!(j > 0.0))
        points.fail(i, "det F = " + std::to_string(j) + " is not positive (the element inverted)");
      double bb[3][3], b2[3][3];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) bb[r][s] = f[r][0] * f[s][0] + f[r][1] * f[s][1] + f[r][2] * f[s][2];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s)
          b2[r][s] = bb[r][0] * bb[0][s] + bb[r][1] * bb[1][s] + bb[r][2] * bb[2][s];
      const double i1 = bb[0][0] + bb[1][1] + bb[2][2];
      const double i3 = j * j;
      // dW/dIII = -2 C III^-3 + 2 D (III - 1), with III - 1 = (J - 1)(J + 1) to keep its digits.
      const double w3 = -2.0 * c / (i3 * i3 * i3) + 2.0 * d * (j - 1.0) * (j + 1.0);
      const double b_factor = 2.0 / j * (a + i1 * b_coefficient);
      const double b2_factor = -2.0 / j * b_coefficient;
      const double isotropic = 2.0 * j * w3;  // (2 / J) III W_III
      const int rows[6] = {0, 1, 2, 0, 1, 2}, columns[6] = {0, 1, 2, 1, 2, 0};
      for (int component = 0; component < 6; ++component) {
        const int r = rows[component], s = columns[component];
        points.stress_new(component, i) =
            b_factor * bb[r][s] + b2_factor * b2[r][s] + (component < 3 ? isotropic : 0.0);
      }
      // Wave speed: c^2 = (largest eigenvalue of the acoustic tensor Q(n), over all directions n)
      // / rho, rho = rho0 / J. Q_ik = c_ijkl n_j n_l + sigma_jl n_j n_l delta_ik (Truesdell tangent
      // c plus the initial-stress term), split by the terms of W (Weyl: the largest eigenvalue of
      // a sum is at most the sum of the largest eigenvalues):
      //  - volumetric U(J) = C J^-4 + D (J^2 - 1)^2 (III = J^2): sigma = U'(J) 1 and
      //    c = (U' + J U'') 1 x 1 - 2 U' I, so Q = J U''(J) n n^T exactly, with
      //    J U'' = 20 C J^-5 + 4 D J (3 J^2 - 1). It grows in tension (the small-strain K does not
      //    bound it) and may turn negative only at J < 1/sqrt(3);
      //  - A I: S = 2 A 1, zero material tangent, so Q = (2 A / J)(n.b n) 1, at most
      //    (2 |A| / J) lambda_max(b);
      //  - B II: material tangent 4 B (1 x 1 - I), which gives
      //    Q = (2 B / J)[b n (b n)^T - (n.b n) b + (I (n.b n) - |b n|^2) 1]; for B > 0 the first and
      //    last terms together and the middle one are negative semidefinite, so Q <= (2 B / J) I
      //    lambda_max(b); for B < 0 every term is bounded in norm: (2 |B| / J)(3 lambda_max^2 +
      //    I lambda_max).
      // Under uniaxial strain F = diag(s, 1, 1) along x this gives J U'' + 2 A s + 2 B (s^2 + 2) s
      // against the exact longitudinal modulus J U'' + 2 A s + 4 B s, so the bound is tight to the
      // B term (12 A + 26 B + 8 D against 12 A + 24 B + 8 D at F = I).
      const double largest_b = largest_eigenvalue(bb, i1, b2[0][0] + b2[1][1] + b2[2][2]);
      const double volumetric = 20.0 * c / (i3 * i3 * j) + 4.0 * d * j * (3.0 * i3 - 1.0);
      const double b_part =
          b_coefficient >= 0.0 ? i1 * largest_b : 3.0 * largest_b * largest_b + i1 * largest_b;
      const double modulus = std::max(volumetric, 0.0) + 2.0 / j * std::fabs(a) * largest_b +
                             2.0 / j * std::fabs(b_coefficient) * b_part;
      points.wave_speed(i) = std::sqrt(modulus * j / rho);
    }
  }
};

int MooneyRivlin::check_parameters(const double* props, char* message, uint32_t capacity) {
  const double shear_modulus = 2.0 * (props[MooneyRivlin::a_constant] + props[MooneyRivlin::b_constant]);
  if (!(shear_modulus > 0.0)) {
    const std::string reason =
        "the shear modulus 2 (A + B) = " + std::to_string(shear_modulus) + " must be positive";
    talus::sdk::write_message(message, capacity, reason.c_str());
    return TALUS_STATUS_INVALID_INPUT;
  }
  return TALUS_STATUS_OK;
}

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.mooney_rivlin", "1.0.0", MooneyRivlin)
