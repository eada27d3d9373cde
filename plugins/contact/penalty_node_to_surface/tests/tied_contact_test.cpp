// Requirement (contact issue, build item 4): tied contact joins meshes without shared nodes.
//
// The bar: two halves of a 10 x 10 mm elastic bar (nu = 0), each 50 mm long, meshed apart: the
// left half (part 1) with 2 x 2 elements across, the right half (part 2) with 3 x 3, so that the
// nodes of the joint x = 50 mm do not match. *CONTACT_TIED_SURFACE_TO_SURFACE ties the right
// half's surface nodes onto the left half's faces. The halves start moving apart, the left at -v
// and the right at +v: one-dimensional wave theory gives a tension wave from the joint, behind
// which the bar is at rest, so the joint pulls on each half with rho c v A until the wave reaches
// the free ends at L_half / c. The left half's momentum at t < L_half / c is -m v + rho c v A t.
// Without the tie, each half flies on with its momentum.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace talus::testing;

TEST(TiedContact, BarOfTwoNonMatchingHalvesCarriesTheTensionWave) {
  const double half = 50.0, width = 10.0, density = 1e-6, youngs_modulus = 0.2, speed = 0.5;
  const double wave_speed = std::sqrt(youngs_modulus / density);
  BoxMesh left, right;
  left.nx = 20;
  left.ny = left.nz = 2;
  left.size = {half, width, width};
  right.nx = 30;
  right.ny = right.nz = 3;
  right.size = {half, width, width};
  right.origin = {half, 0.0, 0.0};
  right.first_node = 10001;
  right.first_element = 10001;
  right.part = 2;
  const double end_time = 0.5 * half / wave_speed;
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + left.cards() + right.cards() +
      elastic_part_cards(density, youngs_modulus, 0.0) + "*PART\nright half\n" + card({"2", "1", "1"}) +
      node_set_cards(1, left.nodes_where([](int, int, int) { return true; })) +
      node_set_cards(2, right.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
      card({"1"}) + card({number(-speed)}) + "*INITIAL_VELOCITY\n" + card({"2"}) + card({number(speed)}) +
      "*CONTACT_TIED_SURFACE_TO_SURFACE_ID\n" + card({"1"}) + card({"2", "1", "3", "3"}) + card({"0"}) +
      card({"1"}) + "*END\n";
  auto run = prepare_run(deck);
  auto momentum_of = [&](const BoxMesh& mesh) {
    double sum = 0.0;
    for (int64_t id : mesh.nodes_where([](int, int, int) { return true; })) {
      const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
      sum += run.solver->nodal_mass()[k] * run.solver->velocities()[0][k];
    }
    return sum;
  };
  const double mass = density * half * width * width;
  double largest_total = 0.0;
  // Every joint node of the right half against the point of the left face it sits on (bilinear
  // over the left face's 5 mm cells): their x distance, which the tie must hold.
  auto drift = [&]() {
    std::vector<double> distances;
    const auto& x = run.solver->positions()[0];
    auto at = [&](const BoxMesh& mesh, int i, int j, int k) {
      return x[static_cast<size_t>(run.model->nodes.index_of_id.at(mesh.node_id(i, j, k)))];
    };
    for (int k = 0; k <= 3; ++k)
      for (int j = 0; j <= 3; ++j) {
        const double y = width * j / 3.0, z = width * k / 3.0;
        const int cy = std::min(static_cast<int>(y / 5.0), 1), cz = std::min(static_cast<int>(z / 5.0), 1);
        const double s = y / 5.0 - cy, t = z / 5.0 - cz;
        const double point = (1 - s) * (1 - t) * at(left, 20, cy, cz) +
                             s * (1 - t) * at(left, 20, cy + 1, cz) + s * t * at(left, 20, cy + 1, cz + 1) +
                             (1 - s) * t * at(left, 20, cy, cz + 1);
        distances.push_back(at(right, 0, j, k) - point);
      }
    return distances;
  };
  std::vector<double> first_distances;
  double largest_drift = 0.0;
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    const auto distances = drift();
    if (first_distances.empty()) first_distances = distances;
    for (size_t n = 0; n < distances.size(); ++n)
      largest_drift = std::max(largest_drift, std::fabs(distances[n] - first_distances[n]));
    largest_total = std::max(largest_total, std::fabs(momentum_of(left) + momentum_of(right)));
  }
  const double expected = -mass * speed + density * wave_speed * speed * width * width * end_time;
  std::printf(
      "tied bar: left half momentum %.5g (analytic %.5g), total momentum %.3g (of %.3g), "
      "drift of the joint nodes from their points after the first step %.3g mm\n",
      momentum_of(left), expected, largest_total, mass * speed, largest_drift);
  // Momentum: the tie moves forces and masses between nodes only: the total stays zero to
  // round-off (1e-9 of one half's momentum).
  EXPECT_LT(largest_total, 1e-9 * mass * speed);
  // The wave: halfway to the free ends the left half has lost half its momentum, -m v / 2; 3 %
  // for the spread of the front over a few elements (the bar-on-wall test's measure).
  EXPECT_NEAR(momentum_of(left), expected, 0.03 * mass * speed);
  // The joint stays shut: free halves would be 2 v t = 0.056 mm apart. The tie holds from the
  // first cycle's velocities on (that cycle joins the halves, which started apart in velocity, as
  // an inelastic impact), so each joint node keeps its distance from its point on the left face
  // after the first step, to round-off.
  EXPECT_LT(largest_drift, 1e-9);
}

}  // namespace

// Tie robustness: a rigid or held master, and the ties the core refuses. The "bone" is a
// 10 mm cube of 2 x 2 x 2 elements (part 1); the "flesh" a 5 x 10 x 5 mm block of 3 x 3 x 2
// elements on the bone's top, over its half x > 5 (part 2), tied by its whole surface onto the
// bone's.
namespace {

using namespace talus::testing;

constexpr double flesh_density = 1e-6, flesh_modulus = 0.01, bone_density = 2e-6;

struct BoneAndFlesh {
  BoxMesh bone, flesh;
  BoneAndFlesh() {
    bone.nx = bone.ny = bone.nz = 2;
    bone.size = {10.0, 10.0, 10.0};
    flesh.nx = flesh.ny = 3;
    flesh.nz = 2;
    flesh.size = {5.0, 10.0, 5.0};
    flesh.origin = {5.0, 0.0, 10.0};
    flesh.first_node = 1001;
    flesh.first_element = 1001;
    flesh.part = 2;
  }
  /// The meshes, the bone rigid (*MAT_RIGID) or elastic, the flesh elastic, the flesh moving up
  /// at `speed`.
  std::string cards(bool rigid_bone, double speed) const {
    std::string text = bone.cards() + flesh.cards();
    text += "*PART\nbone\n" + card({"1", "1", "1"}) + "*SECTION_SOLID\n" + card({"1", "1"});
    text += rigid_bone
                ? "*MAT_RIGID\n" + card({"1", number(bone_density), "10.0", "0.3"}) + card({"0", "0", "0"})
                : "*MAT_ELASTIC\n" + card({"1", number(bone_density), "10.0", "0.3"});
    text += "*PART\nflesh\n" + card({"2", "2", "2"}) + "*SECTION_SOLID\n" + card({"2", "1"}) +
            "*MAT_ELASTIC\n" + card({"2", number(flesh_density), number(flesh_modulus), "0.3"});
    text += node_set_cards(2, flesh.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
            card({"2"}) + card({"0", "0", number(speed)});
    return text;
  }
};

/// *CONTACT_TIED_SURFACE_TO_SURFACE_ID `id`: slave side `slave` onto master side `master` (parts,
/// or with the types given).
std::string tie_card(int id, const std::string& slave, const std::string& master,
                     const std::string& slave_type = "3", const std::string& master_type = "3") {
  return "*CONTACT_TIED_SURFACE_TO_SURFACE_ID\n" + card({integer(id)}) +
         card({slave, master, slave_type, master_type}) + card({"0"}) + card({"1"});
}

std::string deck(const std::string& body, double end_time) {
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + body + "*END\n";
}

TEST(TiedContact, FleshTiedOntoRigidBoneMovesTheBoneWithForceAndTorque) {
  const BoneAndFlesh model;
  const double speed = 0.5, end_time = 0.5;  // 10 transits of the flesh's wave (5 mm at 100 mm/ms)
  auto run = prepare_run(deck(model.cards(true, speed) + tie_card(1, "2", "1"), end_time));
  const double flesh_mass = flesh_density * 5.0 * 10.0 * 5.0, bone_mass = bone_density * 1000.0;
  // The flesh's momentum over its free nodes (the joint nodes are the body's now).
  auto body = [&]() { return run.solver->rigid_body_states().at(0); };
  const double joined_mass = body().mass;
  double largest_error = 0.0;
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    // The joint nodes are members: the flesh's free nodes and the body carry all the momentum.
    double free_momentum = 0.0;
    for (int64_t id : model.flesh.nodes_where([](int, int, int k) { return k > 0; })) {
      const auto node = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
      free_momentum += run.solver->nodal_mass()[node] * run.solver->velocities()[2][node];
    }
    const double total = free_momentum + body().mass * body().velocity[2];
    largest_error = std::max(largest_error, std::fabs(total - flesh_mass * speed));
  }
  const auto state = body();
  std::printf(
      "flesh on rigid bone: body mass %.5g kg (bone %.5g, flesh %.5g: the joint nodes brought their share), "
      "body momentum %.5g of %.5g, angular velocity y %.4g rad/ms, momentum error %.3g\n",
      joined_mass, bone_mass, flesh_mass, state.mass * state.velocity[2], flesh_mass * speed,
      state.angular_velocity[1], largest_error);
  // All 4 x 4 joint nodes of the flesh joined the bone's 27 nodes, with their lumped masses:
  // more than the bone, less than bone and flesh.
  EXPECT_EQ(state.n_nodes, 27u + 16u);
  EXPECT_GT(joined_mass, bone_mass * (1.0 + 1e-9));
  EXPECT_LT(joined_mass, bone_mass + flesh_mass);
  // Momentum: no external force, so the flesh's initial momentum stays, shared between the free
  // flesh and the body, to round-off (1e-9 of it).
  EXPECT_LT(largest_error, 1e-9 * flesh_mass * speed);
  // The flesh pulled the bone up (without the join the bone would stay at rest): after 10 wave
  // transits the body carries a fair part of the momentum, more than a tenth of its final share
  // M / (M + m) (oscillating about it).
  EXPECT_GT(state.mass * state.velocity[2], 0.1 * flesh_mass * speed * bone_mass / (bone_mass + flesh_mass));
  // and turned it: the flesh pulls up over x > 5, right of the body's centre (x = 5.08), so the
  // torque (x - xc) e_x x F e_z points along -y.
  EXPECT_LT(state.angular_velocity[1], 0.0);
}

/// Runs the deck of a flesh tied onto a held master, its joint at z = `joint_height`: the largest
/// |z| motion of the flesh's joint nodes and of the others, from the end of the first step (which
/// moves them at their initial velocity before the tie joins them) to the end.
std::pair<double, double> joint_and_flesh_motion(PreparedRun& run, const BoneAndFlesh& model,
                                                 double joint_height) {
  run.solver->step();
  const std::vector<double> after_first_step = run.solver->positions()[2];
  run.solver->run();
  double joint = 0.0, top = 0.0;
  for (int64_t id : model.flesh.nodes_where([](int, int, int) { return true; })) {
    const auto k = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    const double moved = run.solver->positions()[2][k] - after_first_step[k];
    if (run.model->nodes.reference[2][k] < joint_height + 1e-9)
      joint = std::max(joint, std::fabs(moved));
    else
      top = std::max(top, std::fabs(moved));
  }
  return {joint, top};
}

TEST(TiedContact, FleshTiedOntoHeldMasterKeepsItsJointShut) {
  // The bone elastic and held by *BOUNDARY_SPC on all its nodes: the tie gives the held master
  // nodes no motion, so the flesh's joint nodes stay where the first step left them (that step
  // moves them at their initial velocity before the tie joins them, as in the bar above), to
  // round-off, while the flesh above them moves.
  const BoneAndFlesh model;
  auto run =
      prepare_run(deck(model.cards(false, 0.5) +
                           node_set_cards(1, model.bone.nodes_where([](int, int, int) { return true; })) +
                           "*BOUNDARY_SPC_SET\n" + card({"1", "0", "1", "1", "1"}) + tie_card(1, "2", "1"),
                       0.2));
  const auto [joint, top] = joint_and_flesh_motion(run, model, 10.0);
  std::printf("flesh on a held master: joint nodes moved %.3g mm, the flesh above up to %.3g mm\n", joint,
              top);
  EXPECT_LT(joint, 1e-12);
  EXPECT_GT(top, 1e-3);
}

TEST(TiedContact, SolidFaceRestingOnAShellIsTiedAtTheShellsOffset) {
  // The bone is a held plate of 2 x 2 shells (10 x 10 mm, t = 2 mm) at z = 0; the flesh rests on
  // its upper face, z = t/2 = 1 mm, moving up at 0.5 mm/ms. The flesh's bottom nodes are 1 mm off
  // the shells' mid-surface, 4 times the 5 % tolerance of a 5 mm segment (0.25 mm): they are tied at that
  // offset and stay put (to round-off, after the first step, as on the held solid above), while
  // the flesh above them moves. Tied only within the tolerance of the mid-surface, as before,
  // they would leave with the flesh.
  BoneAndFlesh model;
  model.flesh.origin = {5.0, 0.0, 1.0};
  std::string plate = "*NODE\n";
  char line[160];
  std::vector<int64_t> plate_nodes;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) {
      std::snprintf(line, sizeof(line), "%8d%16.9g%16.9g%16.9g\n", 1 + i + 3 * j, 5.0 * i, 5.0 * j, 0.0);
      plate += line;
      plate_nodes.push_back(1 + i + 3 * j);
    }
  plate += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int n = 1 + i + 3 * j;
      std::snprintf(line, sizeof(line), "%8d%8d%8d%8d%8d%8d\n", 1 + i + 2 * j, 1, n, n + 1, n + 4, n + 3);
      plate += line;
    }
  const std::string body =
      plate + model.flesh.cards() + "*PART\nbone plate\n" + card({"1", "1", "1"}) + "*SECTION_SHELL\n" +
      card({"1", "2", "0.833333", "2"}) + card({"2.0"}) + "*MAT_ELASTIC\n" +
      card({"1", number(bone_density), "10.0", "0.3"}) + "*PART\nflesh\n" + card({"2", "2", "2"}) +
      "*SECTION_SOLID\n" + card({"2", "1"}) + "*MAT_ELASTIC\n" +
      card({"2", number(flesh_density), number(flesh_modulus), "0.3"}) +
      node_set_cards(2, model.flesh.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
      card({"2"}) + card({"0", "0", "0.5"}) + node_set_cards(1, plate_nodes) + "*BOUNDARY_SPC_SET\n" +
      card({"1", "0", "1", "1", "1", "1", "1", "1"}) + tie_card(1, "2", "1");
  auto run = prepare_run(deck(body, 0.2));
  const auto [joint, top] = joint_and_flesh_motion(run, model, 1.0);
  std::printf("flesh on a held shell plate: joint nodes moved %.3g mm, the flesh above up to %.3g mm\n",
              joint, top);
  EXPECT_LT(joint, 1e-12);
  EXPECT_GT(top, 1e-3);
}

/// The message of the InputError the deck raises ("" when it runs).
std::string refusal(const std::string& text) {
  try {
    auto run = prepare_run(text);
    run.solver->step();
  } catch (const talus::InputError& error) {
    return error.what();
  }
  return "";
}

TEST(TiedContact, TiesTheCoreCannotHoldAreRefusedByName) {
  const BoneAndFlesh model;
  const std::string flesh_node = std::to_string(model.flesh.node_id(0, 0, 0));
  // A held slave node.
  const std::string held =
      refusal(deck(model.cards(false, 0.0) + node_set_cards(3, {model.flesh.node_id(0, 0, 0)}) +
                       "*BOUNDARY_SPC_SET\n" + card({"3", "0", "1", "1", "1"}) + tie_card(1, "2", "1"),
                   0.01));
  EXPECT_NE(held.find("slave node " + flesh_node), std::string::npos) << held;
  EXPECT_NE(held.find("*BOUNDARY_SPC"), std::string::npos) << held;
  EXPECT_NE(held.find("*CONTACT_TIED_SURFACE_TO_SURFACE 1"), std::string::npos) << held;
  // A symmetry plane through the joint, y = 0 held on both sides, is accepted.
  const std::string symmetric =
      refusal(deck(model.cards(false, 0.0) +
                       node_set_cards(3, model.flesh.nodes_where([](int, int j, int) { return j == 0; })) +
                       "*BOUNDARY_SPC_SET\n" + card({"3", "0", "0", "1", "0"}) +
                       node_set_cards(4, model.bone.nodes_where([](int, int j, int) { return j == 0; })) +
                       "*BOUNDARY_SPC_SET\n" + card({"4", "0", "0", "1", "0"}) + tie_card(1, "2", "1"),
                   0.01));
  EXPECT_EQ(symmetric, "");
  // A rigid slave node: the rigid bone tied onto the flesh.
  const std::string rigid = refusal(deck(model.cards(true, 0.0) + tie_card(1, "1", "2"), 0.01));
  EXPECT_NE(rigid.find("belongs to rigid body"), std::string::npos) << rigid;
  EXPECT_NE(rigid.find("slave node"), std::string::npos) << rigid;
  // The same slave side tied by two cards.
  const std::string twice =
      refusal(deck(model.cards(false, 0.0) + tie_card(1, "2", "1") + tie_card(2, "2", "1"), 0.01));
  EXPECT_NE(twice.find("already a tied slave node of *CONTACT_TIED_SURFACE_TO_SURFACE 1"), std::string::npos)
      << twice;
  EXPECT_NE(twice.find("*CONTACT_TIED_SURFACE_TO_SURFACE 2"), std::string::npos) << twice;
  // Chained: a third block beside the flesh (x < 5) tied onto the flesh's side x = 5, whose
  // lowest nodes are the flesh's joint nodes, slaves of the first tie.
  BoxMesh third;
  third.nx = third.ny = 2;
  third.size = {5.0, 10.0, 3.0};
  third.origin = {0.0, 0.0, 10.0};
  third.first_node = 2001;
  third.first_element = 2001;
  third.part = 3;
  const std::string chained =
      refusal(deck(model.cards(false, 0.0) + third.cards() + "*PART\nthird\n" + card({"3", "2", "2"}) +
                       tie_card(1, "2", "1") + tie_card(2, "3", "2"),
                   0.01));
  EXPECT_NE(chained.find("is also a master node of *CONTACT_TIED_SURFACE_TO_SURFACE"), std::string::npos)
      << chained;
  EXPECT_NE(chained.find("chained"), std::string::npos) << chained;
}

}  // namespace
