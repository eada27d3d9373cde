// Exterior faces of solids, and shells, as contact segments (see contact_surfaces.hpp).
#include "contact_surfaces.hpp"
#include "../solver/solid_connectivity.hpp"
#include "segment_orientation.hpp"
#include "shell_segments.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace talus {
namespace {

using Vector = std::array<double, 3>;

// Outward faces of a hexahedron (LS-DYNA node order: 1-4 bottom, 5-8 top, right-handed) and a
// tetrahedron, counter-clockwise seen from outside.
constexpr int hexahedron_faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
constexpr int tetrahedron_faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

Vector reference_position(const Model& model, int32_t node) {
  const auto k = static_cast<size_t>(node);
  return {model.nodes.reference[0][k], model.nodes.reference[1][k], model.nodes.reference[2][k]};
}

/// Area vector of a face, (x2 - x0) x (x3 - x1) / 2 (exact for a planar quadrilateral).
Vector area_vector(const Model& model, const std::array<int32_t, 4>& nodes) {
  const Vector a = reference_position(model, nodes[0]), b = reference_position(model, nodes[1]),
               c = reference_position(model, nodes[2]), d = reference_position(model, nodes[3]);
  const Vector p{c[0] - a[0], c[1] - a[1], c[2] - a[2]}, q{d[0] - b[0], d[1] - b[1], d[2] - b[2]};
  return {0.5 * (p[1] * q[2] - p[2] * q[1]), 0.5 * (p[2] * q[0] - p[0] * q[2]),
          0.5 * (p[0] * q[1] - p[1] * q[0])};
}

double length(const Vector& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

std::set<int64_t> chosen_parts(const Model& model, const ContactDefinition& contact, int64_t id, int type) {
  std::set<int64_t> parts;
  if (type == 5 || type == 0) {  // every part (a segment set's faces are looked up among them)
    for (const auto& [part_id, part] : model.parts) parts.insert(part_id);
  } else if (type == 3) {
    if (!model.parts.count(id))
      throw InputError(contact.location,
                       contact.keyword + ": part " + std::to_string(id) + " is not defined");
    parts.insert(id);
  } else {
    for (int64_t part : model.part_set(id, contact.location).part_ids) parts.insert(part);
  }
  return parts;
}

/// A shell's nodes as a face key: sorted, a triangle's repeated node as -1.
std::array<int32_t, 4> shell_key(const Model& model, const ElementDefinition& shell) {
  std::array<int32_t, 4> key{};
  for (size_t a = 0; a < 4; ++a)
    key[a] = model.nodes.index(a < shell.node_ids.size() ? shell.node_ids[a] : shell.node_ids.back(),
                               shell.location);
  if (key[2] == key[3]) key[3] = -1;
  std::sort(key.begin(), key.end());
  return key;
}

}  // namespace

double contact_bulk_modulus(const MaterialDefinition& material, const SourceLocation& where) {
  const double modulus = material.properties().contact_bulk_modulus;
  if (modulus > 0.0) return modulus;
  const bool before_abi_1_4 = material.kind->properties == nullptr;
  throw InputError(where,
                   "contact: material " + std::to_string(material.id) + " (" + material.keyword + ", kind '" +
                       material.kind->name + "') states no bulk modulus for the penalty stiffness" +
                       (before_abi_1_4 ? " (its plugin was built against ABI 1.3 or older, where a material "
                                         "gives it by a parameter K or BULK, or E and nu)"
                                       : ""));
}

ContactSide build_contact_side(const Model& model, const ContactDefinition& contact, bool slave,
                               const DeletedElements* deleted) {
  const int64_t id = slave ? contact.slave_id : contact.master_id;
  const int type = slave ? contact.slave_type : contact.master_type;
  const ShellContactThickness thickness =
      slave ? ShellContactThickness{contact.slave_shell_thickness, contact.slave_thickness_scale}
            : ShellContactThickness{contact.master_shell_thickness, contact.master_thickness_scale};
  ContactSide side;
  if (type == 4) {  // a node set: nodes only, with the thickness of a shell they are on
    for (int64_t node : model.node_set(id, contact.location).node_ids)
      side.nodes.push_back(model.nodes.index(node, contact.location));
    std::sort(side.nodes.begin(), side.nodes.end());
    side.nodes.erase(std::unique(side.nodes.begin(), side.nodes.end()), side.nodes.end());
    side.node_bulk_modulus.assign(side.nodes.size(), 0.0);
    side.node_area.assign(side.nodes.size(), 0.0);
    side.node_element_volume.assign(side.nodes.size(), 0.0);
    side.node_max_diagonal.assign(side.nodes.size(), 0.0);
    side.node_half_thickness = node_set_half_thickness(model, side.nodes, thickness);
    return side;
  }
  // A shell set names shells, no parts: no solid faces.
  const std::set<int64_t> parts = type == 1 ? std::set<int64_t>{} : chosen_parts(model, contact, id, type);
  // Every face of the chosen solids, keyed by its sorted nodes: a key seen once is exterior.
  std::map<std::array<int32_t, 4>, std::pair<int, ContactSegment>> faces;
  std::map<std::array<int32_t, 4>, int64_t> solid_of_face;  // the first solid with that face
  std::set<std::array<int32_t, 4>> eroded_faces;            // faces of the deleted solids
  for (const ElementDefinition& element : model.solids) {
    if (!parts.count(element.part_id)) continue;
    const bool eroded = deleted != nullptr && deleted->solids.count(element.id) > 0;
    if (eroded && type != 0) continue;
    const auto part = model.parts.find(element.part_id);
    if (part == model.parts.end()) continue;  // skipped as unsupported
    std::vector<int32_t> nodes;
    for (int64_t node_id : element.node_ids) nodes.push_back(model.nodes.index(node_id, element.location));
    // Tetrahedra as the solver reads them (N1 N2 N3 N4 N4 N4 N4 N4), or in the collapsed-hex
    // form N1 N2 N3 N3 N4 N4 N4 N4.
    const bool solver_tetrahedron = is_tetrahedron_record(element.node_ids);
    const bool tetrahedron =
        solver_tetrahedron || (nodes.size() == 8 && nodes[3] == nodes[2] && nodes[4] == nodes[7]);
    if (!tetrahedron && nodes.size() != 8)
      throw InputError(element.location, contact.keyword + ": element " + std::to_string(element.id) +
                                             " is neither a hexahedron nor a tetrahedron");
    const double bulk_modulus =
        contact_bulk_modulus(model.materials.at(part->second.material_id), part->second.location);
    std::vector<std::array<int32_t, 4>> element_faces;
    if (tetrahedron) {
      const int32_t tet[4] = {nodes[0], nodes[1], nodes[2], solver_tetrahedron ? nodes[3] : nodes[4]};
      for (const auto& face : tetrahedron_faces)
        element_faces.push_back({tet[face[0]], tet[face[1]], tet[face[2]], tet[face[2]]});
    } else {
      for (const auto& face : hexahedron_faces)
        element_faces.push_back({nodes[static_cast<size_t>(face[0])], nodes[static_cast<size_t>(face[1])],
                                 nodes[static_cast<size_t>(face[2])], nodes[static_cast<size_t>(face[3])]});
    }
    if (eroded) {  // a segment set's segment on it leaves with it (below)
      for (std::array<int32_t, 4> key : element_faces) {
        if (key[2] == key[3]) key[3] = -1;
        std::sort(key.begin(), key.end());
        eroded_faces.insert(key);
      }
      continue;
    }
    // Volume by the divergence theorem over the faces: V = sum (centroid . area vector) / 3.
    double volume = 0.0;
    for (const auto& face : element_faces) {
      const Vector area = area_vector(model, face);
      Vector centroid{};
      for (int32_t node : face)
        for (size_t c = 0; c < 3; ++c) centroid[c] += 0.25 * reference_position(model, node)[c];
      volume += (centroid[0] * area[0] + centroid[1] * area[1] + centroid[2] * area[2]) / 3.0;
    }
    for (const auto& face : element_faces) {
      ContactSegment segment;
      segment.nodes = face;
      segment.n_nodes = face[2] == face[3] ? 3 : 4;
      segment.bulk_modulus = bulk_modulus;
      segment.area = length(area_vector(model, face));
      segment.element_volume = volume;
      std::array<int32_t, 4> key = face;
      if (segment.n_nodes == 3) key[3] = -1;
      std::sort(key.begin(), key.end());
      auto [entry, inserted] = faces.try_emplace(key, 0, segment);
      ++entry->second.first;
      solid_of_face.try_emplace(key, element.id);
    }
  }
  std::vector<ContactSegment> chosen;
  std::map<std::array<int32_t, 4>, size_t> shell_of_key;  // a segment set's shells, found when needed
  if (type == 0) {
    // *SET_SEGMENT: each segment with the stiffness data of the solid face it is, turned to face
    // out of its element (segment_orientation.hpp), or else the shell whose nodes it has. A
    // segment that is both (a shell laid on a solid's face) is taken as the solid's face: its
    // orientation and stiffness are the solid's, and a one-sided face is what a surface on a solid
    // means.
    const auto set = model.segment_sets.find(id);
    if (set == model.segment_sets.end())
      throw InputError(contact.location,
                       contact.keyword + ": segment set " + std::to_string(id) + " is not defined");
    for (const auto& nodes : set->second.segments) {
      std::array<int32_t, 4> face{};
      for (size_t a = 0; a < 4; ++a) face[a] = model.nodes.index(nodes[a], set->second.location);
      std::array<int32_t, 4> key = face;
      if (face[2] == face[3]) key[3] = -1;
      std::sort(key.begin(), key.end());
      const auto found = faces.find(key);
      if (found != faces.end()) {  // a face of a solid, even where it is a shell's nodes as well
        if (thickness.given > 0.0)
          throw InputError(contact.location, contact.keyword + ": " + (slave ? "SST" : "MST") +
                                                 " (a contact thickness) is applied to shell segments only, "
                                                 "and the side (id " +
                                                 std::to_string(id) + ") has faces of solids");
        ContactSegment segment = found->second.second;
        segment.nodes = oriented_segment(face, segment.nodes, found->second.first);  // out of its element
        chosen.push_back(segment);
        side.segment_sources.push_back({false, solid_of_face.at(key)});
        continue;
      }
      // A face only of deleted solids: it left with them (a face they shared with a remaining
      // solid was found above, as that one's, turned out of it).
      if (eroded_faces.count(key)) continue;
      // A shell's mid-surface, whatever order and corner the segment starts from: the shell's
      // segment (two-sided, so the order does not matter), with this side's contact thickness.
      if (shell_of_key.empty())
        for (size_t k = 0; k < model.shells.size(); ++k)
          shell_of_key.try_emplace(shell_key(model, model.shells[k]), k);
      const auto shell = shell_of_key.find(key);
      if (shell != shell_of_key.end() && deleted != nullptr &&
          deleted->shells.count(model.shells[shell->second].id))
        continue;  // eroded
      ContactSegment segment;
      if (shell == shell_of_key.end() ||
          !make_shell_segment(model, contact, model.shells[shell->second], thickness, segment))
        throw InputError(set->second.location,
                         "*SET_SEGMENT " + std::to_string(id) + ": segment " + std::to_string(nodes[0]) +
                             " " + std::to_string(nodes[1]) + " " + std::to_string(nodes[2]) + " " +
                             std::to_string(nodes[3]) + " is neither a face of a solid element nor a shell");
      chosen.push_back(segment);
      side.segment_sources.push_back({true, model.shells[shell->second].id});
    }
  } else if (type == 1) {
    // *SET_SHELL: those shells only, each checked to be one.
    const auto set = model.shell_sets.find(id);
    if (set == model.shell_sets.end())
      throw InputError(contact.location, contact.keyword + ": " + (slave ? "SSTYP" : "MSTYP") +
                                             " 1: shell set " + std::to_string(id) +
                                             " is not defined (*SET_SHELL)");
    if (set->second.element_ids.empty())
      throw InputError(contact.location, contact.keyword + ": " + (slave ? "SSTYP" : "MSTYP") +
                                             " 1: shell set " + std::to_string(id) + " (" +
                                             set->second.location.to_string() + ") is empty");
    std::map<int64_t, size_t> shell_of_id;
    for (size_t k = 0; k < model.shells.size(); ++k) shell_of_id.try_emplace(model.shells[k].id, k);
    std::set<int64_t> taken;  // a shell listed twice is one segment
    for (int64_t element_id : set->second.element_ids) {
      if (!taken.insert(element_id).second) continue;
      const auto shell = shell_of_id.find(element_id);
      if (shell == shell_of_id.end())
        throw InputError(contact.location, contact.keyword + ": shell set " + std::to_string(id) + " (" +
                                               set->second.location.to_string() + ") names element " +
                                               std::to_string(element_id) + ", which is not a shell");
      if (deleted != nullptr && deleted->shells.count(element_id)) continue;  // eroded
      ContactSegment segment;
      if (make_shell_segment(model, contact, model.shells[shell->second], thickness, segment))
        chosen.push_back(segment);
    }
  } else {
    for (const auto& [key, entry] : faces)
      if (entry.first == 1) chosen.push_back(entry.second);  // else shared by two elements: inside
    if (thickness.given > 0.0 && !chosen.empty())
      throw InputError(contact.location, contact.keyword + ": " + (slave ? "SST" : "MST") +
                                             " (a contact thickness) is applied to shell segments only, "
                                             "and the side (id " +
                                             std::to_string(id) + ") has faces of solids");
    add_shell_segments(model, contact, parts, thickness, chosen,
                       deleted != nullptr ? &deleted->shells : nullptr);
  }
  std::map<int32_t, size_t> first_segment_of_node;
  for (const ContactSegment& segment : chosen) {
    side.segments.push_back(segment);
    for (int a = 0; a < segment.n_nodes; ++a)
      first_segment_of_node.try_emplace(segment.nodes[static_cast<size_t>(a)], side.segments.size() - 1);
  }
  if (side.segments.empty() && deleted == nullptr)  // all eroded: an empty side
    throw InputError(contact.location, contact.keyword + ": the " + (slave ? "slave" : "master") +
                                           " side (id " + std::to_string(id) +
                                           ") has no solid or shell elements, so no surface");
  for (const auto& [node, segment] : first_segment_of_node) {
    side.nodes.push_back(node);
    side.node_bulk_modulus.push_back(side.segments[segment].bulk_modulus);
    side.node_area.push_back(side.segments[segment].area);
    side.node_element_volume.push_back(side.segments[segment].element_volume);
    side.node_max_diagonal.push_back(side.segments[segment].max_diagonal);
    side.node_half_thickness.push_back(side.segments[segment].half_thickness);
  }
  return side;
}

}  // namespace talus
