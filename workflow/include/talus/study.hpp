// Studies: a YAML file that names a deck, settings and overrides by parameter path, and a list
// of runs (a parameter grid, explicit runs, or both). The keys are documented in
// docs/studies.md. Calibration reuses the same model: a study is read once, its runs are
// expanded into concrete runs, and each run's overrides are applied to a copy of the model.
#pragma once

#include <talus/error.hpp>
#include <talus/injury_spec.hpp>
#include <talus/model.hpp>
#include <talus/plugin_host.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace talus {

/// One value set by path, with where the study gave it. Paths:
///   materials/<id>/<parameter>   a material parameter by its plugin-declared name
///   controls/<name>              end_time, end_cycle, time_step_scale, ... (see control_names())
///   outputs/<name>               history_interval, field_interval
/// `parameters/<name>` (a deck *PARAMETER) is reserved for the deck reader; it is refused for now.
struct StudyOverride {
  std::string path;
  double value = 0.0;
  SourceLocation location;
};

/// One axis of a grid: a path and the values it takes.
struct StudyGridAxis {
  std::string path;
  SourceLocation location;
  std::vector<StudyOverride> values;
};

/// An explicitly listed run.
struct StudyRunSpec {
  std::string name;  ///< empty: named run_<index>
  SourceLocation location;
  std::vector<StudyOverride> overrides;
};

struct Study {
  std::filesystem::path file;                       ///< the study file as given
  std::string title;                                ///< optional, copied to the index
  std::vector<std::filesystem::path> decks;         ///< resolved against the study file's folder
  std::string units = "mm-ms-kg-kN";                ///< the only supported system for now
  std::vector<StudyOverride> controls;              ///< from controls:, as controls/<name> paths
  std::vector<StudyOverride> output_settings;       ///< from outputs:, as outputs/<name> paths
  std::filesystem::path output_folder;              ///< resolved; default results/<study file stem>
  std::vector<StudyOverride> overrides;             ///< from overrides:, applied to every run
  std::vector<std::filesystem::path> plugin_paths;  ///< resolved against the study file's folder
  std::vector<StudyGridAxis> grid;                  ///< runs: grid:, the cartesian product
  std::vector<StudyRunSpec> listed_runs;            ///< runs: list:
  /// report: re-emitted as YAML (files made absolute); each run's folder gets it as report.yaml.
  std::string report_declaration;
  InjurySpec injury;  ///< injury: criteria evaluated after each run
  /// sensors: the same definitions the sensor cards make (core/src/study/study_sensors.cpp),
  /// added to the deck's.
  std::vector<NodeSensorDefinition> node_sensors;
  std::vector<ElementSensorDefinition> element_sensors;
};

/// One concrete run of a study: its name (also its results folder) and the values that make
/// it differ from the others (grid values or the listed run's overrides).
struct StudyRun {
  std::string name;
  std::vector<StudyOverride> overrides;
};

/// Reads and checks a study file. Throws InputError naming the file, line, column and key for
/// a malformed file, an unknown key (with the nearest valid one), a wrong type or a bad path.
Study read_study(const std::filesystem::path& file);

/// The concrete runs: the grid's product (first axis varying slowest), then the listed runs.
/// A study without runs has one run named "base".
std::vector<StudyRun> expand_runs(const Study& study);

/// Everything one run sets, in the order it is applied: controls, outputs, the study's
/// overrides, then the run's own overrides (so a run's value wins).
std::vector<StudyOverride> settings_of_run(const Study& study, const StudyRun& run);

/// Reads the study's deck(s) into one model, several decks in order as if concatenated.
Model read_study_model(const Study& study, const PluginRegistry& registry,
                       const std::vector<StudyOverride>& settings = {});

/// Whether the settings replace deck *PARAMETER values (parameters/<name>), so that the deck must
/// be read again for them.
bool sets_deck_parameters(const std::vector<StudyOverride>& settings);

/// Applies overrides to a model. Throws InputError at the override's location for an unknown
/// material id or parameter (with the nearest name), or a value outside the declared bounds.
void apply_study_overrides(Model& model, const std::vector<StudyOverride>& overrides);

/// Checks a path's shape (not the model): throws InputError at `where` for an unknown first
/// part or control name (with the nearest valid one), a malformed material path, or a
/// parameters/ path.
void check_override_path(const std::string& path, const SourceLocation& where);

/// Names accepted under controls: and controls/, and under outputs: (except folder).
const std::vector<std::string>& control_names();
const std::vector<std::string>& output_setting_names();

/// True for a file the command line treats as a study (.yaml or .yml).
bool is_study_file(const std::filesystem::path& file);

}  // namespace talus
