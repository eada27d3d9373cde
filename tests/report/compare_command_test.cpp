// talus compare on two runs of the bundled bar impact with different Young's moduli: the table's
// peak stress of each run is the peak read from its CSV, and both stand against the analytic
// plateau rho c v of a bar striking a fixed end (c = sqrt(E / rho)).
#include "command_outcome.hpp"

#include <talus/channel_table.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using talus::testing::run_shell_command;

const std::filesystem::path folder = std::filesystem::temp_directory_path() / "talus_compare_command_test";

std::filesystem::path run_bar(const std::string& name, double young_modulus) {
  const auto out = folder / name;
  const auto outcome =
      run_shell_command(std::string(TALUS_EXECUTABLE) + " run " + TALUS_DEFAULT_CASE + " --out " +
                        out.string() + " --set materials/1/E=" + std::to_string(young_modulus));
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  return out;
}

/// The largest |szz| of solid_41.csv, read here, independently of the comparison.
double peak_from_csv(const std::filesystem::path& run) {
  const talus::ChannelTable table = talus::read_channel_table(run / "histories" / "solid_41.csv");
  double peak = 0;
  for (double value : table.columns.at(table.column_index("szz")))
    if (std::abs(value) > std::abs(peak)) peak = value;
  return peak;
}

TEST(CompareCommand, TwoModuliGiveTheirOwnPeaksNearRhoCV) {
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const auto soft = run_bar("soft", 0.2), stiff = run_bar("stiff", 0.8);
  const auto page = folder / "compare.html";
  const auto outcome =
      run_shell_command(std::string(TALUS_EXECUTABLE) + " compare " + soft.string() + " " + stiff.string() +
                        " --x solid_41.csv:t --y solid_41.csv:szz --out " + page.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("Peak of each response"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("soft"), std::string::npos);
  EXPECT_NE(outcome.output.find("Final energies"), std::string::npos);
  ASSERT_TRUE(std::filesystem::exists(page));
  std::ifstream html_stream(page);
  const std::string html((std::istreambuf_iterator<char>(html_stream)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("data-name=\"stiff\""), std::string::npos);  // both runs overlaid

  std::ifstream json_stream(folder / "compare.json");
  const nlohmann::json json = nlohmann::json::parse(json_stream);
  ASSERT_EQ(json["runs"].size(), 2u);
  const double soft_peak = json["runs"][0]["peaks"][0]["peak_y"].get<double>();
  const double stiff_peak = json["runs"][1]["peaks"][0]["peak_y"].get<double>();
  EXPECT_EQ(json["runs"][0]["peaks"][0]["y_unit"], "GPa");
  // The table's peaks are the CSVs' own (no filter, no scale): equal to round-off.
  EXPECT_NEAR(soft_peak, peak_from_csv(soft), 1e-15);
  EXPECT_NEAR(stiff_peak, peak_from_csv(stiff), 1e-15);
  EXPECT_NE(soft_peak, stiff_peak);

  // Analytic plateau: rho c v = sqrt(rho E) v with rho = 1e-6 kg/mm^3, v = 5 mm/ms (compressive).
  const double v = 5.0, rho = 1e-6;
  const double soft_plateau = std::sqrt(rho * 0.2) * v, stiff_plateau = std::sqrt(rho * 0.8) * v;
  // 3 %: the central difference scheme with lumped mass overshoots at the wave front (the soft
  // run's peak is 1.2 % above its plateau, which itself sits within 0.3 % of rho c v); 3 % keeps
  // the two runs' peaks, a factor 2 apart, far from each other's band.
  EXPECT_NEAR(soft_peak, -soft_plateau, 0.03 * soft_plateau);
  EXPECT_NEAR(stiff_peak, -stiff_plateau, 0.03 * stiff_plateau);
  // Both runs have the same mesh and Courant number, so their solutions are one another's scaled
  // copies (stress by sqrt(E), time by 1/sqrt(E)) up to where the fixed output times fall: the
  // peak ratio is sqrt(0.8 / 0.2) = 2 within the same 3 %.
  EXPECT_NEAR(stiff_peak / soft_peak, 2.0, 0.03 * 2.0);
  // Energies: the initial kinetic energy 1/2 m v^2 of the bar's moving mass (0.0025 kg less the
  // fixed end's node layer, 1/80 of it: half of one of 40 element layers) at 5 m/s is
  // 0.030859 J; the total at the end keeps it to within the energy balance error (under 1 % here,
  // 3 % allowed).
  const double initial_kinetic = 0.5 * 0.0025 * (1.0 - 1.0 / 80.0) * 25.0;
  for (const auto& run : json["runs"]) {
    EXPECT_NEAR(run["energy_end_J"]["total"].get<double>(), initial_kinetic, 0.03 * initial_kinetic);
    EXPECT_LT(run["largest_energy_balance_error"].get<double>(), 0.03);
  }
}

TEST(ReportCommand, StudyFolderGetsAPagePerRunAndAnIndex) {
  // A study of the bar impact with a report: section; each run's folder receives it as report.yaml
  // with the reference file made absolute, and talus report writes the run pages and the index.
  // Its own folder: ctest runs the cases of this file in parallel, and the case above clears its own.
  const auto study_folder = std::filesystem::temp_directory_path() / "talus_report_command_test";
  std::filesystem::remove_all(study_folder);
  std::filesystem::create_directories(study_folder);
  std::ofstream(study_folder / "reference.csv") << "t,szz\n0,0\n0.1,-2.236\n0.2,-2.236\n";
  std::ofstream(study_folder / "bars.yaml") << "title: Two bars\ndeck: " << TALUS_DEFAULT_CASE
                                            << "\ncontrols: {end_time: 0.2}\n"
                                               "runs:\n  grid:\n    materials/1/E: [0.2, 0.8]\n"
                                               "report:\n  title: Bar stress\n  plots:\n"
                                               "    - title: Stress at element 41\n"
                                               "      x: solid_41.csv:t\n"
                                               "      y: {channel: solid_41.csv:szz, unit: MPa}\n"
                                               "      reference: reference.csv\n";
  const auto results = study_folder / "results";
  const auto run = run_shell_command(std::string(TALUS_EXECUTABLE) + " run " +
                                     (study_folder / "bars.yaml").string() + " --out " + results.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::vector<std::filesystem::path> run_folders;
  for (const auto& entry : std::filesystem::directory_iterator(results))
    if (entry.is_directory()) run_folders.push_back(entry.path());
  ASSERT_EQ(run_folders.size(), 2u);
  for (const auto& run_folder : run_folders) {
    std::ifstream copied(run_folder / "report.yaml");
    const std::string text((std::istreambuf_iterator<char>(copied)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find((study_folder / "reference.csv").string()), std::string::npos) << text;
  }
  const auto report = run_shell_command(std::string(TALUS_EXECUTABLE) + " report " + results.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  std::ifstream index_stream(results / "report.html");
  const std::string index((std::istreambuf_iterator<char>(index_stream)), std::istreambuf_iterator<char>());
  EXPECT_NE(index.find("Two bars"), std::string::npos);
  for (const auto& run_folder : run_folders) {
    const std::string name = run_folder.filename().string();
    EXPECT_NE(index.find("href=\"" + name + "/report.html\""), std::string::npos) << name;
    ASSERT_TRUE(std::filesystem::exists(run_folder / "report.html"));
    EXPECT_NE(index.find("data-name=\"" + name + "\""), std::string::npos);  // overlaid on the index
  }
  EXPECT_NE(index.find("data-name=\"reference\""), std::string::npos);

  // A run page that cannot be read (here a damaged report.yaml of a run that ended normally) is
  // said on stderr and on the index, the other run keeps its page, and the status is 2.
  const std::string damaged = run_folders.front().filename().string();
  std::ofstream(run_folders.front() / "report.yaml") << "report:\n  plts: []\n";
  const auto again = run_shell_command(std::string(TALUS_EXECUTABLE) + " report " + results.string());
  EXPECT_EQ(again.exit_code, 2) << again.output;
  const std::string said = "run " + damaged + ": no page: ";
  EXPECT_NE(again.output.find("talus: warning: " + said), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("unknown key 'report/plts'"), std::string::npos) << again.output;
  std::ifstream damaged_stream(results / "report.html");
  const std::string damaged_index((std::istreambuf_iterator<char>(damaged_stream)),
                                  std::istreambuf_iterator<char>());
  EXPECT_NE(damaged_index.find("<p class=\"problem\">" + said), std::string::npos) << damaged_index;
  EXPECT_EQ(damaged_index.find("href=\"" + damaged + "/report.html\""), std::string::npos);
  const std::string kept = run_folders.back().filename().string();
  EXPECT_NE(damaged_index.find("href=\"" + kept + "/report.html\""), std::string::npos);
}

}  // namespace
