// The explicit central-difference time loop (Belytschko, Liu, Moran, "Nonlinear Finite
// Elements for Continua and Structures", box 6.1: half-step velocity updates, full-step
// velocities for energies):
//   v(n+1/2) = v(n) + (t(n+1/2) - t(n)) a(n);   kinematic conditions on v(n+1/2)
//   x(n+1)   = x(n) + dt v(n+1/2)
//   f(n+1)   = element blocks (material inside) + body loads;  a(n+1) = f / m
//   v(n+1)   = v(n+1/2) + (t(n+1) - t(n+1/2)) a(n+1);  kinematic conditions on v(n+1)
//   dt(n+3/2) = scale * min over elements of the stable step;  energies;  histories
#pragma once

#include <talus/deck_builder.hpp>
#include <talus/model.hpp>
#include <talus/plugin_host.hpp>
#include <talus/rigid_body_state.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace talus {

struct RunOptions {
  std::filesystem::path output_directory;  ///< empty: write nothing
  int threads = 1;
  int block_length = 128;            ///< ld of element blocks, at most TALUS_MAX_BLOCK_LENGTH
  std::ostream* progress = nullptr;  ///< progress lines (stderr in the command line)
  double progress_interval_seconds = 2.0;
};

struct EnergyState {
  double time = 0.0;
  double kinetic = 0.0;
  double internal = 0.0;
  double hourglass = 0.0;
  double external_work = 0.0;
  /// Internal and hourglass energy of the elements deleted so far (erosion): taken out of
  /// `internal` and `hourglass` at deletion and counted here, so the balance still closes.
  double eroded = 0.0;
  /// Work the nodes did on the contact interfaces (*CONTACT_...): stored in the penalty springs,
  /// dissipated by their damping and friction (core/src/contact/contact_interfaces.hpp).
  double contact = 0.0;
  double total() const { return kinetic + internal + hourglass + eroded + contact; }
};

/// An element deleted because its material failed (erosion), as the run log records it.
struct ErosionEvent {
  double time = 0.0;  ///< t(n+1) of the cycle its material failed in
  int64_t element_id = 0;
  int64_t part_id = 0;
  std::string reason;  ///< from the material, e.g. "effective plastic strain reached FAIL"
  /// The energy it took out (eroded energy): its internal plus hourglass energy at deletion, less
  /// the half of its last step its nodes never felt, dt v(n+1/2) . f(n+1) / 2 (solver.cpp).
  double internal_energy = 0.0;
};

/// Which plugin provided a kind used in the run.
struct KindUsage {
  std::string family;  ///< "element" or "material"
  std::string name;
  KindOrigin origin;
};

/// What writing the field output cost: the solver thread's share (copying each frame, waiting
/// for a free frame buffer) against the writer thread's.
struct FieldOutputStats {
  int64_t frames = 0;  ///< frames written completely
  uint64_t bytes = 0;
  double writer_seconds = 0.0;        ///< background thread: serialising and writing
  double solver_copy_seconds = 0.0;   ///< solver thread: copying the state into a frame buffer
  double solver_wait_seconds = 0.0;   ///< solver thread: waiting for the writer to free a buffer
  double solver_stall_seconds = 0.0;  ///< copy + wait
};

/// The mass of one part as the run moves it: its elements' lumped mass, the point masses given
/// to it (*ELEMENT_MASS PID), and what mass scaling added to its elements (DT2MS < 0).
struct PartMass {
  int64_t part_id = 0;  ///< 0: point masses given to no part
  double element_mass = 0.0;
  double point_mass = 0.0;
  double added_mass = 0.0;
  int64_t scaled_elements = 0;  ///< elements that received mass
  double total() const { return element_mass + point_mass + added_mass; }
};

struct RunSummary {
  std::string termination = "normal";  ///< "normal" or "error"
  std::string reason;
  double time_end = 0.0;
  int64_t cycles = 0;
  double wall_seconds = 0.0;
  double element_cycles_per_second = 0.0;
  double first_time_step = 0.0;
  EnergyState energy_start;
  EnergyState energy_end;
  double largest_energy_error = 0.0;  ///< largest |balance error| as a fraction
  int threads = 1;
  std::vector<KindUsage> kinds;
  std::vector<ErosionEvent> erosions;  ///< every element deleted, in order
  bool field_output = false;           ///< whether the run wrote field output (see field_output_stats)
  FieldOutputStats field_output_stats;
  std::vector<RigidBodyState> rigid_bodies;  ///< mass properties and final motion of each rigid body
  std::vector<PartMass> part_masses;         ///< by part id
  double mass_scaling_time_step = 0.0;       ///< DT2MS as read (0: no mass scaling)
  std::vector<int64_t> cross_sections;       ///< ids written as histories/section_<id>.csv
  /// Per contact interface (histories/contact_<id>.csv): its id and the first time it carried a
  /// force (-1: never), and the energy friction dissipated in all of them.
  std::vector<std::pair<int64_t, double>> contact_first_times;
  double friction_energy = 0.0;
};

/// One element block: elements of one part, element kind and material, in chunks of ld.
struct ElementBlock;
class RigidBodies;
class MassScaling;
class CrossSections;
class NodeSensors;
class ElementSensors;
/// The nodal pass of element kinds with nodal fields (ABI 1.2).
class NodalFields;
/// *RIGIDWALL_PLANAR walls (core/src/contact/rigid_walls.hpp).
class RigidWalls;
/// *CONTACT_... interfaces (core/src/contact/contact_interfaces.hpp).
class ContactInterfaces;

class Solver {
 public:
  /// Builds blocks and lumped masses; throws InputError for a model that cannot run.
  Solver(const Model& model, const PluginRegistry& registry, RunOptions options);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Runs to the end time (or an error), writing results as it goes; never throws for a run
  /// that goes wrong: the summary says why it stopped.
  RunSummary run();

  /// Advances one cycle; throws RunError when the cycle cannot be completed.
  void step();

  /// Why the evaluation at t = 0 failed (a plugin error, an inverted element), or empty.
  const std::string& initial_error() const { return initial_error_; }
  double time() const { return time_; }
  int64_t cycle() const { return cycle_; }
  double next_time_step() const { return next_dt_; }
  const EnergyState& energy() const { return energy_; }
  double energy_balance_error() const;
  /// The balance error for a given total energy and external work (the same formula).
  double balance_error_of(double total, double external_work) const;
  const std::array<std::vector<double>, 3>& positions() const { return position_; }
  const std::array<std::vector<double>, 3>& velocities() const { return velocity_; }
  const std::array<std::vector<double>, 3>& internal_forces() const { return internal_force_; }
  const std::vector<double>& nodal_mass() const { return mass_; }
  /// Whether some element kind carries rotations (shells, beams): then the arrays below are sized.
  bool has_rotations() const { return has_rotations_; }
  /// Angular velocities (rad/time, global axes), internal moments and rotary inertias per node;
  /// empty without rotational degrees of freedom.
  const std::array<std::vector<double>, 3>& angular_velocities() const { return angular_velocity_; }
  const std::array<std::vector<double>, 3>& internal_moments() const { return internal_moment_; }
  const std::vector<double>& nodal_rotary_inertia() const { return rotary_inertia_; }
  /// Mass of each part (kg in the default units), from its elements' lumped masses.
  const std::map<int64_t, double>& part_mass() const { return part_mass_; }
  size_t n_elements() const { return n_elements_; }
  /// Current stress (Voigt) of the element with this id; throws if unknown.
  std::array<double, 6> element_stress(int64_t element_id) const;
  std::vector<KindUsage> kinds_used() const;
  /// Every element deleted so far, in the order of deletion.
  const std::vector<ErosionEvent>& erosions() const { return erosions_; }
  /// Mass properties and current motion of every rigid body (*MAT_RIGID parts, nodal rigid bodies).
  std::vector<RigidBodyState> rigid_body_states() const;
  /// Element, point and added (mass scaling) mass by part, as summary.json reports it.
  std::vector<PartMass> part_masses() const;

 private:
  /// Deletes the elements whose kind reported a failure in the last force computation: their
  /// forces this cycle are dropped, their energy moves to eroded, the deletion is logged.
  void erode_failed_elements(double time, double dt);
  /// Power of an element's forces of this cycle on its nodes' velocities v(n+1/2).
  double dropped_force_power(const ElementBlock& block, int element) const;
  /// Writes the deletions not yet written to histories/erosion.csv and the run log.
  void write_erosions();
  void build_blocks();
  void compute_mass();
  // Rotational degrees of freedom (rotations.cpp): nodes of shells and beams.
  void build_moment_assembly();
  void assemble_moments();
  /// omega += step * M / I, then the fixed rotations (SPC, *NODE RC) set to zero.
  void advance_angular_velocities(double step);
  double rotational_kinetic_energy() const;
  void compute_forces(double time, double dt);
  /// The acceleration the body loads (*LOAD_BODY_X/Y/Z) impose at `time`, global components.
  std::array<double, 3> body_load_acceleration(double time) const;
  void apply_kinematic_conditions(double time_half, double time_next, double dt, bool full_step);
  /// Sums the blocks' energy increments, finds the smallest stable step, and makes the new
  /// state current (old and new buffers swap).
  void accumulate_block_results(double& internal, double& hourglass, double& minimum_time_step);
  double history_interval() const;
  double kinetic_energy() const;

  const Model& model_;
  const PluginRegistry& registry_;
  RunOptions options_;
  std::vector<std::unique_ptr<ElementBlock>> blocks_;
  std::vector<double> element_force_buffer_;
  /// Per-thread scratch for element kinds, 64-byte aligned.
  struct AlignedBuffer {
    double* data = nullptr;
    size_t bytes = 0;
    ~AlignedBuffer();
  };
  std::vector<std::unique_ptr<AlignedBuffer>> workspaces_;
  void allocate_workspaces();
  std::vector<int64_t> node_contribution_start_;
  std::vector<int64_t> node_contribution_offset_;
  std::array<std::vector<double>, 3> position_, velocity_, acceleration_, internal_force_,
      previous_total_force_, external_force_, previous_external_force_;
  std::vector<double> mass_;
  bool has_rotations_ = false;
  std::array<std::vector<double>, 3> angular_velocity_, internal_moment_;
  std::vector<double> rotary_inertia_;
  std::vector<int64_t> moment_contribution_start_;        // per node, into moment_contribution_offset_
  std::vector<int64_t> moment_contribution_offset_;       // into element_force_buffer_
  std::vector<std::pair<int32_t, int>> fixed_rotations_;  // (node, axis)
  std::map<int64_t, double> part_mass_;
  std::vector<std::pair<int32_t, int>> constrained_dofs_;  // unique (node, direction)
  std::vector<double> previous_velocity_;                  // v(n) per constrained dof
  std::vector<double> half_velocity_;                      // v(n+1/2) per constrained dof
  std::vector<size_t> motion_dof_index_;                   // constrained dof of each motion
  std::vector<size_t> constraint_dof_index_;               // first constrained dof of each SPC's node
  std::vector<uint8_t> dof_active_;                        // a condition governed the dof over the last step
  std::string initial_error_;  // a failure of the t = 0 evaluation, reported by run()
  struct Outputs;
  std::unique_ptr<Outputs> outputs_;
  void open_outputs();
  void write_histories(bool final_row = false);
  std::vector<std::vector<double>> sample_histories() const;
  struct FieldOutputState;
  std::unique_ptr<FieldOutputState> fields_;
  void open_field_output(const std::vector<KindUsage>& kinds);
  /// Hands a frame to the field output when one is due (or always, for the final state).
  void write_field_frame(bool final_frame = false);
  /// Writes the frames handed over and records the cost in the summary; reports failures there.
  void finish_field_output(RunSummary& summary);
  size_t n_elements_ = 0;
  double time_ = 0.0;
  double dt_ = 0.0;       // last step taken
  double next_dt_ = 0.0;  // stable step for the next cycle
  int64_t cycle_ = 0;
  EnergyState energy_;
  double initial_total_energy_ = 0.0;
  double energy_scale_ = 0.0;  // the largest |total| or |initial + external work| so far
  double first_dt_ = 0.0;
  double largest_energy_error_ = 0.0;  // the largest |total - initial - external work| so far
  bool state_complete_ = true;         // false while a cycle is half done (positions moved, forces not)
  std::vector<ErosionEvent> erosions_;
  size_t erosions_written_ = 0;
  /// Registers the model's curves with the registry's host services for the solver's lifetime.
  struct CurveRegistration {
    const PluginRegistry& registry;
    const std::map<int64_t, Curve>& curves;
    CurveRegistration(const PluginRegistry& r, const std::map<int64_t, Curve>& c) : registry(r), curves(c) {
      registry.register_run_curves(curves);
    }
    ~CurveRegistration() { registry.clear_run_curves(curves); }
    CurveRegistration(const CurveRegistration&) = delete;
    CurveRegistration& operator=(const CurveRegistration&) = delete;
  };
  std::unique_ptr<CurveRegistration> curve_registration_;
  std::unique_ptr<RigidBodies> rigid_bodies_;  // rigid_bodies.hpp: bodies moved as a whole
  // Point masses by part (core/src/solver/point_masses.hpp), mass scaling for DT2MS < 0
  // (mass_scaling.hpp) and the cross sections written as histories (core/src/sensors/).
  std::map<int64_t, double> point_mass_;
  std::unique_ptr<MassScaling> mass_scaling_;
  std::unique_ptr<CrossSections> cross_sections_;
  std::unique_ptr<NodeSensors> node_sensors_;
  std::unique_ptr<ElementSensors> element_sensors_;
  std::unique_ptr<NodalFields> nodal_fields_;    // null when no kind has nodal fields
  std::unique_ptr<RigidWalls> rigid_walls_;      // planar rigid walls, applied after the other forces
  std::unique_ptr<ContactInterfaces> contacts_;  // penalty contact, applied before the walls
};

/// Reads a deck, applies overrides, runs, writes results; the command line's `talus run`.
RunSummary run_deck(const std::filesystem::path& deck, const RunOptions& options,
                    const std::vector<ParameterOverride>& overrides = {},
                    const std::vector<std::filesystem::path>& plugin_paths = {},
                    const ReadOptions& read_options = {}, const BuildOptions& build_options = {});

}  // namespace talus
