// Tie points: bucket search in the reference geometry and the checks (see tie_points.hpp).
#include "tie_points.hpp"

#include "bucket_grid.hpp"

#include <talus/sdk/contact.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace talus {
namespace {

using talus::sdk::Vector3;
constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double tie_tolerance = 0.05;  // of the segment's size: how far off its face a node may be

Vector3 reference(const Model& model, int32_t node) {
  const auto k = static_cast<size_t>(node);
  return {model.nodes.reference[0][k], model.nodes.reference[1][k], model.nodes.reference[2][k]};
}

std::string card_name(const ContactDefinition& card) {
  return card.keyword + " " + std::to_string(card.id) + " (" + card.location.to_string() + ")";
}

}  // namespace

bool is_tied_contact(const ContactDefinition& definition) {
  return definition.keyword.rfind("*CONTACT_TIED_", 0) == 0;
}

std::vector<TiePoint> find_tie_points(const Model& model, const ContactDefinition& card,
                                      const ContactSide& slave, const ContactSide& master) {
  const size_t n_segments = master.segments.size();
  std::vector<TiePoint> points;
  if (n_segments == 0) return points;
  // Boxes of the segments, grown by the tolerance and the offsets: a node off a box cannot tie
  // to its segment.
  double largest_slave_offset = 0.0;
  for (double offset : slave.node_half_thickness)
    largest_slave_offset = std::max(largest_slave_offset, offset);
  std::vector<std::array<double, 6>> boxes(n_segments);
  std::array<double, 3> low{infinity, infinity, infinity}, high{-infinity, -infinity, -infinity};
  double largest = 0.0;
  for (size_t s = 0; s < n_segments; ++s) {
    const ContactSegment& segment = master.segments[s];
    std::array<double, 6> box{infinity, infinity, infinity, -infinity, -infinity, -infinity};
    for (int32_t node : segment.nodes) {
      const Vector3 x = reference(model, node);
      for (size_t c = 0; c < 3; ++c) {
        box[c] = std::min(box[c], x[c]);
        box[c + 3] = std::max(box[c + 3], x[c]);
      }
    }
    // A shell's faces lie its contact half thickness off the mid-surface; the slave's own
    // offset (a shell's) is added per node below, within the largest of them.
    const double grow =
        (tie_tolerance * std::sqrt(segment.area) + segment.half_thickness + largest_slave_offset) *
            (1.0 + 1e-9) +
        1e-12;
    for (size_t c = 0; c < 3; ++c) {
      box[c] -= grow;
      box[c + 3] += grow;
      largest = std::max(largest, box[c + 3] - box[c]);
      low[c] = std::min(low[c], box[c]);
      high[c] = std::max(high[c], box[c + 3]);
    }
    boxes[s] = box;
  }
  // Cells as large as the largest box (a box overlaps at most 2 x 2 x 2 cells), at most a few per
  // segment.
  const BucketGrid grid = bucket_grid(low, high, largest, n_segments);
  const double cell = grid.cell;
  const std::array<int64_t, 3> n_cells = grid.cells;
  auto cell_of = [&](size_t c, double x) {
    return std::clamp<int64_t>(static_cast<int64_t>(std::floor((x - low[c]) / cell)), 0, n_cells[c] - 1);
  };
  auto cell_index = [&](int64_t i, int64_t j, int64_t k) {
    return static_cast<size_t>(i + n_cells[0] * (j + n_cells[1] * k));
  };
  const auto total_cells = static_cast<size_t>(n_cells[0] * n_cells[1] * n_cells[2]);
  // Counting sort of the segments into the cells their boxes overlap, in segment order.
  std::vector<size_t> start(total_cells + 1, 0), fill;
  std::vector<int32_t> members;
  for (int round = 0; round < 2; ++round) {
    if (round == 1) {
      for (size_t k = 0; k < total_cells; ++k) start[k + 1] += start[k];
      members.resize(start[total_cells]);
      fill.assign(start.begin(), start.end() - 1);
    }
    for (size_t s = 0; s < n_segments; ++s)
      for (int64_t k = cell_of(2, boxes[s][2]); k <= cell_of(2, boxes[s][5]); ++k)
        for (int64_t j = cell_of(1, boxes[s][1]); j <= cell_of(1, boxes[s][4]); ++j)
          for (int64_t i = cell_of(0, boxes[s][0]); i <= cell_of(0, boxes[s][3]); ++i) {
            const size_t index = cell_index(i, j, k);
            if (round == 0)
              ++start[index + 1];
            else
              members[fill[index]++] = static_cast<int32_t>(s);
          }
  }
  for (size_t n = 0; n < slave.nodes.size(); ++n) {
    const int32_t node = slave.nodes[n];
    const double slave_offset = n < slave.node_half_thickness.size() ? slave.node_half_thickness[n] : 0.0;
    const Vector3 x = reference(model, node);
    bool inside_grid = true;
    for (size_t c = 0; c < 3; ++c) inside_grid = inside_grid && x[c] >= low[c] && x[c] <= high[c];
    if (!inside_grid) continue;
    const size_t index = cell_index(cell_of(0, x[0]), cell_of(1, x[1]), cell_of(2, x[2]));
    double best = infinity;
    TiePoint point;
    for (size_t m = start[index]; m < start[index + 1]; ++m) {
      const auto s = static_cast<size_t>(members[m]);
      const auto& box = boxes[s];
      if (x[0] < box[0] || x[1] < box[1] || x[2] < box[2] || x[0] > box[3] || x[1] > box[4] || x[2] > box[5])
        continue;
      const ContactSegment& segment = master.segments[s];
      if (std::find(segment.nodes.begin(), segment.nodes.end(), node) != segment.nodes.end()) continue;
      std::array<Vector3, 4> corners{};
      for (size_t a = 0; a < 4; ++a) corners[a] = reference(model, segment.nodes[a]);
      const auto projection = talus::sdk::project_onto_segment(x, corners, segment.n_nodes);
      // Within the tolerance of the segment, or of a shell's contact surface on either side:
      // anywhere in the band |d| <= offsets + tolerance (shells tied at their mid-surfaces, a
      // solid face resting on a shell's face). The node keeps its offset h: the tie carries it
      // with the mid-surface point's motion (tied_contacts.hpp), not round the face's rotation
      // (a slip of about h times the rotation; no moment reaches the shell).
      const double distance = std::fabs(projection.distance);
      const double offsets = segment.half_thickness + slave_offset;
      if (!projection.inside || distance > tie_tolerance * std::sqrt(segment.area) + offsets) continue;
      // The nearest: by its distance from the mid-surface or from a face of the shell, whichever
      // is smaller (a node on a shell's face is as near as one on a solid's face).
      const double misfit = std::min(distance, std::fabs(distance - offsets));
      if (misfit < best) {  // strict: equal distances keep the lower segment
        best = misfit;
        point = {node, segment.nodes, projection.weights, segment.n_nodes, &card};
      }
    }
    if (std::isfinite(best)) points.push_back(point);
  }
  return points;
}

std::vector<TiePoint> find_all_tie_points(const Model& model) {
  std::vector<TiePoint> points;
  for (const ContactDefinition& card : model.contacts) {
    if (!is_tied_contact(card)) continue;
    const std::vector<TiePoint> found = find_tie_points(model, card, build_contact_side(model, card, true),
                                                        build_contact_side(model, card, false));
    points.insert(points.end(), found.begin(), found.end());
  }
  // What each node is held by: the directions a *BOUNDARY_SPC holds (bits), a prescribed motion.
  std::vector<uint8_t> spc(model.nodes.size(), 0), prescribed(model.nodes.size(), 0);
  for (const NodalConstraint& constraint : model.constraints)
    for (size_t c = 0; c < 3; ++c)
      if (constraint.fixed[c]) spc[static_cast<size_t>(constraint.node)] |= static_cast<uint8_t>(1u << c);
  for (const PrescribedMotion& motion : model.prescribed_motions)
    prescribed[static_cast<size_t>(motion.node)] = 1;
  auto node_id = [&model](int32_t node) {
    return std::to_string(model.nodes.ids[static_cast<size_t>(node)]);
  };
  std::map<int32_t, const ContactDefinition*> slave_of, master_of;
  for (const TiePoint& point : points)
    for (int a = 0; a < point.n_nodes; ++a)
      master_of.try_emplace(point.nodes[static_cast<size_t>(a)], point.card);
  for (const TiePoint& point : points) {
    const ContactDefinition& card = *point.card;
    // A direction held on the slave node is consistent only when every master node of its face
    // is held there too (a symmetry plane through the joint): the tie then gives it no motion.
    uint8_t held_by_face = 7;
    for (int a = 0; a < point.n_nodes; ++a)
      if (point.weights[static_cast<size_t>(a)] != 0.0)
        held_by_face &= spc[static_cast<size_t>(point.nodes[static_cast<size_t>(a)])];
    const bool inconsistent_spc = (spc[static_cast<size_t>(point.slave)] & ~held_by_face) != 0;
    if (inconsistent_spc || prescribed[static_cast<size_t>(point.slave)])
      throw InputError(card.location,
                       card_name(card) + ": slave node " + node_id(point.slave) + " is held by " +
                           (spc[static_cast<size_t>(point.slave)] ? "*BOUNDARY_SPC" : "a prescribed motion") +
                           "; a tied slave node follows its master face and must be free (make "
                           "the face's nodes the held ones, or leave the node out of the slave side; "
                           "a direction held on the face's nodes too, a symmetry plane, is accepted)");
    for (int a = 0; a < point.n_nodes; ++a)
      if (prescribed[static_cast<size_t>(point.nodes[static_cast<size_t>(a)])])
        throw InputError(card.location,
                         card_name(card) + ": master node " + node_id(point.nodes[static_cast<size_t>(a)]) +
                             " has a prescribed motion; tied master nodes under prescribed motion "
                             "are not supported (make the master side a rigid part and move it)");
    const auto [entry, inserted] = slave_of.try_emplace(point.slave, point.card);
    if (!inserted)
      throw InputError(card.location, card_name(card) + ": node " + node_id(point.slave) +
                                          " is already a tied slave node of " + card_name(*entry->second) +
                                          "; a node can be tied once only");
    const auto master = master_of.find(point.slave);
    if (master != master_of.end())
      throw InputError(card.location,
                       card_name(card) + ": slave node " + node_id(point.slave) +
                           " is also a master node of " + card_name(*master->second) +
                           " (chained ties are not supported: tie both slave sides to the same "
                           "master, or take the node out of one side)");
  }
  return points;
}

}  // namespace talus
