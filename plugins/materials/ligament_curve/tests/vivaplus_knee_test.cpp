// The VIVA+ open human body model's knee ligament force-elongation curves
// (data/tissue/vivaplus_knee_ligament_force_elongation.csv, the repository's reference data)
// reproduced by *MAT_LIGAMENT_CURVE on discrete ligaments pulled slowly in a deck:
// each ligament as VIVA+ models it, n_beams_in_model parallel springs whose curve is the file's
// raw curve under the file's SFA / SFO (as *DEFINE_CURVE scales it), with the model pre-strain
// of the file's header as PRESTR (VIVA+ shifts its curves by that pretension length, OFFA).
// The whole ligament's force (sum of its springs) must follow n_beams * SFO * raw(e / SFA) with
// e the ligament's elongation from its slack length, within 2 %.
#include "discrete_deck.hpp"
#include "reference_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

namespace {

using talus::testing::card;
using talus::testing::number;
using talus::testing::prepare_run;
using talus::testing::SpringBlockDeck;

/// One curve of the file: its ligament, spring count, scale factors and raw points.
struct LigamentCurveData {
  int64_t lcid = 0;
  std::string ligament;
  int n_beams = 1;
  std::string note;
  double sfa = 1.0, sfo = 1.0;
  std::vector<double> elongation, force;
};

/// Splits one CSV line, honouring double quotes around fields that hold commas.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

/// The number that follows "<name> " in text (std::strtod reads it), or `otherwise` if absent.
/// Plain string search rather than std::regex: g++ 12's <regex> trips -Wmaybe-uninitialized
/// inside libstdc++ under -O2 with the sanitizers, which -Werror turns into a build failure.
double number_after(const std::string& text, const std::string& name, double otherwise) {
  const size_t at = text.find(name + " ");
  if (at == std::string::npos) return otherwise;
  const char* begin = text.c_str() + at + name.size() + 1;
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  return end == begin ? otherwise : value;
}

double scale_in(const std::string& note, const std::string& name) {
  return number_after(note, name, 1.0);
}

struct VivaFile {
  std::map<int64_t, LigamentCurveData> curves;
  std::map<std::string, double> prestrain;  ///< by ligament (MCL, LCL, ACL, PCL, PL), as a fraction
};

VivaFile read_viva_file() {
  const std::string path =
      talus::reference_data::file("tissue/vivaplus_knee_ligament_force_elongation.csv").string();
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error("cannot read " + path);
  VivaFile file;
  std::map<std::string, std::string> note_of;
  for (std::string line; std::getline(stream, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.find("pre-strain") == std::string::npos) continue;
      for (const char* ligament : {"MCL", "LCL", "ACL", "PCL", "PL"}) {
        const double percent = number_after(line, ligament, NAN);
        if (!std::isnan(percent)) file.prestrain[ligament] = percent / 100.0;
      }
      continue;
    }
    if (line.rfind("lcid", 0) == 0) continue;  // the header
    const auto fields = split_csv(line);
    if (fields.size() != 6) throw std::runtime_error("unexpected line in " + path + ": " + line);
    LigamentCurveData& curve = file.curves[std::stoll(fields[0])];
    curve.lcid = std::stoll(fields[0]);
    curve.ligament = fields[1];
    curve.n_beams = std::stoi(fields[2]);
    curve.note = fields[3];
    note_of[curve.ligament] = fields[3];
    curve.elongation.push_back(std::stod(fields[4]));
    curve.force.push_back(std::stod(fields[5]));
  }
  for (auto& [lcid, curve] : file.curves) {
    std::string note = curve.note;
    if (note.rfind("as ", 0) == 0) note = note_of.at(note.substr(3));  // "as MCL"
    curve.sfa = scale_in(note, "SFA");
    curve.sfo = scale_in(note, "SFO");
  }
  return file;
}

/// The ligament group of a curve's name, as the header names the pre-strains.
std::string group_of(const std::string& ligament) {
  if (ligament.rfind("patellar", 0) == 0) return "PL";
  return ligament.substr(0, 3);
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  for (size_t k = 0; k + 1 < x.size(); ++k)
    if (at <= x[k + 1]) return y[k] + (y[k + 1] - y[k]) * (at - x[k]) / (x[k + 1] - x[k]);
  return y.back();
}

TEST(VivaPlusKnee, LigamentCurvesAreReproducedOnDiscreteLigaments) {
  const VivaFile file = read_viva_file();
  ASSERT_EQ(file.curves.size(), 7u);  // MCL, LCL, two ACL bundles, two PCL bundles, PL
  std::set<std::string> groups_checked;
  for (const auto& [lcid, curve] : file.curves) {
    SCOPED_TRACE(curve.ligament);
    const std::string group = group_of(curve.ligament);
    ASSERT_TRUE(file.prestrain.count(group)) << "no pre-strain for " << group << " in the file's header";
    ASSERT_LE(curve.n_beams, 4);
    const double prestrain = file.prestrain.at(group);
    SpringBlockDeck deck;
    deck.n_springs = curve.n_beams;
    deck.anchor_distance = 30.0;  // the ligament's length in this deck; PRESTR is relative to it
    deck.end_time = 5.0;
    // *DEFINE_CURVE LCID SIDR SFA SFO with the raw points, as the model's deck gives them.
    std::string curve_text =
        "*DEFINE_CURVE\n" + card({std::to_string(lcid), "0", number(curve.sfa), number(curve.sfo)});
    char line[64];
    for (size_t k = 0; k < curve.elongation.size(); ++k) {
      std::snprintf(line, sizeof(line), "%20.12e%20.12e\n", curve.elongation[k], curve.force[k]);
      curve_text += line;
    }
    deck.material_cards =
        "*MAT_LIGAMENT_CURVE\n" + card({"1", std::to_string(lcid), "0", number(prestrain)}) + curve_text;
    // Pulled slowly (prescribed, so quasi-static by construction) to the file's last tabulated
    // elongation below its far extrapolation point.
    const double pretension = prestrain * deck.anchor_distance;
    const double last = curve.sfa * curve.elongation[curve.elongation.size() - 2];
    auto run = prepare_run(
        deck.cards() + deck.prescribed_block(2, {{0.0, 0.0}, {deck.end_time, last - pretension}}) + "*END\n");
    double largest_relative = 0.0, largest_force = 0.0;
    int compared = 0;
    while (run.solver->time() < deck.end_time) {
      run.solver->step();
      double total = 0.0;
      for (int k = 0; k < curve.n_beams; ++k) total += run.solver->element_stress(k + 1)[0];
      const double e = talus::testing::spring_elongation(run, 0) + pretension;
      const double expected =
          curve.n_beams * curve.sfo * interpolate(curve.elongation, curve.force, e / curve.sfa);
      largest_force = std::max(largest_force, expected);
      if (expected > 0.0) {
        largest_relative = std::max(largest_relative, std::fabs(total - expected) / expected);
        ++compared;
      }
    }
    std::printf(
        "%-22s %d spring(s), SFA %g, SFO %g, pre-strain %.1f %%: %d points up to %.4g kN, largest "
        "relative error %.2g\n",
        curve.ligament.c_str(), curve.n_beams, curve.sfa, curve.sfo, 100.0 * prestrain, compared,
        largest_force, largest_relative);
    EXPECT_GT(compared, 100);
    EXPECT_LT(largest_relative, 0.02);  // the 2 %
    groups_checked.insert(group);
  }
  EXPECT_EQ(groups_checked, (std::set<std::string>{"MCL", "LCL", "ACL", "PCL", "PL"}));
}

}  // namespace
