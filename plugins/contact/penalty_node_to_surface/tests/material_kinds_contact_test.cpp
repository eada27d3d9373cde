// Requirement (small core, "no plugin names in the core"): contact works on a part of every solid
// material kind, because each kind states the bulk modulus of its penalty stiffness through the
// ABI (talus_material_properties) instead of the core looking for parameters named E, K or BULK.
// Before, contact on ligament_weiss, ligament_curve_solid, neo_hookean, mooney_rivlin,
// ogden_rubber, simplified_rubber and low_density_foam was refused ("gives no bulk modulus").
//
// The case, for each kind: a 10 mm block of 2 x 2 x 2 hexahedra (part 1, the kind under test)
// moves at 0.1 mm/ms along x onto a resting elastic block (part 2, E = 0.2 GPa, 10 x 20 x 20 mm,
// four times the mass) 0.05 mm away;
// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE between them. Nothing else acts along x, so the momentum
// of the two blocks stays to round-off while the contact forces act in equal and opposite pairs;
// the contact must stop the moving block (without contact it would keep all its momentum) with
// the faces overlapping by less than 1 % of the element size.
#include <test_support.hpp>

#include <talus/error.hpp>
#include <talus/plugin_host.hpp>
#include <talus/solver.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>

namespace {

using namespace talus::testing;

/// Card text of material 1 for each solid kind: stiffness of order 0.01 GPa, density 1e-6 kg/mm^3
/// (the parameter sets of the kinds' own tests where they need curves).
const std::map<std::string, std::string>& material_cards() {
  static const std::map<std::string, std::string> cards = {
      {"elastic", "*MAT_ELASTIC\n" + card({"1", "1e-6", "0.01", "0.3"})},
      {"viscoelastic", "*MAT_VISCOELASTIC\n" + card({"1", "1e-6", "0.02", "0.006", "0.003", "0.5"})},
      // PR 0.45: at 0.49 the moving block alone goes unstable at the default TSSFAC 0.9 (as an
      // elastic block of the same K and G does, later): the hexahedron's stable step estimate is
      // too large for nearly incompressible laws, a matter of the element, not of contact.
      {"mooney_rivlin", "*MAT_MOONEY-RIVLIN_RUBBER\n" + card({"1", "1e-6", "0.45", "0.002", "0.0005"})},
      {"ogden_rubber", "*MAT_OGDEN_RUBBER\n" + card({"1", "1.1e-6", "0.499", "0"}) +
                           card({number(6.3e-4), number(1.2e-6), number(-1.0e-5)}) +
                           card({"1.3", "5.0", "-2.0"})},
      {"neo_hookean", "*MAT_NEO_HOOKEAN\n" + card({"1", "1e-6", "0.003", "0.03"})},
      {"ligament_weiss",
       "*MAT_LIGAMENT_WEISS\n" +
           card({"1", "1.1e-6", number(1.44e-3), number(0.57e-3), "48.0", number(467.1e-3), "1.062", "0.1"}) +
           card({"0", "0", "1", "0"})},
      {"ligament_curve_solid",
       "*MAT_LIGAMENT_CURVE_SOLID\n" +
           card({"1", "1.1e-6", number(1.44e-3), "0.1", "3", "20.0", "30.0", "0"}) +
           card({"0", "0", "1", "0", "0"}) +
           curve_cards(3, {{0.0, 0.0}, {0.6, 0.02}, {1.2, 0.08}, {1.8, 0.16}, {3.0, 0.34}, {6.0, 0.79}})},
      {"piecewise_linear_plasticity", "*MAT_PIECEWISE_LINEAR_PLASTICITY\n" +
                                          card({"1", "1e-6", "0.01", "0.3", "0.001"}) + card({"0"}) +
                                          card({"0"}) + card({"0"})},
      {"plastic_kinematic",
       "*MAT_PLASTIC_KINEMATIC\n" + card({"1", "1e-6", "0.01", "0.3", "0.001", "0.0001", "0"}) + card({"0"})},
      // The foam of the foam kind's own tests, ten times stiffer (E 10 MPa, 0.5 MPa at 5 %), so
      // that it stops within the run as the other kinds do.
      {"low_density_foam",
       "*MAT_LOW_DENSITY_FOAM\n" + card({"1", "1e-6", "0.01", "3", "", "1.0", "", ""}) + card({""}) +
           curve_cards(3, {{0.0, 0.0}, {0.05, 5.0e-4}, {0.5, 8.0e-4}, {0.7, 2.0e-3}, {0.85, 1.0e-2}})},
      {"simplified_rubber",
       "*MAT_SIMPLIFIED_RUBBER/FOAM\n" + card({"1", "1e-6", "0.03"}) + card({"1.0", "1.0", "1.0", "3"}) +
           curve_cards(3, {{-0.5, -0.004}, {-0.2, -0.0012}, {0.0, 0.0}, {0.2, 0.0009}, {0.5, 0.002}})},
      {"null_material", "*MAT_NULL\n" + card({"1", "1e-6", "", "", "", "", "0.2", "0.3"})},
      {"rigid", "*MAT_RIGID\n" + card({"1", "1e-6", "0.2", "0.3"}) + card({"0"})},
  };
  return cards;
}

/// The contact bulk modulus each card gives, worked out by hand from the card's values (GPa):
/// K where the law has one, else E / (3 (1 - 2 min(nu, 0.49))), with E = 2 G (1 + nu) and the
/// small-strain G of a hyperelastic law.
double expected_contact_bulk_modulus(const std::string& kind) {
  const auto from_youngs = [](double e, double nu) { return e / (3.0 * (1.0 - 2.0 * std::min(nu, 0.49))); };
  const double mooney_shear = 2.0 * (0.002 + 0.0005);                               // 2 (A + B)
  const double ogden_shear = 0.5 * (6.3e-4 * 1.3 + 1.2e-6 * 5.0 + -1.0e-5 * -2.0);  // 1/2 sum mu_i alpha_i
  const std::map<std::string, double> expected = {
      {"elastic", from_youngs(0.01, 0.3)},
      {"viscoelastic", 0.02},
      {"mooney_rivlin", from_youngs(2.0 * mooney_shear * 1.45, 0.45)},
      {"ogden_rubber", from_youngs(2.0 * ogden_shear * 1.499, 0.499)},
      {"neo_hookean", 0.03},
      {"ligament_weiss", 0.1},
      {"ligament_curve_solid", 0.1},
      {"piecewise_linear_plasticity", from_youngs(0.01, 0.3)},
      {"plastic_kinematic", from_youngs(0.01, 0.3)},
      {"low_density_foam", 0.01 / 3.0},  // E / 3: the law's Poisson's ratio is 0
      {"simplified_rubber", 0.03},
      {"null_material", from_youngs(0.2, 0.3)},
      {"rigid", from_youngs(0.2, 0.3)},
  };
  return expected.at(kind);
}

struct CollisionOutcome {
  std::string termination;
  double contact_bulk_modulus = 0.0;  ///< as material 1 states it
  double momentum_start = 0.0;
  double largest_momentum_error = 0.0;  ///< relative to momentum_start
  double moving_momentum_end = 0.0;
  double deepest_overlap = 0.0;       ///< mm
  double front_face_speed_end = 0.0;  ///< mass-weighted mean x-velocity of the facing nodes, mm/ms
};

/// The moving block of material 1 (its cards) hits the resting elastic block; the run ends
/// `after_contact` ms after the faces meet.
CollisionOutcome collide(const std::string& moving_material_cards, double after_contact) {
  const double size = 10.0, gap = 0.05, speed = 0.1;
  BoxMesh moving, resting;
  moving.nx = moving.ny = moving.nz = 2;
  moving.size = {size, size, size};
  // The resting block is twice as wide, so that the moving face meets the middle of its face
  // (where edges line up, a node beyond an edge also lies in the plane of the side face: a
  // corner case of the pair selection, plugins/contact/README.md), with nodes facing nodes.
  resting = moving;
  resting.ny = resting.nz = 4;
  resting.size = {size, 2.0 * size, 2.0 * size};
  resting.first_node = 1001;
  resting.first_element = 1001;
  resting.part = 2;
  resting.origin = {size + gap, -0.5 * size, -0.5 * size};
  const double end_time = gap / speed + after_contact;
  const std::string deck =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + moving.cards() + resting.cards() +
      "*PART\nmoving block\n" + card({"1", "1", "1"}) + "*PART\nresting block\n" + card({"2", "1", "2"}) +
      "*SECTION_SOLID\n" + card({"1", "1"}) + moving_material_cards + "*MAT_ELASTIC\n" +
      card({"2", "1e-6", "0.2", "0.3"}) +
      node_set_cards(1, moving.nodes_where([](int, int, int) { return true; })) + "*INITIAL_VELOCITY\n" +
      card({"1"}) + card({number(speed)}) + "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n" + card({"1"}) +
      card({"1", "2", "3", "3"}) + card({"0", "0", "0", "0", "0"}) + card({"1"}) + "*END\n";
  auto run = prepare_run(deck);
  const auto momentum = [&run]() {
    const auto& v = run.solver->velocities()[0];
    const auto& m = run.solver->nodal_mass();
    return std::inner_product(v.begin(), v.end(), m.begin(), 0.0);
  };
  CollisionOutcome outcome;
  outcome.contact_bulk_modulus = run.model->materials.at(1).properties().contact_bulk_modulus;
  outcome.momentum_start = momentum();
  std::vector<std::pair<size_t, size_t>>
      facing;  // node (2, j, k) of the moving block, (0, j + 1, k + 1) of the other
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j)
      facing.emplace_back(run.model->nodes.index_of_id.at(moving.node_id(2, j, k)),
                          run.model->nodes.index_of_id.at(resting.node_id(0, j + 1, k + 1)));
  outcome.termination = run.solver->initial_error().empty() ? "normal" : run.solver->initial_error();
  try {
    while (outcome.termination == "normal" && run.solver->time() < end_time - 1e-9) {
      run.solver->step();
      const auto& x = run.solver->positions()[0];
      for (const auto& [a, b] : facing)
        outcome.deepest_overlap = std::max(outcome.deepest_overlap, x[a] - x[b]);
      outcome.largest_momentum_error =
          std::max(outcome.largest_momentum_error,
                   std::fabs(momentum() - outcome.momentum_start) / outcome.momentum_start);
    }
  } catch (const talus::RunError& error) {
    outcome.termination = error.what();
  }
  for (int64_t id : moving.nodes_where([](int, int, int) { return true; })) {
    const auto node = static_cast<size_t>(run.model->nodes.index_of_id.at(id));
    outcome.moving_momentum_end += run.solver->velocities()[0][node] * run.solver->nodal_mass()[node];
  }
  double face_momentum = 0.0, face_mass = 0.0;
  for (const auto& [node, other] : facing) {
    face_momentum += run.solver->velocities()[0][node] * run.solver->nodal_mass()[node];
    face_mass += run.solver->nodal_mass()[node];
  }
  outcome.front_face_speed_end = face_momentum / face_mass;
  return outcome;
}

TEST(MaterialKindsContact, EverySolidMaterialKindHasACase) {
  // A new solid kind without a case here fails this test, so contact on it gets checked too.
  const auto registry = builtin_registry();
  std::vector<std::string> missing;
  for (const talus::MaterialKindEntry& entry : registry->materials())
    if (entry.kind->kinematics != TALUS_KINEMATICS_ELONGATION &&
        material_cards().count(entry.kind->name) == 0)
      missing.push_back(entry.kind->name);
  if (material_cards().count("rigid") == 0) missing.push_back("rigid");
  EXPECT_TRUE(missing.empty()) << "solid material kinds without a contact case: "
                               << ::testing::PrintToString(missing);
}

class MaterialKindContact : public ::testing::TestWithParam<std::string> {};

TEST_P(MaterialKindContact, ABlockOfTheKindIsStoppedByContactWithoutPassingThrough) {
  // A null material without an equation of state carries no stress: contact stops the nodes of
  // its facing side, but not the block behind them (only its bulk viscosity pushes on). The run
  // ends 1.5 ms after impact, a few wave transits of the softest block (c about 30 mm/ms, 10 mm).
  const bool carries_stress = GetParam() != "null_material";
  const CollisionOutcome outcome = collide(material_cards().at(GetParam()), 1.5);
  std::printf(
      "%s: momentum error %.3g, moving block keeps %.3f of its momentum, its face %.3f of the speed, "
      "deepest overlap %.4f mm\n",
      GetParam().c_str(), outcome.largest_momentum_error,
      outcome.moving_momentum_end / outcome.momentum_start, outcome.front_face_speed_end / 0.1,
      outcome.deepest_overlap);
  EXPECT_EQ(outcome.termination, "normal");
  // The penalty takes the softer side's K, here always the moving block's, so a wrong modulus
  // would show only as a softer or stiffer contact: the value itself is checked (to round-off).
  EXPECT_NEAR(outcome.contact_bulk_modulus, expected_contact_bulk_modulus(GetParam()),
              1e-12 * expected_contact_bulk_modulus(GetParam()));
  ASSERT_GT(outcome.momentum_start, 0.0);
  // Contact forces come in equal and opposite pairs and nothing else acts along x: the total
  // momentum is conserved to round-off (1e-12 relative; 1e-15 measured).
  EXPECT_LT(outcome.largest_momentum_error, 1e-12);
  // The contact took at least half the moving block's momentum (without it, none is taken), or,
  // for the null material, half its facing nodes' speed.
  if (carries_stress)
    EXPECT_LT(outcome.moving_momentum_end, 0.5 * outcome.momentum_start);
  else
    EXPECT_LT(outcome.front_face_speed_end, 0.5 * 0.1);
  // Overlap: a pair takes the smaller of its two sides' penalties, 0.1 K A^2 / V with the softer
  // block's K; for the elastic block (K = 8.3 MPa, a 6.25e-5 kg face node) v sqrt(m / k) is
  // 0.012 mm (0.014 mm measured; 0.022 mm for the foam, the softest). The bound, 1 % of the 5 mm
  // element, is a third of the 0.15 mm the faces would overlap by the end without contact.
  EXPECT_LT(outcome.deepest_overlap, 0.01 * 5.0);
}

std::vector<std::string> kind_names() {
  std::vector<std::string> names;
  for (const auto& [name, cards] : material_cards()) names.push_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EverySolidKind, MaterialKindContact, ::testing::ValuesIn(kind_names()),
                         [](const ::testing::TestParamInfo<std::string>& parameter) {
                           return parameter.param;
                         });

}  // namespace
