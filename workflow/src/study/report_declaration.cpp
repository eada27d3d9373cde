#include "report_declaration_parser.hpp"
#include "yaml_file.hpp"

#include <talus/sdk/cfc_filter.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace talus::report {
namespace {

class DeclarationParser {
 public:
  explicit DeclarationParser(std::filesystem::path file) : file_(file), yaml_(std::move(file)) {}

  /// `root` is the mapping of the declaration's keys (title, plots, notes).
  ReportDeclaration parse(const YAML::Node& root) {
    ReportDeclaration declaration;
    if (root.IsNull()) return declaration;
    expect_map(root, "report");
    check_keys(root, {"title", "plots", "notes"}, "report");
    if (root["title"]) declaration.title = scalar(root["title"], "report/title");
    if (root["notes"]) declaration.notes = scalar(root["notes"], "report/notes");
    if (const YAML::Node plots = root["plots"]) {
      if (!plots.IsSequence()) throw InputError(location(plots), "report/plots: expected a list of plots");
      for (std::size_t k = 0; k < plots.size(); ++k) declaration.plots.push_back(plot(plots[k], k));
    }
    return declaration;
  }

 private:
  // Locations, mappings and keys as every YAML file of the project checks them (yaml_file.hpp).
  SourceLocation location(const YAML::Node& node) const { return yaml_.location(node); }
  void expect_map(const YAML::Node& node, const std::string& key) const { yaml_.expect_map(node, key); }
  void check_keys(const YAML::Node& map, const std::vector<std::string>& valid,
                  const std::string& parent) const {
    yaml_.check_keys(map, valid, parent);
  }

  std::string scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) throw InputError(location(node), key + ": expected a value");
    return node.Scalar();
  }

  double real(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(location(node), key + ": expected a number, got '" + scalar(node, key) + "'");
    }
  }

  std::filesystem::path path(const YAML::Node& node, const std::string& key) const {
    const std::filesystem::path given = scalar(node, key);
    return given.is_absolute() ? given : file_.parent_path() / given;
  }

  AxisDeclaration axis(const YAML::Node& node, const std::string& key) const {
    AxisDeclaration declaration;
    if (node.IsScalar()) {  // the short form: x: "file.csv:column"
      declaration.channel = node.Scalar();
      split_channel(declaration.channel, location(node));
      return declaration;
    }
    expect_map(node, key);
    check_keys(node, {"channel", "label", "unit", "cfc", "scale", "abs"}, key);
    if (!node["channel"]) throw InputError(location(node), key + ": no channel (\"file.csv:column\")");
    declaration.channel = scalar(node["channel"], key + "/channel");
    split_channel(declaration.channel, location(node["channel"]));
    if (node["label"]) declaration.label = scalar(node["label"], key + "/label");
    if (node["unit"]) declaration.unit = scalar(node["unit"], key + "/unit");
    if (node["scale"]) declaration.scale = real(node["scale"], key + "/scale");
    if (node["abs"]) {
      try {
        declaration.absolute = node["abs"].as<bool>();
      } catch (const YAML::Exception&) {
        throw InputError(location(node["abs"]), key + "/abs: expected true or false");
      }
    }
    if (node["cfc"]) {
      const double cfc = real(node["cfc"], key + "/cfc");
      // Checked before the conversion to int: 1e12, .inf or .nan would be undefined to convert,
      // and 180.5 would silently become 180 (the range is that of `talus injury --cfc`).
      const bool whole = cfc >= 0.0 && cfc <= 100000.0 && cfc == std::floor(cfc);
      if (!whole || (cfc != 0 && !sdk::is_cfc_class(static_cast<int>(cfc))))
        throw InputError(location(node["cfc"]), key + "/cfc: " + scalar(node["cfc"], key) +
                                                    " is not a J211 class (60, 180, 600, 1000)");
      declaration.cfc = static_cast<int>(cfc);
    }
    return declaration;
  }

  ResponseDeclaration plot(const YAML::Node& node, std::size_t index) const {
    const std::string key = "report/plots/" + std::to_string(index + 1);
    expect_map(node, key);
    check_keys(node, {"title", "x", "y", "corridor", "reference"}, key);
    ResponseDeclaration response;
    response.location = location(node);
    if (!node["x"] || !node["y"]) throw InputError(location(node), key + ": a plot needs x: and y:");
    response.x = axis(node["x"], key + "/x");
    response.y = axis(node["y"], key + "/y");
    response.title = node["title"] ? scalar(node["title"], key + "/title")
                                   : response.y.channel + " against " + response.x.channel;
    if (const YAML::Node corridor = node["corridor"]) {
      expect_map(corridor, key + "/corridor");
      check_keys(corridor, {"lower", "upper"}, key + "/corridor");
      if (!corridor["lower"] || !corridor["upper"])
        throw InputError(location(corridor), key + "/corridor: give lower: and upper: files");
      response.corridor_lower = path(corridor["lower"], key + "/corridor/lower");
      response.corridor_upper = path(corridor["upper"], key + "/corridor/upper");
    }
    if (node["reference"]) response.reference = path(node["reference"], key + "/reference");
    return response;
  }

  std::filesystem::path file_;
  YamlFile yaml_;
};

}  // namespace

std::pair<std::string, std::string> split_channel(const std::string& channel, const SourceLocation& where) {
  const std::size_t colon = channel.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == channel.size())
    throw InputError(where, "channel '" + channel + "': expected \"file.csv:column\"");
  return {channel.substr(0, colon), channel.substr(colon + 1)};
}

ReportDeclaration read_report_declaration(const std::filesystem::path& file) {
  YAML::Node document;
  try {
    document = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError({file.string(), 0, 0}, "cannot read the report declaration");
  } catch (const YAML::ParserException& problem) {
    throw InputError({file.string(), problem.mark.line + 1, problem.mark.column + 1}, problem.msg);
  }
  if (document.IsMap() && document["report"]) return parse_report_section(document["report"], file);
  return parse_report_section(document, file);
}

ReportDeclaration parse_report_section(const YAML::Node& section, const std::filesystem::path& file) {
  return DeclarationParser(file).parse(section);
}

}  // namespace talus::report
