#include <talus/deck_builder.hpp>
#include <talus/results.hpp>
#include <talus/solver.hpp>

#include "../contact/contact_interfaces.hpp"
#include "../contact/rigid_walls.hpp"
#include "../output/solver_outputs.hpp"
#include "../sensors/cross_sections.hpp"
#include "../sensors/element_sensors.hpp"
#include "../sensors/node_sensors.hpp"
#include "element_block.hpp"
#include "mass_scaling.hpp"
#include "nodal_fields.hpp"
#include "point_masses.hpp"
#include "rigid_bodies.hpp"
#include "solid_connectivity.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace talus {

namespace {

std::string describe_block_failure(const ElementBlock& block, double time, int64_t cycle) {
  std::ostringstream text;
  text << "t = " << time << " ms, cycle " << cycle << ": ";
  if (block.failed_item >= 0 && block.failed_item < block.n)
    text << "element " << block.element_ids[static_cast<size_t>(block.failed_item)] << " ";
  text << "(part " << block.part->id << ", element kind " << block.element->kind->name << ", material "
       << block.material->id << " " << block.material->kind->name
       << "): " << (block.message[0] ? block.message : "failed without a reason");
  return text.str();
}

}  // namespace

Solver::Solver(const Model& model, const PluginRegistry& registry, RunOptions options)
    : model_(model), registry_(registry), options_(std::move(options)) {
  if (options_.block_length < 1 || options_.block_length > TALUS_MAX_BLOCK_LENGTH)
    throw InputError({}, "block length must be between 1 and " + std::to_string(TALUS_MAX_BLOCK_LENGTH));
  if (options_.threads < 1) throw InputError({}, "--threads must be at least 1");
  validate_material_parameters(model_);
  curve_registration_ = std::make_unique<CurveRegistration>(registry_, model_.curves);
  const size_t n_nodes = model_.nodes.size();
  for (int i = 0; i < 3; ++i) {
    position_[i] = model_.nodes.reference[static_cast<size_t>(i)];
    velocity_[i] = model_.nodes.initial_velocity[static_cast<size_t>(i)];
    acceleration_[i].assign(n_nodes, 0.0);
    internal_force_[i].assign(n_nodes, 0.0);
    previous_total_force_[i].assign(n_nodes, 0.0);
    external_force_[i].assign(n_nodes, 0.0);
    previous_external_force_[i].assign(n_nodes, 0.0);
  }
  build_blocks();
  allocate_workspaces();
  compute_mass();
  // Point masses first: a nodal rigid body takes the masses of its nodes as they stand.
  add_point_masses(model_, mass_, point_mass_);
  const std::vector<TiePoint> tie_points = find_all_tie_points(model_);  // tied contacts, checked
  rigid_bodies_ = std::make_unique<RigidBodies>(model_, mass_, velocity_, tie_points);
  if (has_rotations_) rigid_bodies_->attach_nodal_rotations(&internal_moment_, &angular_velocity_);
  for (const auto& [part, mass] : rigid_bodies_->part_masses()) part_mass_[part] += mass;
  cross_sections_ = std::make_unique<CrossSections>(model_, blocks_);
  node_sensors_ = std::make_unique<NodeSensors>(model_);
  element_sensors_ = std::make_unique<ElementSensors>(model_, blocks_);
  rigid_walls_ = std::make_unique<RigidWalls>(model_, mass_);
  contacts_ = std::make_unique<ContactInterfaces>(model_, options_.block_length, &tie_points,
                                                  rigid_bodies_->member_mask());
  nodal_fields_ = NodalFields::create(blocks_, n_nodes, options_.threads);
  std::set<std::pair<int32_t, int>> constrained;
  for (const NodalConstraint& constraint : model_.constraints)
    for (int i = 0; i < 3; ++i)
      if (constraint.fixed[static_cast<size_t>(i)]) constrained.insert({constraint.node, i});
  for (const PrescribedMotion& motion : model_.prescribed_motions)
    constrained.insert({motion.node, motion.direction});
  constrained_dofs_.assign(constrained.begin(), constrained.end());
  auto dof_index = [this](int32_t node, int direction) {
    return static_cast<size_t>(std::lower_bound(constrained_dofs_.begin(), constrained_dofs_.end(),
                                                std::make_pair(node, direction)) -
                               constrained_dofs_.begin());
  };
  for (const PrescribedMotion& motion : model_.prescribed_motions)
    motion_dof_index_.push_back(dof_index(motion.node, motion.direction));
  for (const NodalConstraint& constraint : model_.constraints)
    constraint_dof_index_.push_back(dof_index(constraint.node, 0));
  dof_active_.assign(constrained_dofs_.size(), 0);
  // v(0) of every constrained dof, so that an acceleration condition starts from it.
  previous_velocity_.resize(constrained_dofs_.size());
  for (size_t k = 0; k < constrained_dofs_.size(); ++k)
    previous_velocity_[k] =
        velocity_[constrained_dofs_[k].second][static_cast<size_t>(constrained_dofs_[k].first)];
  half_velocity_ = previous_velocity_;

  // Initial state: velocities consistent with the kinematic conditions, forces at t = 0.
  apply_kinematic_conditions(0.0, 0.0, 0.0, true);
  try {
    compute_forces(0.0, 0.0);
    for (const auto& block : blocks_) block->current = 1 - block->current;
  } catch (const RunError& error) {
    // Reported by run() as an error termination, with the results folder written.
    initial_error_ = error.what();
    for (const auto& block : blocks_) block->minimum_time_step = 0.0;
  }
  if (model_.controls.mass_scaling_time_step < 0.0 && initial_error_.empty()) {
    mass_scaling_ = std::make_unique<MassScaling>(-model_.controls.mass_scaling_time_step);
    const std::vector<double> added = mass_scaling_->apply(blocks_, mass_, rotary_inertia_);
    for (const BodyLoad& load : model_.body_loads) {  // the t = 0 body loads, on the added mass too
      const double acceleration = load.scale * model_.curves.at(load.curve_id).value(0.0);
      for (size_t node = 0; node < n_nodes; ++node)
        external_force_[load.direction][node] -= added[node] * acceleration;
    }
  }
  if (!rigid_walls_->empty() && initial_error_.empty()) {  // the walls hold the nodes from t = 0
    double first_step = std::numeric_limits<double>::infinity();
    for (const auto& block : blocks_) first_step = std::min(first_step, block->minimum_time_step);
    first_step = std::min(first_step, rigid_bodies_->stable_time_step());  // as the first step takes it
    first_step *= model_.controls.time_step_scale;
    if (std::isfinite(first_step))
      rigid_walls_->start(first_step, mass_, position_, velocity_, internal_force_, external_force_);
  }
  for (int i = 0; i < 3; ++i)
    for (size_t node = 0; node < n_nodes; ++node) {
      const double total = internal_force_[i][node] + external_force_[i][node];
      previous_total_force_[i][node] = total;
      acceleration_[i][node] = mass_[node] > 0.0 ? total / mass_[node] : 0.0;
    }
  for (size_t k = 0; k < constrained_dofs_.size(); ++k)  // dofs not yet born keep f / m
    if (dof_active_[k])
      acceleration_[constrained_dofs_[k].second][static_cast<size_t>(constrained_dofs_[k].first)] = 0.0;
  rigid_bodies_->start(internal_force_, external_force_, position_, velocity_, acceleration_);
  double minimum = rigid_bodies_->stable_time_step();
  for (const auto& block : blocks_) minimum = std::min(minimum, block->minimum_time_step);
  next_dt_ = model_.controls.time_step_scale * minimum;
  rigid_bodies_->set_joint_stiffness(next_dt_);  // penalty joints: stiffness from the first step
  energy_.kinetic = kinetic_energy();
  initial_total_energy_ = energy_.total();
}

void Solver::build_blocks() {
  const int ld = options_.block_length;
  size_t offset = 0;
  for (const ElementFamily& family : element_families()) {
    std::map<int64_t, std::vector<const ElementDefinition*>> by_part;
    for (const ElementDefinition& element : model_.elements_of(family.element_keyword))
      if (!RigidBodies::is_rigid_part(model_, element.part_id)) by_part[element.part_id].push_back(&element);
    for (const auto& [part_id, elements] : by_part) {
      const PartDefinition& part = model_.parts.at(part_id);
      const SectionDefinition& section = model_.sections.at(part.section_id);
      const MaterialDefinition& material = model_.materials.at(part.material_id);
      const ElementKindEntry* kind =
          registry_.find_element(family.element_keyword, section.keyword, section.formulation);
      if (kind == nullptr)
        throw InputError(section.location, "no element kind answers to " + section.keyword + " ELFORM " +
                                               std::to_string(section.formulation));
      if ((kind->kind->material_kinematics & material.kind->kinematics) == 0)
        throw InputError(part.location, std::string("element kind '") + kind->kind->name +
                                            "' cannot provide the kinematics material kind '" +
                                            material.kind->name + "' needs");
      HourglassDefinition hourglass = model_.controls.default_hourglass;
      if (part.hourglass_id != 0) hourglass = model_.hourglass.at(part.hourglass_id);
      talus_element_controls controls{};
      controls.struct_size = sizeof(controls);
      controls.hourglass_form = hourglass.type >= 4 ? TALUS_HOURGLASS_STIFFNESS : TALUS_HOURGLASS_VISCOUS;
      controls.hourglass_coefficient = hourglass.coefficient;
      controls.bulk_viscosity_quadratic = hourglass.bulk_viscosity_quadratic;
      controls.bulk_viscosity_linear = hourglass.bulk_viscosity_linear;
      const int n_nodes = static_cast<int>(kind->kind->n_nodes);
      size_t n_ip = kind->kind->n_integration_points;
      if (kind->kind->integration_points != nullptr) {
        n_ip = kind->kind->integration_points(section.props.empty() ? nullptr : section.props.data());
        if (n_ip == 0 || n_ip > kind->kind->n_integration_points)
          throw InputError(section.location, std::string("element kind '") + kind->kind->name +
                                                 "' asks for " + std::to_string(n_ip) +
                                                 " integration points for section " +
                                                 std::to_string(section.id) + " (at most " +
                                                 std::to_string(kind->kind->n_integration_points) + ")");
      }
      const int n_dofs = kind->kind->n_node_dofs == 6 ? 6 : 3;
      const size_t n_data = kind->kind->n_element_data;
      if (n_data > family.n_data)
        throw InputError(part.location, std::string("element kind '") + kind->kind->name + "' reads " +
                                            std::to_string(n_data) + " values per element; " +
                                            family.element_keyword + " cards give " +
                                            std::to_string(family.n_data));
      if (kind->kind->n_section_parameters > 0 && section.kind != kind->kind)
        throw InputError(section.location, "section " + std::to_string(section.id) +
                                               " was not read for element kind '" + kind->kind->name + "'");
      for (size_t first = 0; first < elements.size(); first += static_cast<size_t>(ld)) {
        auto block = std::make_unique<ElementBlock>();
        block->part = &part;
        block->material = &material;
        block->density = material.density();
        block->element = kind;
        block->controls = controls;
        block->n = static_cast<int>(std::min<size_t>(static_cast<size_t>(ld), elements.size() - first));
        block->ld = ld;
        block->n_nodes = n_nodes;
        block->n_dofs = n_dofs;
        block->n_integration_points = static_cast<int>(n_ip);
        block->family = family.element_keyword;
        block->section_props = section.props.empty() ? nullptr : section.props.data();
        block->element_data.assign(n_data * static_cast<size_t>(ld), 0.0);
        block->connectivity.assign(static_cast<size_t>(n_nodes * ld), 0);
        for (int e = 0; e < ld; ++e) {
          const ElementDefinition& element =
              *elements[first + static_cast<size_t>(std::min(e, block->n - 1))];
          if (e < block->n) block->element_ids.push_back(element.id);
          const std::vector<int64_t> node_ids = element_nodes_for_kind(element, *kind->kind, section);
          for (int a = 0; a < n_nodes; ++a)
            block->connectivity[static_cast<size_t>(a * ld + e)] =
                model_.nodes.index(node_ids[static_cast<size_t>(a)], element.location);
          for (size_t c = 0; c < n_data && c < element.data.size(); ++c)
            block->element_data[c * static_cast<size_t>(ld) + static_cast<size_t>(e)] = element.data[c];
        }
        const size_t n_state = material.kind->n_state_variables;
        const size_t n_element_state = kind->kind->n_element_state;
        for (int s = 0; s < 2; ++s) {
          block->stress[s].assign(6 * n_ip * static_cast<size_t>(ld), 0.0);
          block->material_state[s].assign(n_state * n_ip * static_cast<size_t>(ld), 0.0);
          // Variable k of point p at (n_state * p + k) * ld + e, the layout field output reads.
          for (size_t p = 0; p < n_ip; ++p)
            for (size_t k = 0; k < n_state; ++k)
              std::fill_n(block->material_state[s].begin() + static_cast<long>((p * n_state + k) * ld), ld,
                          material.kind->state_variables[k].initial_value);
          block->element_state[s].assign(n_element_state * static_cast<size_t>(ld), 0.0);
          for (size_t k = 0; k < n_element_state; ++k)
            std::fill_n(block->element_state[s].begin() + static_cast<long>(k * ld), ld,
                        kind->kind->element_state[k].initial_value);
        }
        block->alive.assign(static_cast<size_t>(ld), 1);
        block->alive_for_kind.assign(static_cast<size_t>(ld), 1);
        block->element_failed.assign(static_cast<size_t>(ld), 0);
        block->element_internal.assign(static_cast<size_t>(ld), 0.0);
        block->element_hourglass.assign(static_cast<size_t>(ld), 0.0);
        block->stable_time_step.assign(static_cast<size_t>(ld), 0.0);
        block->internal_energy.assign(static_cast<size_t>(ld), 0.0);
        block->hourglass_energy.assign(static_cast<size_t>(ld), 0.0);
        block->volume.assign(static_cast<size_t>(ld), 0.0);
        block->force_offset = offset;
        offset += static_cast<size_t>(n_dofs * n_nodes * ld);
        n_elements_ += static_cast<size_t>(block->n);
        has_rotations_ = has_rotations_ || n_dofs == 6;
        blocks_.push_back(std::move(block));
      }
    }
  }
  element_force_buffer_.assign(offset, 0.0);
  // Node-gather assembly: each node sums its element contributions in a fixed order, so the
  // result is bit-identical for any number of threads.
  const size_t n_nodes = model_.nodes.size();
  std::vector<int64_t> count(n_nodes + 1, 0);
  for (const auto& block : blocks_)
    for (int a = 0; a < block->n_nodes; ++a)
      for (int e = 0; e < block->n; ++e)
        ++count[static_cast<size_t>(block->connectivity[static_cast<size_t>(a * ld + e)]) + 1];
  for (size_t node = 0; node < n_nodes; ++node) count[node + 1] += count[node];
  node_contribution_start_ = count;
  node_contribution_offset_.assign(static_cast<size_t>(count[n_nodes]), 0);
  std::vector<int64_t> fill(count.begin(), count.end() - 1);
  for (const auto& block : blocks_)
    for (int e = 0; e < block->n; ++e)
      for (int a = 0; a < block->n_nodes; ++a) {
        const auto node = static_cast<size_t>(block->connectivity[static_cast<size_t>(a * ld + e)]);
        node_contribution_offset_[static_cast<size_t>(fill[node]++)] =
            static_cast<int64_t>(block->force_offset) + block->n_dofs * a * ld + e;
      }
  if (has_rotations_) build_moment_assembly();
}

Solver::AlignedBuffer::~AlignedBuffer() {
  std::free(data);
}

void Solver::allocate_workspaces() {
  size_t bytes = 64;
  for (const auto& block : blocks_)
    if (block->element->kind->workspace_size != nullptr)
      bytes = std::max<size_t>(bytes, block->element->kind->workspace_size(block->ld, block->material->kind));
  bytes = (bytes + 63) / 64 * 64;
  for (int thread = 0; thread < options_.threads; ++thread) {
    auto buffer = std::make_unique<AlignedBuffer>();
    buffer->data = static_cast<double*>(std::aligned_alloc(64, bytes));
    if (buffer->data == nullptr)
      throw RunError("cannot allocate " + std::to_string(bytes) + " bytes of element workspace");
    buffer->bytes = bytes;
    workspaces_.push_back(std::move(buffer));
  }
}

void Solver::compute_mass() {
  mass_.assign(model_.nodes.size(), 0.0);
  if (has_rotations_) rotary_inertia_.assign(model_.nodes.size(), 0.0);
  for (const auto& block : blocks_) {
    talus_element_block data{};
    data.struct_size = sizeof(data);
    data.n = block->n;
    data.ld = block->ld;
    data.n_nodes = block->n_nodes;
    data.connectivity = block->connectivity.data();
    for (int i = 0; i < 3; ++i) {
      data.coordinates[i] = model_.nodes.reference[static_cast<size_t>(i)].data();
      data.reference_coordinates[i] = model_.nodes.reference[static_cast<size_t>(i)].data();
      data.velocities[i] = velocity_[i].data();
    }
    data.material = block->material->kind;
    data.material_props = block->material->props.data();
    data.density = block->density;
    data.failed_item = &block->failed_item;
    data.message = block->message;
    data.message_capacity = sizeof(block->message);
    data.workspace = workspaces_.front()->data;
    data.workspace_size = workspaces_.front()->bytes;
    data.section_props = block->section_props;
    data.element_data = block->element_data.empty() ? nullptr : block->element_data.data();
    // Masses, then (6 dofs per node) rotary inertias.
    const size_t n_values = static_cast<size_t>(block->n_nodes * block->ld);
    std::vector<double> nodal_mass((block->n_dofs == 6 ? 2 : 1) * n_values, 0.0);
    block->failed_item = -1;
    const int status = block->element->kind->compute_mass(&data, nodal_mass.data());
    block->message[sizeof(block->message) - 1] = '\0';
    if (status != TALUS_STATUS_OK) {
      const ElementDefinition* element = nullptr;
      if (block->failed_item >= 0)
        for (const auto& candidate : model_.elements_of(block->family))
          if (candidate.id == block->element_ids[static_cast<size_t>(block->failed_item)])
            element = &candidate;
      throw InputError(element ? element->location : block->part->location,
                       "element " + (element ? std::to_string(element->id) : std::string("?")) + " (part " +
                           std::to_string(block->part->id) + "): " + block->message);
    }
    for (int a = 0; a < block->n_nodes; ++a)
      for (int e = 0; e < block->n; ++e) {
        const double m = nodal_mass[static_cast<size_t>(a * block->ld + e)];
        const auto node = static_cast<size_t>(block->connectivity[static_cast<size_t>(a * block->ld + e)]);
        mass_[node] += m;
        part_mass_[block->part->id] += m;
        if (block->n_dofs == 6)
          rotary_inertia_[node] += nodal_mass[n_values + static_cast<size_t>(a * block->ld + e)];
      }
  }
}

void Solver::compute_forces(double time, double dt) {
  if (nodal_fields_)
    nodal_fields_->accumulate(position_, model_.nodes.reference, velocity_, time, dt, cycle_);
  const int n_blocks = static_cast<int>(blocks_.size());
#pragma omp parallel for num_threads(options_.threads) schedule(dynamic, 1)
  for (int b = 0; b < n_blocks; ++b) {
    ElementBlock& block = *blocks_[static_cast<size_t>(b)];
    const int old_state = block.current, new_state = 1 - block.current;
    talus_element_block data{};
    data.struct_size = sizeof(data);
    data.n = block.n;
    data.ld = block.ld;
    data.n_nodes = block.n_nodes;
    data.connectivity = block.connectivity.data();
    for (int i = 0; i < 3; ++i) {
      data.coordinates[i] = position_[i].data();
      data.reference_coordinates[i] = model_.nodes.reference[static_cast<size_t>(i)].data();
      data.velocities[i] = velocity_[i].data();
    }
    if (block.n_dofs == 6)
      for (int i = 0; i < 3; ++i) data.angular_velocities[i] = angular_velocity_[i].data();
    data.section_props = block.section_props;
    data.element_data = block.element_data.empty() ? nullptr : block.element_data.data();
    data.nodal_masses = mass_.data();
    data.time = time;
    data.dt = dt;
    data.controls = &block.controls;
    data.material = block.material->kind;
    data.material_props = block.material->props.data();
    data.density = block.density;
    data.stress_old = block.stress[old_state].data();
    data.stress_new = block.stress[new_state].data();
    data.material_state_old = block.material_state[old_state].data();
    data.material_state_new = block.material_state[new_state].data();
    data.element_state_old = block.element_state[old_state].data();
    data.element_state_new = block.element_state[new_state].data();
    data.forces = element_force_buffer_.data() + block.force_offset;
    data.stable_time_step = block.stable_time_step.data();
    data.internal_energy_increment = block.internal_energy.data();
    data.hourglass_energy_increment = block.hourglass_energy.data();
    data.volume = block.volume.data();
    block.failed_item = -1;
    block.message[0] = '\0';
    data.failed_item = &block.failed_item;
    data.message = block.message;
    data.message_capacity = sizeof(block.message);
    const AlignedBuffer& workspace = *workspaces_[static_cast<size_t>(omp_get_thread_num())];
    data.workspace = workspace.data;
    data.workspace_size = workspace.bytes;
    std::fill(block.element_failed.begin(), block.element_failed.end(), 0);
    data.element_alive = block.alive_for_kind.data();
    data.element_failed = block.element_failed.data();
    data.nodal_fields = nodal_fields_ ? nodal_fields_->gathered(static_cast<size_t>(b)) : nullptr;
    block.status = block.element->kind->compute_forces(&data);
    block.message[sizeof(block.message) - 1] = '\0';  // whatever the plugin wrote, the text ends here
    if (block.n_deleted > 0) {
      // Deleted elements carry nothing, whatever the kind computed for them.
      for (int e = 0; e < block.n; ++e) {
        const auto k = static_cast<size_t>(e);
        if (block.alive[k]) continue;
        for (int row = 0; row < block.n_dofs * block.n_nodes; ++row) data.forces[row * block.ld + e] = 0.0;
        block.internal_energy[k] = block.hourglass_energy[k] = 0.0;
        block.stable_time_step[k] = std::numeric_limits<double>::infinity();
        block.element_failed[k] = 0;
      }
    }
    if (mass_scaling_) mass_scaling_->scale_time_steps(static_cast<size_t>(b), block);
    double internal = 0.0, hourglass = 0.0, minimum = std::numeric_limits<double>::infinity();
    for (int e = 0; e < block.n; ++e) {
      const auto k = static_cast<size_t>(e);
      internal += block.internal_energy[k];
      hourglass += block.hourglass_energy[k];
      block.element_internal[k] += block.internal_energy[k];
      block.element_hourglass[k] += block.hourglass_energy[k];
      if (!block.element_failed[k]) minimum = std::min(minimum, block.stable_time_step[k]);
    }
    block.sum_internal = internal;
    block.sum_hourglass = hourglass;
    block.minimum_time_step = minimum;
  }
  for (const auto& block : blocks_)
    if (block->status != TALUS_STATUS_OK) throw RunError(describe_block_failure(*block, time, cycle_));
  erode_failed_elements(time, dt);

  const auto n_nodes = static_cast<int64_t>(model_.nodes.size());
  const int ld = options_.block_length;
#pragma omp parallel for num_threads(options_.threads) schedule(static)
  for (int64_t node = 0; node < n_nodes; ++node) {
    double f[3] = {0.0, 0.0, 0.0};
    for (int64_t k = node_contribution_start_[static_cast<size_t>(node)];
         k < node_contribution_start_[static_cast<size_t>(node) + 1]; ++k) {
      const double* contribution =
          element_force_buffer_.data() + node_contribution_offset_[static_cast<size_t>(k)];
      f[0] += contribution[0];
      f[1] += contribution[ld];
      f[2] += contribution[2 * ld];
    }
    for (int i = 0; i < 3; ++i) internal_force_[i][static_cast<size_t>(node)] = f[i];
  }
  if (has_rotations_) assemble_moments();
  if (model_.body_loads.empty()) return;  // external forces stay zero
  for (int i = 0; i < 3; ++i) std::fill(external_force_[i].begin(), external_force_[i].end(), 0.0);
  const std::array<double, 3> acceleration = body_load_acceleration(time);
  if (rigid_bodies_)
    rigid_bodies_->set_body_load_acceleration({acceleration[0], acceleration[1], acceleration[2]});
  for (int i = 0; i < 3; ++i) {
    auto& force = external_force_[i];
    if (acceleration[i] != 0.0)
      for (size_t node = 0; node < force.size(); ++node) force[node] += mass_[node] * acceleration[i];
  }
}

std::array<double, 3> Solver::body_load_acceleration(double time) const {
  std::array<double, 3> acceleration{};
  for (const BodyLoad& load : model_.body_loads)  // a positive curve value pulls towards -x, -y or -z
    acceleration[static_cast<size_t>(load.direction)] -=
        load.scale * model_.curves.at(load.curve_id).value(time);
  return acceleration;
}

double Solver::dropped_force_power(const ElementBlock& block, int element) const {
  const double* forces = element_force_buffer_.data() + block.force_offset;
  const auto ld = static_cast<size_t>(block.ld);
  double power = 0.0;  // v(n+1/2) . f(n+1) over its nodes (and w . m where it has rotations)
  for (int a = 0; a < block.n_nodes; ++a) {
    const auto node =
        static_cast<size_t>(block.connectivity[static_cast<size_t>(a) * ld + static_cast<size_t>(element)]);
    for (int c = 0; c < block.n_dofs; ++c) {
      const double f = forces[static_cast<size_t>(block.n_dofs * a + c) * ld + static_cast<size_t>(element)];
      power += f * (c < 3 ? velocity_[static_cast<size_t>(c)][node]
                          : angular_velocity_[static_cast<size_t>(c - 3)][node]);
    }
  }
  return power;
}

void Solver::erode_failed_elements(double time, double dt) {
  for (const auto& block_pointer : blocks_) {
    ElementBlock& block = *block_pointer;
    for (int e = 0; e < block.n; ++e) {
      const auto k = static_cast<size_t>(e);
      if (!block.element_failed[k] || !block.alive[k]) continue;
      block.alive[k] = 0;
      block.alive_for_kind[k] = 0;
      ++block.n_deleted;
      // Its forces of this cycle are dropped: from t(n+1) on it carries no load. Its nodes keep
      // their mass (and momentum); a node left without elements moves freely.
      double* forces = element_force_buffer_.data() + block.force_offset;
      // Its internal energy counts the whole last step (trapezoidal in its forces), but the
      // nodes took only the first half of it, from its forces of the cycle before; the second
      // half, dt v(n+1/2) . f(n+1) / 2, stays with them as motion and is not counted as eroded.
      const double undelivered = 0.5 * dt * dropped_force_power(block, e);
      for (int row = 0; row < block.n_dofs * block.n_nodes; ++row) forces[row * block.ld + e] = 0.0;
      const auto n_ip = static_cast<size_t>(block.n_integration_points);
      std::vector<double>& stress = block.stress[1 - block.current];  // the state at t(n+1)
      for (size_t c = 0; c < 6 * n_ip; ++c) stress[c * static_cast<size_t>(block.ld) + k] = 0.0;
      // Energy stored or dissipated in it leaves the model with it: counted as eroded energy.
      const double eroded = block.element_internal[k] + block.element_hourglass[k] + undelivered;
      energy_.internal -= block.element_internal[k];
      energy_.hourglass -= block.element_hourglass[k];
      energy_.eroded += eroded;
      std::string reason = block.message[0] ? block.message : "";
      if (reason.empty())
        reason = std::string("material '") + block.material->kind->name + "' reported a failed point";
      erosions_.push_back({time, block.element_ids[k], block.part->id, reason, eroded});
    }
    if (block.n_deleted > 0) {
      // The stable step without the deleted elements; all deleted: no limit from this block.
      block.minimum_time_step = std::numeric_limits<double>::infinity();
      for (int e = 0; e < block.n; ++e)
        if (block.alive[static_cast<size_t>(e)])
          block.minimum_time_step =
              std::min(block.minimum_time_step, block.stable_time_step[static_cast<size_t>(e)]);
    }
  }
}

void Solver::accumulate_block_results(double& internal, double& hourglass, double& minimum_time_step) {
  internal = 0.0;
  hourglass = 0.0;
  minimum_time_step = std::numeric_limits<double>::infinity();
  for (const auto& block : blocks_) {
    internal += block->sum_internal;
    hourglass += block->sum_hourglass;
    minimum_time_step = std::min(minimum_time_step, block->minimum_time_step);
    block->current = 1 - block->current;
  }
}

std::array<double, 6> Solver::element_stress(int64_t element_id) const {
  for (const auto& block : blocks_)
    for (int e = 0; e < block->n; ++e)
      if (block->element_ids[static_cast<size_t>(e)] == element_id) {
        std::array<double, 6> stress{};
        for (int c = 0; c < 6; ++c)
          stress[static_cast<size_t>(c)] =
              block->stress[block->current][static_cast<size_t>(c * block->ld + e)];
        return stress;
      }
  throw InputError({}, "no solid element " + std::to_string(element_id));
}

std::vector<KindUsage> Solver::kinds_used() const {
  std::vector<KindUsage> kinds;
  auto add = [&kinds](const std::string& family, const std::string& name, const KindOrigin& origin) {
    for (const auto& kind : kinds)
      if (kind.family == family && kind.name == name) return;
    kinds.push_back({family, name, origin});
  };
  for (const auto& block : blocks_) {
    add("element", block->element->kind->name, block->element->origin);
    const MaterialKindEntry* material = registry_.origin_of(block->material->kind);
    add("material", block->material->kind->name, material ? material->origin : KindOrigin{});
  }
  for (const ContactDefinition& contact : model_.contacts)  // contact kinds are plugins too
    for (const ContactKindEntry& entry : registry_.contacts())
      if (entry.kind == contact.kind) add("contact", contact.kind->name, entry.origin);
  return kinds;
}

double Solver::history_interval() const {
  if (model_.controls.history_interval > 0.0) return model_.controls.history_interval;
  // Default: 10 kHz, or 500 samples over a shorter run.
  const double end_time = model_.controls.end_time;
  return end_time > 0.0 ? std::min(0.1, end_time / 500.0) : 0.1;
}

}  // namespace talus
