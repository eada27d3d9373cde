// Two-sided shell segments (see shell_sides.hpp).
#include "shell_sides.hpp"

#include <algorithm>
#include <cmath>

namespace talus {
namespace {

using Vector = std::array<double, 3>;

double distance(const Vector& a, const Vector& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

ShellEdgeReach shell_edge_reach(const std::array<Vector, 4>& corners, int n_nodes, double offsets) {
  const Vector& x0 = corners[0];
  const Vector& x1 = corners[1];
  const Vector& x2 = corners[2];
  const Vector& x3 = corners[3];
  // Area |(x2 - x0) x (x3 - x1)| / 2 (a triangle: x3 = x2).
  const Vector p{x2[0] - x0[0], x2[1] - x0[1], x2[2] - x0[2]}, q{x3[0] - x1[0], x3[1] - x1[1], x3[2] - x1[2]};
  const Vector normal{p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
  const double area = 0.5 * std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(area > 0.0) || !(offsets > 0.0)) return {};
  if (n_nodes == 3)
    return {offsets * distance(x2, x0) / (2.0 * area), offsets * distance(x1, x0) / (2.0 * area),
            offsets * distance(x2, x1) / (2.0 * area)};
  // At most 0.99 in xi and eta (half the segment's span past its edge): a kind's projection
  // onto a quadrilateral may be bounded near |xi| = 2 (the SDK's Newton iterations stop there),
  // so a node further out than that would seem to lie at the bound, inside a larger reach.
  constexpr double largest = 0.99;
  return {std::min(largest, offsets * (distance(x2, x1) + distance(x3, x0)) / area),
          std::min(largest, offsets * (distance(x1, x0) + distance(x2, x3)) / area), 0.0};
}

void ShellSides::orient(int32_t slave, int32_t segment, double offsets, double& gap,
                        std::array<double, 3>& normal) {
  if (!std::isfinite(gap)) return;
  const int64_t key =
      (static_cast<int64_t>(slave) << 32) | static_cast<int64_t>(static_cast<uint32_t>(segment));
  const double distance = gap + offsets;  // signed, from the mid-surface along the segment's normal
  int side = distance >= 0.0 ? 1 : -1;
  const auto held = held_.find(key);
  if (held != held_.end()) {
    const double along = held->second.side * distance;
    if (along > -offsets && along < offsets) {
      side = held->second.side;  // still inside the band it entered from that side
      held->second.seen = true;
    } else {
      held_.erase(held);  // out of the band: on the side it is on
    }
  } else if (std::fabs(distance) < offsets) {
    held_.emplace(key, Held{static_cast<int8_t>(side), true});
  }
  gap = side * distance - offsets;
  for (double& c : normal) c *= side;
}

void ShellSides::forget_unseen() {
  for (auto entry = held_.begin(); entry != held_.end();) {
    if (!entry->second.seen) {
      entry = held_.erase(entry);
    } else {
      entry->second.seen = false;
      ++entry;
    }
  }
}

}  // namespace talus
