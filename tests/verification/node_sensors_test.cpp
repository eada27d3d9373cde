// Requirements (issue 7, item 1): node sensors. A gauge length between two nodes gives the
// distance, elongation and strain of a prescribed stretch; relative velocity of the same; the
// angle between three landmarks, signed in a plane and unsigned in space, follows the closed
// form of a prescribed shear; an accelerometer mounted on a spinning rigid body reads the
// centripetal acceleration in its own turning frame, and, in free fall, reads gravity or not as
// IGRAV says. Bad cards are refused at their line.
#include "rigid_decks.hpp"
#include "rotating_element_deck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace talus::testing;

constexpr double degrees = 180.0 / std::numbers::pi;

/// Elastic cube material stiff enough that the step (~1e-3 ms) makes interpolation between
/// cycles negligible; the motion is prescribed, so the material only sets the step.
std::string cube_material() {
  return "*MAT_ELASTIC\n" + card({"1", number(1e-6), number(1.0), number(0.3)});
}

// Cube node ids of BoxMesh (1 x 1 x 1): node (i, j, k) = 1 + i + 2 j + 4 k.
constexpr int64_t origin_node = 1, x_node = 2, y_node = 3, xyz_node = 8;

TEST(NodeSensors, GaugeLengthGivesDistanceElongationAndStrainOfAStretch) {
  // x = F X with F = diag(1.1, 1, 1), reached linearly over [0, 1] ms, then a rigid turn by 90
  // degrees about z over [1, 2] ms.
  const std::string sensors =
      "*SENSOR_DEFINE_NODE\n" + card({"1", integer(x_node), integer(origin_node), "0", "", "COORD"}) +
      "*SENSOR_DEFINE_NODE\n" + card({"2", integer(x_node), integer(origin_node), "", "", "VEL"}) +
      "*SENSOR_DEFINE_NODE\n" + card({"3", integer(xyz_node), "", "", "", "COORD"});
  std::string deck =
      rotating_element_deck(cube_material() + sensors, diagonal3(1.1, 1.0, 1.0), 0.5 * std::numbers::pi);
  TemporaryFolder folder("node_sensors_gauge");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  ASSERT_EQ(run.solver->run().termination, "normal");
  const auto gauge = read_csv(folder / "histories" / "sensor_1.csv");
  EXPECT_EQ(gauge.units_line, "# units: t=ms, dx=mm, dy=mm, dz=mm, distance=mm, elongation=mm, strain=-");
  const auto speed = read_csv(folder / "histories" / "sensor_2.csv");
  const auto corner = read_csv(folder / "histories" / "sensor_3.csv");
  ASSERT_GT(gauge.rows(), 100u);
  for (size_t row = 0; row < gauge.rows(); ++row) {
    const double t = gauge["t"][row];
    // The rows within a cycle of t = 1 ms interpolate across the kink where the stretch (0.1
    // mm/ms) turns into the rotation (1.7 mm/ms): an interpolation error of dt (1.6 mm/ms) / 4,
    // not the sensor's. They are skipped.
    if (std::fabs(t - 1.0) < 0.01) continue;
    // The node moves linearly in [0, 1] and rows interpolate linearly between cycles: the
    // distance is exact up to rounding (1e-12). In the turn each node follows 1000 chords of the
    // arc: its distance from the axis dips by at most 1.1 (1 - cos(pi / 4000)) = 3.4e-7 mm,
    // hence 1e-6.
    const double distance = t <= 1.0 ? 1.0 + 0.1 * t : 1.1;
    const double tolerance = t <= 1.0 ? 1e-12 : 1e-6;
    EXPECT_NEAR(gauge["distance"][row], distance, tolerance) << "t = " << t;
    EXPECT_NEAR(gauge["elongation"][row], distance - 1.0, tolerance) << "t = " << t;
    EXPECT_NEAR(gauge["strain"][row], distance - 1.0, tolerance) << "t = " << t;  // gauge length 1 mm
    // The far corner (1, 1, 1) alone: its position, exact, and its distance from the origin,
    // nonlinear in t, so that interpolating it between cycles (dt ~ 1e-3 ms) errs by up to
    // dt^2 / 8 |d''| with |d''| = 0.01 * 2 / d^3 < 0.004 mm/ms^2: under 1e-9 mm.
    if (t <= 1.0) {
      EXPECT_NEAR(corner["x"][row], 1.0 + 0.1 * t, 1e-12);
      EXPECT_NEAR(corner["magnitude"][row], std::sqrt(std::pow(1.0 + 0.1 * t, 2) + 2.0), 1e-9);
    }
    // Relative velocity: 0.1 mm/ms along x while stretching (away from the ends of the ramp,
    // where the rows straddle the kink of the motion).
    if (t > 0.05 && t < 0.95) {
      EXPECT_NEAR(speed["vx"][row], 0.1, 1e-9) << "t = " << t;
      EXPECT_NEAR(speed["magnitude"][row], 0.1, 1e-9) << "t = " << t;
    }
  }
}

TEST(NodeSensors, AngleBetweenLandmarksFollowsAPrescribedShear) {
  // x = F X with F = [[1, g, 0], [0, 1, 0], [0, d, 1]] reached linearly: node (0, 1, 0) moves to
  // (g t, 1, d t). Landmarks N1 = (1, 0, 0), N2 = origin, N3 = (0, 1, 0): u = N2 - N1 = (-1, 0, 0),
  // w = N3 - N2 = (g t, 1, d t). About n = z (w projected to (g t, 1, 0)): the signed angle is
  // atan2((u x w).z, u.w) = atan2(-1, -g t). In space: atan2(|u x w|, u.w) with
  // u x w = (0, d t, -1). The following rigid turn about z leaves both unchanged.
  const double g = 0.5, d = 0.3;
  const Matrix3 f{{{1.0, g, 0.0}, {0.0, 1.0, 0.0}, {0.0, d, 1.0}}};
  const std::string sensors =
      "*SENSOR_DEFINE_ANGLE\n" +
      card({"1", integer(x_node), integer(origin_node), integer(y_node), "0", "0", "1"}) +
      "*SENSOR_DEFINE_ANGLE\n" + card({"2", integer(x_node), integer(origin_node), integer(y_node)});
  std::string deck = rotating_element_deck(cube_material() + sensors, f, 0.5 * std::numbers::pi);
  TemporaryFolder folder("node_sensors_angle");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  ASSERT_EQ(run.solver->run().termination, "normal");
  const auto in_plane = read_csv(folder / "histories" / "angle_1.csv");
  const auto in_space = read_csv(folder / "histories" / "angle_2.csv");
  EXPECT_EQ(in_plane.units_line, "# units: t=ms, angle=deg");
  ASSERT_GT(in_plane.rows(), 100u);
  for (size_t row = 0; row < in_plane.rows(); ++row) {
    if (std::fabs(in_plane["t"][row] - 1.0) < 0.01) continue;  // across the kink (see the gauge test)
    const double t = std::min(1.0, in_plane["t"][row]);
    const double signed_angle = std::atan2(-1.0, -g * t) * degrees;
    const double space_angle = std::atan2(std::sqrt(1.0 + d * d * t * t), -g * t) * degrees;
    // Rows interpolate the angle linearly between cycles of ~1e-3 ms: the error is below
    // dt^2 / 8 |theta''| ~ 1e-7 rad. In the turn, a mid-chord configuration is the turned shape
    // scaled by cos(pi / 4000), which keeps angles. Hence 1e-5 degrees.
    EXPECT_NEAR(in_plane["angle"][row], signed_angle, 1e-5) << "t = " << in_plane["t"][row];
    EXPECT_NEAR(in_space["angle"][row], space_angle, 1e-5) << "t = " << in_plane["t"][row];
  }
  // At t = 1 ms, for the record: -116.57 degrees in the plane, 117.9 in space.
  std::printf("angle at t = 1 ms: in plane %.6f deg (analytic %.6f), in space %.6f deg (analytic %.6f)\n",
              in_plane["angle"][in_plane.rows() / 2], std::atan2(-1.0, -g) * degrees,
              in_space["angle"][in_space.rows() / 2], std::atan2(std::sqrt(1.0 + d * d), -g) * degrees);
}

/// A rigid steel box 40 x 20 x 10 mm centred at the origin (4 x 2 x 2 elements), with
/// accelerometers on the centre of its +x face: NID1 = (20, 0, 0), NID2 = the centre (so local x
/// points inwards, -x), NID3 = (20, 10, 0) (local y = +y), hence local z = x cross y = -z.
struct MountedAccelerometer {
  BoxMesh mesh;
  MountedAccelerometer() {
    mesh.nx = 4;
    mesh.ny = 2;
    mesh.nz = 2;
    mesh.size = {40.0, 20.0, 10.0};
    mesh.origin = {-20.0, -10.0, -5.0};
  }
  std::string cards(int id, int igrav) const {
    return "*ELEMENT_SEATBELT_ACCELEROMETER\n" +
           card({integer(id), integer(mesh.node_id(4, 1, 1)), integer(mesh.node_id(2, 1, 1)),
                 integer(mesh.node_id(4, 2, 1)), integer(igrav)});
  }
};

TEST(NodeSensors, AccelerometerOnASpinningRigidBodyReadsTheCentripetalAccelerationInItsFrame) {
  const double omega = 0.05;  // rad/ms about z through the centre; a quarter turn in 31 ms
  const double end_time = 0.5 * std::numbers::pi / omega;
  MountedAccelerometer body;
  const std::string deck =
      rigid_deck(body.mesh.cards() + rigid_part_cards(1, 1, 7.85e-6, 2.0) + "*INITIAL_VELOCITY_GENERATION\n" +
                     card({"1", "2", number(omega), "0", "0", "0"}) + card({"0", "0", "0", "0", "0", "1"}) +
                     body.cards(7, 0),
                 end_time);
  TemporaryFolder folder("node_sensors_spin");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  ASSERT_EQ(run.solver->run().termination, "normal");
  const auto history = read_csv(folder / "histories" / "accelerometer_7.csv");
  EXPECT_EQ(history.units_line, "# units: t=ms, ax=mm/ms^2, ay=mm/ms^2, az=mm/ms^2, resultant=mm/ms^2");
  const double centripetal = omega * omega * 20.0;  // towards the axis: local +x
  const double dt = run.solver->next_time_step();   // constant for the free rigid body
  ASSERT_GT(history.rows(), 100u);
  // Row 0, t = 0: no step yet, so the member's acceleration is the body's from its equations of
  // motion (rigid_body_start_acceleration.cpp): no force and a principal spin, so omega x (omega
  // x r), the centripetal omega^2 r towards the axis, local +x. The body's omega is fitted to the
  // nodal velocities and goes through its inertia's eigen-decomposition, which leaves 4e-12 of
  // omega^2 r here: 1e-10 is room for that rounding, far below the 2.5e-8 effects checked below.
  // Before the t = 0 accelerations, row 0 read 0.
  ASSERT_EQ(history["t"][0], 0.0);
  EXPECT_NEAR(history["ax"][0], centripetal, 1e-10 * centripetal);
  EXPECT_NEAR(history["ay"][0], 0.0, 1e-10 * centripetal);
  EXPECT_NEAR(history["az"][0], 0.0, 1e-10 * centripetal);
  // From row 1 on, the step's velocity change. The last row is skipped: its step is shortened to
  // end on ENDTIM, so its h is not that of the others.
  for (size_t row = 1; row + 1 < history.rows(); ++row) {
    // A rigid body's member acceleration is its velocity change over the step, (v(n+1) - v(n)) /
    // dt: the chord of the velocity circle, of length omega^2 r sin(h) / h with h = omega dt / 2,
    // pointing to the axis as seen from the mid-step. In the frame of t(n+1), turned by h
    // further, it reads cos(h) of that along x and sin(h) along y (h ~ 2e-4: ax is 2/3 h^2 =
    // 2.5e-8 below omega^2 r, ay 2e-4 of it). The tolerances, 1e-3 of those effects, leave room
    // for rounding only. Without the frame turning with the body, local x would read 0 after
    // the quarter turn and local y the whole centripetal acceleration.
    const double h = 0.5 * omega * dt, chord = centripetal * std::sin(h) / h;
    EXPECT_NEAR(history["ax"][row], chord * std::cos(h), 1e-3 * h * h * centripetal)
        << "t = " << history["t"][row];
    EXPECT_NEAR(std::fabs(history["ay"][row]), chord * std::sin(h), 1e-3 * h * centripetal)
        << "t = " << history["t"][row];
    EXPECT_NEAR(history["az"][row], 0.0, 1e-9 * centripetal) << "t = " << history["t"][row];
    EXPECT_NEAR(history["resultant"][row], chord, 1e-3 * h * h * centripetal);
  }
}

TEST(NodeSensors, AccelerometerOnASpinningBodyDrivenAlongItsOwnAxisReadsTheTurningOfThatAxisFromTheStart) {
  // The box spins about z at omega with its centre moving at u along y, and
  // *BOUNDARY_PRESCRIBED_MOTION_RIGID_LOCAL holds its velocity along its own x axis d at 0. d
  // turns, d' = omega x d, so holding d . V = 0 takes d . A = -(omega x d) . V = -omega u: the
  // centre runs on a circle, V = u (-sin(omega t), cos(omega t), 0), A = -omega u d, constant
  // in the body's frame. The member at r = 20 d adds the centripetal -omega^2 r d. Local x is
  // -d (the spin test above): it reads omega u + omega^2 r. Without the turning term in the
  // t = 0 rows, row 0 read omega^2 r alone.
  const double omega = 0.05, speed = 2.0;  // rad/ms, mm/ms
  MountedAccelerometer body;
  const std::string deck = rigid_deck(
      body.mesh.cards() + rigid_part_cards(1, 1, 7.85e-6, 2.0) + "*INITIAL_VELOCITY_GENERATION\n" +
          card({"1", "2", number(omega), "0", number(speed), "0"}) + card({"0", "0", "0", "0", "0", "1"}) +
          curve_cards(5, {{0.0, 0.0}, {10.0, 0.0}}) + "*BOUNDARY_PRESCRIBED_MOTION_RIGID_LOCAL\n" +
          card({"1", "1", "0", "5"}) + body.cards(7, 0),
      10.0);
  TemporaryFolder folder("node_sensors_local_motion");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  ASSERT_EQ(run.solver->run().termination, "normal");
  const auto history = read_csv(folder / "histories" / "accelerometer_7.csv");
  const double expected = omega * speed + omega * omega * 20.0;
  const double dt = run.solver->next_time_step();
  ASSERT_GT(history.rows(), 10u);
  ASSERT_EQ(history["t"][0], 0.0);
  // Row 0 from the equations of motion: rounding of the fitted omega only (as in the spin test).
  EXPECT_NEAR(history["ax"][0], expected, 1e-10 * expected);
  EXPECT_NEAR(history["ay"][0], 0.0, 1e-10 * expected);
  EXPECT_NEAR(history["az"][0], 0.0, 1e-10 * expected);
  // Row 1 (t = 0.02 ms, between steps 2 and 3) is a step's velocity change over dt, read in the
  // frame of t(n+1): the centripetal part is the chord seen from the mid-step, half a step
  // (h = omega dt / 2 = 1.9e-4 rad) behind, so it shows h omega^2 r along y; the driven part is
  // along d(n+1), where the step holds d . V. Along x the chord's 2 h^2 / 3 and the speed's loss
  // of 2 h^2 per step (each step projects V off the turned d) leave 1.6e-8 below omega u +
  // omega^2 r: 10 h^2 of it (5.5e-8) bounds that. Row 0 without the turning term (omega^2 r =
  // 0.05) is 0.1 off row 1.
  const double h = 0.5 * omega * dt, centripetal = omega * omega * 20.0;
  ASSERT_GT(history["t"][1], 2.0 * dt);
  EXPECT_NEAR(history["ax"][1], expected, 10.0 * h * h * expected);
  EXPECT_NEAR(history["ay"][1], h * centripetal, 1e-3 * h * centripetal);
  EXPECT_NEAR(history["az"][1], 0.0, 1e-10 * expected);
}

TEST(NodeSensors, AccelerometerOnAConstrainedRigidBodyReadsThePrescribedAccelerationFromTheStart) {
  // The box is held in z (CON1 = 3) under gravity along -z and driven along x by a velocity
  // ramp v = a0 t (*BOUNDARY_PRESCRIBED_MOTION_RIGID, VAD 0): its acceleration is (a0, 0, 0)
  // from t = 0 on, the weight carried by the constraint. At t = 0 that is the constraint rows'
  // acceleration (the ramp's slope, zero in z), after it the velocity change of each step.
  const double gravity = 9.81e-3, ramp = 0.01;  // mm/ms^2
  MountedAccelerometer body;
  const std::string deck = rigid_deck(
      body.mesh.cards() + rigid_part_cards(1, 1, 7.85e-6, 2.0, 1, 3, 0) +
          curve_cards(5, {{0.0, 1.0}, {10.0, 1.0}}) + curve_cards(6, {{0.0, 0.0}, {10.0, 10.0 * ramp}}) +
          "*LOAD_BODY_Z\n" + card({"5", number(gravity)}) + "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n" +
          card({"1", "1", "0", "6", "1.0"}) + body.cards(3, 0),
      1.0);
  TemporaryFolder folder("node_sensors_driven");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  ASSERT_EQ(run.solver->run().termination, "normal");
  const auto history = read_csv(folder / "histories" / "accelerometer_3.csv");
  ASSERT_GT(history.rows(), 10u);
  ASSERT_EQ(history["t"][0], 0.0);
  for (size_t row = 0; row < history.rows(); ++row) {
    // Local x is -x, local z is -z. The ramp is linear, so each step's velocity change over dt
    // is a0 exactly and t = 0 gives its slope: rounding only (1e-9 of a0). Without the t = 0
    // rows, row 0 would read the nodes' f / m: the weight, g along local z, and nothing along x.
    EXPECT_NEAR(history["ax"][row], -ramp, 1e-9 * ramp) << "t = " << history["t"][row];
    EXPECT_NEAR(history["ay"][row], 0.0, 1e-9 * ramp) << "t = " << history["t"][row];
    EXPECT_NEAR(history["az"][row], 0.0, 1e-9 * ramp) << "t = " << history["t"][row];
  }
}

TEST(NodeSensors, AccelerometerInFreeFallReadsGravityUnlessIgravRemovesIt) {
  const double gravity = 9.81e-3;  // mm/ms^2
  MountedAccelerometer body;
  const std::string deck = rigid_deck(body.mesh.cards() + rigid_part_cards(1, 1, 7.85e-6, 2.0) +
                                          curve_cards(5, {{0.0, 1.0}, {10.0, 1.0}}) + "*LOAD_BODY_Z\n" +
                                          card({"5", number(gravity)}) + body.cards(1, 0) + body.cards(2, 1),
                                      2.0);
  TemporaryFolder folder("node_sensors_fall");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(deck, options);
  ASSERT_EQ(run.solver->run().termination, "normal");
  const auto with_gravity = read_csv(folder / "histories" / "accelerometer_1.csv");
  const auto without = read_csv(folder / "histories" / "accelerometer_2.csv");
  ASSERT_EQ(with_gravity["t"][0], 0.0);
  for (size_t row = 0; row < with_gravity.rows(); ++row) {
    // Uniform gravity on a free body: every node falls with -g z exactly (rounding only), from
    // t = 0 on (there the body's F / M). Local z is -z, so IGRAV 0 reads +g there; IGRAV 1
    // subtracts the body load and reads nothing.
    EXPECT_NEAR(with_gravity["az"][row], gravity, 1e-12);
    EXPECT_NEAR(with_gravity["ax"][row], 0.0, 1e-12);
    EXPECT_NEAR(without["az"][row], 0.0, 1e-12);
    EXPECT_NEAR(without["resultant"][row], 0.0, 1e-12);
  }
}

TEST(NodeSensors, BadCardsAreRefusedAtTheirLine) {
  const std::string base = rotating_element_deck(cube_material(), identity3(), 0.0, 2);
  auto with = [&](const std::string& cards) {
    std::string deck = base;
    deck.insert(deck.find("*END"), cards);
    return deck;
  };
  auto message_of = [&](const std::string& deck) -> std::string {
    try {
      prepare_run(deck);
    } catch (const std::exception& error) {
      return error.what();
    }
    return "";
  };
  const std::string unknown_node =
      message_of(with("*SENSOR_DEFINE_NODE\n" + card({"1", "99", "0", "0", "", "COORD"})));
  EXPECT_NE(unknown_node.find("test.k:"), std::string::npos) << unknown_node;
  EXPECT_NE(unknown_node.find("99"), std::string::npos) << unknown_node;
  const std::string temperature =
      message_of(with("*SENSOR_DEFINE_NODE\n" + card({"1", "1", "0", "0", "", "TEMP"})));
  EXPECT_NE(temperature.find("CTYPE TEMP"), std::string::npos) << temperature;
  const std::string vector =
      message_of(with("*SENSOR_DEFINE_NODE\n" + card({"1", "1", "0", "4", "", "ACC"})));
  EXPECT_NE(vector.find("VID 4"), std::string::npos) << vector;
  const std::string twice = message_of(with("*SENSOR_DEFINE_ANGLE\n" + card({"3", "1", "2", "3"}) +
                                            "*SENSOR_DEFINE_ANGLE\n" + card({"3", "2", "1", "4"})));
  EXPECT_NE(twice.find("defined twice"), std::string::npos) << twice;
  const std::string in_line =
      message_of(with("*ELEMENT_SEATBELT_ACCELEROMETER\n" + card({"1", "1", "2", "2"})));
  EXPECT_NE(in_line.find("accelerometer 1: its three nodes are in line"), std::string::npos) << in_line;
  const std::string coincident =
      message_of(with("*SENSOR_DEFINE_NODE\n" + card({"1", "1", "1", "0", "", "COORD"})));
  EXPECT_NE(coincident.find("strain is undefined"), std::string::npos) << coincident;
  const std::string same_place = message_of(with("*SENSOR_DEFINE_ANGLE\n" + card({"1", "1", "1", "2"})));
  EXPECT_NE(same_place.find("same place"), std::string::npos) << same_place;
  const std::string mass =
      message_of(with("*ELEMENT_SEATBELT_ACCELEROMETER\n" + card({"1", "1", "2", "3", "0", "0", "0.1"})));
  EXPECT_NE(mass.find("MASS"), std::string::npos) << mass;
}

}  // namespace
