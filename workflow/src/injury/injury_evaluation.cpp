// Binding, converting, resampling and filtering channels for an injury kind, and calling it.
#include <talus/error.hpp>
#include <talus/injury.hpp>
#include <talus/nearest_name.hpp>
#include <talus/sdk/cfc_filter.hpp>
#include <talus/units.hpp>

#include "injury_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace talus {
namespace {

std::vector<std::string> split_columns(const char* text) {
  std::vector<std::string> columns;
  if (text == nullptr) return columns;
  std::istringstream stream(text);
  std::string column;
  while (std::getline(stream, column, ',')) columns.push_back(column);
  return columns;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

/// The grid interval in the table's time unit: the table's own when uniform, the requested
/// rate's, or the median interval.
double grid_interval(const std::vector<double>& times, double sample_rate, double seconds_per_unit) {
  if (sample_rate > 0) return 1.0 / sample_rate / seconds_per_unit;
  if (sdk::is_uniformly_sampled(times))
    return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  std::vector<double> intervals;
  for (size_t i = 1; i < times.size(); ++i) intervals.push_back(times[i] - times[i - 1]);
  std::nth_element(intervals.begin(), intervals.begin() + static_cast<std::ptrdiff_t>(intervals.size() / 2),
                   intervals.end());
  return intervals[intervals.size() / 2];
}

}  // namespace

std::vector<double> injury_parameters(const talus_injury_kind& kind,
                                      const std::map<std::string, double>& given, const std::string& where) {
  std::vector<std::string> names;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) names.emplace_back(kind.parameters[k].name);
  for (const auto& [name, value] : given)
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw InputError({where, 0, 0},
                       std::string("criterion '") + kind.name + "' has no parameter '" + name + "'" +
                           suggestion_for(name, names) +
                           (names.empty() ? " (it has none)" : " (it has: " + joined(names) + ")"));
  std::vector<double> props;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) {
    const talus_parameter& p = kind.parameters[k];
    const auto found = given.find(p.name);
    if (found == given.end() && (p.flags & TALUS_PARAMETER_REQUIRED))
      throw InputError({where, 0, 0}, std::string("criterion '") + kind.name + "' needs parameter '" +
                                          p.name + "' (" + p.doc + "): --param " + p.name + "=VALUE");
    const double value = found == given.end() ? p.default_value : found->second;
    if (!(value >= p.lower_bound && value <= p.upper_bound)) {
      std::ostringstream message;
      message << "criterion '" << kind.name << "': parameter '" << p.name << "' = " << value
              << " is outside [" << p.lower_bound << ", " << p.upper_bound << "]";
      throw InputError({where, 0, 0}, message.str());
    }
    if ((p.flags & TALUS_PARAMETER_INTEGER) && value != std::floor(value))
      throw InputError({where, 0, 0}, std::string("criterion '") + kind.name + "': parameter '" + p.name +
                                          "' must be an integer");
    props.push_back(value);
  }
  if (kind.check_parameters != nullptr) {
    char message[512] = {0};
    if (kind.check_parameters(props.data(), message, sizeof(message)) != TALUS_STATUS_OK) {
      message[sizeof(message) - 1] = '\0';
      throw InputError({where, 0, 0}, std::string("criterion '") + kind.name + "': " + message);
    }
  }
  return props;
}

namespace {

/// One table's time column, checked and converted into the grid's time unit.
struct TableTimes {
  const ChannelTable* table = nullptr;
  std::vector<double> times;
  std::string unit;
};

TableTimes table_times(const ChannelTable& table, const std::string& time_column) {
  const SourceLocation header{table.file, table.header_line, 0};
  const int time_index = table.column_index(time_column);
  if (time_index < 0)
    throw InputError(header, "no time column '" + time_column + "' (columns: " + joined(table.names) +
                                 "); name it with --time COLUMN");
  const std::string& time_unit = table.units[time_index];
  const auto time_kind = parse_unit(time_unit);
  if (!time_kind || !time_kind->same_dimension(*parse_unit("s")))
    throw InputError({table.file, table.units_line, 0},
                     "time column '" + time_column + "' has unit '" + time_unit + "', which is not a time");
  const std::vector<double>& times = table.columns[time_index];
  if (times.size() < 2) throw InputError(header, "a criterion needs at least two samples");
  for (size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) {
      std::ostringstream message;
      message << "time does not increase: " << time_column << " = " << times[i] << " after " << times[i - 1]
              << " (line " << table.row_lines[i - 1] << ")";
      throw InputError({table.file, table.row_lines[i], 0}, message.str());
    }
  return {&table, times, time_unit};
}

/// A line for each table that ends before the latest end of the tables by more than its own
/// median sample interval: its channels are cut there, and the criterion sees only the span
/// every table covers (the start is not checked: sensors may begin late by design).
std::vector<std::string> truncation_warnings(const talus_injury_kind& kind,
                                             const std::vector<TableTimes>& tables,
                                             const std::map<std::string, InjuryRoleSource>& sources,
                                             const std::string& time_unit, double shared_end) {
  std::vector<std::string> warnings;
  if (tables.size() < 2) return warnings;
  const TableTimes* longest = &tables.front();
  for (const TableTimes& entry : tables)
    if (entry.times.back() > longest->times.back()) longest = &entry;
  for (const TableTimes& entry : tables) {
    const double own_interval = grid_interval(entry.times, 0.0, 1.0);
    if (!(entry.times.back() < longest->times.back() - own_interval)) continue;
    std::string channels;
    for (const auto& [role, source] : sources)
      if (source.table == entry.table) {
        channels += channels.empty() ? "" : "; ";
        channels += "role '" + role + "': " + joined(source.columns);
      }
    std::ostringstream message;
    message << "criterion '" << kind.name << "': " << entry.table->file << " (" << channels
            << ") ends at t = " << entry.times.back() << " " << time_unit << ", before the "
            << longest->times.back() << " " << time_unit << " that " << longest->table->file
            << " reaches; the criterion is evaluated up to t = " << shared_end << " " << time_unit
            << " only, the end every file reaches";
    warnings.push_back(message.str());
  }
  return warnings;
}

/// values(times) linearly interpolated at start + k interval, k < count, clamped to the last
/// time: with start at the first time this is sdk::resample_uniform, sample for sample.
std::vector<double> resample_on_grid(const std::vector<double>& times, const std::vector<double>& values,
                                     double start, double interval, size_t count) {
  std::vector<double> out;
  out.reserve(count);
  size_t segment = 0;
  for (size_t k = 0; k < count; ++k) {
    const double t = std::min(start + static_cast<double>(k) * interval, times.back());
    while (segment + 2 < times.size() && times[segment + 1] < t) ++segment;
    const double t0 = times[segment], t1 = times[segment + 1];
    const double weight = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    out.push_back(values[segment] + weight * (values[segment + 1] - values[segment]));
  }
  return out;
}

void check_role_options(const talus_injury_kind& kind, const InjuryOptions& options) {
  std::vector<std::string> role_names;
  for (uint32_t r = 0; r < kind.n_roles; ++r) role_names.emplace_back(kind.roles[r].name);
  for (const auto& [role, cfc] : options.cfc) {
    if (std::find(role_names.begin(), role_names.end(), role) == role_names.end())
      throw InputError({"--cfc " + role, 0, 0}, std::string("criterion '") + kind.name + "' has no role '" +
                                                    role + "'" + suggestion_for(role, role_names));
    if (cfc != 0 && !sdk::is_cfc_class(cfc))
      throw InputError({"--cfc " + role, 0, 0}, "CFC " + std::to_string(cfc) +
                                                    " is not a J211 class (60, 180, 600, 1000; 0 for none)");
  }
}

/// The evaluation proper: `grid_tables` set the grid (every table a role is bound to, and for
/// one table that table even when no role is bound), `sources` the roles.
InjuryReport evaluate_on_sources(const talus_injury_kind& kind,
                                 const std::map<std::string, InjuryRoleSource>& sources,
                                 const std::vector<std::pair<const ChannelTable*, std::string>>& grid_tables,
                                 const InjuryOptions& options) {
  InjuryReport report;
  report.criterion = kind.name;
  check_role_options(kind, options);
  const std::vector<double> props = injury_parameters(kind, options.parameters, "--param");
  if (grid_tables.empty())
    throw InputError({}, std::string("criterion '") + kind.name + "': no role is bound to a channel");

  // The grid: in the first table's time unit, over the span all tables cover.
  std::vector<TableTimes> tables;
  for (const auto& [table, time_column] : grid_tables) tables.push_back(table_times(*table, time_column));
  const std::string time_unit = tables.front().unit;
  const double seconds_per_unit = parse_unit(time_unit)->scale;
  double start = tables.front().times.front(), end = tables.front().times.back();
  double interval = grid_interval(tables.front().times, options.sample_rate, seconds_per_unit);
  for (size_t k = 1; k < tables.size(); ++k) {
    TableTimes& other = tables[k];
    const double factor = unit_conversion_factor(other.unit, time_unit);
    if (factor != 1.0)
      for (double& t : other.times) t *= factor;
    start = std::max(start, other.times.front());
    end = std::min(end, other.times.back());
    interval = std::min(interval, grid_interval(other.times, options.sample_rate, seconds_per_unit));
  }
  if (!(end > start)) {
    std::ostringstream message;
    message << "criterion '" << kind.name << "': the channel tables share no time span (latest start "
            << start << " " << time_unit << ", earliest end " << end << ")";
    throw InputError({tables.back().table->file, 0, 0}, message.str());
  }
  const auto n_grid = static_cast<size_t>(std::floor((end - start) / interval + 1e-6)) + 1;
  if (n_grid < 2)
    throw InputError({tables.front().table->file, tables.front().table->header_line, 0},
                     "a criterion needs at least two samples on the uniform grid");
  report.sample_interval = interval;
  report.warnings = truncation_warnings(kind, tables, sources, time_unit, end);
  const double to_kind_time = unit_conversion_factor(time_unit, kind.time_unit);
  auto times_of = [&](const ChannelTable* table) -> const std::vector<double>& {
    for (const TableTimes& entry : tables)
      if (entry.table == table) return entry.times;
    throw std::logic_error("a role's table is not among the grid tables");
  };

  // Roles: bind, convert, resample, filter. Values laid out component-major per role.
  std::vector<std::vector<double>> role_values(kind.n_roles);
  std::vector<talus_channel_history> histories(kind.n_roles);
  std::vector<std::string> role_units(kind.n_roles);  // the units histories[r].unit points into
  for (uint32_t r = 0; r < kind.n_roles; ++r) {
    const talus_channel_role& role = kind.roles[r];
    histories[r] = talus_channel_history{sizeof(talus_channel_history), role.name, role.unit, 0, 0, nullptr};
    const auto found = sources.find(role.name);
    if (found == sources.end()) {
      if (role.flags & TALUS_ROLE_OPTIONAL) continue;
      throw InputError({}, std::string("criterion '") + kind.name + "': role '" + role.name + "' (" +
                               role.doc + ") is required; bind it to " + std::to_string(role.n_components) +
                               " column(s) FILE:COLUMN[,...] or a model role");
    }
    const InjuryRoleSource& source = found->second;
    const ChannelTable& table = *source.table;
    const SourceLocation units_line{table.file, table.units_line, 0};
    if (source.columns.size() != role.n_components)
      throw InputError(source.where,
                       "role '" + std::string(role.name) + "' takes " + std::to_string(role.n_components) +
                           " column(s), one per component; got " + std::to_string(source.columns.size()) +
                           " (" + joined(source.columns) + ")");
    InjuryRoleUse use{role.name, source.columns, {}, role.unit, 0, table.file};
    const auto cfc_override = options.cfc.find(role.name);
    use.cfc = cfc_override != options.cfc.end() ? cfc_override->second : static_cast<int>(role.cfc);
    const std::vector<double>& times = times_of(source.table);
    for (const auto& column : source.columns) {
      const int index = table.column_index(column);
      if (index < 0)
        throw InputError(source.where, "role '" + std::string(role.name) + "' (" + role.doc +
                                           ") needs column '" + column + "', which " + table.file +
                                           " does not have (its columns: " + joined(table.names) + ")");
      const bool unconverted = std::string(role.unit) == "*";
      if (unconverted && !use.source_unit.empty() && use.source_unit != table.units[index])
        throw InputError(units_line, "role '" + std::string(role.name) +
                                         "' takes its columns unconverted, so they must share one unit; '" +
                                         column + "' is in '" + table.units[index] + "', the others in '" +
                                         use.source_unit + "'");
      double factor = 1.0;
      try {
        if (!unconverted) factor = unit_conversion_factor(table.units[index], role.unit);
      } catch (const std::invalid_argument& problem) {
        throw InputError(units_line,
                         "column '" + column + "' for role '" + role.name + "': " + problem.what());
      }
      use.source_unit = table.units[index];
      std::vector<double> converted = table.columns[index];
      for (double& value : converted) value *= factor;
      std::vector<double> uniform = resample_on_grid(times, converted, start, interval, n_grid);
      if (use.cfc != 0) {
        try {
          uniform = sdk::cfc_filter(uniform, interval * seconds_per_unit, use.cfc);
        } catch (const std::invalid_argument& problem) {
          throw InputError({table.file, table.header_line, 0},
                           "role '" + std::string(role.name) + "': " + problem.what());
        }
      }
      role_values[r].insert(role_values[r].end(), uniform.begin(), uniform.end());
    }
    if (std::string(role.unit) == "*") use.unit = use.source_unit;
    role_units[r] = use.unit;
    histories[r].unit = role_units[r].c_str();
    histories[r].n_components = role.n_components;
    histories[r].cfc = static_cast<uint32_t>(use.cfc);
    report.roles.push_back(use);
  }
  const auto n_samples = static_cast<int64_t>(n_grid);
  for (uint32_t r = 0; r < kind.n_roles; ++r)
    if (histories[r].n_components > 0) histories[r].values = role_values[r].data();

  std::vector<talus_injury_result> results(std::max<uint32_t>(kind.max_results, 1));
  for (auto& result : results) {
    result = talus_injury_result{};
    result.struct_size = sizeof(talus_injury_result);
  }
  uint32_t n_results = 0;
  char message[1024] = {0};
  const talus_injury_evaluation evaluation{sizeof(talus_injury_evaluation),
                                           props.data(),
                                           n_samples,
                                           start * to_kind_time,
                                           interval * to_kind_time,
                                           histories.data(),
                                           kind.n_roles,
                                           results.data(),
                                           kind.max_results,
                                           &n_results,
                                           message,
                                           sizeof(message)};
  if (kind.evaluate(&evaluation) != TALUS_STATUS_OK) {
    message[sizeof(message) - 1] = '\0';
    throw RunError(std::string("criterion '") + kind.name +
                   "' failed: " + (message[0] ? message : "no reason given"));
  }
  for (uint32_t k = 0; k < std::min(n_results, kind.max_results); ++k) {
    talus_injury_result& raw = results[k];
    raw.name[TALUS_INJURY_NAME_CAPACITY - 1] = raw.unit[TALUS_INJURY_UNIT_CAPACITY - 1] = '\0';
    raw.note[TALUS_INJURY_NOTE_CAPACITY - 1] = '\0';
    InjuryResultValue value{
        raw.name,  raw.unit, raw.value, raw.has_window != 0, raw.t1 / to_kind_time, raw.t2 / to_kind_time,
        time_unit, {},       raw.note};
    for (uint32_t q = 0; q < std::min<uint32_t>(raw.n_risks, TALUS_INJURY_MAX_RISKS); ++q) {
      raw.risk_names[q][TALUS_INJURY_NAME_CAPACITY - 1] = '\0';
      value.risks.push_back({raw.risk_names[q], raw.risk_probabilities[q]});
    }
    report.results.push_back(std::move(value));
  }
  return report;
}

}  // namespace

InjuryReport evaluate_injury(const talus_injury_kind& kind, const ChannelTable& table,
                             const InjuryOptions& options) {
  // The roles bound on the command line (or in a test), checked with hints for --role; then
  // the columns each role takes from the one table.
  const SourceLocation header{table.file, table.header_line, 0};
  std::vector<std::string> role_names;
  for (uint32_t r = 0; r < kind.n_roles; ++r) role_names.emplace_back(kind.roles[r].name);
  for (const auto& [role, columns] : options.roles)
    if (std::find(role_names.begin(), role_names.end(), role) == role_names.end())
      throw InputError({"--role " + role, 0, 0}, std::string("criterion '") + kind.name + "' has no role '" +
                                                     role + "'" + suggestion_for(role, role_names) +
                                                     " (its roles: " + joined(role_names) + ")");
  check_role_options(kind, options);
  injury_parameters(kind, options.parameters, "--param");  // parameter errors before column errors
  table_times(table, options.time_column);
  std::map<std::string, InjuryRoleSource> sources;
  for (uint32_t r = 0; r < kind.n_roles; ++r) {
    const talus_channel_role& role = kind.roles[r];
    const bool optional = (role.flags & TALUS_ROLE_OPTIONAL) != 0;
    const auto given = options.roles.find(role.name);
    const bool bound_explicitly = given != options.roles.end();
    const std::vector<std::string> columns =
        bound_explicitly ? given->second : split_columns(role.default_columns);
    bool all_present = !columns.empty();
    for (const auto& column : columns) all_present = all_present && table.column_index(column) >= 0;
    if (optional && !bound_explicitly && !all_present) continue;
    const SourceLocation where{"--role " + std::string(role.name), 0, 0};
    if (columns.size() != role.n_components)
      throw InputError(
          where, "role '" + std::string(role.name) + "' takes " + std::to_string(role.n_components) +
                     " column(s), one per component; got " + std::to_string(columns.size()) +
                     (columns.empty() ? " (bind it with --role " + std::string(role.name) + "=COLUMN[,...])"
                                      : " (" + joined(columns) + ")"));
    for (const auto& column : columns)
      if (table.column_index(column) < 0)
        throw InputError(header, "role '" + std::string(role.name) + "' (" + role.doc + ") needs column '" +
                                     column + "', which the header does not have (columns: " +
                                     joined(table.names) + "); bind it with --role " + role.name + "=COLUMN" +
                                     (role.n_components > 1 ? ",..." : ""));
    sources[role.name] = InjuryRoleSource{&table, columns, options.time_column, where};
  }
  return evaluate_on_sources(kind, sources, {{&table, options.time_column}}, options);
}

InjuryReport evaluate_injury(const talus_injury_kind& kind,
                             const std::map<std::string, InjuryRoleSource>& sources,
                             const InjuryOptions& options) {
  // The grid tables in the kind's role order, each once, so the first bound role's table sets
  // the time unit.
  std::vector<std::pair<const ChannelTable*, std::string>> grid_tables;
  for (uint32_t r = 0; r < kind.n_roles; ++r) {
    const auto found = sources.find(kind.roles[r].name);
    if (found == sources.end() || found->second.table == nullptr) continue;
    const std::pair<const ChannelTable*, std::string> entry{found->second.table, found->second.time_column};
    if (std::find(grid_tables.begin(), grid_tables.end(), entry) == grid_tables.end())
      grid_tables.push_back(entry);
  }
  std::vector<std::string> role_names;
  for (uint32_t r = 0; r < kind.n_roles; ++r) role_names.emplace_back(kind.roles[r].name);
  for (const auto& [role, source] : sources) {
    if (std::find(role_names.begin(), role_names.end(), role) == role_names.end())
      throw InputError(source.where, std::string("criterion '") + kind.name + "' has no role '" + role + "'" +
                                         suggestion_for(role, role_names) +
                                         " (its roles: " + joined(role_names) + ")");
    if (source.table == nullptr) throw std::logic_error("an injury role source without a table");
  }
  return evaluate_on_sources(kind, sources, grid_tables, options);
}

nlohmann::ordered_json injury_results_object(const InjuryReport& report) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& result : report.results) {
    nlohmann::ordered_json item;
    item["value"] = result.value;
    item["unit"] = result.unit;
    if (result.has_window) {
      item["t1"] = result.t1;
      item["t2"] = result.t2;
      item["time_unit"] = result.time_unit;
    }
    if (!result.risks.empty()) {
      nlohmann::ordered_json risks = nlohmann::ordered_json::object();
      for (const auto& risk : result.risks) risks[risk.name] = risk.probability;
      item["risk"] = risks;
    }
    if (!result.note.empty()) item["note"] = result.note;
    out[result.name] = item;
  }
  return out;
}

std::string injury_results_json(const InjuryReport& report) {
  return injury_results_object(report).dump(2);
}

}  // namespace talus
