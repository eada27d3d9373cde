// An element block as the solver keeps it: elements of one part, element kind and material,
// with double-buffered stress and state in structure-of-arrays layout (component c of element
// e at [c * ld + e]). Private to the solver and its output.
#pragma once

#include <talus/model.hpp>
#include <talus/plugin_host.hpp>

#include <array>
#include <vector>

namespace talus {

struct ElementBlock {
  const PartDefinition* part = nullptr;
  const MaterialDefinition* material = nullptr;
  double density = 0.0;  ///< the material's, asked of its kind once when the block is built
  const ElementKindEntry* element = nullptr;
  talus_element_controls controls{};
  int n = 0;
  int ld = 0;
  int n_nodes = 0;
  int n_dofs = 3;                         ///< per node: 3 translations, or 6 with rotations
  const char* family = nullptr;           ///< element keyword, "*ELEMENT_SOLID"
  const double* section_props = nullptr;  ///< the section in the kind's schema, or null
  std::vector<double> element_data;       ///< n_element_data * ld
  std::vector<int32_t> connectivity;
  std::vector<int64_t> element_ids;
  std::array<std::vector<double>, 2> stress, material_state, element_state;
  int current = 0;  // index of the state at t(n)
  size_t force_offset = 0;
  std::vector<uint8_t> alive;             // ld; 1 while the element carries load (erosion sets 0)
  std::vector<int32_t> alive_for_kind;    // ld; the same flags as the ABI's element_alive
  std::vector<int32_t> element_failed;    // ld; set by the kind when the material failed the element
  std::vector<double> element_internal;   // ld; internal energy accumulated by each element
  std::vector<double> element_hourglass;  // ld; hourglass energy accumulated by each element
  int n_deleted = 0;
  std::vector<double> stable_time_step, internal_energy, hourglass_energy, volume;
  int32_t failed_item = -1;
  int status = TALUS_STATUS_OK;
  char message[1024] = {0};
  double sum_internal = 0.0, sum_hourglass = 0.0, minimum_time_step = 0.0;
  int n_integration_points = 1;  ///< per element, from the kind (and its section, ABI 1.2)
};

}  // namespace talus
