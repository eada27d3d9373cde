// Removal of initial penetrations (contact issue, item 2; plugins/contact/README.md, "Initial
// penetrations"). Private to the core.
//
// *CONTROL_CONTACT IGNORE = 0 (LS-DYNA's default; the _MPP card's IGNORE = 0 defers to it): the
// slave nodes that start behind a master segment, by its contact surface (thickness offsets
// included), are moved onto that surface along the segment's normal, in the reference geometry,
// before anything is built from it: the run starts stress-free with them on the surface.
// Interfaces are taken in deck order and each one's passes in turn (two-way: the second side's
// nodes against the first side's segments, on the geometry the first pass left), so a node
// behind two surfaces ends on the last one's. Not moved, because their shape or place is the
// deck's: nodes of rigid bodies (*MAT_RIGID parts, nodal rigid bodies, extra nodes), nodes under
// *BOUNDARY_SPC or a prescribed motion. Those stay where they are, and the penalty pushes them
// out from the first cycle, as the run's initial-penetration warning says. IGNORE = 1, 2 keep
// every start as the reference depth instead (contact_interfaces.hpp).
#pragma once

#include <talus/model.hpp>

#include <string>
#include <vector>

namespace talus {

/// Moves the penetrating slave nodes of the IGNORE = 0 interfaces onto their master surfaces in
/// model.nodes.reference (see above); returns a line per interface that moved nodes ("contact
/// id (file:line): n slave node(s) moved onto the master surface, the farthest by d mm"), for
/// the model's warnings. Throws InputError where a contact side cannot be built.
std::vector<std::string> remove_initial_penetrations(Model& model);

}  // namespace talus
