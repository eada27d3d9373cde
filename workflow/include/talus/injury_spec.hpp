// Injury criteria declared for a run: the `injury:` section of a study (or a YAML file holding
// only that section, for `talus run DECK --injury FILE.yaml`), a model's role-binding file, and
// evaluating the criteria on a run's histories into its injury.json. Formats (docs/studies.md):
//
//   injury:
//     bindings: knee_roles.yaml          # optional, relative to the file that names it
//     criteria:
//       - name: mcl_rupture              # the instance name, unique
//         criterion: ligament_rupture    # the kind (talus injury list)
//         channels:                      # criterion role -> a model role, or FILE:COLUMN[,COLUMN...]
//           ligament.elongation: mcl.elongation
//           joint.angle: "angle_1.csv:angle"
//         parameters: {initial_length: 92.0}
//         cfc: {joint.angle: 0}          # optional: replaces a role's CFC class
//         sample_rate: 10000             # optional, Hz
//
//   binding file:  roles: { mcl.elongation: "sensor_11.csv:elongation", ... }
//
// Files are relative to the run's histories/ folder. injury.json:
//   {"format": "talus.injury.v1", "criteria": {"<name>": {"criterion", "plugin", "channels",
//    "parameters", "results"}}}, results being exactly what `talus injury evaluate` prints.
#pragma once

#include <talus/error.hpp>
#include <talus/plugin_host.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace talus {

/// A history file of the run and columns of it, one per component: "sensor_11.csv:elongation".
struct ChannelReference {
  std::string file;
  std::vector<std::string> columns;
  /// "file:column[,column...]"
  std::string text() const;
};

/// Whether a binding names a file directly (FILE:COLUMNS) rather than a model role.
bool is_channel_reference(const std::string& text);

/// Parses "file:column[,column...]"; InputError at `where` for an empty file or column.
ChannelReference parse_channel_reference(const std::string& text, const SourceLocation& where);

/// A model's role-binding file: model role -> channel.
struct RoleBindings {
  std::filesystem::path file;
  struct Binding {
    ChannelReference channel;
    SourceLocation location;
  };
  std::map<std::string, Binding> roles;
};

/// Reads a binding file (`roles:` mapping); InputError naming file:line for a malformed one.
RoleBindings read_role_bindings(const std::filesystem::path& file);

/// One criterion role bound to a model role or to FILE:COLUMNS, as written.
struct InjuryChannelSpec {
  std::string role;
  std::string binding;
  SourceLocation location;
};

/// One criterion instance of the `criteria:` list.
struct InjuryCriterionSpec {
  std::string name;
  std::string criterion;
  SourceLocation location;
  std::vector<InjuryChannelSpec> channels;
  std::map<std::string, double> parameters;
  std::map<std::string, int> cfc;
  double sample_rate = 0.0;
};

struct InjurySpec {
  std::filesystem::path file;            ///< the file the section is in
  std::optional<RoleBindings> bindings;  ///< from bindings:, read with the section
  std::vector<InjuryCriterionSpec> criteria;
  bool empty() const { return criteria.empty(); }
};

/// Reads a file's `injury:` section: a standalone file (only `injury:`), or a study file (its
/// other keys are left to the study reader). InputError naming file:line for any mistake.
InjurySpec read_injury_spec(const std::filesystem::path& file);

/// A criterion role resolved to its channel; `via` names the model role it came through (empty
/// for FILE:COLUMNS).
struct ResolvedChannel {
  std::string role;
  ChannelReference channel;
  std::string via;
  SourceLocation location;
};

/// Resolves a criterion's channels: FILE:COLUMNS as given, a model role through the bindings.
/// InputError at the binding's line for a model role the bindings do not have (with the nearest
/// one) or when there are no bindings.
std::vector<ResolvedChannel> resolve_channels(const InjurySpec& spec, const InjuryCriterionSpec& criterion);

/// Checks everything that can be checked before a run: each criterion's kind is loaded (with
/// the nearest name), its parameters are valid, its channels name roles it has, every
/// required role is bound and every model role resolves. Throws InputError at the line.
void check_injury_spec(const InjurySpec& spec, const PluginRegistry& registry);

/// What evaluating a run's criteria gave: the injury.json text, and one message per criterion
/// that could not be evaluated (it has an "error" and empty results in the file).
struct InjuryRunOutcome {
  std::string json;
  size_t evaluated = 0;
  std::vector<std::string> errors;
  /// The evaluated criteria's warnings (a channel file that ends before the others), each also
  /// under "warnings" in its injury.json entry.
  std::vector<std::string> warnings;
};

/// Evaluates every criterion on <results_folder>/histories (what a run wrote, also when it
/// stopped early). A missing file or column is that criterion's error, naming the file and
/// the columns it has.
InjuryRunOutcome evaluate_run_injury(const InjurySpec& spec, const PluginRegistry& registry,
                                     const std::filesystem::path& results_folder);

/// evaluate_run_injury, written to <results_folder>/injury.json.
InjuryRunOutcome write_run_injury(const InjurySpec& spec, const PluginRegistry& registry,
                                  const std::filesystem::path& results_folder);

}  // namespace talus
