// Element sensors (see element_sensors.hpp for what each one measures).
#include "element_sensors.hpp"

#include <talus/tensor3.hpp>
#include "../output/output_units.hpp"
#include "../solver/element_block.hpp"

#include <talus/error.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace talus {
namespace {

using Voigt = std::array<double, 6>;

/// The family keyword of an ETYPE.
const char* family_of(const std::string& element_type) {
  return element_type == "SOLID" ? "*ELEMENT_SOLID" : "*ELEMENT_DISCRETE";
}

/// Natural coordinates of the eight nodes of a hexahedron in LS-DYNA's order.
constexpr double hex_corners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

/// dx/dxi of the element's nodes in `field` at its centre: trilinear hex (8 nodes) or linear tet.
Tensor3 centre_jacobian(const ElementBlock& block, int slot,
                        const std::array<std::vector<double>, 3>& field) {
  Tensor3 jacobian{};
  auto node = [&](int a) {
    return static_cast<size_t>(block.connectivity[static_cast<size_t>(a * block.ld + slot)]);
  };
  if (block.n_nodes == 4) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) jacobian[i][j] = field[i][node(j + 1)] - field[i][node(0)];
    return jacobian;
  }
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) jacobian[i][j] += field[i][node(a)] * hex_corners[a][j] / 8.0;
  return jacobian;
}

double component_of(const Voigt& tensor, const std::string& component, bool is_stress) {
  static const char* names[6] = {"XX", "YY", "ZZ", "XY", "YZ", "ZX"};
  for (size_t c = 0; c < 6; ++c)
    if (component == names[c]) return tensor[c];
  if (component == "HYDR") return (tensor[0] + tensor[1] + tensor[2]) / 3.0;
  if (is_stress && component == "VM") {
    const double s0 = tensor[0], s1 = tensor[1], s2 = tensor[2];
    return std::sqrt(0.5 * ((s0 - s1) * (s0 - s1) + (s1 - s2) * (s1 - s2) + (s2 - s0) * (s2 - s0)) +
                     3.0 * (tensor[3] * tensor[3] + tensor[4] * tensor[4] + tensor[5] * tensor[5]));
  }
  std::array<double, 3> principal{};
  Tensor3 vectors{};
  tensor3::symmetric_eigen(tensor3::from_voigt(tensor), principal, vectors);
  std::sort(principal.begin(), principal.end(), std::greater<>());
  if (component == "PRIN1") return principal[0];
  if (component == "PRIN2") return principal[1];
  if (component == "PRIN3") return principal[2];
  return 0.5 * (principal[0] - principal[2]);  // MAXS (the card reader admits nothing else)
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace

ElementSensors::ElementSensors(const Model& model, const std::vector<std::unique_ptr<ElementBlock>>& blocks) {
  // Element id -> (block, slot) per family, built once when a sensor first asks for the family:
  // a set of thousands of elements is then resolved in linear, not quadratic, time.
  std::map<std::string, std::unordered_map<int64_t, Member>> slots_by_family;
  auto slots_of = [&](const std::string& family) -> const std::unordered_map<int64_t, Member>& {
    const auto [entry, inserted] = slots_by_family.try_emplace(family);
    if (inserted)
      for (size_t b = 0; b < blocks.size(); ++b)
        if (family == blocks[b]->family)
          for (int e = 0; e < blocks[b]->n; ++e)
            entry->second.emplace(blocks[b]->element_ids[static_cast<size_t>(e)], Member{b, e});
    return entry->second;
  };
  for (const ElementSensorDefinition& definition : model.element_sensors) {
    Sensor sensor;
    sensor.definition = &definition;
    std::vector<int64_t> ids{definition.element_id};
    if (definition.is_set) {
      const auto set = model.solid_sets.find(definition.element_id);
      if (set == model.solid_sets.end())
        throw InputError(definition.location, "*SENSOR_DEFINE_ELEMENT_SET " + std::to_string(definition.id) +
                                                  ": no *SET_SOLID " + std::to_string(definition.element_id));
      ids = set->second.element_ids;
    }
    const std::string family = family_of(definition.element_type);
    const auto& slots = slots_of(family);
    for (int64_t id : ids) {
      const auto slot = slots.find(id);
      if (slot == slots.end())
        throw InputError(definition.location, "element sensor " + std::to_string(definition.id) +
                                                  ": no deformable " + family.substr(1) + " " +
                                                  std::to_string(id) +
                                                  " (rigid parts' elements are not computed)");
      sensor.members.push_back(slot->second);
      const ElementBlock& block = *blocks[sensor.members.back().block];
      if (definition.element_type == "SOLID" && definition.quantity == "STRAIN" && block.n_nodes != 8 &&
          block.n_nodes != 4)
        throw InputError(definition.location, "element sensor " + std::to_string(definition.id) +
                                                  ": STRAIN needs a hexahedron or a tetrahedron");
    }
    if (definition.quantity == "DLEN")
      for (const Member& member : sensor.members) {
        const ElementBlock& block = *blocks[member.block];
        double length = 0.0;
        for (int i = 0; i < 3; ++i) {
          const auto a = static_cast<size_t>(block.connectivity[static_cast<size_t>(member.slot)]);
          const auto b = static_cast<size_t>(block.connectivity[static_cast<size_t>(block.ld + member.slot)]);
          length += std::pow(model.nodes.reference[static_cast<size_t>(i)][b] -
                                 model.nodes.reference[static_cast<size_t>(i)][a],
                             2);
        }
        sensor.initial_length.push_back(std::sqrt(length));
      }
    sensors_.push_back(std::move(sensor));
  }
}

SensorColumns ElementSensors::columns(size_t k, const Model& model) const {
  const ElementSensorDefinition& definition = *sensors_[k].definition;
  const OutputUnits units = output_units(model);
  std::string name = lower(definition.quantity), unit = units.dimensionless;
  if (definition.quantity == "STRESS" || definition.quantity == "STRAIN")
    name = lower(definition.component) + "_" + name;
  if (definition.quantity == "STRESS") unit = units.stress;
  if (definition.quantity == "DLEN") unit = units.length;
  if (definition.is_set) name = lower(definition.set_option) + "_" + name;
  return {"element_sensor_" + std::to_string(definition.id), {"t", name}, {units.time, unit}};
}

std::vector<double> ElementSensors::sample(size_t k, double time,
                                           const std::vector<std::unique_ptr<ElementBlock>>& blocks,
                                           const std::array<std::vector<double>, 3>& position,
                                           const std::array<std::vector<double>, 3>& reference) const {
  const Sensor& sensor = sensors_[k];
  const ElementSensorDefinition& definition = *sensor.definition;
  const bool field = definition.quantity == "STRESS" || definition.quantity == "STRAIN";
  std::vector<double> values;
  for (size_t m = 0; m < sensor.members.size(); ++m) {
    const ElementBlock& block = *blocks[sensor.members[m].block];
    const int slot = sensor.members[m].slot;
    const bool alive = block.alive.empty() || block.alive[static_cast<size_t>(slot)] != 0;
    if (definition.quantity == "FAIL") {
      values.push_back(alive ? 0.0 : 1.0);
    } else if (definition.quantity == "DLEN") {
      double length = 0.0;
      const auto a = static_cast<size_t>(block.connectivity[static_cast<size_t>(slot)]);
      const auto b = static_cast<size_t>(block.connectivity[static_cast<size_t>(block.ld + slot)]);
      for (size_t i = 0; i < 3; ++i)
        length += (position[i][b] - position[i][a]) * (position[i][b] - position[i][a]);
      values.push_back(std::sqrt(length) - sensor.initial_length[m]);
    } else if (alive) {
      Voigt tensor{};
      if (definition.quantity == "STRESS") {
        for (size_t c = 0; c < 6; ++c)
          tensor[c] = block.stress[static_cast<size_t>(block.current)]
                                  [c * static_cast<size_t>(block.ld) + static_cast<size_t>(slot)];
      } else {
        const Tensor3 f = tensor3::multiply(centre_jacobian(block, slot, position),
                                            tensor3::inverse(centre_jacobian(block, slot, reference)));
        tensor = tensor3::logarithmic_strain(f);
      }
      values.push_back(component_of(tensor, definition.component, definition.quantity == "STRESS"));
    }
  }
  double value = 0.0;
  if (!values.empty() || !field) {
    if (definition.set_option == "MAX")
      value = values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
    else if (definition.set_option == "MIN")
      value = values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
    else {
      for (double v : values) value += v;
      if (definition.set_option == "AVG" && !values.empty()) value /= static_cast<double>(values.size());
    }
  }
  return {time, value};
}

}  // namespace talus
