// The contact helpers of the SDK (sdk/include/talus/sdk/contact.hpp) against hand-computed
// values: projection onto triangles and quadrilaterals, the LS-DYNA penalty stiffness and the
// friction law of docs/domain.md.
#include <talus/sdk/contact.hpp>

#include <gtest/gtest.h>

namespace {

using talus::sdk::Vector3;

TEST(ContactSdk, ProjectionOntoAFlatQuadrilateralIsExact) {
  // The square [0, 2] x [0, 4] at z = 1, counter-clockwise from +z: normal +z.
  const std::array<Vector3, 4> nodes{Vector3{0, 0, 1}, Vector3{2, 0, 1}, Vector3{2, 4, 1}, Vector3{0, 4, 1}};
  const auto p = talus::sdk::project_onto_segment({0.5, 3.0, 0.75}, nodes, 4);
  // x = 1 + xi, y = 2 + 2 eta: xi = -0.5, eta = 0.5; the point is 0.25 below the face.
  EXPECT_NEAR(p.xi, -0.5, 1e-12);
  EXPECT_NEAR(p.eta, 0.5, 1e-12);
  EXPECT_NEAR(p.distance, -0.25, 1e-12);
  EXPECT_NEAR(p.normal[2], 1.0, 1e-12);
  EXPECT_TRUE(p.inside);
  double sum = 0.0;
  for (double w : p.weights) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);  // a partition of unity
  EXPECT_NEAR(p.weights[3], 0.25 * 1.5 * 1.5, 1e-12);
  EXPECT_FALSE(talus::sdk::project_onto_segment({3.0, 3.0, 0.75}, nodes, 4).inside);
}

TEST(ContactSdk, ProjectionOntoAWarpedQuadrilateralConverges) {
  // One node lifted: the closest point found must make the residual normal to both tangents.
  const std::array<Vector3, 4> nodes{Vector3{0, 0, 0}, Vector3{1, 0, 0}, Vector3{1, 1, 0.3},
                                     Vector3{0, 1, 0}};
  const Vector3 x{0.6, 0.7, 0.5};
  const auto p = talus::sdk::project_onto_segment(x, nodes, 4);
  const double eta = p.eta, xi = p.xi;
  const double dxi[4] = {-0.25 * (1 - eta), 0.25 * (1 - eta), 0.25 * (1 + eta), -0.25 * (1 + eta)};
  const double deta[4] = {-0.25 * (1 - xi), -0.25 * (1 + xi), 0.25 * (1 + xi), 0.25 * (1 - xi)};
  Vector3 g1{}, g2{};
  for (size_t a = 0; a < 4; ++a)
    for (size_t c = 0; c < 3; ++c) {
      g1[c] += dxi[a] * nodes[a][c];
      g2[c] += deta[a] * nodes[a][c];
    }
  const Vector3 r{x[0] - p.point[0], x[1] - p.point[1], x[2] - p.point[2]};
  EXPECT_NEAR(talus::sdk::dot(r, g1), 0.0, 1e-10);  // Newton to round-off on a smooth problem
  EXPECT_NEAR(talus::sdk::dot(r, g2), 0.0, 1e-10);
  EXPECT_GT(p.distance, 0.0);
}

TEST(ContactSdk, ProjectionOntoATriangle) {
  const std::array<Vector3, 4> nodes{Vector3{0, 0, 0}, Vector3{1, 0, 0}, Vector3{0, 1, 0}, Vector3{0, 1, 0}};
  const auto p = talus::sdk::project_onto_segment({0.2, 0.3, -0.1}, nodes, 3);
  EXPECT_NEAR(p.weights[0], 0.5, 1e-12);
  EXPECT_NEAR(p.weights[1], 0.2, 1e-12);
  EXPECT_NEAR(p.weights[2], 0.3, 1e-12);
  EXPECT_NEAR(p.distance, -0.1, 1e-12);
  EXPECT_TRUE(p.inside);
}

TEST(ContactSdk, PenaltyStiffnessAndFrictionFollowTheLsDynaFormulas) {
  // Solid face: f K A^2 / V = 0.1 * 2 * 4^2 / 8 = 0.4; shell face: f K A / d = 0.1 * 2 * 4 / 2.5.
  EXPECT_DOUBLE_EQ(talus::sdk::standard_penalty_stiffness(0.1, 2.0, 4.0, 8.0, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(talus::sdk::standard_penalty_stiffness(0.1, 2.0, 4.0, 0.0, 2.5), 0.32);
  // SOFT = 1: 0.1 * 0.5 * 2e-3 / 1e-4^2 = 1e4 exceeds the standard value, which it replaces.
  EXPECT_DOUBLE_EQ(talus::sdk::soft_constraint_stiffness(0.4, 0.1, 2e-3, 1e-4), 0.1 * 0.5 * 2e-3 / 1e-8);
  EXPECT_DOUBLE_EQ(talus::sdk::soft_constraint_stiffness(1e9, 0.1, 2e-3, 1e-4), 1e9);
  // mu = FD + (FS - FD) exp(-DC v): static at rest, towards dynamic as v grows, FS when DC = 0.
  EXPECT_DOUBLE_EQ(talus::sdk::friction_coefficient(0.8, 0.65, 2.0, 0.0), 0.8);
  EXPECT_NEAR(talus::sdk::friction_coefficient(0.8, 0.65, 2.0, 0.5), 0.65 + 0.15 * std::exp(-1.0), 1e-15);
  EXPECT_DOUBLE_EQ(talus::sdk::friction_coefficient(0.8, 0.65, 0.0, 10.0), 0.8);
}

}  // namespace
