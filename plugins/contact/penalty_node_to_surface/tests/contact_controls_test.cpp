// Requirements (contact issue, items 1 and 2): *CONTROL_CONTACT SLSFAC scales every penalty,
// initial penetrations are pushed out or (IGNORE = 1) taken as the reference, the _MPP cards are
// read, and a *SET_SEGMENT can be a contact side.
//
// The measure: a 10 x 10 x 5 mm block of cubic 5 mm elements resting on a fixed base of the same
// elements, under gravity, with VDC 20 % to let it settle. At rest, the penalty springs of its 9
// bottom nodes carry its weight: sum_i k delta_i = W, so the mean penetration is
// W / (9 k), with k = SLSFAC K A^2 / V = SLSFAC K h for a cube's face (both sides alike, so the
// smaller of the two is that too), whatever the share of each node.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace talus::testing;

constexpr double gravity = 9.81e-3;  // mm/ms^2
constexpr double density = 1e-6, youngs_modulus = 0.01, poisson_ratio = 0.3, element = 5.0;

struct Blocks {
  BoxMesh block, base;
  Blocks(double start_height) {
    block.nx = block.ny = 2;
    block.size = {10.0, 10.0, 5.0};
    block.origin = {5.0, 5.0, start_height};
    base.nx = base.ny = 4;
    base.size = {20.0, 20.0, 5.0};
    base.origin = {0.0, 0.0, -5.0};
    base.part = 2;
    base.first_node = 1001;
    base.first_element = 1001;
  }
  std::string cards() const {
    return block.cards() + base.cards() + elastic_part_cards(density, youngs_modulus, poisson_ratio) +
           "*PART\nbase\n" + card({"2", "1", "1"}) +
           node_set_cards(2, base.nodes_where([](int, int, int) { return true; })) + "*BOUNDARY_SPC_SET\n" +
           card({"2", "0", "1", "1", "1"});
  }
  /// *SET_SEGMENT 7: the base's top faces, counter-clockwise seen from above (or clockwise, each
  /// face's list starting from a different corner).
  std::string top_segment_set(bool clockwise = false) const {
    std::string text = "*SET_SEGMENT\n" + card({"7"});
    for (int j = 0; j < base.ny; ++j)
      for (int i = 0; i < base.nx; ++i) {
        std::vector<std::string> corners{integer(base.node_id(i, j, 1)), integer(base.node_id(i + 1, j, 1)),
                                         integer(base.node_id(i + 1, j + 1, 1)),
                                         integer(base.node_id(i, j + 1, 1))};
        if (clockwise) {
          std::reverse(corners.begin(), corners.end());
          std::rotate(corners.begin(), corners.begin() + (i + j) % 4, corners.end());
        }
        text += card(corners);
      }
    return text;
  }
};

/// Runs the deck; returns the mean z displacement (from where the deck put them, before any
/// initial penetration was removed) and z velocity of the block's bottom nodes at the end.
std::pair<double, double> run_block(const Blocks& blocks, const std::string& cards, double end_time) {
  // TSSFAC 0.6: the one-element-thick block has the breathing mode of an isolated one-point hex,
  // stable only below 0.73 h / c.
  talus::RunOptions options;
  TemporaryFolder folder("contact_controls");
  options.output_directory = folder.path();
  auto run = prepare_run("*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) +
                             "*CONTROL_TIMESTEP\n" + card({"0.0", "0.6"}) + blocks.cards() + cards + "*END\n",
                         options);
  const auto summary = run.solver->run();

  EXPECT_EQ(summary.termination, "normal") << summary.reason;
  double displacement = 0.0, velocity = 0.0;
  const auto ids = blocks.block.nodes_where([](int, int, int k) { return k == 0; });  // the bottom
  const auto n = static_cast<double>(ids.size());
  for (int64_t id : ids) {
    const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    displacement += (run.solver->positions()[2][k] - blocks.block.origin[2]) / n;
    velocity += run.solver->velocities()[2][k] / n;
  }
  return {displacement, velocity};
}

const std::string gravity_cards =
    curve_cards(1, {{0.0, 1.0}, {1e4, 1.0}}) + "*LOAD_BODY_Z\n" + card({"1", number(gravity)});

/// NODES_TO_SURFACE (optionally _MPP with its cards) of the block on the base's part or on a
/// segment set, VDC 20 %.
std::string contact(int master_type = 3, const std::string& mpp_cards = "") {
  return std::string("*CONTACT_AUTOMATIC_NODES_TO_SURFACE") + (mpp_cards.empty() ? "" : "_MPP") + "_ID\n" +
         card({"1"}) + mpp_cards + card({"1", master_type == 0 ? "7" : "2", "3", integer(master_type)}) +
         card({"0", "0", "0", "0", "20"}) + card({"1"});
}

double expected_penetration(double penalty_scale) {
  const double bulk_modulus = youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio));
  const double weight = density * 10.0 * 10.0 * 5.0 * gravity;
  return weight / (9.0 * penalty_scale * bulk_modulus * element);
}

TEST(ContactControls, SlsfacOfControlContactScalesThePenalty) {
  const Blocks blocks(0.0);
  const double end_time = 15.0;  // ~20 periods of the block on its springs, 2 pi sqrt(M / 9k)
  const double standard = -run_block(blocks, gravity_cards + contact(), end_time).first;
  const double scaled =
      -run_block(blocks, gravity_cards + contact() + "*CONTROL_CONTACT\n" + card({"0.03"}), end_time).first;
  std::printf("resting block: penetration %.5g mm (W / 9k %.5g), with SLSFAC 0.03 %.5g mm (%.5g)\n", standard,
              expected_penetration(0.1), scaled, expected_penetration(0.03));
  // Static balance of the weight on the springs: 2 % for what is left of the settling (VDC 20 %
  // of critical over ~20 periods).
  EXPECT_NEAR(standard, expected_penetration(0.1), 0.02 * expected_penetration(0.1));
  EXPECT_NEAR(scaled, expected_penetration(0.03), 0.02 * expected_penetration(0.03));
}

TEST(ContactControls, SegmentSetAsMasterSideCarriesTheBlock) {
  const Blocks blocks(0.0);
  const double sunk = -run_block(blocks, gravity_cards + blocks.top_segment_set() + contact(0), 15.0).first;
  std::printf("resting block on a *SET_SEGMENT: penetration %.5g mm (W / 9k %.5g)\n", sunk,
              expected_penetration(0.1));
  EXPECT_NEAR(sunk, expected_penetration(0.1), 0.02 * expected_penetration(0.1));
}

// SST of a node-set slave side (SSTYP 4) applies to the nodes on shells only (LS-DYNA's SST is for
// shell contact): the block's bottom nodes, on no shell, given as node set 3 with SST = 4 mm, rest
// on the base's face as with no SST, with the penetration W / 9k of the test above (its 2 %
// settling bound). Before, each node got SST / 2 = 2 mm and the block was held (thrown) 2 mm up.
TEST(ContactControls, SstOfANodeSetSlaveIsForItsShellNodesOnly) {
  const Blocks blocks(0.0);
  const std::string cards =
      gravity_cards + node_set_cards(3, blocks.block.nodes_where([](int, int, int k) { return k == 0; })) +
      "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) + card({"3", "2", "4", "3"}) +
      card({"0", "0", "0", "0", "20"}) + card({"1", "1", "4.0"});
  const double sunk = -run_block(blocks, cards, 15.0).first;
  std::printf("resting block's nodes as a node set with SST 4 mm: penetration %.5g mm (W / 9k %.5g)\n", sunk,
              expected_penetration(0.1));
  EXPECT_NEAR(sunk, expected_penetration(0.1), 0.02 * expected_penetration(0.1));
}

// Shell segment stiffness (docs/domain.md): k = SLSFAC SFM K A / (max diagonal). The block rests,
// from t = 0 touching, on a fixed plate of 4 x 4 shells (5 mm, t = 2 mm, the block's material)
// whose contact surface is t/2 = 1 mm above its mid-surface z = 0; the slave side is the node
// set of the block's bottom nodes (SSTYP 4), which carries no stiffness of its own, so each of
// the 9 springs is the shell's, 0.1 K 25 / (5 sqrt 2), and the mean penetration is W / (9 k).
TEST(ContactControls, ShellSegmentPenaltyIsSlsfacKAOverTheMaxDiagonal) {
  Blocks blocks(1.0);
  std::string plate = "*NODE\n";
  char line[160];
  std::vector<int64_t> plate_nodes;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", 2001 + i + 5 * j, 5.0 * i, 5.0 * j, 0.0);
      plate += line;
      plate_nodes.push_back(2001 + i + 5 * j);
    }
  plate += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int n = 2001 + i + 5 * j;
      std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 2001 + i + 4 * j, 2, n, n + 1, n + 6, n + 5);
      plate += line;
    }
  const std::string cards =
      blocks.block.cards() + plate + elastic_part_cards(density, youngs_modulus, poisson_ratio) +
      "*PART\nplate\n" + card({"2", "2", "1"}) + "*SECTION_SHELL\n" + card({"2", "2", "0.833333", "2"}) +
      card({"2.0"}) + node_set_cards(2, plate_nodes) + "*BOUNDARY_SPC_SET\n" +
      card({"2", "0", "1", "1", "1", "1", "1", "1"}) +
      node_set_cards(3, blocks.block.nodes_where([](int, int, int k) { return k == 0; })) + gravity_cards +
      "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) + card({"3", "2", "4", "3"}) +
      card({"0", "0", "0", "0", "20"}) + card({"1"});
  talus::RunOptions options;
  TemporaryFolder folder("contact_shell_penalty");
  options.output_directory = folder.path();
  auto run = prepare_run("*KEYWORD\n*CONTROL_TERMINATION\n" + card({"15.0"}) + "*CONTROL_TIMESTEP\n" +
                             card({"0.0", "0.6"}) + cards + "*END\n",
                         options);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  double sunk = 0.0;
  const auto ids = blocks.block.nodes_where([](int, int, int k) { return k == 0; });
  for (int64_t id : ids) {
    const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    sunk -=
        (run.solver->positions()[2][k] - run.model->nodes.reference[2][k]) / static_cast<double>(ids.size());
  }
  const double bulk_modulus = youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio));
  const double stiffness = 0.1 * bulk_modulus * 25.0 / (5.0 * std::sqrt(2.0));
  const double expected = density * 10.0 * 10.0 * 5.0 * gravity / (9.0 * stiffness);
  std::printf("resting block on shells: penetration %.5g mm (W / 9k %.5g)\n", sunk, expected);
  EXPECT_NEAR(sunk, expected, 0.02 * expected);  // the settling bound of the solid base above
}

TEST(ContactControls, ClockwiseSegmentSetIsTurnedOutOfItsElements) {
  // The same faces listed clockwise seen from above (normals into the base as listed): each is
  // a face of one base element, so the side turns it to face out of that element, and the block
  // rests as on the counter-clockwise list. Taken as listed, the block would start behind every
  // segment: the normals point into the base, the penalty would push the block down and it
  // would fall through.
  const Blocks blocks(0.0);
  const double sunk =
      -run_block(blocks, gravity_cards + blocks.top_segment_set(true) + contact(0), 15.0).first;
  std::printf("resting block on a clockwise *SET_SEGMENT: penetration %.5g mm (W / 9k %.5g)\n", sunk,
              expected_penetration(0.1));
  EXPECT_NEAR(sunk, expected_penetration(0.1), 0.02 * expected_penetration(0.1));
}

TEST(ContactControls, InitialPenetrationRemovedOrTakenAsTheReference) {
  // The block starts 0.2 mm inside the base, without gravity, sliding along x at 1 mm/ms (the
  // run's energy must not start from zero: the solver's growth guard compares with it).
  const Blocks blocks(-0.2);
  const std::string sliding =
      node_set_cards(1, blocks.block.nodes_where([](int, int, int) { return true; })) +
      "*INITIAL_VELOCITY\n" + card({"1"}) + card({"1.0"});
  const auto removed = run_block(blocks, sliding + contact(), 1.0);
  const auto kept = run_block(
      blocks,
      sliding + contact() + "*CONTROL_CONTACT\n" + card({"0.1"}) + card({"0"}) + card({"0"}) + card({"1"}),
      1.0);
  // IGNORE = 1 on the _MPP card, with an MPP card 2 (its line starts with '&').
  const auto kept_mpp = run_block(blocks, sliding + contact(3, card({"1", "200"}) + "&         1\n"), 1.0);
  // IGNORE = 0 on the _MPP card defers to *CONTROL_CONTACT IGNORE = 1 (LS-DYNA: 0 takes the
  // control card's value), so the start is kept as the reference there too.
  const auto deferred = run_block(blocks,
                                  sliding + contact(3, card({"0", "200"})) + "*CONTROL_CONTACT\n" +
                                      card({"0.1"}) + card({"0"}) + card({"0"}) + card({"1"}),
                                  1.0);
  std::printf(
      "initial penetration 0.2 mm: removed, moved %.6g mm (z velocity %.3g mm/ms); kept: moved %.3g mm, "
      "%.3g mm (MPP), %.3g mm (MPP IGNORE 0 under *CONTROL_CONTACT IGNORE 1)\n",
      removed.first, removed.second, kept.first, kept_mpp.first, deferred.first);
  // IGNORE = 0: the bottom nodes are moved onto the base's face before the run (by the 0.2 mm,
  // to round-off), so the block starts touching and nothing pushes it: no vertical velocity (to
  // round-off of the gap, 1e-12 mm of spring at most). Pushed out by the penalty instead, as
  // before, the block left upwards at about 1 mm/ms, 1.29 mm up after 1 ms.
  EXPECT_NEAR(removed.first, 0.2, 1e-9);
  EXPECT_NEAR(removed.second, 0.0, 1e-6);
  // IGNORE = 1: the start is the reference, so no force acts and nothing moves (exactly: the
  // penalty acts beyond the initial depth only).
  EXPECT_EQ(kept.first, 0.0);
  EXPECT_EQ(kept_mpp.first, 0.0);
  EXPECT_EQ(deferred.first, 0.0);
}

TEST(ContactControls, UnsupportedControlContactFieldIsRefusedByName) {
  const Blocks blocks(0.0);
  try {
    run_block(blocks, contact() + "*CONTROL_CONTACT\n" + card({"0.1", "1"}), 0.1);
    FAIL() << "RWPNAL = 1 was accepted";
  } catch (const talus::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("RWPNAL"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("test.k:"), std::string::npos) << error.what();
  }
}

/// A fixed plate of nx x ny shells of a x b mm (t = 2 mm, so the contact surface is 1 mm off its
/// mid-surface z = 0 on either side), nodes from 2001, part 2, and point masses (nodes 1, 2, ...
/// at `probes`, 0.1 g each, on no element) as the node-set slave side 3 of a nodes-to-surface
/// contact; `extra` adds cards.
std::string plate_and_probes_deck(int nx, int ny, double a, double b,
                                  const std::vector<std::array<double, 3>>& probes, double end_time,
                                  const std::string& extra) {
  std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*NODE\n";
  char line[160];
  std::vector<int64_t> plate_nodes, probe_nodes;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int id = 2001 + i + (nx + 1) * j;
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", id, a * i, b * j, 0.0);
      deck += line;
      plate_nodes.push_back(id);
    }
  for (size_t p = 0; p < probes.size(); ++p) {
    std::snprintf(line, sizeof(line), "%8zu%16.9g%16.9g%16.9g\n", p + 1, probes[p][0], probes[p][1],
                  probes[p][2]);
    deck += line;
    probe_nodes.push_back(static_cast<int64_t>(p + 1));
  }
  deck += "*ELEMENT_SHELL\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n = 2001 + i + (nx + 1) * j;
      std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 2001 + i + nx * j, 2, n, n + 1, n + nx + 2,
                    n + nx + 1);
      deck += line;
    }
  deck += "*ELEMENT_MASS\n";
  for (size_t p = 0; p < probes.size(); ++p) {
    std::snprintf(line, sizeof(line), "%8zu%8zu%16.9e%8d\n", p + 1, p + 1, 1e-4, 0);
    deck += line;
  }
  deck += "*PART\nplate\n" + card({"2", "2", "1"}) + "*SECTION_SHELL\n" + card({"2", "2", "0.833333", "2"}) +
          card({"2.0"}) + "*MAT_ELASTIC\n" + card({"1", number(density), "2.0", "0.3"}) +
          node_set_cards(2, plate_nodes) + "*BOUNDARY_SPC_SET\n" +
          card({"2", "0", "1", "1", "1", "1", "1", "1"}) + node_set_cards(3, probe_nodes) +
          "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) + card({"3", "2", "4", "3"}) +
          card({"0.0"}) + card({"1.0"}) + extra + "*END\n";
  return deck;
}

// The contact surface of a shell reaches round its edges by the offsets, measured across each
// edge (shell_sides.hpp): exact for a stretched segment too. One fixed 2 x 8 mm shell (offsets
// 1 mm: the plate's half thickness, the probes have none); probes fall at 1 mm/ms from 0.5 mm
// above its contact surface, beside its edges: 0.75 mm past a long edge and 0.75 mm past a short
// edge (inside the reach: caught, they bounce back up), 1.5 mm past either (outside: they fall
// past the plate's plane). With the reach of a square of the same area (2 offsets / sqrt(A) in
// xi and eta, the former rule), the probe 0.75 mm past the long edge fell through (reach 0.5 mm
// there) and the one 1.5 mm past the short edge was caught (reach 2 mm there). (Past the long
// edge the reach is capped at 0.99 mm, half the 2 mm span: the 1.5 mm probe is outside either
// way, but was caught before the cap, its projection stopped at xi = 2 by the SDK.)
TEST(ContactControls, ShellEdgeReachIsTheOffsetsAcrossEachEdgeOfAStretchedSegment) {
  const std::vector<std::array<double, 3>> probes{
      {2.75, 4.0, 1.5}, {1.0, 8.75, 1.5}, {3.5, 4.0, 1.5}, {1.0, 9.5, 1.5}};
  TemporaryFolder folder("contact_shell_edge_reach");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(plate_and_probes_deck(1, 1, 2.0, 8.0, probes, 3.0,
                                               node_set_cards(4, {1, 2, 3, 4}) + "*INITIAL_VELOCITY\n" +
                                                   card({"4"}) + card({"0.0", "0.0", "-1.0"})),
                         options);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  std::vector<double> final_height;
  for (int64_t id = 1; id <= 4; ++id)
    final_height.push_back(
        run.solver->positions()[2][static_cast<size_t>(run.model->nodes.index_of_id.at(id))]);
  std::printf(
      "probes beside a 2 x 8 mm shell, final heights: %.3f %.3f (0.75 mm past an edge), %.3f %.3f "
      "(1.5 mm past)\n",
      final_height[0], final_height[1], final_height[2], final_height[3]);
  // Caught at 0.5 ms, they bounce back elastically: about 1 + 2.5 mm up at 3 ms; free ones fall
  // to 1.5 - 3 = -1.5 mm. The bounds sit halfway, far from either.
  EXPECT_GT(final_height[0], 2.0);
  EXPECT_GT(final_height[1], 2.0);
  EXPECT_LT(final_height[2], -1.0);
  EXPECT_LT(final_height[3], -1.0);
}

// A pair's held side (shell_sides.hpp) is forgotten when the pair stops being a candidate. The
// probe starts 0.5 mm above the mid-surface of a fixed 2 x 2 plate of 5 mm shells (inside the
// 1 mm band: held above, pushed up), is driven off the plate 12.5 mm past its edge (beyond the
// search margin, half the largest segment plus twice the thickest offset, 2.5 + 2 mm), down to 0.5 mm below
// the mid-surface, and back under the plate: it comes back into the band from below, so it must be pushed
// down. A held side kept from before (the former behaviour) pushed it up, through the plate, by 1.5 mm of
// penetration.
TEST(ContactControls, HeldShellSideIsForgottenWhenThePairStopsBeingACandidate) {
  const std::string motion = curve_cards(11, {{0.0, 0.0}, {1.0, 20.0}, {2.0, 20.0}, {3.0, 0.0}, {4.0, 0.0}}) +
                             curve_cards(12, {{0.0, 0.0}, {1.0, 0.0}, {2.0, -1.0}, {4.0, -1.0}}) +
                             "*BOUNDARY_PRESCRIBED_MOTION_NODE\n" + card({"1", "1", "2", "11"}) +
                             card({"1", "3", "2", "12"}) + "*BOUNDARY_SPC_NODE\n" +
                             card({"1", "0", "0", "1", "0"});
  TemporaryFolder folder("contact_shell_held_side");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(plate_and_probes_deck(2, 2, 5.0, 5.0, {{2.5, 2.5, 0.5}}, 4.0, motion), options);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  const auto history = read_csv(folder / "histories" / "contact_1.csv");
  double start_force = 0.0, end_force = 0.0;
  for (size_t row = 0; row < history.rows(); ++row) {
    const double t = history["t"][row];
    if (t > 0.0 && t < 0.2) start_force = std::max(start_force, history["slave_fz"][row]);
    if (t > 3.2) {
      end_force = std::min(end_force, history["slave_fz"][row]);
      EXPECT_LE(history["slave_fz"][row], 0.0) << "pushed up through the plate at t = " << t;
    }
  }
  std::printf("probe in the band above, then below: slave fz %.4g kN at the start, %.4g kN at the end\n",
              start_force, end_force);
  EXPECT_GT(start_force, 0.0);  // pushed up out of the band at the start
  EXPECT_LT(end_force, 0.0);    // and down at the end
}

}  // namespace
