// Peak bending moment of a long bone (mid-femur, mid-tibia) or the knee against a published
// failure moment.
//
//   M_b(t) = sqrt of the sum of squares of the moment components other than the bone's axis
//   (axial_component), i.e. the resultant bending moment of a cross section whose normal is that axis.
// Failure moments in lateral bending, PMHS (Kerrigan et al. 2003, "Kinematic corridors and bending
// tolerance of the lower extremity"; docs/domain.md): knee 134 +- 7 N m, tibia 291 +- 69 N m, femur
// 382 +- 103 N m (mean +- sd). The kind reports the peak in N m (the role's unit: the core converts,
// e.g. kN*mm, which is exactly N*m), its ratio to the failure moment, and the fracture risk as the
// normal distribution of the failure moment, P = Phi((M - mean) / sd).
#include <talus/sdk/injury.hpp>
#include <talus/sdk/risk.hpp>

#include <cmath>
#include <cstdio>

namespace {

using namespace talus::sdk;

struct FailureMoment {
  const char* bone;
  double mean, sd;
};
constexpr FailureMoment kerrigan_2003[] = {
    {"femur", 382.0, 103.0}, {"tibia", 291.0, 69.0}, {"knee", 134.0, 7.0}};

struct BendingMoment {
  static constexpr const char* name = "bending_moment";
  static constexpr const char* doc =
      "Peak bending moment (N m) of a bone cross section against the Kerrigan et al. (2003) PMHS failure "
      "moments (femur 382, tibia 291, knee 134 N m) or a given one, with a normal-distribution fracture risk";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 4> parameters = {
      parameter("bone",
                "0 femur (382 +- 103 N m), 1 tibia (291 +- 69), 2 knee (134 +- 7): Kerrigan et al. 2003", "-",
                1, {0, 2}, TALUS_PARAMETER_INTEGER),
      parameter("failure_moment", "failure moment replacing the bone's mean (0: the bone's)", "moment", 0.0,
                {0.0}),
      parameter("failure_sd",
                "standard deviation of the failure moment (0: the bone's; with failure_moment "
                "given and this 0, no risk)",
                "moment", 0.0, {0.0}),
      parameter("axial_component", "the moment component about the bone's axis, left out: 0 x, 1 y, 2 z", "-",
                2, {0, 2}, TALUS_PARAMETER_INTEGER)};
  static constexpr std::array<talus_channel_role, 1> roles = {
      channel_role("bone.mid.moment", "section moment at mid-femur, mid-tibia or the knee (x, y, z)",
                   "moment", "N*m", 3, 600, "mx,my,mz")};
  static constexpr uint32_t max_results = 2;

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory moment = evaluation.history(0);
    const FailureMoment& bone = kerrigan_2003[static_cast<int>(evaluation.prop(0))];
    const bool given = evaluation.prop(1) > 0;
    const double mean = given ? evaluation.prop(1) : bone.mean;
    const double sd = evaluation.prop(2) > 0 ? evaluation.prop(2) : given ? 0.0 : bone.sd;
    const int axial = static_cast<int>(evaluation.prop(3));
    int64_t peak = 0;
    double best = -1.0;
    for (int64_t i = 0; i < evaluation.n_samples(); ++i) {
      double sum = 0.0;
      for (int c = 0; c < 3; ++c)
        if (c != axial) sum += moment(c, i) * moment(c, i);
      if (std::sqrt(sum) > best) best = std::sqrt(sum), peak = i;
    }
    char note[TALUS_INJURY_NOTE_CAPACITY];
    if (given)
      std::snprintf(note, sizeof(note), "against the given failure moment %.6g N m", mean);
    else
      std::snprintf(note, sizeof(note),
                    "against the %s failure moment %.6g +- %.6g N m (Kerrigan et al. 2003)", bone.bone,
                    bone.mean, bone.sd);
    InjuryResult peak_result = evaluation.add("peak_bending_moment", best, "N*m");
    peak_result.at(evaluation.time(peak)).note(note);
    if (sd > 0) peak_result.risk("fracture (normal failure moment)", standard_normal_cdf((best - mean) / sd));
    evaluation.add("bending_moment_ratio", best / mean, "-").at(evaluation.time(peak)).note(note);
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.bending_moment", "1.0.0", BendingMoment)
