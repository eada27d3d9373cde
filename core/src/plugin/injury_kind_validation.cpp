// Checking an injury kind's table before any of its code runs (the plugin host, at load).
#include <talus/plugin_host.hpp>
#include <talus/sdk/cfc_filter.hpp>
#include <talus/units.hpp>

#include <set>

namespace talus {
namespace {

bool empty_text(const char* text) {
  return text == nullptr || text[0] == '\0';
}

}  // namespace

std::string validate_injury_kind(const talus_injury_kind& kind) {
  if (kind.struct_size < sizeof(talus_injury_kind)) return "injury kind with a short struct_size";
  if (empty_text(kind.name)) return "an injury kind has no name";
  const std::string who = std::string("injury kind '") + kind.name + "': ";
  if (empty_text(kind.doc)) return who + "no doc string";
  if (kind.evaluate == nullptr) return who + "no evaluate function";
  if (kind.max_results == 0) return who + "max_results is 0";
  const auto time = empty_text(kind.time_unit) ? std::nullopt : parse_unit(kind.time_unit);
  if (!time || !time->same_dimension(*parse_unit("s")))
    return who + "time_unit '" + (kind.time_unit ? kind.time_unit : "") + "' is not a unit of time";
  if (kind.n_parameters > 0 && kind.parameters == nullptr) return who + "parameters missing";
  std::set<std::string> names;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) {
    const talus_parameter& p = kind.parameters[k];
    if (p.struct_size < sizeof(talus_parameter) || empty_text(p.name) || empty_text(p.doc) ||
        empty_text(p.dimension))
      return who + "parameter " + std::to_string(k) + " lacks a name, doc or dimension";
    if (!(p.lower_bound <= p.upper_bound))
      return who + "parameter '" + p.name + "' has a lower bound above its upper";
    if (!names.insert(p.name).second) return who + "parameter '" + p.name + "' is declared twice";
  }
  if (kind.n_roles == 0 || kind.roles == nullptr) return who + "no channel roles";
  std::set<std::string> roles;
  for (uint32_t r = 0; r < kind.n_roles; ++r) {
    const talus_channel_role& role = kind.roles[r];
    if (role.struct_size < sizeof(talus_channel_role) || empty_text(role.name) || empty_text(role.doc))
      return who + "role " + std::to_string(r) + " lacks a name or doc";
    const std::string role_who = who + "role '" + role.name + "': ";
    if (!roles.insert(role.name).second) return role_who + "declared twice";
    if (empty_text(role.unit) || (std::string(role.unit) != "*" && !parse_unit(role.unit)))
      return role_who + "unit '" + (role.unit ? role.unit : "") + "' is not one the core can convert to";
    if (role.n_components < 1 || role.n_components > 3) return role_who + "n_components must be 1, 2 or 3";
    if (role.cfc != 0 && !sdk::is_cfc_class(static_cast<int>(role.cfc)))
      return role_who + "CFC " + std::to_string(role.cfc) +
             " is not a J211 class (60, 180, 600, 1000; 0 for none)";
  }
  return {};
}

}  // namespace talus
