#include "study_page.hpp"

#include "html_page.hpp"
#include "run_page.hpp"

#include <talus/error.hpp>

#include <fstream>
#include <sstream>

namespace talus::report {
namespace {

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream stream(file);
  stream << text;
  if (!stream) throw InputError({file.string(), 0, 0}, "cannot write the report page");
}

std::string json_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return format_number(value.get<double>());
  return value.is_null() ? "" : value.dump();
}

}  // namespace

StudyReport write_study_report(const std::filesystem::path& folder, const std::filesystem::path& index_file) {
  nlohmann::json study;
  {
    std::ifstream stream(folder / "study.json");
    try {
      study = nlohmann::json::parse(stream);
    } catch (const nlohmann::json::exception& problem) {
      throw InputError({(folder / "study.json").string(), 0, 0}, problem.what());
    }
  }
  StudyReport report;
  report.pages = {index_file};
  std::vector<RunResults> runs;
  std::vector<std::vector<std::string>> rows;
  const auto index_folder = std::filesystem::absolute(index_file).parent_path();
  for (const auto& entry : study.value("runs", nlohmann::json::array())) {
    const std::string name = entry.value("name", std::string());
    const auto run_folder = folder / entry.value("folder", name);
    std::string overrides;
    if (entry.contains("overrides") && entry["overrides"].is_object())
      for (const auto& [path, value] : entry["overrides"].items())
        overrides += (overrides.empty() ? "" : ", ") + path + " = " + json_text(value);
    std::string link;
    try {
      RunResults run = read_run_results(run_folder);
      const auto page = run_folder / "report.html";
      const std::string back = std::filesystem::relative(std::filesystem::absolute(index_file),
                                                         std::filesystem::absolute(run_folder))
                                   .generic_string();
      write_text(page, run_page_html(run, back));
      report.pages.push_back(page);
      link = std::filesystem::relative(std::filesystem::absolute(page), index_folder).generic_string();
      runs.push_back(std::move(run));
    } catch (const InputError& problem) {
      // Listed without a link, and said: a run that failed before writing results, results
      // that cannot be read (a bad report.yaml, a removed folder), or a page that cannot be
      // written.
      std::string line = "run ";
      line += name;
      line += ": no page: ";
      line += problem.what();
      report.problems.push_back(std::move(line));
      if (entry.value("termination", std::string()) == "normal") report.normal_run_unreadable = true;
    }
    const double error = entry.value("largest_energy_balance_error", 0.0);
    rows.push_back({name, overrides, json_text(entry.value("termination", nlohmann::json())),
                    json_text(entry.value("time_end", nlohmann::json())), format_number(100.0 * error, 4),
                    link});
  }
  const std::string title = study.value("title", std::string("Talus study")).empty()
                                ? std::string("Talus study")
                                : study.value("title", std::string("Talus study"));
  std::ostringstream html;
  html << page_begin(title + " \xe2\x80\x94 Talus study report") << "<h1>" << escape_html(title) << "</h1>\n";
  html << html_table({"", ""},
                     {{"study", json_text(study.value("study", nlohmann::json()))},
                      {"units", json_text(study.value("units", nlohmann::json()))},
                      {"runs done", json_text(study.value("runs_done", nlohmann::json())) + " of " +
                                        json_text(study.value("runs_total", nlohmann::json()))},
                      {"runs failed", json_text(study.value("runs_failed", nlohmann::json()))}},
                     "facts");
  // Links are cells of their own so that the table escapes nothing it should not.
  html << "<h2>Runs</h2>\n<table>\n<tr><th>run</th><th>overrides</th><th>termination</th><th>end time "
          "[ms]</th>"
          "<th>largest energy balance error [%]</th></tr>\n";
  for (const auto& row : rows) {
    html << "<tr><td>"
         << (row[5].empty() ? escape_html(row[0])
                            : "<a href=\"" + escape_html(row[5]) + "\">" + escape_html(row[0]) + "</a>")
         << "</td><td>" << escape_html(row[1]) << "</td><td>" << escape_html(row[2])
         << "</td><td class=\"number\">" << escape_html(row[3]) << "</td><td class=\"number\">"
         << escape_html(row[4]) << "</td></tr>\n";
  }
  html << "</table>\n";
  for (const std::string& problem : report.problems)
    html << "<p class=\"problem\">" << escape_html(problem) << "</p>\n";
  if (!runs.empty() && runs.front().declaration && !runs.front().declaration->plots.empty()) {
    std::vector<const RunResults*> all;
    for (const RunResults& run : runs) all.push_back(&run);
    std::vector<std::string> problems;
    html << "<h2>Responses of every run</h2>\n<div class=\"plots\">\n";
    for (const ResponseDeclaration& declaration : runs.front().declaration->plots)
      html << render_svg(response_plot(declaration, all, problems));
    html << "</div>\n";
    for (const std::string& problem : problems)
      html << "<p class=\"problem\">" << escape_html(problem) << "</p>\n";
  }
  html << page_end();
  write_text(index_file, html.str());
  return report;
}

}  // namespace talus::report
