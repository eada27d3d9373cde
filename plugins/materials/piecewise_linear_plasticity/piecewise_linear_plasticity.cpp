// Isotropic elastic-plastic solid with a piecewise linear (or linear) hardening curve, rate
// effects by Cowper-Symonds and failure by effective plastic strain (LS-DYNA
// *MAT_PIECEWISE_LINEAR_PLASTICITY, type 024).
//
// Hypoelastic on strain increments in the co-rotational frame the element gives. J2 plasticity
// with isotropic hardening, integrated by radial return (Simo & Hughes 1998, box 3.1): the
// elastic trial stress is returned to the yield surface along its deviator; the plastic
// multiplier solves q_trial - 3 G dgamma = k sigma_y(eps_p + dgamma), where k is the
// Cowper-Symonds factor of the equivalent strain rate of the increment (see README).
#include "../common/j2_plasticity.hpp"

#include <talus/sdk/curve.hpp>
#include <talus/sdk/material.hpp>

#include <algorithm>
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
constexpr uint32_t table_entry = TALUS_PARAMETER_ARRAY | TALUS_PARAMETER_FITTABLE;
constexpr int n_table_points = 8;

constexpr std::array<talus_card_field, 30> card_fields = {
    // Card 1: MID RO E PR SIGY ETAN FAIL TDEL
    field(0, 10, "id"), field(0, 10, "density"), field(0, 10, "E"), field(0, 10, "nu"), field(0, 10, "SIGY"),
    field(0, 10, "ETAN"), field(0, 10, "FAIL"), field(0, 10, "TDEL"),
    // Card 2: C P LCSS LCSR VP (RFILTF read past)
    field(1, 10, "C"), field(1, 10, "P"), field(1, 10, "LCSS"), field(1, 10, "LCSR"), field(1, 10, "VP"),
    field(1, 10, nullptr),
    // Cards 3 and 4: EPS1-8, ES1-8
    field(2, 10, "EPS1"), field(2, 10, "EPS2"), field(2, 10, "EPS3"), field(2, 10, "EPS4"),
    field(2, 10, "EPS5"), field(2, 10, "EPS6"), field(2, 10, "EPS7"), field(2, 10, "EPS8"),
    field(3, 10, "ES1"), field(3, 10, "ES2"), field(3, 10, "ES3"), field(3, 10, "ES4"), field(3, 10, "ES5"),
    field(3, 10, "ES6"), field(3, 10, "ES7"), field(3, 10, "ES8")};

/// The hardening law of one material: sigma_y(eps_p) and its slope.
struct Hardening {
  enum class Source { linear, table, curve } source = Source::linear;
  double initial_yield = 0.0, plastic_modulus = 0.0;  // linear
  double table_x[n_table_points] = {}, table_y[n_table_points] = {};
  talus::sdk::PiecewiseLinear points;  // table or curve

  double yield(double eps) const {
    return source == Source::linear ? initial_yield + plastic_modulus * eps : points.value(eps);
  }
  double slope(double eps) const { return source == Source::linear ? plastic_modulus : points.slope(eps); }
};

struct PiecewiseLinearPlasticity {
  static constexpr const char* name = "piecewise_linear_plasticity";
  static constexpr const char* doc =
      "Isotropic elastic-plastic solid (J2, radial return) with hardening by a curve (LCSS), an "
      "8-point table (EPS/ES) or SIGY+ETAN, Cowper-Symonds rate scaling of the yield stress and "
      "failure at an effective plastic strain (LS-DYNA *MAT_024).";
  enum Parameter {
    density = 0,
    youngs_modulus,
    poisson_ratio,
    initial_yield_stress,
    tangent_modulus,
    failure_strain,
    deletion_time_step,
    cowper_symonds_c,
    cowper_symonds_p,
    hardening_curve,
    rate_curve,
    viscoplastic,
    first_eps,
    first_es = first_eps + n_table_points,
    n_parameters = first_es + n_table_points
  };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}, fittable),
      required_parameter("E", "Young's modulus", "stress", {0.0, no_upper_bound}, fittable),
      parameter("nu", "Poisson's ratio", "-", 0.0, {-0.999, 0.4999}, fittable),
      parameter("SIGY", "Initial yield stress (unused when LCSS or the ES table is given)", "stress", 0.0,
                {0.0, no_upper_bound}, fittable),
      parameter("ETAN",
                "Tangent modulus of the stress-strain curve after yield, Et < E (unused when LCSS or "
                "the ES table is given)",
                "stress", 0.0, {0.0, no_upper_bound}, fittable),
      parameter("FAIL",
                "Effective plastic strain at which the point fails and its element is deleted; 0: no "
                "failure (negative values, a user failure routine in LS-DYNA, are refused)",
                "-", 0.0, {0.0, no_upper_bound}, fittable),
      parameter("TDEL", "Minimum time step for element deletion: not supported yet, must be 0 (blank)",
                "time", 0.0, {0.0, 0.0}),
      parameter("C", "Cowper-Symonds strain rate parameter C; 0: no rate effect", "1/time", 0.0,
                {0.0, no_upper_bound}, fittable),
      parameter("P", "Cowper-Symonds exponent P; 0: no rate effect", "-", 0.0, {0.0, no_upper_bound},
                fittable),
      parameter("LCSS",
                "Load curve of yield stress against effective plastic strain; overrides SIGY, ETAN and "
                "the table (0: none; tables of curves by strain rate are not supported)",
                "curve", 0.0, {0.0, no_upper_bound}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      parameter("LCSR", "Load curve scaling the yield stress by strain rate: not supported yet, must be 0",
                "curve", 0.0, {0.0, 0.0}, TALUS_PARAMETER_CURVE | TALUS_PARAMETER_INTEGER),
      parameter("VP", "Rate formulation: 0 scales the yield stress (the only one supported)", "-", 0.0,
                {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
      parameter("EPS1", "Effective plastic strain of table point 1", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS2", "Effective plastic strain of table point 2", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS3", "Effective plastic strain of table point 3", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS4", "Effective plastic strain of table point 4", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS5", "Effective plastic strain of table point 5", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS6", "Effective plastic strain of table point 6", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS7", "Effective plastic strain of table point 7", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("EPS8", "Effective plastic strain of table point 8", "-", 0.0, {0.0, no_upper_bound},
                table_entry),
      parameter("ES1", "Yield stress at table point 1", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES2", "Yield stress at table point 2", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES3", "Yield stress at table point 3", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES4", "Yield stress at table point 4", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES5", "Yield stress at table point 5", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES6", "Yield stress at table point 6", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES7", "Yield stress at table point 7", "stress", 0.0, {0.0, no_upper_bound}, table_entry),
      parameter("ES8", "Yield stress at table point 8", "stress", 0.0, {0.0, no_upper_bound}, table_entry)};
  static constexpr std::array<talus_state_variable, 1> state_variables = {talus::sdk::state_variable(
      "effective_plastic_strain", "Accumulated effective (von Mises) plastic strain", "-", 0.0,
      TALUS_STATE_OUTPUT)};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_PIECEWISE_LINEAR_PLASTICITY", card_fields), keyword("*MAT_024", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;

  /// Table points given: ES1 > 0 starts the table; it runs while EPS increases.
  static int table_length(const double* props) {
    if (!(props[first_es] > 0.0)) return 0;
    int n = 1;
    while (n < n_table_points && props[first_eps + n] > props[first_eps + n - 1]) ++n;
    return n;
  }

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    auto refuse = [&](const std::string& why) {
      talus::sdk::write_message(message, capacity, why.c_str());
      return static_cast<int>(TALUS_STATUS_INVALID_INPUT);
    };
    const bool has_curve = props[hardening_curve] > 0.0, has_table = table_length(props) > 0;
    if (!has_curve && !has_table) {
      if (!(props[initial_yield_stress] > 0.0))
        return refuse("SIGY must be > 0 when neither LCSS nor ES1 is given");
      if (!(props[tangent_modulus] < props[youngs_modulus]))
        return refuse("ETAN must be below E (the plastic modulus E*ETAN/(E-ETAN) would be infinite)");
    }
    if (has_table && table_length(props) < 2 && !has_curve)
      return refuse("the EPS/ES table needs at least two points with increasing EPS");
    if ((props[cowper_symonds_c] > 0.0) != (props[cowper_symonds_p] > 0.0))
      return refuse("give both Cowper-Symonds C and P, or neither");
    if (!(props[youngs_modulus] > 0.0)) return refuse("E must be > 0");
    return TALUS_STATUS_OK;
  }

  static void hardening(const talus::sdk::MaterialPoints& points, Hardening& law) {
    const double* props = points.raw().props;
    if (props[hardening_curve] > 0.0) {
      law.source = Hardening::Source::curve;
      const auto id = static_cast<int64_t>(props[hardening_curve]);
      if (!talus::sdk::fetch_curve(id, law.points))
        points.fail(0, "hardening curve LCSS " + std::to_string(id) + " is not defined");
    } else if (const int n = table_length(props); n > 0) {
      law.source = Hardening::Source::table;
      for (int k = 0; k < n; ++k) {
        law.table_x[k] = props[first_eps + k];
        law.table_y[k] = props[first_es + k];
      }
      law.points = {law.table_x, law.table_y, n};
    } else {
      const double e = props[youngs_modulus], et = props[tangent_modulus];
      law.initial_yield = props[initial_yield_stress];
      law.plastic_modulus = e * et / (e - et);
    }
  }

  /// Contact penalty stiffness: K = E / (3 (1 - 2 min(nu, 0.49))) (talus_material_properties).
  static double contact_bulk_modulus(const double* props) {
    return talus::sdk::bulk_modulus_from_youngs_modulus(props[youngs_modulus], props[poisson_ratio]);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density);
    const Elasticity elasticity(points.prop(youngs_modulus), points.prop(poisson_ratio));
    const double g3 = 3.0 * elasticity.shear_modulus;
    const double fail_strain = points.prop(failure_strain);
    const double c = points.prop(cowper_symonds_c), p = points.prop(cowper_symonds_p);
    Hardening law;
    hardening(points, law);
    const double wave_speed = std::sqrt(elasticity.plane_wave_modulus / rho);
    bool reported = false;
    for (int i = 0; i < points.n(); ++i) {
      points.wave_speed(i) = wave_speed;
      const double eps_old = points.state_old(0, i);
      points.failed(i) = 0;
      if (fail_strain > 0.0 && eps_old >= fail_strain) {  // failed before: carries nothing
        for (int k = 0; k < 6; ++k) points.stress_new(k, i) = 0.0;
        points.state_new(0, i) = eps_old;
        points.failed(i) = 1;
        continue;
      }
      Voigt6 old_stress{}, increment{};
      for (int k = 0; k < 6; ++k) {
        old_stress[k] = points.stress_old(k, i);
        increment[k] = points.strain_increment(k, i);
      }
      const Voigt6 trial = elasticity.trial_stress(old_stress, increment);
      Voigt6 s = deviator(trial);
      const double q = von_mises_of_deviator(s);
      const double factor = cowper_symonds_factor(equivalent_strain_rate(increment, points.dt()), c, p);
      double eps = eps_old;
      Voigt6 stress = trial;
      if (q > factor * law.yield(eps_old)) {
        // Newton on r(dg) = q - 3G dg - k sigma_y(eps + dg), kept inside the bracket
        // [0, q / 3G] where r changes sign; exact for a piecewise linear curve once the
        // right segment is found.
        double low = 0.0, high = q / g3, dg = 0.0;
        for (int iteration = 0; iteration < 60; ++iteration) {
          const double r = q - g3 * dg - factor * law.yield(eps_old + dg);
          if (std::fabs(r) <= 1e-13 * q) break;
          (r > 0.0 ? low : high) = dg;
          double next = dg + r / (g3 + factor * law.slope(eps_old + dg));
          if (!(next > low && next < high)) next = 0.5 * (low + high);
          dg = next;
        }
        eps = eps_old + dg;
        const double scale = 1.0 - g3 * dg / q;
        const double pressure = mean(trial);
        for (int k = 0; k < 3; ++k) stress[k] = scale * s[k] + pressure;
        for (int k = 3; k < 6; ++k) stress[k] = scale * s[k];
      }
      for (int k = 0; k < 6; ++k) points.stress_new(k, i) = stress[k];
      points.state_new(0, i) = eps;
      talus::plasticity::flag_failure(points, i, eps, fail_strain, "FAIL", reported);
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.piecewise_linear_plasticity", "1.0.0",
                             PiecewiseLinearPlasticity)
