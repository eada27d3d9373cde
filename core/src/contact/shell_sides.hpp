// Two-sided shell segments: which side of a shell's mid-surface a slave node is on. Private to
// the solver (plugins/contact/README.md, "Shells").
//
// A kind's locate answers for a one-sided segment: the gap along the segment's normal less the
// thickness offsets (talus_contact_block.gap), so d = gap + offsets is the signed distance of the
// node from the shell's mid-surface. A shell can be touched from either side: the contact
// surface lies at offsets = (segment half thickness + slave node's half thickness) on both sides,
// and the node is pushed towards the side it approaches from, gap = s d - offsets with the normal
// s n (s = +1 or -1). Outside the contact band (|d| >= offsets) the side is the geometric one,
// s = sign(d). Inside it the side is the one the node had when it entered the band, held per
// (slave node, segment) pair, so that a node pressed past the mid-surface is pushed back, not
// through: it is held until it is a whole band past the mid-surface (s d <= -offsets), where it
// is taken to be on the other side. A pair first seen inside the band (at t = 0, or a node that
// slid onto the segment past its edge) takes the geometric side. The contact surface also reaches
// round the shell's edges by the offsets (shell_edge_reach): a node just past an edge is still on
// the segment, so layers whose edges line up keep their edge nodes in contact.
#pragma once

#include "contact_surfaces.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace talus {

/// How far round its edges a shell segment's contact surface reaches, in the segment's local
/// coordinates (the flat-edged form of the rounded edge of LS-DYNA's shell contact
/// surface): the pair's offsets measured across each edge, in the plane. A quadrilateral's xi
/// runs from -1 to 1 across the distance between its edges xi = -1 and xi = 1, which is A over
/// the mean length of those two edges (exact for a parallelogram), so the reach across them is
/// 2 offsets times that mean length over A; eta likewise. A triangle's area coordinate s (of
/// node 1, abi.h) runs from 0 to 1 over node 1's height, 2 A over the opposite side |x2 - x0|,
/// so the reach across that side is offsets |x2 - x0| / (2 A); t (node 2) across |x1 - x0|, and
/// 1 - s - t (node 0) across |x2 - x1|. Measured on the current geometry. A quadrilateral's
/// reach is at most 0.99 (half its span past the edge), where the kinds' projections stay exact.
struct ShellEdgeReach {
  double xi = 0.0, eta = 0.0;  ///< a quadrilateral's |xi| <= 1 + xi, |eta| <= 1 + eta
  double third = 0.0;          ///< a triangle's: s >= -xi, t >= -eta, s + t <= 1 + third
};
ShellEdgeReach shell_edge_reach(const std::array<std::array<double, 3>, 4>& corners, int n_nodes,
                                double offsets);

class ShellSides {
 public:
  /// Turns the kind's one-sided gap and normal of the pair (slave node `slave`, shell segment
  /// `segment`) into the two-sided ones, with offsets the sum of the pair's half thicknesses.
  void orient(int32_t slave, int32_t segment, double offsets, double& gap, std::array<double, 3>& normal);
  /// Forgets the held pairs not oriented since the last call: pairs that stopped being
  /// candidates (a node that left the segment's neighbourhood starts afresh, from its geometric
  /// side, if it comes back). Call once per locate, after every pair was oriented.
  void forget_unseen();

 private:
  struct Held {
    int8_t side = 1;    // the side the pair came from
    bool seen = false;  // oriented since the last forget_unseen
  };
  std::unordered_map<int64_t, Held> held_;  // pairs inside the band
};

}  // namespace talus
