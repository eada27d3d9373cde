// Two-node translational discrete element (LS-DYNA *ELEMENT_DISCRETE with *SECTION_DISCRETE
// DRO = 0): a spring or damper acting along the line N1-N2.
//
// Per element and cycle (LS-DYNA Theory Manual, "Discrete elements and masses"):
//  1. l = |x2 - x1| at t(n+1), unit vector n = (x2 - x1) / l, initial length l0 = |X2 - X1|;
//  2. elongation delta = l - l0 + OFFSET and its rate (v2 - v1) . n with v(n+1/2);
//  3. the material (TALUS_KINEMATICS_ELONGATION) returns the force F (positive in tension), its
//     tangent stiffness k and damping coefficient c; the element scales them by S;
//  4. nodal forces f1 = S F n, f2 = -S F n; internal energy increment S (F_old + F_new) / 2 *
//     rate * dt (stored energy for a spring, dissipated energy for a damper);
//  5. stable time step of the spring-damper between the nodal masses m1, m2 (central difference:
//     for m x'' + c x' + k x = 0, dt <= (2 / omega) (sqrt(1 + xi^2) - xi), omega^2 = k / m,
//     xi = c / (2 sqrt(k m)), which is the same as dt <= 4 m / (c + sqrt(c^2 + 4 k m))), with
//     m = m1 m2 / (m1 + m2), the reduced mass of the two-mass oscillator. A node without mass
//     does not move under force in the core (a = f / m is taken as zero), so with one massless
//     node m is the other node's mass, and with two no limit comes from the element;
//  6. failure: the section's failure deflection FD (delta >= FD > 0 in tension, delta <= FD < 0 in
//     compression) or a failed point of the material deletes the element (erosion).
// The element has no mass of its own: the masses are those of the other elements and point
// masses at its nodes (talus_element_block.nodal_masses, ABI 1.2).
#include <talus/sdk/element.hpp>
#include <talus/sdk/schema.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace {

using talus::sdk::field;
using talus::sdk::no_lower_bound;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;

enum SectionParameter : int { dro = 0, kd, v0, cl, fd, cdl, tdl, n_section_parameters };
enum ElementData : int { scale = 0, offset = 1, n_element_data = 2 };

constexpr std::array<talus_parameter, n_section_parameters> section_parameters = {
    parameter("DRO",
              "Displacement/rotation option: 0 translational spring or damper; torsional (1) is not "
              "supported",
              "-", 0.0, {0.0, 0.0}, TALUS_PARAMETER_INTEGER),
    parameter("KD", "Dynamic magnification factor; not supported, must be 0 (blank)", "-", 0.0, {0.0, 0.0}),
    parameter("V0", "Test velocity of the dynamic magnification; not supported, must be 0 (blank)",
              "velocity", 0.0, {0.0, 0.0}),
    parameter("CL", "Clearance; not supported, must be 0 (blank)", "length", 0.0, {0.0, 0.0}),
    parameter("FD",
              "Failure deflection: the element is deleted when its elongation reaches FD (> 0, tension) or "
              "falls to FD (< 0, compression); 0 none",
              "length", 0.0, {no_lower_bound, no_upper_bound}),
    parameter("CDL", "Compressive deflection limit (a stop); not supported, must be 0 (blank)", "length", 0.0,
              {0.0, 0.0}),
    parameter("TDL", "Tensile deflection limit (a stop); not supported, must be 0 (blank)", "length", 0.0,
              {0.0, 0.0})};

constexpr std::array<talus_card_field, 8> section_fields = {
    // Card 1: SECID DRO KD V0 CL FD; card 2: CDL TDL.
    field(0, 10, "id"), field(0, 10, "DRO"), field(0, 10, "KD"),  field(0, 10, "V0"),
    field(0, 10, "CL"), field(0, 10, "FD"),  field(1, 10, "CDL"), field(1, 10, "TDL")};

/// Scratch rows of the block, carved from the core's workspace.
struct Scratch {
  static constexpr int n_rows = 9;
  static constexpr int message_capacity = 512;
  double *direction[3], *elongation, *rate, *reference_length, *stiffness, *damping;
  int32_t* failed;
  char* message;
};

uint64_t workspace_bytes(int32_t ld, const talus_material_kind*) {
  return static_cast<uint64_t>(Scratch::n_rows) * static_cast<uint64_t>(ld) * sizeof(double) +
         Scratch::message_capacity;
}

Scratch carve_scratch(const talus_element_block& block) {
  if (block.workspace == nullptr || block.workspace_size < workspace_bytes(block.ld, block.material))
    throw std::runtime_error("the core handed the discrete element too small a workspace");
  auto* next = static_cast<double*>(block.workspace);
  auto take = [&]() {
    double* row = next;
    next += block.ld;
    return row;
  };
  Scratch s{};
  for (double*& row : s.direction) row = take();
  s.elongation = take(), s.rate = take(), s.reference_length = take();
  s.stiffness = take(), s.damping = take();
  s.failed = reinterpret_cast<int32_t*>(take());
  s.message = reinterpret_cast<char*>(next);
  s.message[0] = '\0';
  return s;
}

double length_between(const double* const* coordinates, int32_t first, int32_t second, double* difference) {
  double squared = 0.0;
  for (int i = 0; i < 3; ++i) {
    difference[i] = coordinates[i][second] - coordinates[i][first];
    squared += difference[i] * difference[i];
  }
  return std::sqrt(squared);
}

int fail(const talus_element_block& block, int element, int status, const char* what) {
  *block.failed_item = element;
  std::snprintf(block.message, block.message_capacity, "%s", what);
  return status;
}

/// Reduced mass of the two nodes; a massless node is one the core does not move.
double oscillator_mass(const double* masses, int32_t first, int32_t second) {
  if (masses == nullptr) return 0.0;
  const double m1 = masses[first], m2 = masses[second];
  if (m1 > 0.0 && m2 > 0.0) return m1 * m2 / (m1 + m2);
  return m1 > 0.0 ? m1 : (m2 > 0.0 ? m2 : 0.0);
}

const double* nodal_masses_of(const talus_element_block& block) {
  constexpr size_t end = offsetof(talus_element_block, nodal_masses) + sizeof(block.nodal_masses);
  return block.struct_size >= end ? block.nodal_masses : nullptr;
}

struct Discrete {
  static int compute_mass(const talus_element_block& block, double* nodal_mass) {
    for (int e = 0; e < block.n; ++e) {
      double difference[3];
      const int32_t first = block.connectivity[e], second = block.connectivity[block.ld + e];
      if (!(length_between(block.reference_coordinates, first, second, difference) > 0.0))
        return fail(block, e, TALUS_STATUS_INVALID_INPUT,
                    "N1 and N2 coincide: a zero-length discrete element needs an orientation vector (VID), "
                    "which is not supported");
      nodal_mass[e] = nodal_mass[block.ld + e] = 0.0;  // no mass of its own
    }
    return TALUS_STATUS_OK;
  }

  static int compute_forces(const talus_element_block& block) {
    Scratch s = carve_scratch(block);
    *block.failed_item = -1;
    const int n = block.n, ld = block.ld;
    const int32_t* alive = talus::sdk::element_alive(block);
    const double* data = block.element_data;
    for (int e = 0; e < n; ++e) {
      const int32_t first = block.connectivity[e], second = block.connectivity[ld + e];
      double current[3], initial[3];
      const double length = length_between(block.coordinates, first, second, current);
      const double reference = length_between(block.reference_coordinates, first, second, initial);
      // Along the current line; where the nodes meet, along the initial one.
      const double* along = length > 0.0 ? current : initial;
      const double norm = length > 0.0 ? length : reference;
      double rate = 0.0;
      for (int i = 0; i < 3; ++i) {
        s.direction[i][e] = along[i] / norm;
        rate += (block.velocities[i][second] - block.velocities[i][first]) * s.direction[i][e];
      }
      const bool deleted = alive != nullptr && alive[e] == 0;
      s.reference_length[e] = reference;
      s.elongation[e] = deleted ? 0.0 : length - reference + (data ? data[offset * ld + e] : 0.0);
      s.rate[e] = deleted ? 0.0 : rate;
      s.stiffness[e] = s.damping[e] = 0.0;
      s.failed[e] = 0;
    }

    talus_material_block points{};
    points.struct_size = sizeof(points);
    points.n = n;
    points.ld = ld;
    points.time = block.time;
    points.dt = block.dt;
    points.props = block.material_props;
    points.stress_old = block.stress_old;
    points.stress_new = block.stress_new;
    points.state_old = block.material_state_old;
    points.state_new = block.material_state_new;
    points.failed = s.failed;
    points.message = s.message;
    points.message_capacity = Scratch::message_capacity;
    int32_t error_item = -1;
    points.error_item = &error_item;
    points.elongation = s.elongation;
    points.elongation_rate = s.rate;
    points.reference_length = s.reference_length;
    points.stiffness = s.stiffness;
    points.damping = s.damping;
    if (const int status = talus::sdk::call_material(block, points); status != TALUS_STATUS_OK) {
      if (error_item >= 0 && error_item < n) *block.failed_item = error_item;
      return status;
    }

    const double failure_deflection = block.section_props ? block.section_props[fd] : 0.0;
    const double* masses = nodal_masses_of(block);
    int32_t* element_failed = talus::sdk::element_failed(block);
    for (int e = 0; e < n; ++e) {
      const bool deleted = alive != nullptr && alive[e] == 0;
      const double factor = data ? data[scale * ld + e] : 1.0;
      const double force = deleted ? 0.0 : factor * block.stress_new[e];
      const double old_force = deleted ? 0.0 : factor * block.stress_old[e];
      const double k = std::fabs(factor) * s.stiffness[e], c = std::fabs(factor) * s.damping[e];
      if (!(k >= 0.0) || !(c >= 0.0) || !std::isfinite(k) || !std::isfinite(c) || !std::isfinite(force))
        return fail(block, e, TALUS_STATUS_ERROR,
                    "material returned a negative or non-finite force, stiffness or damping");
      for (int i = 0; i < 3; ++i) {
        block.forces[i * ld + e] = force * s.direction[i][e];
        block.forces[(3 + i) * ld + e] = -force * s.direction[i][e];
      }
      block.internal_energy_increment[e] = 0.5 * (old_force + force) * s.rate[e] * block.dt;
      block.hourglass_energy_increment[e] = 0.0;
      block.volume[e] = 0.0;
      const double m = oscillator_mass(masses, block.connectivity[e], block.connectivity[ld + e]);
      block.stable_time_step[e] =
          deleted || !(m > 0.0) || !(k + c > 0.0) ? HUGE_VAL : 4.0 * m / (c + std::sqrt(c * c + 4.0 * k * m));
      if (deleted || element_failed == nullptr) continue;
      const double delta = s.elongation[e];
      const bool deflection_reached = (failure_deflection > 0.0 && delta >= failure_deflection) ||
                                      (failure_deflection < 0.0 && delta <= failure_deflection);
      element_failed[e] = deflection_reached || s.failed[e] != 0 ? 1 : 0;
      if (!element_failed[e] || block.message == nullptr) continue;
      if (deflection_reached)
        std::snprintf(block.message, block.message_capacity,
                      "elongation %g reached the section's failure deflection FD = %g", delta,
                      failure_deflection);
      else
        std::snprintf(block.message, block.message_capacity, "material '%s': %s", block.material->name,
                      s.message[0] ? s.message : "a point failed");
    }
    return TALUS_STATUS_OK;
  }
};

constexpr int32_t answered_formulations[] = {0, 1};  // 1 only to refuse it with DRO's own message

constexpr std::array<talus_element_kind, 1> element_kinds = {talus_element_kind{
    sizeof(talus_element_kind),
    "discrete",
    "Two-node translational spring or damper along N1-N2 (*ELEMENT_DISCRETE, *SECTION_DISCRETE DRO = 0): "
    "force from the elongation by a force-elongation material, no mass of its own, failure deflection FD.",
    "*ELEMENT_DISCRETE",
    "*SECTION_DISCRETE",
    answered_formulations,
    2,
    /* n_nodes */ 2,
    /* n_integration_points */ 1,
    nullptr,
    0,
    TALUS_KINEMATICS_ELONGATION,
    &talus::sdk::element_mass_entry<Discrete>,
    &talus::sdk::element_forces_entry<Discrete>,
    &workspace_bytes,
    /* n_node_dofs */ 3,
    /* vtk_cell_type: line */ 3,
    /* n_section_cards */ 2,
    section_parameters.data(),
    n_section_parameters,
    section_fields.data(),
    static_cast<uint32_t>(section_fields.size()),
    n_element_data,
    /* integration_points: always one */ nullptr,
    /* no nodal fields */ 0,
    nullptr}};

constexpr talus_element_factory element_factory = {sizeof(talus_element_factory), element_kinds.data(),
                                                   element_kinds.size()};

const talus::sdk::PluginTables& plugin_tables() {
  static const talus::sdk::PluginTables tables{nullptr, &element_factory, nullptr, nullptr};
  return tables;
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.elements.discrete", "1.0.0", plugin_tables)
