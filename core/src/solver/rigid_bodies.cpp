// Rigid-body dynamics in the central-difference loop (see rigid_bodies.hpp for the sequence).
//
// Translation: M dV/dt = F, the same half kicks as the nodes. Rotation: Euler's equations
// I_b d(omega_b)/dt + omega_b x I_b omega_b = T_b in the principal body frame, integrated in
// angular-momentum form: half kicks L += dt/2 T (global L, torque about the centre), and between
// them the free rotation of the body with L held, by the symmetric splitting of Dullweber,
// Leimkuhler and McLachlan (J. Chem. Phys. 107 (1997) 5840): exact rotations about the principal
// axes 1, 2 (dt/2), 3 (dt), 2, 1 (dt/2), each the exact flow of one term of the kinetic energy
// sum Pi_k^2 / (2 I_k). The scheme is explicit, symplectic and time-reversible: the angular
// momentum is kept to rounding and the energy error stays bounded (no drift) over any number
// of revolutions; each rotation is a Rodrigues matrix, so the orientation stays orthonormal.
// When a rotational constraint acts (CON2, a prescribed rotation), the angular velocity that
// meets it is solved from L in the free directions and the orientation advanced by the
// Rodrigues rotation of omega(n+1/2) dt, which is exact for a rotation about a fixed axis.
#include "rigid_bodies.hpp"

#include "rigid_body_mass.hpp"

#include <talus/sdk/symmetric_eigen.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace talus {

using rigid::Matrix3;
using rigid::node_vector;
using rigid::Vector3;

namespace {

int64_t find_root(std::map<int64_t, int64_t>& parent, int64_t part) {
  while (parent.at(part) != part) part = parent.at(part) = parent.at(parent.at(part));
  return part;
}

}  // namespace

bool RigidBodies::is_rigid_part(const Model& model, int64_t part_id) {
  const auto part = model.parts.find(part_id);
  if (part == model.parts.end()) return false;
  const auto material = model.materials.find(part->second.material_id);
  return material != model.materials.end() && is_rigid_material(material->second);
}

RigidBodies::RigidBodies(const Model& model, std::vector<double>& nodal_mass, NodalVectors& velocity,
                         const std::vector<TiePoint>& tie_points)
    : model_(model), tie_points_(&tie_points), stable_time_step_(std::numeric_limits<double>::infinity()) {
  body_of_node_.assign(model.nodes.size(), -1);
  member_.assign(model.nodes.size(), 0);
  motion_progress_.assign(model.rigid.motions.size(), 0.0);
  build_bodies(nodal_mass);
  tie_points_ = nullptr;
  for (const NodalConstraint& constraint : model.constraints)
    if (body_of_node_[static_cast<size_t>(constraint.node)] >= 0)
      throw InputError(
          {model.source_file, 0, 0},
          "*BOUNDARY_SPC: node " + std::to_string(model.nodes.ids[static_cast<size_t>(constraint.node)]) +
              " belongs to a rigid body; constrain the body (CMO, CON1, CON2 of *MAT_RIGID) instead");
  for (const PrescribedMotion& motion : model.prescribed_motions)
    if (body_of_node_[static_cast<size_t>(motion.node)] >= 0)
      throw InputError(motion.location,
                       "*BOUNDARY_PRESCRIBED_MOTION: node " +
                           std::to_string(model.nodes.ids[static_cast<size_t>(motion.node)]) +
                           " belongs to a rigid body; use *BOUNDARY_PRESCRIBED_MOTION_RIGID");
  // Initial motion: the rigid velocity closest to the members' initial velocities in the
  // mass-weighted least-squares sense, which recovers any rigid field exactly (e.g. one of
  // *INITIAL_VELOCITY_GENERATION): M V = sum m v, J omega = sum m r x (v - V), J the point-mass
  // inertia of the members' lumped masses (the weights of the fit, not the body's inertia).
  for (Body& body : bodies_) {
    Vector3 momentum{}, moment{};
    Matrix3 weights{};
    double total = 0.0;
    for (int32_t node : body.nodes) {
      const double m = nodal_mass[static_cast<size_t>(node)];
      momentum = rigid::add(momentum, rigid::scale(m, node_vector(velocity, node)));
      total += m;
    }
    body.velocity = total > 0.0 ? rigid::scale(1.0 / total, momentum) : Vector3{};
    for (int32_t node : body.nodes) {
      const double m = nodal_mass[static_cast<size_t>(node)];
      const Vector3 r = rigid::subtract(node_vector(model.nodes.reference, node), body.reference_centre);
      moment = rigid::add(
          moment,
          rigid::scale(m, rigid::cross(r, rigid::subtract(node_vector(velocity, node), body.velocity))));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) weights[i][j] += m * ((i == j ? rigid::dot(r, r) : 0.0) - r[i] * r[j]);
    }
    const double trace = weights[0][0] + weights[1][1] + weights[2][2];
    for (int i = 0; i < 3; ++i) weights[i][i] += 1e-12 * trace + 1e-300;  // collinear members
    body.angular_velocity = rigid::norm(moment) > 0.0 ? rigid::solve(weights, moment) : Vector3{};
    for (int64_t part : body.part_ids)  // card 5 of *PART_INERTIA, when given, is the body's motion
      if (const PartInertiaDefinition* given = given_part_inertia(part); given && given->has_velocity) {
        body.velocity = given->velocity;
        body.angular_velocity = given->angular_velocity;
      }
    body.angular_momentum = rigid::multiply(current_inertia(body), body.angular_velocity);
    set_member_velocities(body, model.nodes.reference, velocity);
  }
  joints_ = std::make_unique<RigidJoints>(model, *this);
  stiffnesses_ = std::make_unique<JointStiffnesses>(model, *this, joints_->bodies(), joints_->forces());
  stable_time_step_ = std::min(stable_time_step_, stiffnesses_->stable_time_step(*this));
}

RigidBodies::~RigidBodies() = default;

void RigidBodies::set_joint_stiffness(double first_time_step) {
  if (joints_->empty() || !(first_time_step > 0.0) || !std::isfinite(first_time_step)) return;
  stable_time_step_ = std::min(stable_time_step_, joints_->set_stiffness(*this, first_time_step));
}

void RigidBodies::build_bodies(std::vector<double>& nodal_mass) {
  // Rigid parts, merged: the lead of each *CONSTRAINED_RIGID_BODIES chain is the root.
  std::map<int64_t, int64_t> parent;
  for (const auto& [id, part] : model_.parts)
    if (is_rigid_part(model_, id)) parent[id] = id;
  for (const RigidBodyMerge& merge : model_.rigid.merges) {
    const int64_t lead = find_root(parent, merge.master_part_id),
                  merged = find_root(parent, merge.slave_part_id);
    if (lead != merged) parent[merged] = lead;
  }
  std::map<int64_t, int> body_of_part;
  for (const auto& [id, unused] : parent) {
    const int64_t root = find_root(parent, id);
    if (!body_of_part.count(root)) {
      body_of_part[root] = static_cast<int>(bodies_.size());
      Body body;
      body.id = root;
      bodies_.push_back(body);
    }
    body_of_part[id] = body_of_part.at(root);
    bodies_[static_cast<size_t>(body_of_part.at(root))].part_ids.push_back(id);
  }
  for (const NodalRigidBodyDefinition& definition : model_.rigid.nodal_bodies) {
    Body body;
    body.id = definition.id;
    body.source = "nodal rigid body " + std::to_string(definition.id);
    body.location = definition.location;
    bodies_.push_back(body);
  }
  for (Body& body : bodies_) {
    if (!body.source.empty()) continue;
    std::ostringstream text;
    text << "part " << body.id;
    if (body.part_ids.size() > 1) {
      text << " (merged with";
      for (int64_t part : body.part_ids)
        if (part != body.id) text << ' ' << part;
      text << ')';
    }
    body.source = text.str();
  }
  auto join = [this](int body, int32_t node, const SourceLocation& where, const std::string& card) {
    int& current = body_of_node_[static_cast<size_t>(node)];
    if (current == body) return;
    if (current >= 0)
      throw InputError(where, card + ": node " + std::to_string(model_.nodes.ids[static_cast<size_t>(node)]) +
                                  " is already in rigid body " +
                                  bodies_[static_cast<size_t>(current)].source +
                                  "; a node can belong to one rigid body only (merge them with "
                                  "*CONSTRAINED_RIGID_BODIES)");
    current = body;
    bodies_[static_cast<size_t>(body)].nodes.push_back(node);
  };
  // Rigid shells and beams are integrated from their sections (rigid_shell_beam_mass.cpp); rigid
  // discrete elements have no mass of their own to integrate: refused.
  for (const ElementFamily& family : element_families()) {
    const std::string keyword = family.element_keyword;
    if (keyword == "*ELEMENT_SOLID") continue;
    if (keyword == "*ELEMENT_SHELL" || keyword == "*ELEMENT_BEAM") {
      for (const ElementDefinition& element : model_.elements_of(keyword))
        if (body_of_part.count(element.part_id)) {
          const size_t n_members = keyword == "*ELEMENT_BEAM" ? 2 : element.node_ids.size();  // not N3
          for (size_t a = 0; a < n_members && a < element.node_ids.size(); ++a)
            join(body_of_part.at(element.part_id), model_.nodes.index(element.node_ids[a], element.location),
                 element.location, keyword + " " + std::to_string(element.id));
        }
      continue;
    }
    for (const ElementDefinition& element : model_.elements_of(family.element_keyword))
      if (body_of_part.count(element.part_id))
        throw InputError(element.location,
                         std::string(family.element_keyword) + " " + std::to_string(element.id) + ": part " +
                             std::to_string(element.part_id) +
                             " is rigid (*MAT_RIGID); rigid parts of this element family are "
                             "not supported (solids, shells and beams are)");
  }
  for (const ElementDefinition& element : model_.solids)
    if (body_of_part.count(element.part_id))
      for (int64_t id : element.node_ids)
        join(body_of_part.at(element.part_id), model_.nodes.index(id, element.location), element.location,
             "*ELEMENT_SOLID " + std::to_string(element.id));
  for (const ExtraNodesDefinition& extra : model_.rigid.extra_nodes)
    for (int64_t id : extra.node_ids)
      join(body_of_part.at(extra.part_id), model_.nodes.index(id, extra.location), extra.location,
           "*CONSTRAINED_EXTRA_NODES");
  const size_t first_nodal = bodies_.size() - model_.rigid.nodal_bodies.size();
  for (size_t k = 0; k < model_.rigid.nodal_bodies.size(); ++k) {
    const NodalRigidBodyDefinition& definition = model_.rigid.nodal_bodies[k];
    for (int64_t id : model_.node_set(definition.node_set_id, definition.location).node_ids)
      join(static_cast<int>(first_nodal + k), model_.nodes.index(id, definition.location),
           definition.location, "*CONSTRAINED_NODAL_RIGID_BODY " + std::to_string(definition.id));
  }
  add_element_inertia_bodies(join);
  join_tied_slaves(join);
  for (size_t n = 0; n < member_.size(); ++n) member_[n] = body_of_node_[n] >= 0 ? 1 : 0;

  // Mass moments: the nodal masses the members already carry (deformable elements sharing the
  // node, nodal rigid bodies, extra nodes) as point masses, then the rigid elements integrated.
  std::vector<rigid::MassMoments> moments(bodies_.size());
  for (const ElementInertiaDefinition& element : model_.rigid.element_inertias)  // its point mass
    nodal_mass[static_cast<size_t>(model_.nodes.index(element.node_id, element.location))] += element.mass;
  for (size_t b = 0; b < bodies_.size(); ++b)
    for (int32_t node : bodies_[b].nodes)
      moments[b].add_point(nodal_mass[static_cast<size_t>(node)], node_vector(model_.nodes.reference, node));
  std::vector<double> added_mass(nodal_mass.size(), 0.0);
  std::map<int64_t, std::vector<std::pair<size_t, double>>> given_part_lumped;  // *PART_INERTIA parts
  for (const ElementDefinition& element : model_.solids) {
    if (!body_of_part.count(element.part_id)) continue;
    const bool given = given_part_inertia(element.part_id) != nullptr;
    if (element.node_ids.size() != 8)
      throw InputError(element.location, "element " + std::to_string(element.id) + " of rigid part " +
                                             std::to_string(element.part_id) + " has " +
                                             std::to_string(element.node_ids.size()) +
                                             " nodes; rigid solids need 8");
    const MaterialDefinition& material = model_.materials.at(model_.parts.at(element.part_id).material_id);
    std::array<Vector3, 8> x{};
    std::array<int32_t, 8> nodes{};
    for (size_t a = 0; a < 8; ++a) {
      nodes[a] = model_.nodes.index(element.node_ids[a], element.location);
      x[a] = node_vector(model_.nodes.reference, nodes[a]);
    }
    const rigid::HexIntegral integral = rigid::integrate_hexahedron(x, material.density());
    if (!(integral.smallest_jacobian > 0.0))
      throw InputError(element.location, "element " + std::to_string(element.id) + " of rigid part " +
                                             std::to_string(element.part_id) +
                                             " is inverted or flat (Jacobian <= 0 at a Gauss point)");
    rigid::MassMoments& sum = moments[static_cast<size_t>(body_of_part.at(element.part_id))];
    part_masses_[element.part_id] += integral.moments.mass;
    if (given) {  // the given mass properties replace the integrated ones (added below)
      for (size_t a = 0; a < 8; ++a)
        given_part_lumped[element.part_id].emplace_back(static_cast<size_t>(nodes[a]),
                                                        integral.lumped_mass[a]);
    } else {
      sum.mass += integral.moments.mass;
      for (int i = 0; i < 3; ++i) {
        sum.first[i] += integral.moments.first[i];
        for (int j = 0; j < 3; ++j) sum.second[i][j] += integral.moments.second[i][j];
      }
      for (size_t a = 0; a < 8; ++a) added_mass[static_cast<size_t>(nodes[a])] += integral.lumped_mass[a];
    }
    // The element's step as if it were elastic with the rigid material's E and PR.
    const double e = material.props[rigid_youngs_modulus], nu = material.props[rigid_poisson_ratio];
    if (e > 0.0 && integral.largest_face_area > 0.0) {
      const double modulus = e * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
      const double wave_speed = std::sqrt(modulus / material.density());
      stable_time_step_ =
          std::min(stable_time_step_, integral.volume / integral.largest_face_area / wave_speed);
    }
  }
  integrate_rigid_shells_and_beams(body_of_part, moments, added_mass, given_part_lumped);
  add_given_part_inertias(body_of_part, given_part_lumped, moments, added_mass);
  for (size_t n = 0; n < nodal_mass.size(); ++n) nodal_mass[n] += added_mass[n];
  const std::vector<Matrix3> node_inertias = element_inertia_tensors();

  for (size_t b = 0; b < bodies_.size(); ++b) {
    Body& body = bodies_[b];
    const rigid::MassMoments& sum = moments[b];
    const SourceLocation where = body.part_ids.empty() ? body.location : model_.parts.at(body.id).location;
    if (!(sum.mass > 0.0))
      throw InputError(where,
                       "rigid body " + body.source +
                           " has no mass (no elements, and its nodes carry no mass from other elements)");
    body.mass = sum.mass;
    body.reference_centre = rigid::scale(1.0 / sum.mass, sum.first);
    // I = tr(S) 1 - S with S the second moment about the centre.
    Matrix3 s{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        s[i][j] = sum.second[i][j] - sum.mass * body.reference_centre[i] * body.reference_centre[j];
    const double trace = s[0][0] + s[1][1] + s[2][2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        body.reference_inertia[i][j] = (i == j ? trace : 0.0) - s[i][j] + node_inertias[b][i][j];
    const sdk::SymmetricEigen eigen = sdk::symmetric_eigen(body.reference_inertia);
    const double largest = std::max({eigen.values[0], eigen.values[1], eigen.values[2]});
    if (!(largest > 0.0))
      throw InputError(where, "rigid body " + body.source + " has no rotational inertia (a single node?)");
    for (int k = 0; k < 3; ++k) {
      // Members on a line have no inertia about it; a floor keeps the rotation about that axis
      // finite (it carries no energy worth counting) instead of dividing by zero.
      body.principal_moments[k] = std::max(eigen.values[k], 1e-9 * largest);
      for (int i = 0; i < 3; ++i) body.principal_axes[i][k] = eigen.vectors[i][k];
    }
    if (rigid::determinant(body.principal_axes) < 0.0)
      for (int i = 0; i < 3; ++i) body.principal_axes[i][2] = -body.principal_axes[i][2];
    body.rotation = body.principal_axes;
    body.centre = body.reference_centre;
    for (int32_t node : body.nodes)
      body.body_coordinates.push_back(rigid::multiply_transposed(
          body.principal_axes,
          rigid::subtract(node_vector(model_.nodes.reference, node), body.reference_centre)));
    if (!body.part_ids.empty()) {
      const MaterialDefinition& material = model_.materials.at(model_.parts.at(body.id).material_id);
      if (material.props[rigid_constraint_mode] == 1.0) {  // CMO = 1: CON1, CON2 in global axes
        body.fixed_translation =
            constrained_directions(static_cast<int>(material.props[rigid_translation_code]));
        body.fixed_rotation = constrained_directions(static_cast<int>(material.props[rigid_rotation_code]));
      }
    }
  }
  // Prescribed motions to their bodies; a degree of freedom has one condition only.
  for (size_t m = 0; m < model_.rigid.motions.size(); ++m) {
    const RigidPrescribedMotion& motion = model_.rigid.motions[m];
    int body = -1;
    for (size_t b = 0; b < bodies_.size(); ++b) {
      const Body& candidate = bodies_[b];
      if (candidate.from_element_inertia) continue;
      const bool nodal = candidate.part_ids.empty();
      if ((nodal && candidate.id == motion.part_id) ||
          (!nodal && std::count(candidate.part_ids.begin(), candidate.part_ids.end(), motion.part_id)))
        body = static_cast<int>(b);
    }
    if (body < 0)
      throw InputError(motion.location,
                       "*BOUNDARY_PRESCRIBED_MOTION_RIGID: no rigid body " + std::to_string(motion.part_id));
    Body& target = bodies_[static_cast<size_t>(body)];
    const bool rotation = motion.dof >= 3;
    const int direction = motion.dof % 3;
    if (!motion.body_axes &&
        (rotation ? target.fixed_rotation : target.fixed_translation)[static_cast<size_t>(direction)])
      throw InputError(motion.location, "*BOUNDARY_PRESCRIBED_MOTION_RIGID: rigid body " + target.source +
                                            " has this degree of freedom fixed by CON1/CON2 of *MAT_RIGID");
    for (size_t other : target.motions)
      if (model_.rigid.motions[other].dof == motion.dof &&
          model_.rigid.motions[other].body_axes == motion.body_axes)
        throw InputError(motion.location, "*BOUNDARY_PRESCRIBED_MOTION_RIGID: rigid body " + target.source +
                                              " already has a prescribed motion for this DOF (" +
                                              model_.rigid.motions[other].location.to_string() + ")");
    target.motions.push_back(m);
  }
}

Matrix3 RigidBodies::current_inertia(const Body& body) const {
  // R diag(I) R^T
  Matrix3 inertia{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        inertia[i][j] += body.rotation[i][k] * body.principal_moments[k] * body.rotation[j][k];
  return inertia;
}

double RigidBodies::point_compliance(int body, const Vector3& point) const {
  const Body& target = bodies_[static_cast<size_t>(body)];
  const bool translation_held =
      target.fixed_translation[0] && target.fixed_translation[1] && target.fixed_translation[2];
  const bool rotation_held = target.fixed_rotation[0] && target.fixed_rotation[1] && target.fixed_rotation[2];
  // In the principal frame: r_b = R^T r; C = 1/m + S^T diag(1/I) S with S the skew matrix of r_b.
  const Vector3 r = rigid::multiply_transposed(target.rotation, rigid::subtract(point, target.centre));
  const Matrix3 skew = {Vector3{0, -r[2], r[1]}, Vector3{r[2], 0, -r[0]}, Vector3{-r[1], r[0], 0}};
  std::array<std::array<double, 3>, 3> compliance{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!rotation_held)
        for (int k = 0; k < 3; ++k) compliance[i][j] += skew[k][i] * skew[k][j] / target.principal_moments[k];
      if (i == j && !translation_held) compliance[i][j] += 1.0 / target.mass;
    }
  const sdk::SymmetricEigen eigen = sdk::symmetric_eigen(compliance);
  return std::max({eigen.values[0], eigen.values[1], eigen.values[2], 0.0});
}

void RigidBodies::gather_member_forces(Body& body, const NodalVectors& internal_force,
                                       const NodalVectors& external_force,
                                       const NodalVectors& position) const {
  body.force = {};
  body.torque = {};
  for (int32_t node : body.nodes) {
    const Vector3 f = rigid::add(node_vector(internal_force, node), node_vector(external_force, node));
    body.force = rigid::add(body.force, f);
    body.torque =
        rigid::add(body.torque, rigid::cross(rigid::subtract(node_vector(position, node), body.centre), f));
  }
  // The weight of *PART_INERTIA parts acts at their given centre, not at their lumped masses'.
  if (body.given_weight_offset != Vector3{}) {
    const Vector3 offset = rigid::multiply(
        body.rotation, rigid::multiply_transposed(body.principal_axes, body.given_weight_offset));
    body.weight_torque = rigid::scale(-1.0, rigid::cross(offset, body_load_acceleration_));
    body.torque = rigid::add(body.torque, body.weight_torque);
  }
  if (nodal_internal_moment_ != nullptr)  // shells' and beams' moments at member nodes
    for (int32_t node : body.nodes)
      body.torque = rigid::add(body.torque, node_vector(*nodal_internal_moment_, node));
}

void RigidBodies::attach_nodal_rotations(const NodalVectors* internal_moment,
                                         NodalVectors* angular_velocity) {
  nodal_internal_moment_ = internal_moment;
  nodal_angular_velocity_ = angular_velocity;
}

void RigidBodies::set_member_angular_velocities(const Body& body, const Vector3& omega) const {
  if (nodal_angular_velocity_ == nullptr) return;
  for (int32_t node : body.nodes)
    for (int i = 0; i < 3; ++i) (*nodal_angular_velocity_)[i][static_cast<size_t>(node)] = omega[i];
}

void RigidBodies::add_point_force(int body, const Vector3& point, const Vector3& force) {
  Body& target = bodies_[static_cast<size_t>(body)];
  target.force = rigid::add(target.force, force);
  target.torque = rigid::add(target.torque, rigid::cross(rigid::subtract(point, target.centre), force));
}

int RigidBodies::find_body(int64_t id) const {
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    if (body.from_element_inertia) continue;
    if (body.part_ids.empty() ? body.id == id
                              : std::count(body.part_ids.begin(), body.part_ids.end(), id) > 0)
      return static_cast<int>(b);
  }
  return -1;
}

Matrix3 RigidBodies::rotation_from_reference(int body) const {
  const Body& target = bodies_[static_cast<size_t>(body)];
  return rigid::multiply(target.rotation, rigid::transpose(target.principal_axes));
}

void RigidBodies::add_torque(int body, const Vector3& torque) {
  Body& target = bodies_[static_cast<size_t>(body)];
  target.torque = rigid::add(target.torque, torque);
}

double RigidBodies::rotational_compliance(int body, const Vector3& direction) const {
  const Body& target = bodies_[static_cast<size_t>(body)];
  if (target.fixed_rotation[0] && target.fixed_rotation[1] && target.fixed_rotation[2]) return 0.0;
  const Vector3 local = rigid::multiply_transposed(target.rotation, direction);
  double compliance = 0.0;
  for (int k = 0; k < 3; ++k) compliance += local[k] * local[k] / target.principal_moments[k];
  return compliance;
}

void RigidBodies::set_member_velocities(const Body& body, const NodalVectors& position,
                                        NodalVectors& velocity) const {
  for (int32_t node : body.nodes) {
    const Vector3 v = rigid::add(
        body.velocity,
        rigid::cross(body.angular_velocity, rigid::subtract(node_vector(position, node), body.centre)));
    for (int i = 0; i < 3; ++i) velocity[i][static_cast<size_t>(node)] = v[i];
  }
}

std::vector<RigidBodies::Row> RigidBodies::held_rows(const Body& body, bool rotation) {
  std::vector<Row> rows;
  const std::array<bool, 3>& fixed = rotation ? body.fixed_rotation : body.fixed_translation;
  for (int k = 0; k < 3; ++k)
    if (fixed[static_cast<size_t>(k)]) {
      Row row;
      row.direction[k] = 1.0;
      rows.push_back(row);
    }
  return rows;
}

std::optional<RigidBodies::Row> RigidBodies::motion_row(const Body& body, const RigidPrescribedMotion& motion,
                                                        bool rotation, double time_half) const {
  if ((motion.dof >= 3) != rotation) return std::nullopt;
  if (time_half < motion.birth || time_half > motion.death) return std::nullopt;
  Row row;
  row.direction[motion.dof % 3] = 1.0;
  if (motion.body_axes)  // the global axis of t = 0 carried with the body: R Q^T e_k
    row.direction =
        rigid::multiply(body.rotation, rigid::multiply_transposed(body.principal_axes, row.direction));
  return row;
}

std::vector<RigidBodies::Row> RigidBodies::constraint_rows(const Body& body, bool rotation, double time,
                                                           double dt, bool full_step) const {
  std::vector<Row> rows = held_rows(body, rotation);
  // A motion governs the step when t(n+1/2) is within [BIRTH, DEATH], as for nodes.
  const double time_half = full_step ? time - 0.5 * dt : time + 0.5 * dt;
  const double time_next = full_step ? time : time + dt;
  const double when = full_step ? time_next : time_half;
  const bool from_half = full_step && dt > 0.0;  // t = 0 (dt = 0) starts from the current state
  const Vector3& current = rotation ? (from_half ? body.half_angular_velocity : body.angular_velocity)
                                    : (from_half ? body.half_velocity : body.velocity);
  for (size_t m : body.motions) {
    const RigidPrescribedMotion& motion = model_.rigid.motions[m];
    std::optional<Row> governing = motion_row(body, motion, rotation, time_half);
    if (!governing) continue;
    Row& row = *governing;
    const Curve& curve = model_.curves.at(motion.curve_id);
    switch (motion.kind) {
      case 0:  // velocity
        row.value = motion.scale * curve.value(when);
        break;
      case 1:  // acceleration: half a step of it from the velocity reached
        row.value = rigid::dot(row.direction, current) +
                    0.5 * dt * motion.scale * curve.value(full_step ? time_next : time);
        break;
      default:  // displacement or angle: land on it at t(n+1); the full step takes the mean rate
        if (dt <= 0.0)
          row.value = motion.scale * curve.slope(when);
        else if (full_step)
          row.value = motion.scale * (curve.value(time_next) - curve.value(time_next - dt)) / dt;
        else
          row.value = (motion.scale * curve.value(time_next) - motion_progress_[m]) / dt;
        break;
    }
    rows.push_back(row);
  }
  return rows;
}

Vector3 RigidBodies::constrained_velocity(const Matrix3& inertia, const Vector3& momentum,
                                          const std::vector<Row>& rows) {
  if (rows.empty()) return rigid::solve(inertia, momentum);
  // Orthonormal basis of the constrained directions (Gram-Schmidt, dependent rows dropped),
  // completed by the free directions N. The velocity w solves
  //   d_j . w = c_j (constrained),   N^T (I w - L) = 0 (free: the momentum there is kept).
  std::vector<Vector3> basis;
  Matrix3 system{};
  Vector3 right{};
  int n_rows = 0;
  for (const Row& row : rows) {
    Vector3 d = row.direction;
    for (const Vector3& e : basis) d = rigid::subtract(d, rigid::scale(rigid::dot(d, e), e));
    if (rigid::norm(d) < 1e-9 * rigid::norm(row.direction)) continue;
    basis.push_back(rigid::scale(1.0 / rigid::norm(d), d));
    system[n_rows] = row.direction;
    right[n_rows] = row.value;
    ++n_rows;
  }
  const Vector3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vector3& axis : axes) {
    if (n_rows == 3) break;
    Vector3 d = axis;
    for (const Vector3& e : basis) d = rigid::subtract(d, rigid::scale(rigid::dot(d, e), e));
    if (rigid::norm(d) < 1e-6) continue;
    d = rigid::scale(1.0 / rigid::norm(d), d);
    basis.push_back(d);
    system[n_rows] = rigid::multiply_transposed(inertia, d);  // (I^T d) . w = d . I w
    right[n_rows] = rigid::dot(d, momentum);
    ++n_rows;
  }
  return rigid::solve(system, right);
}

void RigidBodies::rotate_freely(Body& body, double dt) const {
  static constexpr int axis_order[5] = {0, 1, 2, 1, 0};
  static constexpr double fraction[5] = {0.5, 0.5, 1.0, 0.5, 0.5};
  for (int s = 0; s < 5; ++s) {
    const int k = axis_order[s];
    const Vector3 body_momentum = rigid::multiply_transposed(body.rotation, body.angular_momentum);
    Vector3 phi{};
    phi[k] = fraction[s] * dt * body_momentum[k] / body.principal_moments[k];
    body.rotation = rigid::multiply(body.rotation, rigid::rotation_of(phi));  // R exp(theta e_k)
  }
  body.rotation = rigid::orthonormalised(body.rotation);
}

double RigidBodies::translational_energy(const Body& body) const {
  return 0.5 * body.mass * rigid::dot(body.velocity, body.velocity);
}

double RigidBodies::rotational_energy(const Body& body) const {
  return 0.5 *
         rigid::dot(body.angular_velocity, rigid::multiply(current_inertia(body), body.angular_velocity));
}

void RigidBodies::start(const NodalVectors& internal_force, const NodalVectors& external_force,
                        const NodalVectors& position, NodalVectors& velocity, NodalVectors& acceleration) {
  for (Body& body : bodies_) gather_member_forces(body, internal_force, external_force, position);
  joints_->apply(*this, position, 0.0);
  stiffnesses_->apply(*this, 0.0, joints_->forces());
  for (Body& body : bodies_) {
    const Matrix3 inertia = current_inertia(body);
    const Matrix3 mass_matrix = {Vector3{body.mass, 0, 0}, Vector3{0, body.mass, 0},
                                 Vector3{0, 0, body.mass}};
    body.velocity = constrained_velocity(mass_matrix, rigid::scale(body.mass, body.velocity),
                                         constraint_rows(body, false, 0, 0, true));
    body.angular_velocity =
        constrained_velocity(inertia, body.angular_momentum, constraint_rows(body, true, 0, 0, true));
    body.angular_momentum = rigid::multiply(inertia, body.angular_velocity);
    set_member_velocities(body, position, velocity);
    set_member_angular_velocities(body, body.angular_velocity);
    body.member_velocity.clear();
    for (int32_t node : body.nodes) body.member_velocity.push_back(node_vector(velocity, node));
    set_start_member_accelerations(body, position, acceleration);
  }
}

void RigidBodies::begin_step(double time, double dt, const NodalVectors& position, NodalVectors& velocity) {
  for (Body& body : bodies_) {
    body.previous_force = body.force;
    body.previous_torque = body.torque;
    body.previous_weight_torque = body.weight_torque;
    body.previous_translational_energy = translational_energy(body);
    body.previous_rotational_energy = rotational_energy(body);
    const Matrix3 mass_matrix = {Vector3{body.mass, 0, 0}, Vector3{0, body.mass, 0},
                                 Vector3{0, 0, body.mass}};
    const std::vector<Row> translation_rows = constraint_rows(body, false, time, dt, false);
    const std::vector<Row> rotation_rows = constraint_rows(body, true, time, dt, false);
    body.translation_constrained = !translation_rows.empty();
    body.rotation_constrained = !rotation_rows.empty();
    const Vector3 momentum =
        rigid::add(rigid::scale(body.mass, body.velocity), rigid::scale(0.5 * dt, body.force));
    body.half_velocity = constrained_velocity(mass_matrix, momentum, translation_rows);
    body.angular_momentum = rigid::add(body.angular_momentum, rigid::scale(0.5 * dt, body.torque));
    const Matrix3 old_rotation = body.rotation;
    body.centre = rigid::add(body.centre, rigid::scale(dt, body.half_velocity));
    if (body.rotation_constrained) {
      body.half_angular_velocity =
          constrained_velocity(current_inertia(body), body.angular_momentum, rotation_rows);
      body.angular_momentum = rigid::multiply(current_inertia(body), body.half_angular_velocity);
      body.rotation = rigid::orthonormalised(
          rigid::multiply(rigid::rotation_of(rigid::scale(dt, body.half_angular_velocity)), body.rotation));
    } else {
      body.half_angular_velocity = constrained_velocity(current_inertia(body), body.angular_momentum, {});
      rotate_freely(body, dt);
    }
    for (size_t m : body.motions) {  // progress of the displacement and angle motions
      const RigidPrescribedMotion& motion = model_.rigid.motions[m];
      Vector3 direction{};
      direction[motion.dof % 3] = 1.0;
      if (motion.body_axes)
        direction = rigid::multiply(old_rotation, rigid::multiply_transposed(body.principal_axes, direction));
      motion_progress_[m] +=
          dt * rigid::dot(direction, motion.dof >= 3 ? body.half_angular_velocity : body.half_velocity);
    }
    // v(n+1/2) of the members: the chord of their rigid motion over the step, so that the
    // nodal update x += dt v lands where place_members puts them.
    for (size_t a = 0; a < body.nodes.size(); ++a) {
      const auto node = static_cast<size_t>(body.nodes[a]);
      const Vector3 next = rigid::add(body.centre, rigid::multiply(body.rotation, body.body_coordinates[a]));
      for (int i = 0; i < 3; ++i) velocity[i][node] = (next[i] - position[i][node]) / dt;
    }
    set_member_angular_velocities(body, body.half_angular_velocity);
  }
}

void RigidBodies::place_members(NodalVectors& position) const {
  for (const Body& body : bodies_)
    for (size_t a = 0; a < body.nodes.size(); ++a) {
      const Vector3 x = rigid::add(body.centre, rigid::multiply(body.rotation, body.body_coordinates[a]));
      for (int i = 0; i < 3; ++i) position[i][static_cast<size_t>(body.nodes[a])] = x[i];
    }
}

double RigidBodies::finish_step(double time_next, double dt, const NodalVectors& internal_force,
                                const NodalVectors& external_force, const NodalVectors& position,
                                NodalVectors& velocity, NodalVectors& acceleration) {
  double work = 0.0;
  for (Body& body : bodies_) gather_member_forces(body, internal_force, external_force, position);
  joints_->apply(*this, position, dt);
  stiffnesses_->apply(*this, dt, joints_->forces());
  for (Body& body : bodies_) {
    const Matrix3 mass_matrix = {Vector3{body.mass, 0, 0}, Vector3{0, body.mass, 0},
                                 Vector3{0, 0, body.mass}};
    const Vector3 momentum =
        rigid::add(rigid::scale(body.mass, body.half_velocity), rigid::scale(0.5 * dt, body.force));
    body.velocity =
        constrained_velocity(mass_matrix, momentum, constraint_rows(body, false, time_next, dt, true));
    body.angular_momentum = rigid::add(body.angular_momentum, rigid::scale(0.5 * dt, body.torque));
    const Matrix3 inertia = current_inertia(body);
    body.angular_velocity = constrained_velocity(
        inertia, body.angular_momentum,
        body.rotation_constrained ? constraint_rows(body, true, time_next, dt, true) : std::vector<Row>{});
    if (body.rotation_constrained) body.angular_momentum = rigid::multiply(inertia, body.angular_velocity);
    // Member accelerations as the change of their velocity over the step (what an accelerometer
    // on the body reads), not f / m of the node.
    for (size_t a = 0; a < body.nodes.size(); ++a) {
      const auto node = static_cast<size_t>(body.nodes[a]);
      const Vector3 v = rigid::add(
          body.velocity, rigid::cross(body.angular_velocity,
                                      rigid::subtract(node_vector(position, body.nodes[a]), body.centre)));
      for (int i = 0; i < 3; ++i) {
        acceleration[i][node] = (v[i] - body.member_velocity[a][i]) / dt;
        body.member_velocity[a][i] = v[i];
      }
    }
    set_member_velocities(body, position, velocity);
    set_member_angular_velocities(body, body.angular_velocity);
    // Work of the weight's moment correction (*PART_INERTIA): external, like the body loads'.
    work += dt * rigid::dot(rigid::scale(0.5, rigid::add(body.previous_weight_torque, body.weight_torque)),
                            body.half_angular_velocity);
    // Work of the reactions: the change of kinetic energy the applied forces do not explain.
    if (body.translation_constrained)
      work +=
          translational_energy(body) - body.previous_translational_energy -
          dt * rigid::dot(rigid::scale(0.5, rigid::add(body.previous_force, body.force)), body.half_velocity);
    if (body.rotation_constrained)
      work += rotational_energy(body) - body.previous_rotational_energy -
              dt * rigid::dot(rigid::scale(0.5, rigid::add(body.previous_torque, body.torque)),
                              body.half_angular_velocity);
  }
  return work;
}

double RigidBodies::kinetic_energy() const {
  double energy = 0.0;
  for (const Body& body : bodies_) energy += translational_energy(body) + rotational_energy(body);
  return energy;
}

std::vector<RigidBodyState> RigidBodies::states() const {
  std::vector<RigidBodyState> states;
  for (const Body& body : bodies_) {
    RigidBodyState state;
    state.id = body.id;
    state.source = body.source;
    state.part_ids = body.part_ids;
    state.n_nodes = body.nodes.size();
    state.mass = body.mass;
    state.reference_centre = body.reference_centre;
    state.principal_moments = body.principal_moments;
    state.centre = body.centre;
    state.velocity = body.velocity;
    state.angular_velocity = body.angular_velocity;
    state.angular_momentum = body.angular_momentum;
    const Matrix3 rotation = rigid::multiply(body.rotation, rigid::transpose(body.principal_axes));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        state.reference_inertia[static_cast<size_t>(3 * i + j)] = body.reference_inertia[i][j];
        state.rotation[static_cast<size_t>(3 * i + j)] = rotation[i][j];
      }
    state.kinetic_energy = translational_energy(body) + rotational_energy(body);
    states.push_back(state);
  }
  return states;
}

}  // namespace talus
