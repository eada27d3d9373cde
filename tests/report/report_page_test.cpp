// The report page generator: SVG plots (ticks covering the data, one polyline per series with the
// points given, decimation that keeps peaks), responses (CFC, scale, abs, x interpolated at y's
// times) and a run page assembled from a results folder written here.
#include "report/comparison.hpp"
#include "report/run_page.hpp"
#include "report/study_page.hpp"
#include "report/svg_plot.hpp"
#include "test_support.hpp"

#include <talus/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace {

using namespace talus::report;

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
    ++count;
  return count;
}

/// The "points" attribute of every polyline, as numbers of points.
std::vector<std::size_t> polyline_point_counts(const std::string& svg) {
  std::vector<std::size_t> counts;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
    const std::size_t begin = svg.find("points=\"", at) + 8;
    const std::size_t end = svg.find('"', begin);
    const std::string points = svg.substr(begin, end - begin);
    counts.push_back(points.empty() ? 0 : count_of(points, " ") + 1);
  }
  return counts;
}

std::pair<double, double> range_attribute(const std::string& svg, const std::string& name) {
  const std::size_t begin = svg.find(name + "=\"") + name.size() + 2;
  std::istringstream values(svg.substr(begin, svg.find('"', begin) - begin));
  double low = 0, high = 0;
  values >> low >> high;
  return {low, high};
}

TEST(ReportSvg, AxisTicksCoverTheDataOnRoundSteps) {
  const Axis axis = nice_axis(-0.00447, 0.00012, 6);
  EXPECT_LE(axis.low, -0.00447);
  EXPECT_GE(axis.high, 0.00012);
  ASSERT_GE(axis.ticks.size(), 4u);
  const double step = axis.ticks[1] - axis.ticks[0];
  EXPECT_NEAR(step, 0.001, 1e-15);  // 1, 2 or 5 x 10^k: here 1e-3 gives 6 ticks over 0.0046
  EXPECT_EQ(tick_label(-0.004, step), "-0.004");
  // A constant series still gets an axis with a span.
  const Axis flat = nice_axis(2.0, 2.0);
  EXPECT_LT(flat.low, 2.0);
  EXPECT_GT(flat.high, 2.0);
}

TEST(ReportSvg, OnePolylinePerSeriesWithEveryPointAndRangesCoveringTheData) {
  PlotSpec plot{"two series", "t [ms]", "force [kN]", {}, {}};
  Series sine{"sine", "#1f77b4", {}, {}, false}, line{"line", "#d62728", {}, {}, true};
  for (int i = 0; i <= 100; ++i) {
    sine.x.push_back(0.1 * i);
    sine.y.push_back(3.0 * std::sin(0.1 * i));
  }
  line.x = {0.0, 10.0};
  line.y = {-1.0, 4.5};
  plot.series = {sine, line};
  const std::string svg = render_svg(plot);
  EXPECT_EQ(count_of(svg, "<svg"), 1u);
  EXPECT_EQ(count_of(svg, "</svg>"), 1u);
  EXPECT_EQ(polyline_point_counts(svg), (std::vector<std::size_t>{101, 2}));
  const auto [x_low, x_high] = range_attribute(svg, "data-x-range");
  const auto [y_low, y_high] = range_attribute(svg, "data-y-range");
  EXPECT_LE(x_low, 0.0);
  EXPECT_GE(x_high, 10.0);
  EXPECT_LE(y_low, -3.0);  // the sine's minimum, -3 sin(4.7) = -2.9999
  EXPECT_GE(y_high, 4.5);
  EXPECT_NE(svg.find("force [kN]"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(count_of(svg, ">sine<"), 1u);  // the legend
}

TEST(ReportSvg, DecimationKeepsPeaksAndBoundsThePointCount) {
  std::vector<double> x, y;
  for (int i = 0; i < 200000; ++i) {
    x.push_back(i * 1e-3);
    y.push_back(i == 123457 ? 50.0 : (i == 7001 ? -20.0 : std::sin(i * 1e-3)));  // two one-sample spikes
  }
  const auto kept = decimated_indices(y, 1000);
  EXPECT_LE(kept.size(), 4000u);  // at most first, last, min and max of each of 1000 buckets
  EXPECT_NE(std::find(kept.begin(), kept.end(), 123457u), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), 7001u), kept.end());
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 199999u);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  PlotSpec plot{"big", "t [ms]", "y", {{"y", "#1f77b4", x, y, false}}, {}};
  const std::string svg = render_svg(plot);
  EXPECT_LE(polyline_point_counts(svg).at(0), 4000u);
  EXPECT_GE(range_attribute(svg, "data-y-range").second, 50.0);  // the spike sets the axis
}

/// A results folder like a run's: summary.json, histories/ (energy, a channel file, erosion),
/// injury.json and report.yaml with a corridor.
std::filesystem::path results_folder() {
  // A folder of this process (ctest runs the cases of this file in parallel, one process each),
  // removed when the process ends.
  static const talus::testing::TemporaryFolder base("report_page");
  const auto folder = base.path() / "run_a";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder / "histories");
  std::ofstream(folder / "summary.json") << R"text({"title": "Synthetic run", "talus_version": "0.1.0",
    "unit_system": "mm ms kg kN (stress GPa)", "units": {"energy": "J", "time": "ms"}, "termination": "normal",
    "time_end": 10.0, "cycles": 100, "largest_energy_balance_error": 0.012,
    "kinds": [{"family": "material", "name": "elastic", "plugin_id": "org.talus.materials.elastic",
               "plugin_version": "1.0.0", "build_tag": "test"}],
    "energy_end": {"kinetic": 1.0, "internal": 2.0, "total": 3.0}})text";
  std::ofstream energy(folder / "histories" / "energy.csv");
  energy << "# units: t=ms, kinetic=J, internal=J, total=J, "
            "balance_error=-\nt,kinetic,internal,total,balance_error\n";
  std::ofstream channel(folder / "histories" / "angle_1.csv");
  channel << "# units: t=ms, angle=deg, moment=kN*mm\nt,angle,moment\n";
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i;
    energy << t << ',' << 3.0 - 0.1 * t << ',' << 0.1 * t << ",3,0\n";
    channel << t << ',' << 2.0 * t << ',' << -50.0 * std::sin(std::numbers::pi * t / 10.0) << '\n';
  }
  std::ofstream(folder / "histories" / "erosion.csv")
      << "# units: t=ms, element=-, part=-, eroded_energy=J, "
         "reason=text\nt,element,part,eroded_energy,reason\n"
      << "6.5,4001,7,0.25,\"rupture: strain 0.17, reached\"\n";
  std::ofstream(folder / "injury.json") << R"text({"format": "talus.injury.v1", "criteria": {"mcl_rupture": {
    "criterion": "ligament_rupture", "plugin": "org.talus.injury.ligament 1.0.0",
    "results": {"rupture_time": {"value": 6.5, "unit": "ms"}, "rupture_angle": {"value": 13.0, "unit": "deg"}}},
    "moment": {"criterion": "bending_moment", "results": {"peak_moment": {"value": 120.0, "unit": "N*m",
    "risk": {"fracture": 0.25}}}},
    "head": {"criterion": "hic", "results": {}, "error": "no file contact_9.csv"}}})text";
  std::ofstream(folder / "lower.csv") << "x,y\n0,0\n20,40\n";
  std::ofstream(folder / "upper.csv") << "x,y\n0,10\n20,60\n";
  std::ofstream(folder / "report.yaml") << R"text(report:
  title: Synthetic bending
  plots:
    - title: Moment against angle
      x: {channel: "angle_1.csv:angle", label: valgus angle, unit: deg}
      y: {channel: "angle_1.csv:moment", label: bending moment, unit: N*m, scale: 1.0, abs: true}
      corridor: {lower: lower.csv, upper: upper.csv}
  notes: |
    A synthetic <case> & its notes.
)text";
  return folder;
}

TEST(ReportPage, RunPageHasEveryPlotAndTable) {
  const RunResults run = read_run_results(results_folder());
  ASSERT_TRUE(run.problems.empty()) << run.problems.front();
  const std::string html = run_page_html(run);
  // 1 response + energy (J) + balance error (-) + angle_1.csv in deg and in kN*mm.
  EXPECT_EQ(count_of(html, "<svg"), 5u);
  EXPECT_EQ(count_of(html, "<polygon class=\"band\""), 1u);  // the corridor
  EXPECT_EQ(count_of(html, "<script"), 0u);
  EXPECT_EQ(count_of(html, "http://"),
            count_of(html, "xmlns=\"http://www.w3.org/2000/svg\""));  // nothing fetched
  EXPECT_NE(html.find("Synthetic bending"), std::string::npos);
  EXPECT_NE(html.find("org.talus.materials.elastic"), std::string::npos);
  EXPECT_NE(html.find("0.1.0"), std::string::npos);
  EXPECT_NE(html.find("mcl_rupture"), std::string::npos);
  EXPECT_NE(html.find("rupture_angle"), std::string::npos);
  EXPECT_NE(html.find("fracture = 0.25"), std::string::npos);        // the "risk" object evaluate writes
  EXPECT_NE(html.find("no file contact_9.csv"), std::string::npos);  // a criterion's error
  EXPECT_NE(html.find("4001"), std::string::npos);
  EXPECT_NE(html.find("rupture: strain 0.17, reached"), std::string::npos);  // a comma inside the reason
  EXPECT_NE(html.find("A synthetic &lt;case&gt; &amp; its notes."), std::string::npos);
  EXPECT_NE(html.find("bending moment [N*m]"), std::string::npos);
  EXPECT_NE(html.find("1.2 %"), std::string::npos);  // the balance error in percent
}

TEST(ReportPage, ResponseScalesTakesAbsoluteValuesAndInterpolatesX) {
  const RunResults run = read_run_results(results_folder());
  const ResponseCurve curve = compute_response(run.declaration->plots.at(0), run.folder / "histories");
  ASSERT_EQ(curve.y.size(), 1001u);
  const std::size_t peak = peak_index(curve.y);
  // |-50 sin(pi t / 10)| kN*mm peaks at 50 N*m (1 kN*mm = 1 N*m, scale 1) at t = 5 ms, angle 10 deg.
  EXPECT_NEAR(curve.y[peak], 50.0, 1e-12);
  EXPECT_NEAR(curve.x[peak], 10.0, 1e-12);
  EXPECT_TRUE(curve.x_is_angle);
  for (double value : curve.y) EXPECT_GE(value, 0.0);
}

TEST(ReportPage, CfcFilterLeavesARampAndConvertsUnits) {
  const auto folder = results_folder();
  ResponseDeclaration declaration;
  declaration.x.channel = "angle_1.csv:t";
  declaration.x.unit = "s";  // converted from ms without a scale
  declaration.y.channel = "angle_1.csv:angle";
  declaration.y.cfc = 180;
  const ResponseCurve curve = compute_response(declaration, folder / "histories");
  // A ramp passes the zero-phase filter with its end padding unchanged (sdk/cfc_filter.hpp);
  // 1e-6 deg of 20 deg: the start transient decays by e^-20 before it reaches the signal.
  for (std::size_t i = 0; i < curve.y.size(); i += 50) EXPECT_NEAR(curve.y[i], 2.0 * curve.time[i], 1e-6);
  EXPECT_NEAR(curve.x.back(), 0.01, 1e-12);  // 10 ms
  EXPECT_EQ(curve.x_title, "t [s]");
}

TEST(ReportPage, BadDeclarationNamesTheFileLineAndKey) {
  const auto folder = results_folder();
  std::ofstream(folder / "report.yaml")
      << "report:\n  plots:\n    - x: angle_1.csv:angle\n      y: {channel: "
         "\"angle_1.csv:moment\", cfc: 200}\n";
  try {
    read_run_results(folder);
    FAIL() << "a CFC 200 was accepted";
  } catch (const talus::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("report.yaml:4"), std::string::npos) << message;
    EXPECT_NE(message.find("cfc"), std::string::npos) << message;
  }
}

TEST(ReportPage, StudyIndexNamesTheRunsWithoutAPage) {
  // A study folder with a run that ended normally (run_a, readable) and one that failed before
  // writing anything (broken, no folder); then a study.json whose only run ended normally but
  // whose folder is gone.
  const auto run = results_folder();
  const auto study = run.parent_path();
  std::ofstream(study / "study.json") << R"text({"title": "Three runs", "runs_total": 3, "runs_done": 3,
    "runs": [{"name": "run_a", "termination": "normal"},
             {"name": "broken", "termination": "error", "reason": "inverted element"}]})text";
  StudyReport report = write_study_report(study, study / "report.html");
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_EQ(report.problems[0].rfind("run broken: no page: ", 0), 0u) << report.problems[0];
  EXPECT_NE(report.problems[0].find("not a results folder"), std::string::npos) << report.problems[0];
  EXPECT_FALSE(report.normal_run_unreadable);  // only a failed run lacks its page
  EXPECT_EQ(report.pages.size(), 2u);          // the index and run_a's page
  std::ifstream stream(study / "report.html");
  const std::string index((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  EXPECT_NE(index.find("<p class=\"problem\">run broken: no page: "), std::string::npos);

  std::ofstream(study / "study.json") << R"text({"runs": [{"name": "gone", "termination": "normal"}]})text";
  report = write_study_report(study, study / "report.html");
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_EQ(report.problems[0].rfind("run gone: no page: ", 0), 0u) << report.problems[0];
  EXPECT_TRUE(report.normal_run_unreadable);
}

TEST(ReportCompare, PeaksErosionAnglesAndEnergiesPerRun) {
  // Two copies of the synthetic run; the second's moment is doubled and its erosion comes later.
  const auto first = results_folder();
  const auto second = first.parent_path() / "run_b";
  std::filesystem::remove_all(second);
  std::filesystem::copy(first, second, std::filesystem::copy_options::recursive);
  std::ofstream channel(second / "histories" / "angle_1.csv");
  channel << "# units: t=ms, angle=deg, moment=kN*mm\nt,angle,moment\n";
  for (int i = 0; i <= 1000; ++i)
    channel << 0.01 * i << ',' << 0.02 * i << ',' << -100.0 * std::sin(std::numbers::pi * 0.01 * i / 10.0)
            << '\n';
  channel.close();
  std::ofstream(second / "histories" / "erosion.csv") << "# units: t=ms, element=-, part=-, eroded_energy=J, "
                                                         "reason=text\nt,element,part,eroded_energy,reason\n"
                                                      << "8.25,4001,7,0.25,\"rupture\"\n";
  const Comparison comparison = compare_runs({first, second});
  ASSERT_EQ(comparison.responses.size(), 1u);
  ASSERT_EQ(comparison.rows.size(), 2u);
  // |-A sin(pi t / 10)| peaks at A (N*m, scale 1) at t = 5 ms, where the angle is 2 t = 10 deg.
  EXPECT_NEAR(comparison.rows[0].peaks[0].y, 50.0, 1e-12);
  EXPECT_NEAR(comparison.rows[1].peaks[0].y, 100.0, 1e-12);
  EXPECT_NEAR(comparison.rows[1].peaks[0].x, 10.0, 1e-12);
  EXPECT_EQ(comparison.rows[1].peaks[0].x_unit, "deg");
  // The angle at each erosion, 2 t: 13 deg at 6.5 ms and 16.5 deg at 8.25 ms (linear in t, so
  // the interpolation is exact to round-off).
  ASSERT_EQ(comparison.rows[0].erosions.size(), 1u);
  EXPECT_NEAR(comparison.rows[0].erosions[0].x.value(), 13.0, 1e-9);
  EXPECT_NEAR(comparison.rows[1].erosions[0].x.value(), 16.5, 1e-9);
  EXPECT_NEAR(comparison.rows[0].energy_error.value(), 0.012, 1e-15);
  const auto json = comparison_json(comparison);
  EXPECT_EQ(json["runs"][1]["erosions"][0]["element"], 4001);
  EXPECT_NEAR(json["runs"][0]["energy_end_J"]["total"].get<double>(), 3.0, 1e-15);
  const std::string text = comparison_text(comparison);
  EXPECT_NE(text.find("16.5 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("rupture_angle"), std::string::npos) << text;  // injury.json of each run
  EXPECT_EQ(json["runs"][1]["injury"]["mcl_rupture"]["results"]["rupture_angle"]["value"], 13.0);
  const std::string html = comparison_html(comparison);
  EXPECT_EQ(count_of(html, "<svg"), 1u);
  EXPECT_EQ(polyline_point_counts(html).size(), 2u);                    // one curve per run
  EXPECT_NE(html.find("A synthetic &lt;case&gt;"), std::string::npos);  // the notes
}

TEST(ReportCompare, OneFolderOrAMissingChannelIsBadInput) {
  const auto first = results_folder();
  EXPECT_THROW(compare_runs({first}), talus::InputError);
  EXPECT_THROW(compare_runs({first, first}, "angle_1.csv:angle", ""), talus::InputError);
  // A channel missing in a run: the peak is not found and the reason kept, the rest compared.
  const Comparison comparison = compare_runs({first, first}, "angle_1.csv:angle", "angle_1.csv:nothing");
  EXPECT_FALSE(comparison.rows[0].peaks[0].found);
  EXPECT_NE(comparison.rows[0].peaks[0].problem.find("nothing"), std::string::npos);
}

}  // namespace
