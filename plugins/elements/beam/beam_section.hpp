// The *SECTION_BEAM card 1 that every beam formulation shares, and helpers both kinds use.
// LS-DYNA keyword manual, vol. I, *SECTION_BEAM, card 1: SECID ELFORM SHRF QR/IRID CST SCOOR
// NSM NAUPD (8 fields of 10); card 2 depends on ELFORM and is declared by each kind.
#pragma once

#include <talus/abi.h>
#include <talus/sdk/schema.hpp>

#include <cstring>

namespace talus::beam {

/// Indices of the card-1 parameters, the first of every beam kind's section schema.
enum SectionHead : int {
  shear_factor = 0,
  quadrature_rule,
  cross_section_type,
  coordinate_update,
  nonstructural_mass,
  n_head = 6
};

using talus::sdk::field;
using talus::sdk::no_lower_bound;
using talus::sdk::no_upper_bound;
using talus::sdk::parameter;

// Card 1 (SHRF, QR/IRID, CST, SCOOR and NAUPD are read so that LS-DYNA decks load; what each
// kind does with them is in its doc string and the README).
constexpr talus_parameter head_parameters[n_head] = {
    parameter("SHRF", "Shear factor (read; not used by the resultant beam or the truss)", "-", 1.0,
              {no_lower_bound, no_upper_bound}),
    parameter("QR",
              "Quadrature rule or integration rule id (read; not used: no integration through the section)",
              "-", 2.0, {no_lower_bound, no_upper_bound}),
    parameter("CST", "Cross-section type (read; not used: the section is given by its properties)", "-", 0.0,
              {0.0, 2.0}, TALUS_PARAMETER_INTEGER),
    parameter("SCOOR", "Coordinate update option (read; the frame always follows the nodal triads)", "-", 0.0,
              {-13.0, 13.0}),
    parameter("NSM", "Non-structural mass per unit length, lumped half to each end node", "mass/length", 0.0,
              {0.0, no_upper_bound}),
    parameter("NAUPD", "Advection option of the orientation node (read; not used)", "-", 0.0,
              {no_lower_bound, no_upper_bound})};

/// Binding of card 1: SECID, ELFORM (read by the core), then the head parameters.
constexpr talus_card_field head_fields[8] = {
    field(0, 10, "id"),  field(0, 10, nullptr), field(0, 10, "SHRF"), field(0, 10, "QR"),
    field(0, 10, "CST"), field(0, 10, "SCOOR"), field(0, 10, "NSM"),  field(0, 10, "NAUPD")};

/// The value of the material parameter called `name`, or NaN when the kind has none.
inline double material_parameter(const talus_element_block& block, const char* name) {
  for (uint32_t k = 0; k < block.material->n_parameters; ++k)
    if (std::strcmp(block.material->parameters[k].name, name) == 0) return block.material_props[k];
  return NAN;
}

}  // namespace talus::beam
