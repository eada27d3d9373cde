// talus report RESULTS_DIR [--out FILE]: a self-contained HTML page of a run's results (or, for a
// study's output folder, a page per run and an index), to open in a browser.
#include "commands.hpp"

#include "report/run_page.hpp"
#include "report/study_page.hpp"

#include <talus/error.hpp>

#include <boost/program_options.hpp>

#include <fstream>
#include <iostream>

namespace talus::cli {

int report_command(const std::vector<std::string>& arguments) {
  namespace po = boost::program_options;
  po::options_description options(
      "talus report RESULTS_DIR [--out FILE]\n"
      "An HTML page (inline SVG plots, no script, no network) of a run's results: the header of\n"
      "summary.json, the responses of report.yaml, injury.json, histories/erosion.csv, the energy\n"
      "balance and every history channel. For a study's folder (study.json): a page per run and an index; a "
      "run without a page is\n"
      "named on stderr and on the index, and exits 2 when study.json says that run ended normally");
  std::string folder, output;
  options.add_options()("help,h", "show this help")("out,o", po::value(&output),
                                                    "the page to write (default RESULTS_DIR/report.html)")(
      "results", po::value(&folder), "a results folder (talus run --out) or a study's output folder");
  po::positional_options_description positional;
  positional.add("results", 1);
  po::variables_map values;
  po::store(po::command_line_parser(arguments).options(options).positional(positional).run(), values);
  if (values.count("help")) {
    std::cout << options;
    return exit_success;
  }
  po::notify(values);
  if (folder.empty())
    throw InputError({"talus report", 0, 0}, "give a results folder: talus report RESULTS_DIR");
  if (!std::filesystem::is_directory(folder)) throw InputError({folder, 0, 0}, "no such results folder");
  const std::filesystem::path page =
      output.empty() ? std::filesystem::path(folder) / "report.html" : std::filesystem::path(output);
  if (report::is_study_folder(folder)) {
    const report::StudyReport study = report::write_study_report(folder, page);
    for (const std::string& problem : study.problems) std::cerr << "talus: warning: " << problem << '\n';
    std::cout << "talus: study report in " << page.string() << " (" << study.pages.size() - 1
              << " run pages)\n";
    // A run that failed is already told by `talus run`'s status; a normal run without a page means
    // damaged results, and a script must not take the index for complete.
    return study.normal_run_unreadable ? exit_bad_input : exit_success;
  }
  const report::RunResults results = report::read_run_results(folder);
  const std::string html = report::run_page_html(results);
  std::ofstream stream(page);
  stream << html;
  if (!stream) throw InputError({page.string(), 0, 0}, "cannot write the report page");
  for (const std::string& problem : results.problems) std::cerr << "talus: warning: " << problem << '\n';
  std::cout << "talus: report in " << page.string() << '\n';
  return exit_success;
}

}  // namespace talus::cli
