// A rigid body's member accelerations at t = 0, from the forces of t = 0, so that a member node
// (an accelerometer on a rigid body, a node history) reads its acceleration from the first row,
// as a deformable node does with a(0) = f(0) / m. After t = 0 the members read their velocity
// change over each step (finish_step, README "Rigid bodies"), which also holds the reactions of
// constraints and prescribed motions; at t = 0 no step has been taken, so the acceleration is
// solved from the equations of motion instead:
//   translation  M A = F                           (Newton)
//   rotation     I alpha = T - omega x (I omega)   (Euler's equations in global axes, about the
//                                                   centre: dL/dt = T with L = I omega)
//   member       a = A + alpha x r + omega x (omega x r),  r = x - xc
// In the directions a constraint holds, A and alpha are what the constraint prescribes instead
// (start_acceleration_rows): zero for CON1/CON2, the time derivative of a prescribed velocity
// (for a body-axes motion, less the turning of its axis with the body).
// Joints are not among these rows: they act from the first step on, so row 0 of a body hanging
// on a joint reads its unconstrained acceleration (a pendulum released at rest reads free fall).
#include "rigid_bodies.hpp"

#include <optional>
#include <vector>

namespace talus {

using rigid::Matrix3;
using rigid::node_vector;
using rigid::Vector3;

std::vector<RigidBodies::Row> RigidBodies::start_acceleration_rows(const Body& body, bool rotation) const {
  std::vector<Row> rows = held_rows(body, rotation);  // held: no acceleration
  for (size_t m : body.motions) {
    const RigidPrescribedMotion& motion = model_.rigid.motions[m];
    std::optional<Row> governing = motion_row(body, motion, rotation, 0.0);  // as constraint_rows at t = 0
    if (!governing) continue;
    Row& row = *governing;
    const Curve& curve = model_.curves.at(motion.curve_id);
    switch (motion.kind) {
      case 0:  // velocity: its slope
        row.value = motion.scale * curve.slope(0.0);
        break;
      case 1:  // acceleration: as given
        row.value = motion.scale * curve.value(0.0);
        break;
      default:  // displacement or angle: a piecewise linear curve has no curvature in a segment
        row.value = 0.0;
        break;
    }
    // A body-axes direction d turns with the body, d' = omega x d, so the rate c' of the
    // prescribed d . V is d . A + (omega x d) . V: d . A = c' - (omega x d) . V. The time loop
    // meets it, as it holds d(n+1) . V(n+1) = c(n+1) with d(n+1) turned. VAD 1 prescribes d . A
    // itself (constraint_rows adds it along the current d). About an axis the term is
    // (omega x d) . omega = 0.
    if (!rotation && motion.body_axes && motion.kind != 1)
      row.value -= rigid::dot(rigid::cross(body.angular_velocity, row.direction), body.velocity);
    rows.push_back(row);
  }
  return rows;
}

void RigidBodies::set_start_member_accelerations(const Body& body, const NodalVectors& position,
                                                 NodalVectors& acceleration) const {
  const Matrix3 inertia = current_inertia(body);
  const Matrix3 mass_matrix = {Vector3{body.mass, 0, 0}, Vector3{0, body.mass, 0}, Vector3{0, 0, body.mass}};
  // constrained_velocity solves "rows met, inertia w = right-hand side in the free directions":
  // with the force (torque less the gyroscopic term) on the right it gives the acceleration.
  const Vector3 linear = constrained_velocity(mass_matrix, body.force, start_acceleration_rows(body, false));
  const Vector3 gyroscopic =
      rigid::cross(body.angular_velocity, rigid::multiply(inertia, body.angular_velocity));
  const Vector3 angular = constrained_velocity(inertia, rigid::subtract(body.torque, gyroscopic),
                                               start_acceleration_rows(body, true));
  const Vector3& omega = body.angular_velocity;
  for (int32_t node : body.nodes) {
    const Vector3 r = rigid::subtract(node_vector(position, node), body.centre);
    const Vector3 a =
        rigid::add(linear, rigid::add(rigid::cross(angular, r), rigid::cross(omega, rigid::cross(omega, r))));
    for (int i = 0; i < 3; ++i) acceleration[i][static_cast<size_t>(node)] = a[i];
  }
}

}  // namespace talus
