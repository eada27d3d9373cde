// The study index: study.json (everything) and index.csv (one row per run, for a spreadsheet).
#include <talus/study_runner.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace talus {
namespace {

/// Writes through a temporary file so a reader never sees half an index.
void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream stream(partial);
    stream << text;
    if (!stream) throw RunError("cannot write " + partial.string());
  }
  std::filesystem::rename(partial, path);
}

nlohmann::json overrides_json(const std::vector<StudyOverride>& overrides) {
  nlohmann::json values = nlohmann::json::object();
  for (const StudyOverride& item : overrides) values[item.path] = item.value;
  return values;
}

std::string csv_quoted(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

std::string study_json(const Study& study, size_t runs_total, const std::vector<StudyRunResult>& results) {
  nlohmann::json decks = nlohmann::json::array();
  for (const auto& deck : study.decks) decks.push_back(deck.string());
  nlohmann::json runs = nlohmann::json::array();
  size_t failed = 0;
  for (const StudyRunResult& result : results) {
    const RunSummary& summary = result.summary;
    failed += summary.termination != "normal";
    runs.push_back({{"name", result.run.name},
                    {"folder", result.run.name},
                    {"overrides", overrides_json(result.run.overrides)},
                    {"termination", summary.termination},
                    {"reason", summary.reason},
                    {"time_end", summary.time_end},
                    {"cycles", summary.cycles},
                    {"largest_energy_balance_error", summary.largest_energy_error},
                    {"energy_end_total", summary.energy_end.total()},
                    {"wall_seconds", summary.wall_seconds}});
  }
  nlohmann::json settings = overrides_json(study.controls);
  settings.update(overrides_json(study.output_settings));
  const nlohmann::json document = {{"study", study.file.string()},
                                   {"title", study.title},
                                   {"decks", decks},
                                   {"units", study.units},
                                   {"settings", settings},
                                   {"overrides", overrides_json(study.overrides)},
                                   {"runs_total", runs_total},
                                   {"runs_done", results.size()},
                                   {"runs_failed", failed},
                                   {"runs", runs}};
  return document.dump(2) + "\n";
}

std::string index_csv(const std::vector<StudyRunResult>& results) {
  std::vector<std::string> paths;  // every overridden path, in order of first appearance
  for (const StudyRunResult& result : results)
    for (const StudyOverride& item : result.run.overrides)
      if (std::find(paths.begin(), paths.end(), item.path) == paths.end()) paths.push_back(item.path);
  std::ostringstream text;
  text << "# units: time_end=ms, largest_energy_balance_error=-; override values in the deck's units "
          "(mm ms kg kN, stress GPa)\n";
  text << "name,folder,termination";
  for (const std::string& path : paths) text << ',' << path;
  text << ",time_end,cycles,largest_energy_balance_error,reason\n" << std::setprecision(10);
  for (const StudyRunResult& result : results) {
    text << result.run.name << ',' << result.run.name << ',' << result.summary.termination;
    for (const std::string& path : paths) {
      text << ',';
      for (const StudyOverride& item : result.run.overrides)
        if (item.path == path) text << item.value;
    }
    text << ',' << result.summary.time_end << ',' << result.summary.cycles << ','
         << result.summary.largest_energy_error << ',' << csv_quoted(result.summary.reason) << '\n';
  }
  return text.str();
}

}  // namespace

void write_study_index(const std::filesystem::path& folder, const Study& study, size_t runs_total,
                       const std::vector<StudyRunResult>& results) {
  std::filesystem::create_directories(folder);
  write_atomically(folder / "study.json", study_json(study, runs_total, results));
  write_atomically(folder / "index.csv", index_csv(results));
}

}  // namespace talus
