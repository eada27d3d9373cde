// ISO/TS 18571:2014 objective rating of a time history against a reference (docs/domain.md): the
// corridor score Z, the phase score EP, the magnitude score EM (dynamic time warping), the slope
// score ES, the overall rating R = 0.4 Z + 0.2 EP + 0.2 EM + 0.2 ES and its grade. A library call
// so that calibration can rate responses without the command line.
#pragma once

#include <string>
#include <vector>

namespace talus {

struct RatingScores {
  double corridor = 0;   ///< Z
  double phase = 0;      ///< EP
  double magnitude = 0;  ///< EM
  double slope = 0;      ///< ES
  double overall = 0;    ///< R
  std::string grade;     ///< "excellent" (> 0.94), "good" (> 0.80), "fair" (> 0.58), "poor"
  int phase_shift = 0;   ///< samples the candidate was shifted by (positive: it lags the reference)
};

/// Rates `candidate` against `reference`, both sampled on one uniform grid of `interval` (any time
/// unit) over the interval the setup defines. Throws std::invalid_argument when they differ in
/// length, are shorter than 10 samples, or the reference is zero everywhere.
RatingScores iso18571_rating(const std::vector<double>& reference, const std::vector<double>& candidate,
                             double interval);

/// The grade of an overall rating.
std::string iso18571_grade(double overall);

}  // namespace talus
