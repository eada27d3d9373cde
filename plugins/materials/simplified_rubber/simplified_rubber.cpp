// Simplified rubber by a uniaxial test curve (LS-DYNA *MAT_SIMPLIFIED_RUBBER/FOAM, type 181),
// rate-independent rubber form, on the deformation gradient.
//
// Kolling, Du Bois, Benson & Feng (2007), "A tabulated formulation of hyperelasticity with rate
// effects and damage", Comput Mech 40:885-899. A Valanis-Landel (Ogden-like) energy on the
// deviatoric principal stretches lb_a = J^(-1/3) lambda_a plus a bulk term,
//   W = sum_a w(lb_a) + K (J - 1 - ln J),
// whose derivative w' comes from the uniaxial engineering stress curve f(lambda) alone. For the
// incompressible uniaxial test f(lambda) = w'(lambda) - lambda^(-3/2) w'(lambda^(-1/2)); applied
// to itself this gives the series (Kolling et al. 2007, sec. 2)
//   w'(lambda) = sum_{k>=0} lambda^(a_k - 1) f(lambda^(a_k)),   a_k = (-1/2)^k,
// which converges like 2^-k since lambda^(a_k) -> 1 and f(1) = 0. (The remainder is
// lambda^-1 w'(1), a multiple of d ln(lambda) / d lambda, which adds the same constant to every
// principal Kirchhoff stress and drops out of the deviator, so the series is exact.) Then
//   sigma = (1/J) sum_a tau_a n_a n_a^T + K (1 - 1/J) 1,
//   tau_a = lb_a w'(lb_a) - 1/3 sum_b lb_b w'(lb_b),
// with n_a the eigenvectors of b = F F^T (talus/sdk/symmetric_eigen.hpp): stable as K / G grows,
// as ogden_rubber.
//
// The curve LC gives force against change of gauge length; f(lambda) = LC((lambda - 1) SGL) /
// (SW ST), so SGL = SW = ST = 1 reads it as engineering stress against engineering strain.
// Outside its abscissae the curve is extended along its first and last segments.
#include <talus/sdk/curve.hpp>
#include <talus/sdk/material.hpp>
#include <talus/sdk/symmetric_eigen.hpp>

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
using Matrix = std::array<std::array<double, 3>, 3>;

constexpr std::array<talus_card_field, 22> card_fields = {
    // Card 1: MID RO KM MU G SIGF REF PRTEN
    field(0, 10, "id"), field(0, 10, "density"), field(0, 10, "KM"), field(0, 10, "MU"), field(0, 10, "G"),
    field(0, 10, "SIGF"), field(0, 10, "REF"), field(0, 10, "PRTEN"),
    // Card 2: SGL SW ST LC/TBID TENSION RTYPE AVGOPT PR
    field(1, 10, "SGL"), field(1, 10, "SW"), field(1, 10, "ST"), field(1, 10, "LC"), field(1, 10, "TENSION"),
    field(1, 10, "RTYPE"), field(1, 10, "AVGOPT"), field(1, 10, "PR"),
    // Card 3 (optional): LCUNLD HU SHAPE STOL VISCO HISOUT
    field(2, 10, "LCUNLD"), field(2, 10, "HU"), field(2, 10, "SHAPE"), field(2, 10, "STOL"),
    field(2, 10, "VISCO"), field(2, 10, "HISOUT")};

/// The uniaxial engineering stress f(lambda) of the test curve, and w'(lambda) by the series.
struct UniaxialCurve {
  talus::sdk::PiecewiseLinear points;
  double gauge_length = 1.0, area = 1.0;

  /// f(lambda) and its slope df/dlambda (the right slope at a point of the curve).
  void stress_and_slope(double stretch, double& stress, double& slope) const {
    const double x = (stretch - 1.0) * gauge_length;
    if (x < points.x[0]) {  // extend the first segment (PiecewiseLinear would hold the first value)
      const double first_slope = (points.y[1] - points.y[0]) / (points.x[1] - points.x[0]);
      stress = (points.y[0] + first_slope * (x - points.x[0])) / area;
      slope = first_slope * gauge_length / area;
    } else {
      stress = points.value(x) / area;
      slope = points.slope(x) * gauge_length / area;
    }
  }
  double stress(double stretch) const {
    double value, slope;
    stress_and_slope(stretch, value, slope);
    return value;
  }
  /// g(lambda) = lambda w'(lambda) = sum_k mu_k f(mu_k), mu_k = lambda^a_k, the principal Kirchhoff
  /// stress before the deviator, and its slope dg/dln(lambda) = sum_k a_k mu_k (f(mu_k) + mu_k
  /// f'(mu_k)) from the same terms. Summed until |a_k ln lambda| < 1e-14: the rest of the series
  /// is at most twice the last term.
  void kirchhoff(double stretch, double& g, double& slope) const {
    const double log_stretch = std::log(stretch);
    g = slope = 0.0;
    double a = 1.0;
    for (int k = 0; k < 200; ++k, a *= -0.5) {
      const double power = std::exp(a * log_stretch);
      double f, f_slope;
      stress_and_slope(power, f, f_slope);
      g += power * f;
      slope += a * power * (f + power * f_slope);
      if (std::fabs(a * log_stretch) < 1e-14) break;
    }
  }
};

struct SimplifiedRubber {
  static constexpr const char* name = "simplified_rubber";
  static constexpr const char* doc =
      "Simplified rubber (LS-DYNA *MAT_181, rubber form, one curve): Valanis-Landel energy on the "
      "deviatoric stretches whose w' is the Kolling et al. (2007) series of the uniaxial test curve, "
      "plus K (J - 1 - ln J).";
  enum Parameter {
    density = 0,
    bulk_modulus,
    damping,
    frictional_modulus,
    frictional_limit,
    reference_geometry,
    shell_poisson_ratio,
    gauge_length,
    gauge_width,
    gauge_thickness,
    test_curve,
    tension_option,
    rate_type,
    rate_averaging,
    foam_poisson_ratio,
    unloading_curve,
    hysteretic_unloading,
    unloading_shape,
    stability_tolerance,
    viscoelastic_flag,
    history_output,
    n_parameters
  };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      required_parameter("KM", "Linear bulk modulus K of the term K (J - 1 - ln J)", "stress",
                         {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      parameter("MU", "Damping coefficient; damping is not supported, must be 0 (LS-DYNA's default is 0.1)",
                "-", 0.0, {0.0, 0.0}),
      parameter("G", "Shear modulus of the frictional damping; not supported, must be 0", "stress", 0.0,
                {0.0, 0.0}),
      parameter("SIGF", "Limit stress of the frictional damping; not supported, must be 0", "stress", 0.0,
                {0.0, 0.0}),
      parameter("REF", "Reference geometry from *INITIAL_FOAM_REFERENCE_GEOMETRY; not supported, must be 0",
                "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
      parameter("PRTEN", "Tensile Poisson's ratio for shells; shells are not supported, must be 0", "-", 0.0,
                {0.0, 0.0}),
      parameter("SGL", "Specimen gauge length (the curve's abscissa divided by SGL is the strain)", "length",
                1.0, {0.0, no_upper_bound}),
      parameter("SW", "Specimen width (SW ST divides the curve's force into stress)", "length", 1.0,
                {0.0, no_upper_bound}),
      parameter("ST", "Specimen thickness", "length", 1.0, {0.0, no_upper_bound}),
      required_parameter("LC",
                         "Load curve of force against change in gauge length, through (0, 0), covering "
                         "tension and compression (tables of curves by strain rate are not supported)",
                         "curve", {1.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      parameter("TENSION", "Rate effect option of a table (-1, 0, 1); without effect with one curve", "-",
                0.0, {-1.0, 1.0}, TALUS_PARAMETER_INTEGER),
      parameter("RTYPE", "Strain rate type of a table (0 true, 1 engineering); without effect with one curve",
                "-", 0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER),
      parameter("AVGOPT", "Strain rate averaging of a table; without effect with one curve", "-", 0.0),
      parameter("PR",
                "Poisson's ratio of the foam formulation (PR != 0 selects it); the foam formulation is "
                "not supported, must be 0",
                "-", 0.0, {0.0, 0.0}),
      parameter("LCUNLD", "Unloading curve; hysteresis is not supported, must be 0", "curve", 0.0, {0.0, 0.0},
                TALUS_PARAMETER_INTEGER),
      parameter("HU", "Hysteretic unloading factor; hysteresis is not supported, must be 1 (no dissipation)",
                "-", 1.0, {1.0, 1.0}),
      parameter("SHAPE", "Shape factor of unloading; used only with HU < 1, so without effect", "-", 0.0),
      parameter("STOL", "Tolerance of the stability check of the curve; not supported, must be 0", "-", 0.0,
                {0.0, 0.0}),
      parameter("VISCO", "Viscoelastic flag; viscoelasticity is not supported, must be 0", "-", 0.0,
                {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
      parameter("HISOUT", "History output flag; without effect", "-", 0.0)};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_SIMPLIFIED_RUBBER/FOAM", card_fields), keyword("*MAT_181", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_DEFORMATION_GRADIENT;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    if (!(props[gauge_length] > 0.0 && props[gauge_width] > 0.0 && props[gauge_thickness] > 0.0)) {
      talus::sdk::write_message(message, capacity, "SGL, SW and ST must all be > 0");
      return TALUS_STATUS_INVALID_INPUT;
    }
    if (!(props[bulk_modulus] > 0.0)) {
      talus::sdk::write_message(message, capacity, "KM must be > 0");
      return TALUS_STATUS_INVALID_INPUT;
    }
    return TALUS_STATUS_OK;
  }

  static UniaxialCurve curve_of(const talus::sdk::MaterialPoints& points) {
    UniaxialCurve curve;
    const auto id = static_cast<int64_t>(points.prop(test_curve));
    if (!talus::sdk::fetch_curve(id, curve.points))
      points.fail(0, "test curve LC " + std::to_string(id) + " is not defined");
    if (curve.points.n < 2)
      points.fail(0, "test curve LC " + std::to_string(id) + " needs two points or more");
    curve.gauge_length = points.prop(gauge_length);
    curve.area = points.prop(gauge_width) * points.prop(gauge_thickness);
    double scale = 0.0;
    for (int64_t k = 0; k < curve.points.n; ++k) scale = std::max(scale, std::fabs(curve.points.y[k]));
    if (std::fabs(curve.stress(1.0)) * curve.area > 1e-12 * scale)
      points.fail(0, "test curve LC " + std::to_string(id) + " must give zero force at zero elongation");
    return curve;
  }

  /// Contact penalty stiffness: the bulk modulus KM (talus_material_properties).
  static double contact_bulk_modulus(const double* props) { return props[bulk_modulus]; }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density), k = points.prop(bulk_modulus);
    const UniaxialCurve curve = curve_of(points);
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
      double g[3], largest_tangent = 0.0, largest_kirchhoff = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double stretch = std::sqrt(std::max(eigen.values[a], 1e-300));
        double tangent;  // d g / d ln(lambda): the deviatoric stiffness along direction a
        curve.kirchhoff(stretch, g[a], tangent);
        largest_tangent = std::max(largest_tangent, std::fabs(tangent));
      }
      const double mean = (g[0] + g[1] + g[2]) / 3.0;
      double tau[3];
      for (int a = 0; a < 3; ++a) {
        tau[a] = g[a] - mean;
        largest_kirchhoff = std::max(largest_kirchhoff, std::fabs(tau[a]));
      }
      const double pressure_term = k * (1.0 - 1.0 / j);
      const int rows[6] = {0, 1, 2, 0, 1, 2}, columns[6] = {0, 1, 2, 1, 2, 0};
      for (int c = 0; c < 6; ++c) {
        double value = 0.0;
        for (int a = 0; a < 3; ++a)
          value += tau[a] * eigen.vectors[rows[c]][a] * eigen.vectors[columns[c]][a];
        points.stress_new(c, i) = value / j + (c < 3 ? pressure_term : 0.0);
      }
      // Longitudinal modulus along a principal direction, per current volume: K / J from the bulk
      // term and at most (4/9 + 2/9) max|dg/dln lambda| + |tau| / J from the deviator; twice the
      // deviatoric part covers the kinks of a piecewise linear curve (dg/dln lambda is the right
      // slope there, a secant across a kink may be steeper). rho = rho0 / J.
      const double modulus_times_j = k + 2.0 * (largest_tangent + largest_kirchhoff);
      points.wave_speed(i) = std::sqrt(modulus_times_j / rho);
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.simplified_rubber", "1.0.0", SimplifiedRubber)
