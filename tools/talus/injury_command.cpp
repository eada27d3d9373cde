// talus injury evaluate --criterion NAME --input CHANNELS.csv [--param NAME=VALUE]...
//   [--role ROLE=COLUMN[,COLUMN...]]... : runs one injury criterion on a stored channel table and
// prints its results as JSON keyed by result name. talus injury evaluate --run RESULTS_DIR --spec
// FILE.yaml: the criteria of an injury: section on a run's histories, printed as the run's
// injury.json would be (the same evaluation, so the same numbers). talus injury list: the criteria loaded,
// with their roles (unit, components, CFC class, default columns) and parameters.
#include "commands.hpp"

#include <talus/channel_table.hpp>
#include <talus/error.hpp>
#include <talus/injury.hpp>
#include <talus/injury_spec.hpp>
#include <talus/nearest_name.hpp>
#include <talus/plugin_host.hpp>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace talus::cli {
namespace {

constexpr const char* injury_usage =
    "usage: talus injury evaluate --criterion NAME --input CHANNELS.csv [--param NAME=VALUE]...\n"
    "                             [--role ROLE=COLUMN[,COLUMN...]]... [--time COLUMN] [--cfc ROLE=CLASS]...\n"
    "                             [--sample-rate HZ] [--plugin-path P]...\n"
    "       talus injury evaluate --run RESULTS_DIR --spec FILE.yaml [--plugin-path P]...\n"
    "       talus injury list [--plugin-path P]...\n";

/// "NAME=VALUE" split at the first '='; `option` names the flag in messages.
std::pair<std::string, std::string> split_assignment(const std::string& text, const std::string& option) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 >= text.size())
    throw InputError({option + " " + text, 0, 0}, "expected NAME=VALUE");
  return {text.substr(0, equals), text.substr(equals + 1)};
}

double parse_number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw InputError({where, 0, 0}, "'" + text + "' is not a number");
  return value;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::istringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) parts.push_back(part);
  return parts;
}

int list_criteria(const PluginRegistry& registry) {
  for (const auto& entry : registry.injuries()) {
    const talus_injury_kind& kind = *entry.kind;
    std::cout << "injury " << kind.name << "  (" << entry.origin.plugin_id << " "
              << entry.origin.plugin_version << ")\n  " << kind.doc << "\n  time unit " << kind.time_unit
              << "\n";
    for (uint32_t r = 0; r < kind.n_roles; ++r) {
      const talus_channel_role& role = kind.roles[r];
      std::cout << "  role " << role.name << " [" << role.unit << ", " << role.n_components
                << " component(s), "
                << (role.cfc ? "CFC " + std::to_string(role.cfc) : std::string("unfiltered")) << "]"
                << ((role.flags & TALUS_ROLE_OPTIONAL) ? " optional" : "")
                << (role.default_columns && role.default_columns[0]
                        ? std::string(" columns ") + role.default_columns
                        : std::string())
                << ": " << role.doc << "\n";
    }
    for (uint32_t k = 0; k < kind.n_parameters; ++k) {
      const talus_parameter& p = kind.parameters[k];
      std::cout << "  - " << p.name << " [" << p.dimension << "] " << p.doc;
      if (!(p.flags & TALUS_PARAMETER_REQUIRED)) std::cout << "; default " << p.default_value;
      std::cout << "\n";
    }
  }
  return exit_success;
}

/// --run RESULTS_DIR --spec FILE.yaml: what the run's injury.json holds, printed.
int evaluate_run(const std::string& run_folder, const std::string& spec_file, const std::string& criterion,
                 const std::string& input, const PluginRegistry& registry) {
  if (run_folder.empty() || spec_file.empty())
    throw InputError({run_folder.empty() ? "--spec" : "--run", 0, 0},
                     "--run RESULTS_DIR and --spec FILE.yaml go together");
  if (!criterion.empty() || !input.empty())
    throw InputError({"--run", 0, 0},
                     "--run/--spec evaluate the criteria of the spec; --criterion and --input "
                     "evaluate one criterion on one table: use one or the other");
  if (!std::filesystem::is_directory(std::filesystem::path(run_folder) / "histories"))
    throw InputError({run_folder, 0, 0}, "not a run's results folder: it has no histories/");
  const InjurySpec spec = read_injury_spec(spec_file);
  if (spec.empty()) throw InputError({spec_file, 0, 0}, "the injury: section declares no criteria");
  check_injury_spec(spec, registry);
  const InjuryRunOutcome outcome = evaluate_run_injury(spec, registry, run_folder);
  std::cout << outcome.json << '\n';
  for (const std::string& error : outcome.errors) std::cerr << "talus injury: " << error << '\n';
  for (const std::string& warning : outcome.warnings)
    std::cerr << "talus injury: warning: " << warning << '\n';
  return outcome.errors.empty() ? exit_success : exit_run_failed;
}

}  // namespace

int injury_command(const std::vector<std::string>& arguments) {
  if (arguments.empty() || (arguments[0] != "evaluate" && arguments[0] != "list")) {
    std::cerr << injury_usage;
    return exit_bad_input;
  }
  namespace po = boost::program_options;
  po::options_description options(
      std::string(injury_usage) +
      "Channels are converted from the table's '# units:' line into the units the "
      "criterion declares,\nresampled to one uniform grid and CFC filtered per role");
  std::string criterion, input, time_column = "t", run_folder, spec_file;
  std::vector<std::string> parameter_texts, role_texts, cfc_texts, plugin_paths;
  double sample_rate = 0.0;
  options.add_options()("help,h", "show this help")("criterion,c", po::value(&criterion),
                                                    "the criterion (talus injury list)")(
      "input,i", po::value(&input), "channel table: '# units:' line, header, rows")(
      "param,p", po::value(&parameter_texts)->composing(), "a parameter of the criterion, NAME=VALUE")(
      "role,r", po::value(&role_texts)->composing(),
      "bind a role to columns, ROLE=COLUMN[,COLUMN...] (one per component)")(
      "time", po::value(&time_column)->default_value("t"), "the time column")(
      "cfc", po::value(&cfc_texts)->composing(), "replace a role's filter class, ROLE=CLASS (0: unfiltered)")(
      "sample-rate", po::value(&sample_rate),
      "uniform grid rate in Hz (default: the table's own when uniform, else its median interval)")(
      "plugin-path", po::value(&plugin_paths)->composing(), "extra plugin library or folder")(
      "run", po::value(&run_folder), "a run's results folder: evaluate --spec's criteria on its histories/")(
      "spec", po::value(&spec_file),
      "with --run: a YAML file (a study or a standalone one) with an injury: section");
  po::variables_map values;
  const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
  po::store(po::command_line_parser(rest).options(options).run(), values);
  if (values.count("help")) {
    std::cout << options;
    return exit_success;
  }
  po::notify(values);

  PluginRegistry registry;
  registry.load_default_plugins(std::vector<std::filesystem::path>(plugin_paths.begin(), plugin_paths.end()));
  if (arguments[0] == "list") return list_criteria(registry);

  if (!run_folder.empty() || !spec_file.empty())
    return evaluate_run(run_folder, spec_file, criterion, input, registry);
  if (criterion.empty())
    throw InputError({"--criterion", 0, 0}, "talus injury evaluate needs --criterion NAME");
  if (input.empty()) throw InputError({"--input", 0, 0}, "talus injury evaluate needs --input CHANNELS.csv");
  const InjuryKindEntry* entry = registry.find_injury(criterion);
  if (entry == nullptr) {
    std::vector<std::string> names;
    for (const auto& injury : registry.injuries()) names.emplace_back(injury.kind->name);
    throw InputError({"--criterion", 0, 0}, "there is no injury criterion '" + criterion + "'" +
                                                suggestion_for(criterion, names) + " (talus injury list)");
  }
  InjuryOptions injury_options;
  injury_options.time_column = time_column;
  injury_options.sample_rate = sample_rate;
  for (const auto& text : parameter_texts) {
    const auto [name, value] = split_assignment(text, "--param");
    injury_options.parameters[name] = parse_number(value, "--param " + text);
  }
  for (const auto& text : role_texts) {
    const auto [role, columns] = split_assignment(text, "--role");
    injury_options.roles[role] = split_commas(columns);
  }
  for (const auto& text : cfc_texts) {
    const auto [role, value] = split_assignment(text, "--cfc");
    const double cfc = parse_number(value, "--cfc " + text);
    if (!(cfc >= 0.0 && cfc <= 100000.0) || cfc != std::floor(cfc))
      throw InputError({"--cfc " + text, 0, 0},
                       "the channel class must be a whole number (60, 180, 600, 1000; 0 = none)");
    injury_options.cfc[role] = static_cast<int>(cfc);
  }
  const ChannelTable table = read_channel_table(input);
  InjuryReport report;
  try {
    report = evaluate_injury(*entry->kind, table, injury_options);
  } catch (const RunError& error) {
    std::cerr << "talus injury: " << error.what() << '\n';
    return exit_run_failed;
  }
  std::cout << injury_results_json(report) << '\n';
  return exit_success;
}

}  // namespace talus::cli
