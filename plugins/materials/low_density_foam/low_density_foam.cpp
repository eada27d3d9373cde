// Low density foam (LS-DYNA *MAT_LOW_DENSITY_FOAM, type 057), rate-independent part, on the
// deformation gradient.
//
// Principal-stretch law without transverse coupling (LS-DYNA Theory Manual, material 57, after
// Storakers 1986): with lambda_a the principal stretches of V (eigenvalues of b = F F^T) and the
// elongations e_a = lambda_a - 1, each direction carries a nominal stress tau_a of its own
// elongation only:
//   compression (e_a < 0):  tau_a = -h(c_a / c_max) f(c_a),  c_a = -e_a = 1 - lambda_a,
//   tension     (e_a >= 0): tau_a = min(E e_a, TC)   (0 once torn, with FAIL = 1),
// f the loading curve LCID (nominal stress against strain, both positive in compression) and
// c_max the largest compressive elongation reached so far in any direction. The Cauchy stress is
//   sigma = sum_a tau_a / (lambda_b lambda_c) n_a n_a^T   (b, c the other two directions).
// Hysteretic unloading: h(r) = 1 - (1 - HU)(1 - r^SHAPE), so h = 1 on the loading curve (c = c_max),
// h = 1 everywhere with HU = 1 (the LS-DYNA default: no dissipation), the unloading stress falls
// below the loading curve by up to the factor HU, SHAPE < 1 brings the unloading path closer to
// the loading curve (less dissipation) and SHAPE > 1 lowers it (more). The keyword manual gives
// HU and SHAPE this meaning (Figure 57.1) without the formula; h is Talus's form of it (see README).
// Reloading follows the unloading path back to the loading curve, as LS-DYNA's with BETA = 0.
#include <talus/sdk/curve.hpp>
#include <talus/sdk/material.hpp>
#include <talus/sdk/symmetric_eigen.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;
using talus::sdk::required_parameter;
using Matrix = std::array<std::array<double, 3>, 3>;

constexpr std::array<talus_card_field, 15> card_fields = {
    // Card 1: MID RO E LCID TC HU BETA DAMP
    field(0, 10, "id"), field(0, 10, "density"), field(0, 10, "E"), field(0, 10, "LCID"), field(0, 10, "TC"),
    field(0, 10, "HU"), field(0, 10, "BETA"), field(0, 10, "DAMP"),
    // Card 2 (optional): SHAPE FAIL BVFLAG ED BETA1 KCON REF
    field(1, 10, "SHAPE"), field(1, 10, "FAIL"), field(1, 10, "BVFLAG"), field(1, 10, "ED"),
    field(1, 10, "BETA1"), field(1, 10, "KCON"), field(1, 10, "REF")};

struct LowDensityFoam {
  static constexpr const char* name = "low_density_foam";
  static constexpr const char* doc =
      "Low density foam (LS-DYNA *MAT_057): uncoupled principal nominal stresses from a compression "
      "curve LCID, hysteretic unloading (HU, SHAPE), linear tension E with cut-off TC (FAIL).";
  enum Parameter {
    density = 0,
    tension_modulus,
    loading_curve,
    tension_cutoff,
    hysteretic_unloading,
    decay,
    damping,
    shape,
    fail_option,
    bulk_viscosity_flag,
    relaxation_modulus,
    relaxation_decay,
    contact_stiffness,
    reference_geometry,
    n_parameters
  };
  enum State { largest_compression = 0, torn, n_state };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("E", "Young's modulus in tension", "stress", {0.0, no_upper_bound},
                         TALUS_PARAMETER_FITTABLE),
      required_parameter("LCID",
                         "Load curve of nominal stress against strain in compression (both positive), "
                         "through (0, 0)",
                         "curve", {1.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      parameter("TC",
                "Tension cut-off: the largest nominal stress in tension; 0 means none (LS-DYNA's default "
                "1e20)",
                "stress", 1e20, {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("HU", "Hysteretic unloading factor: 1 unloads along the loading curve (no dissipation)", "-",
                1.0, {0.0, 1.0}, TALUS_PARAMETER_FITTABLE),
      parameter("BETA",
                "Decay constant of the hysteresis (creep in unloading); not supported, must be 0 (blank)",
                "1/time", 0.0, {0.0, 0.0}),
      parameter("DAMP", "Viscous damping coefficient; not supported, must be 0 (blank)", "-", 0.0,
                {0.0, 0.0}),
      parameter("SHAPE",
                "Shape factor of unloading, > 0: below 1 less dissipation, above 1 more (used when HU < 1)",
                "-", 1.0, {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("FAIL",
                "Past the tension cut-off: 0 the tensile stress stays at TC, 1 it is reset to zero (for "
                "good: the point is torn)",
                "-", 0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER),
      parameter("BVFLAG",
                "Bulk viscosity flag (0 off, 1 on); read only: the hex8 element applies its bulk "
                "viscosity (*CONTROL_BULK_VISCOSITY) whatever the flag",
                "-", 0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER),
      parameter("ED",
                "Young's relaxation modulus of the optional rate effect; not supported, must be 0 "
                "(blank)",
                "stress", 0.0, {0.0, 0.0}),
      parameter("BETA1", "Decay constant of the optional rate effect; not supported, must be 0 (blank)",
                "1/time", 0.0, {0.0, 0.0}),
      parameter("KCON",
                "Stiffness coefficient for contact; stored for the contact code, no effect on the "
                "material (0: the largest slope of LCID)",
                "stress", 0.0, {0.0, no_upper_bound}),
      parameter("REF", "Reference geometry from *INITIAL_FOAM_REFERENCE_GEOMETRY; not supported, must be 0",
                "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER)};
  static constexpr std::array<talus_state_variable, n_state> state_variables = {
      talus::sdk::state_variable("largest_compression",
                                 "Largest compressive elongation 1 - lambda reached in any direction", "-",
                                 0.0, TALUS_STATE_OUTPUT),
      talus::sdk::state_variable("torn", "1 once the tension cut-off has torn the point (FAIL = 1)", "-", 0.0,
                                 TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_LOW_DENSITY_FOAM", card_fields), keyword("*MAT_057", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    if (!(props[shape] > 0.0)) {
      talus::sdk::write_message(message, capacity,
                                "SHAPE must be > 0 (the exponent of the unloading path; blank gives 1)");
      return TALUS_STATUS_INVALID_INPUT;
    }
    return TALUS_STATUS_OK;
  }

  /// The loading curve, checked: it must pass through (0, 0) so that no strain gives no stress.
  static talus::sdk::PiecewiseLinear curve_of(const talus::sdk::MaterialPoints& points) {
    talus::sdk::PiecewiseLinear curve;
    const auto id = static_cast<int64_t>(points.prop(loading_curve));
    if (!talus::sdk::fetch_curve(id, curve))
      points.fail(0, "loading curve LCID " + std::to_string(id) + " is not defined");
    double scale = 0.0;
    for (int64_t k = 0; k < curve.n; ++k) scale = std::max(scale, std::fabs(curve.y[k]));
    if (curve.n < 2 || std::fabs(curve.value(0.0)) > 1e-12 * scale)
      points.fail(0, "loading curve LCID " + std::to_string(id) +
                         " must have two points or more and give zero stress at zero strain");
    return curve;
  }

  /// The largest slope of the compressive part of the curve (x >= 0), extrapolation included.
  static double largest_slope(const talus::sdk::PiecewiseLinear& curve) {
    double slope = 0.0;
    for (int64_t k = 0; k + 1 < curve.n; ++k)
      if (curve.x[k + 1] > 0.0)
        slope = std::max(slope, (curve.y[k + 1] - curve.y[k]) / (curve.x[k + 1] - curve.x[k]));
    return slope;
  }

  /// Contact penalty stiffness: K = E / 3, the small-strain bulk modulus of the tension modulus E
  /// with the law's zero Poisson's ratio (talus_material_properties).
  static double contact_bulk_modulus(const double* props) {
    return talus::sdk::bulk_modulus_from_youngs_modulus(props[tension_modulus], 0.0);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density), e = points.prop(tension_modulus);
    const double cutoff = points.prop(tension_cutoff) > 0.0 ? points.prop(tension_cutoff) : HUGE_VAL;
    const double hu = points.prop(hysteretic_unloading);
    const double exponent = points.prop(shape);
    const bool tears = points.prop(fail_option) > 0.5;
    const talus::sdk::PiecewiseLinear curve = curve_of(points);
    // Wave speed. Along a principal direction d sigma_a / d ln lambda_a = lambda_a tau_a' /
    // (lambda_b lambda_c) and rho = rho0 / J, so c_a^2 = lambda_a^2 tau_a' / rho0. The tangent
    // tau' is E in tension and (h f)' = h f' + h' f in compression, where h' f <= (1 - HU) SHAPE
    // r^SHAPE max f' (f(c) <= c max f' for a curve through the origin): so tau' <= M below.
    const double modulus = std::max(e, largest_slope(curve) * (1.0 + (1.0 - hu) * exponent));
    const double reference_speed = std::sqrt(modulus / rho);
    for (int i = 0; i < points.n(); ++i) {
      Matrix f, b;
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) f[r][s] = points.deformation_gradient(r, s, i);
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) b[r][s] = f[r][0] * f[s][0] + f[r][1] * f[s][1] + f[r][2] * f[s][2];
      const auto eigen = talus::sdk::symmetric_eigen(b);
      double stretch[3];
      for (int a = 0; a < 3; ++a) stretch[a] = std::sqrt(std::max(eigen.values[a], 0.0));
      if (!(stretch[0] * stretch[1] * stretch[2] > 0.0))
        points.fail(i, "a principal stretch is zero (the element collapsed or inverted)");
      // Memory of the largest compression, then of tearing.
      double c_max = points.state_old(largest_compression, i);
      for (int a = 0; a < 3; ++a) c_max = std::max(c_max, 1.0 - stretch[a]);
      bool is_torn = points.state_old(torn, i) > 0.5;
      if (tears)
        for (int a = 0; a < 3; ++a) is_torn = is_torn || e * (stretch[a] - 1.0) > cutoff;
      points.state_new(largest_compression, i) = c_max;
      points.state_new(torn, i) = is_torn ? 1.0 : 0.0;

      double sigma[3];
      for (int a = 0; a < 3; ++a) {
        const double elongation = stretch[a] - 1.0;
        double nominal;
        if (elongation < 0.0) {
          const double compression = -elongation;
          const double ratio = std::min(compression / c_max, 1.0);
          const double factor = 1.0 - (1.0 - hu) * (1.0 - std::pow(ratio, exponent));
          nominal = -factor * curve.value(compression);
        } else {
          nominal = is_torn ? 0.0 : std::min(e * elongation, cutoff);
        }
        sigma[a] = nominal / (stretch[(a + 1) % 3] * stretch[(a + 2) % 3]);
      }
      const int rows[6] = {0, 1, 2, 0, 1, 2}, columns[6] = {0, 1, 2, 1, 2, 0};
      for (int c = 0; c < 6; ++c) {
        double value = 0.0;
        for (int a = 0; a < 3; ++a)
          value += sigma[a] * eigen.vectors[rows[c]][a] * eigen.vectors[columns[c]][a];
        points.stress_new(c, i) = value;
      }
      const double largest_stretch = std::max({stretch[0], stretch[1], stretch[2], 1.0});
      points.wave_speed(i) = reference_speed * largest_stretch;
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.low_density_foam", "1.0.0", LowDensityFoam)
