// Shells as contact segments (plugins/contact/README.md, "Shells"). Private to the solver.
//
// Every shell element of the chosen parts (or of a shell set, or named by a segment set) is one
// segment: its mid-surface (N1 N2 N3 N4, a triangle when N3 = N4), two-sided, with the contact
// surface offset by half the contact thickness on either side. The contact thickness is LS-DYNA's for
// automatic contacts: the shell's own thickness (the mean of its nodal thicknesses, *SECTION_SHELL T1..T4 or
// *ELEMENT_SHELL_THICKNESS THIC1..THIC4, as the element computes with them) times SFST (SFMT on
// the master side), or SST (MST) where given (> 0), which replaces it. The stiffness data is the
// shell's (k = f K A / max diagonal, docs/domain.md): K the bulk modulus of its material, A its
// reference area, the longer of its two diagonals; its element volume is 0.
#pragma once

#include "contact_surfaces.hpp"

#include <talus/model.hpp>

#include <cstdint>
#include <set>
#include <vector>

namespace talus {

/// The contact thickness of one side: SST (or MST) where > 0, else SFST (SFMT) times the shell's.
struct ShellContactThickness {
  double given = 0.0;  ///< SST / MST; 0: the shell's own
  double scale = 1.0;  ///< SFST / SFMT
};

/// The segment of one shell (above). Returns false, leaving `segment` as it was, when the shell's
/// part or section is not in the model (skipped as unsupported; the element's reader reports it).
/// Throws InputError at the element for a shell without thickness.
bool make_shell_segment(const Model& model, const ContactDefinition& contact, const ElementDefinition& shell,
                        const ShellContactThickness& thickness, ContactSegment& segment);

/// Appends a segment for every shell of `parts` (see above) to `segments`, but for the shells in
/// `deleted_shells` (element ids, or null: none), eroded (contact_erosion.cpp).
/// Throws InputError at the element for a shell without thickness.
void add_shell_segments(const Model& model, const ContactDefinition& contact, const std::set<int64_t>& parts,
                        const ShellContactThickness& thickness, std::vector<ContactSegment>& segments,
                        const std::set<int64_t>* deleted_shells = nullptr);

/// A node-set slave side (SSTYP 4): per node of `nodes` (model node indices, ascending), half its contact
/// thickness: for a node on a shell, SST / 2 where SST > 0 (it replaces the shells'), else half of
/// SFST times the thickness of the first shell, in model order, the node belongs to; 0 for a node
/// on no shell, SST or not (LS-DYNA's SST applies to shell contact only).
std::vector<double> node_set_half_thickness(const Model& model, const std::vector<int32_t>& nodes,
                                            const ShellContactThickness& thickness);

}  // namespace talus
