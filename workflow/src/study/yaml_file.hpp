// Reading a YAML file (a study, an injury section, a role-binding file) with every error naming
// the file, line and column (yaml-cpp's 0-based Mark, reported 1-based) and the key path: the
// checks the readers share.
#pragma once

#include <talus/error.hpp>
#include <talus/nearest_name.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace talus {

/// How a node reads in a message: a list, a mapping, nothing, or its text in quotes.
inline std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "'" + node.Scalar() + "'";
  }
}

/// A key path: parent/key, or key at the top.
inline std::string joined(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "/" + key;
}

/// Locations, keys and scalars of one YAML file, with its name in every message.
class YamlFile {
 public:
  explicit YamlFile(std::filesystem::path file) : file_(std::move(file)) {}

  SourceLocation location(const YAML::Node& node) const {
    SourceLocation where{file_.string(), 0, 0};
    if (node.IsDefined() && !node.Mark().is_null()) {
      where.line = node.Mark().line + 1;
      where.column = node.Mark().column + 1;
    }
    return where;
  }

  void expect_map(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsMap())
      throw InputError(location(node),
                       key_path + ": expected a mapping of keys to values, got " + describe(node));
  }

  /// Every key a plain name, once; with `valid` non-empty, one of them (else the nearest).
  void check_keys(const YAML::Node& map, const std::vector<std::string>& valid,
                  const std::string& parent) const {
    std::set<std::string> seen;
    for (const auto& entry : map) {
      if (!entry.first.IsScalar())
        throw InputError(location(entry.first), "a key must be a plain name, got " + describe(entry.first));
      const std::string key = entry.first.Scalar();
      if (!valid.empty() && std::find(valid.begin(), valid.end(), key) == valid.end())
        throw InputError(location(entry.first),
                         "unknown key '" + joined(parent, key) + "'" + suggestion_for(key, valid));
      if (!seen.insert(key).second)
        throw InputError(location(entry.first), "key '" + joined(parent, key) + "' is given twice");
    }
  }

  std::string text(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsScalar() || node.Scalar().empty())
      throw InputError(location(node), key_path + ": expected a text, got " + describe(node));
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key_path) const {
    double value = 0.0;
    bool ok = node.IsScalar();
    if (ok) {
      try {
        value = node.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || !std::isfinite(value))
      throw InputError(location(node), key_path + ": expected a number, got " + describe(node));
    return value;
  }

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace talus
