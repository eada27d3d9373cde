// C++ helpers for contact kinds (ABI 1.3, talus.contact.v1): guarded entry points, reading and
// writing a pair's vectors in the block's SoA layout, the projection of a node onto a segment,
// and the LS-DYNA penalty stiffness and friction formulas (docs/domain.md).
#pragma once

#include <talus/abi.h>
#include <talus/sdk/plugin.hpp>
#include <talus/sdk/schema.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace talus::sdk {

using Vector3 = std::array<double, 3>;

inline double dot(const Vector3& a, const Vector3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vector3 cross(const Vector3& a, const Vector3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Component c of pair i at [c*ld + i]: the pair's 3-vector in an array of 3*ld.
inline Vector3 pair_vector(const double* array, int32_t ld, int32_t i) {
  return {array[i], array[ld + i], array[2 * ld + i]};
}
inline void add_pair_vector(double* array, int32_t ld, int32_t i, const Vector3& value) {
  for (int c = 0; c < 3; ++c) array[c * ld + i] += value[static_cast<size_t>(c)];
}
/// Segment node a, component c at [(3*a + c)*ld + i].
inline Vector3 segment_node_vector(const double* array, int32_t ld, int32_t i, int a) {
  return {array[(3 * a) * ld + i], array[(3 * a + 1) * ld + i], array[(3 * a + 2) * ld + i]};
}
inline void add_segment_node_vector(double* array, int32_t ld, int32_t i, int a, const Vector3& value) {
  for (int c = 0; c < 3; ++c) array[(3 * a + c) * ld + i] += value[static_cast<size_t>(c)];
}

/// The bilinear shape functions of a quadrilateral segment at (xi, eta) in [-1, 1]^2, nodes
/// counter-clockwise seen from the outward normal; for a triangle (node 3 = node 2) the caller
/// uses area coordinates instead (see project_onto_segment).
inline std::array<double, 4> quadrilateral_shape(double xi, double eta) {
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
          0.25 * (1 - xi) * (1 + eta)};
}

/// Where a point projects onto a segment: local coordinates, the point on the segment, the unit
/// outward normal there, the signed distance along it, and the nodal weights of the point.
struct Projection {
  double xi = 0.0, eta = 0.0;
  Vector3 point{}, normal{};
  double distance = 0.0;
  std::array<double, 4> weights{};
  bool inside = false;  ///< the projection lies on the segment (within `tolerance`)
};

/// Closest-point projection onto a triangle (n_nodes = 3) or a bilinear quadrilateral (Newton
/// iterations on the tangent plane, as in Hallquist, Goudreau, Benson 1985, "Sliding interfaces
/// with contact-impact in large-scale Lagrangian computations", CMAME 51, section 3).
inline Projection project_onto_segment(const Vector3& x, const std::array<Vector3, 4>& nodes, int n_nodes,
                                       double tolerance = 1e-3) {
  Projection result;
  if (n_nodes == 3) {
    const Vector3 e1{nodes[1][0] - nodes[0][0], nodes[1][1] - nodes[0][1], nodes[1][2] - nodes[0][2]};
    const Vector3 e2{nodes[2][0] - nodes[0][0], nodes[2][1] - nodes[0][1], nodes[2][2] - nodes[0][2]};
    Vector3 n = cross(e1, e2);
    const double length = std::sqrt(dot(n, n));
    for (double& c : n) c /= length;
    const Vector3 d{x[0] - nodes[0][0], x[1] - nodes[0][1], x[2] - nodes[0][2]};
    const double a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2);
    const double b1 = dot(d, e1), b2 = dot(d, e2), det = a11 * a22 - a12 * a12;
    const double s = (a22 * b1 - a12 * b2) / det, t = (a11 * b2 - a12 * b1) / det;
    result.xi = s;
    result.eta = t;
    result.weights = {1.0 - s - t, s, t, 0.0};
    result.inside = s >= -tolerance && t >= -tolerance && s + t <= 1.0 + tolerance;
    for (int c = 0; c < 3; ++c) result.point[c] = nodes[0][c] + s * e1[c] + t * e2[c];
    result.normal = n;
  } else {
    double xi = 0.0, eta = 0.0;
    for (int iteration = 0; iteration < 30; ++iteration) {  // Gauss-Newton: linear near a warped face
      const double dxi[4] = {-0.25 * (1 - eta), 0.25 * (1 - eta), 0.25 * (1 + eta), -0.25 * (1 + eta)};
      const double deta[4] = {-0.25 * (1 - xi), -0.25 * (1 + xi), 0.25 * (1 + xi), 0.25 * (1 - xi)};
      const auto shape = quadrilateral_shape(xi, eta);
      Vector3 p{}, g1{}, g2{};
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 3; ++c) {
          p[c] += shape[a] * nodes[a][c];
          g1[c] += dxi[a] * nodes[a][c];
          g2[c] += deta[a] * nodes[a][c];
        }
      const Vector3 r{x[0] - p[0], x[1] - p[1], x[2] - p[2]};
      const double a11 = dot(g1, g1), a12 = dot(g1, g2), a22 = dot(g2, g2), det = a11 * a22 - a12 * a12;
      const double step_xi = (a22 * dot(r, g1) - a12 * dot(r, g2)) / det;
      const double step_eta = (a11 * dot(r, g2) - a12 * dot(r, g1)) / det;
      xi = std::clamp(xi + step_xi, -2.0, 2.0);
      eta = std::clamp(eta + step_eta, -2.0, 2.0);
      if (std::fabs(step_xi) + std::fabs(step_eta) < 1e-12) break;
    }
    const double dxi[4] = {-0.25 * (1 - eta), 0.25 * (1 - eta), 0.25 * (1 + eta), -0.25 * (1 + eta)};
    const double deta[4] = {-0.25 * (1 - xi), -0.25 * (1 + xi), 0.25 * (1 + xi), 0.25 * (1 - xi)};
    result.weights = quadrilateral_shape(xi, eta);
    Vector3 g1{}, g2{};
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c) {
        result.point[c] += result.weights[a] * nodes[a][c];
        g1[c] += dxi[a] * nodes[a][c];
        g2[c] += deta[a] * nodes[a][c];
      }
    Vector3 n = cross(g1, g2);
    const double length = std::sqrt(dot(n, n));
    for (double& c : n) c /= length;
    result.xi = xi;
    result.eta = eta;
    result.normal = n;
    result.inside = std::fabs(xi) <= 1.0 + tolerance && std::fabs(eta) <= 1.0 + tolerance;
  }
  const Vector3 d{x[0] - result.point[0], x[1] - result.point[1], x[2] - result.point[2]};
  result.distance = dot(d, result.normal);
  return result;
}

/// LS-DYNA's standard penalty stiffness of a segment (docs/domain.md): f K A^2 / V for a solid's
/// face, f K A / (max diagonal) for a shell's, with f = SLSFAC x SFS (or SFM).
inline double standard_penalty_stiffness(double scale, double bulk_modulus, double area, double volume,
                                         double max_diagonal) {
  if (volume > 0.0) return scale * bulk_modulus * area * area / volume;
  return max_diagonal > 0.0 ? scale * bulk_modulus * area / max_diagonal : 0.0;
}

/// SOFT = 1 (soft constraint): k = max(k_standard, SOFSCL x 0.5 m* / dt^2), m* the smaller nodal
/// mass of the pair, so that the contact spring is as stiff as the masses' own step allows.
inline double soft_constraint_stiffness(double standard_stiffness, double soft_scale, double smaller_mass,
                                        double dt) {
  if (!(dt > 0.0)) return standard_stiffness;
  return std::max(standard_stiffness, soft_scale * 0.5 * smaller_mass / (dt * dt));
}

/// Coulomb friction with exponential decay from static to dynamic (LS-DYNA):
/// mu = FD + (FS - FD) exp(-DC |v_rel|); DC = 0 gives FS.
inline double friction_coefficient(double static_coefficient, double dynamic_coefficient, double decay,
                                   double relative_speed) {
  return dynamic_coefficient + (static_coefficient - dynamic_coefficient) * std::exp(-decay * relative_speed);
}

/// Entry-point adapters: run Kind::locate / Kind::compute_forces with exceptions caught.
template <class Kind>
int contact_locate_entry(const talus_contact_block* block) {
  return guarded_call(block->message, block->message_capacity, [block]() { return Kind::locate(*block); });
}
template <class Kind>
int contact_forces_entry(const talus_contact_block* block) {
  return guarded_call(block->message, block->message_capacity,
                      [block]() { return Kind::compute_forces(*block); });
}

/// The C table entry for a contact kind. Kind provides name, doc, parameters, pair_state (arrays
/// of talus_parameter and talus_state_variable), keywords (talus_keyword_binding with no fields:
/// the core reads the common *CONTACT cards by field name), flags, and static
/// `int locate(const talus_contact_block&)` and `int compute_forces(const talus_contact_block&)`.
template <class Kind>
constexpr talus_contact_kind contact_kind() {
  return talus_contact_kind{sizeof(talus_contact_kind),
                            Kind::name,
                            Kind::doc,
                            Kind::parameters.data(),
                            static_cast<uint32_t>(Kind::parameters.size()),
                            Kind::pair_state.size() ? Kind::pair_state.data() : nullptr,
                            static_cast<uint32_t>(Kind::pair_state.size()),
                            Kind::keywords.data(),
                            static_cast<uint32_t>(Kind::keywords.size()),
                            Kind::flags,
                            nullptr,
                            &contact_locate_entry<Kind>,
                            &contact_forces_entry<Kind>};
}

/// The kinds, factory and tables of a plugin that offers only contact kinds.
template <class... Kinds>
struct ContactPlugin {
  static constexpr std::array<talus_contact_kind, sizeof...(Kinds)> kinds = {contact_kind<Kinds>()...};
  static constexpr talus_contact_factory factory = {sizeof(talus_contact_factory), kinds.data(),
                                                    static_cast<uint32_t>(kinds.size())};
  static const PluginTables& tables() {
    static const PluginTables plugin_tables{nullptr, nullptr, &factory, nullptr};
    return plugin_tables;
  }
};

}  // namespace talus::sdk

/// Defines the entry point of a plugin whose kinds are the contact kinds given.
#define TALUS_DEFINE_CONTACT_PLUGIN(PLUGIN_ID, PLUGIN_VERSION, ...) \
  TALUS_DEFINE_PLUGIN(PLUGIN_ID, PLUGIN_VERSION, (::talus::sdk::ContactPlugin<__VA_ARGS__>::tables))
