// Contact with eroding solids and shells (contact issue, item 6; plugins/contact/README.md,
// "Erosion"): when solids or shells are deleted, the sides built from parts and shell sets are
// built again without them, so the faces the deleted solids shared with the remaining ones,
// exterior now, join the surfaces, and the deleted elements' own faces (a deleted shell's
// segment) leave. Each slave node keeps its pair state (and its IGNORE reference depth) across
// the rebuild; a node new to a side starts from the initial state. The search sorts again at the
// next cycle.
//
// A segment set's side (SSTYP 0) is rebuilt when an element one of its segments was taken from
// (ContactSide::segment_sources) is deleted: that segment leaves, the others stay. A face the
// deleted solid shared with a remaining one (a segment listed on an inside face) stays, as the
// remaining solid's face, turned out of it. Node sets (SSTYP 4) are not rebuilt: they are nodes.
// A rebuild goes through every solid and shell of the model, once per cycle with deletions.
#include "contact_interfaces.hpp"

#include <talus/solver.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace talus {
namespace {

/// Per node of `side`, n values from `values`; a node new to the side gets `initial`.
std::vector<double> carried_over(const std::vector<int32_t>& old_nodes, const std::vector<double>& values,
                                 size_t n, const std::vector<int32_t>& new_nodes,
                                 const std::vector<double>& initial) {
  std::vector<double> result;
  result.reserve(n * new_nodes.size());
  for (int32_t node : new_nodes) {
    const auto found = std::lower_bound(old_nodes.begin(), old_nodes.end(), node);
    if (found != old_nodes.end() && *found == node && values.size() >= n * old_nodes.size()) {
      const auto k = static_cast<size_t>(found - old_nodes.begin());
      result.insert(result.end(), values.begin() + static_cast<std::ptrdiff_t>(n * k),
                    values.begin() + static_cast<std::ptrdiff_t>(n * (k + 1)));
    } else {
      result.insert(result.end(), initial.begin(), initial.end());
    }
  }
  return result;
}

}  // namespace

void ContactInterfaces::follow_erosion(const std::vector<ErosionEvent>& erosions) {
  if (erosions.size() <= erosions_seen_) return;
  // An event names an element id and its part; solid and shell ids may be the same number, so an
  // event is a solid's when a solid of that id is in that part, else a shell's (a part is all
  // solids or all shells). Looked up only when there is something to look up.
  std::map<int64_t, int64_t> part_of_solid, part_of_shell;
  for (const ElementDefinition& element : model_->solids) part_of_solid.emplace(element.id, element.part_id);
  for (const ElementDefinition& element : model_->shells) part_of_shell.emplace(element.id, element.part_id);
  std::set<int64_t> eroded_parts;  // the parts that lost solids or shells since the last call
  DeletedElements eroded_now;      // and those elements
  for (size_t k = erosions_seen_; k < erosions.size(); ++k) {
    const ErosionEvent& event = erosions[k];
    const auto solid = part_of_solid.find(event.element_id);
    const auto shell = part_of_shell.find(event.element_id);
    if (solid != part_of_solid.end() && solid->second == event.part_id) {
      if (deleted_.solids.insert(event.element_id).second) {
        eroded_now.solids.insert(event.element_id);
        eroded_parts.insert(event.part_id);
      }
    } else if (shell != part_of_shell.end() && shell->second == event.part_id) {
      if (deleted_.shells.insert(event.element_id).second) {
        eroded_now.shells.insert(event.element_id);
        eroded_parts.insert(event.part_id);
      }
    }  // else a beam or discrete element: on no contact surface
  }
  erosions_seen_ = erosions.size();
  if (eroded_parts.empty()) return;
  bool changed = false;
  // Only the interfaces whose parts lost elements are rebuilt: a rebuild renumbers the segments
  // and so forgets the shell sides held per segment (shell_sides.hpp), which an interface
  // elsewhere in the model must keep.
  for (Interface& interface : interfaces_)
    changed = rebuild_sides(interface, eroded_parts, eroded_now) || changed;
  if (!changed) return;
  std::vector<int32_t> nodes = side_nodes();
  // A node that leaves every surface carries no contact force from now on; apply still counts
  // the last half-step of its work, (f(n) + 0) / 2 over this step, and then clears it, so that a
  // node that joins again starts with none behind it (the trapezoidal work uses the previous
  // force).
  for (int32_t node : contact_nodes_)
    if (!std::binary_search(nodes.begin(), nodes.end(), node)) departing_nodes_.push_back(node);
  departing_nodes_.erase(
      std::remove_if(departing_nodes_.begin(), departing_nodes_.end(),
                     [&](int32_t node) { return std::binary_search(nodes.begin(), nodes.end(), node); }),
      departing_nodes_.end());
  contact_nodes_ = std::move(nodes);
}

bool ContactInterfaces::rebuild_sides(Interface& interface, const std::set<int64_t>& eroded_parts,
                                      const DeletedElements& eroded_now) {
  const ContactDefinition& definition = *interface.definition;
  const talus_contact_kind& kind = *definition.kind;
  // Sides built from elements: segment sets (0), shell sets (1), part sets (2), parts (3), all parts (5).
  const auto from_elements = [](int type) { return type != 4; };
  const auto covers_eroded_part = [&](int type, int64_t id, const ContactSide& side) {
    if (type == 5) return true;
    if (type == 0) {  // a segment set: an element one of its segments was taken from went
      for (const ContactSide::SegmentSource& source : side.segment_sources)
        if ((source.shell ? eroded_now.shells : eroded_now.solids).count(source.element_id) > 0) return true;
      return false;
    }
    if (type == 3) return eroded_parts.count(id) > 0;
    if (type == 1) {  // a shell set: one of its shells went
      const auto set = model_->shell_sets.find(id);
      if (set == model_->shell_sets.end()) return false;
      for (int64_t shell : set->second.element_ids)
        if (eroded_now.shells.count(shell) > 0) return true;
      return false;
    }
    if (type != 2) return false;
    for (int64_t part : model_->part_set(id, definition.location).part_ids)
      if (eroded_parts.count(part) > 0) return true;
    return false;
  };
  const bool self = (kind.flags & TALUS_CONTACT_SELF) != 0;
  if (!covers_eroded_part(definition.slave_type, definition.slave_id, interface.first) &&
      !covers_eroded_part(definition.master_type, definition.master_id, interface.second))
    return false;
  // The slave nodes of each pass before the rebuild, to carry their state over.
  std::vector<std::vector<int32_t>> old_slave_nodes;
  for (const Pass& pass : interface.passes) old_slave_nodes.push_back(pass.slave->nodes);
  if (from_elements(definition.slave_type))
    interface.first = build_contact_side(*model_, definition, true, &deleted_);
  if (from_elements(definition.master_type))
    interface.second = build_contact_side(*model_, definition, false, &deleted_);
  if (self) interface.self_topology = SelfContactTopology(interface.first);
  std::vector<double> initial(kind.n_pair_state);
  for (uint32_t v = 0; v < kind.n_pair_state; ++v) initial[v] = kind.pair_state[v].initial_value;
  for (size_t p = 0; p < interface.passes.size(); ++p) {
    Pass& pass = interface.passes[p];
    pass.pair_state =
        carried_over(old_slave_nodes[p], pass.pair_state, kind.n_pair_state, pass.slave->nodes, initial);
    if (!pass.initial_penetration.empty())
      pass.initial_penetration =
          carried_over(old_slave_nodes[p], pass.initial_penetration, 1, pass.slave->nodes, {0.0});
    pass.candidates.clear();
    pass.candidate_start.assign(pass.slave->nodes.size() + 1, 0);
    pass.next_sort_cycle = 0;         // sort at the next cycle
    pass.shell_sides = ShellSides{};  // held per segment index, which the rebuild renumbers
  }
  return true;
}

}  // namespace talus
