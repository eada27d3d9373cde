// Two-node truss, and a tension-only cable (LS-DYNA *SECTION_BEAM ELFORM 3).
//
// The material sees the element's axis frame as its global frame: x along the truss, y and z
// across it. Strain-increment materials get the increments; deformation-gradient materials get
// F = diag(l / L, mu, mu) with the lateral stretch mu = exp(lateral log strain), so a fibre
// direction (1, 0, 0) runs along the truss. Per element and cycle:
//  1. axial logarithmic strain increment d_eps = ln(l(n+1) / l(n)), l(n) from x(n) = x(n+1) -
//     dt v(n+1/2); summed it gives exactly ln(l / L);
//  2. uniaxial stress, enforced generically with the block's own material: the two lateral strain
//     increments (or the lateral stretches of F) (equal: every law here is isotropic, and a uniaxial path
//     keeps it transversely isotropic) are found by a secant iteration on the lateral stress sigma_yy, until
//     |sigma_yy| <= 1e-9 |sigma_xx| (uniaxial_tolerance), the same way the material-point
//     driver of the tests does it; one secant step is exact for a linear law;
//  3. axial force N = sigma_xx A, with the current area A = A0 exp(2 eps_lateral); a cable (TONLY
//     = 1) carries max(N, 0): slack in compression, the material still follows the strain so the
//     cable pulls again from where its material is when it is stretched back;
//  4. nodal forces N e on node 1 and -N e on node 2 (e from N1 to N2, at x(n+1)).
// The stress is kept in the element's axis frame (sigma_xx along the axis); for an isotropic law
// that frame needs no rotation. Mass: (rho A + NSM) L / 2 on each end node; stable step l / c with
// the material's dilatational wave speed c (above the bar speed sqrt(E / rho): conservative).
#include "truss.hpp"

#include "beam_geometry.hpp"
#include "beam_section.hpp"

#include <talus/sdk/element.hpp>
#include <talus/sdk/schema.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace talus::beam {
namespace {

using talus::sdk::required_parameter;
using talus::sdk::state_variable;

constexpr int message_capacity = 512;

/// Workspace rows (ld doubles each).
enum Row : int {
  strain_row = 0,  // 6 rows: the material's strain increments
  relative_volume_row = 6,
  wave_speed_row,
  failed_row,
  guess_old_row,
  guess_row,
  residual_old_row,
  residual_row,
  axial_increment_row,
  converged_row,
  deformation_gradient_row,  // 9 rows: F in the element's axis frame (row-major)
  n_rows = deformation_gradient_row + 9
};

uint64_t workspace_bytes(int32_t ld, const talus_material_kind*) {
  return static_cast<uint64_t>(n_rows) * static_cast<uint64_t>(ld) * sizeof(double) + message_capacity;
}

Vector node_point(const double* const* coordinates, int32_t node) {
  return {coordinates[0][node], coordinates[1][node], coordinates[2][node]};
}

struct Truss {
  static int compute_mass(const talus_element_block& block, double* nodal_mass) {
    const double* p = block.section_props;
    if (!(p[truss_area] > 0.0)) {
      std::snprintf(block.message, block.message_capacity,
                    "*SECTION_BEAM ELFORM 3 needs a positive area A (%g)", p[truss_area]);
      return TALUS_STATUS_INVALID_INPUT;
    }
    const int ld = block.ld;
    for (int e = 0; e < block.n; ++e) {
      const double length = norm(node_point(block.reference_coordinates, block.connectivity[ld + e]) -
                                 node_point(block.reference_coordinates, block.connectivity[e]));
      if (!(length > 0.0)) {
        *block.failed_item = e;
        std::snprintf(block.message, block.message_capacity, "truss of zero length");
        return TALUS_STATUS_INVALID_INPUT;
      }
      const double mass = 0.5 * (block.density * p[truss_area] + p[nonstructural_mass]) * length;
      nodal_mass[e] = nodal_mass[ld + e] = mass;
      nodal_mass[2 * ld + e] = 0.0;  // the third node is ignored
    }
    return TALUS_STATUS_OK;
  }

  static int compute_forces(const talus_element_block& block) {
    if (block.workspace == nullptr || block.workspace_size < workspace_bytes(block.ld, block.material))
      throw std::runtime_error("the core handed the truss too small a workspace");
    *block.failed_item = -1;
    const int n = block.n, ld = block.ld;
    const double* p = block.section_props;
    double* rows = static_cast<double*>(block.workspace);
    auto row = [&](int r) { return rows + static_cast<size_t>(r) * static_cast<size_t>(ld); };
    char* message = reinterpret_cast<char*>(row(n_rows));
    auto* failed = reinterpret_cast<int32_t*>(row(failed_row));
    double *strain = row(strain_row), *relative_volume = row(relative_volume_row),
           *wave_speed = row(wave_speed_row);
    double* deformation_gradient = row(deformation_gradient_row);
    const bool needs_deformation_gradient =
        (block.material->kinematics & TALUS_KINEMATICS_DEFORMATION_GRADIENT) != 0;
    for (int c = 0; c < 9; ++c)
      for (int e = 0; e < n; ++e) deformation_gradient[c * ld + e] = 0.0;
    double *guess_old = row(guess_old_row), *guess = row(guess_row), *residual_old = row(residual_old_row),
           *residual = row(residual_row), *axial_increment = row(axial_increment_row),
           *converged = row(converged_row);
    const int32_t* alive = talus::sdk::element_alive(block);
    const double* state_old = block.element_state_old;
    double* state = block.element_state_new;

    // 1. Axial strain increments and the current geometry.
    std::array<double, TALUS_MAX_BLOCK_LENGTH> length{}, reference_length{}, old_length{};
    std::array<Vector, TALUS_MAX_BLOCK_LENGTH> direction{};
    for (int e = 0; e < n; ++e) {
      const int32_t n1 = block.connectivity[e], n2 = block.connectivity[ld + e];
      const Vector axis = node_point(block.coordinates, n2) - node_point(block.coordinates, n1);
      const Vector velocity = node_point(block.velocities, n2) - node_point(block.velocities, n1);
      length[e] = norm(axis);
      old_length[e] = norm(axis - block.dt * velocity);
      reference_length[e] =
          norm(node_point(block.reference_coordinates, n2) - node_point(block.reference_coordinates, n1));
      const bool deleted = alive != nullptr && alive[e] == 0;
      if (!deleted && !(length[e] > 0.0 && old_length[e] > 0.0)) {
        *block.failed_item = e;
        std::snprintf(block.message, block.message_capacity, "truss collapsed to zero length");
        return TALUS_STATUS_NEGATIVE_VOLUME;
      }
      direction[e] = deleted ? Vector{1.0, 0.0, 0.0} : (1.0 / length[e]) * axis;
      axial_increment[e] = deleted ? 0.0 : std::log(length[e] / old_length[e]);
      for (int c = 0; c < 6; ++c) strain[c * ld + e] = 0.0;
      strain[e] = axial_increment[e];
      failed[e] = 0;
    }

    // 2. Uniaxial stress by a secant iteration on the lateral strain increment.
    talus_material_block points{};
    points.struct_size = sizeof(points);
    points.n = n;
    points.ld = ld;
    points.time = block.time;
    points.dt = block.dt;
    points.props = block.material_props;
    points.strain_increment = strain;
    points.deformation_gradient = needs_deformation_gradient ? deformation_gradient : nullptr;
    points.relative_volume = relative_volume;
    points.stress_old = block.stress_old;
    points.stress_new = block.stress_new;
    points.state_old = block.material_state_old;
    points.state_new = block.material_state_new;
    points.wave_speed = wave_speed;
    points.failed = failed;
    points.message = message;
    points.message_capacity = message_capacity;
    int32_t error_item = -1;
    points.error_item = &error_item;
    auto lateral_stress = [&](const double* lateral, double* out) -> int {
      for (int e = 0; e < n; ++e) {
        strain[ld + e] = strain[2 * ld + e] = lateral[e];
        const double lateral_stretch = std::exp(state_old[lateral_strain * ld + e] + lateral[e]);
        const double axial_stretch = length[e] / reference_length[e];
        relative_volume[e] = axial_stretch * lateral_stretch * lateral_stretch;
        // F = diag(l / L, mu, mu) in the axis frame, mu = exp(lateral log strain).
        deformation_gradient[e] = axial_stretch;
        deformation_gradient[4 * ld + e] = deformation_gradient[8 * ld + e] = lateral_stretch;
        failed[e] = 0;
      }
      message[0] = '\0';
      const int status = talus::sdk::call_material(block, points);
      if (status != TALUS_STATUS_OK) {
        if (error_item >= 0 && error_item < n) *block.failed_item = error_item;
        return status;
      }
      for (int e = 0; e < n; ++e) out[e] = block.stress_new[ld + e];
      return TALUS_STATUS_OK;
    };
    for (int e = 0; e < n; ++e) {
      guess_old[e] = -0.5 * axial_increment[e];  // incompressible plastic flow
      guess[e] = -0.3 * axial_increment[e];      // a typical elastic Poisson's ratio
    }
    if (const int status = lateral_stress(guess_old, residual_old); status != TALUS_STATUS_OK) return status;
    if (const int status = lateral_stress(guess, residual); status != TALUS_STATUS_OK) return status;
    auto update_convergence = [&]() {
      bool all = true;
      for (int e = 0; e < n; ++e) {
        const bool done = std::fabs(residual[e]) <= uniaxial_tolerance * std::fabs(block.stress_new[e]) ||
                          residual[e] == residual_old[e] || guess[e] == guess_old[e];
        converged[e] = done ? 1.0 : 0.0;
        all = all && done;
      }
      return all;
    };
    int iteration = 0;
    for (; !update_convergence(); ++iteration) {
      if (iteration == 60) {
        int worst = 0;
        for (int e = 0; e < n; ++e)
          if (converged[e] == 0.0) worst = e;
        *block.failed_item = worst;
        std::snprintf(block.message, block.message_capacity,
                      "uniaxial stress not reached in 60 secant iterations (lateral stress %g, axial %g)",
                      residual[worst], block.stress_new[worst]);
        return TALUS_STATUS_ERROR;
      }
      for (int e = 0; e < n; ++e) {
        if (converged[e] != 0.0) continue;
        const double next =
            guess[e] - residual[e] * (guess[e] - guess_old[e]) / (residual[e] - residual_old[e]);
        guess_old[e] = guess[e];
        residual_old[e] = residual[e];
        guess[e] = next;
      }
      if (const int status = lateral_stress(guess, residual); status != TALUS_STATUS_OK) return status;
    }

    // Deletion policy: one point, so the element fails with it.
    if (int32_t* element_failed = talus::sdk::element_failed(block)) {
      bool any_failed = false;
      for (int e = 0; e < n; ++e) {
        element_failed[e] = failed[e] != 0 && (alive == nullptr || alive[e] != 0) ? 1 : 0;
        any_failed = any_failed || element_failed[e];
      }
      if (any_failed)
        std::snprintf(block.message, block.message_capacity, "material '%s': %s", block.material->name,
                      message[0] ? message : "a point failed");
    }

    // 3-4. Axial force, nodal forces, energy, time step.
    const bool cable = p[tension_only] != 0.0;
    for (int e = 0; e < n; ++e) {
      const double lateral = state_old[lateral_strain * ld + e] + guess[e];
      const double area = p[truss_area] * std::exp(2.0 * lateral);
      double axial = block.stress_new[e] * area;
      if (cable) axial = std::max(axial, 0.0);
      const bool deleted = alive != nullptr && alive[e] == 0;
      if (deleted) axial = 0.0;
      state[lateral_strain * ld + e] = lateral;
      state[truss_axial_force * ld + e] = axial;
      for (int d = 0; d < 3; ++d) {
        block.forces[d * ld + e] = axial * direction[e][static_cast<size_t>(d)];
        block.forces[(3 + d) * ld + e] = -axial * direction[e][static_cast<size_t>(d)];
        block.forces[(6 + d) * ld + e] = 0.0;
      }
      block.internal_energy_increment[e] =
          deleted ? 0.0 : 0.5 * (state_old[truss_axial_force * ld + e] + axial) * (length[e] - old_length[e]);
      block.hourglass_energy_increment[e] = 0.0;
      block.volume[e] = area * length[e];
      block.stable_time_step[e] = wave_speed[e] > 0.0 && !deleted ? length[e] / wave_speed[e] : HUGE_VAL;
      if (!std::isfinite(block.stable_time_step[e]) && !deleted && wave_speed[e] > 0.0) {
        *block.failed_item = e;
        std::snprintf(block.message, block.message_capacity, "non-finite stable time step");
        return TALUS_STATUS_ERROR;
      }
    }
    return TALUS_STATUS_OK;
  }
};

constexpr std::array<talus_parameter, n_truss_section> truss_section_parameters = {
    head_parameters[0],
    head_parameters[1],
    head_parameters[2],
    head_parameters[3],
    head_parameters[4],
    head_parameters[5],
    required_parameter("A", "Cross-sectional area in the reference configuration", "area",
                       {0.0, no_upper_bound}),
    parameter("RAMPT", "Ramp time of an initial stress: not supported yet, must be 0 (blank)", "time", 0.0,
              {0.0, 0.0}),
    parameter("STRESS", "Initial stress: not supported yet, must be 0 (blank)", "stress", 0.0, {0.0, 0.0}),
    parameter("TONLY",
              "Talus extension (card 2, field 4, blank in LS-DYNA decks): 1 makes the truss a cable that "
              "carries tension only; 0 a truss",
              "-", 0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER)};

constexpr std::array<talus_card_field, 12> truss_section_fields = {
    head_fields[0],    head_fields[1],        head_fields[2],         head_fields[3],
    head_fields[4],    head_fields[5],        head_fields[6],         head_fields[7],
    field(1, 10, "A"), field(1, 10, "RAMPT"), field(1, 10, "STRESS"), field(1, 10, "TONLY")};

constexpr std::array<talus_state_variable, n_truss_state> truss_state = {
    state_variable("lateral_strain", "accumulated lateral logarithmic strain (area A0 exp(2 value))", "-"),
    state_variable("axial_force", "axial force N (tension positive)", "force", 0.0, TALUS_STATE_OUTPUT)};

constexpr int32_t truss_formulations[] = {3};

constexpr talus_element_kind kind = {
    sizeof(talus_element_kind),
    "truss",
    "Two-node truss (or tension-only cable, TONLY = 1): axial force from the material in uniaxial "
    "stress, enforced by iterating on the lateral strain; lumped mass.",
    "*ELEMENT_BEAM",
    "*SECTION_BEAM",
    truss_formulations,
    1,
    /* n_nodes: N1, N2 and the (ignored) third node */ 3,
    /* n_integration_points */ 1,
    truss_state.data(),
    n_truss_state,
    TALUS_KINEMATICS_STRAIN_INCREMENT | TALUS_KINEMATICS_DEFORMATION_GRADIENT,
    &talus::sdk::element_mass_entry<Truss>,
    &talus::sdk::element_forces_entry<Truss>,
    &workspace_bytes,
    /* n_node_dofs */ 3,
    /* vtk_cell_type: line */ 3,
    /* n_section_cards */ 2,
    truss_section_parameters.data(),
    n_truss_section,
    truss_section_fields.data(),
    truss_section_fields.size(),
    /* n_element_data */ 0,
    /* integration_points: fixed */ nullptr,
    /* no nodal fields */ 0,
    nullptr};

}  // namespace

const talus_element_kind& truss_kind() {
  return kind;
}

}  // namespace talus::beam
