// Small 3x3 tensor operations, for the element sensors (logarithmic strain) and the
// material-point driver of the workflow library.
#pragma once

#include <talus/sdk/symmetric_eigen.hpp>

#include <array>
#include <cmath>
#include <utility>

namespace talus {

/// A 3 x 3 tensor, row-major: t[i][j].
using Tensor3 = std::array<std::array<double, 3>, 3>;

}  // namespace talus

namespace talus::tensor3 {

inline Tensor3 identity() {
  return Tensor3{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
}

inline Tensor3 multiply(const Tensor3& a, const Tensor3& b) {
  Tensor3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

inline Tensor3 transpose(const Tensor3& a) {
  Tensor3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}

inline double determinant(const Tensor3& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

/// Inverse by cofactors; the caller makes sure det a != 0.
inline Tensor3 inverse(const Tensor3& a) {
  const double det = determinant(a);
  Tensor3 inv{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
    }
  return inv;
}

/// Voigt index of a symmetric tensor component (xx yy zz xy yz zx).
inline constexpr int voigt_index[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};

inline Tensor3 from_voigt(const std::array<double, 6>& v) {
  Tensor3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = v[voigt_index[i][j]];
  return t;
}

inline std::array<double, 6> to_voigt(const Tensor3& t) {
  return {t[0][0], t[1][1], t[2][2], t[0][1], t[1][2], t[2][0]};
}

/// Q^T S Q for a symmetric S in Voigt form: S expressed in the frame Q rotated into.
inline std::array<double, 6> corotate(const Tensor3& q, const std::array<double, 6>& s) {
  return to_voigt(multiply(transpose(q), multiply(from_voigt(s), q)));
}

/// Eigenvalues and eigenvectors (columns of `vectors`) of a symmetric tensor (the SDK's Jacobi
/// solver, which plugins use too).
inline void symmetric_eigen(const Tensor3& a, std::array<double, 3>& values, Tensor3& vectors) {
  const sdk::SymmetricEigen eigen = sdk::symmetric_eigen(a);
  values = eigen.values;
  vectors = eigen.vectors;
}

/// Hencky strain ln V = 1/2 ln(F F^T), Voigt with tensor shear.
inline std::array<double, 6> logarithmic_strain(const Tensor3& f) {
  const Tensor3 b = multiply(f, transpose(f));
  std::array<double, 3> values{};
  Tensor3 vectors{};
  symmetric_eigen(b, values, vectors);
  Tensor3 strain{};
  for (int k = 0; k < 3; ++k) {
    const double log_stretch = 0.5 * std::log(values[k]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) strain[i][j] += log_stretch * vectors[i][k] * vectors[j][k];
  }
  return to_voigt(strain);
}

}  // namespace talus::tensor3
