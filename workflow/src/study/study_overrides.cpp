// Override paths and how they change a model: materials/<id>/<parameter>, controls/<name>,
// outputs/<name>.
#include <talus/nearest_name.hpp>
#include <talus/study.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace talus {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// A run setting reached by a path: its bounds and where it goes in the controls.
struct Setting {
  std::string name;
  double lower = -infinity;  ///< inclusive unless lower_exclusive
  bool lower_exclusive = false;
  double upper = infinity;  ///< inclusive
  bool integer = false;
  std::function<void(Controls&, double)> assign;
};

const std::vector<Setting>& control_settings() {
  static const std::vector<Setting> settings = {
      {"end_time", 0.0, true, infinity, false, [](Controls& c, double v) { c.end_time = v; }},
      {"end_cycle", 0.0, false, 9e15, true,
       [](Controls& c, double v) { c.end_cycle = static_cast<int64_t>(v); }},
      {"time_step_scale", 0.0, true, infinity, false, [](Controls& c, double v) { c.time_step_scale = v; }},
      {"minimum_time_step_ratio", 0.0, false, 1.0, false,
       [](Controls& c, double v) { c.minimum_time_step_ratio = v; }},
      {"energy_growth_limit", 1.0, true, infinity, false,
       [](Controls& c, double v) { c.energy_growth_limit = v; }},
  };
  return settings;
}

const std::vector<Setting>& output_settings() {
  static const std::vector<Setting> settings = {
      {"history_interval", 0.0, false, infinity, false,
       [](Controls& c, double v) { c.history_interval = v; }},
      {"field_interval", 0.0, false, infinity, false,
       [](Controls& c, double v) { c.field_output_interval = v; }},
  };
  return settings;
}

std::vector<std::string> names_of(const std::vector<Setting>& settings) {
  std::vector<std::string> names;
  for (const Setting& setting : settings) names.push_back(setting.name);
  return names;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  for (std::string part; std::getline(stream, part, '/');) parts.push_back(part);
  if (!path.empty() && path.back() == '/') parts.emplace_back();
  return parts;
}

/// The setting a controls/ or outputs/ path names; throws with the nearest name.
const Setting& find_setting(const std::vector<std::string>& parts, const std::string& path,
                            const SourceLocation& where) {
  const auto& settings = parts[0] == "controls" ? control_settings() : output_settings();
  if (parts.size() != 2)
    throw InputError(
        where, "'" + path + "': expected " + parts[0] + "/<name>" + suggestion_for("", names_of(settings)));
  for (const Setting& setting : settings)
    if (setting.name == parts[1]) return setting;
  throw InputError(where, "'" + path + "': unknown " + parts[0] + " setting '" + parts[1] + "'" +
                              suggestion_for(parts[1], names_of(settings)));
}

int64_t material_id_of(const std::string& text, const std::string& path, const SourceLocation& where) {
  size_t used = 0;
  int64_t id = 0;
  try {
    id = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size())
    throw InputError(
        where, "'" + path + "': '" + text + "' is not a material id; expected materials/<id>/<parameter>");
  return id;
}

std::string bounds_text(double lower, bool lower_exclusive, double upper) {
  std::ostringstream text;
  text << (lower_exclusive ? "(" : "[") << lower << ", " << upper << (std::isinf(upper) ? ")" : "]");
  return text.str();
}

void check_value(double value, double lower, bool lower_exclusive, double upper, bool integer,
                 const std::string& what, const SourceLocation& where) {
  if (!std::isfinite(value)) throw InputError(where, what + ": expected a finite number");
  const bool below = lower_exclusive ? value <= lower : value < lower;
  if (below || value > upper) {
    std::ostringstream message;
    message << what << " = " << value << " is outside its bounds "
            << bounds_text(lower, lower_exclusive, upper);
    throw InputError(where, message.str());
  }
  if (integer && std::floor(value) != value) throw InputError(where, what + ": expected an integer");
}

void apply_material_override(Model& model, const std::vector<std::string>& parts, const StudyOverride& item) {
  const int64_t id = material_id_of(parts[1], item.path, item.location);
  const auto found = model.materials.find(id);
  if (found == model.materials.end()) {
    std::string ids;
    for (const auto& [known, material] : model.materials)
      ids += (ids.empty() ? "" : ", ") + std::to_string(known);
    throw InputError(item.location, "'" + item.path + "': there is no material " + parts[1] +
                                        " in the deck (materials: " + (ids.empty() ? "none" : ids) + ")");
  }
  MaterialDefinition& material = found->second;
  const int k = material.parameter_index(parts[2]);
  if (k < 0) {
    std::vector<std::string> names;
    for (uint32_t p = 0; p < material.kind->n_parameters; ++p)
      names.push_back(material.kind->parameters[p].name);
    throw InputError(item.location, "'" + item.path + "': material " + parts[1] + " (" + material.kind->name +
                                        ") has no parameter '" + parts[2] + "'" +
                                        suggestion_for(parts[2], names));
  }
  const talus_parameter& parameter = material.kind->parameters[k];
  check_value(item.value, parameter.lower_bound, false, parameter.upper_bound,
              (parameter.flags & TALUS_PARAMETER_INTEGER) != 0, "'" + item.path + "' (" + parameter.doc + ")",
              item.location);
  material.props[static_cast<size_t>(k)] = item.value;
}

}  // namespace

const std::vector<std::string>& control_names() {
  static const std::vector<std::string> names = names_of(control_settings());
  return names;
}

const std::vector<std::string>& output_setting_names() {
  static const std::vector<std::string> names = names_of(output_settings());
  return names;
}

void check_override_path(const std::string& path, const SourceLocation& where) {
  const auto parts = split_path(path);
  const std::string root = parts.empty() ? std::string() : parts[0];
  if (root == "parameters") {
    // The deck reader checks that the deck defines the name; here only the shape is checked.
    if (parts.size() != 2 || parts[1].empty())
      throw InputError(where, "'" + path + "': expected parameters/<name>, the name of a deck *PARAMETER");
    return;
  }
  if (root == "materials") {
    if (parts.size() != 3 || parts[2].empty())
      throw InputError(where, "'" + path + "': expected materials/<id>/<parameter>, e.g. materials/1/E");
    material_id_of(parts[1], path, where);
    return;
  }
  if (root == "controls" || root == "outputs") {
    find_setting(parts, path, where);
    return;
  }
  throw InputError(
      where, "'" + path +
                 "': unknown parameter path; it starts with materials/, parameters/, controls/ or outputs/" +
                 suggestion_for(root, {"materials", "parameters", "controls", "outputs"}));
}

void apply_study_overrides(Model& model, const std::vector<StudyOverride>& overrides) {
  for (const StudyOverride& item : overrides) {
    check_override_path(item.path, item.location);
    const auto parts = split_path(item.path);
    if (parts[0] == "materials") {
      apply_material_override(model, parts, item);
      continue;
    }
    if (parts[0] == "parameters") continue;  // applied when the deck is read (read_study_model)
    const Setting& setting = find_setting(parts, item.path, item.location);
    check_value(item.value, setting.lower, setting.lower_exclusive, setting.upper, setting.integer,
                "'" + item.path + "'", item.location);
    setting.assign(model.controls, item.value);
  }
}

}  // namespace talus
