// Regression of the knee four-point valgus bending case (label validation, not fast):
// generates the default case, runs its study (law A and law B), summarises each run with
// talus_knee_summary and checks against the committed reference
// (models/knee/reference/knee_reference.json, written from a reviewed run of this model):
// - the MCL ruptures first;
// - every ligament's first and last fibre rupture angles (valgus and bone axes) within 0.3 deg:
//   the rig is displacement driven and rupture is by strain, so the angles are set by geometry;
//   0.3 deg is 0.3 ms of loading, six history samples, and covers round-off across compilers;
// - the peak CFC 180 moment and the moment at MCL rupture within 5 %: the moment carries the
//   rig's ringing (a 700 Hz mode of the tibia on the load cell, cut to a few % by CFC 180);
// - the largest energy balance error under 5 %.
// A PMHS moment-angle corridor does not exist here; the README compares with the PMHS ranges.
#include "knee_case.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace {

using talus::knee_testing::generate;
using talus::knee_testing::run_talus;
using talus::testing::run_shell_command;
using talus::testing::TemporaryFolder;

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error("cannot read " + path.string());
  return nlohmann::json::parse(stream);
}

TEST(KneeValidation, RuptureAnglesAndMomentsMatchTheReference) {
  TemporaryFolder folder("knee_validation");
  ASSERT_EQ(generate(folder.path(), "").exit_code, 0);
  const auto study = run_talus(folder / "knee_study.yaml", folder / "results");
  ASSERT_EQ(study.exit_code, 0) << study.output;
  const nlohmann::json reference = read_json(KNEE_REFERENCE_FILE);
  for (const auto& [run, expected] : reference["runs"].items()) {
    SCOPED_TRACE(run);
    const auto run_folder = folder / "results" / run;
    const auto summary =
        run_shell_command(std::string(KNEE_SUMMARY_EXECUTABLE) + " '" + run_folder.string() + "'");
    ASSERT_EQ(summary.exit_code, 0) << summary.output;
    const nlohmann::json actual = read_json(run_folder / "knee_summary.json");
    EXPECT_EQ(actual["first_ligament_to_rupture"], "MCL");
    for (const auto& [ligament, values] : expected["ligaments"].items()) {
      const auto& got = actual["ligaments"][ligament];
      EXPECT_EQ(got["fibres_ruptured"], values["fibres_ruptured"]) << ligament;
      if (values["fibres_ruptured"] == 0) continue;
      for (const char* which : {"first_fibre_angle_deg", "last_fibre_angle_deg"})
        for (const char* angle : {"valgus", "bone_axes"})
          EXPECT_NEAR(got[which][angle].get<double>(), values[which][angle].get<double>(), 0.3)
              << ligament << " " << which << " " << angle;
    }
    for (const char* moment : {"peak", "at_MCL_rupture", "max_2ms_before_MCL_rupture"}) {
      const double value = expected["moment"][moment];
      EXPECT_NEAR(actual["moment"][moment].get<double>(), value, 0.05 * value) << moment;
    }
    EXPECT_LT(actual["largest_energy_balance_error"].get<double>(), 0.05);
  }
}

}  // namespace
