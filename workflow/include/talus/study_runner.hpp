// Running a study: every run in order in this process, each in its own results folder, and an
// index of them (study.json, index.csv) in the study's output folder.
#pragma once

#include <talus/solver.hpp>
#include <talus/study.hpp>

#include <filesystem>
#include <iosfwd>
#include <vector>

namespace talus {

/// What one run of a study gave.
struct StudyRunResult {
  StudyRun run;
  std::filesystem::path folder;            ///< <output folder>/<run name>
  RunSummary summary;                      ///< termination "error" with the reason when it could not start
  std::vector<std::string> injury_errors;  ///< criteria of injury: that could not be evaluated
};

struct StudyOptions {
  RunOptions run;                       ///< threads, progress; output_directory is set per run
  std::filesystem::path output_folder;  ///< empty: the study's outputs.folder
  std::ostream* log = nullptr;          ///< one line as each run starts and ends
};

/// Checks every run's overrides against the model (throws InputError for the first bad one).
void check_study_runs(const Study& study, const Model& model, const PluginRegistry& registry,
                      const std::vector<StudyRun>& runs);

/// The model of one run: the base model with the run's settings applied, or, when the settings
/// replace deck *PARAMETER values, the decks read again with them.
Model model_of_run(const Study& study, const Model& base, const PluginRegistry& registry,
                   const StudyRun& run);

/// Loads the plugins, reads the deck(s), checks every run, then runs them in order. A run that
/// fails is recorded and the next one starts. The index is rewritten after each run. Throws
/// InputError before any run starts when the study or the deck is bad.
std::vector<StudyRunResult> run_study(const Study& study, const StudyOptions& options);

/// Writes <folder>/study.json and <folder>/index.csv for the runs done so far.
void write_study_index(const std::filesystem::path& folder, const Study& study, size_t runs_total,
                       const std::vector<StudyRunResult>& results);

}  // namespace talus
