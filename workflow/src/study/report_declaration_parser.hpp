// The report declaration read from a YAML node already loaded: the study reader checks its
// `report:` section with it (so a typo fails when the study is read, before any run starts), and
// read_report_declaration uses it for report.yaml. One set of checks for both.
#pragma once

#include <talus/report_declaration.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace talus::report {

/// Reads the keys of a report declaration from `section` (the mapping under `report:`, or null),
/// with `file` in every message and corridor and reference files resolved against its folder.
/// Throws InputError naming file:line:column and the key path (report/...).
ReportDeclaration parse_report_section(const YAML::Node& section, const std::filesystem::path& file);

}  // namespace talus::report
