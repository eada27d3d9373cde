// talus_knee_summary on small synthetic run folders (no solver run): what it computes from a
// well-formed histories/ folder, and that a missing file, an empty or truncated history table, a
// non-numeric field or a bad option value is a clear error naming the file (and line), with a
// non-zero exit and no exception escaping (the report's robustness).
#include "knee_case.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

namespace {

using talus::testing::run_shell_command;
using talus::testing::TemporaryFolder;

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

/// A history table of 101 rows, t = 0 ... 5 ms every 0.05 ms (the runs' 20 kHz), with the
/// columns `value(t)` gives after t.
template <typename Row>
std::string history(const std::string& units, const std::string& header, Row row) {
  std::string text = "# units: " + units + "\n" + header + "\n";
  for (int i = 0; i <= 100; ++i) text += std::to_string(0.05 * i) + "," + row(0.05 * i) + "\n";
  return text;
}

/// A well-formed run folder: valgus angle 2t, bone-axes angle 3t (deg), one MCL fibre (part 21)
/// deleted at t = 1.5 ms, a constant valgus moment of 50 N*m (mz = -50 kN*mm), energy balance
/// error 1 %.
std::filesystem::path synthetic_run(const TemporaryFolder& folder) {
  const auto run = folder / "run";
  write_file(run / "histories/angle_1.csv",
             history("t=ms, angle=deg", "t,angle", [](double t) { return std::to_string(2.0 * t); }));
  write_file(run / "histories/angle_2.csv",
             history("t=ms, angle=deg", "t,angle", [](double t) { return std::to_string(3.0 * t); }));
  write_file(run / "histories/erosion.csv",
             "# units: t=ms, element=-, part=-, eroded_energy=kJ, reason=text\n"
             "t,element,part,eroded_energy,reason\n1.5,100001,21,0.0,\"strain 0.17, of the slack length\"\n");
  write_file(run / "histories/section_1.csv",
             history("t=ms, mx=kN*mm, mz=kN*mm", "t,mx,mz", [](double) { return std::string("0,-50"); }));
  write_file(run / "histories/energy.csv",
             history("t=ms, balance_error=-", "t,balance_error", [](double) { return std::string("0.01"); }));
  return run;
}

talus::testing::CommandOutcome summarise(const std::filesystem::path& run, const std::string& options = "") {
  return run_shell_command(std::string(KNEE_SUMMARY_EXECUTABLE) + " '" + run.string() + "' " + options);
}

TEST(KneeSummary, ReadsAWellFormedRun) {
  TemporaryFolder folder("knee_summary_good");
  const auto run = synthetic_run(folder);
  const auto outcome = summarise(run);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream stream(run / "knee_summary.json");
  const nlohmann::json summary = nlohmann::json::parse(stream);
  EXPECT_EQ(summary["first_ligament_to_rupture"], "MCL");
  EXPECT_EQ(summary["ligaments"]["MCL"]["fibres_ruptured"], 1);
  EXPECT_EQ(summary["ligaments"]["LCL"]["fibres_ruptured"], 0);
  // The angles are linear in t, so interpolation at 1.5 ms is exact: 2 x 1.5 and 3 x 1.5 deg
  // (to the 6 decimals the synthetic file was written with).
  EXPECT_NEAR(summary["ligaments"]["MCL"]["first_fibre_angle_deg"]["valgus"].get<double>(), 3.0, 1e-6);
  EXPECT_NEAR(summary["ligaments"]["MCL"]["first_fibre_angle_deg"]["bone_axes"].get<double>(), 4.5, 1e-6);
  // A constant passes the CFC 180 filter (a Butterworth low pass, unit gain at 0 Hz) unchanged:
  // 50 N*m; 1e-6 relative covers the round-off of the recursive filter passes.
  EXPECT_NEAR(summary["moment"]["peak"].get<double>(), 50.0, 5e-5);
  EXPECT_NEAR(summary["moment"]["at_MCL_rupture"].get<double>(), 50.0, 5e-5);
  EXPECT_NEAR(summary["largest_energy_balance_error"].get<double>(), 0.01, 1e-12);
}

/// Runs the summary on a synthetic run that `spoil` has damaged; expects a non-zero exit and
/// every one of `expected` in the message.
template <typename Spoil>
void expect_error(const std::string& name, Spoil spoil, const std::vector<std::string>& expected,
                  const std::string& options = "") {
  TemporaryFolder folder("knee_summary_" + name);
  const auto run = synthetic_run(folder);
  spoil(run / "histories");
  const auto outcome = summarise(run, options);
  EXPECT_NE(outcome.exit_code, 0) << outcome.output;
  EXPECT_EQ(outcome.output.find("terminate called"), std::string::npos) << outcome.output;  // no escape
  for (const std::string& text : expected)
    EXPECT_NE(outcome.output.find(text), std::string::npos) << outcome.output;
}

TEST(KneeSummary, AMissingFileIsNamed) {
  expect_error("missing", [](const std::filesystem::path& h) { std::filesystem::remove(h / "energy.csv"); },
               {"talus_knee_summary: cannot read", "energy.csv"});
}

TEST(KneeSummary, AnEmptyHistoryTableIsNamed) {
  expect_error("empty", [](const std::filesystem::path& h) { write_file(h / "section_1.csv", ""); },
               {"section_1.csv: empty (no header row)"});
  expect_error(
      "header_only",
      [](const std::filesystem::path& h) { write_file(h / "section_1.csv", "# units: t=ms\nt,mx,mz\n"); },
      {"section_1.csv: 0 data rows, at least 2 needed"});
}

TEST(KneeSummary, ATruncatedRowIsNamedWithItsLine) {
  // Line 1 units, 2 header, 3 ... data: the file cut in the middle of its fifth data row (line 7).
  expect_error("truncated",
               [](const std::filesystem::path& h) {
                 write_file(h / "section_1.csv",
                            "# units: t=ms, mx=kN*mm, mz=kN*mm\nt,mx,mz\n0,0,-50\n0.05,0,-50\n"
                            "0.1,0,-50\n0.15,0,-50\n0.2,0");
               },
               {"section_1.csv:7: 2 fields where the header has 3"});
}

TEST(KneeSummary, ANonNumericFieldIsNamedWithItsLineAndColumn) {
  expect_error("text",
               [](const std::filesystem::path& h) {
                 write_file(h / "angle_1.csv",
                            "# units: t=ms, angle=deg\nt,angle\n0,0\n0.05,0.1\n0.1,abc\n0.15,0.3\n");
               },
               {"angle_1.csv:5: column 'angle': 'abc' is not a number"});
}

TEST(KneeSummary, ABadOptionValueIsRefused) {
  expect_error(
      "option", [](const std::filesystem::path&) {}, {"--cfc: 'fast' is not a number"}, "--cfc fast");
  expect_error(
      "part", [](const std::filesystem::path&) {}, {"--ligament MCL: 'x21' is not a number"},
      "--ligament MCL=x21");
}

}  // namespace
