// Reading an `injury:` section from a YAML node: shared by read_injury_spec and the study
// reader (core/src/study/study_reader.cpp), so a study and a standalone file read alike.
#pragma once

#include <talus/injury_spec.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace talus {

/// The section's node (a mapping with bindings: and criteria:) of `file`; bindings are read
/// relative to the file's folder.
InjurySpec parse_injury_section(const YAML::Node& section, const std::filesystem::path& file);

}  // namespace talus
