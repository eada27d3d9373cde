// Head impact time and wrap-around distance (WAD) of a pedestrian's head.
//
// Head impact time: the first time the head's contact force (the resultant of a contact
// interface's force on the head, histories/contact_<id>.csv) exceeds contact_threshold,
// interpolated linearly between the samples that straddle the threshold (with threshold 0, the
// last sample without force: where the force starts).
//
// WAD: the length along the vehicle's front contour, from the ground up to the head's first
// contact point, as the tape measure of Euro NCAP's pedestrian protocol and EEVC WG17 lays it
// (Euro NCAP Pedestrian Testing Protocol; EEVC WG17 report 2002, "wrap around distance"). The
// contour is a polyline in the vertical longitudinal plane given as parameters, points (x1, z1)
// on the ground to (xN, zN) up the front (bumper, bonnet leading edge, bonnet, windscreen); the
// contact point (the head.position channel at the impact time, its longitudinal and vertical
// components) is projected onto the nearest point of the polyline, and WAD is the polyline's
// length from its first point to that projection. The distance from the contact point to the
// contour is reported too, as a check that the point is on the car.
#include <talus/sdk/injury.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

using namespace talus::sdk;

constexpr int max_points = 10;

struct HeadImpact {
  static constexpr const char* name = "head_impact";
  static constexpr const char* doc =
      "Head impact time (first head contact force above a threshold) and wrap-around distance: the length "
      "along the vehicle's front contour (points x1,z1 ... on the ground first) to the head contact point";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 4 + 2 * max_points> parameters = {
      parameter("contact_threshold", "contact force the head contact starts above", "force", 0.0, {0.0}),
      required_parameter("n_points", "number of contour points given (2 to 10)", "-", {2, max_points},
                         TALUS_PARAMETER_INTEGER),
      parameter("longitudinal_component", "the vehicle's longitudinal axis in the channels: 0 x, 1 y, 2 z",
                "-", 0, {0, 2}, TALUS_PARAMETER_INTEGER),
      parameter("vertical_component", "the vertical axis in the channels: 0 x, 1 y, 2 z", "-", 2, {0, 2},
                TALUS_PARAMETER_INTEGER),
      parameter("x1", "contour point 1 (on the ground), longitudinal", "length", 0.0),
      parameter("z1", "contour point 1 (on the ground), vertical", "length", 0.0),
      parameter("x2", "contour point 2, longitudinal", "length", 0.0),
      parameter("z2", "contour point 2, vertical", "length", 0.0),
      parameter("x3", "contour point 3, longitudinal", "length", 0.0),
      parameter("z3", "contour point 3, vertical", "length", 0.0),
      parameter("x4", "contour point 4, longitudinal", "length", 0.0),
      parameter("z4", "contour point 4, vertical", "length", 0.0),
      parameter("x5", "contour point 5, longitudinal", "length", 0.0),
      parameter("z5", "contour point 5, vertical", "length", 0.0),
      parameter("x6", "contour point 6, longitudinal", "length", 0.0),
      parameter("z6", "contour point 6, vertical", "length", 0.0),
      parameter("x7", "contour point 7, longitudinal", "length", 0.0),
      parameter("z7", "contour point 7, vertical", "length", 0.0),
      parameter("x8", "contour point 8, longitudinal", "length", 0.0),
      parameter("z8", "contour point 8, vertical", "length", 0.0),
      parameter("x9", "contour point 9, longitudinal", "length", 0.0),
      parameter("z9", "contour point 9, vertical", "length", 0.0),
      parameter("x10", "contour point 10, longitudinal", "length", 0.0),
      parameter("z10", "contour point 10, vertical", "length", 0.0)};
  static constexpr std::array<talus_channel_role, 2> roles = {
      channel_role("head.contact_force", "force of the contact interface on the head (x, y, z)", "force",
                   "kN", 3, 0, "slave_fx,slave_fy,slave_fz"),
      channel_role("head.position", "position of the head's contact point, e.g. a node sensor (x, y, z)",
                   "length", "mm", 3, 0, "x,y,z")};
  static constexpr uint32_t max_results = 4;

  static double point(const double* props, int k, int axis) { return props[4 + 2 * k + axis]; }

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    const int n = static_cast<int>(props[1]);
    if (props[2] == props[3]) {
      std::snprintf(message, capacity, "longitudinal_component and vertical_component must differ");
      return TALUS_STATUS_INVALID_INPUT;
    }
    for (int k = 1; k < n; ++k)
      if (point(props, k, 0) == point(props, k - 1, 0) && point(props, k, 1) == point(props, k - 1, 1)) {
        std::snprintf(message, capacity, "contour points %d and %d coincide (x%d = x%d, z%d = z%d)", k, k + 1,
                      k, k + 1, k, k + 1);
        return TALUS_STATUS_INVALID_INPUT;
      }
    return TALUS_STATUS_OK;
  }

  /// The wrap-around distance of (x, z) and its distance from the contour.
  static void wrap_around(const double* props, double x, double z, double& distance_along, double& offset) {
    const int n = static_cast<int>(props[1]);
    double length = 0.0;
    offset = std::numeric_limits<double>::infinity();
    for (int k = 0; k + 1 < n; ++k) {
      const double ax = point(props, k, 0), az = point(props, k, 1);
      const double dx = point(props, k + 1, 0) - ax, dz = point(props, k + 1, 1) - az;
      const double segment = std::hypot(dx, dz);
      const double s = std::clamp(((x - ax) * dx + (z - az) * dz) / (segment * segment), 0.0, 1.0);
      const double away = std::hypot(x - (ax + s * dx), z - (az + s * dz));
      if (away < offset) {  // the nearest point of the contour; the first of equally near ones
        offset = away;
        distance_along = length + s * segment;
      }
      length += segment;
    }
  }

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory force = evaluation.history(0), position = evaluation.history(1);
    const double threshold = evaluation.prop(0);
    const int64_t n = evaluation.n_samples();
    int64_t after = -1;
    for (int64_t i = 0; i < n && after < 0; ++i)
      if (force.resultant(i) > threshold) after = i;
    evaluation.add("head_contact", after >= 0 ? 1.0 : 0.0, "-")
        .note(after >= 0 ? "the head contact force exceeded contact_threshold"
                         : "no head contact: the force stayed at or below contact_threshold");
    if (after < 0) return;
    double fraction = 0.0;  // of the interval from sample after - 1 to after
    if (after > 0) {
      const double before = force.resultant(after - 1), at = force.resultant(after);
      fraction = (threshold - before) / (at - before);
    }
    const double time =
        after > 0 ? evaluation.time(after - 1) + fraction * evaluation.sample_interval() : evaluation.time(0);
    auto component = [&](int c) {
      return after > 0 ? position(c, after - 1) + fraction * (position(c, after) - position(c, after - 1))
                       : position(c, 0);
    };
    const double x = component(static_cast<int>(evaluation.prop(2)));
    const double z = component(static_cast<int>(evaluation.prop(3)));
    double wad = 0.0, offset = 0.0;
    wrap_around(evaluation.raw().props, x, z, wad, offset);
    char note[TALUS_INJURY_NOTE_CAPACITY];
    std::snprintf(note, sizeof(note), "head contact point (%.6g, %.6g) mm, %.6g mm from the contour", x, z,
                  offset);
    evaluation.add("head_impact_time", time, "ms").at(time);
    evaluation.add("wrap_around_distance", wad, "mm").at(time).note(note);
    evaluation.add("contour_offset", offset, "mm").at(time);
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.head_impact", "1.0.0", HeadImpact)
