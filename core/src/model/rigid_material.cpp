// The core's material kind for *MAT_RIGID (LS-DYNA material 020). Elements of a rigid part are
// not computed: the part moves as one body (core/src/solver/rigid_bodies.cpp). The kind exists
// so that a rigid part reads, checks and overrides like any other material (materials/<id>/E),
// through the same keyword binding; its update function is never called by the solver.
#include <talus/model.hpp>
#include <talus/rigid_body_model.hpp>
#include <talus/sdk/schema.hpp>

#include <array>
#include <cstdio>

namespace talus {
namespace {

using sdk::field;
using sdk::keyword;
using sdk::no_upper_bound;
using sdk::parameter;
using sdk::required_parameter;

// Card 1: MID RO E PR N COUPLE M ALIAS; card 2: CMO CON1 CON2 (SPCNID XSPC YSPC ZSPC only with
// CMO = -1, which is refused); card 3: LCO or A1 A2 A3 V1 V2 V3, a local system for output only.
constexpr std::array<talus_card_field, 14> rigid_card_fields = {
    field(0, 10, "id"),
    field(0, 10, "density"),
    field(0, 10, "E"),
    field(0, 10, "nu"),
    field(0, 10, nullptr) /* N (MADYMO coupling) */,
    field(0, 10, nullptr) /* COUPLE */,
    field(0, 10, nullptr) /* M */,
    field(0, 10, nullptr) /* ALIAS */,
    field(1, 10, "CMO"),
    field(1, 10, "CON1"),
    field(1, 10, "CON2"),
    field(2, 10, nullptr) /* LCO or A1 */,
    field(2, 10, nullptr) /* A2 */,
    field(2, 10, nullptr) /* A3 */};

constexpr std::array<talus_parameter, 6> rigid_parameters = {
    required_parameter("density", "Mass density of the rigid part's elements", "density",
                       {0.0, no_upper_bound}, TALUS_PARAMETER_FITTABLE),
    required_parameter("E", "Young's modulus, for contact stiffness and the rigid elements' time step",
                       "stress", {0.0, no_upper_bound}),
    parameter("nu", "Poisson's ratio, for contact stiffness and the rigid elements' time step", "-", 0.0,
              {-0.999, 0.4999}),
    parameter("CMO", "Constraint mode: 0 no constraint, 1 CON1 and CON2 in global axes", "-", 0.0,
              {-1.0, 1.0}, TALUS_PARAMETER_INTEGER),
    parameter("CON1", "Translational constraint (CMO = 1): 0 free, 1 x, 2 y, 3 z, 4 x+y, 5 y+z, 6 z+x, 7 all",
              "-", 0.0, {0.0, 7.0}, TALUS_PARAMETER_INTEGER),
    parameter(
        "CON2",
        "Rotational constraint about global axes (CMO = 1): 0 free, 1 x, 2 y, 3 z, 4 x+y, 5 y+z, 6 z+x, "
        "7 all",
        "-", 0.0, {0.0, 7.0}, TALUS_PARAMETER_INTEGER)};

constexpr std::array<talus_keyword_binding, 2> rigid_keywords = {keyword("*MAT_RIGID", rigid_card_fields),
                                                                 keyword("*MAT_020", rigid_card_fields)};

int check_rigid_parameters(const double* props, char* message, uint32_t capacity) {
  if (props[rigid_constraint_mode] < 0.0) {
    std::snprintf(
        message, capacity,
        "CMO = -1 (constraints in a local system, SPCNID) is not supported; use CMO = 1 (global axes)");
    return TALUS_STATUS_INVALID_INPUT;
  }
  return TALUS_STATUS_OK;
}

/// Density and contact modulus from RO, E and PR (talus_material_properties).
int rigid_properties(const double* props, talus_material_properties* properties, char*, uint32_t) {
  properties->density = props[rigid_density];
  const double ratio = props[rigid_poisson_ratio] < 0.49 ? props[rigid_poisson_ratio] : 0.49;
  properties->contact_bulk_modulus = props[rigid_youngs_modulus] / (3.0 * (1.0 - 2.0 * ratio));
  return TALUS_STATUS_OK;
}

int never_updated(const talus_material_block* block) {
  std::snprintf(block->message, block->message_capacity, "a rigid part's elements are not computed");
  return TALUS_STATUS_ERROR;
}

const talus_material_kind kind = {
    sizeof(talus_material_kind),
    "rigid",
    "Rigid body (*MAT_RIGID): the part's elements move as one body; mass, centre "
    "and inertia from the mesh; CMO/CON1/CON2 constraints in global axes.",
    rigid_parameters.data(),
    static_cast<uint32_t>(rigid_parameters.size()),
    nullptr,
    0,
    rigid_keywords.data(),
    static_cast<uint32_t>(rigid_keywords.size()),
    TALUS_KINEMATICS_STRAIN_INCREMENT,
    check_rigid_parameters,
    never_updated,
    rigid_properties};

}  // namespace

const talus_material_kind& rigid_material_kind() {
  return kind;
}

bool is_rigid_material(const MaterialDefinition& material) {
  return material.kind == &kind;
}

std::array<bool, 3> constrained_directions(int code) {
  switch (code) {
    case 1:
      return {true, false, false};
    case 2:
      return {false, true, false};
    case 3:
      return {false, false, true};
    case 4:
      return {true, true, false};
    case 5:
      return {false, true, true};
    case 6:
      return {true, false, true};
    case 7:
      return {true, true, true};
    default:
      return {false, false, false};
  }
}

}  // namespace talus
