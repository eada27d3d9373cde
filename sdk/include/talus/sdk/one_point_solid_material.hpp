// The material call of a one-point solid element (hex8, tet4 and any third-party solid with one
// integration point): copy the old states into the element's scratch, turn their tensor states
// with the element, call the material on the block, apply the one-point deletion policy and copy
// the new stress and states back. Written once here so that every such element hands the
// material the same block and fails its elements the same way.
#pragma once

#include <talus/abi.h>
#include <talus/sdk/element.hpp>
#include <talus/sdk/independent_loop.hpp>
#include <talus/sdk/tensor_state.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace talus::sdk {

/// The element's per-point rows the material reads and writes. Each row pointer points to the
/// first of its components, component c of point e at [c * pitch + e]. They are the element's
/// own scratch: state_in, state_out and stress_out must not overlap the host block's rows
/// (material_state_old, material_state_new, stress_new) nor one another, because the copies
/// between them are marked TALUS_SDK_INDEPENDENT_LOOP (vectorised without alias checks).
struct OnePointMaterialRows {
  int pitch = 0;                                 // row pitch of the scratch (>= the block's n)
  const double* strain_increment = nullptr;      // 6 rows, the rotated D dt
  const double* deformation_gradient = nullptr;  // 9 rows, or null when the law does not need F
  const double* relative_volume = nullptr;       // 1 row, V / V0
  const double* rotated_stress = nullptr;        // 6 rows, the old stress turned to the new frame
  const double* rotation = nullptr;              // 9 rows, R_ij of the step at [3 i + j]
  double* stress_out = nullptr;                  // 6 rows
  double* state_in = nullptr;                    // n_state rows (scratch for the old states)
  double* state_out = nullptr;                   // n_state rows
  double* wave_speed = nullptr;                  // 1 row
  int32_t* failed = nullptr;                     // 1 row
  char* message = nullptr;                       // the material's message buffer
  uint32_t message_capacity = 0;
};

namespace detail {

/// The offset of row `row` at pitch `pitch`.
inline std::ptrdiff_t row_offset(uint32_t row, int pitch) {
  return static_cast<std::ptrdiff_t>(row) * pitch;
}

/// to[e] = from[e] for e < n; the rows do not overlap (a host block row and an element scratch row).
inline void copy_row(const double* from, double* to, int n) {
  TALUS_SDK_INDEPENDENT_LOOP
  for (int e = 0; e < n; ++e) to[e] = from[e];
}

}  // namespace detail

/// Calls the block's material at the element's single point. Returns the material's status; on
/// an error, the failing element goes to block.failed_item. An element whose only point fails is
/// flagged in element_failed (when the host gives it), with the material's reason in
/// block.message.
inline int call_one_point_solid_material(const talus_element_block& block, const OnePointMaterialRows& rows) {
  using detail::copy_row;
  using detail::row_offset;
  const int n = block.n, ld = block.ld, stride = rows.pitch;
  const uint32_t n_state = block.material->n_state_variables;
  // The copies between the host's block (pitch ld) and the element's scratch rows (pitch stride)
  // never overlap: each is marked for vectorisation (they were, in hex8, before they moved here).
  // Each row is copied through its own pointers, read once: the compiler does not vectorise a
  // loop that reloads a pointer member (a store through a double* could change it, for all it
  // knows) or indexes with k * stride mixing the unsigned k with the int stride.
  for (uint32_t k = 0; k < n_state; ++k)
    copy_row(block.material_state_old + row_offset(k, ld), rows.state_in + row_offset(k, stride), n);
  // Tensor states (a back stress, a history stress) turn with the element like the old stress.
  rotate_tensor_states_of_block(*block.material, rows.rotation, rows.state_in, static_cast<size_t>(stride),
                                static_cast<size_t>(n));
  rows.message[0] = '\0';
  talus_material_block points{};
  points.struct_size = sizeof(talus_material_block);
  points.n = n;
  points.ld = stride;
  points.time = block.time;
  points.dt = block.dt;
  points.props = block.material_props;
  points.strain_increment = rows.strain_increment;
  points.deformation_gradient = rows.deformation_gradient;
  points.relative_volume = rows.relative_volume;
  points.stress_old = rows.rotated_stress;
  points.stress_new = rows.stress_out;
  points.state_old = rows.state_in;
  points.state_new = rows.state_out;
  points.wave_speed = rows.wave_speed;
  points.failed = rows.failed;
  points.message = rows.message;
  points.message_capacity = rows.message_capacity;
  int32_t error_item = -1;
  points.error_item = &error_item;
  const int status = call_material(block, points);
  if (status != TALUS_STATUS_OK) {
    if (error_item >= 0 && error_item < n) *block.failed_item = error_item;
    return status;
  }
  // Deletion policy of a one-point solid: the element fails when its only point fails.
  if (int32_t* element_failed_flags = element_failed(block)) {
    bool any_failed = false;
    const int32_t* alive = element_alive(block);
    for (int e = 0; e < n; ++e) {
      element_failed_flags[e] = rows.failed[e] != 0 && (alive == nullptr || alive[e] != 0) ? 1 : 0;
      any_failed = any_failed || element_failed_flags[e];
    }
    if (any_failed && block.message != nullptr)
      std::snprintf(block.message, block.message_capacity, "material '%s': %s", block.material->name,
                    rows.message[0] ? rows.message : "a point failed");
  }
  for (uint32_t c = 0; c < 6; ++c)
    copy_row(rows.stress_out + row_offset(c, stride), block.stress_new + row_offset(c, ld), n);
  for (uint32_t k = 0; k < n_state; ++k)
    copy_row(rows.state_out + row_offset(k, stride), block.material_state_new + row_offset(k, ld), n);
  return TALUS_STATUS_OK;
}

}  // namespace talus::sdk
