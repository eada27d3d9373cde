// A generic injury risk curve: a published curve entered by its coefficients, evaluated at the peak
// of a channel. Families (docs/domain.md; e.g. Kent and Funk 2004 for the forms):
//   family 0, logistic   P = 1 / (1 + exp(-(c0 + c1 x)))
//   family 1, Weibull    P = 1 - exp(-(x / c0)^c1)        (c0 scale, c1 shape; 0 for x <= 0)
//   family 2, lognormal  P = Phi((ln x - c0) / c1)        (c0 mean and c1 standard deviation of ln x)
// x is the channel's peak (statistic 0: largest value; 1: largest absolute value), in the unit the
// channel's source declares: the coefficients must be given for that unit (the role's unit "*").
#include <talus/sdk/injury.hpp>
#include <talus/sdk/risk.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace talus::sdk;

struct RiskCurve {
  static constexpr const char* name = "risk_curve";
  static constexpr const char* doc =
      "A published risk curve (logistic, Weibull or lognormal, coefficients c0 and c1 as parameters) at the "
      "peak of any channel, in the channel's own unit";
  static constexpr const char* time_unit = "ms";
  static constexpr std::array<talus_parameter, 4> parameters = {
      required_parameter("family",
                         "0 logistic 1/(1+exp(-(c0+c1 x))), 1 Weibull 1-exp(-(x/c0)^c1), 2 lognormal "
                         "Phi((ln x - c0)/c1)",
                         "-", {0, 2}, TALUS_PARAMETER_INTEGER),
      required_parameter("c0", "first coefficient: logistic intercept, Weibull scale, lognormal mean of ln x",
                         "-"),
      required_parameter("c1", "second coefficient: logistic slope, Weibull shape, lognormal sd of ln x",
                         "-"),
      parameter("statistic", "0: the largest value; 1: the largest absolute value", "-", 0, {0, 1},
                TALUS_PARAMETER_INTEGER)};
  static constexpr std::array<talus_channel_role, 1> roles = {
      channel_role("value", "the channel the curve is a function of (HIC, a moment, an angle, a strain ...)",
                   "-", "*", 1, 0, "value")};
  static constexpr uint32_t max_results = 2;

  static int check_parameters(const double* props, char* message, uint32_t capacity) {
    const int family = static_cast<int>(props[0]);
    if (family == 1 && !(props[1] > 0)) {
      write_message(message, capacity, "a Weibull scale c0 must be positive");
      return TALUS_STATUS_INVALID_INPUT;
    }
    if ((family == 1 || family == 2) && !(props[2] > 0)) {
      write_message(
          message, capacity,
          family == 1 ? "a Weibull shape c1 must be positive" : "a lognormal sd c1 must be positive");
      return TALUS_STATUS_INVALID_INPUT;
    }
    return TALUS_STATUS_OK;
  }

  static void evaluate(InjuryEvaluation& evaluation) {
    const ChannelHistory channel = evaluation.history(0);
    const bool absolute = evaluation.prop(3) != 0;
    int64_t peak = 0;
    for (int64_t i = 1; i < evaluation.n_samples(); ++i) {
      const double candidate = absolute ? std::abs(channel(0, i)) : channel(0, i);
      const double best = absolute ? std::abs(channel(0, peak)) : channel(0, peak);
      if (candidate > best) peak = i;
    }
    const double x = absolute ? std::abs(channel(0, peak)) : channel(0, peak);
    const int family = static_cast<int>(evaluation.prop(0));
    const double c0 = evaluation.prop(1), c1 = evaluation.prop(2);
    const char* families[] = {"logistic", "Weibull", "lognormal"};
    const double probability = family == 0   ? logistic_risk(x, c0, c1)
                               : family == 1 ? weibull_risk(x, c0, c1)
                                             : lognormal_risk(x, c0, c1);
    char note[TALUS_INJURY_NOTE_CAPACITY];
    std::snprintf(note, sizeof(note), "%s curve, c0 = %.10g, c1 = %.10g, at the peak %.10g %s",
                  families[family], c0, c1, x, channel.unit());
    evaluation.add("peak", x, channel.unit()).at(evaluation.time(peak));
    evaluation.add("risk", probability, "-")
        .at(evaluation.time(peak))
        .risk(families[family], probability)
        .note(note);
  }
};

}  // namespace

TALUS_DEFINE_INJURY_PLUGIN("org.talus.injury.risk_curve", "1.0.0", RiskCurve)
