// Requirement (contact issue, "must show"): self contact, a folded strip does not pass through
// itself (*CONTACT_AUTOMATIC_SINGLE_SURFACE).
//
// The strip: a solid strip folded into a U (2 mm hexahedra): a bottom arm (z 0..2 mm) and a top
// arm (z 8..10 mm), 30 mm long, joined at x = 0..4 mm by a fold of a much softer material (part
// 2, E = 1 kPa: a hinge), so the top arm can close on the bottom one. The top arm starts moving
// down at 1 mm/ms: it meets the bottom arm at t = 6 mm / 1 mm/ms = 6 ms. Both arms and the fold are one
// single-surface contact over the part set {1, 2}: nothing tells the contact which faces will
// meet.
// Checks: (1) the U at rest feels no contact force: the inner corners of the fold are concave,
// where a node lies next to the segments of the other arm of the corner, and the exclusion of a
// node's neighbourhood and the facing test must keep them out; (2) the closing top arm never
// passes through the bottom arm, and hands its momentum over.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace {

using namespace talus::testing;

constexpr double element = 2.0;  // mm
constexpr int n_long = 15, n_high = 5;

int64_t node_id(int i, int j, int k) {
  return 1 + i + (n_long + 1) * (j + 2 * k);
}

bool element_kept(int i, int k) {
  return k == 0 || k == n_high - 1 || i < 2;
}

/// The U: nodes, elements of part 1 (arms) and part 2 (fold), the part set, and node set 1 (the
/// top arm's nodes) moving down at `speed`.
std::string folded_strip_deck(double speed, double end_time) {
  std::map<int64_t, std::array<double, 3>> nodes;
  std::string elements = "*ELEMENT_SOLID\n";
  char line[200];
  int64_t element_id = 1;
  for (int k = 0; k < n_high; ++k)
    for (int i = 0; i < n_long; ++i) {
      if (!element_kept(i, k)) continue;
      const int64_t n[8] = {node_id(i, 0, k),         node_id(i + 1, 0, k), node_id(i + 1, 1, k),
                            node_id(i, 1, k),         node_id(i, 0, k + 1), node_id(i + 1, 0, k + 1),
                            node_id(i + 1, 1, k + 1), node_id(i, 1, k + 1)};
      const int part = (k == 0 || k == n_high - 1) ? 1 : 2;
      std::snprintf(line, sizeof(line), "%8lld%8d", static_cast<long long>(element_id++), part);
      elements += line;
      for (int64_t id : n) {
        std::snprintf(line, sizeof(line), "%8lld", static_cast<long long>(id));
        elements += line;
      }
      elements += "\n";
      for (int dk = 0; dk <= 1; ++dk)
        for (int dj = 0; dj <= 1; ++dj)
          for (int di = 0; di <= 1; ++di)
            nodes[node_id(i + di, dj, k + dk)] = {element * (i + di), 2.0 * element * dj, element * (k + dk)};
    }
  std::string node_cards = "*NODE\n";
  std::vector<int64_t> top;
  for (const auto& [id, x] : nodes) {
    std::snprintf(line, sizeof(line), "%8lld%16.9g%16.9g%16.9g\n", static_cast<long long>(id), x[0], x[1],
                  x[2]);
    node_cards += line;
    if (x[2] >= element * (n_high - 1) - 1e-9) top.push_back(id);
  }
  return "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + node_cards + elements +
         elastic_part_cards(1e-6, 0.01, 0.3) + "*PART\nfold\n" + card({"2", "1", "2"}) + "*MAT_ELASTIC\n" +
         card({"2", "1e-6", "1e-6", "0.3"}) + "*SET_PART_LIST\n" + card({"1"}) + card({"1", "2"}) +
         node_set_cards(1, top) + "*INITIAL_VELOCITY\n" + card({"1"}) + card({"0", "0", number(-speed)}) +
         "*CONTACT_AUTOMATIC_SINGLE_SURFACE_ID\n" + card({"1"}) + card({"1", "", "2"}) + card({"0"}) +
         card({"1"}) + "*END\n";
}

TEST(SingleSurfaceContact, FoldedStripAtRestFeelsNoContactForce) {
  TemporaryFolder folder("single_surface_rest");
  talus::RunOptions options;
  options.output_directory = folder.path();
  auto run = prepare_run(folded_strip_deck(0.0, 0.2), options);
  const auto summary = run.solver->run();
  ASSERT_EQ(summary.termination, "normal") << summary.reason;
  // No force at all: exactly zero, since no pair may form (a pair with the node on the plane of a
  // neighbouring segment would carry no force either, but the first contact time would be set).
  ASSERT_EQ(summary.contact_first_times.size(), 1u);
  EXPECT_LT(summary.contact_first_times[0].second, 0.0);
  const auto history = read_csv(folder / "histories" / "contact_1.csv");
  for (size_t row = 0; row < history.rows(); ++row) EXPECT_EQ(history["slave_fz"][row], 0.0);
}

TEST(SingleSurfaceContact, FoldedStripClosingOnItselfDoesNotPassThrough) {
  const double speed = 1.0, end_time = 9.0;
  auto run = prepare_run(folded_strip_deck(speed, end_time));
  const auto index = [&](int i, int j, int k) {
    return static_cast<size_t>(run.model->nodes.index_of_id.at(node_id(i, j, k)));
  };
  double deepest = 0.0, closest = 1e30;
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    const auto& z = run.solver->positions()[2];
    // The top arm's underside (k = 4) over the bottom arm's top (k = 1), beyond the fold.
    for (int i = 2; i <= n_long; ++i)
      for (int j = 0; j <= 1; ++j) {
        const double gap = z[index(i, j, n_high - 1)] - z[index(i, j, 1)];
        deepest = std::max(deepest, -gap);
        closest = std::min(closest, gap);
      }
  }
  double momentum = 0.0, start_momentum = 0.0;
  for (int i = 2; i <= n_long; ++i)
    for (int j = 0; j <= 1; ++j)
      for (int k = n_high - 1; k <= n_high; ++k)
        start_momentum -= run.solver->nodal_mass()[index(i, j, k)] * speed;
  for (int i = 2; i <= n_long; ++i)
    for (int j = 0; j <= 1; ++j)
      for (int k = n_high - 1; k <= n_high; ++k)
        momentum += run.solver->nodal_mass()[index(i, j, k)] * run.solver->velocities()[2][index(i, j, k)];
  std::printf("folded strip: closest gap %.3g mm, deepest %.3g mm (h = %.3g mm), top arm momentum %.3g\n",
              closest, deepest, element, momentum);
  // The arms met (free flight would close the 6 mm gap by 6 ms and go on through) ...
  EXPECT_LT(closest, 0.1 * element);
  // ... and the top arm did not pass through: the penalty 0.1 K A^2 / V stops a body at speed v
  // within about 16 (v / c) h (the estimate the two-block test checks), 0.16 h here at v / c =
  // 1 / 100; passing through would take 2 h (the arm's thickness). Limit: a quarter of h.
  EXPECT_LT(deepest, 0.25 * element);
  // The arms exchanged momentum (equal masses, nearly elastic, the whole U free: the top arm
  // nearly stops and the bottom arm goes on down, as the two colliding blocks do): the top arm
  // keeps less than half of what it had.
  EXPECT_LT(std::fabs(momentum), 0.5 * std::fabs(start_momentum));
}

}  // namespace

namespace {

// Requirement (contact issue, "must show"): a folding shell strip does not pass through itself.
//
// A strip of Belytschko-Tsay shells, 100 x 10 mm, t = 1 mm (40 x 4 elements of 2.5 mm),
// rubber-like (E = 5 MPa, rho = 1000 kg/m^3, c = 71 m/s), lies in the plane z = 0. Its first
// 50 mm are held (the table); the part beyond x = 60 mm is thrown up and over by an initial
// rotation about the line x = 60, z = 0 (the axis -y), at omega = 0.25 rad/ms (tip at 10 m/s):
// its kinetic energy (0.5 (m L^2 / 3) omega^2 = 6.7 mJ for L = 40 mm) is 3 times what bending a
// 10 mm long fold through 180 degrees stores (pi^2 E I / (2 l) = 2.1 mJ), so it folds over in
// about pi / omega = 13 ms and lands on the held part. One *CONTACT_AUTOMATIC_SINGLE_SURFACE over
// the strip, given as SSID = 0 (every part, LS-DYNA's meaning for single surface contact): the
// strip is two parts, x < 50 mm and beyond, so a contact of one part only would let the halves
// pass. Each shell is two-sided, its contact surface t/2 from the mid-surface on either side, so
// two layers touch when their mid-surfaces are t apart. SFS = SFM = 4: the standard penalty
// 0.1 K A / d of these soft thin shells would let a layer landing at 10 m/s sink about 0.6 t into
// the other (v sqrt(m_r / k), below), the usual case for raising SFS, SFM in LS-DYNA. TSSFAC 0.6:
// the lightest pair (a corner node on an edge segment, m_r = 1.0e-6 kg) on that spring,
// k = 2.95e-3 kN/mm, is stable below 2 sqrt(m_r / k) = 0.037 ms, twice the step (0.018 ms).
constexpr int strip_nx = 40, strip_ny = 4;
constexpr double strip_length = 100.0, strip_width = 10.0, strip_thickness = 1.0;  // mm
constexpr double strip_element = strip_length / strip_nx;

int64_t strip_node(int i, int j) {
  return 1 + i + (strip_nx + 1) * j;
}

/// The strip deck; `contact_card` is the contact keyword and its cards (empty: none).
std::string folding_strip_deck(double end_time, const std::string& contact_card) {
  std::string text = "*KEYWORD\n*CONTROL_TERMINATION\n" + card({number(end_time)}) + "*CONTROL_TIMESTEP\n" +
                     card({"0.0", "0.6"}) + "*NODE\n";
  char line[160];
  std::vector<int64_t> held, thrown;
  for (int j = 0; j <= strip_ny; ++j)
    for (int i = 0; i <= strip_nx; ++i) {
      const double x = strip_element * i;
      std::snprintf(line, sizeof(line), "%8lld%16.9g%16.9g%16.9g\n", static_cast<long long>(strip_node(i, j)),
                    x, strip_width * j / strip_ny, 0.0);
      text += line;
      if (x <= 50.0 + 1e-9) held.push_back(strip_node(i, j));
      if (x > 60.0 + 1e-9) thrown.push_back(strip_node(i, j));
    }
  text += "*ELEMENT_SHELL\n";
  int64_t shell_id = 1;
  for (int j = 0; j < strip_ny; ++j)
    for (int i = 0; i < strip_nx; ++i) {
      std::snprintf(line, sizeof(line), "%8lld%8d%8lld%8lld%8lld%8lld\n", static_cast<long long>(shell_id++),
                    i < strip_nx / 2 ? 1 : 2, static_cast<long long>(strip_node(i, j)),
                    static_cast<long long>(strip_node(i + 1, j)),
                    static_cast<long long>(strip_node(i + 1, j + 1)),
                    static_cast<long long>(strip_node(i, j + 1)));
      text += line;
    }
  text += "*PART\nheld half\n" + card({"1", "1", "1"}) + "*PART\nthrown half\n" + card({"2", "1", "1"}) +
          "*SECTION_SHELL\n" + card({"1", "2", number(5.0 / 6.0), "3"}) + card({number(strip_thickness)}) +
          "*MAT_ELASTIC\n" + card({"1", "1e-6", "0.005", "0.3"});
  text += node_set_cards(1, held) + "*BOUNDARY_SPC_SET\n" + card({"1", "0", "1", "1", "1", "1", "1", "1"});
  text += node_set_cards(2, thrown) + "*INITIAL_VELOCITY_GENERATION\n" + card({"2", "3", "0.25"}) +
          card({"60", "0", "0", "0", "-1", "0"});
  return text + contact_card + "*END\n";
}

/// Over the run, every cycle: the smallest distance of a strip node from the mid-surface of a
/// segment it projects onto, among the segments more than 4 elements (10 mm) away along the
/// strip (nearer ones are the node's own fold, whose distance its bending sets, not the contact).
struct FoldingStripRun {
  double closest = 1e30;     // mm
  double energy_error = 0;   // largest |E(t) - W(t) - E(0)| / E(0)
  double lowest_tip = 1e30;  // z of the strip's end: below 0 it has gone round past the table
  int side_type = -1;        // SSTYP of the contact as read (5: every part)
};

FoldingStripRun run_folding_strip(const std::string& contact_card) {
  const double end_time = 24.0;
  auto run = prepare_run(folding_strip_deck(end_time, contact_card));
  std::vector<size_t> index;
  std::vector<double> x_reference;
  for (int j = 0; j <= strip_ny; ++j)
    for (int i = 0; i <= strip_nx; ++i) {
      index.push_back(static_cast<size_t>(run.model->nodes.index_of_id.at(strip_node(i, j))));
      x_reference.push_back(strip_element * i);
    }
  const auto position = [&](size_t k) {
    const auto& x = run.solver->positions();
    return std::array<double, 3>{x[0][index[k]], x[1][index[k]], x[2][index[k]]};
  };
  const auto local = [](int i, int j) { return static_cast<size_t>(i + (strip_nx + 1) * j); };
  FoldingStripRun result;
  if (!run.model->contacts.empty()) result.side_type = run.model->contacts[0].slave_type;
  const double start_energy = run.solver->energy().total();
  while (run.solver->time() < end_time - 1e-9) {
    run.solver->step();
    const auto energy = run.solver->energy();
    result.energy_error = std::max(
        result.energy_error, std::fabs(energy.total() - energy.external_work - start_energy) / start_energy);
    result.lowest_tip = std::min(result.lowest_tip, position(local(strip_nx, 0))[2]);
    for (int j = 0; j < strip_ny; ++j)
      for (int i = 0; i < strip_nx; ++i) {
        const std::array<size_t, 4> corners{local(i, j), local(i + 1, j), local(i + 1, j + 1),
                                            local(i, j + 1)};
        const double centre = strip_element * (i + 0.5);
        // The quadrilateral as two triangles (0 1 2) and (0 2 3): the distance from their planes
        // where the node's projection falls inside.
        for (const auto& triangle : {std::array<size_t, 3>{0, 1, 2}, std::array<size_t, 3>{0, 2, 3}}) {
          const auto a = position(corners[triangle[0]]), b = position(corners[triangle[1]]),
                     c = position(corners[triangle[2]]);
          const std::array<double, 3> e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
              e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
          std::array<double, 3> n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                  e1[0] * e2[1] - e1[1] * e2[0]};
          const double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          for (double& v : n) v /= area2;
          const double a11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2],
                       a12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2],
                       a22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2], det = a11 * a22 - a12 * a12;
          for (size_t k = 0; k < index.size(); ++k) {
            if (std::fabs(x_reference[k] - centre) <= 4.0 * strip_element) continue;
            const auto p = position(k);
            const std::array<double, 3> d{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
            const double b1 = d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2],
                         b2 = d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2];
            const double s = (a22 * b1 - a12 * b2) / det, t = (a11 * b2 - a12 * b1) / det;
            if (s < 0.0 || t < 0.0 || s + t > 1.0) continue;
            result.closest = std::min(result.closest, std::fabs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]));
          }
        }
      }
  }
  std::printf(
      "folding strip (%s): closest node to a far segment's mid-surface %.3f mm (t = %.1f mm), "
      "lowest tip z %.2f mm, energy balance error %.2f %%, %lld cycles\n",
      contact_card.empty() ? "no contact" : "single surface", result.closest, strip_thickness,
      result.lowest_tip, 100.0 * result.energy_error, static_cast<long long>(run.solver->cycle()));
  return result;
}

std::string strip_single_surface(const std::string& side_card) {
  return "*CONTACT_AUTOMATIC_SINGLE_SURFACE_ID\n" + card({"1"}) + side_card + card({"0"}) + card({"4", "4"});
}

TEST(SingleSurfaceContact, FoldingShellStripDoesNotPassThroughItself) {
  const FoldingStripRun folded = run_folding_strip(strip_single_surface(card({"0"})));
  EXPECT_EQ(folded.side_type, 5);  // SSID = 0 read as every part
  // The layers meet at mid-surface distance t less the penalty's give: a node of the landing
  // layer at v <= 10 mm/ms (the tip's speed; bending has taken some of it) on k = 2.95e-3 kN/mm
  // with m_r = rho A t / 2 = 3.1e-6 kg sinks at most v sqrt(m_r / k) = 0.32 mm, so the
  // mid-surfaces stay at least 0.68 t apart. Bound: half the thickness (passing through is 0).
  EXPECT_GT(folded.closest, 0.5 * strip_thickness);
  // No damping or friction: the penalty springs give back what they take, to the time
  // discretisation error of a force that starts within a step (a landing node moves 0.18 mm per
  // step against the 1 mm band); it falls with the step (measured with SFS = SFM = 1: 0.72, 0.32,
  // 0.15 % at TSSFAC 0.9, 0.6, 0.4), the mark of the integration, not of energy made by the
  // contact. Bound 2 % of the start energy.
  EXPECT_LT(folded.energy_error, 0.02);
}

/// *SET_SHELL_LIST_TITLE 9 of the strip's shells 1 .. 160 whose column i (along the strip) is in
/// [i_from, i_to].
std::string strip_shell_set(int i_from, int i_to) {
  std::string text = "*SET_SHELL_LIST_TITLE\nstrip shells\n" + card({"9"});  // _TITLE: a title card first
  std::vector<std::string> ids;
  for (int j = 0; j < strip_ny; ++j)
    for (int i = i_from; i <= i_to; ++i) ids.push_back(integer(1 + i + strip_nx * j));
  for (size_t k = 0; k < ids.size(); k += 8)
    text += card(
        std::vector<std::string>(ids.begin() + static_cast<std::ptrdiff_t>(k),
                                 ids.begin() + static_cast<std::ptrdiff_t>(std::min(k + 8, ids.size()))));
  return text;
}

// SSTYP 1 on the single surface card: the strip's shells as a *SET_SHELL_LIST, both halves (the
// bounds of the test above).
TEST(SingleSurfaceContact, FoldingShellStripAsAShellSet) {
  const FoldingStripRun folded =
      run_folding_strip(strip_shell_set(0, strip_nx - 1) + strip_single_surface(card({"9", "", "1"})));
  EXPECT_EQ(folded.side_type, 1);
  EXPECT_GT(folded.closest, 0.5 * strip_thickness);
  EXPECT_LT(folded.energy_error, 0.02);
}

// The side is the set's shells only: a set of the held half alone leaves the thrown half out of
// the contact, and it passes through (the bounds of the test below). A test of its own, so that
// ctest -j2 runs it beside the one above.
TEST(SingleSurfaceContact, FoldingShellStripWithAShellSetOfTheHeldHalfPassesThrough) {
  const FoldingStripRun held_only =
      run_folding_strip(strip_shell_set(0, strip_nx / 2 - 1) + strip_single_surface(card({"9", "", "1"})));
  EXPECT_LT(held_only.closest, 0.25 * strip_thickness);
  EXPECT_LT(held_only.lowest_tip, -strip_thickness);
}

// The check can fail: without the contact the thrown part swings on through the held one (the
// same measure comes within a quarter thickness of a far mid-surface, and the tip ends below it).
TEST(SingleSurfaceContact, FoldingShellStripWithoutContactPassesThroughItself) {
  const FoldingStripRun free = run_folding_strip("");
  EXPECT_LT(free.closest, 0.25 * strip_thickness);
  EXPECT_LT(free.lowest_tip, -strip_thickness);
}

}  // namespace
