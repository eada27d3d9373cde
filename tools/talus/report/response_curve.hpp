// A declared response computed from a run's channels: the y channel (CFC filtered, scaled,
// absolute as declared) against the x channel sampled at the same times, and the curve files
// (corridor bounds, reference) a response is drawn against.
#pragma once

#include <talus/report_declaration.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace talus::report {

struct ResponseCurve {
  std::vector<double> time;  ///< in `time_unit`, the y channel's samples (uniform when filtered)
  std::vector<double> x, y;  ///< in the displayed units
  std::string time_unit, x_title, y_title, x_unit, y_unit;
  bool x_is_angle = false;  ///< the x unit is an angle (rupture angles are then tabulated)
};

/// Computes a response from the channel tables in `histories` (a run's histories/ folder).
/// The y channel's time is the curve's time; the x channel is interpolated linearly at it (the
/// column "t" gives the time itself). A CFC class resamples a non-uniform channel at its median
/// interval, then filters it (SAE J211, sdk/cfc_filter.hpp). The scale takes the stored unit to the
/// displayed one; without a scale, a displayed unit is reached by unit conversion. Throws
/// InputError for a missing file or column, or units that do not convert.
ResponseCurve compute_response(const ResponseDeclaration& declaration,
                               const std::filesystem::path& histories);

/// Linear interpolation of (times, values) at t, end values held.
double interpolate(const std::vector<double>& times, const std::vector<double>& values, double t);

/// A curve file (corridor bound, reference): the first two numeric columns of a CSV, '#' lines
/// and a non-numeric header row skipped. Values are taken as in the displayed units.
struct CurveFile {
  std::vector<double> x, y;
};
CurveFile read_curve_file(const std::filesystem::path& file);

/// The largest |y| of a curve: its index (0 for an empty curve).
std::size_t peak_index(const std::vector<double>& y);

}  // namespace talus::report
