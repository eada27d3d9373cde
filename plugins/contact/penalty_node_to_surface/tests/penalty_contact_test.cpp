// Requirements (contact issue, "must show"): two bodies colliding through penalty contact
// conserve total momentum to 1e-6 relative and no node goes into the other body by more than
// 1 % of the element size; a block on an inclined plane (gravity resolved into the plane's
// frame) sticks below the friction angle and slides above it with a = g (sin(theta) -
// mu cos(theta)) within 2 %; cards the kind does not support are refused by name.
#include "test_support.hpp"
#include "tet_mesh.hpp"

#include <talus/deck_builder.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace {

using namespace talus::testing;

constexpr double gravity = 9.81e-3;  // mm/ms^2

/// Parts 1 and 2 of the same elastic material 1 (section 1, one-point hexahedra).
std::string two_part_cards(double density, double youngs_modulus, double poisson_ratio, int formulation = 1) {
  std::string cards = elastic_part_cards(density, youngs_modulus, poisson_ratio) + "*PART\nsecond block\n" +
                      card({"2", "1", "1"});
  const std::string hexahedra = "*SECTION_SOLID\n" + card({"1", "1"});
  if (formulation != 1)
    cards.replace(cards.find(hexahedra), hexahedra.size(),
                  "*SECTION_SOLID\n" + card({"1", integer(formulation)}));
  return cards;
}

/// *CONTACT_AUTOMATIC_<kind>_ID 1 between part 1 (slave) and part 2 (master).
std::string contact_cards(const std::string& kind, double static_friction, double dynamic_friction,
                          const std::string& extra_third_card = "", double damping = 0.0) {
  return "*CONTACT_AUTOMATIC_" + kind + "_ID\n" + card({"1"}) + card({"1", "2", "3", "3"}) +
         card({number(static_friction), number(dynamic_friction), "0", "0", number(damping)}) +
         (extra_third_card.empty() ? card({"1"}) : extra_third_card);
}

double total_momentum(const talus::Solver& solver, size_t direction) {
  const auto& v = solver.velocities()[direction];
  const auto& m = solver.nodal_mass();
  return std::inner_product(v.begin(), v.end(), m.begin(), 0.0);
}

/// Two blocks, one moving onto the other: of hexahedra, or (ELFORM 10) of tetrahedra, whose
/// exterior faces are triangles and whose interior faces must not become contact segments.
void expect_collision_conserves_momentum_without_penetration(int formulation) {
  const double size = 10.0, element = 5.0, gap = 0.05, speed = 0.1, density = 1e-6;
  BoxMesh moving, resting;
  moving.nx = moving.ny = moving.nz = 2;
  moving.size = {size, size, size};
  resting = moving;
  resting.first_node = 1001;
  resting.first_element = 1001;
  resting.part = 2;
  resting.origin = {size + gap, 0.0, 0.0};
  const double contact_time = gap / speed;
  TemporaryFolder folder("penalty_collision");
  const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(contact_time + 0.2)}) +
                           "*DATABASE_GLSTAT\n" + card({"0.002"}) +
                           (formulation == 10 ? TetBoxMesh{moving}.cards() + TetBoxMesh{resting}.cards()
                                              : moving.cards() + resting.cards()) +
                           two_part_cards(density, 0.2, 0.3, formulation) +
                           node_set_cards(1, moving.nodes_where([](int, int, int) { return true; })) +
                           "*INITIAL_VELOCITY\n" + card({"1"}) + card({number(speed)}) +
                           contact_cards("SURFACE_TO_SURFACE", 0.0, 0.0) + "*END\n";
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  const double momentum_start = total_momentum(*run.solver, 0);
  ASSERT_GT(momentum_start, 0.0);
  // The facing faces: node (2, j, k) of the moving block against node (0, j, k) of the resting one.
  std::vector<std::pair<size_t, size_t>> facing;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j)
      facing.emplace_back(run.model->nodes.index_of_id.at(moving.node_id(2, j, k)),
                          run.model->nodes.index_of_id.at(resting.node_id(0, j, k)));
  double deepest = 0.0, largest_momentum_error = 0.0;
  while (run.solver->time() < contact_time + 0.2 - 1e-9) {
    run.solver->step();
    const auto& x = run.solver->positions()[0];
    for (const auto& [a, b] : facing) deepest = std::max(deepest, x[a] - x[b]);
    largest_momentum_error = std::max(
        largest_momentum_error, std::fabs(total_momentum(*run.solver, 0) - momentum_start) / momentum_start);
  }
  // The contact forces are equal and opposite on the two sides and nothing else acts along x:
  // the momentum stays to round-off over the cycles (1e-6 relative, the brief's).
  std::printf("collision: largest momentum error %.3g, deepest overlap %.3g mm (%.3g %% of h)\n",
              largest_momentum_error, deepest, 100.0 * deepest / element);
  EXPECT_LT(largest_momentum_error, 1e-6);
  // Penetration: the penalty k = 0.1 K A^2 / V lets the faces overlap by about 16 (v / c) h =
  // 0.3 % of h here; at most 1 % of the element size (the brief's).
  EXPECT_LT(deepest, 0.01 * element);
  // The blocks exchanged momentum (equal masses, elastic: the moving one nearly stops).
  const auto& v = run.solver->velocities()[0];
  double moving_momentum = 0.0;
  for (int64_t id : moving.nodes_where([](int, int, int) { return true; }))
    moving_momentum += v[static_cast<size_t>(run.model->nodes.index_of_id.at(id))] *
                       run.solver->nodal_mass()[static_cast<size_t>(run.model->nodes.index_of_id.at(id))];
  EXPECT_LT(moving_momentum, 0.5 * momentum_start);
  // Energy: the contact energy returns to (near) zero once the blocks part, and the balance
  // closes within 1 % (the penalty springs are conservative without VDC and friction).
  EXPECT_LT(std::fabs(run.solver->energy_balance_error()), 0.01);
}

TEST(PenaltyContact, TwoBlocksCollideWithMomentumConservedAndNoPenetration) {
  expect_collision_conserves_momentum_without_penetration(1);
}

TEST(PenaltyContact, TwoTetrahedralBlocksCollideWithMomentumConservedAndNoPenetration) {
  expect_collision_conserves_momentum_without_penetration(10);
}

TEST(PenaltyContact, HistoriesShowEqualAndOppositeForcesAndTheFirstContactTime) {
  const double size = 10.0, gap = 0.05, speed = 0.1;
  BoxMesh moving, resting;
  moving.size = {size, size, size};
  resting = moving;
  resting.first_node = 101;
  resting.first_element = 101;
  resting.part = 2;
  // The resting block is wider, so that the moving face meets the middle of its face: where
  // edges line up, a node beyond an edge also lies in the plane of the side face, which would
  // count as touching (a corner case the pair selection does not resolve yet).
  resting.size = {size, 2.0 * size, 2.0 * size};
  resting.origin = {size + gap, -0.5 * size, -0.5 * size};
  TemporaryFolder folder("penalty_histories");
  // TSSFAC 0.6: an isolated one-point hex has a breathing mode stable only below 0.73 h / c.
  const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"0.6"}) + "*CONTROL_TIMESTEP\n" +
                           card({"0.0", "0.6"}) + "*DATABASE_GLSTAT\n" + card({"0.01"}) + moving.cards() +
                           resting.cards() + two_part_cards(1e-6, 0.2, 0.3) +
                           node_set_cards(1, moving.nodes_where([](int, int, int) { return true; })) +
                           "*INITIAL_VELOCITY\n" + card({"1"}) + card({number(speed)}) +
                           contact_cards("NODES_TO_SURFACE", 0.0, 0.0) + "*END\n";
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  const auto history = read_csv(folder / "histories" / "contact_1.csv");
  double largest = 0.0;
  for (size_t row = 0; row < history.rows(); ++row) {
    // Newton's third law per pair: the sums over the sides cancel to round-off.
    EXPECT_NEAR(history["slave_fx"][row], -history["master_fx"][row],
                1e-12 + 1e-9 * std::fabs(history["slave_fx"][row]));
    largest = std::max(largest, -history["slave_fx"][row]);
  }
  EXPECT_GT(largest, 0.0);  // the slave block was pushed back (-x)
  ASSERT_EQ(summary.contact_first_times.size(), 1u);
  // First contact when the gap closes at t = gap / v (the blocks are rigid before), to a step.
  EXPECT_NEAR(summary.contact_first_times[0].second, gap / speed, 2.0 * summary.first_time_step);
}

/// A 10 x 10 x 5 mm block (part 1) resting on a fixed 40 x 20 x 5 mm base (part 2) under gravity
/// resolved into the plane's frame; returns the block's mean x displacement at the end. VDC 20 %
/// damps the bounce of the block on the penalty springs as it settles (undamped, the normal force
/// swings between 0 and twice the weight, and the block ratchets down the slope). TSSFAC 0.6:
/// a one-element-thick block has the breathing mode of an isolated one-point hex.
double slide_on_base(double degrees, double friction, double end_time) {
  const double theta = degrees * M_PI / 180.0;
  BoxMesh base, block;
  base.nx = 4;
  base.ny = 2;
  base.size = {40.0, 20.0, 5.0};
  base.part = 2;
  base.first_node = 1001;
  base.first_element = 1001;
  block.nx = block.ny = 2;
  block.size = {10.0, 10.0, 5.0};
  block.origin = {25.0, 5.0, 5.0};
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*CONTROL_TIMESTEP\n" +
      card({"0.0", "0.6"}) + block.cards() + base.cards() + two_part_cards(1e-6, 0.01, 0.3) +
      node_set_cards(2, base.nodes_where([](int, int, int) { return true; })) + "*BOUNDARY_SPC_SET\n" +
      card({"2", "0", "1", "1", "1"}) + curve_cards(1, {{0.0, 1.0}, {1e4, 1.0}}) + "*LOAD_BODY_Z\n" +
      card({"1", number(gravity * std::cos(theta))}) + "*LOAD_BODY_X\n" +
      card({"1", number(gravity * std::sin(theta))}) +
      contact_cards("NODES_TO_SURFACE", friction, friction, "", 20.0) + "*END\n";
  auto run = prepare_run(deck);
  const auto summary = run.solver->run();
  EXPECT_EQ(summary.termination, "normal") << summary.reason;
  double sum = 0.0;
  int count = 0;
  for (int64_t id : block.nodes_where([](int, int, int) { return true; })) {
    const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    sum += run.solver->positions()[0][k] - run.model->nodes.reference[0][k];
    ++count;
  }
  return sum / count;
}

TEST(PenaltyContact, InclinedPlaneSticksBelowTheFrictionAngleAndSlidesAbove) {
  const double friction = 0.4, end_time = 100.0;  // friction angle atan(0.4) = 21.8 degrees
  // 15 degrees: sticks. Free sliding would carry it 1/2 g sin(theta) t^2 = 12.7 mm; the tangential
  // penalty spring lets it creep by its force over its stiffness only (< 1e-3 mm here).
  const double sticking = slide_on_base(15.0, friction, end_time);
  std::printf("inclined base 15 deg: x(t) = %.3g mm (sticks)\n", sticking);
  EXPECT_NEAR(sticking, 0.0, 1e-3);
  // 30 degrees: slides from rest, x = -1/2 g (sin(theta) - mu cos(theta)) t^2, within 2 %.
  const double theta = 30.0 * M_PI / 180.0;
  const double expected =
      -0.5 * gravity * (std::sin(theta) - friction * std::cos(theta)) * end_time * end_time;
  const double sliding = slide_on_base(30.0, friction, end_time);
  std::printf("inclined base 30 deg: x(t) = %.6g mm (analytic %.6g)\n", sliding, expected);
  EXPECT_NEAR(sliding, expected, 0.02 * std::fabs(expected));
}

/// Shells as contact segments (plugins/contact/README.md, "Shells"): a soft block (10 mm, 2 x 2 x 2
/// hexahedra, E = 0.2 GPa) thrown at 1 mm/ms at a fixed shell plate (20 x 20 mm, 4 x 4 shells,
/// t = 2 mm, E = 2 GPa) from above (direction -1) or below (+1), 0.5 mm short of the plate's
/// contact surface, which lies `offset` from the mid-surface z = 0 on both sides. Returns the
/// closest its facing nodes came to the mid-surface; `rebound` gets the block's momentum at the
/// end over its momentum at the start. `side_card` (empty: slave part 1, master part 2) is the
/// contact's card 1, `extra_cards` are added to the deck (the sets it names). The plate's shells
/// are 1001 + i + 4 j (i along x, j along y), its nodes 1001 + i + 5 j.
double closest_approach_to_shell(double direction, double offset, const std::string& third_card,
                                 double* rebound, const std::string& side_card = "",
                                 const std::string& extra_cards = "", bool triangles = false) {
  const double size = 10.0, speed = 1.0, end_time = 0.9;
  BoxMesh block;
  block.nx = block.ny = block.nz = 2;
  block.size = {size, size, size};
  block.origin = {5.0, 5.0, direction < 0.0 ? offset + 0.5 : -(offset + 0.5) - size};
  std::string plate = "*NODE\n";
  char line[160];
  std::vector<int64_t> plate_nodes;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", 1001 + i + 5 * j, 5.0 * i, 5.0 * j, 0.0);
      plate += line;
      plate_nodes.push_back(1001 + i + 5 * j);
    }
  plate += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int n = 1001 + i + 5 * j;
      if (triangles) {  // 1001 + 2 (i + 4 j) and the next: N3 = N4
        std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n%8d%8d%8d%8d%8d%8d\n", 1001 + 2 * (i + 4 * j),
                      2, n, n + 1, n + 6, n + 6, 1002 + 2 * (i + 4 * j), 2, n, n + 6, n + 5, n + 5);
      } else {
        std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 1001 + i + 4 * j, 2, n, n + 1, n + 6,
                      n + 5);
      }
      plate += line;
    }
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + block.cards() + plate +
      elastic_part_cards(1e-6, 0.2, 0.3) + "*PART\nplate\n" + card({"2", "2", "2"}) + "*SECTION_SHELL\n" +
      card({"2", "2", "0.833333", "2"}) + card({"2.0"}) + "*MAT_ELASTIC\n" +
      card({"2", "1e-5", "2.0", "0.3"}) + node_set_cards(2, plate_nodes) + "*BOUNDARY_SPC_SET\n" +
      card({"2", "0", "1", "1", "1", "1", "1", "1"}) +
      node_set_cards(1, block.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
      card({"1"}) + card({"0", "0", number(direction * speed)}) + extra_cards +
      "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) +
      (side_card.empty() ? card({"1", "2", "3", "3"}) : side_card) + card({"0"}) + third_card + "*END\n";
  auto run = prepare_run(deck);
  const int facing_layer = direction < 0.0 ? 0 : 2;
  std::vector<size_t> facing, all;
  for (int64_t id : block.nodes_where([&](int, int, int k) { return k == facing_layer; }))
    facing.push_back(static_cast<size_t>(run.model->nodes.index_of_id.at(id)));
  for (int64_t id : block.nodes_where([](int, int, int) { return true; }))
    all.push_back(static_cast<size_t>(run.model->nodes.index_of_id.at(id)));
  const auto momentum = [&]() {
    double sum = 0.0;
    for (size_t k : all) sum += run.solver->nodal_mass()[k] * run.solver->velocities()[2][k];
    return sum;
  };
  const double start_momentum = momentum();
  double closest = 1e30;
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    for (size_t k : facing) closest = std::min(closest, std::fabs(run.solver->positions()[2][k]));
  }
  *rebound = momentum() / start_momentum;
  std::printf(
      "block on a shell plate from %s, offset %.2f mm: closest %.4f mm to the mid-surface, "
      "momentum after / before %.3f\n",
      direction < 0.0 ? "above" : "below", offset, closest, *rebound);
  return closest;
}

// The block stops at the plate's contact surface, on whichever side it comes from, and bounces
// back. Penetration allowed: the penalty is the smaller of the block face's 0.1 K A^2 / V =
// 0.083 kN/mm and the shell's 0.1 K A / d = 0.59 kN/mm per node, 9 nodes against a 1 g block at
// 1 mm/ms: v sqrt(m / (9 k)) = 0.036 mm as a rigid body; bound 0.1 mm. The contact must also be
// reached: the facing nodes come within the offset (they would stop 0.5 mm short otherwise).
TEST(PenaltyContact, ShellSegmentsAreTwoSidedWithHalfTheThicknessAsOffset) {
  for (const double direction : {-1.0, 1.0}) {
    double rebound = 0.0;
    const double closest = closest_approach_to_shell(direction, 1.0, card({"1"}), &rebound);
    EXPECT_GT(closest, 1.0 - 0.1);
    EXPECT_LT(closest, 1.0);
    EXPECT_LT(rebound, -0.5);  // bounced back (elastic, no damping: most of the momentum)
  }
}

// MST (the master side's contact thickness) replaces the shells' own; SFMT scales it.
TEST(PenaltyContact, ShellContactThicknessFromMstAndSfmt) {
  double rebound = 0.0;
  const double given = closest_approach_to_shell(-1.0, 1.5, card({"1", "1", "0", "3"}), &rebound);
  EXPECT_GT(given, 1.5 - 0.1);  // the bounds of the test above
  EXPECT_LT(given, 1.5);
  const double scaled = closest_approach_to_shell(1.0, 2.0, card({"1", "1", "0", "0", "1", "2"}), &rebound);
  EXPECT_GT(scaled, 2.0 - 0.1);
  EXPECT_LT(scaled, 2.0);
}

/// The plate's shells (i, j) of i_range x j_range as *SET_SHELL_LIST `id` (8 ids a line).
std::string plate_shell_set(int64_t id, int i_from, int i_to, int j_from, int j_to) {
  std::vector<std::string> ids;
  for (int j = j_from; j <= j_to; ++j)
    for (int i = i_from; i <= i_to; ++i) ids.push_back(integer(1001 + i + 4 * j));
  std::string text = "*SET_SHELL_LIST\n" + card({integer(id)});
  for (size_t k = 0; k < ids.size(); k += 8)
    text += card(
        std::vector<std::string>(ids.begin() + static_cast<std::ptrdiff_t>(k),
                                 ids.begin() + static_cast<std::ptrdiff_t>(std::min(k + 8, ids.size()))));
  return text;
}

// SSTYP/MSTYP 1: a *SET_SHELL_LIST of the four shells under the block (of the plate's sixteen) is
// the master side: it stops the block at their contact surface from either side, as the plate
// part does (the bounds of ShellSegmentsAreTwoSidedWithHalfTheThicknessAsOffset: the shells are
// the same, so is the penalty).
TEST(PenaltyContact, ShellSetAsMasterSideIsTwoSidedWithItsThickness) {
  for (const double direction : {-1.0, 1.0}) {
    double rebound = 0.0;
    const double closest = closest_approach_to_shell(
        direction, 1.0, card({"1"}), &rebound, card({"1", "7", "3", "1"}), plate_shell_set(7, 1, 2, 1, 2));
    EXPECT_GT(closest, 1.0 - 0.1);
    EXPECT_LT(closest, 1.0);
    EXPECT_LT(rebound, -0.5);
  }
  // MST replaces the shells' own thickness on a shell set too (offset 1.5 mm).
  double rebound = 0.0;
  const double given = closest_approach_to_shell(-1.0, 1.5, card({"1", "1", "0", "3"}), &rebound,
                                                 card({"1", "7", "3", "1"}), plate_shell_set(7, 0, 3, 0, 3));
  EXPECT_GT(given, 1.5 - 0.1);
  EXPECT_LT(given, 1.5);
}

// A shell set that is not defined, is empty or names a solid: refused at the contact card, naming
// the set and the element.
TEST(PenaltyContact, ShellSetSidesThatAreNoShellsAreRefused) {
  const auto message = [](const std::string& side_card, const std::string& sets) {
    try {
      double rebound = 0.0;
      closest_approach_to_shell(-1.0, 1.0, card({"1"}), &rebound, side_card, sets);
    } catch (const talus::InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string undefined = message(card({"1", "8", "3", "1"}), "");
  EXPECT_NE(undefined.find("shell set 8 is not defined"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("test.k:"), std::string::npos) << undefined;
  // Element 1 is a hexahedron of the block (the slave side as SSTYP 1).
  const std::string solid =
      message(card({"7", "2", "1", "3"}), "*SET_SHELL_LIST\n" + card({"7"}) + card({"1001", "1"}));
  EXPECT_NE(solid.find("shell set 7"), std::string::npos) << solid;
  EXPECT_NE(solid.find("element 1,"), std::string::npos) << solid;
  EXPECT_NE(solid.find("not a shell"), std::string::npos) << solid;
  const std::string empty = message(card({"1", "7", "3", "1"}), "*SET_SHELL\n" + card({"7"}));
  EXPECT_NE(empty.find("MSTYP 1: shell set 7"), std::string::npos) << empty;
  EXPECT_NE(empty.find("is empty"), std::string::npos) << empty;
  // The set cards themselves: SID blank or 0 and a negative element id are refused at the field
  // (line 2 of the set block is the SID card; the ids are on the line after it), a set defined
  // twice names the first definition. Before, SID 0 was taken and negative ids were dropped.
  const std::string set_id =
      message(card({"1", "7", "3", "1"}), "*SET_SHELL_LIST\n" + card({"0"}) + card({"1001"}));
  EXPECT_NE(set_id.find("SID must be positive"), std::string::npos) << set_id;
  EXPECT_NE(set_id.find("test.k:"), std::string::npos) << set_id;
  const std::string negative =
      message(card({"1", "7", "3", "1"}), "*SET_SHELL_LIST\n" + card({"7"}) + card({"1001", "-1002"}));
  EXPECT_NE(negative.find("element id -1002 is negative"), std::string::npos) << negative;
  EXPECT_NE(negative.find(":11:"), std::string::npos) << negative;  // K2's column, 11
  const std::string twice =
      message(card({"1", "7", "3", "1"}), "*SET_SHELL_LIST\n" + card({"7"}) + card({"1001"}) +
                                              "*SET_SHELL_LIST\n" + card({"7"}) + card({"1002"}));
  EXPECT_NE(twice.find("shell set 7 is defined twice (first at test.k:"), std::string::npos) << twice;
  for (const char* keyword : {"*SET_SEGMENT\n", "*SET_SOLID\n"}) {
    const std::string zero = message(card({"1"}), keyword + card({"0"}) + card({"1", "2", "3", "4"}));
    EXPECT_NE(zero.find("SID must be positive"), std::string::npos) << zero;
  }
  const std::string negative_solid = message(card({"1"}), "*SET_SOLID\n" + card({"7"}) + card({"1", "-2"}));
  EXPECT_NE(negative_solid.find("element id -2 is negative"), std::string::npos) << negative_solid;
}

/// *SET_SEGMENT 5 of the plate's 16 shells, each listed from another corner and every other one
/// clockwise (a shell's segment is two-sided: the order must not matter).
std::string plate_segment_set() {
  std::string text = "*SET_SEGMENT\n" + card({"5"});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int n = 1001 + i + 5 * j;
      std::array<int, 4> corners{n, n + 1, n + 6, n + 5};
      std::rotate(corners.begin(), corners.begin() + (i + j) % 4, corners.end());
      if ((i + j) % 2 == 1) std::reverse(corners.begin(), corners.end());
      text += card({integer(corners[0]), integer(corners[1]), integer(corners[2]), integer(corners[3])});
    }
  return text;
}

// *SET_SEGMENT on shells (MSTYP 0): each segment is its shell's, two-sided with the shell's
// thickness, and stops the block as the plate part does (the bounds of
// ShellSegmentsAreTwoSidedWithHalfTheThicknessAsOffset). Before, such a set was refused.
TEST(PenaltyContact, SegmentSetOnShellsIsTwoSidedWithTheShellsThickness) {
  for (const double direction : {-1.0, 1.0}) {
    double rebound = 0.0;
    const double closest = closest_approach_to_shell(direction, 1.0, card({"1"}), &rebound,
                                                     card({"1", "5", "3", "0"}), plate_segment_set());
    EXPECT_GT(closest, 1.0 - 0.1);
    EXPECT_LT(closest, 1.0);
    EXPECT_LT(rebound, -0.5);
  }
  // Triangular shells (N3 = N4), their segments listed from another corner with N4 blank or
  // repeated: the same (the block face's 0.083 kN/mm is still the smaller penalty; a triangle's
  // 0.1 K A / d is half the quadrilateral's, 0.29 kN/mm).
  std::string triangles = "*SET_SEGMENT\n" + card({"5"});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int n = 1001 + i + 5 * j;  // the triangles (n, n+1, n+6) and (n, n+6, n+5)
      triangles += card({integer(n + 1), integer(n + 6), integer(n)}) +
                   card({integer(n + 6), integer(n + 5), integer(n), integer(n)});
    }
  for (const double direction : {-1.0, 1.0}) {
    double rebound = 0.0;
    const double closest = closest_approach_to_shell(direction, 1.0, card({"1"}), &rebound,
                                                     card({"1", "5", "3", "0"}), triangles, true);
    EXPECT_GT(closest, 1.0 - 0.1);
    EXPECT_LT(closest, 1.0);
    EXPECT_LT(rebound, -0.5);
  }
  // A segment that is neither a solid's face nor a shell (three corners of a shell): refused.
  try {
    double rebound = 0.0;
    closest_approach_to_shell(-1.0, 1.0, card({"1"}), &rebound, card({"1", "5", "3", "0"}),
                              "*SET_SEGMENT\n" + card({"5"}) + card({"1001", "1002", "1007"}));
    ADD_FAILURE() << "no error";
  } catch (const talus::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("neither a face of a solid element nor a shell"), std::string::npos) << message;
  }
}

// A *SET_SEGMENT segment that is both a solid's face and a shell (a shell skin on a block, on the
// block's top nodes) is the solid's face: one-sided, no thickness offset. A block (10 x 10 x 5 mm,
// 2 x 2 x 1 hexahedra, part 3) falls under 1 mm/ms^2 from 0.05 mm onto the fixed base's top face
// (20 x 20 x 10 mm, 4 x 4 x 2 hexahedra, part 1), skinned by 4 x 4 shells (t = 2 mm, part 2), the
// master side a *SET_SEGMENT of the top face's 16 quadrilaterals. VDC 20 % damps the landing.
// Taken as the solid's faces, the block rests on the face (measured 7.5e-5 mm in: its weight on
// the penalty); taken as the shells, it would start 0.95 mm inside their contact surface, t / 2 =
// 1 mm over the face, and be thrown out (checked: the run does not end normally). Bound: half of
// the offset either way.
TEST(PenaltyContact, SegmentThatIsASolidFaceAndAShellIsTheSolidFace) {
  const double top = 10.0;
  BoxMesh base, block;
  base.nx = base.ny = 4;
  base.nz = 2;
  base.size = {20.0, 20.0, top};
  block.nx = block.ny = 2;
  block.size = {10.0, 10.0, 5.0};
  block.origin = {5.0, 5.0, top + 0.05};
  block.first_node = 1001;
  block.first_element = 1001;
  block.part = 3;
  std::string skin = "*ELEMENT_SHELL\n", segments = "*SET_SEGMENT\n" + card({"5"});
  char line[160];
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int64_t n[4] = {base.node_id(i, j, 2), base.node_id(i + 1, j, 2), base.node_id(i + 1, j + 1, 2),
                            base.node_id(i, j + 1, 2)};
      std::snprintf(line, sizeof(line), "%8d%8d%8lld%8lld%8lld%8lld\n", 2001 + i + 4 * j, 2,
                    static_cast<long long>(n[0]), static_cast<long long>(n[1]), static_cast<long long>(n[2]),
                    static_cast<long long>(n[3]));
      skin += line;
      segments += card({integer(n[0]), integer(n[1]), integer(n[2]), integer(n[3])});
    }
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"3.0"}) + "*CONTROL_TIMESTEP\n" + card({"0.0", "0.6"}) +
      base.cards() + block.cards() + skin + elastic_part_cards(1e-6, 1.0, 0.3) + "*PART\nskin\n" +
      card({"2", "2", "2"}) + "*SECTION_SHELL\n" + card({"2", "2", "0.833333", "2"}) + card({"2.0"}) +
      "*MAT_ELASTIC\n" + card({"2", "1e-6", "1.0", "0.3"}) + "*PART\nblock\n" + card({"3", "1", "1"}) +
      node_set_cards(1, base.nodes_where([](int, int, int) { return true; })) + "*BOUNDARY_SPC_SET\n" +
      card({"1", "0", "1", "1", "1", "1", "1", "1"}) + segments + curve_cards(1, {{0.0, 1.0}, {1e4, 1.0}}) +
      "*LOAD_BODY_Z\n" + card({"1", "1.0"}) + "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) +
      card({"3", "5", "3", "0"}) + card({"0", "0", "0", "0", "20"}) + card({"1"}) + "*END\n";
  auto run = prepare_run(deck);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  double highest = -1e30;
  for (int64_t id : block.nodes_where([](int, int, int k) { return k == 0; }))
    highest = std::max(
        highest, run.solver->positions()[2][static_cast<size_t>(run.model->nodes.index_of_id.at(id))] - top);
  std::printf("block on a shell-skinned solid face: its bottom at most %.2e mm over the face\n", highest);
  EXPECT_LT(highest, 0.5);
  EXPECT_GT(highest, -0.5);  // and did not fall through
}

/// SST for a node-set slave side (SSTYP 4): a plate of 2 x 2 shells (10 x 10 mm, t = 2 mm,
/// E = 2 GPa, 1e-5 kg/mm^3: 2.0 g) given as the node set of its nodes falls under a body load of
/// 1 mm/ms^2 onto a fixed block (20 x 20 x 10 mm, 4 x 4 x 2 hexahedra, E = 1 GPa, part 1, the master
/// side), from 0.05 mm above where its contact surface should touch, `expected_half` over the
/// block's top face. VDC 20 % damps the bounce. Returns the mean and the largest deviation from
/// `expected_half` of the plate nodes' heights over the block's top face (z = 10 mm) at the end,
/// at rest. `third_card` is the contact's card 3 (SFS SFM SST MST SFST SFMT).
std::pair<double, double> node_set_plate_rest_gap(double expected_half, const std::string& third_card) {
  const double end_time = 3.0, top = 10.0;
  BoxMesh block;
  block.nx = block.ny = 4;
  block.nz = 2;
  block.size = {20.0, 20.0, top};
  std::string plate = "*NODE\n";
  char line[160];
  std::vector<int64_t> plate_nodes;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) {
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", 1001 + i + 3 * j, 5.0 + 5.0 * i,
                    5.0 + 5.0 * j, top + expected_half + 0.05);
      plate += line;
      plate_nodes.push_back(1001 + i + 3 * j);
    }
  plate += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int n = 1001 + i + 3 * j;
      std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 1001 + i + 2 * j, 2, n, n + 1, n + 4, n + 3);
      plate += line;
    }
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + block.cards() + plate +
      elastic_part_cards(1e-6, 1.0, 0.3) + "*PART\nplate\n" + card({"2", "2", "2"}) + "*SECTION_SHELL\n" +
      card({"2", "2", "0.833333", "2"}) + card({"2.0"}) + "*MAT_ELASTIC\n" +
      card({"2", "1e-5", "2.0", "0.3"}) +
      node_set_cards(1, block.nodes_where([](int, int, int) { return true; })) + "*BOUNDARY_SPC_SET\n" +
      card({"1", "0", "1", "1", "1"}) + node_set_cards(3, plate_nodes) +
      curve_cards(1, {{0.0, 1.0}, {1e4, 1.0}}) + "*LOAD_BODY_Z\n" + card({"1", "1.0"}) +
      "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) + card({"3", "1", "4", "3"}) +
      card({"0", "0", "0", "0", "20"}) + third_card + "*END\n";
  auto run = prepare_run(deck);
  const auto summary = run.solver->run();
  EXPECT_EQ(summary.termination, "normal") << summary.reason;
  double sum = 0.0, largest = 0.0;
  for (int64_t id : plate_nodes) {
    const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    const double deviation = run.solver->positions()[2][k] - top - expected_half;
    sum += deviation;
    largest = std::max(largest, std::fabs(deviation));
  }
  const double mean = sum / static_cast<double>(plate_nodes.size());
  std::printf(
      "node-set plate at rest on a block, half thickness %.2f mm: mean deviation %.2e mm, largest %.2e mm\n",
      expected_half, mean, largest);
  return {mean, largest};
}

// A node-set slave side takes the contact thickness of the shells its nodes are on: the plate comes
// to rest with its mid-surface half the contact thickness over the block (t / 2 = 1 mm; SFST = 1.5:
// 1.5 mm; SST = 4 mm, which replaces it: 2 mm). Before, the node set had no thickness and the
// plate came to rest on the block (deviation -1 mm and more). Tolerance 0.01 mm: the weight
// presses the block's penalty springs (0.1 K A^2 / V = 0.42 kN/mm per node) by at most 5e-4 kN /
// 0.42 kN/mm = 1.2e-3 mm (the centre node, 0.5 g), and VDC 20 % damps the landing at 0.32 mm/ms
// (amplitude v / omega = 0.011 mm, omega = sqrt(k / m) = 29 rad/ms) by exp(-0.2 omega t) = 1e-7 by 3 ms.
TEST(PenaltyContact, NodeSetSlaveRestsHalfItsShellsContactThicknessAway) {
  for (const auto& [half, third_card] :
       std::vector<std::pair<double, std::string>>{{1.0, card({"1"})},
                                                   {1.5, card({"1", "1", "0", "0", "1.5"})},
                                                   {2.0, card({"1", "1", "4.0", "0", "1.5"})}}) {
    const auto [mean, largest] = node_set_plate_rest_gap(half, third_card);
    EXPECT_NEAR(mean, 0.0, 0.01);
    EXPECT_LT(largest, 0.01);
  }
}

/// Contact with eroding solids (plugins/contact/README.md, "Erosion"): a stiff projectile (8 x 8 x
/// 4 mm, 2 x 2 x 1 elements, E = 21 GPa, 7.85 g/cm^3, 2.0 g) at 10 mm/ms onto a block of 4 x 4 x 4
/// elements of 5 mm, fixed at its base: the top layer (part 2) is *MAT_NULL (no stress; YM = 1 GPa
/// for the contact stiffness) eroding at V/V0 < CEROD = 0.98, the three layers below (part 3)
/// elastic (E = 1 GPa). The master side (card 1 MSID, MSTYP, `master_fields`) is part set {2, 3}:
/// at t = 0 the faces between the layers are inside it, not on its surface; once the projectile has
/// pushed the layer in and eroded it, they are exterior and must stop it. TSSFAC 0.6: the one
/// element thick projectile's breathing mode (an isolated one-point hex) is stable only below
/// 0.73 h / c. Returns the deepest the projectile's centre bottom node got below the floor node
/// under it (z = 15 mm at the start), the number of eroded elements and the energy balance error
/// at the end.
struct ErodingLayerRun {
  double deepest = 0.0;
  size_t eroded = 0;
  double energy_error = 0.0;
};
ErodingLayerRun projectile_through_eroding_layer(const std::string& master_fields, const char* master_name) {
  const double speed = 10.0, end_time = 1.5;
  BoxMesh block;
  block.nx = block.ny = block.nz = 4;
  block.size = {20.0, 20.0, 20.0};
  block.first_node = 101;
  block.first_element = 101;
  block.part = 3;
  // The top layer (k = 3: the last 16 elements) goes to part 2.
  std::string block_cards;
  {
    std::istringstream lines(block.cards());
    bool elements = false;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("*ELEMENT_SOLID", 0) == 0) elements = true;
      if (elements && line[0] != '*' && std::stoll(line.substr(0, 8)) >= block.first_element + 48)
        line.replace(8, 8, "       2");
      block_cards += line + "\n";
    }
  }
  BoxMesh projectile;
  projectile.nx = projectile.ny = 2;
  projectile.size = {8.0, 8.0, 4.0};
  projectile.origin = {6.0, 6.0, 20.5};
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*CONTROL_TIMESTEP\n" +
      card({"0.0", "0.6"}) + projectile.cards() + block_cards + elastic_part_cards(7.85e-6, 21.0, 0.3) +
      "*PART\neroding layer\n" + card({"2", "1", "2"}) + "*MAT_NULL\n" +
      card({"2", "1e-6", "0", "0", "0", "0.98", "1.0", "0.3"}) + "*PART\nblock\n" + card({"3", "1", "3"}) +
      "*MAT_ELASTIC\n" + card({"3", "1e-6", "1.0", "0.3"}) + "*SET_PART_LIST\n" + card({"1"}) +
      card({"2", "3"}) + node_set_cards(1, projectile.nodes_where([](int, int, int) { return true; })) +
      "*INITIAL_VELOCITY\n" + card({"1"}) + card({"0", "0", number(-speed)}) +
      node_set_cards(2, block.nodes_where([](int, int, int k) { return k == 0; })) + "*BOUNDARY_SPC_SET\n" +
      card({"2", "0", "1", "1", "1"}) + "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) +
      card({"1", master_fields.substr(0, 10), "3", master_fields.substr(10)}) + card({"0"}) + card({"1"}) +
      "*END\n";
  auto run = prepare_run(deck);
  const auto tip = static_cast<size_t>(run.model->nodes.index_of_id.at(projectile.node_id(1, 1, 0)));
  const auto floor = static_cast<size_t>(run.model->nodes.index_of_id.at(block.node_id(2, 2, 3)));
  double deepest = -1e30;
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    deepest = std::max(deepest, run.solver->positions()[2][floor] - run.solver->positions()[2][tip]);
  }
  std::printf(
      "projectile through an eroding layer (master %s): %zu elements eroded, deepest %.3f mm "
      "below the floor, energy balance error %.3g\n",
      master_name, run.solver->erosions().size(), deepest, run.solver->energy_balance_error());
  return {deepest, run.solver->erosions().size(), run.solver->energy_balance_error()};
}

TEST(PenaltyContact, FacesExposedByErodedElementsJoinTheSurface) {
  char fields[32];
  std::snprintf(fields, sizeof(fields), "%10s%10s", "1", "2");  // MSID 1, MSTYP 2: part set {2, 3}
  const auto [deepest, eroded, energy_error] = projectile_through_eroding_layer(fields, "part set {2, 3}");
  EXPECT_GE(eroded, 4u);  // at least the layer's elements under the projectile
  // The floor stops it: the penalty 0.1 K A^2 / V = 0.42 kN/mm of the floor's faces on 9 nodes
  // against 2.0 g at <= 10 mm/ms (about 6 after pushing the layer in) gives v sqrt(m / 9k) <=
  // 0.23 mm as a rigid body. Bound 0.5 mm (a tenth of the element); without the floor's faces it
  // goes on into the block (below).
  EXPECT_LT(deepest, 0.5);
  // The energy balance closes across the deletions: an eroded element takes out its internal
  // energy less the half of its last step its nodes never felt (solver.cpp), and a node that
  // leaves every surface has the last half-step of its contact work counted
  // (contact_erosion.cpp). Measured 0.50 %; 0.6 % had accrued before the first deletion (the
  // penalty at 10 mm/ms closing speed). Without the element's half-step 1.22 %, without the
  // contact's 1.02 %, without both 1.73 %. Bound 0.75 %, 1.5 times the measured 0.50 % (an
  // over-correction, a negative error, must stay inside it too).
  EXPECT_LT(std::fabs(energy_error), 0.0075);
}

// The check can fail: with the top layer alone as the master side, nothing is there once it has
// eroded, and the projectile goes on into the block.
TEST(PenaltyContact, WithoutTheExposedFacesTheProjectileEntersTheBlock) {
  char fields[32];
  std::snprintf(fields, sizeof(fields), "%10s%10s", "2", "3");  // MSID 2, MSTYP 3: the layer only
  const auto [deepest, eroded, energy_error] = projectile_through_eroding_layer(fields, "part 2");
  (void)energy_error;
  EXPECT_GE(eroded, 4u);
  EXPECT_GT(deepest, 2.0);
}

/// Contact with eroding shells (plugins/contact/README.md, "Erosion"): a plate of 8 x 4 shells of
/// 5 mm (40 x 20 mm, t = 1 mm, z = 0, NIP 2), its edges held, of an aluminium-like E = 70 GPa,
/// 2.7 g/cm^3: the 2 x 2 shells at x, y in 5..15 mm (part 2) are *MAT_024 with SIGY = 20 MPa,
/// ETAN = 0 and FAIL = `failure_strain` (0: none), the others (part 3) elastic. Two steel
/// projectiles (6 x 6 x 4 mm, 2 x 2 x 1 hexahedra, 1.13 g each) fly at 30 mm/ms onto it from
/// 0.5 mm above its contact surface: A (part 1) over the eroding shells, B (part 4) over elastic
/// ones at x = 27..33 mm. The sides are part sets: slave {1, 4}, master {2, 3}. TSSFAC 0.6: the
/// one element thick projectiles' breathing mode (see the eroding-layer test).
struct ShellPlateErosion {
  double a_bottom = 0.0;  ///< z of A's bottom centre node at the end
  double a_speed = 0.0;   ///< A's z momentum at the end over its initial one
  /// A's z momentum at the end over its momentum the cycle after the last shell eroded
  double a_after_erosion = 0.0;
  double b_momentum = 0.0;  ///< B's z momentum at the end over its initial one (< 0: bounced)
  double b_closest = 1e30;  ///< smallest height of B's bottom centre node over the plate node under it
  size_t eroded = 0;
};

/// How the plate is given as the master side.
enum class PlateMaster {
  part_set,     ///< part set 2 of the eroding and elastic shells' parts (MSTYP 2)
  shell_set,    ///< *SET_SHELL_LIST 3 of the plate's 32 shells (MSTYP 1)
  segment_set,  ///< *SET_SEGMENT 3 of the plate's 32 shells' nodes (MSTYP 0)
};

ShellPlateErosion projectiles_on_eroding_shells(double failure_strain, PlateMaster master) {
  const double speed = 30.0, end_time = 0.6, offset = 0.5;
  BoxMesh a, b;
  a.nx = a.ny = 2;
  a.size = {6.0, 6.0, 4.0};
  a.origin = {7.0, 7.0, offset + 0.5};
  b = a;
  b.first_node = 101;
  b.first_element = 101;
  b.part = 4;
  b.origin = {27.0, 7.0, offset + 0.5};
  std::string plate = "*NODE\n";
  char line[160];
  std::vector<int64_t> edge;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 8; ++i) {
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", 1001 + i + 9 * j, 5.0 * i, 5.0 * j, 0.0);
      plate += line;
      if (i == 0 || i == 8 || j == 0 || j == 4) edge.push_back(1001 + i + 9 * j);
    }
  plate += "*ELEMENT_SHELL\n";
  std::string shell_set = "*SET_SHELL_LIST\n" + card({"3"}), segment_set = "*SET_SEGMENT\n" + card({"3"});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i) {
      const int n = 1001 + i + 9 * j;
      shell_set += card({integer(1001 + i + 8 * j)});  // one id a line
      segment_set += card({integer(n), integer(n + 1), integer(n + 10), integer(n + 9)});
      const int part = (i == 1 || i == 2) && (j == 1 || j == 2) ? 2 : 3;
      std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 1001 + i + 8 * j, part, n, n + 1, n + 10,
                    n + 9);
      plate += line;
    }
  std::vector<int64_t> projectiles = a.nodes_where([](int, int, int) { return true; });
  for (int64_t id : b.nodes_where([](int, int, int) { return true; })) projectiles.push_back(id);
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*CONTROL_TIMESTEP\n" +
      card({"0.0", "0.6"}) + a.cards() + b.cards() + plate + elastic_part_cards(7.85e-6, 210.0, 0.3) +
      "*PART\nprojectile B\n" + card({"4", "1", "1"}) + "*PART\neroding shells\n" + card({"2", "2", "2"}) +
      "*PART\nelastic shells\n" + card({"3", "2", "3"}) + "*SECTION_SHELL\n" +
      card({"2", "2", "0.833333", "2"}) + card({"1.0"}) + "*MAT_PIECEWISE_LINEAR_PLASTICITY\n" +
      card({"2", "2.7e-6", "70.0", "0.3", "0.02", "0.0", number(failure_strain)}) + "*MAT_ELASTIC\n" +
      card({"3", "2.7e-6", "70.0", "0.3"}) + "*SET_PART_LIST\n" + card({"1"}) + card({"1", "4"}) +
      "*SET_PART_LIST\n" + card({"2"}) + card({"2", "3"}) + node_set_cards(1, projectiles) +
      "*INITIAL_VELOCITY\n" + card({"1"}) + card({"0", "0", number(-speed)}) + node_set_cards(2, edge) +
      "*BOUNDARY_SPC_SET\n" + card({"2", "0", "1", "1", "1", "1", "1", "1"}) +
      (master == PlateMaster::shell_set ? shell_set : "") +
      (master == PlateMaster::segment_set ? segment_set : "") + "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" +
      card({"1"}) +
      card({"1", master == PlateMaster::part_set ? "2" : "3", "2",
            master == PlateMaster::part_set ? "2" : (master == PlateMaster::shell_set ? "1" : "0")}) +
      card({"0"}) + card({"1"}) + "*END\n";
  auto run = prepare_run(deck);
  const auto index = [&](int64_t id) { return static_cast<size_t>(run.model->nodes.index_of_id.at(id)); };
  const size_t a_bottom = index(a.node_id(1, 1, 0)), b_bottom = index(b.node_id(1, 1, 0));
  const size_t under_b = index(1001 + 6 + 9 * 2);  // the plate node at (30, 10)
  const auto momentum = [&](const BoxMesh& mesh) {
    double sum = 0.0;
    for (int64_t id : mesh.nodes_where([](int, int, int) { return true; }))
      sum += run.solver->nodal_mass()[index(id)] * run.solver->velocities()[2][index(id)];
    return sum;
  };
  const double a_start = momentum(a), b_start = momentum(b);
  ShellPlateErosion result;
  size_t eroded_before = 0;
  double a_at_erosion = 0.0;
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    const auto& z = run.solver->positions()[2];
    result.b_closest = std::min(result.b_closest, z[b_bottom] - z[under_b]);
    if (run.solver->erosions().size() > eroded_before)
      a_at_erosion = 0.0;  // an erosion this cycle: measure from the next one
    else if (a_at_erosion == 0.0 && eroded_before > 0)
      a_at_erosion = momentum(a);
    eroded_before = run.solver->erosions().size();
  }
  result.a_after_erosion = a_at_erosion != 0.0 ? momentum(a) / a_at_erosion : 0.0;
  result.a_bottom = run.solver->positions()[2][a_bottom];
  result.a_speed = momentum(a) / a_start;
  result.b_momentum = momentum(b) / b_start;
  result.eroded = run.solver->erosions().size();
  std::printf(
      "projectiles on a shell plate (%s, FAIL %.3g): %zu shells eroded; A: bottom at z = %.2f mm, momentum "
      "%.2f of the initial, %.6f of that after the erosion; B: momentum %.2f of the initial, closest %.3f mm "
      "over the plate\n",
      master == PlateMaster::part_set    ? "master a part set"
      : master == PlateMaster::shell_set ? "master a shell set"
                                         : "master a segment set",
      failure_strain, result.eroded, result.a_bottom, result.a_speed, result.a_after_erosion,
      result.b_momentum, result.b_closest);
  return result;
}

// The four shells under A fail and leave the master side; A goes on through the hole, which is
// 2 mm wider than A on every side, touched by nothing: its momentum from the cycle after the last
// erosion to the end is unchanged (only contact forces act on it; 1e-6 relative for round-off),
// and its bottom ends 5 mm below the plate (it moves on at 0.42 of its speed, 12.6 mm/ms, after
// straining the shells to FAIL = 5 % plastic strain at both points through the thickness). When the deleted
// shells stayed on the surface (checked by leaving them there), A bounced back: bottom at z = +4.3 mm,
// momentum -0.23 of the initial. B, over the elastic shells, which stay, bounces back (the momentum turns)
// without reaching the plate's mid-surface under it. The same with the plate given as a shell set (MSTYP 1)
// or as a segment set of its shells' nodes (MSTYP 0): those sides are rebuilt too (the segment set's
// without the segments taken from the deleted shells; before, they stayed and A bounced back).
TEST(PenaltyContact, ErodedShellsLeaveTheSurfaceAndTheOthersStillPush) {
  for (const PlateMaster master : {PlateMaster::part_set, PlateMaster::shell_set, PlateMaster::segment_set}) {
    const ShellPlateErosion eroding = projectiles_on_eroding_shells(0.05, master);
    EXPECT_EQ(eroding.eroded, 4u);  // the four shells under A, none of the elastic ones
    EXPECT_LT(eroding.a_bottom, -5.0);
    EXPECT_GT(eroding.a_speed, 0.0);
    EXPECT_NEAR(eroding.a_after_erosion, 1.0, 1e-6);
    EXPECT_LT(eroding.b_momentum, 0.0);
    EXPECT_GT(eroding.b_closest, 0.0);
  }
}

// Erosion rebuilds only the interfaces whose parts lost elements (contact_erosion.cpp): a
// rebuild renumbers the segments and forgets the shell sides held per pair (shell_sides.hpp).
// Interface 1: a block (part 1, 10 x 10 x 5 mm, 2 x 2 x 1 hexahedra) is moved by a prescribed
// displacement from 0.5 mm above the contact surface of a held shell plate (part 2, 20 x 20 mm,
// 4 x 4 shells, t = 2 mm: offset 1 mm) to 0.3 mm past its mid-surface (by t = 1 ms, then held):
// inside the contact band, where the side its bottom nodes came from (above) holds, so the plate
// pushes the block up. Interface 2, 40 mm away: the block against a *MAT_NULL hexahedron (part 3,
// CEROD 0.98), which a prescribed displacement of its top compresses from t = 1.2 ms: it erodes
// (V/V0 < 0.98) at about 1.25 ms and interface 2 is rebuilt. Interface 1 must keep its held
// side: the plate goes on pushing the block up (+z) to the end. Had interface 1 been rebuilt too
// (checked by rebuilding every interface), its bottom nodes would take the geometric side, below
// the mid-surface, and be pulled down (slave fz < 0) from the erosion on. Measured: the smallest
// slave fz after the erosion is +0.975 kN; with every interface rebuilt, -0.525 kN.
TEST(PenaltyContact, ErosionElsewhereKeepsTheShellSidesOfAnInterfaceItDoesNotTouch) {
  const double end_time = 1.6;
  BoxMesh block, eroding;
  block.nx = block.ny = 2;
  block.size = {10.0, 10.0, 5.0};
  block.origin = {5.0, 5.0, 1.5};
  eroding.size = {5.0, 5.0, 5.0};
  eroding.origin = {60.0, 0.0, 0.0};
  eroding.first_node = 201;
  eroding.first_element = 201;
  eroding.part = 3;
  std::string plate = "*NODE\n";
  char line[160];
  std::vector<int64_t> plate_nodes;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", 1001 + i + 5 * j, 5.0 * i, 5.0 * j, 0.0);
      plate += line;
      plate_nodes.push_back(1001 + i + 5 * j);
    }
  plate += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int n = 1001 + i + 5 * j;
      std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 1001 + i + 4 * j, 2, n, n + 1, n + 6, n + 5);
      plate += line;
    }
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*DATABASE_GLSTAT\n" + card({"0.01"}) +
      block.cards() + eroding.cards() + plate + elastic_part_cards(1e-6, 0.2, 0.3) + "*PART\nplate\n" +
      card({"2", "2", "2"}) + "*SECTION_SHELL\n" + card({"2", "2", "0.833333", "2"}) + card({"2.0"}) +
      "*MAT_ELASTIC\n" + card({"2", "1e-5", "2.0", "0.3"}) + "*PART\neroding\n" + card({"3", "1", "3"}) +
      "*MAT_NULL\n" + card({"3", "1e-6", "0", "0", "0", "0.98", "1.0", "0.3"}) +
      node_set_cards(2, plate_nodes) +
      node_set_cards(3, eroding.nodes_where([](int, int, int k) { return k == 0; })) + "*BOUNDARY_SPC_SET\n" +
      card({"2", "0", "1", "1", "1", "1", "1", "1"}) + card({"3", "0", "1", "1", "1"}) +
      node_set_cards(1, block.nodes_where([](int, int, int) { return true; })) +
      node_set_cards(4, eroding.nodes_where([](int, int, int k) { return k == 1; })) +
      curve_cards(1, {{0.0, 0.0}, {1.0, -1.8}, {100.0, -1.8}}) +
      curve_cards(2, {{0.0, 0.0}, {1.2, 0.0}, {1.5, -0.5}, {100.0, -0.5}}) +
      "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + card({"1", "3", "2", "1", "1.0"}) +
      card({"4", "3", "2", "2", "1.0"}) + "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) +
      card({"1", "2", "3", "3"}) + card({"0"}) + card({"1"}) + "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" +
      card({"2"}) + card({"1", "3", "3", "3"}) + card({"0"}) + card({"1"}) + "*END\n";
  TemporaryFolder folder("erosion_selectivity");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  ASSERT_EQ(run.solver->erosions().size(), 1u);
  const double erosion_time = run.solver->erosions()[0].time;
  EXPECT_GT(erosion_time, 1.0);  // once the block is past the mid-surface
  EXPECT_LT(erosion_time, end_time - 0.2);
  const auto history = read_csv(folder / "histories" / "contact_1.csv");
  double smallest_after = 1e30;
  size_t rows_after = 0;
  for (size_t row = 0; row < history.rows(); ++row)
    if (history["t"][row] > erosion_time) {
      smallest_after = std::min(smallest_after, history["slave_fz"][row]);
      ++rows_after;
    }
  std::printf(
      "erosion at t = %.3f ms elsewhere: interface 1's smallest slave fz after it %.3g kN (%zu rows)\n",
      erosion_time, smallest_after, rows_after);
  EXPECT_GT(rows_after, 10u);
  EXPECT_GT(smallest_after, 0.0);  // pushed up all along
}

TEST(PenaltyContact, UnsupportedFieldsAreRefusedByName) {
  BoxMesh a, b;
  b.first_node = 101;
  b.first_element = 101;
  b.part = 2;
  b.origin = {1.5, 0.0, 0.0};
  const std::string head = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({"1.0"}) + a.cards() + b.cards() +
                           two_part_cards(1e-6, 0.01, 0.3);
  auto message = [&](const std::string& contact) {
    try {
      prepare_run(head + contact + "*END\n");
    } catch (const talus::InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string thickness = message(contact_cards("NODES_TO_SURFACE", 0.0, 0.0, card({"1", "1", "0.5"})));
  EXPECT_NE(thickness.find("SST"), std::string::npos) << thickness;
  EXPECT_NE(thickness.find("test.k:"), std::string::npos) << thickness;
  const std::string undefined_shell_set = message("*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n" +
                                                  card({"1", "2", "1", "3"}) + card({"0"}) + card({"1"}));
  EXPECT_NE(undefined_shell_set.find("SSTYP"), std::string::npos) << undefined_shell_set;
  // MST on a segment set of solid faces (b's bottom face) is refused as on a part; before, it was
  // taken and left unused.
  const std::string face = "*SET_SEGMENT\n" + card({"5"}) +
                           card({integer(b.node_id(0, 0, 0)), integer(b.node_id(0, 1, 0)),
                                 integer(b.node_id(1, 1, 0)), integer(b.node_id(1, 0, 0))});
  const std::string face_thickness =
      message(face + "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n" + card({"1", "5", "3", "0"}) + card({"0"}) +
              card({"1", "1", "0", "0.5"}));
  EXPECT_NE(face_thickness.find("MST (a contact thickness) is applied to shell segments only"),
            std::string::npos)
      << face_thickness;
  EXPECT_NE(face_thickness.find("has faces of solids"), std::string::npos) << face_thickness;
  EXPECT_NE(face_thickness.find("test.k:"), std::string::npos) << face_thickness;
  const std::string soft = message(contact_cards("NODES_TO_SURFACE", 0.0, 0.0) + card({"2"}));
  EXPECT_NE(soft.find("SOFT"), std::string::npos) << soft;
  const std::string penmax =
      message(contact_cards("NODES_TO_SURFACE", 0.0, 0.0) + card({"1"}) + card({"0.5"}));
  EXPECT_NE(penmax.find("PENMAX"), std::string::npos) << penmax;
}

// SSID/MSID in an *INCLUDE_TRANSFORM take the offset of what they name: IDPOFF for a part
// (SSTYP/MSTYP 3), IDSOFF for a set. The include holds two blocks (parts 1 and 2, node set 3 of
// block a's nodes) and a contact of node set 3 (SSTYP 4) on part 2 (MSTYP 3); IDPOFF 20, IDSOFF 50:
// the sides are node set 53 and part 22. Before, MSID became 52 too (no such part: refused).
TEST(PenaltyContact, IncludeTransformShiftsAPartSideByIdpoffAndASetSideByIdsoff) {
  BoxMesh a, b;
  b.first_node = 101;
  b.first_element = 101;
  b.part = 2;
  b.origin = {1.5, 0.0, 0.0};
  TemporaryFolder folder("contact_include_transform");
  write_text(folder.path() / "bodies.k",
             a.cards() + b.cards() + two_part_cards(1e-6, 0.01, 0.3) +
                 node_set_cards(3, a.nodes_where([](int, int, int) { return true; })) +
                 "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n" + card({"3", "2", "4", "3"}) + card({"0"}) +
                 card({"1"}));
  std::string main_deck = "*KEYWORD\n*CONTROL_TERMINATION\n";
  main_deck += card({"1.0"});
  main_deck += "*INCLUDE_TRANSFORM\nbodies.k\n";
  main_deck += card({"0", "0", "20", "0", "50"}) + card({"0"}) + card({"1.0", "1.0", "1.0"}) + card({"0"});
  main_deck += "*END\n";
  const std::filesystem::path main_file = folder.path() / "main.k";
  write_text(main_file, main_deck);
  const auto registry = builtin_registry();
  const talus::Model model =
      talus::build_model(talus::read_deck_file(main_file, {}), *registry, main_file.string());
  ASSERT_EQ(model.contacts.size(), 1u);
  EXPECT_EQ(model.contacts[0].slave_id, 53);   // node set 3 + IDSOFF
  EXPECT_EQ(model.contacts[0].master_id, 22);  // part 2 + IDPOFF
  EXPECT_TRUE(model.parts.count(22));
  talus::Solver solver(model, *registry, talus::RunOptions{});  // builds the sides: both found
  EXPECT_EQ(solver.run().termination, "normal");
}

}  // namespace
