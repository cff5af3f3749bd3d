#include "planner/region_report.hpp"

#include <gtest/gtest.h>

#include <string>

#include "geometry/svg.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::planner {
namespace {

using geometry::PolygonSet;

/// `text` as the SVG writer escapes it.
std::string Escaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) escaped += c == '\'' ? std::string("&apos;") : std::string(1, c);
  return escaped;
}

/// A small table with a can (the goal) and a box `box_x` metres to its right; the goal's shape and
/// slicing are parameters so the box-goal case stays quick.
std::string SceneText(double box_x, const std::string& goal_type = "cylinder",
                      const std::string& goal_dimensions = "[0.12, 0.033]") {
  return "name: small\n"
         "support:\n"
         "  name: table\n"
         "  height: 0.7\n"
         "  polygon: [[-0.4, -0.3], [0.4, -0.3], [0.4, 0.3], [-0.4, 0.3]]\n"
         "objects:\n"
         "  - name: goal\n"
         "    type: " + goal_type + "\n"
         "    dimensions: " + goal_dimensions + "\n"
         "    pose: {position: [0.0, 0.0], yaw: 0.5}\n"
         "    sigma: [0.02, 0.02, 0.05]\n"
         "  - name: box\n"
         "    type: box\n"
         "    dimensions: [0.1, 0.06, 0.2]\n"
         "    pose: {position: [" + std::to_string(box_x) + ", 0.0]}\n"
         "    sigma: [0.01, 0.01, 0.05]\n"
         "goal: {object: goal}\n"
         "options: {uncertainty_slices: 4, goal_slices: 8}\n";
}

TEST(ComputeRegionReport, RegionsNestAsTheirBoundsRequire) {
  const Scene scene = ParseScene(SceneText(0.25), "small.yaml");
  const RegionReport report = ComputeRegionReport(scene);
  const SceneObject& goal = scene.GoalObject();
  const SceneObject& box = scene.objects[1];

  EXPECT_EQ(report.goal_object, "goal");
  EXPECT_EQ(report.uncertainty_slices, 1);  // a cylinder's orientation does not matter
  EXPECT_EQ(report.goal_slices, 1);
  EXPECT_DOUBLE_EQ(report.uncertainty_measure, report.uncertainty.Measure());
  EXPECT_DOUBLE_EQ(report.volume_area, report.volume.Area());
  EXPECT_DOUBLE_EQ(report.goal_measure, report.goal_region.Measure());
  EXPECT_TRUE(report.uncertainty.ContainsPose(goal.estimate.x, goal.estimate.y, goal.estimate.theta));

  // Volume(o, U) covers o's footprint at every position of U, so also U itself (the footprint
  // holds its origin) and the footprint at the estimate.
  EXPECT_TRUE(report.volume.Contains(report.uncertainty.Projection()));
  EXPECT_TRUE(report.volume.Contains(FootprintAtEstimateOuter(goal)));
  ASSERT_EQ(report.workspace_volume.bands().size(), 1u);
  EXPECT_DOUBLE_EQ(report.workspace_volume.bands()[0].z0, 0.7);
  EXPECT_DOUBLE_EQ(report.workspace_volume.bands()[0].z1, 0.7 + 0.12);

  // The NGR is the box's volume only: it holds the box, not the goal.
  const PolygonSet ngr = report.ngr.Footprint();
  EXPECT_TRUE(ngr.Contains(FootprintAtEstimateOuter(box)));
  EXPECT_FALSE(ngr.ContainsPoint({0.0, 0.0}));
  EXPECT_DOUBLE_EQ(report.ngr_area, ngr.Area());

  // G's positions keep the goal on the table and out of the NGR.
  ASSERT_TRUE(report.goal_slice_at_estimate.has_value());
  const PolygonSet& g = report.goal_slice_at_estimate->xy;
  EXPECT_TRUE(report.goal_slice_at_estimate->theta.Contains(goal.estimate.theta));
  EXPECT_DOUBLE_EQ(report.goal_slice_at_estimate_area, g.Area());
  EXPECT_TRUE(scene.SupportOf(scene.GoalObject()).area.Contains(g));
  EXPECT_FALSE(g.Intersects(ngr));
  EXPECT_FALSE(g.ContainsPoint({0.4 - 0.03, 0.0}));  // closer to the edge than the radius
  EXPECT_TRUE(report.goal_contains_uncertainty);
  EXPECT_GT(report.timings.goal_region_ms, 0.0);
}

TEST(ComputeRegionReport, CloseClutterTakesUOutOfG) {
  // The box's volume reaches into U's positions grown by the can's radius.
  const RegionReport report = ComputeRegionReport(ParseScene(SceneText(0.12), "small.yaml"));
  EXPECT_FALSE(report.goal_contains_uncertainty);
  EXPECT_TRUE(report.volume.Intersects(report.ngr.Footprint()));
}

TEST(ComputeRegionReport, WithoutClutterGIsTheStablePoses) {
  Scene scene = ParseScene(SceneText(0.25), "small.yaml");
  scene.objects.pop_back();
  const RegionReport report = ComputeRegionReport(scene);
  EXPECT_TRUE(report.ngr.IsEmpty());
  EXPECT_DOUBLE_EQ(report.ngr_area, 0.0);
  // The table eroded by the can's circumscribed footprint, whose half-widths lie in
  // [r, r / cos(pi / 32)]: at most (0.8 - 2r) x (0.6 - 2r).
  EXPECT_LE(report.goal_slice_at_estimate_area, (0.8 - 0.066) * (0.6 - 0.066) + 1e-12);
  EXPECT_GT(report.goal_slice_at_estimate_area, (0.8 - 0.068) * (0.6 - 0.068));
}

TEST(ComputeRegionReport, BoxGoalUsesTheSliceOfItsTheta) {
  const RegionReport report =
      ComputeRegionReport(ParseScene(SceneText(0.25, "box", "[0.1, 0.06, 0.2]"), "small.yaml"));
  EXPECT_EQ(report.uncertainty_slices, 4);
  EXPECT_EQ(report.goal_slices, 8);
  ASSERT_TRUE(report.goal_slice_at_estimate.has_value());
  // Eight slices of 2 pi / 8 from -pi: theta = 0.5 lies in [0, pi/4].
  EXPECT_NEAR(report.goal_slice_at_estimate->theta.lo, 0.0, 1e-12);
  EXPECT_NEAR(report.goal_slice_at_estimate->theta.hi, M_PI / 4, 1e-12);
  EXPECT_GT(report.goal_slice_at_estimate_area, 0.0);
}

TEST(DrawRegionReport, DrawsEveryLayerWithItsBound) {
  const Scene scene = ParseScene(SceneText(0.25), "small.yaml");
  const RegionReport report = ComputeRegionReport(scene);
  geometry::SvgDocument svg;
  DrawRegionReport(scene, report, svg);
  const std::string text = svg.ToString();
  for (const std::string label :
       {"support 'table'", "G at theta = 0.50 (inner)", "NGR: Volume(i, U(i)) of the other objects (outer)",
        "other objects at their estimates", "Volume(goal, U) (outer)", "U(goal) projected over theta (outer)",
        "goal 'goal' at its estimate", "small: regions for goal 'goal' (theta = 0.50)", ">box<"}) {
    EXPECT_NE(text.find(Escaped(label)), std::string::npos) << label;
  }
  // Room is left above the table for the legend.
  EXPECT_GT(svg.Bounds().max.y(), 0.3 + 0.05);
}

TEST(DrawRegionReport, EmptyLayersAreNamedEmpty) {
  Scene scene = ParseScene(SceneText(0.25), "small.yaml");
  scene.objects.pop_back();
  const RegionReport report = ComputeRegionReport(scene);
  geometry::SvgDocument svg;
  DrawRegionReport(scene, report, svg);
  const std::string text = svg.ToString();
  EXPECT_NE(text.find("NGR: Volume(i, U(i)) of the other objects (outer): empty"), std::string::npos);
  EXPECT_NE(text.find(Escaped("support 'table'")), std::string::npos);
  EXPECT_EQ(text.find("other objects at their estimates"), std::string::npos);
}

}  // namespace
}  // namespace pushgrasp::planner
