// Requirement (issue 3, item 3, study files): a study is read with every key checked; an unknown
// key is an error with file, line, column and the nearest valid key; overrides are checked for
// their path, the material id, the parameter name (nearest suggested), the bounds and the YAML
// type; a grid expands into its cartesian product, named readably.
#include "test_support.hpp"

#include <talus/nearest_name.hpp>
#include <talus/study_runner.hpp>

#include <gtest/gtest.h>

namespace {

using namespace talus::testing;

/// A one-element elastic deck (material 1: density, E, nu).
std::string small_deck() {
  BoxMesh mesh;
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"0.01"}) + mesh.cards() +
         elastic_part_cards(1e-6, 0.2, 0.0) + "*END\n";
}

/// Writes deck.k and study.yaml (the given text) in a fresh folder.
struct StudyFiles {
  TemporaryFolder folder{"study"};
  std::filesystem::path study_file;
  explicit StudyFiles(const std::string& study_text) {
    write_text(folder / "deck.k", small_deck());
    study_file = folder / "study.yaml";
    write_text(study_file, study_text);
  }
};

/// The message of the InputError that reading the study (and checking its runs against the
/// deck) throws, or "" when there is none.
std::string study_error(const std::string& study_text) {
  StudyFiles files(study_text);
  try {
    const talus::Study study = talus::read_study(files.study_file);
    auto registry = builtin_registry();
    const talus::Model model = talus::read_study_model(study, *registry);
    talus::check_study_runs(study, model, *registry, talus::expand_runs(study));
  } catch (const talus::InputError& error) {
    // The location is the study file: keep its name only, so expectations stay short.
    std::string message = error.what();
    const std::string path = files.study_file.string();
    if (message.rfind(path, 0) == 0) message = "study.yaml" + message.substr(path.size());
    return message;
  }
  return "";
}

TEST(NearestName, SuggestsOnlyLikelyTypos) {
  EXPECT_EQ(talus::edit_distance("outptus", "outputs"), 1u);  // one swap
  EXPECT_EQ(talus::edit_distance("end_tme", "end_time"), 1u);
  EXPECT_EQ(talus::edit_distance("E", "nu"), 2u);
  EXPECT_EQ(talus::nearest_name("outptus", {"deck", "outputs", "units"}).value_or(""), "outputs");
  EXPECT_EQ(talus::nearest_name("densty", {"density", "E", "nu"}).value_or(""), "density");
  EXPECT_FALSE(talus::nearest_name("viscosity", {"density", "E", "nu"}).has_value());
  EXPECT_EQ(talus::suggestion_for("viscosity", {"density", "E"}), "; expected one of: density, E");
}

TEST(Study, ReadsEveryKey) {
  StudyFiles files(
      "title: every key\n"
      "deck: deck.k\n"
      "units: mm-ms-kg-kN\n"
      "overrides:\n  materials/1/nu: 0.1\n"
      "controls:\n  end_time: 0.02\n  end_cycle: 100\n  time_step_scale: 0.8\n"
      "  minimum_time_step_ratio: 0.01\n  energy_growth_limit: 5\n"
      "outputs:\n  folder: out\n  history_interval: 0.001\n  field_interval: 0.005\n"
      "plugin_paths: [plugins]\n"
      "runs:\n  grid:\n    materials/1/E: [0.2, 0.4]\n  list:\n    - name: soft\n"
      "      overrides: {materials/1/E: 0.1}\n");
  const talus::Study study = talus::read_study(files.study_file);
  EXPECT_EQ(study.title, "every key");
  ASSERT_EQ(study.decks.size(), 1u);
  EXPECT_EQ(study.decks[0], files.folder / "deck.k");  // relative to the study file
  EXPECT_EQ(study.output_folder, files.folder / "out");
  ASSERT_EQ(study.plugin_paths.size(), 1u);
  EXPECT_EQ(study.plugin_paths[0], files.folder / "plugins");

  auto registry = builtin_registry();
  const talus::Model deck_model = talus::read_study_model(study, *registry);
  const auto runs = talus::expand_runs(study);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name, "run_0_E=0.2");
  EXPECT_EQ(runs[1].name, "run_1_E=0.4");
  EXPECT_EQ(runs[2].name, "soft");
  talus::Model model = deck_model;
  talus::apply_study_overrides(model, talus::settings_of_run(study, runs[1]));
  const auto& material = model.materials.at(1);
  EXPECT_EQ(material.props[static_cast<size_t>(material.parameter_index("E"))], 0.4);
  EXPECT_EQ(material.props[static_cast<size_t>(material.parameter_index("nu"))], 0.1);
  EXPECT_EQ(model.controls.end_time, 0.02);
  EXPECT_EQ(model.controls.end_cycle, 100);
  EXPECT_EQ(model.controls.time_step_scale, 0.8);
  EXPECT_EQ(model.controls.minimum_time_step_ratio, 0.01);
  EXPECT_EQ(model.controls.energy_growth_limit, 5.0);
  EXPECT_EQ(model.controls.history_interval, 0.001);
  EXPECT_EQ(model.controls.field_output_interval, 0.005);
  // A run's own value wins over the study's overrides.
  talus::Model soft = deck_model;
  talus::apply_study_overrides(soft, talus::settings_of_run(study, runs[2]));
  EXPECT_EQ(soft.materials.at(1).props[static_cast<size_t>(material.parameter_index("E"))], 0.1);
}

TEST(Study, GridIsTheCartesianProductWithTheLastAxisFastest) {
  StudyFiles files(
      "deck: deck.k\nruns:\n  grid:\n    materials/1/E: [0.2, 0.4]\n"
      "    materials/1/density: [1.0e-6, 2.0e-6, 4.0e-6]\n");
  const auto runs = talus::expand_runs(talus::read_study(files.study_file));
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].name, "run_0_E=0.2_density=1e-06");
  EXPECT_EQ(runs[1].name, "run_1_E=0.2_density=2e-06");
  EXPECT_EQ(runs[5].name, "run_5_E=0.4_density=4e-06");
  ASSERT_EQ(runs[4].overrides.size(), 2u);
  EXPECT_EQ(runs[4].overrides[0].path, "materials/1/E");
  EXPECT_EQ(runs[4].overrides[0].value, 0.4);
  EXPECT_EQ(runs[4].overrides[1].value, 2.0e-6);
  // Without runs: one run, "base".
  StudyFiles single("deck: deck.k\n");
  const auto base = talus::expand_runs(talus::read_study(single.study_file));
  ASSERT_EQ(base.size(), 1u);
  EXPECT_EQ(base[0].name, "base");
}

TEST(Study, UnknownKeysNameTheLineAndTheNearestKey) {
  EXPECT_EQ(study_error("deck: deck.k\noutptus:\n  folder: x\n"),
            "study.yaml:2:1: unknown key 'outptus'; did you mean 'outputs'?");
  EXPECT_EQ(study_error("deck: deck.k\ncontrols:\n  end_tme: 1.0\n"),
            "study.yaml:3:3: unknown key 'controls/end_tme'; did you mean 'end_time'?");
  EXPECT_EQ(study_error("deck: deck.k\nruns:\n  list:\n    - nmae: a\n"),
            "study.yaml:4:7: unknown key 'runs/list[0]/nmae'; did you mean 'name'?");
  EXPECT_EQ(study_error("deck: deck.k\ndeck: other.k\n"), "study.yaml:2:1: key 'deck' is given twice");
  EXPECT_EQ(study_error("units: mm-ms-kg-kN\n"),
            "study.yaml:1:1: the study names no deck; add 'deck: <file.k>'");
}

TEST(Study, WrongTypesNameTheKeyPathAndWhatWasExpected) {
  EXPECT_EQ(study_error("deck: deck.k\ncontrols:\n  end_time: soon\n"),
            "study.yaml:3:13: controls/end_time: expected a number, got 'soon'");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  materials/1/E: [0.2]\n"),
            "study.yaml:3:18: overrides/materials/1/E: expected a number, got a list");
  EXPECT_EQ(
      study_error("deck: deck.k\nruns:\n  grid:\n    materials/1/E: 0.2\n"),
      "study.yaml:4:20: runs/grid/materials/1/E: expected a list of one or more values, e.g. [0.1, 0.2], got "
      "'0.2'");
  EXPECT_EQ(study_error("deck: deck.k\nunits: in-s-lbf\n"),
            "study.yaml:2:8: units: 'in-s-lbf' is not supported; the only unit system for now is "
            "'mm-ms-kg-kN' (stress GPa, energy J)");
  EXPECT_NE(study_error("deck: [deck.k\n").find("study.yaml:"), std::string::npos);  // YAML syntax
}

TEST(Study, BadOverridesNameTheStudyLineAndWhatIsWrong) {
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  material/1/E: 0.2\n"),
            "study.yaml:3:3: 'material/1/E': unknown parameter path; it starts with materials/, parameters/, "
            "controls/ or outputs/; did you mean 'materials'?");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  materials/7/E: 0.2\n"),
            "study.yaml:3:18: 'materials/7/E': there is no material 7 in the deck (materials: 1)");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  materials/1/densty: 2e-6\n"),
            "study.yaml:3:23: 'materials/1/densty': material 1 (elastic) has no parameter 'densty'; did you "
            "mean 'density'?");
  EXPECT_EQ(
      study_error("deck: deck.k\nruns:\n  grid:\n    materials/1/nu: [0.1, 0.7]\n"),
      "study.yaml:4:27: 'materials/1/nu' (Poisson's ratio) = 0.7 is outside its bounds [-0.999, 0.4999]");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  controls/time_step_scale: 0\n"),
            "study.yaml:3:29: 'controls/time_step_scale' = 0 is outside its bounds (0, inf)");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  controls/end_cycles: 10\n"),
            "study.yaml:3:3: 'controls/end_cycles': unknown controls setting 'end_cycles'; did you mean "
            "'end_cycle'?");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  parameters/speed: 5\n"),
            "study.yaml:3:21: 'parameters/speed': the deck defines no *PARAMETER named 'speed'");
  EXPECT_EQ(study_error("deck: deck.k\noverrides:\n  parameters/: 5\n"),
            "study.yaml:3:3: 'parameters/': expected parameters/<name>, the name of a deck *PARAMETER");
  EXPECT_EQ(study_error("deck: deck.k\nruns:\n  list:\n    - name: a\n    - name: a\n"),
            "study.yaml:5:7: run name 'a' is used twice; each run needs its own folder");
}

// The `report:` section is checked by the reader `talus report` uses, when the study is read:
// a typo stops `talus run` and `talus check` before any run, naming the study's line and the key.
TEST(Study, ReportSectionIsCheckedWhenTheStudyIsRead) {
  EXPECT_EQ(study_error("deck: deck.k\nreport:\n  title: bending\n  plts: []\n"),
            "study.yaml:4:3: unknown key 'report/plts'; did you mean 'plots'?");
  EXPECT_EQ(study_error("deck: deck.k\nreport:\n  plots:\n    - x: angle_1.csv:angle\n"
                        "      y: {channel: \"angle_1.csv:moment\", cfc: 200}\n"),
            "study.yaml:5:47: report/plots/1/y/cfc: 200 is not a J211 class (60, 180, 600, 1000)");
  // A class that is not a whole number in range is refused before it is converted to int:
  // 1e12, .inf and .nan were undefined conversions, and 180.5 read as 180.
  for (const std::string cfc : {"180.5", "1e12", ".inf", ".nan", "-60"})
    EXPECT_EQ(study_error("deck: deck.k\nreport:\n  plots:\n    - x: angle_1.csv:angle\n"
                          "      y: {channel: \"angle_1.csv:moment\", cfc: " +
                          cfc + "}\n"),
              "study.yaml:5:47: report/plots/1/y/cfc: " + cfc + " is not a J211 class (60, 180, 600, 1000)");
  EXPECT_EQ(study_error("deck: deck.k\nreport:\n  plots:\n    - x: angle_1.csv:angle\n      y: moment\n"),
            "study.yaml:5:10: channel 'moment': expected \"file.csv:column\"");
  EXPECT_EQ(study_error("deck: deck.k\nreport:\n  plots:\n    - {x: \"a.csv:t\", y: \"a.csv:f\", corridor: "
                        "{lower: l.csv}}\n"),
            "study.yaml:4:46: report/plots/1/corridor: give lower: and upper: files");
  // A good section passes (the checks refuse nothing valid).
  EXPECT_EQ(study_error("deck: deck.k\nreport:\n  title: bending\n  plots:\n    - x: a.csv:t\n"
                        "      y: {channel: \"a.csv:f\", cfc: 180}\n"),
            "");
}

TEST(Study, GridOverDeckParametersReadsTheDeckAgainPerRun) {
  // The deck takes its impact speed from *PARAMETER speed; a grid over parameters/speed must give
  // each run's nodes that speed, read through the deck's own &speed reference.
  TemporaryFolder folder("study_parameters");
  BoxMesh mesh;
  write_text(folder / "deck.k", "*KEYWORD\n*PARAMETER\nR speed         1.0\n" + mesh.cards() +
                                    elastic_part_cards(1e-6, 0.2, 0.3) + "*INITIAL_VELOCITY\n" + card({"0"}) +
                                    card({"0.0", "0.0", "-&speed"}) + "*CONTROL_TERMINATION\n" +
                                    card({"0.001"}) + "*END\n");
  write_text(folder / "study.yaml", "deck: deck.k\nruns:\n  grid:\n    parameters/speed: [2.5, 7.0]\n");
  const talus::Study study = talus::read_study(folder / "study.yaml");
  auto registry = builtin_registry();
  const talus::Model base = talus::read_study_model(study, *registry);
  EXPECT_DOUBLE_EQ(base.nodes.initial_velocity[2][0], -1.0) << "the deck's own value";
  const auto runs = talus::expand_runs(study);
  ASSERT_EQ(runs.size(), 2u);
  const double expected[2] = {-2.5, -7.0};
  for (size_t k = 0; k < runs.size(); ++k) {
    const talus::Model model = talus::model_of_run(study, base, *registry, runs[k]);
    EXPECT_DOUBLE_EQ(model.nodes.initial_velocity[2][0], expected[k]) << runs[k].name;
  }
}

TEST(Study, SeveralDecksAreReadAsOne) {
  // The mesh in one file, the part, section and material in another.
  TemporaryFolder folder("study_decks");
  BoxMesh mesh;
  write_text(folder / "mesh.k", "*KEYWORD\n" + mesh.cards() + "*END\n");
  write_text(folder / "materials.k", "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"0.01"}) +
                                         elastic_part_cards(1e-6, 0.2, 0.0) + "*END\n");
  write_text(folder / "study.yaml", "deck: [mesh.k, materials.k]\n");
  const talus::Study study = talus::read_study(folder / "study.yaml");
  auto registry = builtin_registry();
  const talus::Model model = talus::read_study_model(study, *registry);
  EXPECT_EQ(model.nodes.size(), 8u);
  EXPECT_EQ(model.solids.size(), 1u);
  EXPECT_EQ(model.materials.count(1), 1u);
}

}  // namespace
