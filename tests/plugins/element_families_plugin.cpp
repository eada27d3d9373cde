// Test element kinds for the element families of ABI 1.2, small enough to check the core's side
// by hand: the section schema, per-element data and rotational degrees of freedom.
//
//  - test_torsion_link (*ELEMENT_BEAM, *SECTION_BEAM ELFORM 99): a torsional spring about the
//    global z axis between its two nodes, moment k (theta_2 - theta_1); each node gets the
//    section's mass and rotary inertia. With one node held (*NODE RC) the other oscillates with
//    period 2 pi sqrt(I / k).
//  - test_shell_reader (*ELEMENT_SHELL, *SECTION_SHELL ELFORM 99): carries no load; each node's
//    mass is the section's areal mass times the element's THIC1 (or the section's T1 when the
//    element gives none), so that a run shows the section props and element data arrived.
#include <talus/abi.h>
#include <talus/sdk/element.hpp>
#include <talus/sdk/plugin.hpp>
#include <talus/sdk/schema.hpp>

#include <array>
#include <cmath>
#include <limits>

namespace {

using talus::sdk::field;
using talus::sdk::parameter;
using talus::sdk::required_parameter;
using talus::sdk::state_variable;

// ---- test_torsion_link --------------------------------------------------------------------

constexpr std::array<talus_parameter, 3> torsion_section = {
    required_parameter("stiffness", "torsional stiffness about z", "moment/angle", {0.0}),
    required_parameter("rotary_inertia", "rotary inertia lumped at each node", "mass*length^2", {0.0}),
    parameter("nodal_mass", "mass lumped at each node", "mass", 1.0, {0.0})};
// Card 1: SECID, ELFORM (read by the core); card 2: stiffness, rotary inertia, nodal mass.
constexpr std::array<talus_card_field, 5> torsion_fields = {
    field(0, 10, "id"), field(0, 10, nullptr), field(1, 10, "stiffness"), field(1, 10, "rotary_inertia"),
    field(1, 10, "nodal_mass")};
constexpr std::array<talus_state_variable, 1> torsion_state = {
    state_variable("twist", "rotation of node 2 relative to node 1 about z", "-")};
constexpr std::array<int32_t, 1> test_formulation = {99};

struct TorsionLink {
  static int compute_mass(const talus_element_block& block, double* nodal_mass) {
    const double* section = block.section_props;
    for (int a = 0; a < 3; ++a)
      for (int e = 0; e < block.n; ++e) {
        nodal_mass[a * block.ld + e] = a < 2 ? section[2] : 0.0;        // masses
        nodal_mass[(3 + a) * block.ld + e] = a < 2 ? section[1] : 0.0;  // rotary inertias
      }
    return TALUS_STATUS_OK;
  }
  static int compute_forces(const talus_element_block& block) {
    const double stiffness = block.section_props[0];
    const int ld = block.ld;
    for (int row = 0; row < 18; ++row)
      for (int e = 0; e < block.n; ++e) block.forces[row * ld + e] = 0.0;
    for (int e = 0; e < block.n; ++e) {
      const int32_t first = block.connectivity[e], second = block.connectivity[ld + e];
      const double rate = block.angular_velocities[2][second] - block.angular_velocities[2][first];
      const double twist = block.element_state_old[e] + block.dt * rate;
      block.element_state_new[e] = twist;
      const double moment = stiffness * twist;
      block.forces[(6 * 0 + 5) * ld + e] = moment;   // on node 1, about z
      block.forces[(6 * 1 + 5) * ld + e] = -moment;  // on node 2
      // Energy increment of the spring: mean moment times the twist increment.
      const double old_moment = stiffness * block.element_state_old[e];
      block.internal_energy_increment[e] = 0.5 * (old_moment + moment) * block.dt * rate;
      block.hourglass_energy_increment[e] = 0.0;
      block.volume[e] = 0.0;
      // Both nodes free: omega^2 = 2 k / I, the highest mode of the pair.
      block.stable_time_step[e] = 2.0 * std::sqrt(block.section_props[1] / (2.0 * stiffness));
    }
    return TALUS_STATUS_OK;
  }
};

// ---- test_shell_reader --------------------------------------------------------------------

constexpr std::array<talus_parameter, 2> shell_section = {
    parameter("areal_mass", "mass per unit thickness lumped at each node", "mass/length", 1.0, {0.0}),
    parameter("thickness", "T1: thickness when the element gives none", "length", 0.0, {0.0})};
// Card 1: SECID ELFORM SHRF NIP PROPT QR ICOMP SETYP; card 2: T1 T2 T3 T4 ...; the areal mass
// stands in the place of SHRF.
constexpr std::array<talus_card_field, 5> shell_fields = {field(0, 10, "id"), field(0, 10, nullptr),
                                                          field(0, 10, "areal_mass"),
                                                          field(1, 10, "thickness"), field(1, 10, nullptr)};

struct ShellReader {
  static int compute_mass(const talus_element_block& block, double* nodal_mass) {
    for (int e = 0; e < block.n; ++e) {
      const double given = block.element_data[0 * block.ld + e];
      const double thickness = given > 0.0 ? given : block.section_props[1];
      for (int a = 0; a < 4; ++a) nodal_mass[a * block.ld + e] = block.section_props[0] * thickness;
    }
    return TALUS_STATUS_OK;
  }
  static int compute_forces(const talus_element_block& block) {
    for (int row = 0; row < 12; ++row)
      for (int e = 0; e < block.n; ++e) block.forces[row * block.ld + e] = 0.0;
    for (int e = 0; e < block.n; ++e) {
      block.internal_energy_increment[e] = block.hourglass_energy_increment[e] = block.volume[e] = 0.0;
      block.stable_time_step[e] = std::numeric_limits<double>::infinity();
    }
    return TALUS_STATUS_OK;
  }
};

constexpr std::array<talus_element_kind, 2> kinds = {
    talus_element_kind{sizeof(talus_element_kind),
                       "test_torsion_link",
                       "Test kind: torsional spring about z between two nodes with rotations.",
                       "*ELEMENT_BEAM",
                       "*SECTION_BEAM",
                       test_formulation.data(),
                       1,
                       3,
                       1,
                       torsion_state.data(),
                       1,
                       TALUS_KINEMATICS_STRAIN_INCREMENT,
                       &talus::sdk::element_mass_entry<TorsionLink>,
                       &talus::sdk::element_forces_entry<TorsionLink>,
                       nullptr,
                       6,
                       3,
                       2,
                       torsion_section.data(),
                       torsion_section.size(),
                       torsion_fields.data(),
                       torsion_fields.size(),
                       0,
                       nullptr,
                       0,
                       nullptr},
    talus_element_kind{sizeof(talus_element_kind),
                       "test_shell_reader",
                       "Test kind: a shell that carries nothing, to check section and element data.",
                       "*ELEMENT_SHELL",
                       "*SECTION_SHELL",
                       test_formulation.data(),
                       1,
                       4,
                       1,
                       nullptr,
                       0,
                       TALUS_KINEMATICS_STRAIN_INCREMENT,
                       &talus::sdk::element_mass_entry<ShellReader>,
                       &talus::sdk::element_forces_entry<ShellReader>,
                       nullptr,
                       3,
                       9,
                       2,
                       shell_section.data(),
                       shell_section.size(),
                       shell_fields.data(),
                       shell_fields.size(),
                       1,
                       nullptr,
                       0,
                       nullptr}};

constexpr talus_element_factory factory = {sizeof(talus_element_factory), kinds.data(), kinds.size()};

const talus::sdk::PluginTables& tables() {
  static const talus::sdk::PluginTables plugin_tables{nullptr, &factory, nullptr, nullptr};
  return plugin_tables;
}

}  // namespace

TALUS_DEFINE_PLUGIN("org.talus.tests.element_families", "1.0.0", tables)
