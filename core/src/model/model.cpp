#include <talus/model.hpp>
#include <talus/nearest_name.hpp>

#include <cmath>
#include <sstream>

namespace talus {

int32_t NodeArrays::index(int64_t id, const SourceLocation& where) const {
  const auto found = index_of_id.find(id);
  if (found == index_of_id.end())
    throw InputError(where, "node " + std::to_string(id) + " is not defined (*NODE)");
  return found->second;
}

int MaterialDefinition::parameter_index(const std::string& name) const {
  for (uint32_t k = 0; k < kind->n_parameters; ++k)
    if (name == kind->parameters[k].name) return static_cast<int>(k);
  return -1;
}

const std::vector<ElementFamily>& element_families() {
  static const std::vector<ElementFamily> families = {{"*ELEMENT_SOLID", "*SECTION_SOLID", 0},
                                                      {"*ELEMENT_SHELL", "*SECTION_SHELL", 5},
                                                      {"*ELEMENT_BEAM", "*SECTION_BEAM", 0},
                                                      {"*ELEMENT_DISCRETE", "*SECTION_DISCRETE", 2}};
  return families;
}

const ElementFamily* family_of_section(const std::string& section_keyword) {
  for (const ElementFamily& family : element_families())
    if (section_keyword == family.section_keyword) return &family;
  return nullptr;
}

const std::vector<ElementDefinition>& Model::elements_of(const std::string& element_keyword) const {
  return const_cast<Model*>(this)->elements_of(element_keyword);
}

std::vector<ElementDefinition>& Model::elements_of(const std::string& element_keyword) {
  if (element_keyword == "*ELEMENT_SOLID") return solids;
  if (element_keyword == "*ELEMENT_SHELL") return shells;
  if (element_keyword == "*ELEMENT_BEAM") return beams;
  if (element_keyword == "*ELEMENT_DISCRETE") return discretes;
  throw InputError({}, "no element family " + element_keyword);
}

const Curve& Model::curve(int64_t id, const SourceLocation& where) const {
  const auto found = curves.find(id);
  if (found == curves.end())
    throw InputError(where, "load curve " + std::to_string(id) + " is not defined (*DEFINE_CURVE)");
  return found->second;
}

const NodeSet& Model::node_set(int64_t id, const SourceLocation& where) const {
  const auto found = node_sets.find(id);
  if (found == node_sets.end())
    throw InputError(where, "node set " + std::to_string(id) + " is not defined (*SET_NODE_LIST)");
  return found->second;
}

const PartSet& Model::part_set(int64_t id, const SourceLocation& where) const {
  const auto found = part_sets.find(id);
  if (found == part_sets.end())
    throw InputError(where, "part set " + std::to_string(id) + " is not defined (*SET_PART_LIST)");
  return found->second;
}

ParameterOverride parse_parameter_override(const std::string& text) {
  const SourceLocation where{"--set " + text, 0, 0};
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw InputError(where, "expected PATH=VALUE, e.g. materials/1/E=0.2");
  ParameterOverride result;
  result.path = text.substr(0, equals);
  const std::string value = text.substr(equals + 1);
  char* end = nullptr;
  result.value = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(result.value))
    throw InputError(where, "'" + value + "' is not a number");
  return result;
}

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '/')) parts.push_back(part);
  return parts;
}

std::string parameter_names(const talus_material_kind& kind) {
  std::string names;
  for (uint32_t k = 0; k < kind.n_parameters; ++k)
    names += std::string(k ? ", " : "") + kind.parameters[k].name;
  return names;
}

void check_parameter_value(const MaterialDefinition& material, uint32_t k, const SourceLocation& where) {
  const talus_parameter& parameter = material.kind->parameters[k];
  const double value = material.props[k];
  const std::string what = "material " + std::to_string(material.id) + " (" + material.kind->name +
                           "), parameter " + parameter.name;
  if (!std::isfinite(value)) throw InputError(where, what + " is not a finite number");
  if (value < parameter.lower_bound || value > parameter.upper_bound) {
    std::ostringstream message;
    message << what << " = " << value << " is outside its bounds [" << parameter.lower_bound << ", "
            << parameter.upper_bound << "] (" << parameter.doc << ")";
    throw InputError(where, message.str());
  }
  if ((parameter.flags & TALUS_PARAMETER_INTEGER) && std::floor(value) != value)
    throw InputError(where, what + " must be an integer");
}

}  // namespace

void apply_parameter_overrides(Model& model, const std::vector<ParameterOverride>& overrides) {
  for (const ParameterOverride& override_value : overrides) {
    const SourceLocation where{"--set " + override_value.path, 0, 0};
    const auto parts = split_path(override_value.path);
    if (parts.size() != 3 || parts[0] != "materials")
      throw InputError(where, "unknown parameter path; expected materials/<material id>/<name>");
    int64_t id = 0;
    try {
      size_t used = 0;
      id = std::stoll(parts[1], &used);
      if (used != parts[1].size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError(where, "'" + parts[1] + "' is not a material id");
    }
    auto found = model.materials.find(id);
    if (found == model.materials.end())
      throw InputError(where, "there is no material " + parts[1] + " in the model");
    MaterialDefinition& material = found->second;
    const int k = material.parameter_index(parts[2]);
    if (k < 0) {
      std::vector<std::string> names;
      for (uint32_t p = 0; p < material.kind->n_parameters; ++p)
        names.push_back(material.kind->parameters[p].name);
      const auto nearest = nearest_name(parts[2], names);
      throw InputError(where, "material " + parts[1] + " (" + material.kind->name + ") has no parameter '" +
                                  parts[2] + "'" + (nearest ? " (did you mean '" + *nearest + "'?)" : "") +
                                  "; its parameters are: " + parameter_names(*material.kind));
    }
    material.props[static_cast<size_t>(k)] = override_value.value;
    check_parameter_value(material, static_cast<uint32_t>(k), where);
  }
}

void validate_material_parameters(const Model& model) {
  for (const auto& [id, material] : model.materials) {
    for (uint32_t k = 0; k < material.kind->n_parameters; ++k) {
      // The field's own place when the deck gave it, else the card's.
      const bool located =
          k < material.parameter_locations.size() && material.parameter_locations[k].line > 0;
      check_parameter_value(material, k, located ? material.parameter_locations[k] : material.location);
    }
    if (material.kind->check_parameters != nullptr) {
      char message[512] = {0};
      if (material.kind->check_parameters(material.props.data(), message, sizeof(message)) != TALUS_STATUS_OK)
        throw InputError(material.location,
                         "material " + std::to_string(id) + " (" + material.kind->name + "): " + message);
    }
  }
}

bool InputReport::has_unsupported_physics() const {
  for (const UnsupportedKeyword& keyword : unsupported)
    if (keyword.changes_physics) return true;
  return false;
}

}  // namespace talus
