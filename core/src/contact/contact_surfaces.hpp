// The sides of a contact interface: master segments and slave nodes, built from the model's
// solids and shells at t = 0 (plugins/contact/README.md). Private to the solver.
//
// A part's surface is the set of exterior faces of its solid elements: the faces (4 nodes of a
// hexahedron, 3 of a tetrahedron) that belong to exactly one element of the parts chosen, with
// their nodes ordered counter-clockwise seen from outside, so that the bilinear normal
// (x1 - x0) x (x3 - x0) points out of the body. Each segment carries the stiffness data of its
// element for the penalty (LS-DYNA's f K A^2 / V): the bulk modulus K the element's material
// states for it (talus_material_properties::contact_bulk_modulus), the segment's reference area
// A and the element's reference volume V.
#pragma once

#include <talus/model.hpp>

#include <array>
#include <cstdint>
#include <set>
#include <vector>

namespace talus {

struct ContactSegment {
  std::array<int32_t, 4> nodes{};  ///< a triangle repeats its third node
  int n_nodes = 4;
  double bulk_modulus = 0.0;
  double area = 0.0;            ///< reference area of the segment
  double element_volume = 0.0;  ///< reference volume of its element
  /// A shell's mid-surface (shell_segments.hpp): its longer diagonal (> 0 marks a shell segment,
  /// two-sided) and half its contact thickness, the offset of the contact surface on either side.
  double max_diagonal = 0.0;
  double half_thickness = 0.0;
};

struct ContactSide {
  std::vector<ContactSegment> segments;
  std::vector<int32_t> nodes;  ///< distinct nodes, ascending
  /// Per node of `nodes`: the stiffness data of one segment it belongs to (0 for a node set's
  /// nodes that lie on no segment).
  std::vector<double> node_bulk_modulus, node_area, node_element_volume;
  /// Per node of `nodes`: of that segment too, its max diagonal and half thickness (0 for solids).
  std::vector<double> node_max_diagonal, node_half_thickness;
  /// A segment set's side (SSTYP 0): per segment, the element it was taken from, so that an
  /// erosion rebuilds the side only when one of them is deleted (contact_erosion.cpp). A face of
  /// two solids names the first in model order. Empty for the other sides.
  struct SegmentSource {
    bool shell = false;  ///< a shell's id, else a solid's
    int64_t element_id = 0;
  };
  std::vector<SegmentSource> segment_sources;
};

/// Elements deleted by erosion, by family (contact_erosion.cpp): a solid and a shell may have the
/// same id, so they are told apart by their part (a part is all solids or all shells).
struct DeletedElements {
  std::set<int64_t> solids, shells;  ///< element ids
};

/// The side a contact card names (LS-DYNA's SSTYP/MSTYP codes): 2 (part set), 3 (part), 5 (all
/// parts) give the exterior faces of those parts' solids and their shells (shell_segments.hpp);
/// 1 (shell element set, *SET_SHELL) gives those shells only; 0 (*SET_SEGMENT) its segments, each
/// a face of a solid or a shell; 4 (node set, slave side only) gives nodes only, each with half
/// the contact thickness of a shell it is on (node_set_half_thickness in shell_segments.hpp).
/// Throws InputError at the card for a set or part that does not exist or has no solids or shells,
/// and for a shell set that is empty or names an element that is not a shell.
/// `deleted` (or null): solids and shells left out, as eroded; the faces the solids shared with
/// the others become exterior (contact_erosion.cpp). A side left empty by them is no error.
ContactSide build_contact_side(const Model& model, const ContactDefinition& contact, bool slave,
                               const DeletedElements* deleted = nullptr);

/// The bulk modulus of a material for the penalty stiffness, as its kind states it
/// (talus_material_properties::contact_bulk_modulus). Throws InputError at `where` when the kind
/// states none (0).
double contact_bulk_modulus(const MaterialDefinition& material, const SourceLocation& where);

}  // namespace talus
