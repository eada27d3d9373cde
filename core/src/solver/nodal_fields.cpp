// The nodal pass of ABI 1.2 (see nodal_fields.hpp).
//
// Contributions are written per block (blocks in parallel, each into its own array), then each
// node sums its contributions in the order fixed when the blocks were built (block, element,
// node), exactly as the force assembly does, so the sums do not depend on the thread count.
#include "nodal_fields.hpp"

#include <talus/model.hpp>

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace talus {

/// The blocks of one kind with nodal fields and, per node, where its contributions lie.
struct NodalFields::KindGroup {
  const talus_element_kind* kind = nullptr;
  int n_fields = 0;
  int n_nodes = 0;  // nodes per element
  int ld = 0;
  std::vector<size_t> blocks;        // indices into the solver's block list
  std::vector<int64_t> node_start;   // n_model_nodes + 1: contributions of node i are
  std::vector<int32_t> entry_block;  // entries [node_start[i], node_start[i+1]): block (index
  std::vector<int32_t> entry_slot;   // into `blocks`) and slot a * ld + e within field 0
  std::vector<double> totals;        // n_fields * n_model_nodes, field f of node i at f * n + i
};

/// Per-thread scratch handed to accumulate_nodal, 64-byte aligned like the force pass's.
struct NodalFields::Workspace {
  void* data = nullptr;
  uint64_t bytes = 0;
  ~Workspace() { std::free(data); }
};

NodalFields::~NodalFields() = default;

std::unique_ptr<NodalFields> NodalFields::create(const std::vector<std::unique_ptr<ElementBlock>>& blocks,
                                                 size_t n_model_nodes, int threads) {
  std::unique_ptr<NodalFields> fields(new NodalFields());
  fields->blocks_ = &blocks;
  fields->threads_ = threads;
  fields->group_of_block_.assign(blocks.size(), -1);
  fields->contributions_.resize(blocks.size());
  fields->gathered_.resize(blocks.size());
  uint64_t workspace_bytes = 64;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const ElementBlock& block = *blocks[b];
    const talus_element_kind* kind = block.element->kind;
    if (kind->n_nodal_fields == 0) continue;
    auto group = std::find_if(fields->groups_.begin(), fields->groups_.end(),
                              [kind](const KindGroup& candidate) { return candidate.kind == kind; });
    if (group == fields->groups_.end()) {
      KindGroup added;
      added.kind = kind;
      added.n_fields = static_cast<int>(kind->n_nodal_fields);
      added.n_nodes = block.n_nodes;
      added.ld = block.ld;
      fields->groups_.push_back(std::move(added));
      group = fields->groups_.end() - 1;
    }
    fields->group_of_block_[b] = static_cast<int>(group - fields->groups_.begin());
    group->blocks.push_back(b);
    const size_t size = static_cast<size_t>(group->n_fields * block.n_nodes * block.ld);
    fields->contributions_[b].assign(size, 0.0);
    fields->gathered_[b].assign(size, 0.0);
    if (kind->workspace_size != nullptr)
      workspace_bytes = std::max(workspace_bytes, kind->workspace_size(block.ld, block.material->kind));
  }
  if (fields->groups_.empty()) return nullptr;
  // Per node, its contributions in block, element, node order (the force assembly's order).
  for (KindGroup& group : fields->groups_) {
    std::vector<int64_t> count(n_model_nodes + 1, 0);
    for (size_t b : group.blocks) {
      const ElementBlock& block = *blocks[b];
      for (int e = 0; e < block.n; ++e)
        for (int a = 0; a < block.n_nodes; ++a)
          ++count[static_cast<size_t>(block.connectivity[static_cast<size_t>(a * block.ld + e)]) + 1];
    }
    for (size_t node = 0; node < n_model_nodes; ++node) count[node + 1] += count[node];
    group.node_start = count;
    group.entry_block.assign(static_cast<size_t>(count[n_model_nodes]), 0);
    group.entry_slot.assign(static_cast<size_t>(count[n_model_nodes]), 0);
    std::vector<int64_t> fill(count.begin(), count.end() - 1);
    for (size_t k = 0; k < group.blocks.size(); ++k) {
      const ElementBlock& block = *blocks[group.blocks[k]];
      for (int e = 0; e < block.n; ++e)
        for (int a = 0; a < block.n_nodes; ++a) {
          const int slot = a * block.ld + e;
          const auto node = static_cast<size_t>(block.connectivity[static_cast<size_t>(slot)]);
          const auto entry = static_cast<size_t>(fill[node]++);
          group.entry_block[entry] = static_cast<int32_t>(k);
          group.entry_slot[entry] = slot;
        }
    }
    group.totals.assign(static_cast<size_t>(group.n_fields) * n_model_nodes, 0.0);
  }
  workspace_bytes = (workspace_bytes + 63) / 64 * 64;
  for (int thread = 0; thread < threads; ++thread) {
    auto workspace = std::make_unique<Workspace>();
    workspace->data = std::aligned_alloc(64, workspace_bytes);
    if (workspace->data == nullptr)
      throw RunError("cannot allocate " + std::to_string(workspace_bytes) + " bytes of nodal-pass workspace");
    workspace->bytes = workspace_bytes;
    fields->workspaces_.push_back(std::move(workspace));
  }
  return fields;
}

const double* NodalFields::gathered(size_t block_index) const {
  return group_of_block_[block_index] < 0 ? nullptr : gathered_[block_index].data();
}

void NodalFields::accumulate(const std::array<std::vector<double>, 3>& positions,
                             const std::array<std::vector<double>, 3>& reference,
                             const std::array<std::vector<double>, 3>& velocities, double time, double dt,
                             int64_t cycle) {
  const std::vector<std::unique_ptr<ElementBlock>>& blocks = *blocks_;
  const int n_blocks = static_cast<int>(blocks.size());
  // 1. Contributions, block by block.
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
  for (int b = 0; b < n_blocks; ++b) {
    if (group_of_block_[static_cast<size_t>(b)] < 0) continue;
    ElementBlock& block = *blocks[static_cast<size_t>(b)];
    talus_element_block data{};
    data.struct_size = sizeof(data);
    data.n = block.n;
    data.ld = block.ld;
    data.n_nodes = block.n_nodes;
    data.connectivity = block.connectivity.data();
    for (size_t i = 0; i < 3; ++i) {
      data.coordinates[i] = positions[i].data();
      data.reference_coordinates[i] = reference[i].data();
      data.velocities[i] = velocities[i].data();
    }
    data.time = time;
    data.dt = dt;
    data.controls = &block.controls;
    data.material = block.material->kind;
    data.material_props = block.material->props.data();
    data.density = block.density;
    block.failed_item = -1;
    block.message[0] = '\0';
    data.failed_item = &block.failed_item;
    data.message = block.message;
    data.message_capacity = sizeof(block.message);
    const Workspace& workspace = *workspaces_[static_cast<size_t>(omp_get_thread_num())];
    data.workspace = workspace.data;
    data.workspace_size = workspace.bytes;
    data.element_alive = block.alive_for_kind.data();
    std::vector<double>& contributions = contributions_[static_cast<size_t>(b)];
    std::fill(contributions.begin(), contributions.end(), 0.0);
    block.status = block.element->kind->accumulate_nodal(&data, contributions.data());
    block.message[sizeof(block.message) - 1] = '\0';
    // Deleted elements contribute nothing, whatever the kind wrote for them.
    const int rows = static_cast<int>(contributions.size()) / block.ld;
    for (int e = 0; e < block.n; ++e)
      if (!block.alive[static_cast<size_t>(e)])
        for (int row = 0; row < rows; ++row) contributions[static_cast<size_t>(row * block.ld + e)] = 0.0;
  }
  for (const auto& block : blocks) {
    if (block->status == TALUS_STATUS_OK) continue;
    std::ostringstream text;
    text << "t = " << time << " ms, cycle " << cycle << ": nodal pass: ";
    if (block->failed_item >= 0 && block->failed_item < block->n)
      text << "element " << block->element_ids[static_cast<size_t>(block->failed_item)] << " ";
    text << "(part " << block->part->id << ", element kind " << block->element->kind->name
         << "): " << (block->message[0] ? block->message : "failed without a reason");
    throw RunError(text.str());
  }
  // 2. Sums per node, each node in its fixed order.
  for (KindGroup& group : groups_) {
    const auto n_model_nodes = static_cast<int64_t>(group.node_start.size()) - 1;
    const size_t field_stride = static_cast<size_t>(group.n_nodes * group.ld);
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int64_t node = 0; node < n_model_nodes; ++node)
      for (int f = 0; f < group.n_fields; ++f) {
        double sum = 0.0;
        for (int64_t k = group.node_start[static_cast<size_t>(node)];
             k < group.node_start[static_cast<size_t>(node) + 1]; ++k) {
          const auto entry = static_cast<size_t>(k);
          const std::vector<double>& source =
              contributions_[group.blocks[static_cast<size_t>(group.entry_block[entry])]];
          sum += source[static_cast<size_t>(f) * field_stride + static_cast<size_t>(group.entry_slot[entry])];
        }
        group.totals[static_cast<size_t>(f * n_model_nodes + node)] = sum;
      }
    // 3. Gathered back per element node (padding elements repeat a real element's nodes).
    const int n_group_blocks = static_cast<int>(group.blocks.size());
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int k = 0; k < n_group_blocks; ++k) {
      const size_t b = group.blocks[static_cast<size_t>(k)];
      const ElementBlock& block = *blocks[b];
      std::vector<double>& out = gathered_[b];
      for (int f = 0; f < group.n_fields; ++f)
        for (size_t slot = 0; slot < field_stride; ++slot)
          out[static_cast<size_t>(f) * field_stride + slot] =
              group.totals[static_cast<size_t>(f * n_model_nodes + block.connectivity[slot])];
    }
  }
}

}  // namespace talus
