#include <talus/dimensions.hpp>
#include <talus/error.hpp>
#include <talus/plugin_host.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include <strings.h>

namespace talus {

const char* to_string(LoadStatus status) {
  switch (status) {
    case LoadStatus::ok:
      return "OK";
    case LoadStatus::not_found:
      return "NOT_FOUND";
    case LoadStatus::dlopen_failed:
      return "DLOPEN_FAILED";
    case LoadStatus::no_entry:
      return "NO_ENTRY";
    case LoadStatus::abi_mismatch:
      return "ABI_MISMATCH";
    case LoadStatus::init_failed:
      return "INIT_FAILED";
    case LoadStatus::invalid_descriptor:
      return "INVALID_DESCRIPTOR";
    case LoadStatus::duplicate_name:
      return "DUPLICATE_NAME";
  }
  return "UNKNOWN";
}

struct PluginRegistry::Library {
  void* handle = nullptr;
  const talus_plugin_entry* entry = nullptr;
  KindOrigin origin;
  bool initialized = false;
  // The host's own copies of the plugin's kind structs: a plugin built for an older minor has
  // shorter structs, which are copied and zero-extended to this host's layout.
  std::deque<talus_material_kind> material_kinds;
  std::deque<talus_element_kind> element_kinds;
  std::deque<talus_contact_kind> contact_kinds;
  std::deque<talus_injury_kind> injury_kinds;  // ABI 1.3
  // Parameter tables the host rewrote for an older minor's contract (below), owned here.
  std::deque<std::vector<talus_parameter>> parameter_tables;
  ~Library() {
    if (initialized && entry->deinit != nullptr) entry->deinit();
    if (handle != nullptr) dlclose(handle);
  }
};

/// What the host services answer from: the curves of the run going on, or none. Set before the
/// solver's parallel regions start and cleared after they end; readers only load the pointer.
struct PluginRegistry::HostContext {
  std::atomic<const std::map<int64_t, Curve>*> curves{nullptr};
};

namespace {

bool empty_text(const char* text) {
  return text == nullptr || text[0] == '\0';
}

void host_log(void*, talus_log_level level, const char* plugin_id, const char* message) {
  static const char* names[] = {"debug", "info", "warning", "error"};
  const int index = std::clamp(static_cast<int>(level), 0, 3);
  std::cerr << "talus: " << names[index] << " [" << (plugin_id ? plugin_id : "plugin")
            << "]: " << (message ? message : "") << '\n';
}

const Curve* find_run_curve(void* context, int64_t curve_id) {
  if (context == nullptr) return nullptr;
  const auto* curves = static_cast<const PluginRegistry::HostContext*>(context)->curves.load();
  if (curves == nullptr) return nullptr;
  const auto found = curves->find(curve_id);
  return found == curves->end() ? nullptr : &found->second;
}

double host_evaluate_curve(void* context, int64_t curve_id, double x, int* found) {
  const Curve* curve = find_run_curve(context, curve_id);
  if (found) *found = curve != nullptr ? 1 : 0;
  return curve != nullptr ? curve->value(x) : 0.0;
}

int host_get_curve_points(void* context, int64_t curve_id, const double** abscissae, const double** ordinates,
                          int64_t* n_points) {
  const Curve* curve = find_run_curve(context, curve_id);
  if (abscissae) *abscissae = curve ? curve->abscissae().data() : nullptr;
  if (ordinates) *ordinates = curve ? curve->ordinates().data() : nullptr;
  if (n_points) *n_points = curve ? static_cast<int64_t>(curve->size()) : 0;
  return curve != nullptr ? 1 : 0;
}

std::string validate_parameter(const talus_parameter& parameter) {
  if (parameter.struct_size < sizeof(talus_parameter)) return "a parameter has a short struct_size";
  if (empty_text(parameter.name)) return "a parameter has no name";
  if (empty_text(parameter.doc)) return std::string("parameter '") + parameter.name + "' has no doc string";
  if (empty_text(parameter.dimension))
    return std::string("parameter '") + parameter.name + "' has no dimension";
  // Checked here, at load, so that a misspelt dimension does not wait for the first deck that
  // converts units (*INCLUDE_TRANSFORM) or an output that labels them.
  if (!dimension_of(parameter.dimension))
    return std::string("parameter '") + parameter.name + "' has dimension '" + parameter.dimension +
           "', which is not one the core knows (" + known_dimension_names() + ")";
  if (!(parameter.lower_bound <= parameter.upper_bound))
    return std::string("parameter '") + parameter.name + "' has a lower bound above its upper";
  return {};
}

std::string validate_state(const talus_state_variable* variables, uint32_t n) {
  if (n > 0 && variables == nullptr) return "state variables are counted but not given";
  for (uint32_t k = 0; k < n; ++k) {
    if (empty_text(variables[k].name)) return "a state variable has no name";
    if (empty_text(variables[k].doc))
      return std::string("state variable '") + variables[k].name + "' has no doc string";
  }
  // A TALUS_STATE_TENSOR variable opens six consecutive ones the element rotates together.
  for (uint32_t k = 0; k < n; ++k) {
    if (!(variables[k].flags & TALUS_STATE_TENSOR)) continue;
    if (k + 6 > n)
      return std::string("state variable '") + variables[k].name +
             "' is flagged as the first of a tensor's six components but only " + std::to_string(n - k) +
             " state variables are left";
    for (uint32_t c = k + 1; c < k + 6; ++c)
      if (variables[c].flags & TALUS_STATE_TENSOR)
        return std::string("state variable '") + variables[c].name +
               "' is flagged as the first of a tensor but is a component of the tensor opened by '" +
               variables[k].name + "'";
    k += 5;
  }
  return {};
}

/// Sizes of the kind structs in ABI 1.0, the smallest a plugin may hand over.
/// Frozen at the last field of ABI 1.0; later minors append after it.
constexpr uint32_t material_kind_size_v1_0 =
    offsetof(talus_material_kind, update) + sizeof(talus_material_kind::update);
constexpr uint32_t element_kind_size_v1_0 =
    offsetof(talus_element_kind, workspace_size) + sizeof(talus_element_kind::workspace_size);
static_assert(material_kind_size_v1_0 < sizeof(talus_material_kind) &&
                  element_kind_size_v1_0 < sizeof(talus_element_kind),
              "a kind struct of ABI 1.0 must stay a prefix of the current one; minors only append");

/// Copy of item k of a plugin's array of kind structs, walked with the plugin's own stride
/// (its struct_size) and zero-extended to this host's layout; nullopt-like empty struct when the
/// plugin's struct is smaller than ABI 1.0's.
template <class Kind>
Kind copy_table_item(const Kind* items, uint32_t k, uint32_t minimum_size) {
  Kind copy{};
  const uint32_t stride = items[0].struct_size;
  if (stride < minimum_size) return copy;  // struct_size stays 0: the validation refuses it
  const char* item = reinterpret_cast<const char*>(items) + static_cast<size_t>(k) * stride;
  std::memcpy(&copy, item, std::min<size_t>(stride, sizeof(Kind)));
  copy.struct_size = sizeof(Kind);
  return copy;
}

/// A name or keyword a new plugin declares that a loaded kind (or an earlier kind of the same
/// plugin) already has.
struct Clash {
  std::string what;
  KindOrigin origin;
};

/// The first clash of the candidates (material or contact kinds: a name plus keywords) against
/// `all`, to which each candidate is appended once checked, so kinds of one plugin are checked
/// against each other too.
template <class Entry>
std::optional<Clash> first_keyword_clash(const std::vector<Entry>& candidates, std::vector<Entry>& all,
                                         const char* family) {
  for (const Entry& candidate : candidates) {
    for (const Entry& existing : all) {
      if (std::strcmp(existing.kind->name, candidate.kind->name) == 0)
        return Clash{std::string(family) + " kind '" + candidate.kind->name + "'", existing.origin};
      for (uint32_t a = 0; a < candidate.kind->n_keywords; ++a)
        for (uint32_t b = 0; b < existing.kind->n_keywords; ++b)
          if (strcasecmp(candidate.kind->keywords[a].keyword, existing.kind->keywords[b].keyword) == 0)
            return Clash{std::string("keyword ") + candidate.kind->keywords[a].keyword + " (" + family +
                             " kind '" + candidate.kind->name + "')",
                         existing.origin};
    }
    all.push_back(candidate);
  }
  return std::nullopt;
}

}  // namespace

std::string validate_material_kind(const talus_material_kind& kind, uint32_t plugin_abi_minor) {
  if (kind.struct_size < sizeof(talus_material_kind)) return "material kind with a short struct_size";
  if (empty_text(kind.name)) return "a material kind has no name";
  const std::string who = std::string("material kind '") + kind.name + "': ";
  if (empty_text(kind.doc)) return who + "no doc string";
  if (kind.update == nullptr) return who + "no update function";
  if (kind.kinematics != TALUS_KINEMATICS_STRAIN_INCREMENT &&
      kind.kinematics != TALUS_KINEMATICS_DEFORMATION_GRADIENT &&
      kind.kinematics != TALUS_KINEMATICS_ELONGATION)
    return who + "kinematics must be exactly one of STRAIN_INCREMENT, DEFORMATION_GRADIENT or ELONGATION";
  // From ABI 1.4 the kind states its density and contact modulus (properties). Before, the
  // density was its parameter "density", which a force-elongation law (no mass) could lack.
  if (plugin_abi_minor >= 4 && kind.properties == nullptr)
    return who + "no properties function (required from ABI 1.4: the density and contact bulk modulus)";
  const bool needs_density_parameter =
      kind.properties == nullptr && kind.kinematics != TALUS_KINEMATICS_ELONGATION;
  if (kind.n_parameters > 0 && kind.parameters == nullptr) return who + "parameters missing";
  bool has_density = false;
  std::set<std::string> names;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) {
    const std::string problem = validate_parameter(kind.parameters[k]);
    if (!problem.empty()) return who + problem;
    if (!names.insert(kind.parameters[k].name).second)
      return who + "parameter '" + kind.parameters[k].name + "' is declared twice";
    if (needs_density_parameter && std::strcmp(kind.parameters[k].name, "density") == 0) {
      if (std::strcmp(kind.parameters[k].dimension, "density") != 0)
        return who + "parameter 'density' must have dimension \"density\" (ABI 1.3 and older)";
      has_density = true;
    }
  }
  if (needs_density_parameter && !has_density)
    return who + "no 'density' parameter (an ABI 1.3 or older kind states its density by it)";
  const std::string state_problem = validate_state(kind.state_variables, kind.n_state_variables);
  if (!state_problem.empty()) return who + state_problem;
  if (kind.n_keywords > 0 && kind.keywords == nullptr) return who + "keyword bindings missing";
  for (uint32_t b = 0; b < kind.n_keywords; ++b) {
    const talus_keyword_binding& binding = kind.keywords[b];
    if (empty_text(binding.keyword) || binding.keyword[0] != '*')
      return who + "a keyword binding has no '*KEYWORD' name";
    if (binding.n_fields > 0 && binding.fields == nullptr)
      return who + binding.keyword + ": fields are counted but not given";
    const std::string keyword = binding.keyword;
    for (const char* option : {"_TITLE", "_ID"})
      if (keyword.size() > std::strlen(option) &&
          strcasecmp(keyword.c_str() + keyword.size() - std::strlen(option), option) == 0)
        return who + keyword + ": a keyword may not end in " + option +
               " (the reader treats it as an option)";
    for (uint32_t f = 0; f < binding.n_fields; ++f) {
      const talus_card_field& field = binding.fields[f];
      if (field.width == 0 || field.width > 80)
        return who + binding.keyword + ": a field has width " + std::to_string(field.width);
      if (field.parameter != nullptr && field.parameter[0] != '\0' &&
          std::strcmp(field.parameter, "id") != 0 && names.count(field.parameter) == 0)
        return who + binding.keyword + ": field '" + field.parameter + "' names no parameter";
    }
  }
  return {};
}

std::string validate_element_kind(const talus_element_kind& kind) {
  if (kind.struct_size < sizeof(talus_element_kind)) return "element kind with a short struct_size";
  if (empty_text(kind.name)) return "an element kind has no name";
  const std::string who = std::string("element kind '") + kind.name + "': ";
  if (empty_text(kind.doc)) return who + "no doc string";
  if (kind.compute_forces == nullptr || kind.compute_mass == nullptr)
    return who + "compute_forces and compute_mass are required";
  if (kind.n_nodes == 0 || kind.n_nodes > 64) return who + "implausible node count";
  if (kind.n_integration_points == 0) return who + "needs at least one integration point";
  if (empty_text(kind.element_keyword) || empty_text(kind.section_keyword))
    return who + "element and section keywords are required";
  if (kind.n_section_formulations > 0 && kind.section_formulations == nullptr)
    return who + "section formulations missing";
  if (kind.n_node_dofs != 0 && kind.n_node_dofs != 3 && kind.n_node_dofs != 6)
    return who + "n_node_dofs must be 3 or 6, not " + std::to_string(kind.n_node_dofs);
  if (kind.n_section_parameters > 0 && kind.section_parameters == nullptr)
    return who + "section parameters are counted but not given";
  for (uint32_t k = 0; k < kind.n_section_parameters; ++k) {
    const std::string problem = validate_parameter(kind.section_parameters[k]);
    if (!problem.empty()) return who + "section " + problem;
  }
  if (kind.n_section_fields > 0 && kind.section_fields == nullptr)
    return who + "section fields are counted but not given";
  for (uint32_t f = 0; f < kind.n_section_fields; ++f) {
    const talus_card_field& field = kind.section_fields[f];
    if (f > 0 && field.card < kind.section_fields[f - 1].card)
      return who + "section fields must be listed card by card";
    if (field.card >= std::max(kind.n_section_cards, 1u))
      return who + "a section field lies beyond n_section_cards";
    if (field.parameter == nullptr || field.parameter[0] == '\0' || std::string(field.parameter) == "id")
      continue;
    bool known = false;
    for (uint32_t k = 0; k < kind.n_section_parameters; ++k)
      known = known || std::string(field.parameter) == kind.section_parameters[k].name;
    if (!known) return who + "section field '" + field.parameter + "' names no section parameter";
  }
  if (kind.n_nodal_fields > 0 && kind.accumulate_nodal == nullptr)
    return who + "nodal fields are counted but accumulate_nodal is not given";
  if (kind.n_nodal_fields > 16) return who + "implausible nodal field count";
  return validate_state(kind.element_state, kind.n_element_state).empty()
             ? std::string()
             : who + validate_state(kind.element_state, kind.n_element_state);
}

PluginRegistry::PluginRegistry() : host_context_(std::make_unique<HostContext>()) {
  host_api_.struct_size = sizeof(talus_host_api);
  host_api_.abi_version_major = TALUS_ABI_VERSION_MAJOR;
  host_api_.abi_version_minor = TALUS_ABI_VERSION_MINOR;
  host_api_.context = host_context_.get();
  host_api_.log = &host_log;
  host_api_.evaluate_curve = &host_evaluate_curve;
  host_api_.unit_system = "mm ms kg kN (stress GPa)";
  host_api_.get_curve_points = &host_get_curve_points;
}

void PluginRegistry::register_run_curves(const std::map<int64_t, Curve>& curves) const {
  const std::map<int64_t, Curve>* expected = nullptr;
  if (!host_context_->curves.compare_exchange_strong(expected, &curves) && expected != &curves)
    throw RunError(
        "another run is using this plugin registry's curves; run one model at a time per registry");
}

void PluginRegistry::clear_run_curves(const std::map<int64_t, Curve>& curves) const {
  const std::map<int64_t, Curve>* expected = &curves;
  host_context_->curves.compare_exchange_strong(expected, nullptr);
}

PluginRegistry::~PluginRegistry() {
  materials_.clear();
  elements_.clear();
  injuries_.clear();
  // Libraries close in reverse order of loading.
  while (!libraries_.empty()) libraries_.pop_back();
}

LoadResult PluginRegistry::load(const std::filesystem::path& library_path) {
  LoadResult result{LoadStatus::ok, {}, library_path};
  const std::string name = library_path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(library_path, error)) {
    result.status = LoadStatus::not_found;
    result.message = std::filesystem::is_directory(library_path, error)
                         ? "plugin library " + name + " is a folder, not a library"
                         : "plugin library " + name + " does not exist";
    return result;
  }
  for (const auto& loaded : libraries_)
    if (std::filesystem::equivalent(loaded->origin.library, library_path, error)) {
      result.message = "plugin " + name + " is already loaded";
      return result;
    }
  auto library = std::make_unique<Library>();
  dlerror();
  library->handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library->handle == nullptr) {
    const char* reason = dlerror();
    result.status = LoadStatus::dlopen_failed;
    result.message = "cannot open plugin " + name + ": " + (reason ? reason : "unknown reason");
    return result;
  }
  dlerror();
  void* symbol = dlsym(library->handle, TALUS_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    result.status = LoadStatus::no_entry;
    result.message = "plugin " + name +
                     " does not export " TALUS_PLUGIN_ENTRY_SYMBOL
                     " (is it a Talus plugin? define it with TALUS_DEFINE_PLUGIN)";
    return result;
  }
  auto entry_function = reinterpret_cast<talus_plugin_entry_function>(symbol);
  const talus_plugin_entry* entry = entry_function();
  auto invalid = [&](const std::string& why) {
    result.status = LoadStatus::invalid_descriptor;
    result.message = "plugin " + name + " has an invalid descriptor: " + why;
    return result;
  };
  if (entry == nullptr) return invalid("talus_plugin_entry_v1 returned null");
  if (entry->struct_size < offsetof(talus_plugin_entry, abi_version_minor) + sizeof(uint32_t))
    return invalid("struct_size " + std::to_string(entry->struct_size) + " is too small");
  if (entry->abi_version_major != TALUS_ABI_VERSION_MAJOR ||
      entry->abi_version_minor > TALUS_ABI_VERSION_MINOR) {
    result.status = LoadStatus::abi_mismatch;
    std::ostringstream message;
    message << "plugin " << name << " was built for Talus ABI " << entry->abi_version_major << "."
            << entry->abi_version_minor << "; this host speaks ABI " << TALUS_ABI_VERSION_MAJOR << "."
            << TALUS_ABI_VERSION_MINOR
            << " (major must be equal, plugin minor at most the host's): rebuild it against this SDK";
    result.message = message.str();
    return result;
  }
  if (entry->struct_size < sizeof(talus_plugin_entry))
    return invalid("struct_size " + std::to_string(entry->struct_size) + " is too small");
  if (empty_text(entry->plugin_id)) return invalid("no plugin id");
  if (empty_text(entry->plugin_version)) return invalid("no plugin version");
  if (entry->get_factory == nullptr) return invalid("no get_factory function");
  library->entry = entry;
  library->origin = KindOrigin{entry->plugin_id, entry->plugin_version,
                               entry->build_tag ? entry->build_tag : "", library_path};
  for (const auto& loaded : libraries_)
    if (loaded->origin.plugin_id == library->origin.plugin_id) {
      result.status = LoadStatus::duplicate_name;
      result.message = "plugin " + name + " has id '" + library->origin.plugin_id +
                       "', already loaded from " + loaded->origin.library.string();
      return result;
    }

  // Collect and validate kinds before init, so a bad table never runs code.
  std::vector<MaterialKindEntry> new_materials;
  std::vector<ElementKindEntry> new_elements;
  if (const auto* factory =
          static_cast<const talus_material_factory*>(entry->get_factory(TALUS_FACTORY_MATERIAL))) {
    if (factory->struct_size < sizeof(talus_material_factory) ||
        (factory->n_kinds > 0 && factory->kinds == nullptr))
      return invalid("material factory table is malformed");
    for (uint32_t k = 0; k < factory->n_kinds; ++k) {
      library->material_kinds.push_back(copy_table_item(factory->kinds, k, material_kind_size_v1_0));
      const talus_material_kind& kind = library->material_kinds.back();
      const std::string problem = validate_material_kind(kind, entry->abi_version_minor);
      if (!problem.empty()) return invalid(problem);
      new_materials.push_back({&kind, library->origin});
    }
  }
  if (const auto* factory =
          static_cast<const talus_element_factory*>(entry->get_factory(TALUS_FACTORY_ELEMENT))) {
    if (factory->struct_size < sizeof(talus_element_factory) ||
        (factory->n_kinds > 0 && factory->kinds == nullptr))
      return invalid("element factory table is malformed");
    for (uint32_t k = 0; k < factory->n_kinds; ++k) {
      library->element_kinds.push_back(copy_table_item(factory->kinds, k, element_kind_size_v1_0));
      const talus_element_kind& kind = library->element_kinds.back();
      const std::string problem = validate_element_kind(kind);
      if (!problem.empty()) return invalid(problem);
      new_elements.push_back({&kind, library->origin});
    }
  }
  std::vector<ContactKindEntry> new_contacts;
  if (const auto* factory =
          static_cast<const talus_contact_factory*>(entry->get_factory(TALUS_FACTORY_CONTACT))) {
    if (factory->struct_size < sizeof(talus_contact_factory) ||
        (factory->n_kinds > 0 && factory->kinds == nullptr))
      return invalid("contact factory table is malformed");
    for (uint32_t k = 0; k < factory->n_kinds; ++k) {  // contact kinds begin with ABI 1.3
      library->contact_kinds.push_back(copy_table_item(factory->kinds, k, sizeof(talus_contact_kind)));
      talus_contact_kind& kind = library->contact_kinds.back();
      // ABI 1.3 named the parameter that *CONTROL_CONTACT SLSFAC sets "SLSFAC"; from 1.4 a kind
      // flags it. The host flags it in its own copy of an older kind's table, so that the loop
      // only ever reads the flag.
      if (entry->abi_version_minor < 4 && kind.n_parameters > 0 && kind.parameters != nullptr) {
        std::vector<talus_parameter>& table =
            library->parameter_tables.emplace_back(kind.parameters, kind.parameters + kind.n_parameters);
        for (talus_parameter& parameter : table)
          if (parameter.name != nullptr && std::strcmp(parameter.name, "SLSFAC") == 0)
            parameter.flags |= TALUS_PARAMETER_CONTACT_PENALTY_SCALE;
        kind.parameters = table.data();
      }
      const std::string problem = validate_contact_kind(kind);
      if (!problem.empty()) return invalid(problem);
      new_contacts.push_back({&kind, library->origin});
    }
  }
  // ABI 1.3: injury criteria (the table first appeared in 1.3, so its kinds are at least 1.3's).
  std::vector<InjuryKindEntry> all_injuries = injuries_;
  if (const auto* factory =
          static_cast<const talus_injury_factory*>(entry->get_factory(TALUS_FACTORY_INJURY));
      factory != nullptr && factory->n_kinds > 0) {
    if (factory->struct_size < sizeof(talus_injury_factory) || factory->kinds == nullptr)
      return invalid("injury factory table is malformed");
    const auto* kinds = static_cast<const talus_injury_kind*>(factory->kinds);
    for (uint32_t k = 0; k < factory->n_kinds; ++k) {
      library->injury_kinds.push_back(copy_table_item(kinds, k, sizeof(talus_injury_kind)));
      const talus_injury_kind& kind = library->injury_kinds.back();
      const std::string problem = validate_injury_kind(kind);
      if (!problem.empty()) return invalid(problem);
      for (const auto& existing : all_injuries)
        if (std::strcmp(existing.kind->name, kind.name) == 0) {
          result.status = LoadStatus::duplicate_name;
          result.message = "plugin " + name + " declares injury kind '" + kind.name +
                           "', already provided by " + existing.origin.plugin_id + " (" +
                           existing.origin.library.string() + ")";
          return result;
        }
      all_injuries.push_back({&kind, library->origin});
    }
  }
  // Duplicate names and keywords, against loaded kinds and within this plugin.
  auto duplicate = [&](const std::string& what, const KindOrigin& other) {
    result.status = LoadStatus::duplicate_name;
    result.message = "plugin " + name + " declares " + what + ", already provided by " + other.plugin_id +
                     " (" + other.library.string() + ")";
    return result;
  };
  std::vector<MaterialKindEntry> all_materials = materials_;
  if (const std::optional<Clash> clash = first_keyword_clash(new_materials, all_materials, "material"))
    return duplicate(clash->what, clash->origin);
  std::vector<ElementKindEntry> all_elements = elements_;
  for (const auto& candidate : new_elements) {
    for (const auto& existing : all_elements) {
      if (std::strcmp(existing.kind->name, candidate.kind->name) == 0)
        return duplicate(std::string("element kind '") + candidate.kind->name + "'", existing.origin);
      const bool same_cards =
          strcasecmp(existing.kind->element_keyword, candidate.kind->element_keyword) == 0 &&
          strcasecmp(existing.kind->section_keyword, candidate.kind->section_keyword) == 0;
      for (uint32_t a = 0; same_cards && a < candidate.kind->n_section_formulations; ++a)
        for (uint32_t b = 0; b < existing.kind->n_section_formulations; ++b)
          if (candidate.kind->section_formulations[a] == existing.kind->section_formulations[b])
            return duplicate(std::string("element kind '") + candidate.kind->name + "' for " +
                                 candidate.kind->section_keyword + " ELFORM " +
                                 std::to_string(candidate.kind->section_formulations[a]),
                             existing.origin);
    }
    all_elements.push_back(candidate);
  }

  std::vector<ContactKindEntry> all_contacts = contacts_;
  if (const std::optional<Clash> clash = first_keyword_clash(new_contacts, all_contacts, "contact"))
    return duplicate(clash->what, clash->origin);

  if (entry->init != nullptr) {
    char message[1024] = {0};
    const int status = entry->init(&host_api_, message, sizeof(message));
    message[sizeof(message) - 1] = '\0';  // whatever the plugin wrote, the text ends here
    if (status != TALUS_STATUS_OK) {
      result.status = LoadStatus::init_failed;
      result.message = "plugin " + name + " (" + library->origin.plugin_id +
                       ") refused to initialise: " + (message[0] ? message : "no reason given");
      return result;
    }
    library->initialized = true;
  }
  materials_ = std::move(all_materials);
  elements_ = std::move(all_elements);
  contacts_ = std::move(all_contacts);
  injuries_ = std::move(all_injuries);
  libraries_.push_back(std::move(library));
  result.message = "loaded " + name + " (" + libraries_.back()->origin.plugin_id + " " +
                   libraries_.back()->origin.plugin_version + ")";
  return result;
}

std::vector<LoadResult> PluginRegistry::load_directory(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& item : std::filesystem::directory_iterator(folder, error))
    if (item.path().extension() == ".so" && item.path().filename().string().rfind("lib", 0) == 0)
      files.push_back(item.path());
  std::sort(files.begin(), files.end());
  std::vector<LoadResult> results;
  for (const auto& file : files) results.push_back(load(file));
  return results;
}

std::filesystem::path PluginRegistry::builtin_plugin_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&PluginRegistry::builtin_plugin_directory), &info) == 0 ||
      info.dli_fname == nullptr)
    return {};
  return std::filesystem::path(info.dli_fname).parent_path() / "talus" / "plugins";
}

void PluginRegistry::load_default_plugins(const std::vector<std::filesystem::path>& extra_paths) {
  std::vector<std::filesystem::path> places{builtin_plugin_directory()};
  if (const char* variable = std::getenv("TALUS_PLUGIN_PATH")) {
    std::stringstream stream(variable);
    std::string item;
    while (std::getline(stream, item, ':'))
      if (!item.empty()) places.emplace_back(item);
  }
  places.insert(places.end(), extra_paths.begin(), extra_paths.end());
  std::vector<std::string> failures;
  for (const auto& place : places) {
    std::error_code error;
    std::vector<LoadResult> results;
    if (std::filesystem::is_directory(place, error))
      results = load_directory(place);
    else
      results.push_back(load(place));
    for (const auto& result : results)
      if (result.status != LoadStatus::ok)
        failures.push_back(std::string(to_string(result.status)) + ": " + result.message);
  }
  if (!failures.empty()) {
    std::string message = "some plugins could not be loaded:";
    for (const auto& failure : failures) message += "\n  " + failure;
    throw RunError(message);
  }
}

const MaterialKindEntry* PluginRegistry::find_material_by_keyword(const std::string& keyword) const {
  for (const auto& entry : materials_)
    for (uint32_t b = 0; b < entry.kind->n_keywords; ++b)
      if (strcasecmp(entry.kind->keywords[b].keyword, keyword.c_str()) == 0) return &entry;
  return nullptr;
}

const ContactKindEntry* PluginRegistry::find_contact_by_keyword(const std::string& keyword) const {
  for (const auto& entry : contacts_)
    for (uint32_t b = 0; b < entry.kind->n_keywords; ++b)
      if (strcasecmp(entry.kind->keywords[b].keyword, keyword.c_str()) == 0) return &entry;
  return nullptr;
}

std::string validate_contact_kind(const talus_contact_kind& kind) {
  if (kind.struct_size < sizeof(talus_contact_kind)) return "contact kind with a short struct_size";
  if (empty_text(kind.name)) return "a contact kind has no name";
  const std::string who = std::string("contact kind '") + kind.name + "': ";
  if (empty_text(kind.doc)) return who + "no doc string";
  if (kind.locate == nullptr || kind.compute_forces == nullptr)
    return who + "no locate or compute_forces function";
  if (kind.n_parameters > 0 && kind.parameters == nullptr) return who + "parameters missing";
  std::set<std::string> names;
  int penalty_scales = 0;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) {
    const std::string problem = validate_parameter(kind.parameters[k]);
    if (!problem.empty()) return who + problem;
    if (!names.insert(kind.parameters[k].name).second)
      return who + "parameter '" + kind.parameters[k].name + "' is declared twice";
    if ((kind.parameters[k].flags & TALUS_PARAMETER_CONTACT_PENALTY_SCALE) != 0) ++penalty_scales;
  }
  if (penalty_scales > 1)
    return who + "more than one parameter carries TALUS_PARAMETER_CONTACT_PENALTY_SCALE";
  const std::string state_problem = validate_state(kind.pair_state, kind.n_pair_state);
  if (!state_problem.empty()) return who + state_problem;
  if (kind.n_keywords > 0 && kind.keywords == nullptr) return who + "keyword bindings missing";
  for (uint32_t b = 0; b < kind.n_keywords; ++b)
    if (empty_text(kind.keywords[b].keyword) || kind.keywords[b].keyword[0] != '*')
      return who + "a keyword binding has no '*KEYWORD' name";
  return {};
}

const InjuryKindEntry* PluginRegistry::find_injury(const std::string& name) const {
  for (const auto& entry : injuries_)
    if (name == entry.kind->name) return &entry;
  return nullptr;
}

const MaterialKindEntry* PluginRegistry::find_material(const std::string& name) const {
  for (const auto& entry : materials_)
    if (name == entry.kind->name) return &entry;
  return nullptr;
}

const ElementKindEntry* PluginRegistry::find_element(const std::string& element_keyword,
                                                     const std::string& section_keyword,
                                                     int formulation) const {
  for (const auto& entry : elements_) {
    if (strcasecmp(entry.kind->element_keyword, element_keyword.c_str()) != 0 ||
        strcasecmp(entry.kind->section_keyword, section_keyword.c_str()) != 0)
      continue;
    for (uint32_t k = 0; k < entry.kind->n_section_formulations; ++k)
      if (entry.kind->section_formulations[k] == formulation) return &entry;
  }
  return nullptr;
}

const ElementKindEntry* PluginRegistry::find_element_by_section(const std::string& section_keyword,
                                                                int formulation) const {
  for (const auto& entry : elements_) {
    if (strcasecmp(entry.kind->section_keyword, section_keyword.c_str()) != 0) continue;
    for (uint32_t k = 0; k < entry.kind->n_section_formulations; ++k)
      if (entry.kind->section_formulations[k] == formulation) return &entry;
  }
  return nullptr;
}

bool PluginRegistry::has_element_keyword(const std::string& element_keyword) const {
  for (const auto& entry : elements_)
    if (strcasecmp(entry.kind->element_keyword, element_keyword.c_str()) == 0) return true;
  return false;
}

bool PluginRegistry::has_section_keyword(const std::string& section_keyword) const {
  for (const auto& entry : elements_)
    if (strcasecmp(entry.kind->section_keyword, section_keyword.c_str()) == 0) return true;
  return false;
}

const MaterialKindEntry* PluginRegistry::origin_of(const talus_material_kind* kind) const {
  for (const auto& entry : materials_)
    if (entry.kind == kind) return &entry;
  return nullptr;
}

const ElementKindEntry* PluginRegistry::origin_of(const talus_element_kind* kind) const {
  for (const auto& entry : elements_)
    if (entry.kind == kind) return &entry;
  return nullptr;
}

std::vector<std::string> PluginRegistry::claimed_keywords() const {
  std::vector<std::string> keywords;
  for (const auto& entry : materials_)
    for (uint32_t b = 0; b < entry.kind->n_keywords; ++b)
      keywords.emplace_back(entry.kind->keywords[b].keyword);
  for (const auto& entry : elements_) {
    keywords.emplace_back(entry.kind->element_keyword);
    keywords.emplace_back(entry.kind->section_keyword);
  }
  for (const auto& entry : contacts_)
    for (uint32_t b = 0; b < entry.kind->n_keywords; ++b)
      keywords.emplace_back(entry.kind->keywords[b].keyword);
  std::sort(keywords.begin(), keywords.end());
  keywords.erase(std::unique(keywords.begin(), keywords.end()), keywords.end());
  return keywords;
}

}  // namespace talus
