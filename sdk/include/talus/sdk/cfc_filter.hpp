// SAE J211/1 channel frequency class (CFC) filter and a resampler to a uniform rate.
//
// Header-only and in the SDK so that the core (which filters a criterion's channels before it
// calls the criterion), the command line tools and any plugin use the very same arithmetic without
// linking against each other: plugins never link against the core.
//
// The filter is the one SAE J211/1 (2014), Appendix C, specifies: a second-order Butterworth
// low-pass filter designed by the bilinear transform with pre-warping, run forward and then
// backward over the result, which gives a four-pole, zero-phase filter:
//   wd = 2 pi CFC 2.0775, wa = tan(wd T / 2),
//   a0 = wa^2 / (1 + sqrt2 wa + wa^2), a1 = 2 a0, a2 = a0,
//   b1 = -2 (wa^2 - 1) / (1 + sqrt2 wa + wa^2), b2 = (-1 + sqrt2 wa - wa^2) / (1 + sqrt2 wa + wa^2),
//   y[n] = a0 x[n] + a1 x[n-1] + a2 x[n-2] + b1 y[n-1] + b2 y[n-2].
// Its combined magnitude is 1 / (1 + (tan(pi f T) / wa)^4): -3 dB at f = 5/3 CFC (the bilinear
// transform places the two-pole filter's own -3 dB exactly at 2.0775 CFC), within the J211
// corridor of each class.
//
// End padding (docs/domain.md): before filtering, each end is extended by point reflection about
// the end value, x(-i) = 2 x(0) - x(i), and each pass starts from the steady state of its first
// sample, so neither a constant nor a ramp is distorted by the start transient; the pads are
// dropped after the backward pass. The pad is twenty time constants of the two-pole filter
// (1 / (zeta wd), zeta = 1/sqrt2), at most the signal length minus one: a ramp starts a pass out
// of its steady state by slope * delay, and that transient has decayed by e^-20 (2e-9) when the
// pass reaches the signal.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace talus::sdk {

/// The four classes J211/1 defines; a criterion names the one it wants (0: unfiltered).
inline bool is_cfc_class(int cfc) {
  return cfc == 60 || cfc == 180 || cfc == 600 || cfc == 1000;
}

/// Coefficients of the two-pole section for a class and a sample interval in seconds.
struct CfcCoefficients {
  double a0 = 0, a1 = 0, a2 = 0, b1 = 0, b2 = 0;
  double warped_frequency = 0;  ///< wa = tan(wd T / 2)
};

inline CfcCoefficients cfc_coefficients(int cfc, double sample_interval_seconds) {
  if (!is_cfc_class(cfc))
    throw std::invalid_argument("CFC " + std::to_string(cfc) + " is not a J211 class (60, 180, 600, 1000)");
  if (!(sample_interval_seconds > 0))
    throw std::invalid_argument("the sample interval of a filtered channel must be positive");
  const double design = 2.0 * std::numbers::pi * cfc * 2.0775;
  const double wa = std::tan(design * sample_interval_seconds / 2.0);
  // A class at or above the Nyquist frequency cannot be filtered: tan() wraps and the filter is
  // unstable. J211 recommends sampling well above the class (10 kHz for CFC 1000); refuse only
  // what cannot work.
  if (!(design * sample_interval_seconds < std::numbers::pi))
    throw std::invalid_argument("sample rate " + std::to_string(1.0 / sample_interval_seconds) +
                                " Hz is too low for CFC " + std::to_string(cfc) +
                                ": the filter's design frequency 2.0775 CFC is above the Nyquist frequency");
  const double sqrt2 = std::numbers::sqrt2;
  const double denominator = 1.0 + sqrt2 * wa + wa * wa;
  CfcCoefficients c;
  c.a0 = wa * wa / denominator;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (wa * wa - 1.0) / denominator;
  c.b2 = (-1.0 + sqrt2 * wa - wa * wa) / denominator;
  c.warped_frequency = wa;
  return c;
}

/// Samples of end padding for a class: twenty time constants of the two-pole section, whose
/// poles decay as exp(-zeta wd t) with zeta = 1/sqrt2.
inline std::size_t cfc_pad_length(int cfc, double sample_interval_seconds) {
  const double design = 2.0 * std::numbers::pi * cfc * 2.0775;
  const double time_constant = std::numbers::sqrt2 / design;
  return static_cast<std::size_t>(std::ceil(20.0 * time_constant / sample_interval_seconds));
}

namespace detail {

/// One pass of the two-pole recursion in place, starting from the steady state of x[0].
inline void cfc_pass(const CfcCoefficients& c, std::vector<double>& x) {
  if (x.empty()) return;
  double x1 = x[0], x2 = x[0], y1 = x[0], y2 = x[0];  // the DC gain is exactly 1
  for (double& value : x) {
    const double y = c.a0 * value + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = value;
    y2 = y1;
    y1 = y;
    value = y;
  }
}

}  // namespace detail

/// The J211 CFC filter of uniformly sampled values (sample interval in seconds), zero phase, with
/// the end padding described above. Fewer than two samples are returned unchanged.
inline std::vector<double> cfc_filter(const std::vector<double>& values, double sample_interval_seconds,
                                      int cfc) {
  const CfcCoefficients c = cfc_coefficients(cfc, sample_interval_seconds);
  const std::size_t n = values.size();
  if (n < 2) return values;
  const std::size_t pad = std::min(n - 1, cfc_pad_length(cfc, sample_interval_seconds));
  std::vector<double> padded;
  padded.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) padded.push_back(2.0 * values.front() - values[i]);
  padded.insert(padded.end(), values.begin(), values.end());
  for (std::size_t i = 1; i <= pad; ++i) padded.push_back(2.0 * values.back() - values[n - 1 - i]);
  detail::cfc_pass(c, padded);
  std::reverse(padded.begin(), padded.end());
  detail::cfc_pass(c, padded);
  std::reverse(padded.begin(), padded.end());
  return std::vector<double>(padded.begin() + static_cast<std::ptrdiff_t>(pad),
                             padded.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

/// The magnitude the filter has at frequency f (Hz): 1 / (1 + (tan(pi f T) / wa)^4), the square
/// of the two-pole bilinear Butterworth section's magnitude (forward and backward passes).
inline double cfc_magnitude(int cfc, double sample_interval_seconds, double frequency) {
  const CfcCoefficients c = cfc_coefficients(cfc, sample_interval_seconds);
  const double ratio = std::tan(std::numbers::pi * frequency * sample_interval_seconds) / c.warped_frequency;
  return 1.0 / (1.0 + std::pow(ratio, 4));
}

/// A signal sampled at increasing times, resampled by linear interpolation at start + k interval
/// for every such time within [times.front(), times.back()] (both ends included when they fall on
/// the grid within a millionth of the interval). Throws on unsorted or mismatched input.
struct UniformSamples {
  double start = 0;
  double interval = 0;
  std::vector<double> values;
};

inline UniformSamples resample_uniform(const std::vector<double>& times, const std::vector<double>& values,
                                       double interval) {
  if (times.size() != values.size()) throw std::invalid_argument("times and values differ in length");
  if (times.empty()) throw std::invalid_argument("no samples to resample");
  if (!(interval > 0)) throw std::invalid_argument("the resampling interval must be positive");
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) throw std::invalid_argument("times must increase strictly");
  UniformSamples out;
  out.start = times.front();
  out.interval = interval;
  const double span = times.back() - times.front();
  const auto count = static_cast<std::size_t>(std::floor(span / interval + 1e-6)) + 1;
  out.values.reserve(count);
  std::size_t segment = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = std::min(times.front() + static_cast<double>(k) * interval, times.back());
    while (segment + 2 < times.size() && times[segment + 1] < t) ++segment;
    if (times.size() == 1) {
      out.values.push_back(values.front());
      continue;
    }
    const double t0 = times[segment], t1 = times[segment + 1];
    const double weight = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    out.values.push_back(values[segment] + weight * (values[segment + 1] - values[segment]));
  }
  return out;
}

/// Whether times are uniformly spaced within a relative tolerance of the mean interval.
inline bool is_uniformly_sampled(const std::vector<double>& times, double relative_tolerance = 1e-6) {
  if (times.size() < 3) return true;
  const double mean = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i)
    if (std::abs(times[i] - times[i - 1] - mean) > relative_tolerance * std::abs(mean)) return false;
  return true;
}

}  // namespace talus::sdk
