// Reading a study file with yaml-cpp. Every error names the file, line and column (yaml-cpp's
// Mark, 0-based, reported 1-based), the key path and what was expected.
#include "../injury/injury_spec_reader.hpp"
#include "study_sensors.hpp"
#include "yaml_file.hpp"

#include <talus/nearest_name.hpp>
#include <talus/study.hpp>

#include "report_declaration_parser.hpp"
#include "study_report_section.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

namespace talus {
namespace {

const std::vector<std::string> top_level_keys = {"title",    "deck",    "units",        "overrides",
                                                 "controls", "outputs", "plugin_paths", "runs",
                                                 "injury",   "sensors", "report"};
const std::vector<std::string> run_section_keys = {"grid", "list"};
const std::vector<std::string> listed_run_keys = {"name", "overrides"};
constexpr const char* supported_units = "mm-ms-kg-kN";

class StudyParser : private YamlFile {
 public:
  explicit StudyParser(std::filesystem::path file) : YamlFile(file), file_(std::move(file)) {
    folder_ = file_.parent_path();
  }

  Study parse(const YAML::Node& root) {
    Study study;
    study.file = file_;
    if (root.IsNull()) throw InputError(location({}), "the study is empty; it needs at least 'deck:'");
    expect_map(root, "the study");
    check_keys(root, top_level_keys, "");
    for (const auto& entry : root) {
      const std::string key = entry.first.Scalar();
      const YAML::Node& value = entry.second;
      if (key == "title") study.title = text(value, key);
      if (key == "deck") study.decks = paths(value, key, true);
      if (key == "units") read_units(value);
      if (key == "overrides") study.overrides = overrides(value, key);
      if (key == "controls") study.controls = settings(value, key, "controls", control_names(), nullptr);
      if (key == "outputs")
        study.output_settings = settings(value, key, "outputs", output_setting_names(), &study.output_folder);
      if (key == "plugin_paths") study.plugin_paths = paths(value, key, false);
      if (key == "runs") read_runs(value, study);
      if (key == "report") {
        report::parse_report_section(value, file_);  // the checks of `talus report`, before any run
        study.report_declaration = report_section_text(value, folder_);
      }
      if (key == "injury") study.injury = parse_injury_section(value, file_);
      if (key == "sensors") read_study_sensors(value, file_, study);
    }
    if (!root["deck"]) throw InputError(location(root), "the study names no deck; add 'deck: <file.k>'");
    if (study.output_folder.empty()) study.output_folder = folder_ / "results" / file_.stem();
    return study;
  }

 private:
  /// A path or a list of paths, resolved against the study file's folder.
  std::vector<std::filesystem::path> paths(const YAML::Node& node, const std::string& key_path,
                                           bool at_least_one) const {
    std::vector<std::filesystem::path> result;
    if (node.IsScalar()) {
      result.push_back(folder_ / text(node, key_path));
    } else if (node.IsSequence()) {
      for (size_t k = 0; k < node.size(); ++k)
        result.push_back(folder_ / text(node[k], key_path + "[" + std::to_string(k) + "]"));
    } else if (!node.IsNull()) {
      throw InputError(location(node),
                       key_path + ": expected a path or a list of paths, got " + describe(node));
    }
    if (at_least_one && result.empty())
      throw InputError(location(node), key_path + ": expected a path or a list of paths, got nothing");
    return result;
  }

  void read_units(const YAML::Node& node) const {
    const std::string units = text(node, "units");
    if (units != supported_units)
      throw InputError(location(node), "units: '" + units +
                                           "' is not supported; the only unit system for now is '" +
                                           supported_units + "' (stress GPa, energy J)");
  }

  /// A mapping path -> number; every path is checked for its shape.
  std::vector<StudyOverride> overrides(const YAML::Node& node, const std::string& key_path) const {
    std::vector<StudyOverride> result;
    if (node.IsNull()) return result;
    expect_map(node, key_path);
    check_keys(node, {}, key_path);
    for (const auto& entry : node) {
      const std::string path = entry.first.Scalar();
      check_override_path(path, location(entry.first));
      result.push_back({path, number(entry.second, joined(key_path, path)), location(entry.second)});
    }
    return result;
  }

  /// controls: or outputs:, turned into controls/<name> or outputs/<name> overrides; outputs:
  /// also takes folder.
  std::vector<StudyOverride> settings(const YAML::Node& node, const std::string& key_path,
                                      const std::string& root, std::vector<std::string> names,
                                      std::filesystem::path* output_folder) const {
    std::vector<StudyOverride> result;
    if (node.IsNull()) return result;
    expect_map(node, key_path);
    if (output_folder != nullptr) names.insert(names.begin(), "folder");
    check_keys(node, names, key_path);
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (key == "folder") {
        *output_folder = folder_ / text(entry.second, joined(key_path, key));
        continue;
      }
      result.push_back(
          {root + "/" + key, number(entry.second, joined(key_path, key)), location(entry.second)});
    }
    return result;
  }

  void read_runs(const YAML::Node& node, Study& study) const {
    if (node.IsNull()) return;
    expect_map(node, "runs");
    check_keys(node, run_section_keys, "runs");
    if (const YAML::Node grid = node["grid"]) read_grid(grid, study);
    if (const YAML::Node list = node["list"]) read_list(list, study);
  }

  void read_grid(const YAML::Node& node, Study& study) const {
    expect_map(node, "runs/grid");
    check_keys(node, {}, "runs/grid");
    for (const auto& entry : node) {
      StudyGridAxis axis;
      axis.path = entry.first.Scalar();
      axis.location = location(entry.first);
      check_override_path(axis.path, axis.location);
      const std::string key_path = "runs/grid/" + axis.path;
      if (!entry.second.IsSequence() || entry.second.size() == 0)
        throw InputError(
            location(entry.second),
            key_path + ": expected a list of one or more values, e.g. [0.1, 0.2], got " +
                (entry.second.IsSequence() ? std::string("an empty list") : describe(entry.second)));
      for (size_t k = 0; k < entry.second.size(); ++k)
        axis.values.push_back({axis.path, number(entry.second[k], key_path + "[" + std::to_string(k) + "]"),
                               location(entry.second[k])});
      study.grid.push_back(std::move(axis));
    }
  }

  void read_list(const YAML::Node& node, Study& study) const {
    if (!node.IsSequence())
      throw InputError(location(node), "runs/list: expected a list of runs, got " + describe(node));
    for (size_t k = 0; k < node.size(); ++k) {
      const YAML::Node& item = node[k];
      const std::string key_path = "runs/list[" + std::to_string(k) + "]";
      expect_map(item, key_path);
      check_keys(item, listed_run_keys, key_path);
      StudyRunSpec run;
      run.location = location(item);
      if (item["name"]) run.name = text(item["name"], key_path + "/name");
      if (item["overrides"]) run.overrides = overrides(item["overrides"], key_path + "/overrides");
      study.listed_runs.push_back(std::move(run));
    }
  }

  std::filesystem::path file_;
  std::filesystem::path folder_;
};

}  // namespace

Study read_study(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError({file.string(), 0, 0}, "no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& error) {
    SourceLocation where{file.string(), 0, 0};
    if (!error.mark.is_null()) where = {file.string(), error.mark.line + 1, error.mark.column + 1};
    throw InputError(where, "not a valid YAML file: " + error.msg);
  }
  return StudyParser(file).parse(root);
}

}  // namespace talus
