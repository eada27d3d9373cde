// The `report:` section of a study (docs/studies.md): kept as YAML text for each run's folder
// (report.yaml, read by `talus report` and `talus compare`), with the corridor and reference files
// it names made absolute, since they are relative to the study file and the run's folder is not.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace talus {

/// The section as a YAML document `report: ...`, corridor/lower, corridor/upper and reference of
/// every plot resolved against `study_folder`.
std::string report_section_text(const YAML::Node& section, const std::filesystem::path& study_folder);

}  // namespace talus
