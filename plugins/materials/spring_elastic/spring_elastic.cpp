// Linear elastic spring (LS-DYNA *MAT_SPRING_ELASTIC, type S01) for discrete elements:
// F = K delta, delta the elongation (LS-DYNA Keyword Manual vol. II, *MAT_S01: MID K), and a
// Talus field FFAIL, the force at failure (common/discrete_failure.hpp).
#include "common/discrete_failure.hpp"

#include <talus/sdk/elongation.hpp>
#include <talus/sdk/material.hpp>

namespace {

using talus::sdk::field;
using talus::sdk::keyword;

constexpr std::array<talus_card_field, 3> card_fields = {field(0, 10, "id"), field(0, 10, "K"),
                                                         field(0, 10, "FFAIL")};

struct SpringElastic {
  static constexpr const char* name = "spring_elastic";
  static constexpr const char* doc = "Linear elastic spring (LS-DYNA *MAT_S01): F = K delta.";
  static constexpr std::array<talus_parameter, 2> parameters = {
      talus::sdk::required_parameter("K", "Stiffness: force per unit elongation", "stiffness",
                                     {0.0, talus::sdk::no_upper_bound}, TALUS_PARAMETER_FITTABLE),
      talus::discrete::failure_force_parameter()};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 2> keywords = {
      keyword("*MAT_SPRING_ELASTIC", card_fields), keyword("*MAT_S01", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_ELONGATION;

  static void update(talus::sdk::MaterialPoints& material_points) {
    const talus::sdk::ElongationPoints points(material_points);
    const double stiffness = points.prop(0);
    for (int i = 0; i < points.n(); ++i) {
      const double force = stiffness * points.elongation(i);
      points.set_force(i, force);
      talus::discrete::check_failure_force(material_points, points, i, force, points.prop(1));
      points.stiffness(i) = stiffness;
      points.damping(i) = 0.0;
    }
  }
};

}  // namespace

TALUS_DEFINE_MATERIAL_PLUGIN("org.talus.materials.spring_elastic", "1.0.0", SpringElastic)
