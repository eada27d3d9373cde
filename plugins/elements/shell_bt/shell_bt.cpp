// Belytschko-Tsay four-node shell (LS-DYNA *SECTION_SHELL ELFORM 2, and 0 read as 2): a
// co-rotational flat element with one in-plane integration point, NIP points through the thickness,
// Mindlin transverse shear scaled by SHRF, and the Belytschko-Tsay hourglass control of the
// membrane, out-of-plane (w) and bending (theta) modes (Belytschko, Lin, Tsay 1984, Comput Meth Appl
// Mech Eng 42:225-251; LS-DYNA theory manual, "Belytschko-Tsay shell" and its hourglass section).
//
// Per element and cycle:
//  1. local frame and gradient operator at the mid-step geometry x(n+1/2); local velocities v and
//     angular velocities theta; membrane, curvature and transverse shear increments
//       d_xx = B1 v_x + z B1 th_y,  d_yy = B2 v_y - z B2 th_x,
//       2 d_xy = B2 v_x + B1 v_y + z (B2 th_y - B1 th_x),
//       2 d_xz = B1 v_z + th_y(centre),  2 d_yz = B2 v_z - th_x(centre)          (sums over nodes);
//  2. at each point through the thickness the material updates the local stress under plane
//     stress (sigma_zz = 0, see plane_stress.hpp); stress is kept in the global frame and turned
//     into the element's local frame with the frame stored at t(n), so the local components are
//     carried with the element (co-rotational);
//  3. resultants N = int sigma dz, M = int z sigma dz, Q = SHRF int sigma_z dz and the nodal
//     forces and moments of virtual power at x(n+1):
//       f_x = -A (B1 N_xx + B2 N_xy), f_y = -A (B2 N_yy + B1 N_xy), f_z = -A (B1 Q_x + B2 Q_y),
//       m_x = A (B2 M_yy + B1 M_xy + w_I Q_y), m_y = -A (B1 M_xx + B2 M_xy + w_I Q_x), m_z = 0;
//  4. hourglass (stiffness form), rates q = gamma . (v_x, v_y, v_z, th_x, th_y) and generalised
//     forces dQ = k q dt, k_membrane = r E t A (B.B) / 8, k_theta = r E t^3 A (B.B) / 192,
//     k_w = r kappa G t^3 A (B.B)^2 / 12, r = QM of *HOURGLASS;
//  5. stable time step L / c, L = A / longest side (2A / longest side for a triangle).
#include "plane_stress.hpp"
#include "shell_geometry.hpp"
#include "through_thickness.hpp"

#include <talus/sdk/element.hpp>
#include <talus/sdk/schema.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <new>
#include <stdexcept>
#include <vector>

namespace {

using namespace talus::shell_bt;

/// Section parameters, in schema order.
enum SectionParameter : int {
  shear_factor = 0,
  points_through_thickness,
  quadrature_rule,
  composite,
  thickness_1,
  thickness_2,
  thickness_3,
  thickness_4,
  reference_surface,
  area_mass,
  n_section_parameters
};

/// Element state: the local frame at t(n) (rows e1, e2, e3), the hourglass generalised forces
/// (membrane x, y, out-of-plane w, bending theta x, theta y) in that frame, the reference area.
enum ElementState : int { frame_first = 0, hourglass_first = 9, reference_area = 14, n_element_state = 15 };

constexpr int n_nodes = 4;

/// How the section's points lie through the thickness.
ThicknessRule section_rule(const double* props) {
  int n = static_cast<int>(props[points_through_thickness]);
  if (n == 0) n = 2;  // LS-DYNA: NIP = 0 is two points
  if (props[quadrature_rule] == 1.0 && n >= 2) return trapezoidal_rule(n);
  return gauss_rule(n);
}

uint32_t integration_points(const double* props) {
  return props == nullptr ? 2u : static_cast<uint32_t>(section_rule(props).n);
}

/// The four nodal thicknesses of element e: the _THICKNESS values where given, else the section's
/// (T2..T4 blank take T1).
std::array<double, 4> nodal_thickness(const talus_element_block& block, int e) {
  const double* props = block.section_props;
  std::array<double, 4> t{};
  for (int a = 0; a < 4; ++a) {
    double section_value = props[thickness_1 + a];
    if (section_value == 0.0) section_value = props[thickness_1];
    const double element_value = block.element_data ? block.element_data[a * block.ld + e] : 0.0;
    t[a] = element_value > 0.0 ? element_value : section_value;
  }
  return t;
}

bool is_triangle(const talus_element_block& block, int e) {
  return block.connectivity[2 * block.ld + e] == block.connectivity[3 * block.ld + e];
}

/// The element's mean thickness (one in-plane point: the thickness at the centre).
double element_thickness(const talus_element_block& block, int e) {
  const auto t = nodal_thickness(block, e);
  return is_triangle(block, e) ? (t[0] + t[1] + t[2]) / 3.0 : 0.25 * (t[0] + t[1] + t[2] + t[3]);
}

std::array<Vector3, 4> gather(const talus_element_block& block, const double* const* arrays, int e) {
  std::array<Vector3, 4> out{};
  for (int a = 0; a < n_nodes; ++a) {
    const int32_t node = block.connectivity[a * block.ld + e];
    for (int i = 0; i < 3; ++i) out[a][i] = arrays[i][node];
  }
  return out;
}

int fail(const talus_element_block& block, int element, int status, const char* what, double value) {
  *block.failed_item = element;
  std::snprintf(block.message, block.message_capacity, "%s (%g)", what, value);
  return status;
}

/// What pass 1 leaves for each element.
struct ElementKinematics {
  ShellGeometry now;                                          // at x(n+1), for forces
  double membrane[3] = {}, curvature[3] = {}, shear[2] = {};  // increments over the step
  double hourglass_rate[5] = {};  // gamma . (v_x, v_y, v_z, th_x, th_y), frame at n+1
  double mid_area = 0.0, thickness = 0.0;
  std::array<Vector3, 3> old_frame{};  // the frame the stored stress was turned with
  double resultant_n[3] = {}, resultant_m[3] = {}, resultant_q[2] = {};  // xx yy xy; xx yy xy; xz yz
  double wave_speed = 0.0, internal_work = 0.0;
  int failed_points = 0;
};

/// Step 1 for element e; false for a degenerate geometry.
bool element_kinematics(const talus_element_block& block, int e, ElementKinematics& k) {
  const bool alive = talus::sdk::element_alive(block) == nullptr || talus::sdk::element_alive(block)[e] != 0;
  const bool triangle = is_triangle(block, e);
  std::array<Vector3, 4> x = gather(block, alive ? block.coordinates : block.reference_coordinates, e);
  std::array<Vector3, 4> v{}, w{};
  if (alive) {
    v = gather(block, block.velocities, e);
    w = gather(block, block.angular_velocities, e);
  }
  const double dt = block.dt;
  std::array<Vector3, 4> mid = x;
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i) mid[a][i] -= 0.5 * dt * v[a][i];
  ShellGeometry g;
  if (!shell_geometry(mid, triangle, g) || !shell_geometry(x, triangle, k.now)) return false;
  k.mid_area = g.area;
  k.thickness = element_thickness(block, e);
  double lx = 0, ly = 0, lxy = 0, kx = 0, ky = 0, kxy = 0, gxz = 0, gyz = 0;
  for (int a = 0; a < 4; ++a) {
    const Vector3 vl = to_local(g, v[a]), wl = to_local(g, w[a]);
    lx += g.bx[a] * vl[0];
    ly += g.by[a] * vl[1];
    lxy += g.by[a] * vl[0] + g.bx[a] * vl[1];
    kx += g.bx[a] * wl[1];
    ky -= g.by[a] * wl[0];
    kxy += g.by[a] * wl[1] - g.bx[a] * wl[0];
    gxz += g.bx[a] * vl[2] + g.centre_weight[a] * wl[1];
    gyz += g.by[a] * vl[2] - g.centre_weight[a] * wl[0];
  }
  k.membrane[0] = lx * dt, k.membrane[1] = ly * dt, k.membrane[2] = lxy * dt;
  k.curvature[0] = kx * dt, k.curvature[1] = ky * dt, k.curvature[2] = kxy * dt;
  k.shear[0] = gxz * dt, k.shear[1] = gyz * dt;
  for (double& rate : k.hourglass_rate) rate = 0.0;
  for (int a = 0; a < 4; ++a) {
    const Vector3 vl = to_local(k.now, v[a]), wl = to_local(k.now, w[a]);
    const double values[5] = {vl[0], vl[1], vl[2], wl[0], wl[1]};
    for (int m = 0; m < 5; ++m) k.hourglass_rate[m] += k.now.gamma[a] * values[m];
  }
  const double* state = block.element_state_old;
  double frame_norm = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      k.old_frame[r][c] = state[(frame_first + 3 * r + c) * block.ld + e];
      frame_norm += k.old_frame[r][c] * k.old_frame[r][c];
    }
  if (frame_norm == 0.0) k.old_frame = k.now.frame;  // first cycle: no stress to turn yet
  return true;
}

/// The block's scratch, carved out of the core's workspace: ElementKinematics for ld elements,
/// then the material point arrays of one layer (plane_stress.hpp).
struct Scratch {
  ElementKinematics* elements = nullptr;
  PlaneStressScratch points;
};

uint64_t kinematics_bytes(int32_t ld) {
  return (static_cast<uint64_t>(ld) * sizeof(ElementKinematics) + 63) / 64 * 64;
}

uint64_t workspace_bytes(int32_t ld, const talus_material_kind* material) {
  return kinematics_bytes(ld) + plane_stress_scratch_bytes(ld, material ? material->n_state_variables : 0);
}

Scratch carve_scratch(const talus_element_block& block) {
  if (block.workspace == nullptr || block.workspace_size < workspace_bytes(block.ld, block.material))
    throw std::runtime_error("the core handed shell_bt too small a workspace");
  Scratch s;
  s.elements = static_cast<ElementKinematics*>(block.workspace);
  for (int e = 0; e < block.ld; ++e) new (&s.elements[e]) ElementKinematics();
  s.points = carve_plane_stress_scratch(static_cast<char*>(block.workspace) + kinematics_bytes(block.ld),
                                        block.ld, block.material->n_state_variables);
  return s;
}

/// Step 2 for integration point p of every element; accumulates resultants and work.
int update_layer(const talus_element_block& block, Scratch& s, const ThicknessRule& rule, int p) {
  const int n = block.n, ld = block.ld;
  const double zeta = rule.zeta[p], weight = rule.weight[p];
  const uint32_t n_state = block.material->n_state_variables;
  PlaneStressScratch& points = s.points;
  for (int e = 0; e < n; ++e) {
    const ElementKinematics& k = s.elements[e];
    const double z = 0.5 * zeta * k.thickness;
    points.strain_increment[0 * ld + e] = k.membrane[0] + z * k.curvature[0];
    points.strain_increment[1 * ld + e] = k.membrane[1] + z * k.curvature[1];
    points.strain_increment[2 * ld + e] = 0.0;  // found by the plane-stress iteration
    points.strain_increment[3 * ld + e] = k.membrane[2] + z * k.curvature[2];
    points.strain_increment[4 * ld + e] = k.shear[1];
    points.strain_increment[5 * ld + e] = k.shear[0];
    std::array<double, 6> global{};
    for (int c = 0; c < 6; ++c) global[c] = block.stress_old[(6 * p + c) * ld + e];
    std::array<double, 6> local = rotate_voigt(k.old_frame, global);
    local[2] = 0.0;  // plane stress, exactly (the frame round trip leaves round-off)
    for (int c = 0; c < 6; ++c) points.stress_old[c * ld + e] = local[c];
    for (uint32_t m = 0; m < n_state; ++m)
      points.state_old[m * ld + e] = block.material_state_old[(n_state * p + m) * ld + e];
    const double reference = block.element_state_new[reference_area * ld + e];
    points.relative_volume[e] = reference > 0.0 ? k.now.area / reference : 1.0;
  }
  const int status = plane_stress_update(block, points, n, ld);
  if (status != TALUS_STATUS_OK) return status;
  const double shrf = block.section_props[shear_factor] > 0.0 ? block.section_props[shear_factor] : 1.0;
  for (int e = 0; e < n; ++e) {
    ElementKinematics& k = s.elements[e];
    const double z = 0.5 * zeta * k.thickness, dz = 0.5 * weight * k.thickness;
    std::array<double, 6> local{};
    for (int c = 0; c < 6; ++c) local[c] = points.stress_new[c * ld + e];
    const std::array<double, 6> global = rotate_voigt(transpose(k.now.frame), local);
    for (int c = 0; c < 6; ++c) block.stress_new[(6 * p + c) * ld + e] = global[c];
    for (uint32_t m = 0; m < n_state; ++m)
      block.material_state_new[(n_state * p + m) * ld + e] = points.state_new[m * ld + e];
    const double in_plane[3] = {local[0], local[1], local[3]};
    for (int c = 0; c < 3; ++c) {
      k.resultant_n[c] += dz * in_plane[c];
      k.resultant_m[c] += dz * z * in_plane[c];
    }
    k.resultant_q[0] += shrf * dz * local[5];
    k.resultant_q[1] += shrf * dz * local[4];
    // Work of the mid-step stress on the increment (transverse shear with the SHRF-scaled stress).
    double work = 0.0;
    for (int c = 0; c < 6; ++c) {
      const double mean = 0.5 * (points.stress_old[c * ld + e] + local[c]) * (c >= 4 ? shrf : 1.0);
      work += mean * points.strain_increment[c * ld + e];
    }
    k.internal_work += work * dz * k.mid_area;
    k.wave_speed = std::max(k.wave_speed, points.wave_speed[e]);
    if (points.failed[e]) ++k.failed_points;
  }
  return TALUS_STATUS_OK;
}

/// Steps 3-5 for element e.
void element_forces(const talus_element_block& block, ElementKinematics& k, int e) {
  const int ld = block.ld;
  const ShellGeometry& g = k.now;
  const double area = g.area, t = k.thickness;
  std::array<Vector3, 4> force{}, moment{};
  for (int a = 0; a < 4; ++a) {
    const double b1 = g.bx[a], b2 = g.by[a], w = g.centre_weight[a];
    force[a] = {-area * (b1 * k.resultant_n[0] + b2 * k.resultant_n[2]),
                -area * (b2 * k.resultant_n[1] + b1 * k.resultant_n[2]),
                -area * (b1 * k.resultant_q[0] + b2 * k.resultant_q[1])};
    moment[a] = {area * (b2 * k.resultant_m[1] + b1 * k.resultant_m[2] + w * k.resultant_q[1]),
                 -area * (b1 * k.resultant_m[0] + b2 * k.resultant_m[2] + w * k.resultant_q[0]), 0.0};
  }
  // Hourglass, stiffness form, in the co-rotational frame. E from the material's dilatational
  // modulus rho c^2 and G = E / 2 (the hourglass coefficients are empirical either way).
  const double coefficient = block.controls->hourglass_coefficient;
  double* stored = block.element_state_new + hourglass_first * ld;
  const double* stored_old = block.element_state_old + hourglass_first * ld;
  double energy = 0.0;
  if (coefficient > 0.0 && !g.triangle) {
    double bb = 0.0;
    for (int a = 0; a < 4; ++a) bb += g.bx[a] * g.bx[a] + g.by[a] * g.by[a];
    const double density = block.density;
    const double modulus = density * k.wave_speed * k.wave_speed, shear_modulus = 0.5 * modulus;
    const double shrf = block.section_props[shear_factor] > 0.0 ? block.section_props[shear_factor] : 1.0;
    const double membrane = coefficient * modulus * t * area * bb / 8.0;
    const double bending = coefficient * modulus * t * t * t * area * bb / 192.0;
    const double transverse = coefficient * shrf * shear_modulus * t * t * t * area * bb * bb / 12.0;
    const double stiffness[5] = {membrane, membrane, transverse, bending, bending};
    for (int m = 0; m < 5; ++m) {
      const double old_value = stored_old[m * ld + e];
      const double new_value = old_value + stiffness[m] * k.hourglass_rate[m] * block.dt;
      stored[m * ld + e] = new_value;
      energy += 0.5 * (old_value + new_value) * k.hourglass_rate[m] * block.dt;
      for (int a = 0; a < 4; ++a) {
        const double f = -g.gamma[a] * new_value;
        if (m < 3)
          force[a][m] += f;
        else
          moment[a][m - 3] += f;
      }
    }
  } else {
    for (int m = 0; m < 5; ++m) stored[m * ld + e] = 0.0;
  }
  for (int a = 0; a < 4; ++a) {
    const Vector3 f = to_global(g, force[a]), m = to_global(g, moment[a]);
    for (int i = 0; i < 3; ++i) {
      block.forces[(6 * a + i) * ld + e] = f[i];
      block.forces[(6 * a + 3 + i) * ld + e] = m[i];
    }
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) block.element_state_new[(frame_first + 3 * r + c) * ld + e] = g.frame[r][c];
  block.internal_energy_increment[e] = k.internal_work;
  block.hourglass_energy_increment[e] = energy;
  block.volume[e] = area * t;
  block.stable_time_step[e] = k.wave_speed > 0.0 ? g.characteristic_length / k.wave_speed : HUGE_VAL;
}

struct ShellBt {
  static int compute_mass(const talus_element_block& block, double* nodal_mass) {
    const int ld = block.ld;
    for (int e = 0; e < block.n; ++e) {
      ShellGeometry g;
      const bool triangle = is_triangle(block, e);
      if (!shell_geometry(gather(block, block.reference_coordinates, e), triangle, g))
        return fail(block, e, TALUS_STATUS_INVALID_INPUT, "shell of zero area in the reference configuration",
                    g.area);
      const double t = element_thickness(block, e);
      if (!(t > 0.0))
        return fail(block, e, TALUS_STATUS_INVALID_INPUT,
                    "shell thickness must be positive (T1 of *SECTION_SHELL or THIC of "
                    "*ELEMENT_SHELL_THICKNESS)",
                    t);
      // Lumped: rho A t (plus the section's non-structural mass MAREA A) shared equally by the
      // element's distinct nodes (Belytschko, Lin, Tsay 1984).
      const double mass = (block.density * t + block.section_props[area_mass]) * g.area;
      // Rotary inertia scaled so the rotations do not limit the step: m (t^2/12 + A/8) per node,
      // the physical m t^2 / 12 plus a term of the element size (see README).
      const double inertia_factor = t * t / 12.0 + g.area / 8.0;
      for (int a = 0; a < 4; ++a) {
        const double share = g.centre_weight[a] * mass;
        nodal_mass[a * ld + e] = share;
        nodal_mass[(n_nodes + a) * ld + e] = share * inertia_factor;
      }
    }
    return TALUS_STATUS_OK;
  }

  static int compute_forces(const talus_element_block& block) {
    Scratch s = carve_scratch(block);
    *block.failed_item = -1;
    const int n = block.n, ld = block.ld;
    for (int e = 0; e < n; ++e)
      if (!element_kinematics(block, e, s.elements[e]))
        return fail(block, e, TALUS_STATUS_NEGATIVE_VOLUME, "shell element degenerated (zero area)",
                    s.elements[e].now.area);
    for (int e = 0; e < n; ++e) {
      double& reference = block.element_state_new[reference_area * ld + e];
      reference = block.element_state_old[reference_area * ld + e];
      if (!(reference > 0.0)) {
        ShellGeometry g;
        shell_geometry(gather(block, block.reference_coordinates, e), is_triangle(block, e), g);
        reference = g.area;
      }
    }
    const ThicknessRule rule = section_rule(block.section_props);
    for (int p = 0; p < rule.n; ++p)
      if (const int status = update_layer(block, s, rule, p); status != TALUS_STATUS_OK) return status;
    int32_t* element_failed = talus::sdk::element_failed(block);
    const int32_t* alive = talus::sdk::element_alive(block);
    for (int e = 0; e < n; ++e) {
      element_forces(block, s.elements[e], e);
      // Deletion policy (LS-DYNA's default for shells): the element fails when all its points
      // through the thickness have failed.
      if (element_failed != nullptr && (alive == nullptr || alive[e] != 0) &&
          s.elements[e].failed_points >= rule.n) {
        element_failed[e] = 1;
        std::snprintf(block.message, block.message_capacity, "material '%s': %s", block.material->name,
                      s.points.message[0] ? s.points.message : "all points through the thickness failed");
      }
      if (alive != nullptr && alive[e] == 0) {
        for (int row = 0; row < 6 * n_nodes; ++row) block.forces[row * ld + e] = 0.0;
        block.internal_energy_increment[e] = block.hourglass_energy_increment[e] = 0.0;
        block.stable_time_step[e] = HUGE_VAL;
      }
    }
    return TALUS_STATUS_OK;
  }
};

using talus::sdk::field;
using talus::sdk::parameter;
using talus::sdk::state_variable;

constexpr double unbounded = talus::sdk::no_upper_bound;
constexpr std::array<talus_parameter, n_section_parameters> section_parameters = {
    parameter("shear_factor", "SHRF: transverse shear correction factor (0 or blank: 1; 5/6 is usual)", "-",
              1.0, {0.0, unbounded}),
    parameter("integration_points", "NIP: integration points through the thickness, 1 to 10 (0: 2)", "-", 2.0,
              {0.0, 10.0}, TALUS_PARAMETER_INTEGER),
    parameter("quadrature_rule",
              "QR: 0 Gauss-Legendre, 1 trapezoidal with points on both surfaces (user rules, QR < 0, "
              "are not supported)",
              "-", 0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER),
    parameter("composite", "ICOMP: only 0 (layered composites with ply angles, ICOMP = 1, are not supported)",
              "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
    parameter("thickness_1", "T1: shell thickness at node 1", "length", 0.0, {0.0, unbounded}),
    parameter("thickness_2", "T2: shell thickness at node 2 (0: T1)", "length", 0.0, {0.0, unbounded}),
    parameter("thickness_3", "T3: shell thickness at node 3 (0: T1)", "length", 0.0, {0.0, unbounded}),
    parameter("thickness_4", "T4: shell thickness at node 4 (0: T1)", "length", 0.0, {0.0, unbounded}),
    parameter("reference_surface",
              "NLOC: only 0, the mid-surface (offset reference surfaces, NLOC != 0, are not supported)", "-",
              0.0, {0.0, 0.0}),
    parameter("area_mass", "MAREA: non-structural mass per unit area, lumped with the element's", "mass/area",
              0.0, {0.0, unbounded})};

// *SECTION_SHELL card 1: SECID ELFORM SHRF NIP PROPT QR/IRID ICOMP SETYP; card 2: T1 T2 T3 T4
// NLOC MAREA IDOF EDGSET (LS-DYNA keyword manual, vol. I). PROPT (print option), SETYP (2D solid
// type), IDOF (thick shells) and EDGSET (edge nodes for ELFORM 16 strains) do not apply here.
constexpr std::array<talus_card_field, 16> section_fields = {field(0, 10, "id"),
                                                             field(0, 10, nullptr),
                                                             field(0, 10, "shear_factor"),
                                                             field(0, 10, "integration_points"),
                                                             field(0, 10, nullptr),
                                                             field(0, 10, "quadrature_rule"),
                                                             field(0, 10, "composite"),
                                                             field(0, 10, nullptr),
                                                             field(1, 10, "thickness_1"),
                                                             field(1, 10, "thickness_2"),
                                                             field(1, 10, "thickness_3"),
                                                             field(1, 10, "thickness_4"),
                                                             field(1, 10, "reference_surface"),
                                                             field(1, 10, "area_mass"),
                                                             field(1, 10, nullptr),
                                                             field(1, 10, nullptr)};

constexpr int32_t answered_formulations[] = {0, 2};
constexpr std::array<talus_state_variable, n_element_state> shell_element_state = {
    state_variable("frame_e1_x", "local frame at t(n), e1, x", "-"),
    state_variable("frame_e1_y", "local frame at t(n), e1, y", "-"),
    state_variable("frame_e1_z", "local frame at t(n), e1, z", "-"),
    state_variable("frame_e2_x", "local frame at t(n), e2, x", "-"),
    state_variable("frame_e2_y", "local frame at t(n), e2, y", "-"),
    state_variable("frame_e2_z", "local frame at t(n), e2, z", "-"),
    state_variable("frame_e3_x", "local frame at t(n), normal, x", "-"),
    state_variable("frame_e3_y", "local frame at t(n), normal, y", "-"),
    state_variable("frame_e3_z", "local frame at t(n), normal, z", "-"),
    state_variable("hourglass_membrane_x", "hourglass generalised force, membrane, local x", "force"),
    state_variable("hourglass_membrane_y", "hourglass generalised force, membrane, local y", "force"),
    state_variable("hourglass_w", "hourglass generalised force, out of plane", "force"),
    state_variable("hourglass_theta_x", "hourglass generalised moment, bending, local x", "moment"),
    state_variable("hourglass_theta_y", "hourglass generalised moment, bending, local y", "moment"),
    state_variable("reference_area", "element area in the reference configuration", "area")};

constexpr std::array<talus_element_kind, 1> element_kinds = {talus_element_kind{
    sizeof(talus_element_kind),
    "shell_bt",
    "Belytschko-Tsay four-node shell: co-rotational, one in-plane point, NIP points through the "
    "thickness (Gauss or trapezoidal), plane stress, SHRF-scaled transverse shear, Belytschko-Tsay "
    "hourglass control; triangles as degenerate quadrilaterals (N3 = N4).",
    "*ELEMENT_SHELL",
    "*SECTION_SHELL",
    answered_formulations,
    2,
    n_nodes,
    max_points_through_thickness,
    shell_element_state.data(),
    n_element_state,
    TALUS_KINEMATICS_STRAIN_INCREMENT,
    &talus::sdk::element_mass_entry<ShellBt>,
    &talus::sdk::element_forces_entry<ShellBt>,
    &workspace_bytes,
    /* n_node_dofs */ 6,
    /* vtk_cell_type: quadrilateral */ 9,
    /* n_section_cards */ 2,
    section_parameters.data(),
    n_section_parameters,
    section_fields.data(),
    section_fields.size(),
    /* n_element_data: THIC1..THIC4 */ 4,
    &integration_points,
    /* no nodal fields */ 0,
    nullptr}};

constexpr talus_element_factory element_factory = {sizeof(talus_element_factory), element_kinds.data(),
                                                   element_kinds.size()};

const talus::sdk::PluginTables& plugin_tables() {
  static const talus::sdk::PluginTables tables{nullptr, &element_factory, nullptr, nullptr};
  return tables;
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.elements.shell_bt", "1.0.0", plugin_tables)
