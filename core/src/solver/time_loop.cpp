// The central-difference cycle, kinematic conditions, energy accounting and the run driver.
#include <talus/deck_builder.hpp>
#include <talus/results.hpp>
#include <talus/solver.hpp>

#include <iostream>

#include "../contact/contact_interfaces.hpp"
#include "../contact/rigid_walls.hpp"
#include "../output/mass_report.hpp"
#include "../output/solver_outputs.hpp"
#include "../sensors/cross_sections.hpp"
#include "element_block.hpp"
#include "rigid_bodies.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace talus {

void Solver::apply_kinematic_conditions(double time_half, double time_next, double dt, bool full_step) {
  // dof_active_ records which constrained dofs a condition governed over this step: only those
  // get a kinematic acceleration and reaction work; the others are free (e.g. before BIRTH).
  if (full_step) std::fill(dof_active_.begin(), dof_active_.end(), 0);
  for (size_t c = 0; c < model_.constraints.size(); ++c) {
    const NodalConstraint& constraint = model_.constraints[c];
    for (int i = 0; i < 3; ++i)
      if (constraint.fixed[static_cast<size_t>(i)]) {
        velocity_[i][static_cast<size_t>(constraint.node)] = 0.0;
        if (full_step) {
          // Constrained dofs are sorted by (node, direction): this node's x, y, z follow in order.
          size_t k = constraint_dof_index_[c];
          while (constrained_dofs_[k].second != i) ++k;
          dof_active_[k] = 1;
        }
      }
  }
  const double when = full_step ? time_next : time_half;
  for (size_t m = 0; m < model_.prescribed_motions.size(); ++m) {
    const PrescribedMotion& motion = model_.prescribed_motions[m];
    // Whether a condition governs this step is decided once, at the mid-step time, so both
    // half updates and the reaction work agree on it (at t = 0 the mid-step time is 0).
    if (time_half < motion.birth || time_half > motion.death) continue;
    if (full_step) dof_active_[motion_dof_index_[m]] = 1;
    const Curve& curve = model_.curves.at(motion.curve_id);
    const auto node = static_cast<size_t>(motion.node);
    const auto direction = static_cast<size_t>(motion.direction);
    double& v = velocity_[direction][node];
    const size_t dof = motion_dof_index_[m];
    switch (motion.kind) {
      case 0:  // velocity
        v = motion.scale * curve.value(when);
        break;
      case 1:  // acceleration: the free update added f/m; use the prescribed one instead
        v = (full_step ? half_velocity_[dof] : previous_velocity_[dof]) +
            0.5 * dt * motion.scale * curve.value(full_step ? time_next : time_);
        break;
      case 2:  // displacement: move exactly onto the prescribed position at t(n+1)
        if (dt > 0.0) {
          const double displacement_now =
              position_[direction][node] - model_.nodes.reference[direction][node];
          // Half step: land exactly on the prescribed position at t(n+1). Full step: the mean
          // rate over the step, the velocity the node moved with; a curve's slope at t(n+1) would
          // jump at every kink and at the curve's end, and book that jump as reaction work.
          v = full_step ? motion.scale * (curve.value(time_next) - curve.value(time_next - dt)) / dt
                        : (motion.scale * curve.value(time_next) - displacement_now) / dt;
        } else {
          v = motion.scale * curve.slope(when);  // t = 0: start at the prescribed rate
        }
        break;
      default:
        break;
    }
  }
}

double Solver::kinetic_energy() const {
  double energy = 0.0;
  const std::vector<uint8_t>& rigid_member = rigid_bodies_->member_mask();
  for (int i = 0; i < 3; ++i)
    for (size_t node = 0; node < mass_.size(); ++node)
      if (!rigid_member[node]) energy += 0.5 * mass_[node] * velocity_[i][node] * velocity_[i][node];
  if (has_rotations_) energy += rotational_kinetic_energy();
  return energy + rigid_bodies_->kinetic_energy();  // members move with their body's inertia
}

std::vector<RigidBodyState> Solver::rigid_body_states() const {
  return rigid_bodies_->states();
}

double Solver::energy_balance_error() const {
  return balance_error_of(energy_.total(), energy_.external_work);
}

double Solver::balance_error_of(double total, double external_work) const {
  const double expected = initial_total_energy_ + external_work;
  // Relative to the largest energy the run has reached so far, not to the current one: a model
  // that starts at rest (a prescribed motion, gravity) has round-off energies in its first
  // cycles, whose ratio says nothing about the balance.
  const double scale = std::max({std::fabs(expected), std::fabs(total), energy_scale_, 1e-300});
  return (total - expected) / scale;
}

void Solver::step() {
  const double dt = next_dt_;
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw RunError("t = " + std::to_string(time_) + " ms, cycle " + std::to_string(cycle_) +
                   ": the stable time step is not a positive number (" + std::to_string(dt) + ")");
  const double time_half = time_ + 0.5 * dt;
  const double time_next = time_ + dt;
  state_complete_ = false;  // until the cycle has updated everything
  const auto n_nodes = static_cast<int64_t>(mass_.size());

  for (size_t k = 0; k < constrained_dofs_.size(); ++k)
    previous_velocity_[k] =
        velocity_[constrained_dofs_[k].second][static_cast<size_t>(constrained_dofs_[k].first)];
#pragma omp parallel for num_threads(options_.threads) schedule(static)
  for (int64_t node = 0; node < n_nodes; ++node)
    for (int i = 0; i < 3; ++i)
      velocity_[i][static_cast<size_t>(node)] += 0.5 * dt * acceleration_[i][static_cast<size_t>(node)];
  if (has_rotations_) advance_angular_velocities(0.5 * dt);
  rigid_bodies_->begin_step(time_, dt, position_, velocity_);
  apply_kinematic_conditions(time_half, time_next, dt, false);
  for (size_t k = 0; k < constrained_dofs_.size(); ++k)
    half_velocity_[k] =
        velocity_[constrained_dofs_[k].second][static_cast<size_t>(constrained_dofs_[k].first)];
  // Body loads are recomputed into external_force_ by compute_forces; keep f_ext(n) by a swap.
  if (!model_.body_loads.empty()) std::swap(previous_external_force_, external_force_);
#pragma omp parallel for num_threads(options_.threads) schedule(static)
  for (int64_t node = 0; node < n_nodes; ++node)
    for (int i = 0; i < 3; ++i)
      position_[i][static_cast<size_t>(node)] += dt * velocity_[i][static_cast<size_t>(node)];
  rigid_bodies_->place_members(position_);

  compute_forces(time_next, dt);
  if (!contacts_->empty()) {  // contact forces join the nodal force; their work is contact energy
    contacts_->follow_erosion(erosions_);  // eroded solids and shells leave, exposed faces join
    contacts_->apply(time_next, dt, cycle_, mass_, position_, velocity_, internal_force_);
  }
  // Rigid walls act on the motion the other forces would give: their forces join the nodal
  // force (internal_force_, rebuilt every cycle); their work is external work.
  double work = rigid_walls_->empty() ? 0.0
                                      : rigid_walls_->apply(time_next, dt, mass_, position_, velocity_,
                                                            internal_force_, external_force_);

  // External work of applied loads over the step, trapezoidal in the force.
  if (!model_.body_loads.empty())
    for (int i = 0; i < 3; ++i)
      for (size_t node = 0; node < mass_.size(); ++node)
        work +=
            dt * velocity_[i][node] * 0.5 * (previous_external_force_[i][node] + external_force_[i][node]);
  bool finite = true;
#pragma omp parallel for num_threads(options_.threads) schedule(static) reduction(&& : finite)
  for (int64_t index = 0; index < n_nodes; ++index) {
    const auto node = static_cast<size_t>(index);
    for (int i = 0; i < 3; ++i) {
      const double total = internal_force_[i][node] + external_force_[i][node];
      acceleration_[i][node] = mass_[node] > 0.0 ? total / mass_[node] : 0.0;
      finite = finite && std::isfinite(acceleration_[i][node]) && std::isfinite(position_[i][node]);
    }
  }
  if (!finite) {
    for (size_t node = 0; node < mass_.size(); ++node)
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(acceleration_[i][node]) || !std::isfinite(position_[i][node]))
          throw RunError("t = " + std::to_string(time_next) + " ms, cycle " + std::to_string(cycle_ + 1) +
                         ": non-finite acceleration or position at node " +
                         std::to_string(model_.nodes.ids[node]) + " (the run went unstable)");
  }
  contacts_->constrain_tied(mass_, velocity_, acceleration_);  // tied slave nodes follow their faces
#pragma omp parallel for num_threads(options_.threads) schedule(static)
  for (int64_t node = 0; node < n_nodes; ++node)
    for (int i = 0; i < 3; ++i)
      velocity_[i][static_cast<size_t>(node)] += 0.5 * dt * acceleration_[i][static_cast<size_t>(node)];
  if (has_rotations_) advance_angular_velocities(0.5 * dt);
  work += rigid_bodies_->finish_step(time_next, dt, internal_force_, external_force_, position_, velocity_,
                                     acceleration_);
  apply_kinematic_conditions(time_half, time_next, dt, true);
  // Reactions at constrained degrees of freedom do work on the model: r = m dv/dt - f_mean.
  for (size_t k = 0; k < constrained_dofs_.size(); ++k) {
    if (!dof_active_[k]) continue;  // free over this step: its acceleration is f / m
    const auto [node_index, i] = constrained_dofs_[k];
    const auto node = static_cast<size_t>(node_index);
    const double total = internal_force_[i][node] + external_force_[i][node];
    const double v_next = velocity_[i][node];
    const double reaction =
        mass_[node] * (v_next - previous_velocity_[k]) / dt - 0.5 * (previous_total_force_[i][node] + total);
    work += reaction * dt * half_velocity_[k];
    acceleration_[i][node] = (v_next - previous_velocity_[k]) / dt;
  }
#pragma omp parallel for num_threads(options_.threads) schedule(static)
  for (int64_t index = 0; index < n_nodes; ++index)
    for (int i = 0; i < 3; ++i)
      previous_total_force_[i][static_cast<size_t>(index)] =
          internal_force_[i][static_cast<size_t>(index)] + external_force_[i][static_cast<size_t>(index)];

  double internal = 0.0, hourglass = 0.0, minimum = std::numeric_limits<double>::infinity();
  accumulate_block_results(internal, hourglass, minimum);
  minimum = std::min(minimum, rigid_bodies_->stable_time_step());
  if (!contacts_->empty()) minimum = std::min(minimum, contacts_->stable_time_step());
  internal += rigid_bodies_->joint_energy_increment();  // stored and dissipated by joints
  energy_.internal += internal;
  energy_.hourglass += hourglass;
  energy_.external_work += work;
  energy_.kinetic = kinetic_energy();
  energy_.contact = contacts_->energy();
  time_ = time_next;
  energy_.time = time_;
  dt_ = dt;
  ++cycle_;
  state_complete_ = true;  // the checks below may stop the run, on a consistent state
  // With every element deleted nothing limits the step: the free nodes go on at the last one.
  next_dt_ = std::isfinite(minimum) ? model_.controls.time_step_scale * minimum : dt;
  if (model_.controls.minimum_time_step_ratio > 0.0 && first_dt_ > 0.0 &&
      next_dt_ < model_.controls.minimum_time_step_ratio * first_dt_)
    throw RunError("t = " + std::to_string(time_) + " ms, cycle " + std::to_string(cycle_) +
                   ": the time step fell below DTMIN x the first step");
  energy_scale_ = std::max(
      {energy_scale_, std::fabs(energy_.total()), std::fabs(initial_total_energy_ + energy_.external_work)});
  const double error = energy_balance_error();
  // The summary's figure: the largest discrepancy over the run against the largest energy of
  // the run (at the end), so that the round-off of a start from rest does not dominate it.
  largest_energy_error_ = std::max(
      largest_energy_error_, std::fabs(energy_.total() - initial_total_energy_ - energy_.external_work));
  const double energy_in = std::fabs(initial_total_energy_) + std::fabs(energy_.external_work) + 1e-300;
  if (energy_.total() > model_.controls.energy_growth_limit * energy_in) {
    std::ostringstream message;
    message << "t = " << time_ << " ms, cycle " << cycle_ << ": the energy grew to "
            << energy_.total() / energy_in << " times the energy put in (kinetic " << energy_.kinetic
            << ", internal " << energy_.internal << ", hourglass " << energy_.hourglass << ", external work "
            << energy_.external_work << " J; balance error " << 100.0 * error << " %): the run is unstable";
    throw RunError(message.str());
  }
}

namespace {

std::string format_seconds(double seconds) {
  std::ostringstream text;
  if (seconds < 120.0)
    text << static_cast<int>(std::ceil(seconds)) << " s";
  else
    text << static_cast<int>(std::ceil(seconds / 60.0)) << " min";
  return text.str();
}

}  // namespace

RunSummary Solver::run() {
  using clock = std::chrono::steady_clock;
  RunSummary summary;
  summary.threads = options_.threads;
  summary.first_time_step = next_dt_;
  first_dt_ = next_dt_;
  summary.energy_start = energy_;
  summary.kinds = kinds_used();
  summary.part_masses = part_masses();
  summary.mass_scaling_time_step = model_.controls.mass_scaling_time_step;
  for (size_t k = 0; k < cross_sections_->size(); ++k)
    summary.cross_sections.push_back(cross_sections_->id(k));
  if (options_.progress != nullptr) log_masses(*options_.progress, summary);
  if (!contacts_->empty()) {  // also records the IGNORE reference depths: with or without a log
    const std::vector<std::string> penetrations = contacts_->initial_penetrations(position_, mass_);
    if (options_.progress != nullptr)
      for (const std::string& line : penetrations) *options_.progress << "talus: warning: " << line << '\n';
  }
  const double end_time = model_.controls.end_time;
  const auto start = clock::now();
  auto last_progress = start;
  try {
    open_outputs();
    open_field_output(summary.kinds);
    if (!initial_error_.empty()) throw RunError(initial_error_);  // no forces at t = 0: no rows
    write_histories();
    write_field_frame();
    while (true) {
      if (model_.controls.end_cycle > 0 && cycle_ >= model_.controls.end_cycle) break;
      if (end_time > 0.0) {  // ENDCYC alone leaves ENDTIM at 0: no time limit then
        const double remaining = end_time - time_;
        if (remaining <= 1e-9 * std::max(end_time, next_dt_)) break;
        if (next_dt_ > remaining) next_dt_ = remaining;
      }
      step();
      write_histories();
      write_field_frame();
      const auto now = clock::now();
      if (options_.progress != nullptr &&
          std::chrono::duration<double>(now - last_progress).count() >= options_.progress_interval_seconds) {
        last_progress = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        // Time left from the fraction done: of the end time, or of ENDCYC when that is the limit.
        const double done =
            end_time > 0.0 ? time_ / end_time
                           : static_cast<double>(cycle_) / static_cast<double>(model_.controls.end_cycle);
        const double left = done > 0.0 ? elapsed * std::max(0.0, 1.0 - done) / done : 0.0;
        char line[256];
        std::snprintf(line, sizeof(line),
                      "talus: t = %.4e ms of %.4e (%.1f %%), cycle %lld, dt = %.3e ms, energy error %.3f %%, "
                      "about %s left\n",
                      time_, end_time, end_time > 0 ? 100.0 * time_ / end_time : 100.0,
                      static_cast<long long>(cycle_), dt_, 100.0 * energy_balance_error(),
                      format_seconds(left).c_str());
        *options_.progress << line << std::flush;
      }
    }
    write_histories(true);
    write_field_frame(true);
  } catch (const std::exception& error) {
    summary.termination = "error";
    summary.reason = error.what();
    // The state the run stopped in, when it is finite (a DTMIN or energy-growth stop), closes the
    // histories; a failed force computation leaves time where the last written row is.
    if (initial_error_.empty() && state_complete_ && std::isfinite(energy_.total())) {
      try {
        write_histories(true);
      } catch (const std::exception&) {
      }
      try {
        write_field_frame(true);
      } catch (const std::exception&) {
      }
    }
  }
  finish_field_output(summary);  // the frames handed over are written before the run returns
  summary.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  summary.time_end = time_;
  summary.cycles = cycle_;
  summary.element_cycles_per_second =
      summary.wall_seconds > 0.0
          ? static_cast<double>(n_elements_) * static_cast<double>(cycle_) / summary.wall_seconds
          : 0.0;
  summary.energy_end = energy_;
  summary.largest_energy_error = energy_scale_ > 0.0 ? largest_energy_error_ / energy_scale_ : 0.0;
  summary.erosions = erosions_;
  summary.rigid_bodies = rigid_bodies_->states();
  for (size_t k = 0; k < contacts_->size(); ++k)
    summary.contact_first_times.emplace_back(contacts_->id(k), contacts_->first_contact_time(k));
  summary.friction_energy = contacts_->friction_energy();
  if (options_.progress != nullptr) {
    char line[320];
    std::snprintf(
        line, sizeof(line),
        "talus: %s termination at t = %.4e ms after %lld cycles, %.2f s wall, %.3g element-cycles/s\n",
        summary.termination.c_str(), time_, static_cast<long long>(cycle_), summary.wall_seconds,
        summary.element_cycles_per_second);
    *options_.progress << line;
    if (summary.field_output) {
      const FieldOutputStats& fields = summary.field_output_stats;
      std::snprintf(line, sizeof(line),
                    "talus: field output: %lld frames, %.1f MB, writer %.3f s, solver stalled %.3f s\n",
                    static_cast<long long>(fields.frames), static_cast<double>(fields.bytes) / 1e6,
                    fields.writer_seconds, fields.solver_stall_seconds);
      *options_.progress << line;
    }
    if (!summary.reason.empty()) *options_.progress << "talus: error: " << summary.reason << '\n';
  }
  if (!options_.output_directory.empty()) {
    try {
      write_summary(options_.output_directory, summary, model_);
    } catch (const std::exception& error) {
      summary.termination = "error";
      summary.reason += std::string(summary.reason.empty() ? "" : "; ") +
                        "summary.json could not be written: " + error.what();
      if (options_.progress != nullptr) *options_.progress << "talus: error: " << error.what() << '\n';
    }
  }
  return summary;
}

RunSummary run_deck(const std::filesystem::path& deck, const RunOptions& options,
                    const std::vector<ParameterOverride>& overrides,
                    const std::vector<std::filesystem::path>& plugin_paths, const ReadOptions& read_options,
                    const BuildOptions& build_options) {
  PluginRegistry registry;
  registry.load_default_plugins(plugin_paths);
  Model model = read_model(deck, registry, read_options, build_options);
  std::ostream& messages = options.progress != nullptr ? *options.progress : std::cerr;
  for (const std::string& warning : model.input.warnings) messages << "talus: warning: " << warning << '\n';
  apply_parameter_overrides(model, overrides);
  Solver solver(model, registry, options);
  return solver.run();
}

}  // namespace talus
