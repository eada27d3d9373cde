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
// (start_acceleration_rows): zero for CON1/CON2, the time derivative of a prescribed velocity.
#include "rigid_bodies.hpp"

namespace talus {

using rigid::Matrix3;
using rigid::node_vector;
using rigid::Vector3;

std::vector<RigidBodies::Row> RigidBodies::start_acceleration_rows(const Body& body, bool rotation) const {
  std::vector<Row> rows;
  const std::array<bool, 3>& fixed = rotation ? body.fixed_rotation : body.fixed_translation;
  for (int k = 0; k < 3; ++k)
    if (fixed[static_cast<size_t>(k)]) {
      Row row;
      row.direction[k] = 1.0;  // held: no acceleration
      rows.push_back(row);
    }
  for (size_t m : body.motions) {
    const RigidPrescribedMotion& motion = model_.rigid.motions[m];
    if ((motion.dof >= 3) != rotation) continue;
    if (0.0 < motion.birth || 0.0 > motion.death) continue;  // as constraint_rows at t = 0
    Row row;
    row.direction[motion.dof % 3] = 1.0;
    if (motion.body_axes)  // the global axis of t = 0 carried with the body: R Q^T e_k
      row.direction =
          rigid::multiply(body.rotation, rigid::multiply_transposed(body.principal_axes, row.direction));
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
