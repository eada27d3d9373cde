// The null material (LS-DYNA *MAT_NULL, type 009) without an equation of state: a point that
// carries no stress at all, deviatoric or volumetric. Its uses here are contact-only surfaces
// and solids that only add mass. LS-DYNA pairs *MAT_NULL with an *EOS for fluids; Talus has no
// equations of state (a *PART with EOSID is refused by the part reader), so the pressure is zero.
//
// The wave speed is the dilatational speed of the elastic constants YM, PR when YM > 0,
// c = sqrt(E (1 - nu) / ((1 + nu)(1 - 2 nu) rho0)): LS-DYNA uses YM and PR of a null material
// for the time step and the contact stiffness. With YM = 0 the wave speed is 0: the point sets
// no time-step limit (the hex8 element accepts a zero speed).
//
// Erosion by relative volume V / V0 (TEROD in tension, CEROD in compression): the point fails
// when V / V0 > TEROD or V / V0 < CEROD, and the element's erosion policy deletes the element.
#include <talus/sdk/material.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;
using talus::sdk::no_lower_bound;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;
using talus::sdk::required_parameter;

// Card 1: MID RO PC MU TEROD CEROD YM PR
constexpr std::array<talus_card_field, 8> card_fields = {
    field(0, 10, "id"),    field(0, 10, "density"), field(0, 10, "PC"), field(0, 10, "MU"),
    field(0, 10, "TEROD"), field(0, 10, "CEROD"),   field(0, 10, "YM"), field(0, 10, "PR")};

struct NullMaterial {
  static constexpr const char* name = "null_material";
  static constexpr const char* doc =
      "Null material without an equation of state (LS-DYNA *MAT_009): zero stress, wave speed from "
      "YM and PR when given, erosion by relative volume (TEROD, CEROD).";
  enum Parameter {
    density = 0,
    pressure_cutoff,
    viscosity,
    tension_erosion,
    compression_erosion,
    youngs_modulus,
    poisson_ratio,
    n_parameters
  };
  static constexpr std::array<talus_parameter, n_parameters> parameters = {
      required_parameter("density", "Mass density in the reference configuration", "density",
                         {0.0, no_upper_bound}),
      parameter("PC",
                "Pressure cutoff (<= 0); read and without effect, since without an equation of state "
                "the pressure is always zero",
                "stress", 0.0, {no_lower_bound, 0.0}),
      parameter("MU", "Dynamic viscosity; viscous deviatoric stress is not supported, must be 0 (blank)",
                "viscosity", 0.0, {0.0, 0.0}),
      parameter("TEROD", "Relative volume V/V0 above which the point erodes (> 1); 0: no erosion in tension",
                "-", 0.0, {0.0, no_upper_bound}),
      parameter("CEROD",
                "Relative volume V/V0 below which the point erodes (in (0, 1)); 0: no erosion in "
                "compression",
                "-", 0.0, {0.0, 1.0}),
      parameter("YM", "Young's modulus for the wave speed (time step, contact stiffness); 0: no wave speed",
                "stress", 0.0, {0.0, no_upper_bound}),
      parameter("PR", "Poisson's ratio for the wave speed", "-", 0.0, {-0.999, 0.4999})};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {keyword("*MAT_NULL", card_fields),
                                                                    keyword("*MAT_009", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    auto refuse = [&](const std::string& why) {
      talus::sdk::write_message(message, capacity, why.c_str());
      return static_cast<int>(TALUS_STATUS_INVALID_INPUT);
    };
    if (props[tension_erosion] > 0.0 && !(props[tension_erosion] > 1.0))
      return refuse("TEROD = " + std::to_string(props[tension_erosion]) +
                    " must exceed 1 (a relative volume in tension) or be 0 (no erosion)");
    if (props[compression_erosion] >= 1.0)
      return refuse("CEROD = " + std::to_string(props[compression_erosion]) +
                    " must be below 1 (a relative volume in compression) or be 0 (no erosion)");
    return TALUS_STATUS_OK;
  }

  /// Contact penalty stiffness: K = YM / (3 (1 - 2 min(PR, 0.49))), the modulus LS-DYNA asks of a
  /// null material for its contact (talus_material_properties); YM = 0 leaves contact refused.
  static double contact_bulk_modulus(const double* props) {
    return talus::sdk::bulk_modulus_from_youngs_modulus(props[youngs_modulus], props[poisson_ratio]);
  }
  static void update(talus::sdk::MaterialPoints& points) {
    const double rho = points.prop(density), e = points.prop(youngs_modulus), nu = points.prop(poisson_ratio);
    const double plane_wave_modulus = e * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const double wave_speed = e > 0.0 ? std::sqrt(plane_wave_modulus / rho) : 0.0;
    const double terod = points.prop(tension_erosion), cerod = points.prop(compression_erosion);
    bool reported = false;
    for (int i = 0; i < points.n(); ++i) {
      for (int c = 0; c < 6; ++c) points.stress_new(c, i) = 0.0;
      points.wave_speed(i) = wave_speed;
      const double v = points.relative_volume(i);
      const bool eroded = (terod > 0.0 && v > terod) || (cerod > 0.0 && v < cerod);
      points.failed(i) = eroded ? 1 : 0;
      if (eroded && !reported) {
        char reason[160];
        std::snprintf(reason, sizeof(reason), "relative volume %.6g passed %s = %.6g", v,
                      v > 1.0 ? "TEROD" : "CEROD", v > 1.0 ? terod : cerod);
        talus::sdk::write_message(points.raw().message, points.raw().message_capacity, reason);
        reported = true;
      }
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.null_material", "1.0.0", NullMaterial)
