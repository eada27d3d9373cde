// Shells as contact segments (see shell_segments.hpp).
#include "shell_segments.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <vector>

namespace talus {
namespace {

using Vector = std::array<double, 3>;

Vector reference_position(const Model& model, int32_t node) {
  const auto k = static_cast<size_t>(node);
  return {model.nodes.reference[0][k], model.nodes.reference[1][k], model.nodes.reference[2][k]};
}

Vector difference(const Vector& a, const Vector& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

double length(const Vector& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// A section parameter by its name in the section's kind schema, or `fallback`.
double section_value(const SectionDefinition& section, const char* name, double fallback) {
  if (section.kind == nullptr) return fallback;
  for (uint32_t p = 0; p < section.kind->n_section_parameters && p < section.props.size(); ++p)
    if (std::strcmp(section.kind->section_parameters[p].name, name) == 0) return section.props[p];
  return fallback;
}

/// The shell's thickness as the element takes it: the mean of its four nodal thicknesses, each
/// THICn of *ELEMENT_SHELL_THICKNESS where nonzero, else Tn of the section (T1 where Tn is 0).
double shell_thickness(const SectionDefinition& section, const ElementDefinition& element) {
  const char* names[4] = {"thickness_1", "thickness_2", "thickness_3", "thickness_4"};
  const double first = section_value(section, names[0], 0.0);
  double sum = 0.0;
  for (size_t a = 0; a < 4; ++a) {
    double value = section_value(section, names[a], 0.0);
    if (!(value > 0.0)) value = first;
    if (element.data.size() > a && element.data[a] > 0.0) value = element.data[a];
    sum += value;
  }
  return 0.25 * sum;
}

}  // namespace

bool make_shell_segment(const Model& model, const ContactDefinition& contact, const ElementDefinition& shell,
                        const ShellContactThickness& thickness, ContactSegment& segment) {
  const auto part = model.parts.find(shell.part_id);
  if (part == model.parts.end()) return false;
  const auto section = model.sections.find(part->second.section_id);
  if (section == model.sections.end()) return false;  // the element's own reader reports it
  std::array<int32_t, 4> nodes{};
  for (size_t a = 0; a < 4; ++a) {
    const int64_t id = a < shell.node_ids.size() ? shell.node_ids[a] : shell.node_ids.back();
    nodes[a] = model.nodes.index(id, shell.location);
  }
  ContactSegment made;
  made.nodes = nodes;
  made.n_nodes = nodes[2] == nodes[3] ? 3 : 4;
  made.bulk_modulus =
      contact_bulk_modulus(model.materials.at(part->second.material_id), part->second.location);
  const Vector p = difference(reference_position(model, nodes[2]), reference_position(model, nodes[0]));
  const Vector q = difference(reference_position(model, nodes[3]), reference_position(model, nodes[1]));
  // Area (x2 - x0) x (x3 - x1) / 2 (a triangle: x3 = x2); the diagonals |x2 - x0|, |x3 - x1|
  // (a triangle: its longest side).
  const Vector area{0.5 * (p[1] * q[2] - p[2] * q[1]), 0.5 * (p[2] * q[0] - p[0] * q[2]),
                    0.5 * (p[0] * q[1] - p[1] * q[0])};
  made.area = length(area);
  made.element_volume = 0.0;
  made.max_diagonal = std::max(length(p), length(q));
  if (made.n_nodes == 3)
    made.max_diagonal = std::max(made.max_diagonal, length(difference(reference_position(model, nodes[1]),
                                                                      reference_position(model, nodes[0]))));
  const double own = shell_thickness(section->second, shell);
  const double contact_thickness = thickness.given > 0.0 ? thickness.given : thickness.scale * own;
  if (!(contact_thickness > 0.0))
    throw InputError(shell.location, contact.keyword + ": shell " + std::to_string(shell.id) +
                                         " has no thickness for its contact surface (T1 of its "
                                         "*SECTION_SHELL, SFST/SFMT or SST/MST of the contact)");
  made.half_thickness = 0.5 * contact_thickness;
  segment = made;
  return true;
}

void add_shell_segments(const Model& model, const ContactDefinition& contact, const std::set<int64_t>& parts,
                        const ShellContactThickness& thickness, std::vector<ContactSegment>& segments,
                        const std::set<int64_t>* deleted_shells) {
  for (const ElementDefinition& element : model.shells) {
    if (!parts.count(element.part_id)) continue;
    if (deleted_shells != nullptr && deleted_shells->count(element.id)) continue;  // eroded
    ContactSegment segment;
    if (make_shell_segment(model, contact, element, thickness, segment)) segments.push_back(segment);
  }
}

std::vector<double> node_set_half_thickness(const Model& model, const std::vector<int32_t>& nodes,
                                            const ShellContactThickness& thickness) {
  std::vector<double> half(nodes.size(), 0.0);
  if (nodes.empty()) return half;
  std::vector<uint8_t> found(nodes.size(), 0);  // `nodes` is ascending: binary search
  for (const ElementDefinition& shell : model.shells) {
    const auto part = model.parts.find(shell.part_id);
    if (part == model.parts.end()) continue;
    const auto section = model.sections.find(part->second.section_id);
    if (section == model.sections.end()) continue;
    for (int64_t node_id : shell.node_ids) {
      const int32_t node = model.nodes.index(node_id, shell.location);
      const auto at = std::lower_bound(nodes.begin(), nodes.end(), node);
      if (at == nodes.end() || *at != node) continue;
      const auto k = static_cast<size_t>(at - nodes.begin());
      if (found[k]) continue;  // the first shell in model order
      found[k] = 1;
      // SST replaces the shell's thickness, on shell nodes only (LS-DYNA's SST is for shells).
      half[k] = thickness.given > 0.0 ? 0.5 * thickness.given
                                      : 0.5 * thickness.scale * shell_thickness(section->second, shell);
    }
  }
  return half;
}

}  // namespace talus
