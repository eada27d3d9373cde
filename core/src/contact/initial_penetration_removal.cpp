// Removal of initial penetrations (see initial_penetration_removal.hpp).
#include "initial_penetration_removal.hpp"

#include "contact_interfaces.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace talus {
namespace {

/// Nodes whose place the deck fixes: members of rigid bodies, held or driven nodes.
std::vector<uint8_t> fixed_shape_nodes(const Model& model) {
  std::vector<uint8_t> fixed(model.nodes.size(), 0);
  auto mark = [&](int64_t node_id, const SourceLocation& where) {
    fixed[static_cast<size_t>(model.nodes.index(node_id, where))] = 1;
  };
  for (const auto* family : {&model.solids, &model.shells, &model.beams, &model.discretes})
    for (const ElementDefinition& element : *family) {
      const auto part = model.parts.find(element.part_id);
      if (part == model.parts.end()) continue;
      const auto material = model.materials.find(part->second.material_id);
      if (material == model.materials.end() || !is_rigid_material(material->second)) continue;
      for (int64_t node : element.node_ids) mark(node, element.location);
    }
  for (const NodalRigidBodyDefinition& body : model.rigid.nodal_bodies)
    for (int64_t node : model.node_set(body.node_set_id, body.location).node_ids) mark(node, body.location);
  for (const ExtraNodesDefinition& extra : model.rigid.extra_nodes)
    for (int64_t node : extra.node_ids) mark(node, extra.location);
  for (const NodalConstraint& constraint : model.constraints)
    if (constraint.fixed[0] || constraint.fixed[1] || constraint.fixed[2])
      fixed[static_cast<size_t>(constraint.node)] = 1;
  for (const PrescribedMotion& motion : model.prescribed_motions) fixed[static_cast<size_t>(motion.node)] = 1;
  return fixed;
}

}  // namespace

std::vector<std::string> ContactInterfaces::remove_initial_penetrations(
    NodalVectors& position, const std::vector<uint8_t>& fixed_shape) {
  std::vector<std::string> report;
  const NodalVectors at_rest{std::vector<double>(position[0].size(), 0.0),
                             std::vector<double>(position[0].size(), 0.0),
                             std::vector<double>(position[0].size(), 0.0)};
  const std::vector<double> unit_mass(position[0].size(), 1.0);  // locate reads no mass
  NodalVectors unused;
  for (Interface& interface : interfaces_) {
    if (interface.penetration_as_reference) continue;  // IGNORE = 1, 2: kept as the reference
    size_t moved = 0, kept = 0;
    double farthest = 0.0, deepest_kept = 0.0;
    for (Pass& pass : interface.passes) {
      if (pass.master->segments.empty() || pass.slave->nodes.empty()) continue;
      sort(pass, position, at_rest, 0.0, 0, 1);
      double deepest = 0.0;
      size_t n_penetrating = 0;
      std::vector<std::pair<int32_t, std::array<double, 3>>> moves;
      run_pass(interface, pass, 0.0, 0.0, unit_mass, position, at_rest, unused, false, &deepest,
               &n_penetrating, &moves);
      for (const auto& [node, move] : moves) {
        const double distance = std::sqrt(move[0] * move[0] + move[1] * move[1] + move[2] * move[2]);
        if (fixed_shape[static_cast<size_t>(node)]) {
          ++kept;
          deepest_kept = std::max(deepest_kept, distance);
          continue;
        }
        for (size_t c = 0; c < 3; ++c) position[c][static_cast<size_t>(node)] += move[c];
        ++moved;
        farthest = std::max(farthest, distance);
      }
      pass.next_sort_cycle = 0;
    }
    if (moved == 0 && kept == 0) continue;
    std::ostringstream text;
    text << interface.definition->location.to_string() << ": contact " << interface.definition->id << " ("
         << interface.definition->keyword << "): ";
    if (moved > 0)
      text << moved
           << " slave node(s) started inside a master surface and were moved onto it, the farthest by "
           << farthest << " mm (*CONTROL_CONTACT IGNORE = 0)";
    if (kept > 0)
      text << (moved > 0 ? "; " : "") << kept
           << " more are rigid, held or driven and were left in place, the deepest " << deepest_kept
           << " mm in (the penalty pushes them out)";
    report.push_back(text.str());
  }
  return report;
}

std::vector<std::string> remove_initial_penetrations(Model& model) {
  if (model.contacts.empty()) return {};
  std::vector<std::string> report;
  ContactInterfaces::NodalVectors position{model.nodes.reference[0], model.nodes.reference[1],
                                           model.nodes.reference[2]};
  {
    const std::vector<TiePoint> no_ties;  // ties are found later, on the final geometry
    ContactInterfaces interfaces(model, 128, &no_ties);
    if (interfaces.size() == 0) return {};
    report = interfaces.remove_initial_penetrations(position, fixed_shape_nodes(model));
  }
  if (report.empty()) return report;
  for (size_t c = 0; c < 3; ++c) model.nodes.reference[c] = std::move(position[c]);
  return report;
}

}  // namespace talus
