// ISO/TS 18571:2014 scores, with the parameters of the standard (docs/domain.md):
//   Z:  inner and outer corridor half-widths a0 max|T| and b0 max|T|, a0 = 0.05, b0 = 0.5; per point
//       1 inside the inner, 0 outside the outer, ((d_o - |C - T|) / (d_o - d_i))^kz between, kz = 2;
//       Z is the mean over the points (on the curves as given, not shifted).
//   EP: the candidate is shifted by n samples, |n| <= eps_p N (eps_p = 0.2), and the Pearson
//       correlation of the overlapping parts is maximised; EP = ((eps_p N - |n|) / (eps_p N))^kp,
//       kp = 1 (0 at or beyond the limit).
//   EM: on the overlapping parts after that shift, dynamic time warping with a Sakoe-Chiba band of
//       10 % of N and local cost |C_i - T_j| gives warped Cw, Tw; eps = |Cw - Tw|_1 / |Tw|_1;
//       EM = ((eps_m - eps) / eps_m)^km, eps_m = 0.5, km = 1, 0 beyond.
//   ES: derivatives by central differences (one-sided at the ends), smoothed by a centred 9-point
//       moving average (shorter at the ends), of the same shifted overlapping parts;
//       eps = |C' - T'|_1 / |T'|_1; ES = (eps_s - eps) / eps_s, eps_s = 2, 0 beyond.
//   R = 0.4 Z + 0.2 EP + 0.2 EM + 0.2 ES; > 0.94 excellent, > 0.80 good, > 0.58 fair, else poor.
// Choices the standard leaves to the implementation, made here: the shift maximises the Pearson
// correlation (ties: the smallest |n|, then the negative one); EM and ES use the shifted,
// truncated pair; the moving average shortens at the ends rather than padding.
#include <talus/objective_rating.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace talus {
namespace {

constexpr double inner_factor = 0.05, outer_factor = 0.5, corridor_exponent = 2.0;
constexpr double phase_limit = 0.2, magnitude_limit = 0.5, slope_limit = 2.0;
constexpr double band_fraction = 0.1;

double l1(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += std::abs(v);
  return sum;
}

double corridor_score(const std::vector<double>& reference, const std::vector<double>& candidate) {
  double largest = 0;
  for (double v : reference) largest = std::max(largest, std::abs(v));
  const double inner = inner_factor * largest, outer = outer_factor * largest;
  double sum = 0;
  for (size_t i = 0; i < reference.size(); ++i) {
    const double difference = std::abs(candidate[i] - reference[i]);
    if (difference < inner)
      sum += 1.0;
    else if (difference <= outer)
      sum += std::pow((outer - difference) / (outer - inner), corridor_exponent);
  }
  return sum / static_cast<double>(reference.size());
}

/// Pearson correlation of reference[i] with candidate[i + shift] over the indices both have.
double correlation(const std::vector<double>& reference, const std::vector<double>& candidate, int shift) {
  const int n = static_cast<int>(reference.size());
  const int first = std::max(0, -shift), last = std::min(n, n - shift);
  const int count = last - first;
  if (count < 2) return -std::numeric_limits<double>::infinity();
  double mean_t = 0, mean_c = 0;
  for (int i = first; i < last; ++i) mean_t += reference[i], mean_c += candidate[i + shift];
  mean_t /= count, mean_c /= count;
  double cross = 0, var_t = 0, var_c = 0;
  for (int i = first; i < last; ++i) {
    const double a = reference[i] - mean_t, b = candidate[i + shift] - mean_c;
    cross += a * b, var_t += a * a, var_c += b * b;
  }
  if (var_t == 0 || var_c == 0) return -std::numeric_limits<double>::infinity();
  return cross / std::sqrt(var_t * var_c);
}

/// Warped copies of a and b along the cheapest DTW path within a band of `band` samples.
void warp(const std::vector<double>& a, const std::vector<double>& b, int band, std::vector<double>& a_warped,
          std::vector<double>& b_warped) {
  const int n = static_cast<int>(a.size());
  const int width = 2 * band + 1;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<size_t>(n) * width,
                           infinity);  // cell (i, j) at i * width + j - i + band
  auto at = [&](int i, int j) -> double& { return cost[static_cast<size_t>(i) * width + (j - i + band)]; };
  auto inside = [&](int i, int j) { return i >= 0 && j >= 0 && i < n && j < n && std::abs(i - j) <= band; };
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - band); j <= std::min(n - 1, i + band); ++j) {
      const double local = std::abs(a[i] - b[j]);
      if (i == 0 && j == 0) {
        at(i, j) = local;
        continue;
      }
      double best = infinity;
      if (inside(i - 1, j - 1)) best = std::min(best, at(i - 1, j - 1));
      if (inside(i - 1, j)) best = std::min(best, at(i - 1, j));
      if (inside(i, j - 1)) best = std::min(best, at(i, j - 1));
      at(i, j) = local + best;
    }
  // Back from (n-1, n-1), preferring the diagonal on ties.
  a_warped.clear(), b_warped.clear();
  int i = n - 1, j = n - 1;
  while (true) {
    a_warped.push_back(a[i]), b_warped.push_back(b[j]);
    if (i == 0 && j == 0) break;
    double diagonal = inside(i - 1, j - 1) ? at(i - 1, j - 1) : infinity;
    double up = inside(i - 1, j) ? at(i - 1, j) : infinity;
    double left = inside(i, j - 1) ? at(i, j - 1) : infinity;
    if (diagonal <= up && diagonal <= left)
      --i, --j;
    else if (up <= left)
      --i;
    else
      --j;
  }
}

std::vector<double> smoothed_derivative(const std::vector<double>& x, double interval) {
  const int n = static_cast<int>(x.size());
  std::vector<double> derivative(n);
  for (int i = 0; i < n; ++i) {
    if (i == 0)
      derivative[i] = (x[1] - x[0]) / interval;
    else if (i == n - 1)
      derivative[i] = (x[n - 1] - x[n - 2]) / interval;
    else
      derivative[i] = (x[i + 1] - x[i - 1]) / (2 * interval);
  }
  std::vector<double> smoothed(n);
  for (int i = 0; i < n; ++i) {
    const int first = std::max(0, i - 4), last = std::min(n - 1, i + 4);
    double sum = 0;
    for (int k = first; k <= last; ++k) sum += derivative[k];
    smoothed[i] = sum / (last - first + 1);
  }
  return smoothed;
}

}  // namespace

std::string iso18571_grade(double overall) {
  if (overall > 0.94) return "excellent";
  if (overall > 0.80) return "good";
  if (overall > 0.58) return "fair";
  return "poor";
}

RatingScores iso18571_rating(const std::vector<double>& reference, const std::vector<double>& candidate,
                             double interval) {
  if (reference.size() != candidate.size())
    throw std::invalid_argument("the reference and the candidate must be sampled on one grid");
  if (reference.size() < 10) throw std::invalid_argument("a rating needs at least 10 samples");
  if (l1(reference) == 0) throw std::invalid_argument("the reference is zero everywhere");
  const int n = static_cast<int>(reference.size());
  RatingScores scores;
  scores.corridor = corridor_score(reference, candidate);

  const double limit = phase_limit * n;
  const int widest = static_cast<int>(std::floor(limit));
  int shift = 0;
  double best = correlation(reference, candidate, 0);
  for (int magnitude = 1; magnitude <= widest; ++magnitude)
    for (int candidate_shift : {-magnitude, magnitude}) {
      const double value = correlation(reference, candidate, candidate_shift);
      if (value > best) best = value, shift = candidate_shift;
    }
  scores.phase_shift = shift;
  scores.phase = std::abs(shift) >= limit ? 0.0 : (limit - std::abs(shift)) / limit;

  // The overlapping parts after the shift: reference[i] with candidate[i + shift].
  const int first = std::max(0, -shift), last = std::min(n, n - shift);
  std::vector<double> t(reference.begin() + first, reference.begin() + last);
  std::vector<double> c(candidate.begin() + first + shift, candidate.begin() + last + shift);
  std::vector<double> t_warped, c_warped;
  warp(c, t, std::max(1, static_cast<int>(std::floor(band_fraction * n))), c_warped, t_warped);
  std::vector<double> difference(t_warped.size());
  for (size_t k = 0; k < t_warped.size(); ++k) difference[k] = c_warped[k] - t_warped[k];
  const double magnitude_error = l1(t_warped) > 0 ? l1(difference) / l1(t_warped) : 1.0;
  scores.magnitude = std::max(0.0, (magnitude_limit - magnitude_error) / magnitude_limit);

  const auto t_slope = smoothed_derivative(t, interval), c_slope = smoothed_derivative(c, interval);
  std::vector<double> slope_difference(t_slope.size());
  for (size_t k = 0; k < t_slope.size(); ++k) slope_difference[k] = c_slope[k] - t_slope[k];
  const double slope_error = l1(t_slope) > 0 ? l1(slope_difference) / l1(t_slope) : 1.0;
  scores.slope = std::max(0.0, (slope_limit - slope_error) / slope_limit);

  scores.overall = 0.4 * scores.corridor + 0.2 * scores.phase + 0.2 * scores.magnitude + 0.2 * scores.slope;
  scores.grade = iso18571_grade(scores.overall);
  return scores;
}

}  // namespace talus
