// sensors: in a study. The keys answer to the card fields:
//   kind: coordinate | velocity | acceleration   *SENSOR_DEFINE_NODE CTYPE COORD, VEL, ACC
//         node: NODE1, node2: NODE2 (optional)
//   kind: accelerometer                          *ELEMENT_SEATBELT_ACCELEROMETER
//         nodes: [NID1, NID2, NID3], igrav: 0 | 1
//   kind: angle                                  *SENSOR_DEFINE_ANGLE
//         nodes: [N1, N2, N3], axis: [NX, NY, NZ] (optional: zero, the angle in space)
//   kind: element                                *SENSOR_DEFINE_ELEMENT(_SET)
//         element: ELEMID or set: a *SET_SOLID id, element_type: SOLID | DISC-ELE,
//         quantity: STRESS | STRAIN | DLEN | FAIL, component: XX ... VM, set_option: AVG ...
// and id: the SENSID (the history file's number).
#include "study_sensors.hpp"

#include <talus/nearest_name.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace talus {
namespace {

using Kind = NodeSensorDefinition::Kind;

const std::vector<std::string> kind_names = {"coordinate",    "velocity", "acceleration",
                                             "accelerometer", "angle",    "element"};
const std::vector<std::string> sensor_keys = {"id",       "kind",      "node",      "node2", "nodes",
                                              "axis",     "igrav",     "element",   "set",   "element_type",
                                              "quantity", "component", "set_option"};

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::toupper(c); });
  return text;
}

class SensorReader {
 public:
  explicit SensorReader(std::filesystem::path file) : file_(std::move(file)) {}

  SourceLocation location(const YAML::Node& node) const {
    SourceLocation where{file_.string(), 0, 0};
    if (node.IsDefined() && !node.Mark().is_null())
      where = {file_.string(), node.Mark().line + 1, node.Mark().column + 1};
    return where;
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
    if (!ok || !std::isfinite(value)) throw InputError(location(node), key_path + ": expected a number");
    return value;
  }

  int64_t identifier(const YAML::Node& node, const std::string& key_path) const {
    const double value = number(node, key_path);
    if (!(value >= 1 && value < 9.0e15) || value != std::floor(value))
      throw InputError(location(node), key_path + ": expected a positive whole number");
    return static_cast<int64_t>(value);
  }

  std::string text(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsScalar() || node.Scalar().empty())
      throw InputError(location(node), key_path + ": expected a text");
    return node.Scalar();
  }

  /// A list of exactly `count` values.
  YAML::Node list(const YAML::Node& node, size_t count, const std::string& key_path,
                  const std::string& what) const {
    if (!node.IsSequence() || node.size() != count)
      throw InputError(location(node),
                       key_path + ": expected a list of " + std::to_string(count) + " " + what);
    return node;
  }

  const YAML::Node& required(const YAML::Node& item, const std::string& key, const std::string& key_path,
                             const std::string& what) const {
    if (!item[key])
      throw InputError(location(item), key_path + ": this sensor needs '" + key + ":' (" + what + ")");
    return item;
  }

  /// Only the keys a kind uses: a key of another kind is a mistake worth naming.
  void allow_only(const YAML::Node& item, const std::vector<std::string>& allowed, const std::string& kind,
                  const std::string& key_path) const {
    for (const auto& entry : item) {
      const std::string key = entry.first.Scalar();
      if (std::find(sensor_keys.begin(), sensor_keys.end(), key) == sensor_keys.end())
        throw InputError(location(entry.first),
                         "unknown key '" + key_path + "/" + key + "'" + suggestion_for(key, sensor_keys));
      if (key != "id" && key != "kind" && std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        throw InputError(
            location(entry.first), key_path + "/" + key + ": a " + kind + " sensor does not take '" + key +
                                       "' (it takes id, kind, " +
                                       [&] {
                                         std::string names;
                                         for (const auto& name : allowed)
                                           names += (names.empty() ? "" : ", ") + name;
                                         return names;
                                       }() +
                                       ")");
    }
  }

  NodeSensorDefinition node_sensor(const YAML::Node& item, const std::string& kind,
                                   const std::string& key_path) const {
    NodeSensorDefinition sensor;
    sensor.id = identifier(item["id"], key_path + "/id");
    sensor.location = location(item);
    if (kind == "coordinate" || kind == "velocity" || kind == "acceleration") {
      allow_only(item, {"node", "node2"}, kind, key_path);
      sensor.kind = kind == "coordinate" ? Kind::coordinate
                    : kind == "velocity" ? Kind::velocity
                                         : Kind::acceleration;
      required(item, "node", key_path, "NODE1, the node measured");
      sensor.node_ids[0] = identifier(item["node"], key_path + "/node");
      if (item["node2"]) sensor.node_ids[1] = identifier(item["node2"], key_path + "/node2");
      return sensor;
    }
    const bool accelerometer = kind == "accelerometer";
    allow_only(item,
               accelerometer ? std::vector<std::string>{"nodes", "igrav"}
                             : std::vector<std::string>{"nodes", "axis"},
               kind, key_path);
    sensor.kind = accelerometer ? Kind::accelerometer : Kind::angle;
    required(item, "nodes", key_path,
             accelerometer
                 ? "[NID1, NID2, NID3]: the origin, a node on local x, a node in the local x-y plane"
                 : "[N1, N2, N3]: the angle is from N1->N2 to N2->N3");
    const YAML::Node nodes = list(item["nodes"], 3, key_path + "/nodes", "node ids");
    for (size_t a = 0; a < 3; ++a)
      sensor.node_ids[a] = identifier(nodes[a], key_path + "/nodes[" + std::to_string(a) + "]");
    if (accelerometer && item["igrav"]) {
      const double igrav = number(item["igrav"], key_path + "/igrav");
      if (igrav != 0 && igrav != 1)
        throw InputError(location(item["igrav"]),
                         key_path + "/igrav: 0 keeps the body-load acceleration, 1 removes it");
      sensor.remove_body_loads = igrav == 1;
    }
    if (!accelerometer && item["axis"]) {
      const YAML::Node axis = list(item["axis"], 3, key_path + "/axis", "numbers [NX, NY, NZ]");
      for (size_t i = 0; i < 3; ++i)
        sensor.axis[i] = number(axis[i], key_path + "/axis[" + std::to_string(i) + "]");
    }
    return sensor;
  }

  ElementSensorDefinition element_sensor(const YAML::Node& item, const std::string& key_path) const {
    allow_only(item, {"element", "set", "element_type", "quantity", "component", "set_option"}, "element",
               key_path);
    ElementSensorDefinition sensor;
    sensor.id = identifier(item["id"], key_path + "/id");
    sensor.location = location(item);
    if (item["element"].IsDefined() == item["set"].IsDefined())
      throw InputError(location(item),
                       key_path +
                           ": an element sensor takes 'element:' (an element id) or 'set:' (a "
                           "*SET_SOLID id), one of them");
    sensor.is_set = item["set"].IsDefined();
    sensor.element_id =
        identifier(item[sensor.is_set ? "set" : "element"], key_path + (sensor.is_set ? "/set" : "/element"));
    if (item["element_type"])
      sensor.element_type = upper(text(item["element_type"], key_path + "/element_type"));
    if (sensor.element_type != "SOLID" && sensor.element_type != "DISC-ELE")
      throw InputError(location(item["element_type"]), key_path + "/element_type: " + sensor.element_type +
                                                           " is not supported yet (SOLID or DISC-ELE)");
    if (sensor.is_set && sensor.element_type != "SOLID")
      throw InputError(location(item["set"]), key_path + "/set: sets of " + sensor.element_type +
                                                  " elements are not supported yet (a *SET_SOLID)");
    required(item, "quantity", key_path, "STRESS, STRAIN, DLEN or FAIL");
    const YAML::Node quantity = item["quantity"];
    sensor.quantity = upper(text(quantity, key_path + "/quantity"));
    const bool solid = sensor.element_type == "SOLID";
    const bool supported = sensor.quantity == "FAIL" ||
                           (solid && (sensor.quantity == "STRESS" || sensor.quantity == "STRAIN")) ||
                           (!solid && sensor.quantity == "DLEN");
    if (!supported)
      throw InputError(location(quantity), key_path + "/quantity: " + sensor.quantity +
                                               " is not supported for " + sensor.element_type +
                                               (solid ? " (STRESS, STRAIN or FAIL)" : " (DLEN or FAIL)"));
    if (item["component"]) sensor.component = upper(text(item["component"], key_path + "/component"));
    if (sensor.quantity == "STRESS" || sensor.quantity == "STRAIN") {
      static const std::vector<std::string> components = {"XX",    "YY",    "ZZ",    "XY",   "YZ",   "ZX",
                                                          "PRIN1", "PRIN2", "PRIN3", "HYDR", "MAXS", "VM"};
      const bool known =
          std::find(components.begin(), components.end(), sensor.component) != components.end();
      if (!known || (sensor.component == "VM" && sensor.quantity == "STRAIN"))
        throw InputError(location(item["component"].IsDefined() ? item["component"] : item),
                         key_path + "/component: '" + sensor.component + "' is not supported for " +
                             sensor.quantity +
                             " (XX YY ZZ XY YZ ZX PRIN1 PRIN2 PRIN3 HYDR MAXS, and VM for STRESS)" +
                             suggestion_for(sensor.component, components));
    } else if (item["component"]) {
      throw InputError(location(item["component"]),
                       key_path + "/component: " + sensor.quantity + " takes no component");
    }
    if (item["set_option"]) {
      if (!sensor.is_set)
        throw InputError(location(item["set_option"]), key_path + "/set_option: only for a set");
      sensor.set_option = upper(text(item["set_option"], key_path + "/set_option"));
      if (sensor.set_option != "AVG" && sensor.set_option != "MAX" && sensor.set_option != "MIN" &&
          sensor.set_option != "SUM")
        throw InputError(location(item["set_option"]), key_path + "/set_option: " + sensor.set_option +
                                                           " is not supported (AVG, MAX, MIN or SUM)");
    }
    return sensor;
  }

 private:
  std::filesystem::path file_;
};

/// Node sensors share ids within a family: COORD/VEL/ACC, accelerometers, angles (as the cards).
int family(Kind kind) {
  return kind == Kind::accelerometer ? 1 : kind == Kind::angle ? 2 : 0;
}

}  // namespace

void read_study_sensors(const YAML::Node& section, const std::filesystem::path& file, Study& study) {
  const SensorReader reader(file);
  if (section.IsNull()) return;
  if (!section.IsSequence())
    throw InputError(reader.location(section),
                     "sensors: expected a list of sensors, e.g. - {id: 1, kind: angle, ...}");
  for (size_t k = 0; k < section.size(); ++k) {
    const YAML::Node item = section[k];
    const std::string key_path = "sensors[" + std::to_string(k) + "]";
    if (!item.IsMap())
      throw InputError(reader.location(item), key_path + ": expected a mapping of keys to values");
    if (!item["id"])
      throw InputError(reader.location(item), key_path + ": a sensor needs 'id:' (its SENSID)");
    if (!item["kind"])
      throw InputError(reader.location(item),
                       key_path +
                           ": a sensor needs 'kind:' (coordinate, velocity, acceleration, "
                           "accelerometer, angle or element)");
    const std::string kind = reader.text(item["kind"], key_path + "/kind");
    if (std::find(kind_names.begin(), kind_names.end(), kind) == kind_names.end())
      throw InputError(reader.location(item["kind"]),
                       key_path + "/kind: no sensor kind '" + kind + "'" + suggestion_for(kind, kind_names) +
                           " (coordinate, velocity, acceleration, accelerometer, angle, element)");
    if (kind == "element")
      study.element_sensors.push_back(reader.element_sensor(item, key_path));
    else
      study.node_sensors.push_back(reader.node_sensor(item, kind, key_path));
  }
}

void add_study_sensors(const Study& study, Model& model) {
  for (const NodeSensorDefinition& sensor : study.node_sensors) {
    for (const NodeSensorDefinition& other : model.node_sensors)
      if (family(other.kind) == family(sensor.kind) && other.id == sensor.id)
        throw InputError(sensor.location, "sensor id " + std::to_string(sensor.id) +
                                              " is defined twice (the first at " +
                                              other.location.to_string() + ")");
    model.node_sensors.push_back(sensor);
  }
  for (const ElementSensorDefinition& sensor : study.element_sensors) {
    for (const ElementSensorDefinition& other : model.element_sensors)
      if (other.id == sensor.id)
        throw InputError(sensor.location, "element sensor id " + std::to_string(sensor.id) +
                                              " is defined twice (the first at " +
                                              other.location.to_string() + ")");
    model.element_sensors.push_back(sensor);
  }
}

}  // namespace talus
