// The `injury:` section and the role-binding file, read with yaml-cpp. Every error names the
// file, line and column (yaml-cpp's 0-based Mark, reported 1-based) and the key path.
#include "injury_spec_reader.hpp"

#include "../study/yaml_file.hpp"

#include <talus/nearest_name.hpp>

#include <cmath>
#include <set>

namespace talus {
namespace {

const std::vector<std::string> section_keys = {"bindings", "criteria"};
const std::vector<std::string> criterion_keys = {"name",       "criterion", "channels",
                                                 "parameters", "cfc",       "sample_rate"};

YAML::Node load_yaml(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError({file.string(), 0, 0}, "no such file");
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& error) {
    SourceLocation where{file.string(), 0, 0};
    if (!error.mark.is_null()) where = {file.string(), error.mark.line + 1, error.mark.column + 1};
    throw InputError(where, "not a valid YAML file: " + error.msg);
  }
}

InjuryCriterionSpec read_criterion(const YamlFile& yaml, const YAML::Node& node,
                                   const std::string& key_path) {
  yaml.expect_map(node, key_path);
  yaml.check_keys(node, criterion_keys, key_path);
  InjuryCriterionSpec criterion;
  criterion.location = yaml.location(node);
  if (!node["name"])
    throw InputError(criterion.location,
                     key_path + ": a criterion needs 'name:' (its instance name, e.g. mcl_rupture)");
  if (!node["criterion"])
    throw InputError(criterion.location,
                     key_path + ": a criterion needs 'criterion:' (its kind, e.g. hic; talus injury list)");
  criterion.name = yaml.text(node["name"], key_path + "/name");
  criterion.criterion = yaml.text(node["criterion"], key_path + "/criterion");
  if (const YAML::Node channels = node["channels"]; channels && !channels.IsNull()) {
    yaml.expect_map(channels, key_path + "/channels");
    yaml.check_keys(channels, {}, key_path + "/channels");
    for (const auto& entry : channels)
      criterion.channels.push_back({entry.first.Scalar(),
                                    yaml.text(entry.second, key_path + "/channels/" + entry.first.Scalar()),
                                    yaml.location(entry.second)});
  }
  if (const YAML::Node parameters = node["parameters"]; parameters && !parameters.IsNull()) {
    yaml.expect_map(parameters, key_path + "/parameters");
    yaml.check_keys(parameters, {}, key_path + "/parameters");
    for (const auto& entry : parameters)
      criterion.parameters[entry.first.Scalar()] =
          yaml.number(entry.second, key_path + "/parameters/" + entry.first.Scalar());
  }
  if (const YAML::Node cfc = node["cfc"]; cfc && !cfc.IsNull()) {
    yaml.expect_map(cfc, key_path + "/cfc");
    yaml.check_keys(cfc, {}, key_path + "/cfc");
    for (const auto& entry : cfc) {
      const double value = yaml.number(entry.second, key_path + "/cfc/" + entry.first.Scalar());
      if (value < 0 || value > 100000 || value != std::floor(value))
        throw InputError(yaml.location(entry.second),
                         key_path + "/cfc/" + entry.first.Scalar() +
                             ": the channel class must be a whole number (60, 180, 600, 1000; 0 = none)");
      criterion.cfc[entry.first.Scalar()] = static_cast<int>(value);
    }
  }
  if (const YAML::Node rate = node["sample_rate"]) {
    criterion.sample_rate = yaml.number(rate, key_path + "/sample_rate");
    if (!(criterion.sample_rate > 0))
      throw InputError(yaml.location(rate), key_path + "/sample_rate: expected a rate above 0 Hz");
  }
  return criterion;
}

}  // namespace

RoleBindings read_role_bindings(const std::filesystem::path& file) {
  const YamlFile yaml(file);
  const YAML::Node root = load_yaml(file);
  RoleBindings bindings;
  bindings.file = file;
  if (root.IsNull()) throw InputError(yaml.location(root), "the binding file is empty; it needs 'roles:'");
  yaml.expect_map(root, "the binding file");
  yaml.check_keys(root, {"roles"}, "");
  const YAML::Node roles = root["roles"];
  if (!roles)
    throw InputError({file.string(), 1, 1}, "the binding file has no 'roles:' (model role -> FILE:COLUMNS)");
  yaml.expect_map(roles, "roles");
  yaml.check_keys(roles, {}, "roles");
  for (const auto& entry : roles) {
    const std::string role = entry.first.Scalar();
    const SourceLocation where = yaml.location(entry.second);
    const std::string text = yaml.text(entry.second, "roles/" + role);
    if (!is_channel_reference(text))
      throw InputError(
          where, "roles/" + role +
                     ": expected FILE:COLUMN[,COLUMN...] (a file of the run's histories/), got '" + text +
                     "'");
    bindings.roles[role] = {parse_channel_reference(text, where), where};
  }
  return bindings;
}

InjurySpec parse_injury_section(const YAML::Node& section, const std::filesystem::path& file) {
  const YamlFile yaml(file);
  InjurySpec spec;
  spec.file = file;
  if (section.IsNull()) return spec;
  yaml.expect_map(section, "injury");
  yaml.check_keys(section, section_keys, "injury");
  if (const YAML::Node bindings = section["bindings"])
    spec.bindings = read_role_bindings(file.parent_path() / yaml.text(bindings, "injury/bindings"));
  const YAML::Node criteria = section["criteria"];
  if (!criteria || criteria.IsNull()) return spec;
  if (!criteria.IsSequence())
    throw InputError(yaml.location(criteria),
                     "injury/criteria: expected a list of criteria, got " + describe(criteria));
  std::map<std::string, SourceLocation> names;
  for (size_t k = 0; k < criteria.size(); ++k) {
    InjuryCriterionSpec criterion =
        read_criterion(yaml, criteria[k], "injury/criteria[" + std::to_string(k) + "]");
    const auto [first, inserted] = names.emplace(criterion.name, criterion.location);
    if (!inserted)
      throw InputError(criterion.location, "criterion name '" + criterion.name +
                                               "' is used twice (first at " + first->second.to_string() +
                                               "); each instance needs its own name");
    spec.criteria.push_back(std::move(criterion));
  }
  return spec;
}

InjurySpec read_injury_spec(const std::filesystem::path& file) {
  const YamlFile yaml(file);
  const YAML::Node root = load_yaml(file);
  if (root.IsNull()) throw InputError(yaml.location(root), "the file is empty; it needs 'injury:'");
  yaml.expect_map(root, "the file");
  // A study keeps its other keys (the study reader checks them); a standalone file has only injury:.
  if (!root["deck"]) yaml.check_keys(root, {"injury"}, "");
  const YAML::Node section = root["injury"];
  if (!section) throw InputError({file.string(), 1, 1}, "the file has no 'injury:' section");
  return parse_injury_section(section, file);
}

}  // namespace talus
