// A run's criteria: resolving each role to FILE:COLUMNS (directly, or a model role through the
// binding file), reading the run's history files, evaluating with the same core call as `talus
// injury evaluate` and writing injury.json.
#include "injury_json.hpp"

#include <talus/channel_table.hpp>
#include <talus/injury.hpp>
#include <talus/injury_spec.hpp>
#include <talus/nearest_name.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

namespace talus {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

const InjuryKindEntry& kind_of(const InjuryCriterionSpec& criterion, const PluginRegistry& registry) {
  const InjuryKindEntry* entry = registry.find_injury(criterion.criterion);
  if (entry != nullptr) return *entry;
  std::vector<std::string> names;
  for (const auto& injury : registry.injuries()) names.emplace_back(injury.kind->name);
  throw InputError(criterion.location, "criterion '" + criterion.name + "': there is no injury criterion '" +
                                           criterion.criterion + "'" +
                                           suggestion_for(criterion.criterion, names) +
                                           " (talus injury list)");
}

InjuryOptions options_of(const InjuryCriterionSpec& criterion) {
  InjuryOptions options;
  options.parameters = criterion.parameters;
  options.cfc = criterion.cfc;
  options.sample_rate = criterion.sample_rate;
  return options;
}

/// The names of the CSV files in a folder, sorted, for "the run wrote ..." hints.
std::vector<std::string> csv_files(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
    if (entry.path().extension() == ".csv") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// One criterion of a run into its injury.json entry; throws InputError or RunError.
nlohmann::ordered_json evaluate_criterion(const InjurySpec& spec, const InjuryCriterionSpec& criterion,
                                          const PluginRegistry& registry,
                                          const std::filesystem::path& histories,
                                          std::map<std::string, std::unique_ptr<ChannelTable>>& tables,
                                          nlohmann::ordered_json& entry) {
  const InjuryKindEntry& kind = kind_of(criterion, registry);
  entry["criterion"] = criterion.criterion;
  entry["plugin"] = kind.origin.plugin_id + " " + kind.origin.plugin_version;
  const std::vector<ResolvedChannel> channels = resolve_channels(spec, criterion);
  nlohmann::ordered_json channel_texts = nlohmann::ordered_json::object();
  for (const ResolvedChannel& channel : channels) channel_texts[channel.role] = channel.channel.text();
  entry["channels"] = channel_texts;
  const InjuryOptions options = options_of(criterion);
  const std::vector<double> props =
      injury_parameters(*kind.kind, options.parameters, criterion.location.to_string() + " parameters");
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (uint32_t k = 0; k < kind.kind->n_parameters; ++k) parameters[kind.kind->parameters[k].name] = props[k];
  entry["parameters"] = parameters;

  std::map<std::string, InjuryRoleSource> sources;
  for (const ResolvedChannel& channel : channels) {
    const std::string& file = channel.channel.file;
    if (!tables.count(file)) {
      const std::filesystem::path path = histories / file;
      if (!std::filesystem::is_regular_file(path)) {
        const std::vector<std::string> written = csv_files(histories);
        throw InputError(channel.location,
                         "criterion '" + criterion.name + "', role '" + channel.role + "'" +
                             (channel.via.empty() ? "" : " (model role '" + channel.via + "')") + ": " +
                             path.string() + " does not exist" +
                             (written.empty() ? std::string(" (the run wrote no histories)")
                                              : " (the run wrote: " + joined(written) + ")"));
      }
      tables[file] = std::make_unique<ChannelTable>(read_channel_table(path));
    }
    sources[channel.role] =
        InjuryRoleSource{tables[file].get(), channel.channel.columns, "t", channel.location};
  }
  const InjuryReport report = evaluate_injury(*kind.kind, sources, options);
  // As for errors, the instance is named: the kind alone is ambiguous in a study of several.
  for (const std::string& warning : report.warnings)
    entry["warnings"].push_back(warning + " (in criterion '" + criterion.name + "')");
  return injury_results_object(report);
}

}  // namespace

std::string ChannelReference::text() const {
  std::string result = file + ":";
  for (size_t k = 0; k < columns.size(); ++k) result += (k ? "," : "") + columns[k];
  return result;
}

bool is_channel_reference(const std::string& text) {
  return text.find(':') != std::string::npos;
}

ChannelReference parse_channel_reference(const std::string& text, const SourceLocation& where) {
  const size_t colon = text.rfind(':');
  ChannelReference reference;
  if (colon != std::string::npos) reference.file = trimmed(text.substr(0, colon));
  if (colon == std::string::npos || reference.file.empty())
    throw InputError(where,
                     "'" + text + "': expected FILE:COLUMN[,COLUMN...], e.g. sensor_11.csv:elongation");
  std::istringstream stream(text.substr(colon + 1));
  std::string column;
  while (std::getline(stream, column, ',')) {
    column = trimmed(column);
    if (column.empty())
      throw InputError(where, "'" + text + "': an empty column name (expected FILE:COLUMN[,COLUMN...])");
    reference.columns.push_back(column);
  }
  if (reference.columns.empty())
    throw InputError(where, "'" + text + "': no column after the ':' (expected FILE:COLUMN[,COLUMN...])");
  return reference;
}

std::vector<ResolvedChannel> resolve_channels(const InjurySpec& spec, const InjuryCriterionSpec& criterion) {
  std::vector<ResolvedChannel> resolved;
  for (const InjuryChannelSpec& channel : criterion.channels) {
    if (is_channel_reference(channel.binding)) {
      resolved.push_back(
          {channel.role, parse_channel_reference(channel.binding, channel.location), {}, channel.location});
      continue;
    }
    if (!spec.bindings)
      throw InputError(channel.location, "criterion '" + criterion.name + "', role '" + channel.role +
                                             "': '" + channel.binding +
                                             "' is a model role, but the injury section names no binding "
                                             "file (injury/bindings:); give FILE:COLUMN[,COLUMN...] instead");
    const auto found = spec.bindings->roles.find(channel.binding);
    if (found == spec.bindings->roles.end()) {
      std::vector<std::string> names;
      for (const auto& [name, binding] : spec.bindings->roles) names.push_back(name);
      throw InputError(channel.location,
                       "criterion '" + criterion.name + "', role '" + channel.role + "': no model role '" +
                           channel.binding + "' in " + spec.bindings->file.string() +
                           suggestion_for(channel.binding, names) + " (its roles: " + joined(names) + ")");
    }
    // A file or column the run lacks is then the binding file's line to correct.
    resolved.push_back({channel.role, found->second.channel, channel.binding, found->second.location});
  }
  return resolved;
}

void check_injury_spec(const InjurySpec& spec, const PluginRegistry& registry) {
  for (const InjuryCriterionSpec& criterion : spec.criteria) {
    const talus_injury_kind& kind = *kind_of(criterion, registry).kind;
    injury_parameters(kind, criterion.parameters, criterion.location.to_string() + " parameters");
    std::vector<std::string> role_names;
    for (uint32_t r = 0; r < kind.n_roles; ++r) role_names.emplace_back(kind.roles[r].name);
    for (const InjuryChannelSpec& channel : criterion.channels)
      if (std::find(role_names.begin(), role_names.end(), channel.role) == role_names.end())
        throw InputError(channel.location, "criterion '" + criterion.name + "' (" + kind.name +
                                               ") has no role '" + channel.role + "'" +
                                               suggestion_for(channel.role, role_names) +
                                               " (its roles: " + joined(role_names) + ")");
    for (const auto& [role, cfc] : criterion.cfc) {
      if (std::find(role_names.begin(), role_names.end(), role) == role_names.end())
        throw InputError(criterion.location, "criterion '" + criterion.name + "': cfc names no role '" +
                                                 role + "'" + suggestion_for(role, role_names));
      if (cfc != 0 && cfc != 60 && cfc != 180 && cfc != 600 && cfc != 1000)
        throw InputError(criterion.location, "criterion '" + criterion.name + "': CFC " +
                                                 std::to_string(cfc) +
                                                 " is not a J211 class (60, 180, 600, 1000; 0 for none)");
    }
    for (uint32_t r = 0; r < kind.n_roles; ++r) {
      const talus_channel_role& role = kind.roles[r];
      const bool bound =
          std::any_of(criterion.channels.begin(), criterion.channels.end(),
                      [&](const InjuryChannelSpec& channel) { return channel.role == role.name; });
      if (!bound && !(role.flags & TALUS_ROLE_OPTIONAL))
        throw InputError(criterion.location, "criterion '" + criterion.name + "' (" + kind.name +
                                                 "): role '" + role.name + "' (" + role.doc +
                                                 ") is required; bind it under channels: to a model role or "
                                                 "FILE:COLUMN" +
                                                 (role.n_components > 1 ? ",..." : "") + " (" +
                                                 std::to_string(role.n_components) + " column(s))");
    }
    for (const ResolvedChannel& channel : resolve_channels(spec, criterion)) {
      const talus_channel_role* role = nullptr;
      for (uint32_t r = 0; r < kind.n_roles; ++r)
        if (channel.role == kind.roles[r].name) role = &kind.roles[r];
      if (channel.channel.columns.size() != role->n_components)
        throw InputError(channel.location, "criterion '" + criterion.name + "', role '" + channel.role +
                                               "' takes " + std::to_string(role->n_components) +
                                               " column(s), one per component; '" + channel.channel.text() +
                                               "' gives " + std::to_string(channel.channel.columns.size()));
    }
  }
}

InjuryRunOutcome evaluate_run_injury(const InjurySpec& spec, const PluginRegistry& registry,
                                     const std::filesystem::path& results_folder) {
  InjuryRunOutcome outcome;
  nlohmann::ordered_json document;
  document["format"] = "talus.injury.v1";
  nlohmann::ordered_json criteria = nlohmann::ordered_json::object();
  std::map<std::string, std::unique_ptr<ChannelTable>> tables;  // each history file read once
  const std::filesystem::path histories = results_folder / "histories";
  for (const InjuryCriterionSpec& criterion : spec.criteria) {
    nlohmann::ordered_json entry;
    entry["criterion"] = criterion.criterion;
    try {
      entry["results"] = evaluate_criterion(spec, criterion, registry, histories, tables, entry);
      ++outcome.evaluated;
      if (entry.contains("warnings"))
        for (const auto& warning : entry["warnings"]) outcome.warnings.push_back(warning.get<std::string>());
    } catch (const std::exception& error) {
      // One criterion that cannot be evaluated (a file the run did not write, a run that stopped
      // before two samples) leaves the others: it is recorded in its place.
      // The kinds' messages name the kind ("criterion 'ligament_rupture': ..."): the instance
      // is added, so that a study with four ligament criteria says which one.
      std::string message = error.what();
      const std::string instance = "criterion '" + criterion.name + "'";
      if (message.find(instance) == std::string::npos) message += " (in " + instance + ")";
      entry["results"] = nlohmann::ordered_json::object();
      entry["error"] = message;
      outcome.errors.push_back(message);
    }
    criteria[criterion.name] = entry;
  }
  document["criteria"] = criteria;
  outcome.json = document.dump(2);
  return outcome;
}

InjuryRunOutcome write_run_injury(const InjurySpec& spec, const PluginRegistry& registry,
                                  const std::filesystem::path& results_folder) {
  InjuryRunOutcome outcome = evaluate_run_injury(spec, registry, results_folder);
  const std::filesystem::path file = results_folder / "injury.json";
  std::ofstream out(file);
  out << outcome.json << '\n';
  if (!out) outcome.errors.push_back(file.string() + ": could not be written");
  return outcome;
}

}  // namespace talus
