// Penalty contact interfaces in the explicit loop: the core's side of talus.contact.v1 (see
// sdk/include/talus/abi.h and plugins/contact/README.md). Private to the solver.
//
// Each cycle at t(n+1), after the element forces and before the rigid walls:
//   search   every `sort interval` cycles, the master segments are bucket-sorted into a uniform
//            grid of cells at least as large as the largest segment plus a margin (half the
//            largest segment size); each slave node takes as candidates the segments whose
//            box, grown by the margin, holds it: the cost is linear in the number of nodes. The
//            interval is BSORT, or (0) the number of cycles in which the fastest contact node
//            moves less than half the margin, at most 100;
//   locate   the kind projects every slave node onto its candidates; the core keeps, per node,
//            the candidate whose projection lies on the segment with the smallest |gap|, among
//            those with the node less than half the element's depth (V / A) behind it;
//   forces   the kind returns the forces of the kept pairs; the core adds them to the nodal
//            force in the pairs' order (deterministic), keeps the pair state of the nodes in
//            contact (the others restart from the initial state), and takes the smallest
//            stable step;
//   predict  at each sort, the kind is also asked for the stable step of the kept pairs within
//            the margin that carry no force yet (as if just touching; their forces are thrown
//            away): until the next sort the step is at most that, so a stiff pair (steel under
//            foam) limits the step before its first force, not one cycle after it. No node can
//            come from beyond the margin into contact before the next sort (see search).
// Two-way kinds (TALUS_CONTACT_TWO_WAY) run both sides in turn as the slave side.
//
// Energy: the contact energy is the work the nodes do on the contact (stored in the penalty
// springs, dissipated by damping and friction), E_c += -dt sum v(n+1/2) . (f_c(n) + f_c(n+1)) / 2,
// the trapezoidal rule the loads use; it enters the energy balance as its own term. The friction
// part the kind reports is summed apart, for the summary.
#pragma once

#include <talus/model.hpp>

#include "contact_surfaces.hpp"
#include "self_contact.hpp"
#include "shell_sides.hpp"
#include "tied_contacts.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace talus {

struct ErosionEvent;

class ContactInterfaces {
 public:
  using NodalVectors = std::array<std::vector<double>, 3>;

  /// Builds the sides of every interface; throws InputError at the card for a side that cannot
  /// be built.
  /// `tie_points`: those of the tied cards (tie_points.hpp), found here when null; tie points
  /// whose slave node is a rigid-body member (`rigid_member`) are the bodies' (rigid_bodies.hpp).
  ContactInterfaces(const Model& model, int block_length, const std::vector<TiePoint>* tie_points = nullptr,
                    const std::vector<uint8_t>& rigid_member = {});

  bool empty() const { return interfaces_.empty() && tied_.empty(); }
  size_t size() const { return interfaces_.size(); }
  int64_t id(size_t k) const { return interfaces_[k].definition->id; }

  /// Adds the contact forces at t(n+1) = time to `force`; `velocity` is v(n+1/2).
  /// Throws RunError when a kind fails.
  void apply(double time, double dt, int64_t cycle, const std::vector<double>& mass,
             const NodalVectors& position, const NodalVectors& velocity, NodalVectors& force);

  /// Tied interfaces (*CONTACT_TIED_...): the kinematic constraint on the accelerations, once
  /// a = f / m is known (tied_contacts.hpp). They are not among the interfaces counted by size().
  void constrain_tied(const std::vector<double>& mass, NodalVectors& velocity, NodalVectors& acceleration) {
    if (!tied_.empty()) tied_.constrain(mass, velocity, acceleration);
  }

  /// The smallest stable step the kinds asked for at the last apply (+inf: none).
  double stable_time_step() const { return stable_time_step_; }
  /// Work the nodes did on all contacts since the start (energy stored and dissipated).
  double energy() const { return energy_; }
  /// Of which the kinds report as dissipated by friction.
  double friction_energy() const { return friction_energy_; }
  /// Interface k at the last apply: forces on its slave nodes (fx, fy, fz), then on its master
  /// nodes, summed (for a two-way interface, sides as the card names them).
  std::array<double, 6> interface_force(size_t k) const { return interfaces_[k].force; }
  /// The first time interface k carried a force, or -1.
  double first_contact_time(size_t k) const { return interfaces_[k].first_contact_time; }
  /// Wall-clock seconds spent in the bucket sorts so far (for the search-scaling benchmark).
  double search_seconds() const { return search_seconds_; }
  /// Slave nodes found behind a master segment at t = 0: "interface id: n nodes, deepest d".
  std::vector<std::string> initial_penetrations(const NodalVectors& position,
                                                const std::vector<double>& mass);
  /// Erosion (contact_erosion.cpp): the solids and shells deleted since the last call (the events
  /// from `erosions`' first unseen one on) leave the surfaces, and the faces the solids shared with
  /// the remaining solids join them. Call once per step, immediately before apply, which counts the
  /// last half-step of work of the nodes that left every side and then forgets them.
  void follow_erosion(const std::vector<ErosionEvent>& erosions);
  /// *CONTROL_CONTACT IGNORE = 0 (initial_penetration_removal.hpp): moves the slave nodes that
  /// start behind a master segment onto it in `position`, interface by interface and pass by
  /// pass, except those `fixed_shape` marks; returns a line per interface that moved nodes.
  std::vector<std::string> remove_initial_penetrations(NodalVectors& position,
                                                       const std::vector<uint8_t>& fixed_shape);

 private:
  struct Pass {  // one direction of an interface: slave nodes against master segments
    const ContactSide* slave = nullptr;
    const ContactSide* master = nullptr;
    bool slave_is_first = true;            // the card's slave side
    std::vector<double> pair_state;        // n_pair_state per slave node
    std::vector<int64_t> candidate_start;  // CSR, per slave node
    std::vector<int32_t> candidates;       // master segment indices
    int64_t next_sort_cycle = 0;
    double margin = 0.0;
    SelfContactTopology* self = nullptr;  // single surface: the side against itself
    /// *CONTROL_CONTACT IGNORE = 1, 2: per slave node, the depth it started inside its segment;
    /// the penalty acts on the penetration beyond it, and the depth shrinks as the node backs out.
    std::vector<double> initial_penetration;
    ShellSides shell_sides;  // the side of each shell segment its slave nodes are on
    /// Predictive step (contact_step_prediction in run_pass): set at each sort from the pairs
    /// within the margin that carry no force yet; holds until the next sort.
    bool predict_step = false;
    double predicted_step = std::numeric_limits<double>::infinity();
  };
  struct Interface {
    const ContactDefinition* definition = nullptr;
    ContactSide first, second;  // SSID and MSID sides
    std::vector<Pass> passes;
    std::array<double, 6> force{};
    double first_contact_time = -1.0;
    SelfContactTopology self_topology;      // single surface only
    std::vector<double> props;              // the card's, with *CONTROL_CONTACT SLSFAC applied
    bool penetration_as_reference = false;  // IGNORE = 1, 2 (_MPP card, else *CONTROL_CONTACT)
  };
  void sort(Pass& pass, const NodalVectors& position, const NodalVectors& velocity, double dt, int64_t cycle,
            int64_t sort_interval);
  void run_pass(Interface& interface, Pass& pass, double time, double dt, const std::vector<double>& mass,
                const NodalVectors& position, const NodalVectors& velocity, NodalVectors& force,
                bool forces_wanted, double* deepest, size_t* n_penetrating,
                std::vector<std::pair<int32_t, std::array<double, 3>>>* moves_out = nullptr);

  /// Builds the part and shell-set sides of `interface` again without the deleted solids and
  /// shells, if a side covers one of `eroded_parts` (the parts that lost elements this cycle) or,
  /// a shell set, one of `eroded_now.shells`; returns whether it did.
  bool rebuild_sides(Interface& interface, const std::set<int64_t>& eroded_parts,
                     const DeletedElements& eroded_now);
  /// Every node of every side (slave nodes and segment nodes), ascending and distinct.
  std::vector<int32_t> side_nodes() const;

  std::vector<Interface> interfaces_;
  TiedContacts tied_;
  int ld_ = 128;
  double stable_time_step_ = 0.0;
  double energy_ = 0.0, friction_energy_ = 0.0;
  double search_seconds_ = 0.0;
  std::vector<int32_t> contact_nodes_;    // every node of every side, ascending
  std::vector<int32_t> departing_nodes_;  // left every side at the last erosion rebuild
  NodalVectors contact_force_;            // per model node: the contact force of this apply
  NodalVectors previous_contact_force_;   // and of the previous one
  const Model* model_ = nullptr;
  size_t erosions_seen_ = 0;
  DeletedElements deleted_;  // ids of the eroded solids and shells
};

}  // namespace talus
