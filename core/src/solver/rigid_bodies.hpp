// Rigid bodies in the explicit loop: *MAT_RIGID parts (merged by *CONSTRAINED_RIGID_BODIES, with
// *CONSTRAINED_EXTRA_NODES) and *CONSTRAINED_NODAL_RIGID_BODY node sets, each moving as one body.
// Private to the solver.
//
// Each cycle, in the order of the explicit loop (docs/architecture.md):
//   begin_step:      half kick of momentum and angular momentum with F(n), T(n); constraints and
//                    prescribed motions at t(n+1/2); drift of centre and orientation to t(n+1);
//                    member velocities v(n+1/2) = (x(n+1) - x(n)) / dt
//   place_members:   x = xc + R (X - Xc) for every member node, after the nodal position update
//   finish_step:     gather F(n+1), T(n+1) from the member nodes; half kick; constraints at t(n+1);
//                    member velocities v = V + omega x (x - xc); work of the constraint reactions
// Member nodes carry their lumped mass in the solver's nodal mass (for body loads), but their
// kinetic energy is the body's: 1/2 M V.V + 1/2 omega.I omega with the inertia integrated over
// the elements.
#pragma once

#include <talus/model.hpp>
#include <talus/rigid_body_state.hpp>

#include "../contact/tie_points.hpp"
#include "joint_stiffness.hpp"
#include "joints.hpp"
#include "rigid_body_mass.hpp"
#include "rigid_math.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace talus {

class RigidBodies {
 public:
  using NodalVectors = std::array<std::vector<double>, 3>;

  /// Builds the bodies. `nodal_mass` holds the lumped masses of the deformable elements; it gains
  /// the rigid elements' lumped masses. Member velocities in `velocity` are replaced by the rigid
  /// velocity fitted to them (mass-weighted least squares). Throws InputError for a node in two
  /// bodies, a rigid-body node under a nodal SPC or prescribed motion, a body without mass.
  /// `tie_points` (tied contacts): a slave node whose master face lies on one body joins it (its
  /// mass and force go to the body, rigid_tied_slaves.cpp); a slave node of a body is refused.
  RigidBodies(const Model& model, std::vector<double>& nodal_mass, NodalVectors& velocity,
              const std::vector<TiePoint>& tie_points = {});
  ~RigidBodies();

  bool empty() const { return bodies_.empty(); }
  /// Whether the elements of a part are rigid (left out of the element blocks).
  static bool is_rigid_part(const Model& model, int64_t part_id);
  /// 1 for nodes that belong to a rigid body.
  const std::vector<uint8_t>& member_mask() const { return member_; }
  /// The body a node belongs to, or -1.
  int body_of_node(int32_t node) const { return body_of_node_[static_cast<size_t>(node)]; }

  /// The state at t = 0: forces gathered, constraints applied, member velocities set, and member
  /// accelerations a(0) from the initial forces (rigid_body_start_acceleration.cpp), as the
  /// deformable nodes get f(0) / m.
  void start(const NodalVectors& internal_force, const NodalVectors& external_force,
             const NodalVectors& position, NodalVectors& velocity, NodalVectors& acceleration);
  /// First half of the cycle from t(n) over dt (see above).
  void begin_step(double time, double dt, const NodalVectors& position, NodalVectors& velocity);
  /// Puts every member node where the body's motion says it is at t(n+1).
  void place_members(NodalVectors& position) const;
  /// Second half of the cycle, at t(n+1) = time_next: member velocities, and member accelerations
  /// as their velocity change over the step; returns the work the constraint reactions
  /// (CON1/CON2, prescribed motions) did over the step.
  double finish_step(double time_next, double dt, const NodalVectors& internal_force,
                     const NodalVectors& external_force, const NodalVectors& position, NodalVectors& velocity,
                     NodalVectors& acceleration);

  /// Ties the rotations of member nodes that shells or beams give rotational degrees of freedom
  /// (LS-DYNA merges such a node into the rigid body): their element moments join the body's
  /// torque, and their angular velocity is the body's. Without this a deformable shell or beam
  /// that shares nodes with a rigid part would hang from it by a hinge. The nodes' own rotary
  /// inertia stays out of the body's inertia (it is a lumping device of the elements, and the
  /// solver leaves these nodes out of the rotational kinetic energy).
  void attach_nodal_rotations(const NodalVectors* internal_moment, NodalVectors* angular_velocity);

  /// The acceleration the body loads give every mass at the current state (global), so that the
  /// parts whose centre *PART_INERTIA gives feel their weight there (see given_weight_offset).
  void set_body_load_acceleration(const rigid::Vector3& acceleration) {
    body_load_acceleration_ = acceleration;
  }

  double kinetic_energy() const;
  /// The smallest stable step of the rigid parts' elements as if they were elastic (E, PR, RO of
  /// *MAT_RIGID, characteristic length volume / largest face), so that a model of rigid bodies
  /// alone has a step; infinite when there are none.
  double stable_time_step() const { return stable_time_step_; }
  std::vector<RigidBodyState> states() const;

  /// Sets the joints' penalty stiffness from the first time step (before the first cycle).
  void set_joint_stiffness(double first_time_step);
  /// Energy the joints stored or dissipated over the last step (internal energy).
  double joint_energy_increment() const {
    return joints_->energy_increment() + stiffnesses_->energy_increment();
  }
  /// Force and moment of each joint at the current state, and the joints' ids.
  const std::vector<JointForce>& joint_forces() const { return joints_->forces(); }
  /// Mass of each rigid part from its elements (without extra nodes), for the part table.
  const std::map<int64_t, double>& part_masses() const { return part_masses_; }

  /// Adds a force acting at a point (global coordinates) to a body's resultant at the current
  /// state (joints call it between gathering and the kick).
  void add_point_force(int body, const rigid::Vector3& point, const rigid::Vector3& force);
  /// Current centre, velocity and angular velocity of a body.
  const rigid::Vector3& centre(int body) const { return bodies_[static_cast<size_t>(body)].centre; }
  const rigid::Vector3& velocity(int body) const { return bodies_[static_cast<size_t>(body)].velocity; }
  const rigid::Vector3& angular_velocity(int body) const {
    return bodies_[static_cast<size_t>(body)].angular_velocity;
  }
  double mass(int body) const { return bodies_[static_cast<size_t>(body)].mass; }
  /// The largest displacement per unit force a push at `point` gives the body, over directions:
  /// the largest eigenvalue of 1/m 1 + [r]x^T I^-1 [r]x (r from the centre), without the
  /// translational part when CON1 holds every translation and without the rotational part when
  /// CON2 holds every rotation (a held body is an anchor). Joints size their stiffness by it.
  double point_compliance(int body, const rigid::Vector3& point) const;
  size_t size() const { return bodies_.size(); }
  /// The body of a rigid part (merged ones included) or nodal rigid body id, or -1.
  int find_body(int64_t id) const;
  /// A body's rotation from t = 0 (x - xc = R (X - Xc)).
  rigid::Matrix3 rotation_from_reference(int body) const;
  /// Adds a pure moment (global axes) to a body's resultant at the current state.
  void add_torque(int body, const rigid::Vector3& torque);
  /// The angular acceleration about a unit direction per unit moment about it, d . I^-1 d
  /// (global axes); 0 when CON2 holds every rotation (the body is an anchor).
  double rotational_compliance(int body, const rigid::Vector3& direction) const;

 private:
  /// One constraint on a velocity: direction . velocity = value (global direction).
  struct Row {
    rigid::Vector3 direction{};
    double value = 0.0;
  };
  struct Body {
    int64_t id = 0;
    std::string source;
    std::vector<int64_t> part_ids;
    std::vector<int32_t> nodes;
    std::vector<rigid::Vector3> body_coordinates;  // b = Q^T (X - Xc), principal axes
    double mass = 0.0;
    rigid::Vector3 reference_centre{};
    rigid::Matrix3 reference_inertia{};  // global axes, about the centre
    rigid::Vector3 principal_moments{};
    rigid::Matrix3 principal_axes{};  // Q: columns are the principal axes at t = 0
    std::array<bool, 3> fixed_translation{}, fixed_rotation{};
    std::vector<size_t> motions;  // indices into the model's rigid prescribed motions
    // State: centre, velocity, rotation R (body axes in global: x = xc + R b), angular momentum
    // and velocity (global), resultant force and torque about the centre.
    rigid::Vector3 centre{}, velocity{}, angular_momentum{}, angular_velocity{};
    rigid::Matrix3 rotation{};
    rigid::Vector3 force{}, torque{}, previous_force{}, previous_torque{};
    // Over the last half step: the half-step velocities and whether constraints acted.
    rigid::Vector3 half_velocity{}, half_angular_velocity{};
    bool translation_constrained = false, rotation_constrained = false;
    double previous_translational_energy = 0.0, previous_rotational_energy = 0.0;
    std::vector<rigid::Vector3> member_velocity;  // v(n) of each member, for its acceleration
    SourceLocation location;                      // of the card that made a body without parts
    // Sum over the body's *PART_INERTIA parts of TM (c_lumped - c_given), in the global axes of
    // the reference configuration: where the part's lumped (scaled) nodal masses put its weight
    // against where the card puts it. A body load on those nodes would turn the body by
    // (R Q^T d) x a; the gather takes that moment back out (weight_torque), and its work joins
    // the external work, since the body loads' work is summed over the lumped nodal masses.
    rigid::Vector3 given_weight_offset{};
    rigid::Vector3 weight_torque{}, previous_weight_torque{};
    bool from_element_inertia = false;  // a one-node body of *ELEMENT_INERTIA (no id to name it by)
  };

  void build_bodies(std::vector<double>& nodal_mass);
  // Given mass properties (rigid_body_inertia.cpp): *PART_INERTIA and *ELEMENT_INERTIA.
  using JoinNode = std::function<void(int, int32_t, const SourceLocation&, const std::string&)>;
  /// The *PART_INERTIA of a part, or null.
  const PartInertiaDefinition* given_part_inertia(int64_t part_id) const;
  /// Makes a one-node body for each *ELEMENT_INERTIA with a tensor on a node of no body.
  void add_element_inertia_bodies(const JoinNode& join);
  /// Joins each tied slave node whose master face lies on one body to that body (LS-DYNA makes
  /// them extra nodes of the rigid body); refuses rigid slave nodes and faces partly on a body.
  void join_tied_slaves(const JoinNode& join);
  /// Adds each *PART_INERTIA's mass, centre and tensor to its body's moments, and its elements'
  /// lumped masses scaled to its mass TM to the nodal masses.
  void add_given_part_inertias(const std::map<int64_t, int>& body_of_part,
                               const std::map<int64_t, std::vector<std::pair<size_t, double>>>& lumped,
                               std::vector<rigid::MassMoments>& moments, std::vector<double>& added_mass);
  /// Mass moments of rigid shells and beams from their sections (rigid_shell_beam_mass.cpp):
  /// into `moments` (or, for a *PART_INERTIA part, only their lumped masses into `given_lumped`),
  /// lumped masses into `added_mass`, part masses, and the elements' elastic step.
  void integrate_rigid_shells_and_beams(
      const std::map<int64_t, int>& body_of_part, std::vector<rigid::MassMoments>& moments,
      std::vector<double>& added_mass,
      std::map<int64_t, std::vector<std::pair<size_t, double>>>& given_lumped);
  /// The *ELEMENT_INERTIA tensors summed per body (global axes; they add to the body's inertia
  /// about its centre as they are: a tensor about the node's own centre, whose point mass is
  /// already in the nodal mass).
  std::vector<rigid::Matrix3> element_inertia_tensors() const;
  /// Sums the member nodes' forces and their moments about the centre into force and torque.
  void gather_member_forces(Body& body, const NodalVectors& internal_force,
                            const NodalVectors& external_force, const NodalVectors& position) const;
  /// Sets the member nodes' velocities from the body's: v = V + omega x (x - xc).
  void set_member_velocities(const Body& body, const NodalVectors& position, NodalVectors& velocity) const;
  /// The body's angular velocity `omega` on its member nodes' rotational degrees of freedom.
  void set_member_angular_velocities(const Body& body, const rigid::Vector3& omega) const;
  /// The rows of the CON1/CON2 constraints (rotation = false: translations): each held global
  /// direction with value 0, on the velocity and on the acceleration alike.
  static std::vector<Row> held_rows(const Body& body, bool rotation);
  /// A prescribed motion's row without its value, or nothing if the motion is not of this kind
  /// (rotation) or does not govern a step of mid-time time_half (BIRTH <= t <= DEATH): the
  /// direction is the global axis DOF, or for a body-axes motion (_LOCAL) that axis of t = 0
  /// carried with the body, R Q^T e_k. Shared by constraint_rows and start_acceleration_rows.
  std::optional<Row> motion_row(const Body& body, const RigidPrescribedMotion& motion, bool rotation,
                                double time_half) const;
  /// Constraint rows on the velocity (rotation = false) or angular velocity of a body, for the
  /// half step (full_step false, at t(n+1/2), from the state at t(n)) or the full step at t(n+1).
  std::vector<Row> constraint_rows(const Body& body, bool rotation, double time, double dt,
                                   bool full_step) const;
  /// The velocity that meets the rows and, in the free directions, has the given momentum
  /// (inertia times velocity).
  static rigid::Vector3 constrained_velocity(const rigid::Matrix3& inertia, const rigid::Vector3& momentum,
                                             const std::vector<Row>& rows);
  /// Constraint rows on the acceleration (rotation = false) or angular acceleration of a body at
  /// t = 0: what constraint_rows holds on the velocity, differentiated in time.
  std::vector<Row> start_acceleration_rows(const Body& body, bool rotation) const;
  /// Member accelerations at t = 0 from the body's force and torque: A + alpha x r + omega x
  /// (omega x r), with M A = F and I alpha = T - omega x I omega in the free directions.
  void set_start_member_accelerations(const Body& body, const NodalVectors& position,
                                      NodalVectors& acceleration) const;
  rigid::Matrix3 current_inertia(const Body& body) const;
  /// Free rotation over dt with the body's angular momentum held (symmetric splitting).
  void rotate_freely(Body& body, double dt) const;
  double translational_energy(const Body& body) const;
  double rotational_energy(const Body& body) const;

  const Model& model_;
  const std::vector<TiePoint>* tie_points_ = nullptr;  // during the construction only
  std::vector<Body> bodies_;
  std::unique_ptr<RigidJoints> joints_;
  std::unique_ptr<JointStiffnesses> stiffnesses_;
  std::vector<int> body_of_node_;
  std::vector<uint8_t> member_;
  std::map<int64_t, double> part_masses_;
  std::vector<double> motion_progress_;  // displacement or angle reached by each VAD 2 motion
  double stable_time_step_;
  const NodalVectors* nodal_internal_moment_ = nullptr;  // attach_nodal_rotations
  NodalVectors* nodal_angular_velocity_ = nullptr;
  rigid::Vector3 body_load_acceleration_{};  // set_body_load_acceleration
};

}  // namespace talus
