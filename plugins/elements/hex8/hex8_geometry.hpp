// Geometry of the trilinear eight-node hexahedron evaluated the Flanagan-Belytschko way:
// the gradient operator B_iI = dV/dx_iI of the exact element volume, the hourglass base
// vectors, and face areas for the characteristic length.
//
// Reference: D. P. Flanagan, T. Belytschko, "A uniform strain hexahedron and quadrilateral with
// orthogonal hourglass control", Int. J. Numer. Meth. Engng 17 (1981) 679-706, eqs. (16), (79).
// Node numbering follows LS-DYNA *ELEMENT_SOLID: 1-4 one face, 5-8 the opposite face.
#pragma once

#include <talus/sdk/independent_loop.hpp>

/// Marks a loop over the elements of a block: iterations are independent (no aliasing between
/// the rows it reads and writes), so the compiler may vectorise it (g++ ivdep, see the SDK header).
#define TALUS_ELEMENT_LOOP TALUS_SDK_INDEPENDENT_LOOP

#include <array>
#include <cmath>

namespace talus::hex8 {

inline constexpr int n_nodes = 8;

/// Node permutations that map node 1's formula onto node I (FB 1981, table after eq. 79).
inline constexpr int node_permutation[8][8] = {
    {0, 1, 2, 3, 4, 5, 6, 7}, {1, 2, 3, 0, 5, 6, 7, 4}, {2, 3, 0, 1, 6, 7, 4, 5}, {3, 0, 1, 2, 7, 4, 5, 6},
    {4, 7, 6, 5, 0, 3, 2, 1}, {5, 4, 7, 6, 1, 0, 3, 2}, {6, 5, 4, 7, 2, 1, 0, 3}, {7, 6, 5, 4, 3, 2, 1, 0}};

/// Hourglass base vectors Gamma_alpha: eta*zeta, zeta*xi, xi*eta, xi*eta*zeta at the nodes.
inline constexpr double hourglass_base[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                                                {1, -1, -1, 1, -1, 1, 1, -1},
                                                {1, -1, 1, -1, 1, -1, 1, -1},
                                                {-1, 1, -1, 1, 1, -1, 1, -1}};

/// Faces as node quadruples, for face areas.
inline constexpr int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                    {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// dV/d(first coordinate) of node I for coordinates (y, z) of the other two directions.
inline double volume_derivative(const int* p, const double* y, const double* z) {
  return (y[p[1]] * ((z[p[5]] - z[p[2]]) - (z[p[3]] - z[p[4]])) + y[p[2]] * (z[p[1]] - z[p[3]]) +
          y[p[3]] * ((z[p[2]] - z[p[7]]) - (z[p[4]] - z[p[1]])) +
          y[p[4]] * ((z[p[7]] - z[p[5]]) - (z[p[1]] - z[p[3]])) + y[p[5]] * (z[p[4]] - z[p[1]]) +
          y[p[7]] * (z[p[3]] - z[p[4]])) /
         12.0;
}

/// Fills b[i][I] = dV/dx_iI and returns the exact volume V = sum_I x_I b[0][I].
inline double gradient_operator(const double (&x)[3][8], double (&b)[3][8]) {
  for (int node = 0; node < n_nodes; ++node) {
    const int* p = node_permutation[node];
    b[0][node] = volume_derivative(p, x[1], x[2]);
    b[1][node] = volume_derivative(p, x[2], x[0]);
    b[2][node] = volume_derivative(p, x[0], x[1]);
  }
  double volume = 0.0;
  for (int node = 0; node < n_nodes; ++node) volume += x[0][node] * b[0][node];
  return volume;
}

/// Area of the largest face, for the characteristic length V / A_max used by LS-DYNA.
inline double largest_face_area(const double (&x)[3][8]) {
  double largest = 0.0;
  for (const auto& face : faces) {
    double d1[3], d2[3];
    for (int i = 0; i < 3; ++i) {
      d1[i] = x[i][face[2]] - x[i][face[0]];
      d2[i] = x[i][face[3]] - x[i][face[1]];
    }
    const double cx = d1[1] * d2[2] - d1[2] * d2[1];
    const double cy = d1[2] * d2[0] - d1[0] * d2[2];
    const double cz = d1[0] * d2[1] - d1[1] * d2[0];
    const double area = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    if (area > largest) largest = area;
  }
  return largest;
}

/// Hourglass shape vectors gamma_alpha = Gamma_alpha - (Gamma_alpha . x_i) b_i / V, which are
/// orthogonal to every linear field (FB 1981 eq. 57); equal to Gamma for a parallelepiped.
inline void hourglass_shape_vectors(const double (&x)[3][8], const double (&b)[3][8], double volume,
                                    double (&gamma)[4][8]) {
  for (int mode = 0; mode < 4; ++mode) {
    double projection[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < 3; ++i)
      for (int node = 0; node < n_nodes; ++node) projection[i] += hourglass_base[mode][node] * x[i][node];
    for (int node = 0; node < n_nodes; ++node) {
      gamma[mode][node] =
          hourglass_base[mode][node] -
          (projection[0] * b[0][node] + projection[1] * b[1][node] + projection[2] * b[2][node]) / volume;
    }
  }
}

}  // namespace talus::hex8

namespace talus::hex8 {

/// Block forms of the functions above, vectorised across elements: an array of rows
/// `rows[r * stride + e]` holds row r (component i of node a is row 8 * i + a) of element e.
/// Every loop over e is contiguous, so the compiler vectorises it; the node permutations are
/// resolved once per block, not per element.

/// dV/dx_iI for elements [0, n) into b (same layout as x) and the exact volumes.
inline void gradient_operator_block(const double* __restrict x, double* __restrict b,
                                    double* __restrict volume, int n, int stride) {
  for (int direction = 0; direction < 3; ++direction) {
    // B_x uses (y, z), B_y uses (z, x), B_z uses (x, y).
    const double* y = x + static_cast<size_t>(8 * ((direction + 1) % 3)) * stride;
    const double* z = x + static_cast<size_t>(8 * ((direction + 2) % 3)) * stride;
    for (int node = 0; node < n_nodes; ++node) {
      const int* p = node_permutation[node];
      const double* __restrict y1 = y + p[1] * stride, * __restrict y2 = y + p[2] * stride,
                               *y3 = y + p[3] * stride, *y4 = y + p[4] * stride, *y5 = y + p[5] * stride,
                               *y7 = y + p[7] * stride;
      const double *z1 = z + p[1] * stride, *z2 = z + p[2] * stride, *z3 = z + p[3] * stride,
                   *z4 = z + p[4] * stride, *z5 = z + p[5] * stride, *z7 = z + p[7] * stride;
      double* __restrict out = b + static_cast<size_t>(8 * direction + node) * stride;
      TALUS_ELEMENT_LOOP
      for (int e = 0; e < n; ++e) {
        out[e] = (y1[e] * ((z5[e] - z2[e]) - (z3[e] - z4[e])) + y2[e] * (z1[e] - z3[e]) +
                  y3[e] * ((z2[e] - z7[e]) - (z4[e] - z1[e])) + y4[e] * ((z7[e] - z5[e]) - (z1[e] - z3[e])) +
                  y5[e] * (z4[e] - z1[e]) + y7[e] * (z3[e] - z4[e])) *
                 (1.0 / 12.0);
      }
    }
  }
  TALUS_ELEMENT_LOOP
  for (int e = 0; e < n; ++e) volume[e] = 0.0;
  for (int node = 0; node < n_nodes; ++node) {
    const double* xa = x + static_cast<size_t>(node) * stride;
    const double* ba = b + static_cast<size_t>(node) * stride;
    TALUS_ELEMENT_LOOP
    for (int e = 0; e < n; ++e) volume[e] += xa[e] * ba[e];
  }
}

/// Largest face area of elements [0, n).
inline void largest_face_area_block(const double* x, double* area, int n, int stride) {
  TALUS_ELEMENT_LOOP
  for (int e = 0; e < n; ++e) area[e] = 0.0;
  for (const auto& face : faces) {
    const double* row[3][4];
    for (int i = 0; i < 3; ++i)
      for (int corner = 0; corner < 4; ++corner)
        row[i][corner] = x + static_cast<size_t>(8 * i + face[corner]) * stride;
    TALUS_ELEMENT_LOOP
    for (int e = 0; e < n; ++e) {
      const double d1x = row[0][2][e] - row[0][0][e], d1y = row[1][2][e] - row[1][0][e],
                   d1z = row[2][2][e] - row[2][0][e];
      const double d2x = row[0][3][e] - row[0][1][e], d2y = row[1][3][e] - row[1][1][e],
                   d2z = row[2][3][e] - row[2][1][e];
      const double cx = d1y * d2z - d1z * d2y, cy = d1z * d2x - d1x * d2z, cz = d1x * d2y - d1y * d2x;
      const double face_area = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
      area[e] = face_area > area[e] ? face_area : area[e];
    }
  }
}

}  // namespace talus::hex8
