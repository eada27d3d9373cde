// Evaluating an injury criterion (a talus_injury_kind) on channel tables: bind each role to
// columns (of one table, or each role to its own table), convert them into the role's unit,
// resample to one uniform grid, CFC-filter each role by its class, call the kind, and collect its
// named results. The same call serves a run's injury.json and `talus injury evaluate`, so both
// give identical results on identical channels.
#pragma once

#include <talus/abi.h>
#include <talus/channel_table.hpp>
#include <talus/error.hpp>

#include <map>
#include <string>
#include <vector>

namespace talus {

struct InjuryOptions {
  std::string time_column = "t";
  /// role -> the columns it is bound to (one per component); unbound roles use the role's
  /// default_columns.
  std::map<std::string, std::vector<std::string>> roles;
  /// Parameters by name; the others take their defaults (REQUIRED ones must be given).
  std::map<std::string, double> parameters;
  /// role -> CFC class replacing the role's (0: unfiltered).
  std::map<std::string, int> cfc;
  /// Sample rate of the uniform grid in Hz; 0: the table's own when uniform, else its median
  /// interval.
  double sample_rate = 0.0;
};

struct InjuryRisk {
  std::string name;
  double probability = 0.0;
};

struct InjuryResultValue {
  std::string name;
  std::string unit;
  double value = 0.0;
  bool has_window = false;
  double t1 = 0.0, t2 = 0.0;  ///< in the table's time unit (time_unit)
  std::string time_unit;
  std::vector<InjuryRisk> risks;
  std::string note;
};

struct InjuryRoleUse {
  std::string role;
  std::vector<std::string> columns;
  std::string source_unit, unit;
  int cfc = 0;
  std::string file;  ///< the table the columns come from (its `file` name)
};

/// Where one role's history comes from: a table, its columns (one per component) and the
/// table's time column; `where` names the binding in messages (a --role option, a study line).
struct InjuryRoleSource {
  const ChannelTable* table = nullptr;
  std::vector<std::string> columns;
  std::string time_column = "t";
  SourceLocation where;
};

struct InjuryReport {
  std::string criterion;
  std::vector<InjuryRoleUse> roles;
  double sample_interval = 0.0;  ///< of the grid, in the table's time unit
  std::vector<InjuryResultValue> results;
  /// With roles on several tables: one line per table that ends before the others by more than
  /// its own sample interval (a truncated file), naming it, its roles' columns, where it ends and
  /// the end the others reach; the criterion then saw only the span all cover.
  std::vector<std::string> warnings;
};

/// The kind's props in schema order from named values; throws InputError (location `where`)
/// naming an unknown parameter (with a suggestion), a missing REQUIRED one, a value out of bounds
/// or a non-integral INTEGER one, and what check_parameters refuses.
std::vector<double> injury_parameters(const talus_injury_kind& kind,
                                      const std::map<std::string, double>& given, const std::string& where);

/// Runs the kind on the table. InputError for bad bindings, units or times (naming file:line);
/// RunError when the kind itself fails (with its message).
InjuryReport evaluate_injury(const talus_injury_kind& kind, const ChannelTable& table,
                             const InjuryOptions& options);

/// Runs the kind on channels from several tables, role -> source (options.roles and
/// options.time_column are not used: the sources say). A role without a source is unbound:
/// an InputError for a required role. The uniform grid starts at the latest first time of the
/// tables and ends at the earliest last time; its interval is options.sample_rate's, else the
/// finest of the tables' own (as for one table). Grid times are in the time unit of the first
/// bound role's table, and so are the results' windows. With every role on one table this is
/// exactly the one-table call. A table that ends before the others is a warning in the report.
InjuryReport evaluate_injury(const talus_injury_kind& kind,
                             const std::map<std::string, InjuryRoleSource>& sources,
                             const InjuryOptions& options);

/// {"HIC15": {"value": ..., "unit": "-", "t1": ..., "t2": ..., "time_unit": "ms", "risk": {...},
/// "note": "..."}, ...}, keyed by result name in the kind's order, pretty-printed.
std::string injury_results_json(const InjuryReport& report);


}  // namespace talus
