// A material whose Law::update throws once the time reaches its parameter failure_time: a
// std::runtime_error, or, with non_standard_exception = 1, an int. The SDK's guarded_call must
// turn either into TALUS_STATUS_ERROR with a message, and the run must stop with an error that
// carries it; nothing may cross the C boundary or crash. Before failure_time it is the shared
// linear law. Card *MAT_TEST_THROWING: MID RO K G FAILURE_TIME NON_STANDARD_EXCEPTION.
#include "test_material_law.hpp"

#include <stdexcept>

namespace {

constexpr std::array<talus_card_field, 6> card_fields = {
    talus::sdk::field(0, 10, "id"),           talus::sdk::field(0, 10, "density"),
    talus::sdk::field(0, 10, "bulk_modulus"), talus::sdk::field(0, 10, "shear_modulus"),
    talus::sdk::field(0, 10, "failure_time"), talus::sdk::field(0, 10, "non_standard_exception")};

struct ThrowingMaterial {
  static constexpr const char* name = "test_throwing_material";
  static constexpr const char* doc =
      "Test kind: linear hypoelastic until failure_time, then update throws an exception.";
  enum Parameter { failure_time = 3, non_standard_exception = 4 };
  static constexpr std::array<talus_parameter, 5> parameters = {
      talus_test::linear_parameters[0], talus_test::linear_parameters[1], talus_test::linear_parameters[2],
      talus::sdk::parameter("failure_time", "Time from which update throws", "time", 0.0),
      talus::sdk::parameter("non_standard_exception", "1: throw an int instead of a std::runtime_error", "-",
                            0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER)};
  static constexpr std::array<talus_state_variable, 0> state_variables = {};
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*MAT_TEST_THROWING", card_fields)};
  static constexpr uint32_t kinematics = TALUS_KINEMATICS_STRAIN_INCREMENT;

  static void update(talus::sdk::MaterialPoints& points) {
    if (points.time() >= points.prop(failure_time)) {
      if (points.prop(non_standard_exception) != 0.0) throw 42;
      throw std::runtime_error("deliberate test failure inside Law::update");
    }
    talus_test::linear_update(points);
  }
};

const talus::sdk::PluginTables& tables() {
  return talus_test::material_plugin_tables<ThrowingMaterial>();
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.tests.throwing_material", "1.0.0", tables)
