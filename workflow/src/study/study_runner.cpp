#include <talus/study_runner.hpp>

#include <fstream>
#include <ostream>

namespace talus {

Model model_of_run(const Study& study, const Model& base, const PluginRegistry& registry,
                   const StudyRun& run) {
  const std::vector<StudyOverride> settings = settings_of_run(study, run);
  Model model = sets_deck_parameters(settings) ? read_study_model(study, registry, settings) : base;
  apply_study_overrides(model, settings);
  return model;
}

void check_study_runs(const Study& study, const Model& model, const PluginRegistry& registry,
                      const std::vector<StudyRun>& runs) {
  for (const StudyRun& run : runs) model_of_run(study, model, registry, run);
}

std::vector<StudyRunResult> run_study(const Study& study, const StudyOptions& options) {
  PluginRegistry registry;
  registry.load_default_plugins(study.plugin_paths);
  const Model base = read_study_model(study, registry);
  const std::vector<StudyRun> runs = expand_runs(study);
  check_study_runs(study, base, registry, runs);  // a typo in the last run stops the study before the first
  check_injury_spec(study.injury, registry);      // so does a criterion that cannot be evaluated

  const std::filesystem::path folder =
      options.output_folder.empty() ? study.output_folder : options.output_folder;
  std::filesystem::create_directories(folder);
  std::vector<StudyRunResult> results;
  for (size_t k = 0; k < runs.size(); ++k) {
    StudyRunResult result{runs[k], folder / runs[k].name, {}, {}};
    if (options.log)
      *options.log << "talus: run " << k + 1 << "/" << runs.size() << ": " << runs[k].name << '\n';
    try {
      const Model model = model_of_run(study, base, registry, runs[k]);
      RunOptions run_options = options.run;
      run_options.output_directory = result.folder;
      Solver solver(model, registry, run_options);
      result.summary = solver.run();
      // The criteria, on what the run wrote (also when it stopped early): injury.json.
      if (!study.injury.empty()) {
        const InjuryRunOutcome injury = write_run_injury(study.injury, registry, result.folder);
        result.injury_errors = injury.errors;
        if (options.log)
          for (const std::string& warning : injury.warnings)
            *options.log << "talus: injury: warning: " << warning << '\n';
      }
    } catch (const std::exception& error) {
      // The model could not be set up (e.g. an inverted element at these values): record it
      // and go on with the next run.
      result.summary.termination = "error";
      result.summary.reason = error.what();
    }
    if (!study.report_declaration.empty() && std::filesystem::is_directory(result.folder))
      std::ofstream(result.folder / "report.yaml") << study.report_declaration;  // for talus report
    if (options.log)
      *options.log << "talus: run " << runs[k].name << ": " << result.summary.termination
                   << (result.summary.reason.empty() ? "" : " (" + result.summary.reason + ")") << '\n';
    if (options.log)
      for (const std::string& error : result.injury_errors)
        *options.log << "talus: injury: " << error << '\n';
    results.push_back(std::move(result));
    write_study_index(folder, study, runs.size(), results);
  }
  return results;
}

}  // namespace talus
