// Peak resultant acceleration and the 3 ms clip, of any body segment (head, chest, tibia).
//
//   peak_resultant      max_t |a(t)|, with its time;
//   clip_cumulative     the highest level the resultant is at or above for a cumulative D
//                       (FMVSS 208, S6.2.2 chest "3 ms clip": "shall not exceed 60 g except for
//                       intervals whose cumulative duration is not more than 3 ms");
//   clip_continuous     the highest level the resultant stays at or above over one continuous
//                       interval of length D (the convention of ECE R94 / Euro NCAP "3 ms
//                       exceedance"), with that interval as t1, t2.
// D is the parameter clip_duration (3 ms by default). On the uniform grid a sample stands for one
// interval dt: the cumulative clip is the k-th largest sample, k = round(D / dt); the continuous one
// is the largest over windows of k intervals of the smallest sample in the window.
#include <talus/sdk/injury.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <vector>

namespace {

using namespace talus::sdk;

struct PeakAcceleration {
  static constexpr const char* name = "peak_acceleration";
  static constexpr const char* doc =
      "Peak resultant acceleration and the clip level exceeded for a cumulative and for a continuous "
      "clip_duration (the 3 ms clip), in g";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 1> parameters = {parameter(
      "clip_duration", "duration of the clip (3 ms in FMVSS 208 and ECE R94)", "time", 3.0, {1e-6})};
  static constexpr std::array<talus_channel_role, 1> roles = {channel_role(
      "segment.acc", "linear acceleration of the segment (x, y, z), e.g. the head CG or the chest",
      "acceleration", "g", 3, 1000, "ax,ay,az")};
  static constexpr uint32_t max_results = 3;

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory acceleration = evaluation.history(0);
    const int64_t n = evaluation.n_samples();
    std::vector<double> resultant(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) resultant[i] = acceleration.resultant(i);
    const auto peak = std::max_element(resultant.begin(), resultant.end()) - resultant.begin();
    evaluation.add("peak_resultant", resultant[peak], "g").at(evaluation.time(peak));

    const double duration = evaluation.prop(0), dt = evaluation.sample_interval();
    const auto k = std::max<int64_t>(1, std::llround(duration / dt));
    if (k >= n) throw std::invalid_argument("the record is shorter than clip_duration");
    std::vector<double> sorted = resultant;
    std::nth_element(sorted.begin(), sorted.begin() + (k - 1), sorted.end(), std::greater<double>());
    evaluation.add("clip_cumulative", sorted[k - 1], "g")
        .note("level the resultant is at or above for a cumulative clip_duration (FMVSS 208)");

    // Sliding minimum over windows of k + 1 samples (k intervals), with a monotone deque.
    std::deque<int64_t> window;
    double best = -HUGE_VAL;
    int64_t best_start = 0;
    for (int64_t i = 0; i < n; ++i) {
      while (!window.empty() && resultant[window.back()] >= resultant[i]) window.pop_back();
      window.push_back(i);
      if (window.front() <= i - k - 1) window.pop_front();
      if (i >= k && resultant[window.front()] > best) {
        best = resultant[window.front()];
        best_start = i - k;
      }
    }
    evaluation.add("clip_continuous", best, "g")
        .window(evaluation.time(best_start), evaluation.time(best_start + k))
        .note("level the resultant stays at or above over one continuous clip_duration (ECE R94)");
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.peak_acceleration", "1.0.0", PeakAcceleration)
