// A plugin whose material kind has a parameter with an empty doc string. Every parameter must
// say what it is (the core prints the doc in errors and listings), so the loader must report
// INVALID_DESCRIPTOR naming the kind and the parameter.
#include "test_material_law.hpp"

namespace {

struct UndocumentedParameterMaterial {
  static constexpr const char* name = "test_parameter_without_doc";
  static constexpr const char* doc = "Test kind with an undocumented parameter.";
  static constexpr std::array<talus_parameter, 3> parameters = {
      talus::sdk::required_parameter("density", "Mass density in the reference configuration", "density",
                                     {0.0}),
      talus::sdk::required_parameter("bulk_modulus", "Bulk modulus K", "stress", {0.0}),
      talus::sdk::required_parameter("shear_modulus", "", "stress", {0.0})};  // the defect
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*MAT_TEST_PARAMETER_WITHOUT_DOC", talus_test::linear_card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;
  static void update(talus::sdk::MaterialPoints& points) { talus_test::linear_update(points); }
};

const talus::sdk::PluginTables& tables() {
  return talus_test::material_plugin_tables<UndocumentedParameterMaterial>();
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.tests.parameter_without_doc", "1.0.0", tables)
