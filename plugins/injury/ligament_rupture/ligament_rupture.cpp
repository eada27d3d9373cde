// Ligament elongation, strain and rupture, with the joint angle at rupture.
//
//   strain(t) = elongation(t) / initial_length          (engineering strain of the ligament)
//   rupture:  the first time strain reaches failure_strain, linearly interpolated between the
//             two samples that bracket it; the angle channel (e.g. the knee valgus angle) is
//             interpolated at that time.
// Failure strains (docs/domain.md): MCL quasi-static failure strain about 17 % (Quapp and Weiss 1998,
// J Biomech Eng 120:757), the default; pedestrian models use 15-35 %. In isolated tests the MCL
// ruptures near 12.7 deg of valgus, which the angle at rupture can be compared with.
#include <talus/sdk/injury.hpp>

#include <cmath>

namespace {

using namespace talus::sdk;

struct LigamentRupture {
  static constexpr const char* name = "ligament_rupture";
  static constexpr const char* doc =
      "Peak elongation and strain of a ligament, whether and when it reaches its failure strain (default 17 "
      "%, "
      "MCL, Quapp and Weiss 1998), and the joint angle at rupture";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 2> parameters = {
      required_parameter("initial_length", "the ligament's initial length l0", "length", {1e-9}),
      parameter("failure_strain", "engineering strain at rupture (MCL about 0.17; models 0.15-0.35)", "-",
                0.17, {1e-9})};
  static constexpr std::array<talus_channel_role, 2> roles = {
      channel_role("ligament.elongation", "elongation l - l0 of the ligament (e.g. an MCL node pair)",
                   "length", "mm", 1, 0, "elongation"),
      channel_role("joint.angle", "the joint angle to report at rupture (e.g. the knee valgus angle)",
                   "angle", "deg", 1, 0, "angle", TALUS_ROLE_OPTIONAL)};
  static constexpr uint32_t max_results = 5;

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory elongation = evaluation.history(0), angle = evaluation.history(1);
    const double length = evaluation.prop(0), failure = evaluation.prop(1);
    const int64_t n = evaluation.n_samples();
    int64_t peak = 0;
    for (int64_t i = 1; i < n; ++i)
      if (elongation(0, i) > elongation(0, peak)) peak = i;
    evaluation.add("peak_elongation", elongation(0, peak), "mm").at(evaluation.time(peak));
    evaluation.add("peak_strain", elongation(0, peak) / length, "-").at(evaluation.time(peak));
    // The first sample at or above the failure strain, and the crossing between it and the one before.
    int64_t after = -1;
    for (int64_t i = 0; i < n && after < 0; ++i)
      if (elongation(0, i) / length >= failure) after = i;
    evaluation.add("ruptured", after >= 0 ? 1.0 : 0.0, "-")
        .note(after >= 0 ? "the strain reached failure_strain" : "the strain stayed below failure_strain");
    if (after < 0) return;
    double fraction = 0.0;  // of the interval from sample after - 1 to after
    if (after > 0) {
      const double before_strain = elongation(0, after - 1) / length,
                   after_strain = elongation(0, after) / length;
      fraction = (failure - before_strain) / (after_strain - before_strain);
    }
    const double time =
        after > 0 ? evaluation.time(after - 1) + fraction * evaluation.sample_interval() : evaluation.time(0);
    evaluation.add("rupture_time", time, "ms").at(time);
    if (angle.bound()) {
      const double value =
          after > 0 ? angle(0, after - 1) + fraction * (angle(0, after) - angle(0, after - 1)) : angle(0, 0);
      evaluation.add("angle_at_rupture", value, "deg")
          .at(time)
          .note("MCL ruptures near 12.7 deg of valgus in isolated tests");
    }
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.ligament_rupture", "1.0.0", LigamentRupture)
