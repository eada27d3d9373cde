// Requirement (issue 7, item 2, channel roles): a criterion's roles are bound to a model's
// channels through a role-binding file or directly as FILE:COLUMNS; every mistake is an
// InputError at its file and line that says what to write instead: an unknown model role (with
// the nearest one), a history file the run did not write (with the files it did), a column the
// file lacks (naming the file and its columns), an unknown criterion or role, a required role
// left unbound, a wrong number of columns, a name used twice. The study's sensors: section is
// checked as strictly.
#include "test_support.hpp"

#include <talus/channel_table.hpp>
#include <talus/injury.hpp>
#include <talus/injury_spec.hpp>
#include <talus/study_runner.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace {

using namespace talus::testing;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream stream(path);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

const char* bindings_text = R"(roles:
  gauge.elongation: "sensor_1.csv:elongation"
  knee.valgus: "angle_1.csv:angle"
  knee.typo: "sensor_1.csv:elong"
)";

/// A criteria file (the text after `injury:` `criteria:`) beside the binding file above.
struct SpecFiles {
  TemporaryFolder folder{"injury_spec"};
  std::filesystem::path spec_file;
  explicit SpecFiles(const std::string& criteria,
                     const std::string& bindings_line = "  bindings: roles.yaml\n") {
    write_text(folder / "roles.yaml", bindings_text);
    spec_file = folder / "criteria.yaml";
    write_text(spec_file, "injury:\n" + bindings_line + "  criteria:\n" + criteria);
  }
};

/// The InputError message of reading and checking a spec, with the folder cut from file names.
std::string spec_error(const std::string& criteria,
                       const std::string& bindings_line = "  bindings: roles.yaml\n") {
  SpecFiles files(criteria, bindings_line);
  try {
    const talus::InjurySpec spec = talus::read_injury_spec(files.spec_file);
    talus::check_injury_spec(spec, *builtin_registry());
  } catch (const talus::InputError& error) {
    std::string message = error.what();
    const std::string folder = files.folder.path().string() + "/";
    for (size_t at = message.find(folder); at != std::string::npos; at = message.find(folder))
      message.erase(at, folder.size());
    return message;
  }
  return "";
}

const char* rupture_head = R"(    - name: rupture
      criterion: ligament_rupture
      parameters: {initial_length: 1.0}
)";

TEST(InjuryBindings, AnUnknownModelRoleNamesTheNearestOne) {
  const std::string message =
      spec_error(std::string(rupture_head) + "      channels: {ligament.elongation: gauge.elongaton}\n");
  EXPECT_EQ(message.rfind("criteria.yaml:7:", 0), 0u) << message;  // the line of the binding
  EXPECT_NE(message.find("no model role 'gauge.elongaton' in roles.yaml; did you mean 'gauge.elongation'"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("its roles: gauge.elongation, knee.typo, knee.valgus"), std::string::npos)
      << message;
  // Without a binding file a model role cannot resolve: say how to give the channel instead.
  const std::string unbound =
      spec_error(std::string(rupture_head) + "      channels: {ligament.elongation: gauge.elongation}\n", "");
  EXPECT_NE(unbound.find("names no binding file"), std::string::npos) << unbound;
  EXPECT_NE(unbound.find("FILE:COLUMN"), std::string::npos) << unbound;
}

TEST(InjuryBindings, CriterionRoleAndColumnCountMistakesAreNamedBeforeTheRun) {
  EXPECT_NE(spec_error("    - {name: h, criterion: hicc, channels: {head.cg.acc: \"a.csv:x,y,z\"}}\n")
                .find("there is no injury criterion 'hicc'; did you mean 'hic'"),
            std::string::npos);
  EXPECT_NE(spec_error("    - {name: h, criterion: hic, channels: {head.acc: \"a.csv:x,y,z\"}}\n")
                .find("has no role 'head.acc'"),
            std::string::npos);
  EXPECT_NE(spec_error("    - {name: h, criterion: hic}\n").find("role 'head.cg.acc'"), std::string::npos);
  EXPECT_NE(spec_error("    - {name: h, criterion: hic, channels: {head.cg.acc: \"a.csv:x\"}}\n")
                .find("takes 3 column(s), one per component; 'a.csv:x' gives 1"),
            std::string::npos);
  EXPECT_NE(spec_error(std::string(rupture_head) + "      channels: {ligament.elongation: \"s.csv:e\"}\n" +
                       rupture_head + "      channels: {ligament.elongation: \"s.csv:e\"}\n")
                .find("criterion name 'rupture' is used twice"),
            std::string::npos);
  EXPECT_NE(spec_error("    - {name: h, criterion: hic, chanels: {}}\n").find("did you mean 'channels'"),
            std::string::npos);
  EXPECT_NE(
      spec_error(
          "    - {name: r, criterion: ligament_rupture, channels: {ligament.elongation: \"s.csv:e\"}}\n")
          .find("needs parameter 'initial_length'"),
      std::string::npos);
  EXPECT_NE(
      spec_error("    - {name: h, criterion: hic, channels: {head.cg.acc: \"a.csv:\"}}\n").find("no column"),
      std::string::npos);
  EXPECT_NE(spec_error("", "  bindings: missing.yaml\n").find("missing.yaml: no such file"),
            std::string::npos);
}

TEST(InjuryBindings, AMissingFileOrColumnIsThatCriterionsErrorNamingWhatTheRunWrote) {
  SpecFiles files(std::string(rupture_head) + "      channels: {ligament.elongation: gauge.elongation}\n" +
                  "    - name: missing_file\n      criterion: ligament_rupture\n" +
                  "      parameters: {initial_length: 1.0}\n" +
                  "      channels: {ligament.elongation: \"sensor_9.csv:elongation\"}\n" +
                  "    - name: missing_column\n      criterion: ligament_rupture\n" +
                  "      parameters: {initial_length: 1.0}\n" +
                  "      channels: {ligament.elongation: knee.typo}\n");
  const auto run = files.folder / "run";
  std::filesystem::create_directories(run / "histories");
  write_text(run / "histories" / "sensor_1.csv",
             "# units: t=ms, elongation=mm\nt,elongation\n0,0\n1,0.5\n2,1\n");
  const talus::InjurySpec spec = talus::read_injury_spec(files.spec_file);
  const auto registry = builtin_registry();
  talus::check_injury_spec(spec, *registry);
  const talus::InjuryRunOutcome outcome = talus::write_run_injury(spec, *registry, run);
  EXPECT_EQ(outcome.evaluated, 1u);
  ASSERT_EQ(outcome.errors.size(), 2u);
  EXPECT_NE(outcome.errors[0].find("criteria.yaml:11:"), std::string::npos) << outcome.errors[0];
  EXPECT_NE(outcome.errors[0].find("sensor_9.csv does not exist (the run wrote: sensor_1.csv)"),
            std::string::npos)
      << outcome.errors[0];
  // Through the binding file: its line, the file and the columns the file has.
  EXPECT_NE(outcome.errors[1].find("roles.yaml:4:"), std::string::npos) << outcome.errors[1];
  EXPECT_NE(
      outcome.errors[1].find("needs column 'elong', which " + (run / "histories" / "sensor_1.csv").string() +
                             " does not have (its columns: t, elongation)"),
      std::string::npos)
      << outcome.errors[1];
  // Each message names the criterion instance it belongs to (the kind alone is ambiguous).
  EXPECT_NE(outcome.errors[0].find("'missing_file'"), std::string::npos) << outcome.errors[0];
  EXPECT_NE(outcome.errors[1].find("'missing_column'"), std::string::npos) << outcome.errors[1];
  // The criteria that could be evaluated are in injury.json; the others carry their error.
  const auto json = nlohmann::json::parse(read_text(run / "injury.json"));
  // The elongation 0.5 t over l0 = 1 mm reaches the default 0.17 at t = 0.34 ms (linear data,
  // linear interpolation: rounding only).
  EXPECT_NEAR(json["criteria"]["rupture"]["results"]["rupture_time"]["value"].get<double>(), 0.34, 1e-12);
  EXPECT_EQ(json["criteria"]["rupture"]["channels"]["ligament.elongation"], "sensor_1.csv:elongation");
  EXPECT_TRUE(json["criteria"]["missing_file"]["results"].empty());
  EXPECT_EQ(json["criteria"]["missing_file"]["error"], outcome.errors[0]);
}

TEST(InjuryBindings, ChannelsFromTwoFilesShareTheSpanBothCover) {
  // The elongation sampled every 0.5 ms over [0, 3], the angle every 0.25 ms over [1, 2]: the
  // grid takes the finer interval over [1, 2], so the rupture (strain 0.17 at t = 0.34 ms in the
  // first file) is outside it and the first sample of the span already exceeds the failure strain.
  TemporaryFolder folder("injury_two_files");
  write_text(folder / "e.csv",
             "# units: t=ms, e=mm\nt,e\n0,0\n0.5,0.25\n1,0.5\n1.5,0.75\n2,1\n2.5,1.25\n3,1.5\n");
  write_text(folder / "a.csv",
             "# units: t=s, angle=deg\nt,angle\n0.001,1\n0.00125,2\n0.0015,3\n0.00175,4\n0.002,5\n");
  const talus::ChannelTable elongation = talus::read_channel_table(folder / "e.csv");
  const talus::ChannelTable angle = talus::read_channel_table(folder / "a.csv");
  const auto registry = builtin_registry();
  const talus_injury_kind& kind = *registry->find_injury("ligament_rupture")->kind;
  std::map<std::string, talus::InjuryRoleSource> sources;
  sources["ligament.elongation"] = {&elongation, {"e"}, "t", {}};
  sources["joint.angle"] = {&angle, {"angle"}, "t", {}};
  talus::InjuryOptions options;
  options.parameters = {{"initial_length", 1.0}};
  const talus::InjuryReport report = talus::evaluate_injury(kind, sources, options);
  // The angle's seconds are converted to the elongation file's milliseconds (the first role's
  // table sets the unit): the grid is 1, 1.25, ..., 2 ms, five samples.
  EXPECT_DOUBLE_EQ(report.sample_interval, 0.25);
  EXPECT_EQ(report.roles[1].file, (folder / "a.csv").string());
  for (const auto& result : report.results)
    if (result.name == "peak_elongation") {
      EXPECT_DOUBLE_EQ(result.value, 1.0);  // e at t = 2 ms, the end of the shared span
      EXPECT_DOUBLE_EQ(result.t1, 2.0);
    } else if (result.name == "rupture_time") {
      EXPECT_DOUBLE_EQ(result.value, 1.0);  // already ruptured at the span's first sample
    } else if (result.name == "angle_at_rupture") {
      EXPECT_DOUBLE_EQ(result.value, 1.0);  // the angle there: its first sample
    }
  EXPECT_EQ(report.results.size(), 5u);
  // The angle file ends at 2 ms, a full interval before the elongation's 3 ms: said, with the file,
  // its channel, where it ends and the end the other file reaches.
  ASSERT_EQ(report.warnings.size(), 1u);
  const std::string& warning = report.warnings[0];
  // By appends: g++ 12 at -O1 (the tests) warns falsely on one-line concatenations with paths.
  std::string expected = (folder / "a.csv").string();
  expected += " (role 'joint.angle': angle) ends at t = 2 ms, before the 3 ms that ";
  expected += (folder / "e.csv").string();
  expected += " reaches";
  EXPECT_NE(warning.find(expected), std::string::npos) << warning;
}

TEST(InjuryBindings, AChannelFileThatEndsEarlyIsAWarningInInjuryJson) {
  // A run whose angle file stops at 1 ms (truncated) while the elongation goes on to 2 ms: the
  // criterion is evaluated on [0, 1] ms, and the outcome and injury.json say so. Files that end
  // within one of their own sample intervals of each other (output times that do not line up)
  // are not truncated: no warning.
  SpecFiles files(std::string(rupture_head) +
                  "      channels: {ligament.elongation: \"sensor_1.csv:elongation\", joint.angle: "
                  "\"angle_1.csv:angle\"}\n");
  const auto run = files.folder / "run";
  std::filesystem::create_directories(run / "histories");
  write_text(run / "histories" / "sensor_1.csv",
             "# units: t=ms, elongation=mm\nt,elongation\n0,0\n0.5,0.25\n1,0.5\n1.5,0.75\n2,1\n");
  write_text(run / "histories" / "angle_1.csv", "# units: t=ms, angle=deg\nt,angle\n0,0\n0.5,1\n1,2\n");
  const talus::InjurySpec spec = talus::read_injury_spec(files.spec_file);
  const auto registry = builtin_registry();
  talus::check_injury_spec(spec, *registry);
  const talus::InjuryRunOutcome truncated = talus::write_run_injury(spec, *registry, run);
  EXPECT_TRUE(truncated.errors.empty());
  ASSERT_EQ(truncated.warnings.size(), 1u);
  std::string expected = "criterion 'ligament_rupture': ";
  expected += (run / "histories" / "angle_1.csv").string();
  expected += " (role 'joint.angle': angle) ends at t = 1 ms, before the 2 ms";
  EXPECT_NE(truncated.warnings[0].find(expected), std::string::npos) << truncated.warnings[0];
  EXPECT_NE(truncated.warnings[0].find("(in criterion 'rupture')"), std::string::npos)
      << truncated.warnings[0];
  const auto json = nlohmann::json::parse(read_text(run / "injury.json"));
  ASSERT_EQ(json["criteria"]["rupture"]["warnings"].size(), 1u);
  EXPECT_EQ(json["criteria"]["rupture"]["warnings"][0], truncated.warnings[0]);

  write_text(run / "histories" / "angle_1.csv",
             "# units: t=ms, angle=deg\nt,angle\n0,0\n0.6,1\n1.2,2\n1.8,3\n");  // 0.2 ms short of 2 ms
  const talus::InjuryRunOutcome aligned = talus::write_run_injury(spec, *registry, run);
  EXPECT_TRUE(aligned.errors.empty());
  EXPECT_TRUE(aligned.warnings.empty()) << aligned.warnings.front();
  EXPECT_FALSE(
      nlohmann::json::parse(read_text(run / "injury.json"))["criteria"]["rupture"].contains("warnings"));
}

/// The message of reading a study with this sensors: section on the one-element deck, whose
/// cards define a node sensor 1 when `with_card`.
std::string sensors_error(const std::string& sensors, bool with_card = false) {
  TemporaryFolder folder("study_sensors");
  BoxMesh mesh;
  write_text(
      folder / "deck.k",
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"0.01"}) + mesh.cards() +
          elastic_part_cards(1e-6, 0.2, 0.0) +
          (with_card ? "*SENSOR_DEFINE_NODE\n" + card({"1", "2", "1", "0", "", "COORD"}) : std::string()) +
          "*END\n");
  write_text(folder / "study.yaml", "deck: deck.k\nsensors:\n" + sensors);
  try {
    const talus::Study study = talus::read_study(folder / "study.yaml");
    talus::read_study_model(study, *builtin_registry());
  } catch (const talus::InputError& error) {
    std::string message = error.what();
    const std::string path = (folder / "").string();
    for (size_t at = message.find(path); at != std::string::npos; at = message.find(path))
      message.erase(at, path.size());
    return message;
  }
  return "";
}

TEST(StudySensors, MistakesAreNamedAtTheirLine) {
  EXPECT_EQ(sensors_error("  - {id: 1, kind: coordinate, node: 2, node2: 1}\n"), "");
  EXPECT_NE(sensors_error("  - {id: 1, kind: angel, nodes: [1, 2, 3]}\n").find("study.yaml:3:"),
            std::string::npos);
  EXPECT_NE(sensors_error("  - {id: 1, kind: angel, nodes: [1, 2, 3]}\n").find("did you mean 'angle'"),
            std::string::npos);
  EXPECT_NE(sensors_error("  - {id: 1, kind: angle, nodes: [1, 2]}\n").find("expected a list of 3 node ids"),
            std::string::npos);
  EXPECT_NE(sensors_error("  - {id: 1, kind: coordinate, nodes: [1, 2, 3]}\n")
                .find("a coordinate sensor does not take 'nodes'"),
            std::string::npos);
  EXPECT_NE(sensors_error("  - {id: 1, kind: coordinate}\n").find("needs 'node:'"), std::string::npos);
  EXPECT_NE(sensors_error("  - {id: 4, kind: element, element: 1, quantity: STRAIN, component: VM}\n")
                .find("'VM' is not supported for STRAIN"),
            std::string::npos);
  EXPECT_NE(
      sensors_error("  - {id: 1, kind: velocity, node: 2}\n", true).find("sensor id 1 is defined twice"),
      std::string::npos);
  // A node that the deck does not have is refused when the run starts, as for the card.
}

}  // namespace
