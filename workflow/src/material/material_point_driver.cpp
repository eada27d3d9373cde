// The material-point driver: one point of a loaded kind under a homogeneous deformation path.
#include <talus/material_point_driver.hpp>

#include <talus/error.hpp>
#include <talus/model.hpp>
#include <talus/nearest_name.hpp>

#include <talus/tensor3.hpp>

#include <talus/sdk/tensor_state.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace talus {

using namespace tensor3;

const char* to_string(PathKind kind) {
  switch (kind) {
    case PathKind::uniaxial:
      return "uniaxial";
    case PathKind::uniaxial_strain:
      return "uniaxial-strain";
    case PathKind::biaxial:
      return "biaxial";
    case PathKind::shear:
      return "shear";
    case PathKind::volumetric:
      return "volumetric";
    case PathKind::deformation_table:
      return "F-history";
  }
  return "?";
}

Tensor3 rotation_about(const std::array<double, 3>& axis, double angle) {
  const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double n[3] = {axis[0] / length, axis[1] / length, axis[2] / length};
  const double c = std::cos(angle), s = std::sin(angle);
  // Rodrigues: Q = c I + s [n]x + (1 - c) n n^T.
  const double cross[3][3] = {{0.0, -n[2], n[1]}, {n[2], 0.0, -n[0]}, {-n[1], n[0], 0.0}};
  Tensor3 q{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q[i][j] = (i == j ? c : 0.0) + s * cross[i][j] + (1.0 - c) * n[i] * n[j];
  return q;
}

std::vector<double> material_point_parameters(const talus_material_kind& kind,
                                              const std::map<std::string, double>& values) {
  const SourceLocation where{"--param", 0, 0};
  std::vector<std::string> names;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) names.emplace_back(kind.parameters[k].name);
  MaterialDefinition material;
  material.id = 1;
  material.kind = &kind;
  material.keyword = "--param";
  material.location = where;
  for (uint32_t k = 0; k < kind.n_parameters; ++k) material.props.push_back(kind.parameters[k].default_value);
  std::vector<bool> given(kind.n_parameters, false);
  for (const auto& [name, value] : values) {
    const int k = material.parameter_index(name);
    if (k < 0)
      throw InputError(where, std::string("material kind '") + kind.name + "' has no parameter '" + name +
                                  "'" + suggestion_for(name, names));
    material.props[static_cast<size_t>(k)] = value;
    given[static_cast<size_t>(k)] = true;
  }
  for (uint32_t k = 0; k < kind.n_parameters; ++k)
    if ((kind.parameters[k].flags & TALUS_PARAMETER_REQUIRED) && !given[k])
      throw InputError(where, std::string("material kind '") + kind.name + "': parameter " +
                                  kind.parameters[k].name + " is required (" + kind.parameters[k].doc + ")");
  // The deck's own checks (bounds, integers, check_parameters), on a one-material model.
  Model model;
  model.materials[material.id] = material;
  validate_material_parameters(model);
  return material.props;
}

namespace {

double parse_number(const std::string& text, const SourceLocation& where) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  while (end != nullptr && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  if (end == begin || end == nullptr || *end != '\0' || !std::isfinite(value))
    throw InputError(where, "'" + text + "' is not a number");
  return value;
}

}  // namespace

LoadPath read_deformation_table(const std::filesystem::path& file) {
  std::ifstream stream(file);
  if (!stream) throw InputError({file.string(), 0, 0}, "cannot read the deformation-gradient table");
  LoadPath path;
  path.kind = PathKind::deformation_table;
  const std::string expected_header = "t,F11,F12,F13,F21,F22,F23,F31,F32,F33";
  bool have_header = false;
  int line_number = 0;
  for (std::string line; std::getline(stream, line);) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const SourceLocation where{file.string(), line_number, 0};
    if (line.empty() || line[0] == '#') continue;
    if (!have_header) {
      std::string compact;
      for (char c : line)
        if (c != ' ') compact += c;
      if (compact != expected_header)
        throw InputError(where, "expected the header '" + expected_header + "', found '" + line + "'");
      have_header = true;
      continue;
    }
    std::vector<double> numbers;
    std::stringstream items(line);
    for (std::string item; std::getline(items, item, ',');) numbers.push_back(parse_number(item, where));
    if (numbers.size() != 10)
      throw InputError(
          where, "expected 10 values (t and the 9 components of F), found " + std::to_string(numbers.size()));
    Tensor3 f{};
    for (int i = 0; i < 9; ++i) f[i / 3][i % 3] = numbers[static_cast<size_t>(1 + i)];
    if (!(determinant(f) > 0.0)) throw InputError(where, "det F is not positive");
    const double previous = path.table_times.empty() ? 0.0 : path.table_times.back();
    const bool first_at_zero = path.table_times.empty() && numbers[0] == 0.0;
    if (first_at_zero) {
      if (f != identity())
        throw InputError(where, "the row at t = 0 must be F = I (the point starts undeformed)");
      continue;
    }
    if (!(numbers[0] > previous)) throw InputError(where, "times must increase (and start after t = 0)");
    path.table_times.push_back(numbers[0]);
    path.table_gradients.push_back(f);
  }
  if (!have_header)
    throw InputError({file.string(), line_number, 0}, "no header line '" + expected_header + "'");
  if (path.table_times.empty()) throw InputError({file.string(), line_number, 0}, "no rows after the header");
  path.steps = static_cast<int>(path.table_times.size());
  return path;
}

namespace {

/// The response of the point to a trial F, from its committed state.
struct Trial {
  std::array<double, 6> stress{};
  std::vector<double> state;
  double wave_speed = 0.0;
  bool failed = false;
};

/// One point of a kind with its committed state; evaluates trials without committing them.
class DrivenPoint {
 public:
  DrivenPoint(const talus_material_kind& kind, const std::vector<double>& props)
      : kind_(kind), props_(props) {
    for (uint32_t k = 0; k < kind.n_state_variables; ++k)
      state_.push_back(kind.state_variables[k].initial_value);
  }

  Trial evaluate(const Tensor3& f_new, double time, double dt) const {
    Trial trial;
    trial.state.assign(state_.size(), 0.0);
    std::array<double, 6> strain_increment{}, stress_old = stress_;
    std::vector<double> state_old = state_;
    if (kind_.kinematics == TALUS_KINEMATICS_STRAIN_INCREMENT || sdk::has_tensor_states(kind_)) {
      // Mid-step velocity gradient times dt, as hex8 computes it for a homogeneous motion. A
      // deformation-gradient kind works from F; it gets the rotated old stress and tensor states
      // (as from hex8) only when it declares tensor states, the one case where they matter.
      Tensor3 f_mid{}, f_rate{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          f_mid[i][j] = 0.5 * (f_old_[i][j] + f_new[i][j]);
          f_rate[i][j] = f_new[i][j] - f_old_[i][j];
        }
      const Tensor3 l = multiply(f_rate, inverse(f_mid));
      strain_increment = {l[0][0], l[1][1], l[2][2], l[0][1] + l[1][0], l[1][2] + l[2][1], l[2][0] + l[0][2]};
      // Hughes-Winget rotation of the old stress, R = (I - A)^-1 (I + A), A = W dt / 2.
      Tensor3 minus = identity(), plus = identity();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double a = 0.25 * (l[i][j] - l[j][i]);
          minus[i][j] -= a;
          plus[i][j] += a;
        }
      const Tensor3 r = multiply(inverse(minus), plus);
      stress_old = to_voigt(multiply(r, multiply(from_voigt(stress_), transpose(r))));
      // The state variables flagged TALUS_STATE_TENSOR turn with the stress, as in hex8.
      const double rotation[9] = {r[0][0], r[0][1], r[0][2], r[1][0], r[1][1],
                                  r[1][2], r[2][0], r[2][1], r[2][2]};
      sdk::rotate_tensor_states(kind_, rotation, state_old.data(), 1, 0);
    }
    double gradient[9];
    for (int i = 0; i < 9; ++i) gradient[i] = f_new[i / 3][i % 3];
    const double relative_volume = determinant(f_new);
    double wave_speed = 0.0;
    int32_t failed = 0, error_item = -1;
    char message[512] = {0};
    talus_material_block block{};
    block.struct_size = sizeof(block);
    block.n = 1;
    block.ld = 1;
    block.time = time;
    block.dt = dt;
    block.props = props_.data();
    block.strain_increment = strain_increment.data();
    block.deformation_gradient = gradient;
    block.relative_volume = &relative_volume;
    block.stress_old = stress_old.data();
    block.stress_new = trial.stress.data();
    block.state_old = state_old.data();
    block.state_new = trial.state.data();
    block.wave_speed = &wave_speed;
    block.failed = &failed;
    block.message = message;
    block.message_capacity = sizeof(message);
    block.error_item = &error_item;
    const int status = kind_.update(&block);
    if (status != TALUS_STATUS_OK)
      throw RunError(std::string("material '") + kind_.name + "' at t = " + std::to_string(time) + ": " +
                     message);
    trial.wave_speed = wave_speed;
    trial.failed = failed != 0 || failed_;
    return trial;
  }

  void commit(const Tensor3& f_new, const Trial& trial) {
    f_old_ = f_new;
    stress_ = trial.stress;
    state_ = trial.state;
    failed_ = trial.failed;
  }

 private:
  const talus_material_kind& kind_;
  const std::vector<double>& props_;
  Tensor3 f_old_ = identity();
  std::array<double, 6> stress_{};
  std::vector<double> state_;
  bool failed_ = false;
};

/// F of an analytic path at parameter p, with the free lateral stretches `lateral`.
Tensor3 path_gradient(PathKind kind, double p, const std::array<double, 2>& lateral) {
  Tensor3 f = identity();
  switch (kind) {
    case PathKind::uniaxial:
      f[0][0] = 1.0 + p;
      f[1][1] = lateral[0];
      f[2][2] = lateral[1];
      break;
    case PathKind::uniaxial_strain:
      f[0][0] = 1.0 + p;
      break;
    case PathKind::biaxial:
      f[0][0] = f[1][1] = 1.0 + p;
      f[2][2] = lateral[0];
      break;
    case PathKind::shear:
      f[0][1] = p;
      break;
    case PathKind::volumetric:
      for (int i = 0; i < 3; ++i) f[i][i] = std::cbrt(1.0 + p);
      break;
    case PathKind::deformation_table:
      break;
  }
  return f;
}

/// How many lateral stretches the path leaves free: they are solved for zero normal stress.
int free_lateral_stretches(PathKind kind) {
  if (kind == PathKind::uniaxial) return 2;
  if (kind == PathKind::biaxial) return 1;
  return 0;
}

/// The co-rotated normal stresses the lateral iteration drives to zero.
std::array<double, 2> lateral_residual(PathKind kind, const std::array<double, 6>& corotated_stress) {
  if (kind == PathKind::uniaxial) return {corotated_stress[1], corotated_stress[2]};
  return {corotated_stress[2], 0.0};
}

void check_path(const talus_material_kind& kind, const LoadPath& path) {
  const SourceLocation where{"--path", 0, 0};
  if (path.kind == PathKind::deformation_table) {
    if (path.table_times.empty() || path.table_times.size() != path.table_gradients.size())
      throw InputError(where, "the deformation-gradient table has no rows");
  } else {
    if (path.steps < 1) throw InputError(where, "the number of steps must be at least 1");
    if (!(path.rate > 0.0) || !std::isfinite(path.rate)) throw InputError(where, "the rate must be positive");
    if (!std::isfinite(path.end_value)) throw InputError(where, "the end of the path is not a finite number");
    if (path.kind != PathKind::shear && !(1.0 + path.end_value > 0.0))
      throw InputError(where, std::string(to_string(path.kind)) + ": the stretch (or J) must stay positive");
  }
  if (kind.update == nullptr)
    throw InputError(where, std::string("material kind '") + kind.name + "' has no update");
  if (kind.kinematics == TALUS_KINEMATICS_ELONGATION)
    throw InputError({},
                     std::string("material kind '") + kind.name +
                         "' is a force-elongation law of discrete elements (*ELEMENT_DISCRETE); it has no "
                         "stress-strain point to drive: run it in a deck");
}

}  // namespace

MaterialPointHistory drive_material_point(const talus_material_kind& kind, const std::vector<double>& props,
                                          const LoadPath& path, const DriverOptions& options) {
  check_path(kind, path);
  MaterialPointHistory history;
  for (uint32_t k = 0; k < kind.n_state_variables; ++k)
    history.state_names.emplace_back(kind.state_variables[k].name);
  DrivenPoint point(kind, props);
  const bool table = path.kind == PathKind::deformation_table;
  const int steps = table ? static_cast<int>(path.table_times.size()) : path.steps;
  const double end_time = table ? path.table_times.back()
                          : path.end_value == 0.0
                              ? 1.0 / path.rate  // zero deformation: as long as a unit path
                              : std::fabs(path.end_value) / path.rate;
  auto time_at = [&](int k) {
    if (k == 0) return 0.0;
    return table ? path.table_times[static_cast<size_t>(k - 1)] : end_time * k / steps;
  };
  auto rotation_at = [&](double time) {
    return rotation_about(path.rotation_axis, path.rotation_angle * time / end_time);
  };

  // The undeformed start: the kind's response to F = I, not committed.
  {
    const Trial start = point.evaluate(identity(), 0.0, time_at(1));
    MaterialPointSample sample;
    sample.deformation_gradient = identity();
    sample.stress = start.stress;
    sample.state = start.state;
    sample.wave_speed = start.wave_speed;
    sample.failed = start.failed;
    history.samples.push_back(sample);
  }
  const int n_free = free_lateral_stretches(path.kind);
  std::array<double, 2> lateral{1.0, 1.0};
  for (int k = 1; k <= steps; ++k) {
    const double time = time_at(k), dt = time - time_at(k - 1);
    const Tensor3 q = rotation_at(time);
    const double p = table ? 0.0 : path.end_value * k / steps;
    auto gradient_for = [&](const std::array<double, 2>& free) {
      return multiply(
          q, table ? path.table_gradients[static_cast<size_t>(k - 1)] : path_gradient(path.kind, p, free));
    };
    Tensor3 f = gradient_for(lateral);
    Trial trial = point.evaluate(f, time, dt);
    if (n_free > 0) {
      // Newton iteration on the free lateral stretches with a forward-difference Jacobian of the
      // co-rotated lateral normal stresses; the previous step's stretches are the first guess.
      bool converged = false;
      double residual_norm = 0.0;
      for (int iteration = 0; iteration < options.max_lateral_iterations; ++iteration) {
        const auto residual = lateral_residual(path.kind, corotate(q, trial.stress));
        double scale = 0.0;
        for (double s : trial.stress) scale = std::max(scale, std::fabs(s));
        residual_norm = std::max(std::fabs(residual[0]), std::fabs(residual[1]));
        if (residual_norm <= std::max(options.lateral_tolerance * scale, 1e-14)) {
          converged = true;
          break;
        }
        double jacobian[2][2] = {{1.0, 0.0}, {0.0, 1.0}};
        for (int j = 0; j < n_free; ++j) {
          std::array<double, 2> perturbed = lateral;
          const double h = 1e-7 * std::max(1.0, std::fabs(lateral[static_cast<size_t>(j)]));
          perturbed[static_cast<size_t>(j)] += h;
          const auto r = lateral_residual(
              path.kind, corotate(q, point.evaluate(gradient_for(perturbed), time, dt).stress));
          for (int i = 0; i < n_free; ++i)
            jacobian[i][j] = (r[static_cast<size_t>(i)] - residual[static_cast<size_t>(i)]) / h;
        }
        const double det = jacobian[0][0] * jacobian[1][1] - jacobian[0][1] * jacobian[1][0];
        if (!(std::fabs(det) > 0.0)) break;
        const double d0 = (jacobian[1][1] * residual[0] - jacobian[0][1] * residual[1]) / det;
        const double d1 = (jacobian[0][0] * residual[1] - jacobian[1][0] * residual[0]) / det;
        // Keep the stretches positive: at most halve one per iteration.
        const std::array<double, 2> previous = lateral;
        lateral[0] = std::max(lateral[0] - d0, 0.5 * lateral[0]);
        if (n_free > 1) lateral[1] = std::max(lateral[1] - d1, 0.5 * lateral[1]);
        f = gradient_for(lateral);
        trial = point.evaluate(f, time, dt);
        // A step at the round-off of the stretches: the residual is as small as the stiffness of
        // the point lets it be (a bulk modulus of 100 GPa turns 1 ulp of stretch into 1e-14 GPa).
        const double round_off = 8.0 * std::numeric_limits<double>::epsilon();
        if (std::fabs(lateral[0] - previous[0]) <= round_off * lateral[0] &&
            std::fabs(lateral[1] - previous[1]) <= round_off * lateral[1]) {
          residual_norm = std::max(std::fabs(lateral_residual(path.kind, corotate(q, trial.stress))[0]),
                                   std::fabs(lateral_residual(path.kind, corotate(q, trial.stress))[1]));
          converged = true;
          break;
        }
      }
      if (!converged) {
        std::ostringstream message;
        message << to_string(path.kind) << " path, step " << k << " (t = " << time
                << "): the lateral stresses did not reach zero (largest " << residual_norm << " after "
                << options.max_lateral_iterations << " Newton iterations)";
        throw RunError(message.str());
      }
      history.largest_lateral_residual = std::max(history.largest_lateral_residual, residual_norm);
    }
    point.commit(f, trial);
    MaterialPointSample sample;
    sample.time = time;
    sample.deformation_gradient = f;
    sample.log_strain = logarithmic_strain(f);
    sample.stress = trial.stress;
    sample.state = trial.state;
    sample.wave_speed = trial.wave_speed;
    sample.failed = trial.failed;
    history.samples.push_back(sample);
  }
  return history;
}

}  // namespace talus
