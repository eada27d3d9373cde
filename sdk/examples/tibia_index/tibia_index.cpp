// Tibia Index, an injury criterion written as a third party writes one: only the SDK headers,
// built out of tree against an installed Talus (see README.md).
//
//   TI(t) = |M_R(t)| / M_C + |F_Z(t)| / F_C
//
// M_R is the resultant bending moment of a tibia cross section (the moment components other
// than the one about the bone's axis), F_Z the axial force; M_C and F_C are the critical values,
// for the Hybrid III 50th percentile male 225 N m and 35.9 kN (Mertz, H.J., "Anthropomorphic test
// devices", in Accidental Injury: Biomechanics and Prevention, Springer 1993; the values of
// FMVSS 208 and ECE R94, whose limit is TI = 1.3). The criterion reports the peak of TI over the
// record, with its time, and the moment and force terms at that time.
#include <talus/sdk/injury.hpp>

#include <cmath>
#include <cstdio>

namespace {

using namespace talus::sdk;

struct TibiaIndex {
  static constexpr const char* name = "tibia_index";
  static constexpr const char* doc =
      "Tibia Index TI = |M_R|/M_C + |F_Z|/F_C of a tibia cross section (Mertz 1993: M_C 225 N m, F_C "
      "35.9 kN; limit 1.3), its peak and time";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 4> parameters = {
      parameter("critical_moment", "critical bending moment M_C (Hybrid III 50th: 225 N m)", "moment", 225.0,
                {1e-9}),
      parameter("critical_force", "critical axial force F_C (Hybrid III 50th: 35.9 kN)", "force", 35.9,
                {1e-9}),
      parameter("axial_component", "the moment component about the tibia's axis, left out: 0 x, 1 y, 2 z",
                "-", 2, {0, 2}, TALUS_PARAMETER_INTEGER),
      parameter("limit", "the TI limit the ratio is reported against (FMVSS 208, ECE R94: 1.3)", "-", 1.3,
                {1e-9})};
  // The core converts the channels into these units whatever the history files are in
  // (kN*mm is N*m, N is 1e-3 kN) and filters them at CFC 600, as SAE J211 asks for tibia loads.
  static constexpr std::array<talus_channel_role, 2> roles = {
      channel_role("tibia.moment", "section moment of the tibia (x, y, z)", "moment", "N*m", 3, 600,
                   "mx,my,mz"),
      channel_role("tibia.axial_force", "axial force of the same section", "force", "kN", 1, 600, "fz")};
  static constexpr uint32_t max_results = 2;

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory moment = evaluation.history(0), force = evaluation.history(1);
    const double critical_moment = evaluation.prop(0), critical_force = evaluation.prop(1);
    const int axial = static_cast<int>(evaluation.prop(2));
    int64_t peak = 0;
    double best = -1.0, best_moment = 0.0, best_force = 0.0;
    for (int64_t i = 0; i < evaluation.n_samples(); ++i) {
      double sum = 0.0;
      for (int c = 0; c < 3; ++c)
        if (c != axial) sum += moment(c, i) * moment(c, i);
      const double moment_term = std::sqrt(sum) / critical_moment;
      const double force_term = std::abs(force(0, i)) / critical_force;
      if (moment_term + force_term > best) {
        best = moment_term + force_term;
        best_moment = moment_term;
        best_force = force_term;
        peak = i;
      }
    }
    char note[TALUS_INJURY_NOTE_CAPACITY];
    std::snprintf(note, sizeof(note), "|M_R|/M_C = %.6g, |F_Z|/F_C = %.6g (M_C %.6g N m, F_C %.6g kN)",
                  best_moment, best_force, critical_moment, critical_force);
    evaluation.add("TI", best, "-").at(evaluation.time(peak)).note(note);
    evaluation.add("TI_ratio", best / evaluation.prop(3), "-").at(evaluation.time(peak));
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.example.injury.tibia_index", "1.0.0", TibiaIndex)
