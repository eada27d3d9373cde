// Head Injury Criterion, HIC15 and HIC36, with both published risk families.
//
//   HIC = max over t1 < t2, t2 - t1 <= D, of (t2 - t1) [ (1 / (t2 - t1)) integral_t1^t2 a_R dt ]^2.5
// with a_R the resultant head centre-of-gravity acceleration in g and time in seconds, D = 15 ms
// (HIC15) or 36 ms (HIC36) (NHTSA, FMVSS 208; Versace 1971; docs/domain.md). HIC is not monotone in
// the window's length, so every pair of grid points not further apart than D is tried, with the
// integral from a cumulative trapezoidal sum: O(N D / dt).
//
// Risks (docs/domain.md), both families for both windows, each risk named by its family:
//   lognormal  P(AIS >= n) = Phi((ln HIC - mu) / sigma): AIS2+ (6.96352, 0.84664),
//              AIS3+ (7.45231, 0.73998), AIS4+ (7.65605, 0.60580);
//   logistic   Prasad and Mertz (1985), P = 1 / (1 + exp(a + 200 / HIC - b HIC)): AIS1+ (1.54,
//              0.00650), AIS2+ (2.49, 0.00483), AIS3+ (3.39, 0.00372), AIS4+ (4.90, 0.00351),
//              AIS5+ (7.82, 0.00429), AIS6 (12.24, 0.00565).
// HIC15 also names its Euro NCAP headform band (< 650, 650-1000, 1000-1350, 1350-1700, >= 1700).
#include <talus/sdk/injury.hpp>
#include <talus/sdk/risk.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace talus::sdk;

struct HicWindow {
  double value = 0, t1 = 0, t2 = 0;
};

/// The largest HIC over all grid windows not longer than `longest` (seconds).
HicWindow search_hic(const std::vector<double>& resultant, double start, double interval, double longest) {
  const auto n = static_cast<int64_t>(resultant.size());
  std::vector<double> cumulative(resultant.size(), 0.0);
  for (int64_t i = 1; i < n; ++i)
    cumulative[i] = cumulative[i - 1] + 0.5 * interval * (resultant[i] + resultant[i - 1]);
  const auto widest = static_cast<int64_t>(std::floor(longest / interval + 1e-9));
  HicWindow best;
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = i + 1; j < n && j - i <= widest; ++j) {
      const double duration = static_cast<double>(j - i) * interval;
      const double mean = (cumulative[j] - cumulative[i]) / duration;
      if (mean <= 0) continue;
      const double hic = duration * std::pow(mean, 2.5);
      if (hic > best.value)
        best = {hic, start + static_cast<double>(i) * interval, start + static_cast<double>(j) * interval};
    }
  return best;
}

struct LognormalCurve {
  const char* name;
  double mu, sigma;
};
struct LogisticCurve {
  const char* name;
  double a, b;
};
constexpr LognormalCurve lognormal_curves[] = {{"AIS2+ lognormal", 6.96352, 0.84664},
                                               {"AIS3+ lognormal", 7.45231, 0.73998},
                                               {"AIS4+ lognormal", 7.65605, 0.60580}};
constexpr LogisticCurve logistic_curves[] = {{"AIS1+ logistic (Prasad-Mertz 1985)", 1.54, 0.00650},
                                             {"AIS2+ logistic (Prasad-Mertz 1985)", 2.49, 0.00483},
                                             {"AIS3+ logistic (Prasad-Mertz 1985)", 3.39, 0.00372},
                                             {"AIS4+ logistic (Prasad-Mertz 1985)", 4.90, 0.00351},
                                             {"AIS5+ logistic (Prasad-Mertz 1985)", 7.82, 0.00429},
                                             {"AIS6 logistic (Prasad-Mertz 1985)", 12.24, 0.00565}};

std::string euro_ncap_band(double hic) {
  if (hic < 650) return "Euro NCAP headform band: below 650";
  if (hic < 1000) return "Euro NCAP headform band: 650-1000";
  if (hic < 1350) return "Euro NCAP headform band: 1000-1350";
  if (hic < 1700) return "Euro NCAP headform band: 1350-1700";
  return "Euro NCAP headform band: 1700 and above";
}

void add_hic(InjuryEvaluation& evaluation, const std::string& name, const HicWindow& window, bool with_band) {
  InjuryResult result = evaluation.add(name, window.value, "-");
  result.window(window.t1, window.t2);
  // Both families diverge at HIC = 0 (ln 0, 200 / 0): no acceleration is no risk.
  for (const auto& curve : lognormal_curves)
    result.risk(curve.name, window.value > 0 ? lognormal_risk(window.value, curve.mu, curve.sigma) : 0.0);
  for (const auto& curve : logistic_curves)
    result.risk(curve.name,
                window.value > 0
                    ? 1.0 / (1.0 + std::exp(curve.a + 200.0 / window.value - curve.b * window.value))
                    : 0.0);
  std::string note =
      "resultant acceleration in g, time in s; risks: lognormal Phi((ln HIC - mu)/sigma) and logistic "
      "(Prasad-Mertz 1985)";
  if (with_band) note += "; " + euro_ncap_band(window.value);
  result.note(note);
}

struct HeadInjuryCriterion {
  static constexpr const char* name = "hic";
  static constexpr const char* doc =
      "Head Injury Criterion HIC15 and HIC36 of the resultant head CG acceleration (g, s), with "
      "t1, t2, lognormal and Prasad-Mertz logistic AIS risks and the Euro NCAP band";
  static constexpr const char* time_unit = "s";
  static constexpr std::array<talus_parameter, 0> parameters{};
  static constexpr std::array<talus_channel_role, 1> roles = {
      channel_role("head.cg.acc", "linear acceleration of the head's centre of gravity (x, y, z)",
                   "acceleration", "g", 3, 1000, "ax,ay,az")};
  static constexpr uint32_t max_results = 2;

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory acceleration = evaluation.history(0);
    std::vector<double> resultant(static_cast<size_t>(evaluation.n_samples()));
    for (int64_t i = 0; i < evaluation.n_samples(); ++i) resultant[i] = acceleration.resultant(i);
    const double start = evaluation.time(0), interval = evaluation.sample_interval();
    add_hic(evaluation, "HIC15", search_hic(resultant, start, interval, 0.015), true);
    add_hic(evaluation, "HIC36", search_hic(resultant, start, interval, 0.036), false);
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.hic", "1.0.0", HeadInjuryCriterion)
