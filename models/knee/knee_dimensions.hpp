// Dimensions and properties of the knee four-point valgus bending case, in one place,
// each with its source or marked ASSUMPTION. The README of this folder repeats them in a table.
//
// Frame (a right knee, the joint line at x = 0): x along the leg towards the foot (femur at
// x < 0, tibia at x > 0), y medial, z = x × y anterior. Valgus bending opens the medial side:
// the tibia turns about -z relative to the femur. Units mm, ms, kg, kN, GPa.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace talus::knee {

/// A 3D point in the frame above (mm).
using Point = std::array<double, 3>;

/// Every parameter the generator takes from the command line (`--param NAME=VALUE`).
struct KneeParameters {
  // --- Bones (rigid, see README "Simplifications") ---
  // Femoral epicondylar width of an adult male, about 84-88 mm (morphometric studies such as
  // Yoshioka et al. 1987, J Bone Joint Surg 69-A:873; the figure is recalled, not re-checked
  // here): 86 mm.
  double femur_epicondylar_width = 86.0;
  // Width of each femoral condyle, about 28-32 mm: ASSUMPTION 30 mm, notch 14 mm between them.
  double condyle_width = 30.0;
  // Coronal radius of the condylar surface: ASSUMPTION 35 mm (a rounded bearing so the contact
  // rolls laterally as the medial side opens, instead of pivoting on a flat pad's edge).
  double condyle_coronal_radius = 35.0;
  // Tibial plateau mediolateral width of adult males about 76-81 mm (e.g. Yue et al. 2011,
  // J Arthroplasty 26:124; recalled, not re-checked here): 76 mm; anteroposterior depth
  // ASSUMPTION 50 mm.
  double plateau_width = 76.0;
  double plateau_depth = 50.0;
  // Mid-shaft diameters of an M50: femur ~28 mm, tibia ~25 mm (typical adult male values, e.g.
  // the VIVA+/THUMS lower extremity documentation); modelled as square prisms of equal area.
  double femur_shaft_diameter = 28.0;
  double tibia_shaft_diameter = 25.0;
  // Bone length kept on each side of the joint line (the PMHS specimens were cut and potted):
  // ASSUMPTION 200 mm, of which the cups take 76 mm (docs/domain.md, knee four-point bending).
  double bone_length = 200.0;
  double cup_depth = 76.0;
  // Bone density 2.0e-6 kg/mm^3 (docs/domain.md); rigid bone modulus for the contact stiffness and
  // the rigid elements' time step: cortical bone ~17 GPa (Reilly & Burstein 1975).
  double bone_density = 2.0e-6;
  double bone_modulus = 17.0;

  // --- Rig (ASSUMPTIONS unless said) ---
  // Pivot distance from the joint line, the same on both sides so that the prescribed rotations
  // of the two beams are kinematically compatible (the knee centre moves sideways on both).
  double pivot_distance = 400.0;
  // Knee angle rate: about 1 deg/ms (docs/domain.md, knee four-point bending); each beam turns at half of it.
  double knee_angle_rate = 1.0;  // deg/ms
  double ramp_time = 10.0;       // ms, smooth (cosine) start of the beam rotation
  double end_time = 34.0;        // ms
  // Load cell: a steel block 40 x 40 mm, 30 mm long (E 210 GPa, nu 0.3, rho 7.85e-6).
  double load_cell_side = 40.0;
  double load_cell_length = 30.0;
  // Contact damping (% of critical) to settle the preload transient of the pre-strained
  // ligaments pulling the femur onto the plateau; friction zero (cartilage on cartilage,
  // coefficient ~0.005, Mow & Ateshian 1997).
  double contact_damping = 20.0;

  // --- Ligament failure strains (from the slack length) ---
  // MCL: 17 % (Quapp & Weiss 1998, J Biomech Eng 120:757; ligament_rupture's default).
  // LCL, ACL, PCL: ASSUMPTION 25 %, inside the 15-35 % pedestrian models use (docs/domain.md);
  // not tuned: in valgus the LCL slackens and the cruciates stretch less than the MCL.
  double mcl_failure_strain = 0.17;
  double lcl_failure_strain = 0.25;
  double acl_failure_strain = 0.25;
  double pcl_failure_strain = 0.25;

  // Mesh refinement factor (1 = the default coarse mesh).
  int mesh = 1;

  // --- The subject whose knee this is (for the valgus angle's landmarks, knee_landmarks.hpp) ---
  // Stature of the M50 pedestrian model: 174.9 cm (docs/domain.md, model table). De Leva's thigh and
  // shank lengths (1996, for a 1741 mm male) are scaled by stature / 1741.
  double stature = 1749.0;  // mm
};

/// One discrete ligament fibre: its femoral and tibial (or fibular) insertion points.
struct Fibre {
  Point femoral;
  Point tibial;
};

/// A ligament as VIVA+ models it: parallel springs, each carrying `curve_scale` of the curve.
struct Ligament {
  std::string name;  ///< MCL, LCL, ACL, PCL
  int part = 0;
  std::vector<Fibre> fibres;
  double prestrain = 0.0;  ///< at t = 0, from the slack length (VIVA+ docs, Adouni 2020)
  double failure_strain = 0.0;
  // Law A: VIVA+ curve ids (one per fibre, or one for all) and ordinate scale N -> kN per fibre.
  std::vector<int> curve_ids;
  double curve_scale = 0.0;
  // Law B: Blankevoort & Huiskes 1991 stiffness per unit strain of the whole ligament (kN),
  // split evenly over the fibres; the toe ends at 2 * 0.03.
  double blankevoort_stiffness = 0.0;
};

/// The four ligaments with insertion points in the frame above (see the README's table).
std::vector<Ligament> knee_ligaments(const KneeParameters& parameters);

}  // namespace talus::knee
