// Penalty contact of nodes on segments, with viscous damping and Coulomb friction (LS-DYNA
// *CONTACT_AUTOMATIC_NODES_TO_SURFACE and, two-way, *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE;
// Hallquist, Goudreau, Benson 1985, "Sliding interfaces with contact-impact in large-scale
// Lagrangian computations", CMAME 51: 107-137). The formulas are in README.md next to this file.
#include <talus/sdk/contact.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace {

using talus::sdk::add_pair_vector;
using talus::sdk::add_segment_node_vector;
using talus::sdk::dot;
using talus::sdk::pair_vector;
using talus::sdk::parameter;
using talus::sdk::segment_node_vector;
using talus::sdk::state_variable;
using talus::sdk::Vector3;

constexpr double unbounded = talus::sdk::no_upper_bound;

enum Parameter { fs, fd, dc, vc, vdc, sfs, sfm, fsf, soft, sofscl, slsfac, n_parameters };

constexpr std::array<talus_parameter, n_parameters> penalty_parameters = {
    parameter("FS", "static friction coefficient", "-", 0.0, {0.0, unbounded}),
    parameter("FD", "dynamic friction coefficient", "-", 0.0, {0.0, unbounded}),
    parameter("DC", "exponential decay of friction from FS to FD with sliding speed", "time/length", 0.0,
              {0.0, unbounded}),
    parameter("VC", "cap of the friction force per unit area of the master segment (0: none)", "stress", 0.0,
              {0.0, unbounded}),
    parameter("VDC", "normal viscous damping in percent of critical", "-", 0.0, {0.0, 100.0}),
    parameter("SFS", "scale of the slave side's penalty stiffness", "-", 1.0, {0.0, unbounded}),
    parameter("SFM", "scale of the master side's penalty stiffness", "-", 1.0, {0.0, unbounded}),
    parameter("FSF", "scale of the friction coefficients", "-", 1.0, {0.0, unbounded}),
    parameter("SOFT", "0: standard penalty; 1: soft constraint (stiffness from the masses and time step)",
              "-", 0.0, {0.0, 1.0}, TALUS_PARAMETER_INTEGER),
    parameter("SOFSCL", "scale of the soft-constraint stiffness (SOFT = 1)", "-", 0.1, {0.0, unbounded}),
    parameter("SLSFAC", "penalty scale (LS-DYNA *CONTROL_CONTACT SLSFAC, not read from the deck)", "-", 0.1,
              {0.0, unbounded}, TALUS_PARAMETER_CONTACT_PENALTY_SCALE),
};

constexpr std::array<talus_state_variable, 3> tangential_state = {
    state_variable("ft_x", "elastic tangential (stick) force on the slave node, x", "force"),
    state_variable("ft_y", "elastic tangential (stick) force on the slave node, y", "force"),
    state_variable("ft_z", "elastic tangential (stick) force on the slave node, z", "force"),
};

constexpr std::array<talus_card_field, 0> no_fields = {};

/// The nodal weights of the projection point from its local coordinates, taken on the segment:
/// a node paired past an edge (a shell's contact surface reaches round its edges) shares its
/// force and mass as at a point of the edge (the coordinates clamped onto the segment), never
/// with extrapolated (negative) weights, which could make the segment's mass at the point zero
/// or negative and its damping and stable step NaN.
std::array<double, 4> weights(int n_nodes, double xi, double eta) {
  if (n_nodes == 3) {
    xi = std::max(0.0, xi);
    eta = std::max(0.0, eta);
    if (xi + eta > 1.0) {
      const double sum = xi + eta;
      xi /= sum;
      eta /= sum;
    }
    return {1.0 - xi - eta, xi, eta, 0.0};
  }
  return talus::sdk::quadrilateral_shape(std::clamp(xi, -1.0, 1.0), std::clamp(eta, -1.0, 1.0));
}

struct PenaltyNodeToSurface {
  static int locate(const talus_contact_block& block) {
    const int32_t ld = block.ld;
    for (int32_t i = 0; i < block.n; ++i) {
      std::array<Vector3, 4> nodes{};
      for (int a = 0; a < 4; ++a)
        nodes[static_cast<size_t>(a)] = segment_node_vector(block.segment_position, ld, i, a);
      const auto projection = talus::sdk::project_onto_segment(pair_vector(block.slave_position, ld, i),
                                                               nodes, block.segment_n_nodes[i]);
      block.local_coordinates[i] = projection.xi;
      block.local_coordinates[ld + i] = projection.eta;
      block.gap[i] = projection.distance - block.slave_thickness[i] - block.segment_thickness[i];
      for (int c = 0; c < 3; ++c) block.normal[c * ld + i] = projection.normal[static_cast<size_t>(c)];
    }
    return TALUS_STATUS_OK;
  }

  static int compute_forces(const talus_contact_block& block) {
    const int32_t ld = block.ld;
    const double* p = block.props;
    for (int32_t i = 0; i < block.n; ++i) {
      const double gap = block.gap[i];
      if (!(gap < 0.0)) continue;  // no force, the state is released by the core
      const int n_nodes = block.segment_n_nodes[i];
      const auto w = weights(n_nodes, block.local_coordinates[i], block.local_coordinates[ld + i]);
      const Vector3 normal = pair_vector(block.normal, ld, i);
      // Penalty stiffness: the master segment's, or the smaller of both sides' when the slave
      // node lies on a surface (LS-DYNA takes the minimum).
      double stiffness = talus::sdk::standard_penalty_stiffness(
          p[slsfac] * p[sfm], block.segment_bulk_modulus[i], block.segment_area[i],
          block.segment_element_volume[i], block.segment_max_diagonal[i]);
      if (block.slave_face_area[i] > 0.0)
        stiffness = std::min(stiffness, talus::sdk::standard_penalty_stiffness(
                                            p[slsfac] * p[sfs], block.slave_bulk_modulus[i],
                                            block.slave_face_area[i], block.slave_element_volume[i], 0.0));
      double segment_mass = 0.0;
      for (int a = 0; a < n_nodes; ++a)
        segment_mass += w[static_cast<size_t>(a)] * block.segment_mass[a * ld + i];
      const double slave_mass = block.slave_mass[i];
      const double smaller_mass = std::min(slave_mass, segment_mass);
      if (p[soft] == 1.0)
        stiffness = talus::sdk::soft_constraint_stiffness(
            p[slsfac] * std::min(p[sfs], p[sfm]) > 0.0 ? stiffness : 0.0, p[sofscl], smaller_mass, block.dt);
      const double reduced_mass = slave_mass * segment_mass / (slave_mass + segment_mass);
      // Relative velocity of the slave node against the segment's point.
      Vector3 relative = pair_vector(block.slave_velocity, ld, i);
      for (int a = 0; a < n_nodes; ++a) {
        const Vector3 v = segment_node_vector(block.segment_velocity, ld, i, a);
        for (size_t c = 0; c < 3; ++c) relative[c] -= w[static_cast<size_t>(a)] * v[c];
      }
      const double normal_speed = dot(relative, normal);
      const double damping = 0.01 * p[vdc] * 2.0 * std::sqrt(stiffness * reduced_mass);
      const double normal_force = std::max(0.0, -stiffness * gap - damping * normal_speed);  // never pulls
      // Friction: an elastic tangential spring of the penalty stiffness, capped at mu N (slip).
      Vector3 tangential_velocity{};
      for (size_t c = 0; c < 3; ++c) tangential_velocity[c] = relative[c] - normal_speed * normal[c];
      const double sliding_speed = std::sqrt(dot(tangential_velocity, tangential_velocity));
      const double mu = p[fsf] * talus::sdk::friction_coefficient(p[fs], p[fd], p[dc], sliding_speed);
      Vector3 friction = pair_vector(block.pair_state_old, ld, i);
      const double along_normal = dot(friction, normal);  // the old state, turned into today's tangent plane
      for (size_t c = 0; c < 3; ++c)
        friction[c] += -along_normal * normal[c] - stiffness * tangential_velocity[c] * block.dt;
      const double trial = std::sqrt(dot(friction, friction));
      double limit = mu * normal_force;
      if (p[vc] > 0.0) limit = std::min(limit, p[vc] * block.segment_area[i]);
      double dissipated = 0.0;
      if (trial > limit) {
        const double scale = trial > 0.0 ? limit / trial : 0.0;
        for (double& c : friction) c *= scale;
        dissipated = stiffness > 0.0 ? limit * (trial - limit) / stiffness : 0.0;  // force x slip
      }
      Vector3 force{};
      for (size_t c = 0; c < 3; ++c) force[c] = normal_force * normal[c] + friction[c];
      add_pair_vector(block.slave_force, ld, i, force);
      for (int a = 0; a < n_nodes; ++a) {
        const double share = w[static_cast<size_t>(a)];
        add_segment_node_vector(block.segment_force, ld, i, a,
                                {-share * force[0], -share * force[1], -share * force[2]});
      }
      for (int c = 0; c < 3; ++c) block.pair_state_new[c * ld + i] = friction[static_cast<size_t>(c)];
      block.contact_energy_increment[i] = -dot(force, relative) * block.dt;
      block.friction_energy_increment[i] = dissipated;
      // The contact spring and the pair's masses: omega^2 = k / m_reduced, stable below 2 / omega.
      block.stable_time_step[i] = stiffness > 0.0 ? 2.0 * std::sqrt(reduced_mass / stiffness)
                                                  : std::numeric_limits<double>::infinity();
      block.in_contact[i] = 1;
    }
    return TALUS_STATUS_OK;
  }
};

struct NodesToSurface : PenaltyNodeToSurface {
  static constexpr const char* name = "penalty_node_to_surface";
  static constexpr const char* doc =
      "Penalty contact of slave nodes on master segments (one way), with VDC damping, static/dynamic "
      "Coulomb friction and the SOFT = 1 soft constraint.";
  static constexpr const auto& parameters = penalty_parameters;
  static constexpr const auto& pair_state = tangential_state;
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*CONTACT_AUTOMATIC_NODES_TO_SURFACE", no_fields)};
  static constexpr uint32_t flags = 0;
};

struct SurfaceToSurface : PenaltyNodeToSurface {
  static constexpr const char* name = "penalty_surface_to_surface";
  static constexpr const char* doc =
      "Penalty contact of two surfaces, node to surface both ways (symmetric), with VDC damping, "
      "static/dynamic Coulomb friction and the SOFT = 1 soft constraint.";
  static constexpr const auto& parameters = penalty_parameters;
  static constexpr const auto& pair_state = tangential_state;
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", no_fields)};
  static constexpr uint32_t flags = TALUS_CONTACT_TWO_WAY;
};

struct SingleSurface : PenaltyNodeToSurface {
  static constexpr const char* name = "penalty_single_surface";
  static constexpr const char* doc =
      "Penalty self contact of one surface (every node against the segments that face it, its own "
      "neighbourhood excluded), with VDC damping, static/dynamic Coulomb friction and SOFT = 1.";
  static constexpr const auto& parameters = penalty_parameters;
  static constexpr const auto& pair_state = tangential_state;
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*CONTACT_AUTOMATIC_SINGLE_SURFACE", no_fields)};
  static constexpr uint32_t flags = TALUS_CONTACT_SELF;
};

/// Tied contact: the core ties the slave nodes to their master faces at t = 0 and holds them
/// there by a kinematic constraint (core/src/contact/tied_contacts.hpp); it knows these kinds by
/// their *CONTACT_TIED_ keywords and calls neither entry point. The kinds declare the keywords
/// and that the tie takes no parameter: FS, VDC, SFS ... must stay blank.
struct TiedKind {
  static int locate(const talus_contact_block&) { return TALUS_STATUS_OK; }
  static int compute_forces(const talus_contact_block&) { return TALUS_STATUS_OK; }
  static constexpr std::array<talus_parameter, 0> parameters = {};
  static constexpr std::array<talus_state_variable, 0> pair_state = {};
  static constexpr uint32_t flags = 0;
};

struct TiedNodesToSurface : TiedKind {
  static constexpr const char* name = "tied_nodes_to_surface";
  static constexpr const char* doc =
      "Tied contact: slave nodes held at their place on the master faces (kinematic constraint, "
      "momentum conserving).";
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*CONTACT_TIED_NODES_TO_SURFACE", no_fields)};
};

struct TiedSurfaceToSurface : TiedKind {
  static constexpr const char* name = "tied_surface_to_surface";
  static constexpr const char* doc =
      "Tied contact of a slave surface's nodes on the master faces (kinematic constraint, momentum "
      "conserving).";
  static constexpr std::array<talus_keyword_binding, 1> keywords = {
      talus::sdk::keyword("*CONTACT_TIED_SURFACE_TO_SURFACE", no_fields)};
};

}  // namespace

TALUS_DEFINE_CONTACT_PLUGIN("org.talus.contact.penalty", "1.1.0", NodesToSurface, SurfaceToSurface,
                            SingleSurface, TiedNodesToSurface, TiedSurfaceToSurface)
