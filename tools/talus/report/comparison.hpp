// `talus compare`: the declared responses of several runs overlaid, and per run the peak of each
// response, every erosion (with the angle at its time when a response's x is an angle), injury.json, the
// final energies and the energy balance error; as an HTML page, a plain-text table and JSON.
#pragma once

#include <talus/report_declaration.hpp>
#include "run_results.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace talus::report {

/// The peak (largest |y|) of one response of one run, with x and time at it.
struct ResponsePeak {
  bool found = false;
  std::string problem;  ///< why not found (a channel missing in this run)
  double y = 0, x = 0, time = 0;
  std::string y_unit, x_unit, time_unit;
};

/// An erosion with the x of the first angle response at its time, when there is one.
struct ErosionAtX {
  ErosionRow row;
  std::optional<double> x;
  std::string x_unit;
};

struct RunComparison {
  std::vector<ResponsePeak> peaks;  ///< one per response, in declaration order
  std::vector<ErosionAtX> erosions;
  nlohmann::json energy_end;  ///< summary.json energy_end (J)
  std::optional<double> energy_error;
  std::string termination;
};

struct Comparison {
  std::vector<ResponseDeclaration> responses;
  std::vector<RunResults> runs;
  std::vector<RunComparison> rows;  ///< one per run
  std::string notes;
};

/// Reads the runs and computes the table. The responses are `x_channel`/`y_channel` when given
/// (both "file.csv:column"), else those of the first run's report.yaml that has one. Throws
/// InputError for an unreadable folder or when there is nothing to compare.
Comparison compare_runs(const std::vector<std::filesystem::path>& folders, const std::string& x_channel = "",
                        const std::string& y_channel = "");

nlohmann::ordered_json comparison_json(const Comparison& comparison);
std::string comparison_text(const Comparison& comparison);
std::string comparison_html(const Comparison& comparison);

}  // namespace talus::report
