// Belytschko-Schwer co-rotational resultant beam (LS-DYNA *SECTION_BEAM ELFORM 2).
//
// Belytschko, Schwer, Klein, "Large displacement, transient analysis of space frames", IJNME 11
// (1977) 65-84; LS-DYNA theory manual, "Belytschko beam". The element's deformation is measured
// in a frame that moves with it (co-rotational): rigid motion, of any size, produces none. Per
// element and cycle:
//  1. the nodal rotations are advanced, R_a(n+1) = exp(omega_a dt) R_a(n), omega(n+1/2) in global
//     axes, as unit quaternions in the element state (every element at a node integrates the same
//     omega, so they agree);
//  2. the element frame at x(n+1): e1 along N1-N2; e2, e3 from the mean of the two nodal triads'
//     s axes (the reference s axis carried by R_1 and R_2) made orthogonal to e1;
//  3. deformations in that frame: elongation delta = (l^2 - L^2) / (l + L), and the rotations
//     theta_a of each nodal triad relative to the element frame (exact logarithm), which give the
//     twist theta_r2 - theta_r1 and the four bending angles;
//  4. elastic resultants of the Euler-Bernoulli (or, with a shear area, Timoshenko) element:
//     N = E A delta / L, T = G J (theta_r2 - theta_r1) / L, and per bending plane
//     M1 = E I / (L (1 + phi)) [(4 + phi) theta1 + (2 - phi) theta2] (and 1 <-> 2), with
//     phi = 12 E I / (G SA L^2) (0 without SA); shear forces (M1 + M2) / l for equilibrium;
//  5. nodal forces and moments: minus the local internal forces turned to global axes.
// For an elastic material this total (deformation-from-reference) form equals the incremental
// resultant update of the papers, without accumulating round-off.
#include "belytschko_schwer_beam.hpp"

#include "beam_geometry.hpp"
#include "beam_section.hpp"

#include <talus/sdk/element.hpp>
#include <talus/sdk/schema.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace talus::beam {
namespace {

using talus::sdk::required_parameter;
using talus::sdk::state_variable;

/// The reference frame [E1 E2 E3] of element e: E1 along N1-N2, E2 (local s) in the plane of
/// N1, N2 and the orientation node N3. Without N3 (the core repeats N1) the reference vector is
/// the global Y axis, or the global Z axis for an element within 0.1 % of parallel to Y (the
/// rule Radioss documents for LS-DYNA decks; for symmetric sections any choice is equivalent).
bool reference_frame(const talus_element_block& block, int e, Frame& frame, double& length) {
  const int ld = block.ld;
  const int32_t n1 = block.connectivity[e], n2 = block.connectivity[ld + e],
                n3 = block.connectivity[2 * ld + e];
  auto point = [&](int32_t node) {
    return Vector{block.reference_coordinates[0][node], block.reference_coordinates[1][node],
                  block.reference_coordinates[2][node]};
  };
  const Vector axis = point(n2) - point(n1);
  length = norm(axis);
  if (!(length > 0.0)) return false;
  const Vector e1 = (1.0 / length) * axis;
  Vector reference = Vector{0.0, 1.0, 0.0};
  if (n3 != n1 && n3 != n2) {
    reference = point(n3) - point(n1);
  } else if (std::fabs(e1[1]) > 0.999) {
    reference = Vector{0.0, 0.0, 1.0};
  }
  Vector e3 = cross(e1, reference);
  const double e3_length = norm(e3);
  if (!(e3_length > 1e-8 * norm(reference))) return false;
  e3 = (1.0 / e3_length) * e3;
  frame = {e1, cross(e3, e1), e3};
  return true;
}

/// E and G of the block's material: only *MAT_ELASTIC gives a resultant beam its response.
bool elastic_moduli(const talus_element_block& block, double& youngs_modulus, double& shear_modulus) {
  if (std::strcmp(block.material->name, "elastic") != 0) return false;
  youngs_modulus = material_parameter(block, "E");
  const double poisson_ratio = material_parameter(block, "nu");
  shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  return std::isfinite(youngs_modulus) && std::isfinite(shear_modulus);
}

int refuse_material(const talus_element_block& block) {
  *block.failed_item = 0;
  std::snprintf(
      block.message, block.message_capacity,
      "the resultant beam (*SECTION_BEAM ELFORM 2) takes E and G from an elastic material (*MAT_ELASTIC); "
      "material kind '%s' is not supported by it (use ELFORM 3 trusses for other materials)",
      block.material->name);
  return TALUS_STATUS_INVALID_INPUT;
}

int bad_geometry(const talus_element_block& block, int e) {
  *block.failed_item = e;
  std::snprintf(block.message, block.message_capacity,
                "beam of zero length, or its orientation node N3 lies on the beam axis");
  return TALUS_STATUS_INVALID_INPUT;
}

struct SectionValues {
  double area, inertia_s, inertia_t, torsion, shear_area, mass_per_length;
};

SectionValues section_values(const talus_element_block& block) {
  const double* p = block.section_props;
  SectionValues section{p[area], p[inertia_ss], p[inertia_tt], p[torsion_constant], p[shear_area], 0.0};
  // J = 0 (blank): the polar moment ISS + ITT, exact for a circular section.
  if (section.torsion == 0.0) section.torsion = section.inertia_s + section.inertia_t;
  section.mass_per_length = block.density * section.area + p[nonstructural_mass];
  return section;
}

/// Nodal rotary inertia (one scalar per node, see the README): 3 rho L max(ISS, ITT), six times
/// the lumped physical value rho L I / 2 about a transverse axis, so that the rotational modes of
/// a slender element (L > 5 r) do not govern the time step. It exceeds the polar value
/// rho L (ISS + ITT) / 2, so no axis gets less than its physical share.
double rotary_inertia(double density, double length, const SectionValues& section) {
  return 3.0 * density * length * std::max(section.inertia_s, section.inertia_t);
}

struct BelytschkoSchwerBeam {
  static int compute_mass(const talus_element_block& block, double* nodal_mass) {
    double youngs_modulus = 0.0, shear_modulus = 0.0;
    if (!elastic_moduli(block, youngs_modulus, shear_modulus)) return refuse_material(block);
    const SectionValues section = section_values(block);
    if (!(section.area > 0.0 && section.inertia_s > 0.0 && section.inertia_t > 0.0)) {
      std::snprintf(block.message, block.message_capacity,
                    "*SECTION_BEAM ELFORM 2 needs positive A, ISS and ITT (given %g, %g, %g)", section.area,
                    section.inertia_s, section.inertia_t);
      return TALUS_STATUS_INVALID_INPUT;
    }
    const int ld = block.ld;
    for (int e = 0; e < block.n; ++e) {
      Frame frame;
      double length = 0.0;
      if (!reference_frame(block, e, frame, length)) return bad_geometry(block, e);
      const double mass = 0.5 * section.mass_per_length * length;
      const double inertia = rotary_inertia(block.density, length, section);
      for (int a = 0; a < 2; ++a) {
        nodal_mass[a * ld + e] = mass;
        nodal_mass[(3 + a) * ld + e] = inertia;
      }
      nodal_mass[2 * ld + e] = nodal_mass[5 * ld + e] = 0.0;  // the orientation node
    }
    return TALUS_STATUS_OK;
  }

  static int compute_forces(const talus_element_block& block) {
    *block.failed_item = -1;
    double youngs_modulus = 0.0, shear_modulus = 0.0;
    if (!elastic_moduli(block, youngs_modulus, shear_modulus)) return refuse_material(block);
    const SectionValues section = section_values(block);
    const int ld = block.ld;
    const double dt = block.dt;
    const int32_t* alive = talus::sdk::element_alive(block);
    for (int e = 0; e < block.n; ++e) {
      const double* state_old = block.element_state_old;
      double* state = block.element_state_new;
      for (int row = 0; row < 6 * 3; ++row) block.forces[row * ld + e] = 0.0;
      block.hourglass_energy_increment[e] = 0.0;
      if (alive != nullptr && alive[e] == 0) {
        for (int k = 0; k < n_beam_state; ++k) state[k * ld + e] = state_old[k * ld + e];
        block.internal_energy_increment[e] = 0.0;
        block.stable_time_step[e] = HUGE_VAL;
        continue;
      }
      Frame reference;
      double length = 0.0;
      if (!reference_frame(block, e, reference, length)) return bad_geometry(block, e);
      // 1. Nodal rotations.
      Quaternion rotation[2];
      Vector position[2];
      for (int a = 0; a < 2; ++a) {
        const int32_t node = block.connectivity[a * ld + e];
        const int first = a == 0 ? rotation_1 : rotation_2;
        const Quaternion old{state_old[first * ld + e], state_old[(first + 1) * ld + e],
                             state_old[(first + 2) * ld + e], state_old[(first + 3) * ld + e]};
        const Vector omega{block.angular_velocities[0][node], block.angular_velocities[1][node],
                           block.angular_velocities[2][node]};
        rotation[a] = normalized(multiply(quaternion_of_rotation_vector(dt * omega), old));
        for (int c = 0; c < 4; ++c) state[(first + c) * ld + e] = rotation[a][static_cast<size_t>(c)];
        position[a] = {block.coordinates[0][node], block.coordinates[1][node], block.coordinates[2][node]};
      }
      // 2. Element frame at x(n+1).
      const Vector axis = position[1] - position[0];
      const double current_length = norm(axis);
      if (!(current_length > 0.0)) return bad_geometry(block, e);
      const Vector e1 = (1.0 / current_length) * axis;
      const Vector mean_s = rotate(rotation[0], reference[1]) + rotate(rotation[1], reference[1]);
      Vector e3 = cross(e1, mean_s);
      if (!(norm(e3) > 1e-12 * norm(mean_s))) {
        // The nodal triads' mean s axis lies along the element: bent or twisted by about 90
        // degrees within one element, far outside what a two-node beam can represent.
        *block.failed_item = e;
        std::snprintf(
            block.message, block.message_capacity,
            "beam deformed beyond its range: the nodal triads turned about 90 degrees against the axis");
        return TALUS_STATUS_ERROR;
      }
      e3 = (1.0 / norm(e3)) * e3;
      const Frame frame{e1, cross(e3, e1), e3};
      // 3. Deformations: elongation and the nodal triads' rotations relative to the frame.
      const double elongation =
          (current_length * current_length - length * length) / (current_length + length);
      Vector theta[2];
      for (int a = 0; a < 2; ++a) {
        Frame relative;
        for (int j = 0; j < 3; ++j)
          relative[static_cast<size_t>(j)] =
              to_local(frame, rotate(rotation[a], reference[static_cast<size_t>(j)]));
        theta[a] = rotation_vector(relative);
      }
      // 4. Resultants. Plane of theta_s (bending about s, deflection along t) uses ISS, theta_t ITT.
      const double axial = youngs_modulus * section.area * elongation / length;
      const double twist = theta[1][0] - theta[0][0];
      const double torsion_moment = shear_modulus * section.torsion * twist / length;
      auto bending = [&](double inertia, double theta1, double theta2, double& moment1, double& moment2) {
        const double phi =
            section.shear_area > 0.0
                ? 12.0 * youngs_modulus * inertia / (shear_modulus * section.shear_area * length * length)
                : 0.0;
        const double stiffness = youngs_modulus * inertia / (length * (1.0 + phi));
        moment1 = stiffness * ((4.0 + phi) * theta1 + (2.0 - phi) * theta2);
        moment2 = stiffness * ((2.0 - phi) * theta1 + (4.0 + phi) * theta2);
      };
      double ms1, ms2, mt1, mt2;
      bending(section.inertia_s, theta[0][1], theta[1][1], ms1, ms2);
      bending(section.inertia_t, theta[0][2], theta[1][2], mt1, mt2);
      // 5. Local internal forces K d (node 1; node 2's force is the opposite): the shear forces
      // balance the end moments over the current length.
      const Vector force_1{-axial, (mt1 + mt2) / current_length, -(ms1 + ms2) / current_length};
      const Vector moment_1{-torsion_moment, ms1, mt1}, moment_2{torsion_moment, ms2, mt2};
      const Vector f1 = to_global(frame, force_1), m1 = to_global(frame, moment_1),
                   m2 = to_global(frame, moment_2);
      for (int d = 0; d < 3; ++d) {
        block.forces[d * ld + e] = -f1[static_cast<size_t>(d)];
        block.forces[(3 + d) * ld + e] = -m1[static_cast<size_t>(d)];
        block.forces[(6 + d) * ld + e] = f1[static_cast<size_t>(d)];
        block.forces[(9 + d) * ld + e] = -m2[static_cast<size_t>(d)];
      }
      const double energy = 0.5 * (axial * elongation + torsion_moment * twist + ms1 * theta[0][1] +
                                   ms2 * theta[1][1] + mt1 * theta[0][2] + mt2 * theta[1][2]);
      block.internal_energy_increment[e] = energy - state_old[strain_energy * ld + e];
      state[strain_energy * ld + e] = energy;
      state[axial_force * ld + e] = axial;
      state[torque * ld + e] = torsion_moment;
      state[moment_s1 * ld + e] = ms1;
      state[moment_t1 * ld + e] = mt1;
      state[moment_s2 * ld + e] = ms2;
      state[moment_t2 * ld + e] = mt2;
      // Axial stress where a solid keeps sigma_xx (local axes: the beam axis first).
      for (int c = 0; c < 6; ++c) block.stress_new[c * ld + e] = 0.0;
      block.stress_new[e] = axial / section.area;
      block.volume[e] = section.area * current_length;
      // Stable step 2 / omega_max of the element with its lumped masses (see the README): axial
      // 2 k / m, bending EI / L^3 (24 / m + 6 L^2 / I_r) (the Euler-Bernoulli bound, stiffer than
      // with shear), torsion 2 G J / (L I_r).
      const double mass = 0.5 * section.mass_per_length * length;
      const double inertia = rotary_inertia(block.density, length, section);
      const double largest_bending = std::max(section.inertia_s, section.inertia_t);
      const double omega_squared = std::max({2.0 * youngs_modulus * section.area / (length * mass),
                                             youngs_modulus * largest_bending / (length * length * length) *
                                                 (24.0 / mass + 6.0 * length * length / inertia),
                                             2.0 * shear_modulus * section.torsion / (length * inertia)});
      block.stable_time_step[e] = 2.0 / std::sqrt(omega_squared);
    }
    return TALUS_STATUS_OK;
  }
};

constexpr std::array<talus_parameter, n_beam_section> beam_section_parameters = {
    head_parameters[0],
    head_parameters[1],
    head_parameters[2],
    head_parameters[3],
    head_parameters[4],
    head_parameters[5],
    required_parameter("A", "Cross-sectional area", "area", {0.0, no_upper_bound}),
    required_parameter("ISS", "Area moment of inertia about the local s axis", "length^4",
                       {0.0, no_upper_bound}),
    required_parameter("ITT", "Area moment of inertia about the local t axis", "length^4",
                       {0.0, no_upper_bound}),
    parameter("J", "Torsional constant; blank or 0: ISS + ITT (exact for a circular section)", "length^4",
              0.0, {0.0, no_upper_bound}),
    parameter("SA", "Shear area; blank or 0: no transverse shear deformation (Euler-Bernoulli)", "area", 0.0,
              {0.0, no_upper_bound}),
    parameter("IST", "Product of inertia: only 0 (principal axes) is supported", "length^4", 0.0,
              {0.0, 0.0})};

constexpr std::array<talus_card_field, 14> beam_section_fields = {
    head_fields[0],      head_fields[1],    head_fields[2],     head_fields[3],     head_fields[4],
    head_fields[5],      head_fields[6],    head_fields[7],     field(1, 10, "A"),  field(1, 10, "ISS"),
    field(1, 10, "ITT"), field(1, 10, "J"), field(1, 10, "SA"), field(1, 10, "IST")};

constexpr std::array<talus_state_variable, n_beam_state> beam_state = {
    state_variable("rotation_1_w", "node 1 rotation quaternion, scalar part", "-", 1.0),
    state_variable("rotation_1_x", "node 1 rotation quaternion, x", "-"),
    state_variable("rotation_1_y", "node 1 rotation quaternion, y", "-"),
    state_variable("rotation_1_z", "node 1 rotation quaternion, z", "-"),
    state_variable("rotation_2_w", "node 2 rotation quaternion, scalar part", "-", 1.0),
    state_variable("rotation_2_x", "node 2 rotation quaternion, x", "-"),
    state_variable("rotation_2_y", "node 2 rotation quaternion, y", "-"),
    state_variable("rotation_2_z", "node 2 rotation quaternion, z", "-"),
    state_variable("strain_energy", "elastic energy stored in the element", "energy"),
    state_variable("axial_force", "axial force N (tension positive)", "force", 0.0, TALUS_STATE_OUTPUT),
    state_variable("torque", "torsional moment", "force*length", 0.0, TALUS_STATE_OUTPUT),
    state_variable("moment_s1", "bending moment about the local s axis at node 1", "force*length", 0.0,
                   TALUS_STATE_OUTPUT),
    state_variable("moment_t1", "bending moment about the local t axis at node 1", "force*length", 0.0,
                   TALUS_STATE_OUTPUT),
    state_variable("moment_s2", "bending moment about the local s axis at node 2", "force*length", 0.0,
                   TALUS_STATE_OUTPUT),
    state_variable("moment_t2", "bending moment about the local t axis at node 2", "force*length", 0.0,
                   TALUS_STATE_OUTPUT)};

constexpr int32_t beam_formulations[] = {2};

constexpr talus_element_kind beam_kind = {
    sizeof(talus_element_kind),
    "belytschko_schwer_beam",
    "Belytschko-Schwer co-rotational resultant beam: elastic axial, torsion and bending resultants "
    "(Euler-Bernoulli, or Timoshenko with a shear area) in a frame that follows the element; "
    "lumped mass and scaled rotary inertia.",
    "*ELEMENT_BEAM",
    "*SECTION_BEAM",
    beam_formulations,
    1,
    /* n_nodes: N1, N2 and the orientation node */ 3,
    /* n_integration_points */ 1,
    beam_state.data(),
    n_beam_state,
    TALUS_KINEMATICS_STRAIN_INCREMENT,
    &talus::sdk::element_mass_entry<BelytschkoSchwerBeam>,
    &talus::sdk::element_forces_entry<BelytschkoSchwerBeam>,
    /* workspace_size */ nullptr,
    /* n_node_dofs */ 6,
    /* vtk_cell_type: line */ 3,
    /* n_section_cards */ 2,
    beam_section_parameters.data(),
    n_beam_section,
    beam_section_fields.data(),
    beam_section_fields.size(),
    /* n_element_data */ 0,
    /* integration_points: fixed */ nullptr,
    /* no nodal fields */ 0,
    nullptr};

}  // namespace

const talus_element_kind& belytschko_schwer_beam_kind() {
  return beam_kind;
}

}  // namespace talus::beam
