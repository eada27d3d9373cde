// Selective mass scaling for DT2MS < 0; the rule is in mass_scaling.hpp.
#include "mass_scaling.hpp"

#include "element_block.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace talus {

MassScaling::MassScaling(double target_step) : target_step_(target_step) {}

std::vector<double> MassScaling::apply(std::vector<std::unique_ptr<ElementBlock>>& blocks,
                                       std::vector<double>& nodal_mass, std::vector<double>& rotary_inertia) {
  std::vector<double> added_to_node(nodal_mass.size(), 0.0);
  step_factor_.assign(blocks.size(), {});
  for (size_t b = 0; b < blocks.size(); ++b) {
    ElementBlock& block = *blocks[b];
    const double density = block.density;
    bool any = false;
    std::vector<double> factor(static_cast<size_t>(block.ld), 1.0);
    for (int e = 0; e < block.n; ++e) {
      const auto k = static_cast<size_t>(e);
      const double step = block.stable_time_step[k];
      if (!block.alive[k] || !(step > 0.0) || !(step < target_step_)) continue;
      const double element_mass = density * block.volume[k];
      if (!(element_mass > 0.0)) continue;
      const double ratio = target_step_ / step;
      const double added = element_mass * (ratio * ratio - 1.0);
      for (int a = 0; a < block.n_nodes; ++a)
        added_to_node[static_cast<size_t>(block.connectivity[static_cast<size_t>(a * block.ld + e)])] +=
            added / block.n_nodes;
      added_mass_[block.part->id] += added;
      ++scaled_elements_[block.part->id];
      factor[k] = ratio;  // = sqrt(1 + added / element_mass)
      block.stable_time_step[k] = target_step_;
      any = true;
    }
    if (!any) continue;
    step_factor_[b] = std::move(factor);
    block.minimum_time_step = std::numeric_limits<double>::infinity();
    for (int e = 0; e < block.n; ++e)
      if (block.alive[static_cast<size_t>(e)])
        block.minimum_time_step =
            std::min(block.minimum_time_step, block.stable_time_step[static_cast<size_t>(e)]);
  }
  for (size_t node = 0; node < nodal_mass.size(); ++node) {
    if (added_to_node[node] == 0.0) continue;
    if (!rotary_inertia.empty() && nodal_mass[node] > 0.0)
      rotary_inertia[node] *= (nodal_mass[node] + added_to_node[node]) / nodal_mass[node];
    nodal_mass[node] += added_to_node[node];
  }
  return added_to_node;
}

void MassScaling::scale_time_steps(size_t index, ElementBlock& block) const {
  if (index >= step_factor_.size() || step_factor_[index].empty()) return;
  const std::vector<double>& factor = step_factor_[index];
  for (int e = 0; e < block.n; ++e)
    block.stable_time_step[static_cast<size_t>(e)] *= factor[static_cast<size_t>(e)];
}

}  // namespace talus
