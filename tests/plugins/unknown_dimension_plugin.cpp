// A plugin whose material kind declares a parameter with a dimension the core does not know
// ("stres", misspelt). Dimensions convert units (*INCLUDE_TRANSFORM) and label outputs, so the
// loader must report INVALID_DESCRIPTOR naming the kind, the parameter and the dimension, at
// load, rather than when a deck first converts the parameter's units.
#include "test_material_law.hpp"

namespace {

struct UnknownDimensionMaterial {
  static constexpr const char* name = "test_unknown_dimension";
  static constexpr const char* doc = "Test kind with a misspelt dimension.";
  static constexpr std::array<talus_parameter, 3> parameters = {
      talus::sdk::required_parameter("density", "Mass density in the reference configuration", "density",
                                     {0.0}),
      talus::sdk::required_parameter("bulk_modulus", "Bulk modulus K", "stres", {0.0}),  // the defect
      talus::sdk::required_parameter("shear_modulus", "Shear modulus G", "stress", {0.0})};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*MAT_TEST_UNKNOWN_DIMENSION", talus_test::linear_card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;
  static void update(talus::sdk::MaterialPoints& points) { talus_test::linear_update(points); }
};

const talus::sdk::PluginTables& tables() {
  return talus_test::material_plugin_tables<UnknownDimensionMaterial>();
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.tests.unknown_dimension", "1.0.0", tables)
