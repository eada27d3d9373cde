// Driving one material point of any loaded kind along a homogeneous deformation path: the basis
// of `talus material-test`, of calibration and of the shared material checks.
//
// The path prescribes the deformation gradient F(t). A deformation-gradient kind receives F(t)
// directly. A strain-increment kind receives what the hex8 element gives it for a homogeneous
// motion: the velocity gradient at the mid-step configuration, L dt = (F1 - F0) ((F0 + F1)/2)^-1,
// split into the strain increment D dt (engineering shear) and the spin W dt, with the old stress
// and the state variables flagged TALUS_STATE_TENSOR rotated by the Hughes-Winget rotation
// R = (I - W dt/2)^-1 (I + W dt/2) (a deformation-gradient kind with tensor states gets that
// rotation of its old stress and tensor states too, as hex8 gives it).
//
// Reported strain: the logarithmic (Hencky) strain ln V = 1/2 ln(F F^T), in the global frame,
// with tensor (not engineering) shear components. Stress: Cauchy, global frame. Time: the path
// parameter divided by the rate (see LoadPath).
#pragma once

#include <talus/abi.h>
#include <talus/tensor3.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace talus {

/// Where a point is driven.
enum class PathKind {
  uniaxial,          ///< stretch along x; lateral normal stresses solved to zero (Newton)
  uniaxial_strain,   ///< F = diag(s, 1, 1)
  biaxial,           ///< equibiaxial F = diag(s, s, free); the z normal stress solved to zero
  shear,             ///< simple shear F = I + gamma e1 (x) e2
  volumetric,        ///< F = J^(1/3) I
  deformation_table  ///< F(t) from a CSV file `t,F11,F12,...,F33`
};

/// "uniaxial", ... as the command line spells them.
const char* to_string(PathKind kind);

/// A homogeneous deformation path.
///
/// For the analytic paths, the path parameter p runs linearly from 0 to `end_value` in `steps`
/// increments: p = s - 1 (engineering strain) for uniaxial, uniaxial-strain and biaxial, p = gamma
/// for shear, p = J - 1 for volumetric. Time is |p| / rate (rate in 1/time; 1/ms in the default
/// units), so the rate sets dt = |end_value| / (steps rate). A table path uses its own times.
struct LoadPath {
  PathKind kind = PathKind::uniaxial;
  double end_value = 0.1;
  int steps = 100;
  double rate = 1.0;
  /// Rows of a table path: time and F (row-major).
  std::vector<double> table_times;
  std::vector<Tensor3> table_gradients;
  /// A rigid rotation superposed on the path, growing linearly from 0 to `rotation_angle` (rad)
  /// about `rotation_axis`: F(t) = Q(t) F_path(t). Lateral stresses are then solved in the
  /// rotated frame (Q^T sigma Q). Zero angle: none.
  double rotation_angle = 0.0;
  std::array<double, 3> rotation_axis{0.0, 0.0, 1.0};
};

/// Reads a table path: a first line "# units: ...", a header `t,F11,F12,F13,F21,...,F33`, then
/// rows. Times must increase; det F must be positive. Throws InputError naming file and line.
LoadPath read_deformation_table(const std::filesystem::path& file);

/// One recorded state of the point.
struct MaterialPointSample {
  double time = 0.0;
  Tensor3 deformation_gradient{};
  std::array<double, 6> log_strain{};  ///< Voigt xx yy zz xy yz zx, tensor shear
  std::array<double, 6> stress{};      ///< Cauchy, Voigt
  std::vector<double> state;           ///< in the kind's state-variable order
  double wave_speed = 0.0;
  bool failed = false;
};

struct MaterialPointHistory {
  std::vector<std::string> state_names;
  std::vector<MaterialPointSample> samples;  ///< the undeformed start, then one per step
  /// Largest |lateral stress| left by the uniaxial or biaxial Newton iteration, over all steps.
  double largest_lateral_residual = 0.0;
};

/// The kind's parameter vector from name=value pairs, checked exactly as a deck's material is:
/// unknown names (with a did-you-mean suggestion), required parameters, bounds, integer flags
/// and the kind's check_parameters. Throws InputError located at "--param".
std::vector<double> material_point_parameters(const talus_material_kind& kind,
                                              const std::map<std::string, double>& values);

struct DriverOptions {
  /// Lateral stress tolerance of the uniaxial/biaxial iteration, relative to the largest stress
  /// component of the trial (absolute floor 1e-14 of the stress unit).
  double lateral_tolerance = 1e-10;
  int max_lateral_iterations = 30;
};

/// Drives the point along the path. Throws RunError when the kind reports an error (with its
/// message) or the lateral iteration does not converge.
MaterialPointHistory drive_material_point(const talus_material_kind& kind, const std::vector<double>& props,
                                          const LoadPath& path, const DriverOptions& options = {});

/// The rotation by `angle` (rad) about `axis` (normalised here).
Tensor3 rotation_about(const std::array<double, 3>& axis, double angle);

}  // namespace talus
