// The landmarks of the knee valgus angle (docs/domain.md: in the coronal plane, the
// femur axis mid-femur -> F and the tibia axis F -> mid-tibia, F the femoral epicondyle
// midpoint). The definition is written for a whole-body model's leg, so mid-femur and mid-tibia
// are the anatomical midpoints of the subject's thigh and shank, half the segment lengths from
// the knee, not the middles of the 200 mm bone pieces cut for the rig. The bones are rigid, so
// the landmarks are extra nodes of the bone rigid bodies, outside the cut pieces where needed.
#pragma once

#include "knee_dimensions.hpp"

#include <string>

namespace talus::knee {

/// Positions along the leg axis x (mm, joint line at x = 0) of the valgus angle's landmarks.
struct AngleLandmarks {
  double thigh_length = 0.0;  ///< hip joint centre -> knee joint centre, scaled to the stature
  double shank_length = 0.0;  ///< knee joint centre -> lateral malleolus, scaled to the stature
  double mid_femur = 0.0;     ///< x of mid-femur (on the femur rigid body)
  double f_point = 0.0;       ///< x of F, the femoral epicondyle midpoint (on the femur)
  double mid_tibia = 0.0;     ///< x of mid-tibia (on the tibia rigid body)
};

/// The landmarks from de Leva's segment lengths (`deleva_csv`, the reference data file
/// data/anthropometry/deleva1996_segment_parameters.csv) scaled to `parameters.stature`. Throws
/// std::runtime_error naming the file (and line) when it cannot be read or lacks a row.
AngleLandmarks angle_landmarks(const KneeParameters& parameters, const std::string& deleva_csv);

}  // namespace talus::knee
