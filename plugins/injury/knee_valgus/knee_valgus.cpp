// Knee valgus (lateral bending) angle and knee shear displacement against the EEVC WG17 legform
// limits (EEVC Working Group 17 report, 1998, rev. 2002: bending angle 15 deg, shear displacement
// 6 mm; docs/domain.md).
//
// The angle comes either from an angle channel, or from three landmark positions: in the coronal
// plane, the angle between the femur axis u = F - M (mid-femur M to the femoral epicondyle midpoint
// F) and the tibia axis v = T - F (F to mid-tibia T), 0 when the leg is straight (docs/domain.md):
//   theta = atan2(|u' x v'|, u' . v'),  u', v' the projections on the plane normal to the axis
//   given by coronal_normal (0: x, the pedestrian's forward axis in the model's frame).
// atan2 gives radians; the result is stated in degrees, the unit of the EEVC limit, by the one
// factor 180/pi written out below.
#include <talus/sdk/injury.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

using namespace talus::sdk;

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

struct KneeValgus {
  static constexpr const char* name = "knee_valgus";
  static constexpr const char* doc =
      "Peak knee valgus angle (from an angle channel or three landmarks in the coronal plane) and peak knee "
      "shear displacement against the EEVC WG17 limits 15 deg and 6 mm";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 3> parameters = {
      parameter("angle_limit", "bending angle limit (EEVC WG17: 15 deg)", "angle", 15.0, {1e-9}),
      parameter("shear_limit", "shear displacement limit (EEVC WG17: 6 mm)", "length", 6.0, {1e-9}),
      parameter("coronal_normal", "axis normal to the coronal plane: 0 x, 1 y, 2 z", "-", 0, {0, 2},
                TALUS_PARAMETER_INTEGER)};
  static constexpr std::array<talus_channel_role, 5> roles = {
      channel_role("knee.valgus_angle", "knee valgus (lateral bending) angle", "angle", "deg", 1, 180,
                   "angle", TALUS_ROLE_OPTIONAL),
      channel_role("knee.shear_displacement",
                   "knee shear displacement, femur against tibia at the joint line", "length", "mm", 1, 180,
                   "shear", TALUS_ROLE_OPTIONAL),
      channel_role("femur.mid.position", "position of the mid-femur landmark M (x, y, z)", "length", "mm", 3,
                   0, nullptr, TALUS_ROLE_OPTIONAL),
      channel_role("knee.epicondyle_midpoint.position", "midpoint F of the femoral epicondyles (x, y, z)",
                   "length", "mm", 3, 0, nullptr, TALUS_ROLE_OPTIONAL),
      channel_role("tibia.mid.position", "position of the mid-tibia landmark T (x, y, z)", "length", "mm", 3,
                   0, nullptr, TALUS_ROLE_OPTIONAL)};
  static constexpr uint32_t max_results = 4;

  static double landmark_angle(const ChannelHistory& femur, const ChannelHistory& knee,
                               const ChannelHistory& tibia, int normal, int64_t i) {
    double u[3], v[3];
    for (int c = 0; c < 3; ++c) {
      u[c] = c == normal ? 0.0 : knee(c, i) - femur(c, i);
      v[c] = c == normal ? 0.0 : tibia(c, i) - knee(c, i);
    }
    const double cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double sine = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    const double cosine = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    return std::atan2(sine, cosine) * degrees_per_radian;
  }

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory angle = evaluation.history(0), shear = evaluation.history(1);
    const ChannelHistory femur = evaluation.history(2), knee = evaluation.history(3),
                         tibia = evaluation.history(4);
    const bool landmarks = femur.bound() && knee.bound() && tibia.bound();
    if (angle.bound() && landmarks)
      throw std::invalid_argument("bind either knee.valgus_angle or the three landmark positions, not both");
    if ((femur.bound() || knee.bound() || tibia.bound()) && !landmarks)
      throw std::invalid_argument(
          "the valgus angle from landmarks needs all three: femur.mid.position, "
          "knee.epicondyle_midpoint.position and tibia.mid.position");
    if (!angle.bound() && !landmarks && !shear.bound())
      throw std::invalid_argument(
          "bind knee.valgus_angle (or the three landmarks) or knee.shear_displacement");
    const int normal = static_cast<int>(evaluation.prop(2));
    if (angle.bound() || landmarks) {
      int64_t peak = 0;
      double best = -HUGE_VAL;
      for (int64_t i = 0; i < evaluation.n_samples(); ++i) {
        const double value =
            angle.bound() ? std::abs(angle(0, i)) : landmark_angle(femur, knee, tibia, normal, i);
        if (value > best) best = value, peak = i;
      }
      evaluation.add("valgus_angle", best, "deg")
          .at(evaluation.time(peak))
          .note(landmarks
                    ? "from landmarks in the coronal plane; MCL ruptures near 12.7 deg in isolated tests"
                    : "peak absolute angle of the channel; MCL ruptures near 12.7 deg in isolated tests");
      evaluation.add("valgus_angle_ratio", best / evaluation.prop(0), "-")
          .at(evaluation.time(peak))
          .note("peak angle over angle_limit (EEVC WG17: 15 deg); above 1 fails the limit");
    }
    if (shear.bound()) {
      int64_t peak = 0;
      for (int64_t i = 1; i < evaluation.n_samples(); ++i)
        if (std::abs(shear(0, i)) > std::abs(shear(0, peak))) peak = i;
      evaluation.add("shear_displacement", std::abs(shear(0, peak)), "mm").at(evaluation.time(peak));
      evaluation.add("shear_displacement_ratio", std::abs(shear(0, peak)) / evaluation.prop(1), "-")
          .at(evaluation.time(peak))
          .note("peak shear over shear_limit (EEVC WG17: 6 mm); above 1 fails the limit");
    }
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.knee_valgus", "1.0.0", KneeValgus)
