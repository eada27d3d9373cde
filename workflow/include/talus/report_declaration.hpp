// The report declarations of a run: report.yaml in its results folder (the study's `report:`
// section, copied there by the run), or a standalone file with the same keys. Layout:
//   report:
//     title: Knee four-point valgus bending
//     plots:
//       - title: Load-cell bending moment against valgus angle
//         x: {channel: "angle_1.csv:angle", label: valgus angle, unit: deg}
//         y: {channel: "section_1.csv:my", label: bending moment, unit: N*m, cfc: 180, scale: 1.0, abs: true}
//         corridor: {lower: lower.csv, upper: upper.csv}   # optional
//         reference: reference.csv                         # optional
//     notes: free text
// Channels are "<file in histories/>:<column>"; the column "t" is the file's time. Corridor and
// reference files are resolved against the folder of the file that declares them.
#pragma once

#include <talus/error.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace talus::report {

/// One axis of a response: a channel and how it is shown.
struct AxisDeclaration {
  std::string channel;          ///< "file.csv:column"
  std::string label;            ///< default: the column name
  std::string unit;             ///< displayed unit; default: the channel's own
  int cfc = 0;                  ///< J211 class, 0: unfiltered
  std::optional<double> scale;  ///< stored unit -> displayed unit; default: the unit conversion
  bool absolute = false;
};

/// One x-y plot of two channels, optionally against a corridor and a reference curve.
struct ResponseDeclaration {
  std::string title;
  AxisDeclaration x, y;
  std::filesystem::path corridor_lower, corridor_upper, reference;  ///< empty: none
  SourceLocation location;
};

struct ReportDeclaration {
  std::string title;
  std::vector<ResponseDeclaration> plots;
  std::string notes;
};

/// Reads a report declaration (a top-level `report:` mapping, or its keys at the top level).
/// Throws InputError naming file:line and the key for an unknown key, a wrong type or a CFC that
/// is not a J211 class.
ReportDeclaration read_report_declaration(const std::filesystem::path& file);

/// Splits "file.csv:column" (the last colon) into its parts; throws InputError at `where`.
std::pair<std::string, std::string> split_channel(const std::string& channel, const SourceLocation& where);

}  // namespace talus::report
