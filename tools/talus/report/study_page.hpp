// The report of a study's output folder: a page per run (in the run's folder) and an index page
// with one row per run, linked to its page, and the declared responses of every run overlaid.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace talus::report {

/// What write_study_report wrote and what it could not.
struct StudyReport {
  std::vector<std::filesystem::path> pages;  ///< every page written, index first
  /// "run X: no page: reason", one per run without a page (also on the index).
  std::vector<std::string> problems;
  /// Whether a run that study.json records as terminated normally has no page: its results are
  /// damaged (an unreadable report.yaml, a removed folder), unlike a run that failed.
  bool normal_run_unreadable = false;
};

/// Writes the run pages and the index (`index_file`). A run whose page cannot be written is
/// listed without a link and named in `problems` and on the index. Throws InputError for an
/// unreadable study.json.
StudyReport write_study_report(const std::filesystem::path& folder, const std::filesystem::path& index_file);

}  // namespace talus::report
