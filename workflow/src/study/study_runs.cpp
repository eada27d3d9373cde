// A study's concrete runs (grid product, listed runs) and its model (the decks).
#include "study_sensors.hpp"

#include <talus/deck_builder.hpp>
#include <talus/keyword_reader.hpp>
#include <talus/study.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

namespace talus {
namespace {

std::string last_part(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// "0.2", "1e-06": short, exact enough to tell grid values apart, safe in a folder name.
std::string value_text(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

/// The label of each grid axis in run names: the parameter's own name (E, density), or the
/// whole path with '/' as '.' when two axes end in the same name.
std::vector<std::string> axis_labels(const std::vector<StudyGridAxis>& grid) {
  std::vector<std::string> labels;
  for (const StudyGridAxis& axis : grid) labels.push_back(last_part(axis.path));
  for (size_t a = 0; a < grid.size(); ++a)
    if (std::count(labels.begin(), labels.end(), last_part(grid[a].path)) > 1) {
      std::string label = grid[a].path;
      std::replace(label.begin(), label.end(), '/', '.');
      labels[a] = label;
    }
  return labels;
}

bool is_folder_name(const std::string& name) {
  if (name.empty() || name[0] == '.' || name.size() > 200) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '=' ||
           c == '+';
  });
}

}  // namespace

std::vector<StudyRun> expand_runs(const Study& study) {
  std::vector<StudyRun> runs;
  if (!study.grid.empty()) {
    size_t count = 1;
    for (const StudyGridAxis& axis : study.grid) count *= axis.values.size();
    const auto labels = axis_labels(study.grid);
    for (size_t index = 0; index < count; ++index) {
      // Mixed-radix digits of the index, the last axis varying fastest.
      StudyRun run;
      run.name = "run_" + std::to_string(index);
      run.overrides.resize(study.grid.size());
      size_t rest = index;
      for (size_t a = study.grid.size(); a-- > 0;) {
        const auto& values = study.grid[a].values;
        run.overrides[a] = values[rest % values.size()];
        rest /= values.size();
      }
      for (size_t a = 0; a < study.grid.size(); ++a)
        run.name += "_" + labels[a] + "=" + value_text(run.overrides[a].value);
      runs.push_back(std::move(run));
    }
  }
  std::set<std::string> names;
  for (const StudyRun& run : runs) names.insert(run.name);
  for (const StudyRunSpec& spec : study.listed_runs) {
    StudyRun run{spec.name.empty() ? "run_" + std::to_string(runs.size()) : spec.name, spec.overrides};
    if (!is_folder_name(run.name))
      throw InputError(spec.location,
                       "run name '" + run.name + "' cannot name a folder; use letters, digits and _ - . = +");
    if (!names.insert(run.name).second)
      throw InputError(spec.location,
                       "run name '" + run.name + "' is used twice; each run needs its own folder");
    runs.push_back(std::move(run));
  }
  if (runs.empty()) runs.push_back({"base", {}});
  return runs;
}

std::vector<StudyOverride> settings_of_run(const Study& study, const StudyRun& run) {
  std::vector<StudyOverride> settings = study.controls;
  settings.insert(settings.end(), study.output_settings.begin(), study.output_settings.end());
  settings.insert(settings.end(), study.overrides.begin(), study.overrides.end());
  settings.insert(settings.end(), run.overrides.begin(), run.overrides.end());
  return settings;
}

bool sets_deck_parameters(const std::vector<StudyOverride>& settings) {
  for (const StudyOverride& setting : settings)
    if (setting.path.rfind("parameters/", 0) == 0) return true;
  return false;
}

Model read_study_model(const Study& study, const PluginRegistry& registry,
                       const std::vector<StudyOverride>& settings) {
  // parameters/<name> replaces a *PARAMETER before the cards are read; a later setting of the
  // same name wins, as for the other paths.
  ReadOptions options;
  for (const StudyOverride& setting : settings)
    if (setting.path.rfind("parameters/", 0) == 0)
      options.parameter_overrides[setting.path.substr(11)] = exact_number_text(setting.value);
  // Several decks are read in order as if they were one file.
  std::string sources;
  for (const auto& file : study.decks) sources += (sources.empty() ? "" : " + ") + file.string();
  try {
    Model model = build_model(read_deck_files(study.decks, options), registry, sources);
    add_study_sensors(study, model);  // sensors: of the study, beside the deck's cards
    return model;
  } catch (const InputError& error) {
    // A parameter the deck does not define is the study's mistake: say so at the study's line.
    const std::string message = error.what();
    for (const StudyOverride& setting : settings)
      if (setting.path.rfind("parameters/", 0) == 0 &&
          message.find("parameter override '" + setting.path.substr(11) + "'") != std::string::npos)
        throw InputError(setting.location, "'" + setting.path + "': the deck defines no *PARAMETER named '" +
                                               setting.path.substr(11) + "'");
    throw;
  }
}

bool is_study_file(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".yaml" || extension == ".yml";
}

}  // namespace talus
