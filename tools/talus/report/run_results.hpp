// What a run left in its results folder, read for a report: summary.json, the history channel
// tables in histories/, histories/erosion.csv, injury.json and report.yaml, each when present.
#pragma once

#include <talus/report_declaration.hpp>

#include <talus/channel_table.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace talus::report {

/// One row of histories/erosion.csv: an element deleted (eroded, ruptured) at a time.
struct ErosionRow {
  double time = 0;
  long element = 0;
  long part = 0;
  double eroded_energy = 0;
  std::string reason;
};

struct RunResults {
  std::filesystem::path folder;
  std::string name;                     ///< the folder's own name
  nlohmann::json summary;               ///< summary.json, or an empty object
  std::vector<ChannelTable> histories;  ///< every channel table but erosion.csv, energy.csv first
  std::string time_unit = "ms";         ///< of erosion.csv's t
  std::vector<ErosionRow> erosions;
  std::optional<nlohmann::json> injury;          ///< injury.json
  std::optional<ReportDeclaration> declaration;  ///< report.yaml
  std::vector<std::string> problems;             ///< files that could not be read, and why
};

/// Reads a results folder. Throws InputError when the folder holds neither summary.json nor
/// histories/; a single unreadable history file is recorded in `problems` instead.
RunResults read_run_results(const std::filesystem::path& folder);

/// Parses erosion.csv text (t, element, part, eroded_energy, then a quoted reason that may hold
/// commas); throws InputError naming file:line for a malformed row.
std::vector<ErosionRow> parse_erosion_table(const std::string& text, const std::string& file_name,
                                            std::string* time_unit = nullptr);

/// Whether a folder is a study's output (it holds study.json).
bool is_study_folder(const std::filesystem::path& folder);

}  // namespace talus::report
