// talus_knee_deck: writes the knee four-point valgus bending case into a folder:
//   knee.k          the keyword deck (both ligament laws defined; *PARAMETER law picks one)
//   knee_study.yaml the study: two runs, law A (VIVA+ curves) and law B (Blankevoort 1991)
//   knee_roles.yaml the role bindings of the model's channels (for the study's injury: section)
//
//   talus_knee_deck --out DIR [--ligament-law curve|blankevoort] [--param NAME=VALUE]...
//                   [--data VIVAPLUS_CSV] [--anthropometry DELEVA_CSV]
// The two files default to the reference data of data/ (models/reference_data).
//
// The study's injury: section evaluates a ligament_rupture criterion per ligament and the load
// cell's bending moment after each run (injury.json); its report: section declares the
// moment-angle plot that `talus report` and `talus compare` draw.
//
// The geometry, the rig and every property are in knee_dimensions.hpp and knee_ligaments.cpp
// with their sources; the README of this folder explains the model and its simplifications.
#include "knee_dimensions.hpp"
#include "knee_landmarks.hpp"
#include "knee_mesh.hpp"
#include "reference_data.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace talus::knee {
namespace {

// Part ids (see the README's part table).
enum PartId : int {
  femur_part = 1,
  condyle_part = 2,
  tibia_part = 3,
  plateau_part = 4,
  fibula_part = 5,
  femur_cup_part = 6,
  tibia_cup_part = 7,
  femur_beam_part = 8,
  tibia_beam_part = 9,
  load_cell_part = 10,
  slider_part = 11,
  ground_part = 12
};

/// A comma-separated card line from numbers and words.
std::string card(std::initializer_list<std::string> fields) {
  std::string line;
  for (const std::string& field : fields) {
    if (!line.empty()) line += ',';
    line += field;
  }
  line += '\n';
  return line;
}
std::string num(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}
std::string num(int value) {
  return std::to_string(value);
}

/// A node set card block.
std::string node_set(int id, const std::vector<int>& nodes) {
  std::ostringstream out;
  out << "*SET_NODE_LIST\n" << id << "\n";
  for (size_t i = 0; i < nodes.size(); ++i)
    out << nodes[i] << ((i % 8 == 7 || i + 1 == nodes.size()) ? "\n" : ",");
  return out.str();
}

/// The VIVA+ curves (LCID -> elongation mm, force N) from the reference data file
/// data/tissue/vivaplus_knee_ligament_force_elongation.csv, or the file given with --data.
std::map<int, std::vector<std::pair<double, double>>> read_vivaplus_curves(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read the VIVA+ ligament curves " + path +
                             " (give the file with --data)");
  std::map<int, std::vector<std::pair<double, double>>> curves;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("lcid", 0) == 0) continue;
    // lcid,ligament,n,"note with, commas",elongation,force: the last two fields are the values.
    const size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    if (last == std::string::npos || before == std::string::npos) continue;
    const int id = std::atoi(line.substr(0, line.find(',')).c_str());
    curves[id].emplace_back(std::atof(line.substr(before + 1, last - before - 1).c_str()),
                            std::atof(line.substr(last + 1).c_str()));
  }
  return curves;
}

struct Options {
  std::filesystem::path out;
  int law = 1;  // 1 curve (A), 2 blankevoort (B)
  // The VIVA+ ligament curves; empty: the reference data file (reference_data.hpp).
  std::string data;
  // de Leva 1996 segment lengths, for the valgus angle's mid-femur and mid-tibia landmarks;
  // empty: the reference data file.
  std::string anthropometry;
  KneeParameters parameters;
};

void set_parameter(KneeParameters& p, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    throw std::runtime_error("--param expects NAME=VALUE, got '" + assignment + "'");
  const std::string name = assignment.substr(0, eq);
  char* end = nullptr;
  const double value = std::strtod(assignment.c_str() + eq + 1, &end);
  if (end == assignment.c_str() + eq + 1 || *end != '\0')
    throw std::runtime_error("--param " + name + ": not a number");
  std::map<std::string, double*> table = {{"femur_epicondylar_width", &p.femur_epicondylar_width},
                                          {"condyle_width", &p.condyle_width},
                                          {"condyle_coronal_radius", &p.condyle_coronal_radius},
                                          {"plateau_width", &p.plateau_width},
                                          {"plateau_depth", &p.plateau_depth},
                                          {"femur_shaft_diameter", &p.femur_shaft_diameter},
                                          {"tibia_shaft_diameter", &p.tibia_shaft_diameter},
                                          {"bone_length", &p.bone_length},
                                          {"cup_depth", &p.cup_depth},
                                          {"bone_density", &p.bone_density},
                                          {"bone_modulus", &p.bone_modulus},
                                          {"pivot_distance", &p.pivot_distance},
                                          {"knee_angle_rate", &p.knee_angle_rate},
                                          {"ramp_time", &p.ramp_time},
                                          {"end_time", &p.end_time},
                                          {"load_cell_side", &p.load_cell_side},
                                          {"load_cell_length", &p.load_cell_length},
                                          {"contact_damping", &p.contact_damping},
                                          {"mcl_failure_strain", &p.mcl_failure_strain},
                                          {"lcl_failure_strain", &p.lcl_failure_strain},
                                          {"acl_failure_strain", &p.acl_failure_strain},
                                          {"pcl_failure_strain", &p.pcl_failure_strain},
                                          {"stature", &p.stature}};
  if (name == "mesh") {
    p.mesh = static_cast<int>(value);
    if (p.mesh < 1 || p.mesh != value) throw std::runtime_error("--param mesh: a whole number >= 1");
    return;
  }
  const auto found = table.find(name);
  if (found == table.end()) throw std::runtime_error("--param: unknown parameter '" + name + "'");
  *found->second = value;
}

/// The ligament parts: one per ligament and curve (a bundle with its own VIVA+ curve).
struct Bundle {
  const Ligament* ligament;
  int part;
  int curve;
  std::vector<size_t> fibres;
};

std::vector<Bundle> bundles_of(const std::vector<Ligament>& ligaments) {
  std::vector<Bundle> bundles;
  for (size_t l = 0; l < ligaments.size(); ++l) {
    const Ligament& ligament = ligaments[l];
    for (size_t c = 0; c < ligament.curve_ids.size(); ++c) {
      Bundle bundle{&ligament, static_cast<int>(10 * (l + 2) + 1 + c), ligament.curve_ids[c], {}};
      for (size_t f = 0; f < ligament.fibres.size(); ++f)
        if (std::min(f, ligament.curve_ids.size() - 1) == c) bundle.fibres.push_back(f);
      bundles.push_back(bundle);
    }
  }
  return bundles;
}

void write_case(const Options& options) {
  const KneeParameters& p = options.parameters;
  const std::vector<Ligament> ligaments = knee_ligaments(p);
  const std::vector<Bundle> bundles = bundles_of(ligaments);
  const auto curves = read_vivaplus_curves(options.data);
  const AngleLandmarks landmarks = angle_landmarks(p, options.anthropometry);
  const int m = p.mesh;
  Mesh mesh;
  std::ostringstream deck;

  // --- Femur (rigid): shaft, distal block, two condyles with a curved bearing surface ---
  const double hf = 0.5 * p.femur_shaft_diameter * std::sqrt(std::numbers::pi) / 2.0;  // square of equal area
  const double ht = 0.5 * p.tibia_shaft_diameter * std::sqrt(std::numbers::pi) / 2.0;
  const double we = 0.5 * p.femur_epicondylar_width, wp = 0.5 * p.plateau_width, dp = 0.5 * p.plateau_depth;
  const double notch =
      0.5 * (p.femur_epicondylar_width - 2.0 * p.condyle_width - 2.0 * 6.0);  // 6 mm epicondyle rim
  mesh.box(femur_part, {-p.bone_length, -hf, -hf}, {-50.0, hf, hf}, {3 * m, m, m});
  mesh.box(femur_part, {-50.0, -we, -dp}, {-10.0, we, dp}, {m, 2 * m, m});
  for (double side : {-1.0, 1.0}) {
    const double centre = side * (notch + 0.5 * p.condyle_width);
    const double r = p.condyle_coronal_radius;
    // The bottom face (x = 0) follows a circle of radius r in the coronal plane; the top (x = -10) stays
    // flat.
    const auto shape = [centre, r](const Point& x) {
      Point y = x;
      const double dy = x[1] - centre;
      y[0] = x[0] + (x[0] + 10.0) / 10.0 * (-(r - std::sqrt(r * r - dy * dy)));
      return y;
    };
    mesh.box(condyle_part, {-10.0, centre - 0.5 * p.condyle_width, -dp},
             {0.0, centre + 0.5 * p.condyle_width, dp}, {m, 6 * m, 4 * m}, shape);
  }
  // --- Tibia (rigid): plateau (the contact surface), metaphysis, shaft; fibula head ---
  mesh.box(plateau_part, {0.0, -wp, -dp}, {10.0, wp, dp}, {m, 8 * m, 5 * m});
  mesh.box(tibia_part, {10.0, -wp + 3.0, -dp + 2.0}, {60.0, wp - 3.0, dp - 2.0}, {m, 2 * m, m});
  mesh.box(tibia_part, {60.0, -ht, -ht}, {p.bone_length, ht, ht}, {3 * m, m, m});
  mesh.box(fibula_part, {12.0, -wp - 8.0, -20.0}, {45.0, -wp + 4.0, -4.0}, {m, m, m});
  // --- Cups (rigid steel, 76 mm deep), beams (rigid aluminium), load cell (elastic steel) ---
  const double cup = 25.0, beam = 25.0, lc = 0.5 * p.load_cell_side, lcl = p.load_cell_length;
  mesh.box(femur_cup_part, {-p.bone_length, -cup, -cup}, {-p.bone_length + p.cup_depth, cup, cup},
           {2 * m, 2 * m, 2 * m});
  mesh.box(tibia_cup_part, {p.bone_length - p.cup_depth, -cup, -cup}, {p.bone_length, cup, cup},
           {2 * m, 2 * m, 2 * m});
  mesh.box(femur_beam_part, {-p.pivot_distance, -beam, -beam}, {-p.bone_length, beam, beam}, {4 * m, m, m});
  const std::array<int, 3> cell{2 * m, 3 * m, 3 * m};
  const std::vector<int> cell_nodes =
      mesh.box(load_cell_part, {p.bone_length, -lc, -lc}, {p.bone_length + lcl, lc, lc}, cell);
  mesh.box(tibia_beam_part, {p.bone_length + lcl, -beam, -beam}, {p.pivot_distance, beam, beam},
           {4 * m, m, m});
  mesh.box(slider_part, {-p.pivot_distance - 20.0, -beam, -beam}, {-p.pivot_distance, beam, beam}, {1, 1, 1});
  mesh.box(ground_part, {p.pivot_distance, -beam, -beam}, {p.pivot_distance + 20.0, beam, beam}, {1, 1, 1});

  // --- Single nodes: landmarks, ligament insertions, joint nodes ---
  std::vector<int> femur_extra, tibia_extra, beam_extra, slider_extra, ground_extra;
  // The valgus angle's landmarks (knee_landmarks.hpp): the anatomical mid-femur and mid-tibia
  // of the M50 (de Leva 1996), on the femur and tibia rigid bodies; mid-femur lies beyond the
  // 200 mm bone piece, where the cup and beam are (all one rigid body).
  const int mid_femur = mesh.node({landmarks.mid_femur, 0.0, 0.0});
  const int f_point =
      mesh.node({landmarks.f_point, 0.0, 0.0});  // F: the epicondyle midpoint (docs/domain.md)
  const int mid_tibia = mesh.node({landmarks.mid_tibia, 0.0, 0.0});
  const int t_point = mesh.node({1.0, 0.0, 0.0});  // the tibial plateau centre, on the tibia
  femur_extra = {mid_femur, f_point};
  tibia_extra = {mid_tibia, t_point};
  struct FibreNodes {
    int femoral, tibial;
    double length;
  };
  std::vector<std::vector<FibreNodes>> fibre_nodes(ligaments.size());
  for (size_t l = 0; l < ligaments.size(); ++l)
    for (const Fibre& fibre : ligaments[l].fibres) {
      const int a = mesh.node(fibre.femoral), b = mesh.node(fibre.tibial);
      femur_extra.push_back(a);
      tibia_extra.push_back(b);
      const double dx = fibre.tibial[0] - fibre.femoral[0], dy = fibre.tibial[1] - fibre.femoral[1],
                   dz = fibre.tibial[2] - fibre.femoral[2];
      fibre_nodes[l].push_back({a, b, std::sqrt(dx * dx + dy * dy + dz * dz)});
    }
  // Revolute supports about z: a node pair at z = +-30 mm on each side of each pivot.
  std::vector<int> femur_joint, slider_joint, beam_joint, ground_joint;
  for (double z : {30.0, -30.0}) {
    femur_joint.push_back(mesh.node({-p.pivot_distance, 0.0, z}));
    slider_joint.push_back(mesh.node({-p.pivot_distance, 0.0, z}));
    beam_joint.push_back(mesh.node({p.pivot_distance, 0.0, z}));
    ground_joint.push_back(mesh.node({p.pivot_distance, 0.0, z}));
  }
  femur_extra.insert(femur_extra.end(), femur_joint.begin(), femur_joint.end());
  slider_extra = slider_joint;
  beam_extra = beam_joint;
  ground_extra = ground_joint;
  // The load cell's end faces join the tibia cup and the tibial beam.
  for (int id : Mesh::x_face(cell_nodes, cell, false)) tibia_extra.push_back(id);
  for (int id : Mesh::x_face(cell_nodes, cell, true)) beam_extra.push_back(id);
  // Section nodes: the load cell's middle layer (i = n/2).
  const double section_x = p.bone_length + 0.5 * lcl;

  const double omega = 0.5 * p.knee_angle_rate * std::numbers::pi / 180.0;  // rad/ms per beam
  deck << "*KEYWORD\n*TITLE\nKnee four-point valgus bending (talus_knee_deck)\n";
  deck << "$ Generated by models/knee/talus_knee_deck; see models/knee/README.md for every dimension.\n";
  deck << "$ law = 1: *MAT_LIGAMENT_CURVE (VIVA+ curves), law = 2: *MAT_LIGAMENT_BLANKEVOORT.\n";
  char line[64];
  std::snprintf(line, sizeof line, "*PARAMETER\nI law     %10d\n", options.law);
  deck << line << "*PARAMETER_EXPRESSION\n";
  for (const Bundle& b : bundles) deck << "I mp" << b.part << "    100*law+" << b.part << "\n";
  deck << "*CONTROL_TERMINATION\n" << card({num(p.end_time)});
  deck << "*CONTROL_TIMESTEP\n" << card({"0", "0.9"});
  deck << "*DATABASE_GLSTAT\n" << card({"0.05"});
  mesh.write(deck);

  // Sections and parts.
  deck << "*SECTION_SOLID\n" << card({"1", "1"});
  deck << "*SECTION_DISCRETE\n" << card({"2", "0", "0", "0", "0", "0"}) << card({"0", "0"});
  deck << "*MAT_RIGID\n"
       << card({"1", num(p.bone_density), num(p.bone_modulus), "0.3"}) << card({"0", "0", "0"});
  deck << "*MAT_RIGID\n" << card({"2", "7.85e-6", "210.0", "0.3"}) << card({"0", "0", "0"});
  deck << "*MAT_RIGID\n" << card({"3", "2.7e-6", "70.0", "0.33"}) << card({"0", "0", "0"});
  deck << "*MAT_ELASTIC\n" << card({"4", "7.85e-6", "210.0", "0.3"});
  deck << "*MAT_RIGID\n" << card({"5", "7.85e-6", "210.0", "0.3"}) << card({"1", "5", "7"});  // slides in x
  deck << "*MAT_RIGID\n" << card({"6", "7.85e-6", "210.0", "0.3"}) << card({"1", "7", "7"});  // fixed
  const std::vector<std::pair<int, std::pair<std::string, int>>> parts = {
      {femur_part, {"femur", 1}},
      {condyle_part, {"femoral condyles", 1}},
      {tibia_part, {"tibia", 1}},
      {plateau_part, {"tibial plateau", 1}},
      {fibula_part, {"fibula head", 1}},
      {femur_cup_part, {"femur cup", 3}},
      {tibia_cup_part, {"tibia cup", 3}},
      {femur_beam_part, {"femur beam", 3}},
      {tibia_beam_part, {"tibia beam", 3}},
      {load_cell_part, {"load cell", 4}},
      {slider_part, {"femur-side sliding support", 5}},
      {ground_part, {"tibia-side fixed support", 6}}};
  for (const auto& [pid, what] : parts)
    deck << "*PART\n" << what.first << "\n" << card({num(pid), "1", num(what.second)});
  for (const Bundle& b : bundles)
    deck << "*PART\n"
         << b.ligament->name << " bundle " << b.part << "\n"
         << card({num(b.part), "2", std::string("&mp") += num(b.part)});

  // Ligament laws: A (100 + part) and B (200 + part), both defined; the parameter law picks.
  for (const Bundle& b : bundles) {
    const Ligament& l = *b.ligament;
    // Law A: e = delta + PRESTR l0 with PRESTR = p / (1 + p) is the elongation from the slack
    // length L0 = l0 / (1 + p); FAILS / (1 + p) of l0 is the failure strain from L0.
    deck << "*MAT_LIGAMENT_CURVE\n"
         << card({num(100 + b.part), num(b.curve), "0", num(l.prestrain / (1.0 + l.prestrain)), "0",
                  num(l.failure_strain / (1.0 + l.prestrain))});
    // Law B: strain from L0 = l0 / (1 + EPSR); the toe ends at 2 EPSL = 6 % (Blankevoort 1991).
    const double k = l.blankevoort_stiffness / static_cast<double>(l.fibres.size());
    deck << "*MAT_LIGAMENT_BLANKEVOORT\n"
         << card({num(200 + b.part), num(k), "0.03", num(l.prestrain), "0", num(l.failure_strain), "0"});
  }
  std::map<int, bool> written;
  for (const Bundle& b : bundles) {
    if (written[b.curve]) continue;
    written[b.curve] = true;
    const auto found = curves.find(b.curve);
    if (found == curves.end())
      throw std::runtime_error("curve " + std::to_string(b.curve) + " not in " + options.data);
    deck << "*DEFINE_CURVE\n" << card({num(b.curve), "0", "1.0", num(b.ligament->curve_scale), "0", "0"});
    for (const auto& [x, y] : found->second) deck << card({num(x), num(y)});
  }
  // Discrete elements, one per fibre.
  deck << "*ELEMENT_DISCRETE\n";
  int element = 100001;
  for (const Bundle& b : bundles) {
    const size_t l = static_cast<size_t>(b.ligament - ligaments.data());
    for (size_t f : b.fibres)
      deck << card({num(element++), num(b.part), num(fibre_nodes[l][f].femoral),
                    num(fibre_nodes[l][f].tibial), "0", "1.0", "0", "0"});
  }

  // Rigid assembly: bone, cups and beams merged; extra nodes.
  deck << "*CONSTRAINED_RIGID_BODIES\n";
  for (int child : {condyle_part, femur_cup_part, femur_beam_part})
    deck << card({num(femur_part), num(child), "0"});
  for (int child : {plateau_part, fibula_part, tibia_cup_part})
    deck << card({num(tibia_part), num(child), "0"});
  deck << node_set(1, femur_extra) << node_set(2, tibia_extra) << node_set(3, beam_extra)
       << node_set(4, slider_extra) << node_set(5, ground_extra);
  deck << "*CONSTRAINED_EXTRA_NODES_SET\n"
       << card({num(femur_part), "1", "0"}) << card({num(tibia_part), "2", "0"})
       << card({num(tibia_beam_part), "3", "0"}) << card({num(slider_part), "4", "0"})
       << card({num(ground_part), "5", "0"});
  deck << "*CONSTRAINED_JOINT_REVOLUTE_ID\n1\n"
       << card({num(femur_joint[0]), num(slider_joint[0]), num(femur_joint[1]), num(slider_joint[1]), "0",
                "0", "1.0", "0"});
  deck << "*CONSTRAINED_JOINT_REVOLUTE_ID\n2\n"
       << card({num(beam_joint[0]), num(ground_joint[0]), num(beam_joint[1]), num(ground_joint[1]), "0", "0",
                "1.0", "0"});
  // The beams turn in opposite senses about z (valgus: the tibia turns about -z), ramped in.
  // The rate rises as (1 - cos(pi t / T)) / 2 over the ramp T: a smooth start, so that the
  // inertia of the cups and beams does not kick the knee (a step in acceleration rings the rig).
  deck << "*DEFINE_CURVE\n" << card({"1", "0", "1.0", "1.0", "0", "0"});
  for (int k = 0; k <= 20; ++k) {
    const double t = p.ramp_time * k / 20.0;
    deck << card({num(t), num(0.5 * (1.0 - std::cos(std::numbers::pi * k / 20.0)))});
  }
  deck << card({"1.0e4", "1.0"});
  deck << "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n"
       << card({num(femur_part), "7", "0", "1", num(omega)})
       << card({num(tibia_beam_part), "7", "0", "1", num(-omega)});

  // Condyles on the plateau: penalty node-to-surface contact, frictionless, damped.
  deck << "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n1\n"
       << card({num(condyle_part), num(plateau_part), "3", "3"})
       << card({"0", "0", "0", "0", num(p.contact_damping)}) << card({"1.0", "1.0"});

  // Outputs: load cell section, valgus angle, ligament gauges.
  deck << "*SET_PART_LIST\n1\n" << load_cell_part << "\n";
  deck << "*DATABASE_CROSS_SECTION_PLANE_ID\n1\n"
       << card({"1", num(section_x), "0", "0", num(section_x + 1.0), "0", "0", "0"})
       << card({"0", "0", "0", "0", "0", "0", "0"});
  // Angle 1: the valgus angle of docs/domain.md (mid-femur, F point, mid-tibia, coronal plane);
  // angle 2: the angle between the bone axes (the same mid-femur and mid-tibia, through the
  // plateau centre on the tibia), close to the rig's relative beam rotation (its first segment
  // joins a femur point to a tibia point, so the femur's slide turns it a little). Positive in
  // valgus (about -z).
  deck << "*SENSOR_DEFINE_ANGLE\n"
       << card({"1", num(mid_femur), num(f_point), num(mid_tibia), "0", "0", "-1"});
  deck << "*SENSOR_DEFINE_ANGLE\n"
       << card({"2", num(mid_femur), num(t_point), num(mid_tibia), "0", "0", "-1"});
  for (size_t l = 0; l < ligaments.size(); ++l)
    for (size_t f = 0; f < fibre_nodes[l].size(); ++f)
      deck << "*SENSOR_DEFINE_NODE\n"
           << card({num(static_cast<int>(10 * (l + 1) + f + 1)), num(fibre_nodes[l][f].tibial),
                    num(fibre_nodes[l][f].femoral), "0", "0", "COORD"});
  deck << "*END\n";

  std::filesystem::create_directories(options.out);
  std::ofstream(options.out / "knee.k") << deck.str();

  // Role bindings (contracts: `roles:` model role -> histories file:column).
  std::ofstream roles(options.out / "knee_roles.yaml");
  roles << "# Channels of the knee valgus case (talus_knee_deck). Files are in the run's histories/.\n"
        << "roles:\n  knee.valgus: \"angle_1.csv:angle\"\n  knee.bone_axes_angle: \"angle_2.csv:angle\"\n"
        << "  load_cell.moment: \"section_1.csv:mz\"\n  load_cell.moments: \"section_1.csv:mx,my,mz\"\n";
  for (size_t l = 0; l < ligaments.size(); ++l) {
    std::string name = ligaments[l].name;
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (size_t f = 0; f < fibre_nodes[l].size(); ++f)
      roles << "  " << name << (f == 0 ? std::string() : std::string("_") += std::to_string(f + 1))
            << ".elongation: \"sensor_" << 10 * (l + 1) + f + 1 << ".csv:elongation\"\n";
  }

  // The study: law A and law B by the *PARAMETER law.
  std::ofstream study(options.out / "knee_study.yaml");
  study << "# Knee four-point valgus bending, two ligament laws (written by talus_knee_deck).\n"
        << "#   talus run knee_study.yaml --out results/knee\n"
        << "title: Knee four-point valgus bending, ligament law A (VIVA+ curves) and B (Blankevoort 1991)\n"
        << "deck: knee.k\nunits: mm-ms-kg-kN\n"
        << "outputs:\n  history_interval: 0.05   # ms (20 kHz, above the CFC 180 needs)\n"
        << "runs:\n  list:\n"
        << "    - name: law_a_curve\n      overrides:\n        parameters/law: 1\n"
        << "    - name: law_b_blankevoort\n      overrides:\n        parameters/law: 2\n";
  // The criteria evaluated after each run (injury.json) and the report's moment-angle plot.
  std::ostringstream extra;
  extra << "injury:\n  bindings: knee_roles.yaml\n  criteria:\n";
  for (size_t l = 0; l < ligaments.size(); ++l) {
    std::string name = ligaments[l].name;
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const double slack = fibre_nodes[l][0].length / (1.0 + ligaments[l].prestrain);
    // The gauge's elongation counts from t = 0; the criterion's strain is elongation / l0, so
    // l0 is the initial length and the failure strain the one from t = 0 equivalent to the
    // material's (from the slack length): (1 + eps_f) L0 / l0 - 1.
    extra << "    - name: " << name << "_rupture\n      criterion: ligament_rupture\n      channels:\n"
          << "        ligament.elongation: " << name << ".elongation\n        joint.angle: knee.valgus\n"
          << "      parameters: {initial_length: " << num(fibre_nodes[l][0].length) << ", failure_strain: "
          << num((1.0 + ligaments[l].failure_strain) * slack / fibre_nodes[l][0].length - 1.0) << "}\n";
  }
  // The load cell's axis is the leg axis x: component 0 is its torsion, left out; the resultant
  // of my (out of the coronal plane) and mz, CFC 180 as the moment-angle plot, over the whole run
  // (also after the last rupture, when the loose bones knock in the rig).
  extra << "    - name: load_cell_moment\n      criterion: bending_moment\n      channels:\n"
        << "        bone.mid.moment: load_cell.moments\n"
        << "      parameters: {bone: 2, axial_component: 0}\n"
        << "      cfc: {bone.mid.moment: 180}\n"
        << "report:\n  title: Knee four-point valgus bending\n  plots:\n"
        << "    - title: Load-cell bending moment against valgus angle\n"
        << "      x: {channel: \"angle_1.csv:angle\", label: valgus angle, unit: deg}\n"
        << "      y: {channel: \"section_1.csv:mz\", label: valgus moment -mz, unit: N*m, cfc: 180, "
           "scale: -1.0}\n"
        << "  notes: |\n"
        << "    No numeric PMHS moment-angle corridor is available. The comparison rests on the PMHS\n"
        << "    MCL rupture range (10-18 deg valgus, 24 knees) and the lateral knee failure moment\n"
        << "    134 +- 7 N*m (Kerrigan 2003). The valgus moment is -mz of the load cell (1 kN*mm = 1 N*m).\n";
  study << extra.str();
}

int run(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--out")
      options.out = value();
    else if (arg == "--ligament-law") {
      const std::string law = value();
      if (law == "curve")
        options.law = 1;
      else if (law == "blankevoort")
        options.law = 2;
      else
        throw std::runtime_error("--ligament-law: 'curve' or 'blankevoort', got '" + law + "'");
    } else if (arg == "--param")
      set_parameter(options.parameters, value());
    else if (arg == "--data")
      options.data = value();
    else if (arg == "--anthropometry")
      options.anthropometry = value();
    else if (arg == "--help" || arg == "-h") {
      std::cout
          << "usage: talus_knee_deck --out DIR [--ligament-law curve|blankevoort] [--param NAME=VALUE]... "
             "[--data VIVAPLUS_CSV] [--anthropometry DELEVA_CSV]\n"
             "  --data, --anthropometry default to the reference data (data/ of the repository), found in\n"
             "  ../share/talus/data beside this program or in the folder $TALUS_DATA_DIRECTORY names\n";
      return 0;
    } else
      throw std::runtime_error("unknown argument '" + arg + "' (see --help)");
  }
  if (options.out.empty()) throw std::runtime_error("--out DIR is required");
  if (options.data.empty())
    options.data = reference_data::file("tissue/vivaplus_knee_ligament_force_elongation.csv").string();
  if (options.anthropometry.empty())
    options.anthropometry = reference_data::file("anthropometry/deleva1996_segment_parameters.csv").string();
  write_case(options);
  std::cout << "talus_knee_deck: wrote " << (options.out / "knee.k").string()
            << ", knee_study.yaml, knee_roles.yaml\n";
  return 0;
}

}  // namespace
}  // namespace talus::knee

int main(int argc, char** argv) {
  try {
    return talus::knee::run(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "talus_knee_deck: " << error.what() << "\n";
    return 2;
  }
}
