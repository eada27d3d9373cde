// Requirement (contact issue, "must show"): a soft foam block (E = 1 MPa) dropped on steel runs
// stable with SOFT = 1 at the element time step, where the standard penalty needs a smaller one.
//
// The setup: a 20 mm foam cube (E = 1e-3 GPa, rho = 1e-7 kg/mm^3, 5 mm elements) falls at 2 m/s
// onto a 4 mm steel plate (E = 210 GPa, 5 mm x 5 mm x 4 mm elements, fixed underneath). The
// steel's elements set the step: dt ~ 0.9 x 4 mm / 6000 mm/ms ~ 6e-4 ms.
//
// The three penalties (docs/domain.md, "Contact"; LS-DYNA Theory Manual, "Contact-impact"):
// - the standard penalty on the steel segment, k = 0.1 K_steel A^2 / V ~ 110 kN/mm (the one-way
//   node-to-surface contact of a node set, whose nodes have no stiffness of their own): a foam
//   node of m ~ 3e-6 kg on it has the contact step 2 sqrt(m / k) ~ 3e-4 ms, half the element
//   step: the run needs a smaller step (Talus reduces it to the contact's limit; a code that keeps
//   the element step, as LS-DYNA does, blows up);
// - the standard penalty of two surfaces, the smaller of both sides' (LS-DYNA SOFT = 0): the
//   foam's, k = 0.1 K_foam A^2 / V ~ 4e-4 kN/mm, stable but soft: the foam sinks into the steel
//   by a good part of its own deflection;
// - SOFT = 1: k = max(k_standard, SOFSCL 0.5 m* / dt^2) ~ 0.4 kN/mm, set by the step itself: its
//   contact step 2 sqrt(m / k) = 2 dt / sqrt(0.05) ~ 9 dt never limits the run, and the foam
//   stays on the surface.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace talus::testing;

enum class Penalty { steel_segment, smaller_side, soft_constraint };

struct DropResult {
  double smallest_step = 0.0, element_step = 0.0;
  double deepest = 0.0;  // largest penetration of a foam bottom node below the plate's top
  double rebound = 0.0;  // the foam's mean vertical velocity at the end
  double balance_error = 0.0;
};

DropResult drop_foam_on_steel(Penalty penalty) {
  const double speed = 2.0, gap = 0.05, end_time = 1.0;
  BoxMesh plate, foam;
  plate.nx = plate.ny = 8;
  plate.size = {40.0, 40.0, 4.0};
  plate.origin = {0.0, 0.0, -4.0};
  plate.part = 2;
  plate.first_node = 10001;
  plate.first_element = 10001;
  foam.nx = foam.ny = foam.nz = 4;
  foam.size = {20.0, 20.0, 20.0};
  foam.origin = {10.0, 10.0, gap};
  std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*DATABASE_GLSTAT\n" +
                     card({"0.01"}) + foam.cards() + plate.cards() + elastic_part_cards(1e-7, 1e-3, 0.3) +
                     "*PART\nsteel plate\n" + card({"2", "1", "2"}) + "*MAT_ELASTIC\n" +
                     card({"2", "7.85e-6", "210.0", "0.3"});
  deck += node_set_cards(1, foam.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
          card({"1"}) + card({"0", "0", number(-speed)});
  deck += node_set_cards(2, plate.nodes_where([](int, int, int k) { return k == 0; })) +
          "*BOUNDARY_SPC_SET\n" + card({"2", "0", "1", "1", "1"});
  const std::string soft = penalty == Penalty::soft_constraint ? "1" : "0";
  if (penalty == Penalty::steel_segment)
    deck += "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) + card({"1", "2", "4", "3"}) +
            card({"0"}) + card({"1"});
  else
    deck += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + card({"1"}) + card({"1", "2", "3", "3"}) +
            card({"0"}) + card({"1"}) + card({soft});
  deck += "*END\n";
  auto run = prepare_run(deck);
  DropResult result;
  result.smallest_step = 1e30;
  std::vector<std::pair<size_t, size_t>> facing;  // foam bottom node over the plate's top node
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      facing.emplace_back(run.model->nodes.index_of_id.at(foam.node_id(i, j, 0)),
                          run.model->nodes.index_of_id.at(plate.node_id(i + 2, j + 2, 1)));
  const double tolerance = 1e-9;
  bool first = true;
  while (run.solver->time() < end_time - tolerance) {
    if (!first) result.smallest_step = std::min(result.smallest_step, run.solver->next_time_step());
    run.solver->step();
    if (first) result.element_step = run.solver->next_time_step();
    first = false;
    const auto& z = run.solver->positions()[2];
    for (const auto& [foam_node, plate_node] : facing)
      result.deepest = std::max(result.deepest, z[plate_node] - z[foam_node]);
  }
  double momentum = 0.0, mass = 0.0;
  for (int64_t id : foam.nodes_where([](int, int, int) { return true; })) {
    const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    momentum += run.solver->nodal_mass()[k] * run.solver->velocities()[2][k];
    mass += run.solver->nodal_mass()[k];
  }
  result.rebound = momentum / mass;
  result.balance_error = run.solver->energy_balance_error();
  std::printf(
      "foam on steel (%s): element step %.3g ms, smallest step %.3g ms, deepest %.3g mm, rebound "
      "%.3g mm/ms, balance error %.2g\n",
      penalty == Penalty::steel_segment  ? "standard, steel segment"
      : penalty == Penalty::smaller_side ? "standard, smaller side"
                                         : "SOFT = 1",
      result.element_step, result.smallest_step, result.deepest, result.rebound, result.balance_error);
  return result;
}

// The element step of the run: the smallest step of the SOFT = 0 two-surface run, where the soft
// foam's penalty (contact step ~ 0.1 ms) can never limit it. It falls from 6.0e-4 to 5.65e-4 ms
// as the plate and the foam deform.
TEST(SoftConstraint, FoamOnSteelIsStableAtTheElementStepWithSoftOne) {
  const DropResult soft = drop_foam_on_steel(Penalty::soft_constraint);
  const DropResult reference = drop_foam_on_steel(Penalty::smaller_side);
  // The contact never limits the step: the smallest step of the run is the element step.
  EXPECT_GT(soft.smallest_step, 0.999 * reference.smallest_step);
  // Stable: the energy balance closes (1 %) and the foam bounced off (it moves up at the end).
  EXPECT_LT(std::fabs(soft.balance_error), 0.01);
  EXPECT_GT(soft.rebound, 0.0);
  // And the foam stays on the steel: less than 1 % of its 5 mm element size inside.
  EXPECT_LT(soft.deepest, 0.05);
  // The foam with the soft foam penalty (SOFT = 0, the smaller side's stiffness) sinks into the
  // steel: the penalty springs 0.1 K A^2 / V per node, 25 of them, are about half as stiff as the
  // foam cube (E A / L = 0.02 kN/mm), so they take a good part of its ~0.7 mm deflection, more
  // than ten times what SOFT = 1 lets through.
  EXPECT_GT(reference.deepest, 0.1);
  EXPECT_GT(reference.deepest, 10.0 * soft.deepest);
}

TEST(SoftConstraint, StandardPenaltyOnTheSteelSegmentNeedsASmallerStep) {
  const DropResult steel = drop_foam_on_steel(Penalty::steel_segment);
  const DropResult reference = drop_foam_on_steel(Penalty::smaller_side);
  // The steel segment's stiffness on the light foam nodes: the contact's step 2 sqrt(m / k) is
  // about half the element step, so the run goes on at a step at most 0.6 of the element one.
  EXPECT_LT(steel.smallest_step, 0.6 * reference.smallest_step);
  // The predictive contact step (contact_interfaces.hpp, "predict"): the foam's bottom nodes are
  // within the search margin of the steel from the start, so the sort asks the kind for their
  // step before any force, and the first cycle of contact already runs at it. Measured on the
  // same deck: without the prediction (the step followed the contact only once a pair carried a
  // force) the first cycles of contact ran at the element step with the steel's stiffness and
  // created energy, a balance error of 79 % (the foam left at 1.96 of 2 mm/ms); with it 0.41 %.
  // Bound: 1 %, the balance SOFT = 1 is held to above.
  std::printf("standard penalty on the steel segment: balance error %.2g\n", steel.balance_error);
  EXPECT_LT(std::fabs(steel.balance_error), 0.01);
  EXPECT_LT(steel.rebound, 2.0 * 1.01);
}

}  // namespace
