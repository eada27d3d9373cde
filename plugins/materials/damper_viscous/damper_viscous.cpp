// Linear viscous damper (LS-DYNA *MAT_DAMPER_VISCOUS, type S02) for discrete elements:
// F = DC d(delta)/dt, the elongation rate (LS-DYNA Keyword Manual vol. II, *MAT_S02).
#include <talus/sdk/elongation.hpp>
#include <talus/sdk/material.hpp>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;

constexpr std::array<talus_card_field, 2> card_fields = {field(0, 10, "id"), field(0, 10, "DC")};

struct DamperViscous {
  static constexpr const char* name = "damper_viscous";
  static constexpr const char* doc = "Linear viscous damper (LS-DYNA *MAT_S02): F = DC d(delta)/dt.";
  static constexpr std::array<talus_parameter, 1> parameters = {
      talus::sdk::required_parameter("DC", "Damping constant: force per unit elongation rate", "damping",
                                     {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE)};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_DAMPER_VISCOUS", card_fields), keyword("*MAT_S02", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_ELONGATION;

  static void update(talus::sdk::MaterialPoints& material_points) {
    const talus::sdk::ElongationPoints points(material_points);
    const double coefficient = points.prop(0);
    for (int i = 0; i < points.n(); ++i) {
      points.set_force(i, coefficient * points.elongation_rate(i));
      points.stiffness(i) = 0.0;
      points.damping(i) = coefficient;
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.damper_viscous", "1.0.0", DamperViscous)
