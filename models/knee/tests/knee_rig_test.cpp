// Fast check of the knee four-point bending rig: a short run of the generated deck
// (14 ms, before any ligament ruptures) shows that the rig turns the knee at the prescribed rate,
// that the load cell reads a valgus moment of the right sign, that energy balances, and that
// two runs are identical bit for bit.
#include "knee_case.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using talus::knee_testing::at_time;
using talus::knee_testing::file_text;
using talus::knee_testing::generate;
using talus::knee_testing::run_talus;
using talus::testing::read_csv;
using talus::testing::TemporaryFolder;

constexpr const char* short_case = "--param end_time=14";

TEST(KneeRig, TurnsTheKneeAtThePrescribedRateWithAValgusMomentAndBalancedEnergy) {
  TemporaryFolder folder("knee_rig");
  const auto generated = generate(folder.path(), short_case);
  ASSERT_EQ(generated.exit_code, 0) << generated.output;
  const auto run = run_talus(folder / "knee.k", folder / "run");
  ASSERT_EQ(run.exit_code, 0) << run.output;  // a negative volume or instability stops the run with an error
  EXPECT_NE(run.output.find("normal termination"), std::string::npos) << run.output;

  // The beams turn at 0.5 deg/ms each in opposite senses once the 10 ms cosine ramp is over, so
  // the bone axes close at 1 deg/ms. The bone-axes angle (angle_2: mid-femur, plateau centre T on
  // the tibia, mid-tibia) reads a little less, because its first segment joins a femur point to a
  // tibia point: the femur slides along the global x axis by s = 800 (1 - cos phi) mm to stay on
  // the plateau as each beam turns by phi, and the part of that slide across the tibia axis,
  // s sin phi, turns the segment back by s sin phi / 239 mm (mid-femur is 239 mm from T, see
  // below): 0.013 deg at 11 ms, 0.046 deg at 14 ms, 1.1 % of the rate; the knee turning about the
  // lateral condyle rather than T adds a little more (measured 0.981 deg/ms). The load cell's bending
  // compliance (EI/L = 1.5e6 N*m/rad against ~100 N*m) adds 1e-4 rad. Tolerance 6 %.
  const auto bone_axes = read_csv(folder / "run/histories/angle_2.csv");
  const double rate = (at_time(bone_axes, "angle", 14.0) - at_time(bone_axes, "angle", 11.0)) / 3.0;
  EXPECT_NEAR(rate, 1.0, 0.06) << "bone-axes angle rate in deg/ms";

  // The valgus angle of docs/domain.md (mid-femur, F point 26 mm above the joint line, mid-tibia)
  // grows more slowly: the line F -> mid-tibia turns by about d / (d + 26) of the tibia's
  // rotation relative to the femur, d the distance of mid-tibia below the joint line. Mid-tibia
  // is half the M50 shank below F: de Leva (1996) shank 434.0 mm for 1741 mm, scaled to the
  // 1749 mm M50 (docs/domain.md), so d + 26 = 218.0 mm and the rate 0.881 deg/ms (measured 0.870);
  // 0.08 deg/ms (9 %) covers the slide and pivot effects above.
  const double f_to_mid_tibia = 0.5 * 434.0 * 1749.0 / 1741.0;
  const auto valgus = read_csv(folder / "run/histories/angle_1.csv");
  const double valgus_rate = (at_time(valgus, "angle", 14.0) - at_time(valgus, "angle", 11.0)) / 3.0;
  EXPECT_NEAR(valgus_rate, (f_to_mid_tibia - 26.0) / f_to_mid_tibia, 0.08) << "valgus angle rate in deg/ms";

  // The load cell: the valgus moment is -mz (the beam side turns the tibia about -z and the
  // ligaments resist). By 13-14 ms (about 8 deg) the MCL is past its toe region: the moment is
  // positive and well above the rig's ringing, yet below the PMHS failure moment (134 N*m).
  const auto section = read_csv(folder / "run/histories/section_1.csv");
  double mean = 0.0;
  int samples = 0;
  for (size_t i = 0; i < section.rows(); ++i)
    if (section["t"][i] >= 13.0 && section["t"][i] <= 14.0) mean += -section["mz"][i], ++samples;
  ASSERT_GT(samples, 0);
  mean /= samples;
  EXPECT_GT(mean, 10.0) << "mean valgus moment 13-14 ms, N*m";
  EXPECT_LT(mean, 134.0) << "mean valgus moment 13-14 ms, N*m";

  // Energy balance under 5 % throughout.
  const auto energy = read_csv(folder / "run/histories/energy.csv");
  for (size_t i = 0; i < energy.rows(); ++i)
    ASSERT_LT(std::fabs(energy["balance_error"][i]), 0.05) << "t = " << energy["t"][i];
}

TEST(KneeRig, TwoRunsAreIdenticalBitForBit) {
  TemporaryFolder folder("knee_repeat");
  ASSERT_EQ(generate(folder.path(), short_case).exit_code, 0);
  for (const char* name : {"first", "second"}) {
    const auto run = run_talus(folder / "knee.k", folder / name);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder / "first/histories")) {
    const auto other = folder / "second/histories" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(other)) << other;
    EXPECT_EQ(file_text(entry.path()), file_text(other)) << entry.path().filename();
    ++compared;
  }
  EXPECT_GT(compared, 10);
}

TEST(KneeRig, TheGeneratorRefusesAnUnknownParameter) {
  TemporaryFolder folder("knee_bad");
  const auto outcome = generate(folder.path(), "--param plateau_widht=70");
  EXPECT_NE(outcome.exit_code, 0);
  EXPECT_NE(outcome.output.find("unknown parameter 'plateau_widht'"), std::string::npos) << outcome.output;
}

}  // namespace
