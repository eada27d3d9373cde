// talus run DECK --out DIR: read, override, run, write the results folder. A study file
// (.yaml/.yml) goes to run_study_command.
#include "commands.hpp"

#include <talus/deck_builder.hpp>
#include <talus/error.hpp>
#include <talus/injury_spec.hpp>
#include <talus/solver.hpp>
#include <talus/study.hpp>

#include <boost/program_options.hpp>

#include <iostream>

namespace talus::cli {

int run_command(const std::vector<std::string>& arguments) {
  namespace po = boost::program_options;
  po::options_description options("talus run DECK --out DIR [options]");
  std::string deck, output;
  int threads = 1;
  bool allow_unsupported = false;
  std::string format, injury_file;
  std::vector<std::string> overrides, plugin_paths;
  options.add_options()("help,h", "show this help")("out,o", po::value(&output),
                                                    "results folder (created; existing files are replaced); "
                                                    "default results/<deck name>; for a study, instead "
                                                    "of outputs.folder")(
      "threads,t", po::value(&threads)->default_value(1), "threads for the element loop")(
      "set", po::value(&overrides)->composing(),
      "override a parameter: PATH=VALUE, e.g. materials/1/E=0.2 or parameters/thickness=2.5 (a *PARAMETER)")(
      "allow-unsupported", po::bool_switch(&allow_unsupported),
      "skip keywords that change the physics but that Talus cannot read (each is warned about)")(
      "format", po::value(&format),
      "the main file's format, as LS-DYNA's command line gives it: standard, i10, long")(
      "plugin-path", po::value(&plugin_paths)->composing(), "extra plugin library or folder")(
      "injury", po::value(&injury_file),
      "injury criteria to evaluate after the run into injury.json: a YAML file with an injury: section")(
      "deck", po::value(&deck)->required(), "keyword deck, or a study (.yaml, .yml) to run");
  po::positional_options_description positional;
  positional.add("deck", 1);
  po::variables_map values;
  po::store(po::command_line_parser(arguments).options(options).positional(positional).run(), values);
  if (values.count("help")) {
    std::cout << options;
    return exit_success;
  }
  if (!values.count("deck")) throw InputError({}, "talus run needs a keyword deck: talus run DECK --out DIR");
  if (is_study_file(values["deck"].as<std::string>())) {
    po::notify(values);
    if (!injury_file.empty())
      throw InputError({"--injury", 0, 0}, "a study declares its criteria in its own injury: section");
    return run_study_command(deck, output, threads, overrides, plugin_paths);
  }
  po::notify(values);
  // Without --out, a deck's results go to results/<deck name> in the current folder.
  if (output.empty())
    output = (std::filesystem::path("results") / std::filesystem::path(deck).stem()).string();

  std::vector<ParameterOverride> parsed;
  ReadOptions read_options;
  for (const std::string& text : overrides) {
    // parameters/NAME=VALUE replaces a *PARAMETER of the deck before the cards are read.
    if (text.rfind("parameters/", 0) == 0) {
      const size_t equals = text.find('=');
      const std::string name = text.substr(11, equals == std::string::npos ? std::string::npos : equals - 11);
      if (equals == std::string::npos || name.empty() || equals + 1 >= text.size())
        throw InputError({}, "--set " + text + ": expected parameters/NAME=VALUE");
      read_options.parameter_overrides[name] = text.substr(equals + 1);
      continue;
    }
    parsed.push_back(parse_parameter_override(text));
  }
  if (format == "i10")
    read_options.format = FieldFormat::i10;
  else if (format == "long")
    read_options.format = FieldFormat::long_format;
  else if (format == "standard")
    read_options.format = FieldFormat::standard;
  else if (!format.empty())
    throw InputError({}, "--format " + format + ": expected standard, i10 or long");
  BuildOptions build_options;
  build_options.allow_unsupported = allow_unsupported;
  std::vector<std::filesystem::path> paths(plugin_paths.begin(), plugin_paths.end());
  RunOptions run_options;
  run_options.output_directory = output;
  run_options.threads = threads;
  run_options.progress = &std::cerr;
  // The criteria are checked before the run, so that a typo does not wait for the run's end.
  InjurySpec injury;
  PluginRegistry injury_registry;
  if (!injury_file.empty()) {
    injury = read_injury_spec(injury_file);
    injury_registry.load_default_plugins(paths);
    check_injury_spec(injury, injury_registry);
  }
  const RunSummary summary = run_deck(deck, run_options, parsed, paths, read_options, build_options);
  size_t injury_errors = 0;
  if (!injury.empty()) {
    const InjuryRunOutcome outcome = write_run_injury(injury, injury_registry, output);
    for (const std::string& error : outcome.errors) std::cerr << "talus: injury: " << error << '\n';
    for (const std::string& warning : outcome.warnings)
      std::cerr << "talus: injury: warning: " << warning << '\n';
    injury_errors = outcome.errors.size();
  }
  std::cout << "talus: results in " << std::filesystem::absolute(output).string()
            << " (summary.json, histories/" << (summary.field_output ? ", fields/fields.pvd" : "")
            << (injury.empty() ? "" : ", injury.json") << ")\n";
  return summary.termination == "normal" && injury_errors == 0 ? exit_success : exit_run_failed;
}

}  // namespace talus::cli
