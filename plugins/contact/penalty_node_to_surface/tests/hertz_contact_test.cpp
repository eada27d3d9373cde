// Requirement (contact issue, "must show"): an elastic sphere dropped on a rigid flat, and on an
// elastic block, gives the peak force and the contact duration of Hertz's theory within 10 %.
//
// Hertz (K. L. Johnson, Contact Mechanics, 1985, section 11.4), sphere of radius R and mass m at
// speed v on a rigid flat, E* = E / (1 - nu^2) (on an elastic body 2 fixed far away,
// 1 / E* = (1 - nu^2) / E + (1 - nu2^2) / E2, delta the approach of the two):
//   F = 4/3 E* sqrt(R) delta^(3/2);  delta_max = (15 m v^2 / (16 E* sqrt(R)))^(2/5);
//   F_max = 4/3 E* sqrt(R) delta_max^(3/2);  t_contact = 2.87 (m^2 / (R E*^2 v))^(1/5).
// Its assumptions: small contact radius (a = sqrt(R delta) << R) and a quasi-static sphere
// (v << c, contact time long against the sphere's lowest period).
//
// The mesh (tests/support/sphere_mesh.hpp): a quarter of a "spherified cube" with symmetry
// conditions on the planes x = 0 and y = 0 (a normal impact along z is symmetric about both). The
// contact point is the centre of a cube face, where the elements are nearly cubes (0.08 R
// tangential, 0.11 R radial for N = 24 cells across); the distorted elements of a cube-sphere are
// along the cube's diagonals, far from the contact. The speed is chosen for delta_max = 5 % of R:
// the contact radius a = 0.22 R spans 2.7 elements, and t_contact is about 600 steps. The peak
// force and duration do not move from N = 24 to N = 32 (measured: 0.017853 and 0.017858 kN on
// the wall): the mesh has converged for these two figures.
//
// Why a hexahedral sphere went unstable at TSSFAC 0.9 (measured here): with an inner cube of
// half-size R / 2, the shell layers along the cube's diagonals run from 0.87 R to R, 0.022 R thick
// and skewed; the one-point hexahedron's step from its characteristic length V / A_max
// over-estimates what such elements stand, and the free-flying sphere (no contact at all) blew up
// at cycle 41. Half-size 0.35 R (the default of the mesh) gives layers of 0.054 R there and runs
// at TSSFAC 0.9. (With delta_max = 2 % of R the sphere on the kinematic wall also grows
// hourglass modes at the few stopped nodes: the indentation here stays at 5 %.)
//
// The two flats: a *RIGIDWALL_PLANAR (a kinematic constraint: no compliance of its own) and a
// fixed rigid block through *CONTACT_AUTOMATIC_NODES_TO_SURFACE. Its penalty springs add a
// compliance in series with the sphere's: with SFS = SFM = 1 their stiffness per node, 0.1 K h, is
// a few times below the Hertz contact stiffness 2 E* a spread over the nodes of the contact
// circle; SFS = SFM = 10 makes it a small correction (measured: SFS = 3 gives F_max 9 % low).
#include "sphere_mesh.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace talus::testing;

struct HertzCase {
  double radius = 10.0, density = 1e-6, youngs_modulus = 0.01, poisson_ratio = 0.3;
  double relative_indentation = 0.05;  // delta_max / R the speed is chosen for
  int cells_across = 24;
  bool penalty = false;        // false: a rigid wall; true: penalty contact onto a fixed rigid block
  double penalty_scale = 1.0;  // SFS = SFM of the penalty contact
  double time_step_scale = 0.9;
  // An elastic block instead of the rigid one (penalty contact onto its top face): its modulus and
  // Poisson ratio, and the cells of its quarter along each side (graded, see elastic_block_cards).
  bool elastic_block = false;
  double block_youngs_modulus = 0.01, block_poisson_ratio = 0.3;
  int block_cells = 16;
};

/// A quarter of an elastic block under the sphere (x, y >= 0 by symmetry), its top face z = 0,
/// side and depth 3 R, held at its bottom. Cells graded geometrically from 0.06 R at the contact
/// (about as fine as the sphere's) to 0.44 R at the far sides for 16 cells (0.6 R for 12): the
/// Hertz field decays as (a / r)^2, so the block needs its fine cells only over a few contact
/// radii. Side and depth 3 R = 9.5 a (a = 0.32 R at the 10 % approach below): the fixed bottom
/// takes away the half-space's displacement there, about F (1 + nu) (3 - 2 nu) / (2 pi E 3 R)
/// = 4 % of delta_max, which stiffens the contact by that much and moves F_max and t_contact by
/// under 2 % (both go as the compliance^(2/5)).
std::string elastic_block_cards(const HertzCase& c) {
  BoxMesh block;
  block.nx = block.ny = block.nz = c.block_cells;
  const double side = 3.0 * c.radius;
  block.size = {side, side, side};
  block.origin = {0.0, 0.0, -side};
  block.first_node = 1000001;
  block.first_element = 1000001;
  block.part = 2;
  // Geometric cells: h_i = h0 q^i with sum h_i = side and h0 = 0.06 R (q by bisection).
  const int n = c.block_cells;
  const double first = 0.06 * c.radius;
  double low = 1.0 + 1e-9, high = 2.0;
  for (int k = 0; k < 100; ++k) {
    const double q = 0.5 * (low + high);
    (first * (std::pow(q, n) - 1.0) / (q - 1.0) > side ? high : low) = q;
  }
  const double q = 0.5 * (low + high);
  auto graded = [first, q](int i) { return first * (std::pow(q, i) - 1.0) / (q - 1.0); };
  block.distort = [graded, n](int i, int j, int k, std::array<double, 3>& x) {
    x = {graded(i), graded(j), -graded(n - k)};  // z: fine at the top (k = n), coarse at the bottom
  };
  std::string deck =
      block.cards() + "*PART\nelastic block\n" + card({"2", "2", "2"}) + "*SECTION_SOLID\n" +
      card({"2", "1"}) + "*MAT_ELASTIC\n" +
      card({"2", number(c.density), number(c.block_youngs_modulus), number(c.block_poisson_ratio)});
  // Symmetry planes and the held bottom.
  deck += node_set_cards(11, block.nodes_where([](int i, int, int) { return i == 0; })) +
          "*BOUNDARY_SPC_SET\n" + card({"11", "0", "1", "0", "0"});
  deck += node_set_cards(12, block.nodes_where([](int, int j, int) { return j == 0; })) +
          "*BOUNDARY_SPC_SET\n" + card({"12", "0", "0", "1", "0"});
  deck += node_set_cards(13, block.nodes_where([](int, int, int k) { return k == 0; })) +
          "*BOUNDARY_SPC_SET\n" + card({"13", "0", "1", "1", "1"});
  return deck;
}

struct HertzResult {
  double peak_force = 0.0, duration = 0.0;         // measured, for the whole sphere
  double hertz_force = 0.0, hertz_duration = 0.0;  // Johnson's
};

HertzResult drop_sphere(const HertzCase& c) {
  // E*: 1 / E* = (1 - nu1^2) / E1 + (1 - nu2^2) / E2, the second term 0 on a rigid flat.
  const double e_star =
      1.0 / ((1.0 - c.poisson_ratio * c.poisson_ratio) / c.youngs_modulus +
             (c.elastic_block ? (1.0 - c.block_poisson_ratio * c.block_poisson_ratio) / c.block_youngs_modulus
                              : 0.0));
  const double mass = c.density * 4.0 / 3.0 * M_PI * std::pow(c.radius, 3);
  // The speed giving delta_max: v^2 = delta_max^(5/2) 16 E* sqrt(R) / (15 m).
  const double delta = c.relative_indentation * c.radius;
  const double speed = std::sqrt(std::pow(delta, 2.5) * 16.0 * e_star * std::sqrt(c.radius) / (15.0 * mass));
  HertzResult result;
  result.hertz_force = 4.0 / 3.0 * e_star * std::sqrt(c.radius) * std::pow(delta, 1.5);
  result.hertz_duration = 2.87 * std::pow(mass * mass / (c.radius * e_star * e_star * speed), 0.2);

  const double start_gap = 0.002 * c.radius;
  QuarterSphereMesh sphere;
  sphere.radius = c.radius;
  sphere.cells_across = c.cells_across;
  sphere.centre = {0.0, 0.0, c.radius + start_gap};
  const BoxMesh mesh = sphere.box();
  std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" +
                     card({number(start_gap / speed + 1.3 * result.hertz_duration)}) + "*CONTROL_TIMESTEP\n" +
                     card({"0.0", number(c.time_step_scale)}) + "*DATABASE_GLSTAT\n" +
                     card({number(result.hertz_duration / 400.0)}) + mesh.cards() +
                     elastic_part_cards(c.density, c.youngs_modulus, c.poisson_ratio);
  // Symmetry planes: no normal motion of the nodes on x = 0 (i = 0) and y = 0 (j = 0).
  deck += node_set_cards(1, mesh.nodes_where([](int i, int, int) { return i == 0; })) +
          "*BOUNDARY_SPC_SET\n" + card({"1", "0", "1", "0", "0"});
  deck += node_set_cards(2, mesh.nodes_where([](int, int j, int) { return j == 0; })) +
          "*BOUNDARY_SPC_SET\n" + card({"2", "0", "0", "1", "0"});
  deck += node_set_cards(3, mesh.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
          card({"3"}) + card({"0", "0", number(-speed)});  // the sphere's nodes only
  if (c.elastic_block) {
    deck += elastic_block_cards(c);
    deck += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + card({"1"}) + card({"1", "2", "3", "3"}) +
            card({"0"}) + card({number(c.penalty_scale), number(c.penalty_scale)});
  } else if (!c.penalty) {
    deck += "*RIGIDWALL_PLANAR_ID\n" + card({"1"}) + card({"0"}) + card({"0", "0", "0", "0", "0", "1"});
  } else {
    // A fixed rigid block under the sphere, its top face the plane z = 0.
    BoxMesh block;
    block.nx = block.ny = 4;
    block.size = {1.2 * c.radius, 1.2 * c.radius, 0.25 * c.radius};
    block.origin = {-0.1 * c.radius, -0.1 * c.radius, -0.25 * c.radius};
    block.first_node = 1000001;
    block.first_element = 1000001;
    block.part = 2;
    deck += block.cards() + "*PART\nrigid flat\n" + card({"2", "2", "2"}) + "*SECTION_SOLID\n" +
            card({"2", "1"}) + "*MAT_RIGID\n" + card({"2", "7.85e-6", "1.0", "0.3"}) + card({"1", "7", "7"});
    deck += "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n" + card({"1"}) + card({"1", "2", "3", "3"}) +
            card({"0"}) + card({number(c.penalty_scale), number(c.penalty_scale)});
  }
  deck += "*END\n";
  TemporaryFolder folder("hertz_sphere");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  const auto summary = run.solver->run();
  EXPECT_EQ(summary.termination, "normal") << summary.reason;
  const auto history =
      read_csv(folder / "histories" / (c.penalty || c.elastic_block ? "contact_1.csv" : "rigidwall_1.csv"));
  double first = -1.0, last = -1.0;
  for (size_t row = 0; row < history.rows(); ++row) {
    // The force on the quarter, times 4: the whole sphere's.
    const double force =
        4.0 * (c.penalty || c.elastic_block ? history["slave_fz"][row] : history["normal"][row]);
    result.peak_force = std::max(result.peak_force, force);
    if (force > 1e-3 * result.hertz_force) {
      if (first < 0.0) first = history["t"][row];
      last = history["t"][row];
    }
  }
  result.duration = last - first;
  std::printf("Hertz (%s, N = %d): F_max %.5g kN (Hertz %.5g), t_contact %.5g ms (Hertz %.5g), dt %.3g ms\n",
              c.elastic_block ? "penalty onto an elastic block"
              : c.penalty     ? "penalty onto a rigid block"
                              : "rigid wall",
              c.cells_across, result.peak_force, result.hertz_force, result.duration, result.hertz_duration,
              summary.first_time_step);
  return result;
}

TEST(HertzContact, SphereOnRigidWallPeakForceAndDuration) {
  HertzCase c;
  const HertzResult result = drop_sphere(c);
  // 10 %, the tolerance: the mesh resolves the contact radius by 2.7 elements only, and
  // the node-wise contact front grows the contact area in steps of one ring of nodes.
  EXPECT_NEAR(result.peak_force, result.hertz_force, 0.1 * result.hertz_force);
  EXPECT_NEAR(result.duration, result.hertz_duration, 0.1 * result.hertz_duration);
}

TEST(HertzContact, SphereOnRigidBlockThroughPenaltyContactPeakForceAndDuration) {
  HertzCase c;
  c.penalty = true;
  c.penalty_scale = 10.0;
  const HertzResult result = drop_sphere(c);
  EXPECT_NEAR(result.peak_force, result.hertz_force, 0.1 * result.hertz_force);
  EXPECT_NEAR(result.duration, result.hertz_duration, 0.1 * result.hertz_duration);
}

// The sphere on an elastic block of its own material (E* = E / (2 (1 - nu^2)), half the rigid
// flat's): the approach delta_max = 10 % of R is shared by the two bodies, 5 % each, the
// indentation the rigid-flat cases give the sphere (at 5 % in all, 2.5 % each, the contact nodes
// of both meshes grew hourglass modes after the peak and the run went unstable, as the rigid wall
// does at 2 %; see the note at the top). The contact radius a = sqrt(R delta) = 0.32 R; Hertz's
// small-contact assumption holds to a few % there (Johnson, section 4.2). Two-way
// (SURFACE_TO_SURFACE) penalty contact, SFS = SFM = 10, as on the rigid block.
//
// Fast variant: N = 16 across the sphere (cells 0.125 R at the contact point, a spans 2.5 of
// them) and 12 graded cells along the block's sides (0.06 R at the contact to 0.6 R). Measured:
// F_max -1.5 %, t_contact -1.0 % (against N = 24 and 16 block cells, the validation case below:
// -0.8 % and -3.0 %, so both figures are converged to about 2 %). Tolerance 10 %, the issue's:
// the node-wise contact front grows the contact area in steps of one ring of nodes.
TEST(HertzContact, SphereOnElasticBlockPeakForceAndDuration) {
  HertzCase c;
  c.elastic_block = true;
  c.penalty_scale = 10.0;
  c.relative_indentation = 0.1;
  c.cells_across = 16;
  c.block_cells = 12;
  const HertzResult result = drop_sphere(c);
  EXPECT_NEAR(result.peak_force, result.hertz_force, 0.1 * result.hertz_force);
  EXPECT_NEAR(result.duration, result.hertz_duration, 0.1 * result.hertz_duration);
}

// The finer mesh of the elastic-block case (N = 24, 16 block cells, ~9 s in Release): label
// validation (its name ends in Validation, so the fast set does not register it; the
// CMakeLists registers it under that label).
TEST(HertzContact, SphereOnElasticBlockFineMeshValidation) {
  HertzCase c;
  c.elastic_block = true;
  c.penalty_scale = 10.0;
  c.relative_indentation = 0.1;
  const HertzResult result = drop_sphere(c);
  EXPECT_NEAR(result.peak_force, result.hertz_force, 0.1 * result.hertz_force);
  EXPECT_NEAR(result.duration, result.hertz_duration, 0.1 * result.hertz_duration);
}

}  // namespace
