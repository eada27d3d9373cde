// Requirement (small core, "every pair in single-surface contact"): car and body decks set up
// their contact as one *CONTACT_AUTOMATIC_SINGLE_SURFACE over every part, so each kind of pair
// must meet in it: shell-shell, shell-solid and solid-solid, a rigid body with each, across two
// parts of one part set and within one part.
//
// The case, for each pair: a moving body A (a 10 mm cube of 2 x 2 x 2 hexahedra, or a 10 x 10 mm
// plate of 2 x 2 shells 1 mm thick in the y-z plane) travels at 0.1 mm/ms along x towards a
// resting body B of the same kind of mesh, twice as wide (20 x 20 mm, its nodes facing A's), their
// contact surfaces (a solid's face, a shell's mid-surface offset by t/2) 0.05 mm apart. Deformable
// parts are elastic (E = 0.2 GPa, nu = 0.3, 1e-6 kg/mm^3); rigid ones *MAT_RIGID. Nothing else
// acts along x.
#include <test_support.hpp>

#include <talus/solver.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

namespace {

using namespace talus::testing;

enum class Body { solid, shell, rigid };

struct PairCase {
  std::string name;
  Body moving;
  Body resting;
  bool one_part;  ///< both bodies in part 1 (same section and material); else parts 1 and 2 in set 1
};

std::ostream& operator<<(std::ostream& stream, const PairCase& pair) {
  return stream << pair.name;
}

constexpr double element = 5.0, thickness = 1.0, gap = 0.05, speed = 0.1;
constexpr double after_contact = 1.5;  // ms: a few wave transits of the 10 mm bodies (c ~ 500 mm/ms)

double offset(Body body) {
  return body == Body::shell ? 0.5 * thickness : 0.0;
}

/// A plate of n x n shells of `element` in the y-z plane at x, from (y0, z0), part `part`.
std::string plate_cards(int n, double x, double y0, double z0, int64_t first_node, int64_t first_element,
                        int64_t part) {
  std::string text = "*NODE\n";
  char line[160];
  const auto node = [&](int j, int k) { return first_node + j + (n + 1) * k; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j) {
      std::snprintf(line, sizeof(line), "%8lld%16.9g%16.9g%16.9g\n", static_cast<long long>(node(j, k)), x,
                    y0 + element * j, z0 + element * k);
      text += line;
    }
  text += "*ELEMENT_SHELL\n";
  int64_t id = first_element;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      std::snprintf(line, sizeof(line), "%8lld%8lld%8lld%8lld%8lld%8lld\n", static_cast<long long>(id++),
                    static_cast<long long>(part), static_cast<long long>(node(j, k)),
                    static_cast<long long>(node(j + 1, k)), static_cast<long long>(node(j + 1, k + 1)),
                    static_cast<long long>(node(j, k + 1)));
      text += line;
    }
  return text;
}

/// *PART `part` of `body` with its own section and material (ids = part).
std::string part_cards(int64_t part, Body body) {
  const std::string id = integer(part);
  std::string text = "*PART\nbody " + id + "\n" + card({id, id, id});
  if (body == Body::shell)
    text += "*SECTION_SHELL\n" + card({id, "2", number(5.0 / 6.0), "3"}) + card({number(thickness)});
  else
    text += "*SECTION_SOLID\n" + card({id, "1"});
  if (body == Body::rigid)
    text += "*MAT_RIGID\n" + card({id, "1e-6", "0.2", "0.3"}) + card({"0"});
  else
    text += "*MAT_ELASTIC\n" + card({id, "1e-6", "0.2", "0.3"});
  return text;
}

struct PairOutcome {
  std::string termination;
  double momentum_start = 0.0;
  double largest_momentum_error = 0.0;
  double moving_momentum_end = 0.0;
  /// Velocity of A's centre of mass less B's along x at the end, mm/ms (speed at the start).
  double closing_speed_end = 0.0;
  double deepest_overlap = 0.0;       ///< of the contact surfaces, at A's leading nodes, mm
  double largest_energy_error = 0.0;  ///< |energy balance error| over the run
};

PairOutcome run_pair(const PairCase& pair) {
  const int64_t part_b = pair.one_part ? 1 : 2;
  // A's leading surface at x = 10 (a cube on [0, 10], or a plate whose x + t/2 is 10); B's
  // leading surface gap beyond it.
  const double a_front = 10.0, b_front = a_front + gap;
  std::string mesh;
  std::vector<int64_t> a_nodes, a_leading, b_facing;
  if (pair.moving == Body::shell) {
    mesh += plate_cards(2, a_front - offset(Body::shell), 0.0, 0.0, 1, 1, 1);
    for (int64_t id = 1; id <= 9; ++id) a_nodes.push_back(id), a_leading.push_back(id);
  } else {
    BoxMesh cube;
    cube.nx = cube.ny = cube.nz = 2;
    cube.size = {10.0, 10.0, 10.0};
    mesh += cube.cards();
    a_nodes = cube.nodes_where([](int, int, int) { return true; });
    a_leading = cube.nodes_where([](int i, int, int) { return i == 2; });
  }
  // B: 4 x 4 elements over y, z in [-5, 15]; its nodes (j + 1, k + 1) face A's (j, k).
  if (pair.resting == Body::shell) {
    mesh += plate_cards(4, b_front + offset(Body::shell), -5.0, -5.0, 1001, 1001, part_b);
    for (int k = 0; k <= 2; ++k)
      for (int j = 0; j <= 2; ++j) b_facing.push_back(1001 + (j + 1) + 5 * (k + 1));
  } else {
    BoxMesh block;
    block.nx = 2;
    block.ny = block.nz = 4;
    block.size = {10.0, 20.0, 20.0};
    block.origin = {b_front, -5.0, -5.0};
    block.first_node = 1001;
    block.first_element = 1001;
    block.part = part_b;
    mesh += block.cards();
    for (int k = 0; k <= 2; ++k)
      for (int j = 0; j <= 2; ++j) b_facing.push_back(block.node_id(0, j + 1, k + 1));
  }
  std::string parts = part_cards(1, pair.moving);
  std::string side = card({"1", "", "3"});  // SSID = part 1, SSTYP 3
  if (!pair.one_part) {
    parts += part_cards(2, pair.resting);
    parts += "*SET_PART_LIST\n" + card({"1"}) + card({"1", "2"});
    side = card({"1", "", "2"});  // SSID = part set 1, SSTYP 2
  }
  const double end_time = gap / speed + after_contact;
  const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + mesh + parts +
                           node_set_cards(1, a_nodes) + "*INITIAL_VELOCITY\n" + card({"1"}) +
                           card({number(speed)}) + "*CONTACT_AUTOMATIC_SINGLE_SURFACE_ID\n" + card({"1"}) +
                           side + card({"0"}) + card({"1", "1"}) + "*END\n";
  auto run = prepare_run(deck);
  const auto index = [&run](int64_t id) { return static_cast<size_t>(run.model->nodes.index_of_id.at(id)); };
  const auto momentum = [&run]() {
    const auto& v = run.solver->velocities()[0];
    const auto& m = run.solver->nodal_mass();
    return std::inner_product(v.begin(), v.end(), m.begin(), 0.0);
  };
  PairOutcome outcome;
  outcome.momentum_start = momentum();
  outcome.termination = run.solver->initial_error().empty() ? "normal" : run.solver->initial_error();
  const double surfaces = offset(pair.moving) + offset(pair.resting);
  try {
    while (outcome.termination == "normal" && run.solver->time() < end_time - 1e-9) {
      run.solver->step();
      const auto& x = run.solver->positions()[0];
      for (size_t n = 0; n < a_leading.size(); ++n)
        outcome.deepest_overlap =
            std::max(outcome.deepest_overlap, x[index(a_leading[n])] + surfaces - x[index(b_facing[n])]);
      outcome.largest_momentum_error =
          std::max(outcome.largest_momentum_error,
                   std::fabs(momentum() - outcome.momentum_start) / outcome.momentum_start);
      outcome.largest_energy_error =
          std::max(outcome.largest_energy_error, std::fabs(run.solver->energy_balance_error()));
    }
  } catch (const talus::RunError& error) {
    outcome.termination = error.what();
  }
  double moving_mass = 0.0;
  for (int64_t id : a_nodes) {
    outcome.moving_momentum_end +=
        run.solver->velocities()[0][index(id)] * run.solver->nodal_mass()[index(id)];
    moving_mass += run.solver->nodal_mass()[index(id)];
  }
  const double total_mass =
      std::accumulate(run.solver->nodal_mass().begin(), run.solver->nodal_mass().end(), 0.0);
  // B's momentum is the rest of the total, which is conserved (checked).
  outcome.closing_speed_end = outcome.moving_momentum_end / moving_mass -
                              (momentum() - outcome.moving_momentum_end) / (total_mass - moving_mass);
  return outcome;
}

class SingleSurfacePair : public ::testing::TestWithParam<PairCase> {};

TEST_P(SingleSurfacePair, TheMovingBodyIsStoppedWithoutPassingThrough) {
  const PairOutcome outcome = run_pair(GetParam());
  std::printf(
      "%s: momentum error %.3g, the moving body keeps %.3f of its momentum, closing speed %.3f of the "
      "start, deepest overlap %.4f mm, energy balance error %.2f %%\n",
      GetParam().name.c_str(), outcome.largest_momentum_error,
      outcome.moving_momentum_end / outcome.momentum_start, outcome.closing_speed_end / speed,
      outcome.deepest_overlap, 100.0 * outcome.largest_energy_error);
  EXPECT_EQ(outcome.termination, "normal");
  ASSERT_GT(outcome.momentum_start, 0.0);
  // Contact forces act in equal and opposite pairs: the momentum along x is kept to round-off
  // (1e-12 relative; up to 4e-15 measured).
  EXPECT_LT(outcome.largest_momentum_error, 1e-12);
  // The single surface found the pair: by the end A no longer closes on B (without contact it
  // would still close at the full speed): their centres of mass part, or move together after a
  // perfectly inelastic meeting; 10 % of the speed allows for the bodies' own vibration.
  EXPECT_LT(outcome.closing_speed_end, 0.1 * speed);
  // The energy balance error: 1.5 to 15 % over these runs (2.2 % for the solid pair, 15 % for
  // the shell pair), with contact work left over after the bodies part (+4.6e-8 J of 5e-7 J for
  // the shells). That is a defect of the penalty's energy accounting, to mend in the contact
  // rebuild; until then 20 % only guards against it growing unnoticed. It is not a physical bound.
  EXPECT_LT(outcome.largest_energy_error, 0.2);
  // The contact surfaces overlap by at most 1 % of the element (0.05 mm), a third of the
  // 0.15 mm they would overlap by the end without contact. The penalty's own give,
  // v sqrt(m / k), is 0.01 to 0.02 mm for these meshes (0.1 K A^2 / V or 0.1 K A / d on a
  // 6e-5 kg solid or 2.5e-5 kg shell node).
  EXPECT_LT(outcome.deepest_overlap, 0.01 * element);
}

INSTANTIATE_TEST_SUITE_P(
    EveryPairKind, SingleSurfacePair,
    ::testing::Values(PairCase{"SolidOnSolidTwoPartsOfASet", Body::solid, Body::solid, false},
                      PairCase{"SolidOnSolidWithinOnePart", Body::solid, Body::solid, true},
                      PairCase{"ShellOnShellTwoPartsOfASet", Body::shell, Body::shell, false},
                      PairCase{"ShellOnShellWithinOnePart", Body::shell, Body::shell, true},
                      PairCase{"ShellOnSolidTwoPartsOfASet", Body::shell, Body::solid, false},
                      PairCase{"SolidOnShellTwoPartsOfASet", Body::solid, Body::shell, false},
                      PairCase{"RigidOnSolidTwoPartsOfASet", Body::rigid, Body::solid, false},
                      PairCase{"RigidOnShellTwoPartsOfASet", Body::rigid, Body::shell, false},
                      PairCase{"SolidOnRigidTwoPartsOfASet", Body::solid, Body::rigid, false},
                      PairCase{"ShellOnRigidTwoPartsOfASet", Body::shell, Body::rigid, false},
                      PairCase{"RigidOnRigidTwoPartsOfASet", Body::rigid, Body::rigid, false}),
    [](const ::testing::TestParamInfo<PairCase>& parameter) { return parameter.param.name; });

}  // namespace
