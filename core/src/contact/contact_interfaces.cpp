// Penalty contact interfaces: search, pair selection and assembly (see contact_interfaces.hpp).
#include "contact_interfaces.hpp"

#include "bucket_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace talus {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// The arrays of one talus_contact_block, owned here, sized for ld pairs.
struct BlockBuffers {
  explicit BlockBuffers(int32_t ld, uint32_t n_pair_state)
      : slave_position(3 * ld),
        slave_velocity(3 * ld),
        slave_mass(ld),
        slave_bulk_modulus(ld),
        slave_face_area(ld),
        slave_element_volume(ld),
        slave_thickness(ld),
        segment_n_nodes(ld),
        segment_position(12 * ld),
        segment_velocity(12 * ld),
        segment_mass(4 * ld),
        segment_bulk_modulus(ld),
        segment_area(ld),
        segment_element_volume(ld),
        segment_max_diagonal(ld),
        segment_thickness(ld),
        local_coordinates(2 * ld),
        gap(ld),
        normal(3 * ld),
        pair_state_old(n_pair_state * ld),
        pair_state_new(n_pair_state * ld),
        slave_force(3 * ld),
        segment_force(12 * ld),
        stable_time_step(ld),
        contact_energy_increment(ld),
        friction_energy_increment(ld),
        in_contact(ld) {}
  std::vector<double> slave_position, slave_velocity, slave_mass, slave_bulk_modulus, slave_face_area,
      slave_element_volume, slave_thickness;
  std::vector<int32_t> segment_n_nodes;
  std::vector<double> segment_position, segment_velocity, segment_mass, segment_bulk_modulus, segment_area,
      segment_element_volume, segment_max_diagonal, segment_thickness, local_coordinates, gap, normal,
      pair_state_old, pair_state_new, slave_force, segment_force, stable_time_step, contact_energy_increment,
      friction_energy_increment;
  std::vector<int32_t> in_contact;
  char message[512] = {0};
  int32_t error_item = -1;

  talus_contact_block block(int32_t n, int32_t ld, double time, double dt, const double* props) {
    return {sizeof(talus_contact_block),
            n,
            ld,
            time,
            dt,
            props,
            slave_position.data(),
            slave_velocity.data(),
            slave_mass.data(),
            slave_bulk_modulus.data(),
            slave_face_area.data(),
            slave_element_volume.data(),
            slave_thickness.data(),
            segment_n_nodes.data(),
            segment_position.data(),
            segment_velocity.data(),
            segment_mass.data(),
            segment_bulk_modulus.data(),
            segment_area.data(),
            segment_element_volume.data(),
            segment_max_diagonal.data(),
            segment_thickness.data(),
            local_coordinates.data(),
            gap.data(),
            normal.data(),
            pair_state_old.data(),
            pair_state_new.data(),
            slave_force.data(),
            segment_force.data(),
            stable_time_step.data(),
            contact_energy_increment.data(),
            friction_energy_increment.data(),
            in_contact.data(),
            message,
            sizeof(message),
            &error_item};
  }
};

/// A candidate or kept pair: slave node (index into the side's nodes) and master segment.
struct Pair {
  int32_t slave = 0;
  int32_t segment = 0;
  double xi = 0.0, eta = 0.0, gap = 0.0;
  std::array<double, 3> normal{};
};

bool segment_has_node(const ContactSegment& segment, int32_t node) {
  return std::find(segment.nodes.begin(), segment.nodes.end(), node) != segment.nodes.end();
}

}  // namespace

ContactInterfaces::ContactInterfaces(const Model& model, int block_length,
                                     const std::vector<TiePoint>* tie_points,
                                     const std::vector<uint8_t>& rigid_member)
    : ld_(block_length), model_(&model) {
  // Tied kinds are told by their keyword (the ABI has no flag for them): a constraint, not a
  // penalty; their slave nodes are tied once, here (tie_points.hpp).
  tied_.add(model, tie_points != nullptr ? *tie_points : find_all_tie_points(model), rigid_member);
  for (const ContactDefinition& definition : model.contacts) {
    if (is_tied_contact(definition)) continue;
    Interface interface;
    interface.definition = &definition;
    interface.first = build_contact_side(model, definition, true);
    interface.second = build_contact_side(model, definition, false);
    interfaces_.push_back(std::move(interface));
  }
  for (Interface& interface : interfaces_) {
    const talus_contact_kind& kind = *interface.definition->kind;
    const bool self = (kind.flags & TALUS_CONTACT_SELF) != 0;
    const bool two_way = (kind.flags & TALUS_CONTACT_TWO_WAY) && !interface.first.segments.empty() && !self;
    interface.passes.resize(two_way ? 2 : 1);
    interface.passes[0].slave = &interface.first;
    interface.passes[0].master = self ? &interface.first : &interface.second;
    if (self) {
      interface.self_topology = SelfContactTopology(interface.first);
      interface.passes[0].self = &interface.self_topology;
    }
    interface.props = interface.definition->props;
    const int ignore = interface.definition->ignore_initial_penetration >= 0
                           ? interface.definition->ignore_initial_penetration
                           : model.controls.contact_ignore_initial_penetration;
    interface.penetration_as_reference = ignore != 0;
    if (model.controls.contact_penalty_scale >= 0.0)
      for (uint32_t k = 0; k < kind.n_parameters; ++k)
        // The parameter flagged TALUS_PARAMETER_CONTACT_PENALTY_SCALE (the loader flags an ABI
        // 1.3 kind's "SLSFAC" in its copy of the table).
        if ((kind.parameters[k].flags & TALUS_PARAMETER_CONTACT_PENALTY_SCALE) != 0)
          interface.props[k] = model.controls.contact_penalty_scale;
    if (two_way) {
      interface.passes[1].slave = &interface.second;
      interface.passes[1].master = &interface.first;
      interface.passes[1].slave_is_first = false;
    }
    for (Pass& pass : interface.passes) {
      pass.pair_state.resize(static_cast<size_t>(kind.n_pair_state) * pass.slave->nodes.size());
      for (size_t i = 0; i < pass.slave->nodes.size(); ++i)
        for (uint32_t k = 0; k < kind.n_pair_state; ++k)
          pass.pair_state[i * kind.n_pair_state + k] = kind.pair_state[k].initial_value;
    }
  }
  contact_nodes_ = side_nodes();
  for (size_t c = 0; c < 3; ++c) {
    contact_force_[c].assign(model.nodes.size(), 0.0);
    previous_contact_force_[c].assign(model.nodes.size(), 0.0);
  }
}

std::vector<int32_t> ContactInterfaces::side_nodes() const {
  std::vector<int32_t> nodes;
  for (const Interface& interface : interfaces_)
    for (const ContactSide* side : {&interface.first, &interface.second}) {
      nodes.insert(nodes.end(), side->nodes.begin(), side->nodes.end());
      for (const ContactSegment& segment : side->segments)
        nodes.insert(nodes.end(), segment.nodes.begin(), segment.nodes.end());
    }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

void ContactInterfaces::sort(Pass& pass, const NodalVectors& position, const NodalVectors& velocity,
                             double dt, int64_t cycle, int64_t sort_interval) {
  const std::vector<ContactSegment>& segments = pass.master->segments;
  const size_t n_segments = segments.size();
  std::vector<std::array<double, 6>> boxes(n_segments);  // low x y z, high x y z
  double largest = 0.0;
  std::array<double, 3> low{infinity, infinity, infinity}, high{-infinity, -infinity, -infinity};
  for (size_t s = 0; s < n_segments; ++s) {
    std::array<double, 6> box{infinity, infinity, infinity, -infinity, -infinity, -infinity};
    for (int32_t node : segments[s].nodes)
      for (size_t c = 0; c < 3; ++c) {
        box[c] = std::min(box[c], position[c][static_cast<size_t>(node)]);
        box[c + 3] = std::max(box[c + 3], position[c][static_cast<size_t>(node)]);
      }
    for (size_t c = 0; c < 3; ++c) largest = std::max(largest, box[c + 3] - box[c]);
    boxes[s] = box;
  }
  pass.margin = 0.5 * largest;
  // Shells: a pair is in contact as far from the mid-surface as both half thicknesses.
  double thickest = 0.0;
  for (const ContactSegment& segment : segments) thickest = std::max(thickest, segment.half_thickness);
  for (double half : pass.slave->node_half_thickness) thickest = std::max(thickest, half);
  pass.margin += 2.0 * thickest;
  for (auto& box : boxes)
    for (size_t c = 0; c < 3; ++c) {
      box[c] -= pass.margin;
      box[c + 3] += pass.margin;
      low[c] = std::min(low[c], box[c]);
      high[c] = std::max(high[c], box[c + 3]);
    }
  // Cells at least as large as a grown box, so that a box overlaps at most 2 x 2 x 2 cells, and
  // no more cells than a few per segment.
  const BucketGrid grid = bucket_grid(low, high, largest + 2.0 * pass.margin, n_segments);
  const double cell = grid.cell;
  const std::array<int64_t, 3> n_cells = grid.cells;
  auto cell_index = [&](const std::array<int64_t, 3>& ijk) {
    return ijk[0] + n_cells[0] * (ijk[1] + n_cells[1] * ijk[2]);
  };
  auto cell_of = [&](size_t c, double x) {
    return std::clamp<int64_t>(static_cast<int64_t>(std::floor((x - low[c]) / cell)), 0, n_cells[c] - 1);
  };
  const auto total_cells = static_cast<size_t>(n_cells[0] * n_cells[1] * n_cells[2]);
  // Counting sort of the segments into every cell their grown box overlaps.
  std::vector<int64_t> start(total_cells + 1, 0);
  std::vector<int32_t> members;
  for (int round = 0; round < 2; ++round) {
    std::vector<int64_t> fill;
    if (round == 1) {
      for (size_t k = 0; k < total_cells; ++k) start[k + 1] += start[k];
      members.resize(static_cast<size_t>(start[total_cells]));
      fill.assign(start.begin(), start.end() - 1);
    }
    for (size_t s = 0; s < n_segments; ++s) {
      std::array<int64_t, 3> from{}, to{};
      for (size_t c = 0; c < 3; ++c) {
        from[c] = cell_of(c, boxes[s][c]);
        to[c] = cell_of(c, boxes[s][c + 3]);
      }
      for (int64_t k = from[2]; k <= to[2]; ++k)
        for (int64_t j = from[1]; j <= to[1]; ++j)
          for (int64_t i = from[0]; i <= to[0]; ++i) {
            const auto index = static_cast<size_t>(cell_index({i, j, k}));
            if (round == 0)
              ++start[index + 1];
            else
              members[static_cast<size_t>(fill[index]++)] = static_cast<int32_t>(s);
          }
    }
  }
  // Candidates of each slave node: the segments of its cell whose grown box holds it.
  const std::vector<int32_t>& nodes = pass.slave->nodes;
  pass.candidate_start.assign(nodes.size() + 1, 0);
  pass.candidates.clear();
  double fastest = 0.0;
  for (size_t a = 0; a < nodes.size(); ++a) {
    const auto node = static_cast<size_t>(nodes[a]);
    const std::array<double, 3> x{position[0][node], position[1][node], position[2][node]};
    fastest = std::max(
        fastest, std::sqrt(velocity[0][node] * velocity[0][node] + velocity[1][node] * velocity[1][node] +
                           velocity[2][node] * velocity[2][node]));
    bool inside_grid = true;
    for (size_t c = 0; c < 3; ++c) inside_grid = inside_grid && x[c] >= low[c] && x[c] <= high[c];
    if (inside_grid) {
      const auto index =
          static_cast<size_t>(cell_index({cell_of(0, x[0]), cell_of(1, x[1]), cell_of(2, x[2])}));
      for (int64_t m = start[index]; m < start[index + 1]; ++m) {
        const auto s = static_cast<size_t>(members[static_cast<size_t>(m)]);
        const auto& box = boxes[s];
        if (x[0] < box[0] || x[1] < box[1] || x[2] < box[2] || x[0] > box[3] || x[1] > box[4] ||
            x[2] > box[5])
          continue;
        if (segment_has_node(segments[s], nodes[a])) continue;
        if (pass.self != nullptr && pass.self->excluded(a, static_cast<int32_t>(s))) continue;
        pass.candidates.push_back(static_cast<int32_t>(s));
      }
    }
    pass.candidate_start[a + 1] = static_cast<int64_t>(pass.candidates.size());
  }
  for (const ContactSegment& segment : segments)
    for (int32_t node : segment.nodes) {
      const auto k = static_cast<size_t>(node);
      fastest =
          std::max(fastest, std::sqrt(velocity[0][k] * velocity[0][k] + velocity[1][k] * velocity[1][k] +
                                      velocity[2][k] * velocity[2][k]));
    }
  // Until the next sort no node may close more than half the margin: relative speed <= 2 x fastest.
  int64_t interval = sort_interval;
  if (interval <= 0) {
    const double closing = 2.0 * fastest * dt;
    interval =
        closing > 0.0 ? static_cast<int64_t>(std::floor(std::min(0.5 * pass.margin / closing, 100.0))) : 100;
    interval = std::clamp<int64_t>(interval, 1, 100);
  }
  pass.next_sort_cycle = cycle + interval;
}

void ContactInterfaces::run_pass(Interface& interface, Pass& pass, double time, double dt,
                                 const std::vector<double>& mass, const NodalVectors& position,
                                 const NodalVectors& velocity, NodalVectors& force, bool forces_wanted,
                                 double* deepest, size_t* n_penetrating,
                                 std::vector<std::pair<int32_t, std::array<double, 3>>>* moves_out) {
  const ContactDefinition& definition = *interface.definition;
  const talus_contact_kind& kind = *definition.kind;
  const ContactSide& slave = *pass.slave;
  const ContactSide& master = *pass.master;
  const uint32_t n_state = kind.n_pair_state;
  BlockBuffers buffers(ld_, n_state);
  auto fail = [&](const char* stage) {
    std::ostringstream text;
    text << "t = " << time << " ms: contact " << definition.id << " (" << definition.keyword << ", kind "
         << kind.name << ") " << stage << ": "
         << (buffers.message[0] ? buffers.message : "failed without a reason");
    throw RunError(text.str());
  };
  // Fills pair i of the block with the slave node's and the segment's data.
  auto fill = [&](int32_t i, const Pair& pair) {
    const auto node = static_cast<size_t>(slave.nodes[static_cast<size_t>(pair.slave)]);
    for (size_t c = 0; c < 3; ++c) {
      buffers.slave_position[c * static_cast<size_t>(ld_) + static_cast<size_t>(i)] = position[c][node];
      buffers.slave_velocity[c * static_cast<size_t>(ld_) + static_cast<size_t>(i)] = velocity[c][node];
    }
    const auto k = static_cast<size_t>(i);
    const auto a = static_cast<size_t>(pair.slave);
    buffers.slave_mass[k] = mass[node];
    buffers.slave_bulk_modulus[k] = slave.node_bulk_modulus[a];
    buffers.slave_face_area[k] = slave.node_area[a];
    // A shell's node: the volume A d (d its max diagonal) makes the solid's K A^2 / V the shell's
    // K A / d (abi.h, slave_element_volume).
    buffers.slave_element_volume[k] = slave.node_max_diagonal[a] > 0.0
                                          ? slave.node_area[a] * slave.node_max_diagonal[a]
                                          : slave.node_element_volume[a];
    buffers.slave_thickness[k] = slave.node_half_thickness[a];
    const ContactSegment& segment = master.segments[static_cast<size_t>(pair.segment)];
    buffers.segment_n_nodes[k] = segment.n_nodes;
    for (size_t b = 0; b < 4; ++b) {
      const auto segment_node = static_cast<size_t>(segment.nodes[b]);
      for (size_t c = 0; c < 3; ++c) {
        buffers.segment_position[(3 * b + c) * static_cast<size_t>(ld_) + k] = position[c][segment_node];
        buffers.segment_velocity[(3 * b + c) * static_cast<size_t>(ld_) + k] = velocity[c][segment_node];
      }
      buffers.segment_mass[b * static_cast<size_t>(ld_) + k] = mass[segment_node];
    }
    buffers.segment_bulk_modulus[k] = segment.bulk_modulus;
    buffers.segment_area[k] = segment.area;
    buffers.segment_element_volume[k] = segment.element_volume;
    buffers.segment_max_diagonal[k] = segment.max_diagonal;
    buffers.segment_thickness[k] = segment.half_thickness;
  };

  if (pass.self != nullptr) pass.self->update_normals(slave, position);
  // Locate: every candidate pair, in blocks; keep per slave node the best one.
  const size_t n_slave = slave.nodes.size();
  std::vector<Pair> best(n_slave);
  std::vector<uint8_t> has_best(n_slave, 0);
  std::vector<Pair> chunk;
  auto locate_chunk = [&]() {
    if (chunk.empty()) return;
    const auto n = static_cast<int32_t>(chunk.size());
    for (int32_t i = 0; i < n; ++i) fill(i, chunk[static_cast<size_t>(i)]);
    const talus_contact_block block = buffers.block(n, ld_, time, dt, interface.props.data());
    if (kind.locate(&block) != TALUS_STATUS_OK) fail("locate");
    for (int32_t i = 0; i < n; ++i) {
      Pair pair = chunk[static_cast<size_t>(i)];
      const auto k = static_cast<size_t>(i);
      pair.xi = buffers.local_coordinates[k];
      pair.eta = buffers.local_coordinates[static_cast<size_t>(ld_) + k];
      pair.gap = buffers.gap[k];
      for (size_t c = 0; c < 3; ++c) pair.normal[c] = buffers.normal[c * static_cast<size_t>(ld_) + k];
      const ContactSegment& segment = master.segments[static_cast<size_t>(pair.segment)];
      const auto a = static_cast<size_t>(pair.slave);
      const bool shell = segment.max_diagonal > 0.0;  // two-sided (shell_sides.hpp)
      // In local coordinates: a node on an edge belongs to both sides. A shell's contact surface
      // reaches round its edges by the offsets (shell_sides.hpp), so that layers whose edges line
      // up, as a folded strip's do, keep their edge nodes in contact.
      constexpr double tolerance = 1e-3;
      ShellEdgeReach reach;
      if (shell) {
        std::array<std::array<double, 3>, 4> corners{};
        for (size_t b = 0; b < 4; ++b)
          for (size_t c = 0; c < 3; ++c) corners[b][c] = position[c][static_cast<size_t>(segment.nodes[b])];
        reach =
            shell_edge_reach(corners, segment.n_nodes, segment.half_thickness + slave.node_half_thickness[a]);
      }
      const bool on_segment = segment.n_nodes == 3
                                  ? pair.xi >= -tolerance - reach.xi && pair.eta >= -tolerance - reach.eta &&
                                        pair.xi + pair.eta <= 1.0 + tolerance + reach.third
                                  : std::fabs(pair.xi) <= 1.0 + tolerance + reach.xi &&
                                        std::fabs(pair.eta) <= 1.0 + tolerance + reach.eta;
      if (shell)
        pass.shell_sides.orient(pair.slave, pair.segment,
                                segment.half_thickness + slave.node_half_thickness[a], pair.gap, pair.normal);
      const double depth = shell                ? infinity
                           : segment.area > 0.0 ? segment.element_volume / segment.area
                                                : infinity;
      if (!on_segment || !std::isfinite(pair.gap) || pair.gap < -0.5 * depth) continue;
      // Single surface: only a segment that faces the node (a shell's node, or a shell segment,
      // faces both ways).
      if (pass.self != nullptr && !shell && !(slave.node_max_diagonal[a] > 0.0)) {
        const auto& node_normal = pass.self->normal(a);
        if (node_normal[0] * pair.normal[0] + node_normal[1] * pair.normal[1] +
                node_normal[2] * pair.normal[2] >=
            0.0)
          continue;
      }
      if (!has_best[a] || std::fabs(pair.gap) < std::fabs(best[a].gap)) {
        best[a] = pair;
        has_best[a] = 1;
      }
    }
    chunk.clear();
  };
  for (size_t a = 0; a < n_slave; ++a)
    for (int64_t m = pass.candidate_start[a]; m < pass.candidate_start[a + 1]; ++m) {
      chunk.push_back({static_cast<int32_t>(a), pass.candidates[static_cast<size_t>(m)], 0.0, 0.0, 0.0, {}});
      if (static_cast<int>(chunk.size()) == ld_) locate_chunk();
    }
  locate_chunk();
  pass.shell_sides.forget_unseen();

  // IGNORE = 1, 2: the first look at the pairs records how deep each node starts.
  if (interface.penetration_as_reference && pass.initial_penetration.empty()) {
    pass.initial_penetration.assign(n_slave, 0.0);
    for (size_t a = 0; a < n_slave; ++a)
      if (has_best[a]) pass.initial_penetration[a] = std::max(0.0, -best[a].gap);
  }
  if (!forces_wanted) {  // the report at t = 0, and the moves that would remove the penetrations
    for (size_t a = 0; a < n_slave; ++a)
      if (has_best[a] && best[a].gap < 0.0) {
        ++*n_penetrating;
        *deepest = std::max(*deepest, -best[a].gap);
        if (moves_out != nullptr)
          moves_out->push_back({slave.nodes[a],
                                {-best[a].gap * best[a].normal[0], -best[a].gap * best[a].normal[1],
                                 -best[a].gap * best[a].normal[2]}});
      }
    return;
  }

  // Forces of the kept pairs, in blocks, in slave-node order.
  std::vector<uint8_t> in_contact(n_slave, 0);
  std::vector<Pair> kept;
  // probe: the predictive step only (the forces are thrown away, see contact_interfaces.hpp).
  auto force_chunk = [&](bool probe) {
    if (kept.empty()) return;
    const auto n = static_cast<int32_t>(kept.size());
    for (int32_t i = 0; i < n; ++i) {
      const Pair& pair = kept[static_cast<size_t>(i)];
      const auto k = static_cast<size_t>(i);
      fill(i, pair);
      buffers.local_coordinates[k] = pair.xi;
      buffers.local_coordinates[static_cast<size_t>(ld_) + k] = pair.eta;
      buffers.gap[k] = pair.gap;
      for (size_t c = 0; c < 3; ++c) buffers.normal[c * static_cast<size_t>(ld_) + k] = pair.normal[c];
      for (uint32_t v = 0; v < n_state; ++v)
        buffers.pair_state_old[v * static_cast<size_t>(ld_) + k] =
            pass.pair_state[static_cast<size_t>(pair.slave) * n_state + v];
    }
    for (auto* array : {&buffers.slave_force, &buffers.segment_force, &buffers.contact_energy_increment,
                        &buffers.friction_energy_increment})
      std::fill(array->begin(), array->end(), 0.0);
    std::fill(buffers.stable_time_step.begin(), buffers.stable_time_step.end(), infinity);
    std::fill(buffers.in_contact.begin(), buffers.in_contact.end(), 0);
    std::copy(buffers.pair_state_old.begin(), buffers.pair_state_old.end(), buffers.pair_state_new.begin());
    const talus_contact_block block = buffers.block(n, ld_, time, dt, interface.props.data());
    if (kind.compute_forces(&block) != TALUS_STATUS_OK) fail("compute_forces");
    for (int32_t i = 0; i < n; ++i) {
      const Pair& pair = kept[static_cast<size_t>(i)];
      const auto k = static_cast<size_t>(i);
      const auto a = static_cast<size_t>(pair.slave);
      if (!buffers.in_contact[k]) continue;
      if (probe) {
        pass.predicted_step = std::min(pass.predicted_step, buffers.stable_time_step[k]);
        continue;
      }
      in_contact[a] = 1;
      const auto node = static_cast<size_t>(slave.nodes[a]);
      for (size_t c = 0; c < 3; ++c) {
        const double f = buffers.slave_force[c * static_cast<size_t>(ld_) + k];
        contact_force_[c][node] += f;
        interface.force[pass.slave_is_first ? c : c + 3] += f;
      }
      const ContactSegment& segment = master.segments[static_cast<size_t>(pair.segment)];
      for (size_t b = 0; b < static_cast<size_t>(segment.n_nodes); ++b)
        for (size_t c = 0; c < 3; ++c) {
          const double f = buffers.segment_force[(3 * b + c) * static_cast<size_t>(ld_) + k];
          contact_force_[c][static_cast<size_t>(segment.nodes[b])] += f;
          interface.force[pass.slave_is_first ? c + 3 : c] += f;
        }
      stable_time_step_ = std::min(stable_time_step_, buffers.stable_time_step[k]);
      friction_energy_ += buffers.friction_energy_increment[k];
      for (uint32_t v = 0; v < n_state; ++v)
        pass.pair_state[a * n_state + v] = buffers.pair_state_new[v * static_cast<size_t>(ld_) + k];
    }
    kept.clear();
  };
  for (size_t a = 0; a < n_slave; ++a) {
    if (!has_best[a]) continue;
    if (!pass.initial_penetration.empty()) {  // the penalty acts beyond the initial depth only
      double& reference = pass.initial_penetration[a];
      reference = std::min(reference, std::max(0.0, -best[a].gap));
      best[a].gap += reference;
    }
    kept.push_back(best[a]);
    if (static_cast<int>(kept.size()) == ld_) force_chunk(false);
  }
  force_chunk(false);
  if (pass.predict_step) {  // the pairs within the margin without a force, as if just touching
    pass.predict_step = false;
    pass.predicted_step = infinity;
    for (size_t a = 0; a < n_slave; ++a) {
      if (!has_best[a] || in_contact[a] || !(best[a].gap >= 0.0 && best[a].gap < pass.margin)) continue;
      kept.push_back(best[a]);
      kept.back().gap = -1e-9 * pass.margin;
      if (static_cast<int>(kept.size()) == ld_) force_chunk(true);
    }
    force_chunk(true);
  }
  // Nodes out of contact release their tangential state.
  for (size_t a = 0; a < n_slave; ++a)
    if (!in_contact[a])
      for (uint32_t v = 0; v < n_state; ++v)
        pass.pair_state[a * n_state + v] = kind.pair_state[v].initial_value;
  if (std::find(in_contact.begin(), in_contact.end(), 1) != in_contact.end() &&
      interface.first_contact_time < 0.0)
    interface.first_contact_time = time;
  (void)force;
}

void ContactInterfaces::apply(double time, double dt, int64_t cycle, const std::vector<double>& mass,
                              const NodalVectors& position, const NodalVectors& velocity,
                              NodalVectors& force) {
  std::swap(contact_force_, previous_contact_force_);
  for (const auto* nodes : {&contact_nodes_, &departing_nodes_})
    for (int32_t node : *nodes)
      for (size_t c = 0; c < 3; ++c) contact_force_[c][static_cast<size_t>(node)] = 0.0;
  stable_time_step_ = infinity;
  for (Interface& interface : interfaces_) {
    interface.force = {};
    const ContactDefinition& definition = *interface.definition;
    if (time < definition.birth || time > definition.death || !(dt > 0.0)) continue;
    for (Pass& pass : interface.passes) {
      if (pass.master->segments.empty() || pass.slave->nodes.empty()) continue;  // all eroded
      if (cycle >= pass.next_sort_cycle) {
        const auto start = std::chrono::steady_clock::now();
        sort(pass, position, velocity, dt, cycle, definition.sort_interval);
        search_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        pass.predict_step = true;
      }
      run_pass(interface, pass, time, dt, mass, position, velocity, force, true, nullptr, nullptr);
      stable_time_step_ = std::min(stable_time_step_, pass.predicted_step);
    }
  }
  double work = 0.0;
  for (int32_t index : contact_nodes_) {
    const auto node = static_cast<size_t>(index);
    for (size_t c = 0; c < 3; ++c) {
      force[c][node] += contact_force_[c][node];
      work += dt * velocity[c][node] * 0.5 * (previous_contact_force_[c][node] + contact_force_[c][node]);
    }
  }
  // Nodes that left every side at an erosion rebuild: the last half-step of their force, then
  // nothing behind them.
  for (int32_t index : departing_nodes_) {
    const auto node = static_cast<size_t>(index);
    for (size_t c = 0; c < 3; ++c) {
      work += dt * velocity[c][node] * 0.5 * previous_contact_force_[c][node];
      previous_contact_force_[c][node] = 0.0;
    }
  }
  departing_nodes_.clear();
  energy_ -= work;
}

std::vector<std::string> ContactInterfaces::initial_penetrations(const NodalVectors& position,
                                                                 const std::vector<double>& mass) {
  std::vector<std::string> report;
  const NodalVectors at_rest{std::vector<double>(position[0].size(), 0.0),
                             std::vector<double>(position[0].size(), 0.0),
                             std::vector<double>(position[0].size(), 0.0)};
  NodalVectors unused;
  for (Interface& interface : interfaces_) {
    double deepest = 0.0;
    size_t n_penetrating = 0;
    for (Pass& pass : interface.passes) {
      sort(pass, position, at_rest, 0.0, 0, 1);
      pass.next_sort_cycle = 0;  // sort again at the first cycle, with the velocities
      run_pass(interface, pass, 0.0, 0.0, mass, position, at_rest, unused, false, &deepest, &n_penetrating);
    }
    if (n_penetrating > 0) {
      std::ostringstream text;
      text << "contact " << interface.definition->id << " (" << interface.definition->location.to_string()
           << "): " << n_penetrating << " slave node(s) start inside a master surface, the deepest by "
           << deepest << " mm; "
           << (interface.penetration_as_reference
                   ? "taken as the reference (*CONTROL_CONTACT IGNORE): the penalty acts beyond that depth"
                   : "the penalty pushes them out from the first cycle");
      report.push_back(text.str());
    }
  }
  return report;
}

}  // namespace talus
