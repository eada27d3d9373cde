// A plugin built against ABI 1.4 whose material kind has no `properties` function (its table
// entry is cleared after the SDK filled it). From 1.4 the core takes the density and the contact
// bulk modulus from that function only, so the loader must report INVALID_DESCRIPTOR.
#include "test_material_law.hpp"

namespace {

struct MissingPropertiesMaterial {
  static constexpr const char* name = "test_missing_properties";
  static constexpr const char* doc = "Test kind whose properties function is missing.";
  static constexpr const auto& parameters = talus_test::linear_parameters;
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*MAT_TEST_MISSING_PROPERTIES", talus_test::linear_card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;
  static void update(talus::sdk::MaterialPoints& points) { talus_test::linear_update(points); }
};

const talus::sdk::PluginTables& tables() {
  static const talus_material_kind kind = [] {
    talus_material_kind entry = talus::sdk::material_kind<MissingPropertiesMaterial>();
    entry.properties = nullptr;
    return entry;
  }();
  static const talus_material_factory factory = {sizeof(talus_material_factory), &kind, 1};
  static const talus::sdk::PluginTables plugin_tables{&factory, nullptr, nullptr, nullptr};
  return plugin_tables;
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.tests.missing_properties", "1.0.0", tables)
