// The tie points of the tied contacts (*CONTACT_TIED_NODES_TO_SURFACE, _SURFACE_TO_SURFACE): for
// every slave node, the master segment it is tied to and its weights there, found once in the
// reference geometry, and the checks of what a tie may join. Private to the solver.
//
// Search: the master segments of a card are bucket-sorted into a uniform grid of cells as large
// as the largest segment grown by the tie tolerance (and the offsets on shells); each slave node looks at the
// segments of its own cell only, so the cost is linear in the number of nodes (not slave nodes x segments). A
// node is tied to the segment it projects inside of, with |gap| at most 5 % of the segment's size
// (sqrt of its area), the nearest one; equal distances keep the lower segment (deterministic).
// On a shell segment the gap may also be up to the offsets (the shell's contact half thickness
// plus the slave node's, if it is on a shell): a solid face resting on a shell's face, or a
// shell on a shell, ties at the offset it has.
//
// Refused (InputError at the card, naming the node): a slave node under *BOUNDARY_SPC in a
// direction its master face's nodes are not all held in (the tie moves it with its face; a
// symmetry plane through the joint, held on both sides, is fine), or under a prescribed motion;
// a master node under a prescribed motion;
// a node that is a slave of two ties, or the slave of one tie and a master of another (chained
// ties: LS-DYNA resolves them in an order of its own; Talus asks for one tie per node). Both
// cards are named. Rigid-body nodes are checked where the bodies are built (rigid_bodies.cpp):
// a slave on a rigid master joins the body, a rigid slave is refused.
#pragma once

#include <talus/model.hpp>

#include "contact_surfaces.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace talus {

struct TiePoint {
  int32_t slave = 0;
  std::array<int32_t, 4> nodes{};  ///< the master segment's nodes
  std::array<double, 4> weights{};
  int n_nodes = 4;
  const ContactDefinition* card = nullptr;
};

/// Whether a contact card is a tied one (told by its keyword: the ABI has no flag for them).
bool is_tied_contact(const ContactDefinition& definition);

/// The tie points of one card's sides (bucket search, see above).
std::vector<TiePoint> find_tie_points(const Model& model, const ContactDefinition& card,
                                      const ContactSide& slave, const ContactSide& master);

/// The tie points of every tied card, in card order, checked (see above). Throws InputError.
std::vector<TiePoint> find_all_tie_points(const Model& model);

}  // namespace talus
