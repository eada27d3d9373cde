// The `sensors:` section of a study: node, accelerometer, angle and element sensors given in the
// study instead of the deck. Each entry becomes the very definition its card makes
// (NodeSensorDefinition, ElementSensorDefinition in talus/model.hpp), so the run cannot tell
// them apart: the same histories/<file>.csv, columns and units.
#pragma once

#include <talus/study.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace talus {

/// Reads the section (a list of sensors) into study.node_sensors and study.element_sensors.
/// InputError naming file:line and key for an unknown key or kind, a missing node, a bad value.
void read_study_sensors(const YAML::Node& section, const std::filesystem::path& file, Study& study);

/// Adds the study's sensors to a model read from the decks; InputError at the study's line for
/// an id that a card of the same family already uses.
void add_study_sensors(const Study& study, Model& model);

}  // namespace talus
