// Loading good and deliberately broken plugins (built in this folder, see CMakeLists.txt) with
// talus::PluginRegistry::load(): every outcome has its status and a message that names the
// library and says the specific reason; a refused plugin leaves nothing registered; and a
// material that throws inside its update stops the run with an error instead of a crash.
#include <test_support.hpp>

#include <talus/deck_builder.hpp>
#include <talus/error.hpp>
#include <talus/keyword_reader.hpp>
#include <talus/plugin_host.hpp>
#include <talus/solver.hpp>

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace talus {

// Lets gtest print load statuses by name in failure messages.
void PrintTo(LoadStatus status, std::ostream* stream) {
  *stream << to_string(status);
}

}  // namespace talus

namespace {

using talus::LoadResult;
using talus::LoadStatus;
using talus::PluginRegistry;
using talus::testing::card;
using talus::testing::number;

const std::filesystem::path test_plugin_directory{TALUS_TEST_PLUGIN_DIRECTORY};

/// The library file of a test plugin module built by this folder's CMakeLists.txt.
std::filesystem::path test_plugin(const std::string& module_name) {
  return test_plugin_directory / ("lib" + module_name + ".so");
}

::testing::AssertionResult contains(const std::string& text, const std::string& fragment) {
  if (text.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << fragment << "\" is not in \"" << text << "\"";
}

std::string abi_version(unsigned major, unsigned minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

/// A unit-cube hex8 element (part 1, section 1 ELFORM 1, material 1) with the given material
/// keyword block, run to `end_time` ms.
std::string one_element_deck(const std::string& material_cards, double end_time) {
  const talus::testing::BoxMesh mesh;
  return "*KEYWORD\n*PART\none element\n" + card({"1", "1", "1"}) + "*SECTION_SOLID\n" + card({"1", "1"}) +
         material_cards + "*CONTROL_TERMINATION\n" + card({number(end_time)}) + mesh.cards() + "*END\n";
}

talus::Model model_of(const std::string& deck_text, const PluginRegistry& registry) {
  return talus::build_model(talus::parse_deck_text(deck_text, "one_element.k"), registry, "one_element.k");
}

// -------------------------------------------------------------------------------------------
// Plugins refused on their own, without any other plugin loaded.

struct RefusedPlugin {
  std::string case_name;
  std::filesystem::path library;
  LoadStatus status;
  std::vector<std::string> reasons;  ///< fragments the message must contain besides the path
};

std::ostream& operator<<(std::ostream& stream, const RefusedPlugin& plugin) {
  return stream << plugin.case_name;
}

class RefusedPluginTest : public ::testing::TestWithParam<RefusedPlugin> {};

TEST_P(RefusedPluginTest, StatusAndMessageNameTheLibraryAndTheReason) {
  const RefusedPlugin& expected = GetParam();
  PluginRegistry registry;
  const LoadResult result = registry.load(expected.library);
  EXPECT_EQ(result.status, expected.status) << result.message;
  EXPECT_EQ(result.path, expected.library);
  EXPECT_TRUE(contains(result.message, expected.library.string()));
  for (const std::string& reason : expected.reasons) EXPECT_TRUE(contains(result.message, reason));

  // Nothing of the refused plugin is registered...
  EXPECT_TRUE(registry.materials().empty());
  EXPECT_TRUE(registry.elements().empty());
  EXPECT_TRUE(registry.claimed_keywords().empty());
  // ...and the registry stays usable: a good plugin loads after the refusal, alone.
  const LoadResult good = registry.load(test_plugin("talus_test_good_material"));
  ASSERT_EQ(good.status, LoadStatus::ok) << good.message;
  ASSERT_EQ(registry.materials().size(), 1u);
  EXPECT_STREQ(registry.materials().front().kind->name, "test_good_material");
}

INSTANTIATE_TEST_SUITE_P(
    PluginLoading, RefusedPluginTest,
    ::testing::Values(
        RefusedPlugin{
            "not_found", test_plugin("talus_test_does_not_exist"), LoadStatus::not_found, {"does not exist"}},
        // A folder is not a library file; only the status and the path are checked, the
        // loader words it like a missing file.
        RefusedPlugin{"folder_instead_of_library", test_plugin_directory, LoadStatus::not_found, {}},
        RefusedPlugin{"no_entry",
                      test_plugin("talus_test_no_entry"),
                      LoadStatus::no_entry,
                      {"does not export " TALUS_PLUGIN_ENTRY_SYMBOL}},
        // ABI_MISMATCH messages give both versions, "2.0" for the plugin and "1.0" for the host.
        RefusedPlugin{"abi_major_mismatch",
                      test_plugin("talus_test_abi_major_mismatch"),
                      LoadStatus::abi_mismatch,
                      {"built for Talus ABI " + abi_version(TALUS_ABI_VERSION_MAJOR + 1, 0),
                       "host speaks ABI " + abi_version(TALUS_ABI_VERSION_MAJOR, TALUS_ABI_VERSION_MINOR)}},
        RefusedPlugin{
            "abi_minor_newer",
            test_plugin("talus_test_abi_minor_newer"),
            LoadStatus::abi_mismatch,
            {"built for Talus ABI " + abi_version(TALUS_ABI_VERSION_MAJOR, TALUS_ABI_VERSION_MINOR + 1),
             "host speaks ABI " + abi_version(TALUS_ABI_VERSION_MAJOR, TALUS_ABI_VERSION_MINOR)}},
        RefusedPlugin{"init_failure",
                      test_plugin("talus_test_init_failure"),
                      LoadStatus::init_failed,
                      {"org.talus.tests.init_failure", "refused to initialise",
                       "deliberate test failure: the calibration table is missing"}},
        RefusedPlugin{"init_throws",
                      test_plugin("talus_test_init_throws"),
                      LoadStatus::init_failed,
                      {"org.talus.tests.init_throws", "refused to initialise",
                       "deliberate test exception: no licence file"}},
        RefusedPlugin{"parameter_without_doc",
                      test_plugin("talus_test_parameter_without_doc"),
                      LoadStatus::invalid_descriptor,
                      {"invalid descriptor", "material kind 'test_parameter_without_doc'",
                       "parameter 'shear_modulus' has no doc string"}},
        // ABI 1.3's contract: a material kind of solids gives its density by the name "density".
        RefusedPlugin{"abi_1_3_without_density",
                      test_plugin("talus_test_abi_1_3_without_density"),
                      LoadStatus::invalid_descriptor,
                      {"invalid descriptor", "material kind 'test_abi_1_3_linear'",
                       "no 'density' parameter (an ABI 1.3 or older kind states its density by it)"}},
        // A dimension is checked at load, not first when a deck converts units.
        RefusedPlugin{"unknown_dimension",
                      test_plugin("talus_test_unknown_dimension"),
                      LoadStatus::invalid_descriptor,
                      {"invalid descriptor", "material kind 'test_unknown_dimension'",
                       "parameter 'bulk_modulus' has dimension 'stres', which is not one the core knows"}},
        // ABI 1.2: a TALUS_STATE_TENSOR variable needs five more after it.
        RefusedPlugin{"truncated_tensor_state",
                      test_plugin("talus_test_truncated_tensor_state"),
                      LoadStatus::invalid_descriptor,
                      {"invalid descriptor", "material kind 'test_truncated_tensor_state'",
                       "state variable 'back_stress_xx' is flagged as the first of a tensor's six components",
                       "only 3 state variables are left"}},
        // ABI 1.4: a material kind states its density and contact modulus through `properties`.
        RefusedPlugin{"missing_properties",
                      test_plugin("talus_test_missing_properties"),
                      LoadStatus::invalid_descriptor,
                      {"invalid descriptor", "material kind 'test_missing_properties'",
                       "no properties function (required from ABI 1.4"}}),
    // (Not named `info`: INSTANTIATE_TEST_SUITE_P has a parameter of that name, -Wshadow.)
    [](const ::testing::TestParamInfo<RefusedPlugin>& parameter) { return parameter.param.case_name; });

TEST(PluginLoading, StatusNamesAreTheArchitectureNames) {
  EXPECT_STREQ(talus::to_string(LoadStatus::ok), "OK");
  EXPECT_STREQ(talus::to_string(LoadStatus::not_found), "NOT_FOUND");
  EXPECT_STREQ(talus::to_string(LoadStatus::dlopen_failed), "DLOPEN_FAILED");
  EXPECT_STREQ(talus::to_string(LoadStatus::no_entry), "NO_ENTRY");
  EXPECT_STREQ(talus::to_string(LoadStatus::abi_mismatch), "ABI_MISMATCH");
  EXPECT_STREQ(talus::to_string(LoadStatus::init_failed), "INIT_FAILED");
  EXPECT_STREQ(talus::to_string(LoadStatus::invalid_descriptor), "INVALID_DESCRIPTOR");
  EXPECT_STREQ(talus::to_string(LoadStatus::duplicate_name), "DUPLICATE_NAME");
}

TEST(PluginLoading, TextFileNamedLikeALibraryIsDlopenFailedWithTheDlerrorText) {
  const talus::testing::TemporaryFolder folder("plugin_loading_garbage");
  const std::filesystem::path library = folder / "libgarbage.so";
  talus::testing::write_text(library, "This is a text file, not a shared library.\n");

  // What the dynamic loader itself says about this file, to compare with the message.
  dlerror();
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_EQ(handle, nullptr) << "dlopen accepted a text file";
  const char* reason = dlerror();
  ASSERT_NE(reason, nullptr);
  const std::string dlopen_reason = reason;

  PluginRegistry registry;
  const LoadResult result = registry.load(library);
  EXPECT_EQ(result.status, LoadStatus::dlopen_failed) << result.message;
  EXPECT_TRUE(contains(result.message, library.string()));
  EXPECT_TRUE(contains(result.message, dlopen_reason));
  EXPECT_TRUE(registry.materials().empty());
  EXPECT_TRUE(registry.elements().empty());
}

// -------------------------------------------------------------------------------------------
// The good plugin.

TEST(PluginLoading, GoodPluginLoadsAndItsKindIsFoundByKeyword) {
  const std::filesystem::path library = test_plugin("talus_test_good_material");
  PluginRegistry registry;
  const LoadResult result = registry.load(library);
  ASSERT_EQ(result.status, LoadStatus::ok) << result.message;
  EXPECT_TRUE(contains(result.message, library.string()));
  EXPECT_TRUE(contains(result.message, "org.talus.tests.good_material 1.2.3"));

  const talus::MaterialKindEntry* entry = registry.find_material_by_keyword("*MAT_TEST_GOOD");
  ASSERT_NE(entry, nullptr);
  EXPECT_STREQ(entry->kind->name, "test_good_material");
  EXPECT_EQ(entry->origin.plugin_id, "org.talus.tests.good_material");
  EXPECT_EQ(entry->origin.plugin_version, "1.2.3");
  EXPECT_EQ(entry->origin.library, library);
  EXPECT_FALSE(entry->origin.build_tag.empty());
  // Keywords are case-insensitive, as in LS-DYNA decks.
  EXPECT_EQ(registry.find_material_by_keyword("*mat_test_good"), entry);
  EXPECT_EQ(registry.find_material("test_good_material"), entry);
  EXPECT_EQ(registry.origin_of(entry->kind), entry);
  EXPECT_EQ(registry.find_material_by_keyword("*MAT_ELASTIC"), nullptr);
  const std::vector<std::string> keywords = registry.claimed_keywords();
  EXPECT_EQ(keywords, std::vector<std::string>{"*MAT_TEST_GOOD"});
}

TEST(PluginLoading, GoodPluginKindIsReadFromItsCardAndRuns) {
  const auto registry = talus::testing::builtin_registry();
  const LoadResult result = registry->load(test_plugin("talus_test_good_material"));
  ASSERT_EQ(result.status, LoadStatus::ok) << result.message;

  const talus::Model model =
      model_of(one_element_deck("*MAT_TEST_GOOD\n" + card({"1", "1e-06", "0.01", "0.001"}), 1e-3), *registry);
  const talus::MaterialDefinition& material = model.materials.at(1);
  EXPECT_EQ(material.kind, registry->find_material("test_good_material")->kind);
  EXPECT_EQ(material.props, (std::vector<double>{1e-6, 0.01, 0.001}));

  talus::Solver solver(model, *registry, talus::RunOptions{});
  const talus::RunSummary summary = solver.run();
  EXPECT_EQ(summary.termination, "normal") << summary.reason;
  EXPECT_GT(summary.cycles, 0);
  const auto used = std::find_if(summary.kinds.begin(), summary.kinds.end(), [](const auto& kind) {
    return kind.family == "material" && kind.name == "test_good_material";
  });
  ASSERT_NE(used, summary.kinds.end());
  EXPECT_EQ(used->origin.plugin_id, "org.talus.tests.good_material");
}

// Requirement (ABI policy, docs/plugin_guide.md): a plugin built against the previous minor
// version loads and runs, and keeps the contract of its version. The plugin is plain C against
// the frozen 1.3 header (no `properties` in its kinds), with two kinds, so that the second is read
// at the plugin's own stride. Its density is its parameter "density", as 1.3 had it; its contact
// bulk modulus comes by the names 1.3 knew: E and nu give E / (3 (1 - 2 nu)), and moduli named
// otherwise give none, so contact on them is refused naming the kind (it never ran in 1.3 either).
TEST(PluginLoading, PluginBuiltAgainstThePreviousMinorVersionLoadsAndRuns) {
  const auto registry = talus::testing::builtin_registry();
  const LoadResult result = registry->load(test_plugin("talus_test_abi_1_3_material"));
  ASSERT_EQ(result.status, LoadStatus::ok) << result.message;
  const auto* young_kind = registry->find_material("test_abi_1_3_young");
  ASSERT_NE(young_kind, nullptr);
  EXPECT_EQ(young_kind->kind->n_parameters, 3u);
  EXPECT_STREQ(young_kind->kind->parameters[1].name, "E");
  EXPECT_EQ(young_kind->kind->properties, nullptr);  // the host zero-extends a 1.3 kind

  const std::string bulk_cards = "*MAT_TEST_ABI_1_3\n" + card({"1", "1e-06", "0.01", "0.001"});
  const talus::Model model = model_of(one_element_deck(bulk_cards, 1e-3), *registry);
  const talus::MaterialDefinition& material = model.materials.at(1);
  EXPECT_EQ(material.kind->properties, nullptr);
  EXPECT_EQ(material.density(), 1e-6);
  EXPECT_EQ(material.properties().contact_bulk_modulus, 0.0);
  {  // one solver at a time per registry
    talus::Solver solver(model, *registry, talus::RunOptions{});
    const talus::RunSummary summary = solver.run();
    EXPECT_EQ(summary.termination, "normal") << summary.reason;
    EXPECT_GT(summary.cycles, 0);
  }

  const std::string contact_cards =
      "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n" + card({"0"}) + card({"0"}) + card({"1", "1"});
  std::string message;
  try {
    const talus::Model with_contact = model_of(one_element_deck(bulk_cards + contact_cards, 1e-3), *registry);
    talus::Solver contact_solver(with_contact, *registry, talus::RunOptions{});
  } catch (const talus::InputError& error) {
    message = error.what();
  }
  EXPECT_TRUE(
      contains(message, "kind 'test_abi_1_3_linear') states no bulk modulus for the penalty stiffness"));
  EXPECT_TRUE(contains(message, "built against ABI 1.3 or older"));

  // The kind in E and nu: the 1.3 rule gives 0.01 / (3 (1 - 0.6)), and its contact runs.
  const std::string young_cards = "*MAT_TEST_ABI_1_3_YOUNG\n" + card({"1", "1e-06", "0.01", "0.3"});
  const talus::Model young_model = model_of(one_element_deck(young_cards + contact_cards, 1e-3), *registry);
  EXPECT_DOUBLE_EQ(young_model.materials.at(1).properties().contact_bulk_modulus, 0.01 / (3.0 * (1.0 - 0.6)));
  talus::Solver young_solver(young_model, *registry, talus::RunOptions{});
  const talus::RunSummary young_summary = young_solver.run();
  EXPECT_EQ(young_summary.termination, "normal") << young_summary.reason;
}

// -------------------------------------------------------------------------------------------
// Duplicates: against the built-in plugins, and the same plugin id from a second file.

TEST(PluginLoading, KindNamedLikeABuiltinIsDuplicateNameAndRegistersNothing) {
  const auto registry = talus::testing::builtin_registry();
  const talus::MaterialKindEntry* builtin_elastic = registry->find_material("elastic");
  ASSERT_NE(builtin_elastic, nullptr);
  ASSERT_EQ(builtin_elastic->origin.plugin_id, "org.talus.materials.elastic");
  const size_t builtin_materials = registry->materials().size();
  const size_t builtin_elements = registry->elements().size();

  const std::filesystem::path library = test_plugin("talus_test_duplicate_kind_name");
  const LoadResult result = registry->load(library);
  EXPECT_EQ(result.status, LoadStatus::duplicate_name) << result.message;
  EXPECT_TRUE(contains(result.message, library.string()));
  EXPECT_TRUE(contains(result.message, "material kind 'elastic'"));
  EXPECT_TRUE(contains(result.message, "org.talus.materials.elastic"));
  EXPECT_TRUE(contains(result.message, builtin_elastic->origin.library.string()));

  EXPECT_EQ(registry->materials().size(), builtin_materials);
  EXPECT_EQ(registry->elements().size(), builtin_elements);
  EXPECT_EQ(registry->find_material("elastic")->origin.plugin_id, "org.talus.materials.elastic");
  // The kind declared before the clash is not registered either.
  EXPECT_EQ(registry->find_material("test_duplicate_companion"), nullptr);
  EXPECT_EQ(registry->find_material_by_keyword("*MAT_TEST_DUPLICATE_COMPANION"), nullptr);
  EXPECT_EQ(registry->find_material_by_keyword("*MAT_TEST_DUPLICATE_ELASTIC"), nullptr);
}

TEST(PluginLoading, KeywordClaimedByABuiltinIsDuplicateNameAndRegistersNothing) {
  const auto registry = talus::testing::builtin_registry();
  const size_t builtin_materials = registry->materials().size();

  const std::filesystem::path library = test_plugin("talus_test_duplicate_keyword");
  const LoadResult result = registry->load(library);
  EXPECT_EQ(result.status, LoadStatus::duplicate_name) << result.message;
  EXPECT_TRUE(contains(result.message, library.string()));
  // The plugin spells it "*Mat_Elastic": the clash is found regardless of case.
  EXPECT_TRUE(contains(result.message, "keyword *Mat_Elastic"));
  EXPECT_TRUE(contains(result.message, "test_duplicate_keyword_material"));
  EXPECT_TRUE(contains(result.message, "org.talus.materials.elastic"));

  EXPECT_EQ(registry->materials().size(), builtin_materials);
  ASSERT_NE(registry->find_material_by_keyword("*MAT_ELASTIC"), nullptr);
  EXPECT_STREQ(registry->find_material_by_keyword("*MAT_ELASTIC")->kind->name, "elastic");
  EXPECT_EQ(registry->find_material("test_duplicate_keyword_material"), nullptr);
  EXPECT_EQ(registry->find_material_by_keyword("*MAT_TEST_DUPLICATE_KEYWORD"), nullptr);
}

TEST(PluginLoading, SamePluginIdFromASecondFileIsDuplicateName) {
  const std::filesystem::path original = test_plugin("talus_test_good_material");
  const talus::testing::TemporaryFolder folder("plugin_loading_copy");
  const std::filesystem::path copy = folder / "libtalus_test_good_material_copy.so";
  std::filesystem::copy_file(original, copy);

  PluginRegistry registry;
  const LoadResult first = registry.load(original);
  ASSERT_EQ(first.status, LoadStatus::ok) << first.message;
  const LoadResult second = registry.load(copy);
  EXPECT_EQ(second.status, LoadStatus::duplicate_name) << second.message;
  EXPECT_TRUE(contains(second.message, copy.string()));
  EXPECT_TRUE(contains(second.message, "'org.talus.tests.good_material'"));
  EXPECT_TRUE(contains(second.message, "already loaded from " + original.string()));
  ASSERT_EQ(registry.materials().size(), 1u);
  EXPECT_EQ(registry.materials().front().origin.library, original);
}

// -------------------------------------------------------------------------------------------
// A material that throws inside Law::update.

/// The error a run of `model` stops with. The Solver constructor already computes the forces
/// at t = 0 and may throw RunError from there; later failures end run() with termination
/// "error". Either is accepted; any other exception fails the test.
std::string error_of_run(const talus::Model& model, const PluginRegistry& registry) {
  try {
    talus::Solver solver(model, registry, talus::RunOptions{});
    const talus::RunSummary summary = solver.run();
    EXPECT_EQ(summary.termination, "error") << "the run did not stop at the material's failure";
    return summary.reason;
  } catch (const talus::RunError& error) {
    return error.what();
  }
}

class ThrowingMaterialTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registry_ = talus::testing::builtin_registry();
    const LoadResult result = registry_->load(test_plugin("talus_test_throwing_material"));
    ASSERT_EQ(result.status, LoadStatus::ok) << result.message;
  }

  /// A one-element deck of the throwing material: RO K G, then when and what it throws.
  static std::string deck(double failure_time, bool non_standard_exception, double end_time) {
    return one_element_deck(
        "*MAT_TEST_THROWING\n" +
            card({"1", "1e-06", "0.01", "0.001", number(failure_time), non_standard_exception ? "1" : "0"}),
        end_time);
  }

  /// The block failure names the part, the element kind and the material kind. It does not
  /// name an element: a material reports one status for its whole block, so the element kind
  /// has no element to point at (failed_item stays -1).
  static void expect_names_the_block(const std::string& error) {
    EXPECT_TRUE(contains(error, "part 1"));
    EXPECT_TRUE(contains(error, "element kind hex8"));
    EXPECT_TRUE(contains(error, "material 1 test_throwing_material"));
    EXPECT_TRUE(contains(error, "material 'test_throwing_material'"));
  }

  std::unique_ptr<PluginRegistry> registry_;
};

TEST_F(ThrowingMaterialTest, StandardExceptionAtTheFirstForceComputationBecomesARunError) {
  const talus::Model model = model_of(deck(0.0, false, 1e-3), *registry_);
  const std::string error = error_of_run(model, *registry_);
  EXPECT_TRUE(contains(error, "deliberate test failure inside Law::update"));
  expect_names_the_block(error);
}

TEST_F(ThrowingMaterialTest, StandardExceptionDuringTheRunEndsItWithAnErrorSummary) {
  // The time step (about 8e-3 ms for this material and a 1 mm element) is longer than the
  // run, so the single cycle ends at exactly t = 1e-3 ms, after failure_time.
  const talus::Model model = model_of(deck(0.5e-3, false, 1e-3), *registry_);
  talus::Solver solver(model, *registry_, talus::RunOptions{});  // t = 0 is before failure_time
  const talus::RunSummary summary = solver.run();
  EXPECT_EQ(summary.termination, "error");
  EXPECT_TRUE(contains(summary.reason, "t = 0.001 ms"));
  EXPECT_TRUE(contains(summary.reason, "deliberate test failure inside Law::update"));
  expect_names_the_block(summary.reason);
}

TEST_F(ThrowingMaterialTest, NonStandardExceptionIsCaughtToo) {
  const talus::Model model = model_of(deck(0.0, true, 1e-3), *registry_);
  const std::string error = error_of_run(model, *registry_);
  EXPECT_TRUE(contains(error, "a non-standard exception was thrown inside the plugin"));
  expect_names_the_block(error);
}

}  // namespace
