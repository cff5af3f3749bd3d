#include "planner/region_report.hpp"

#include <chrono>
#include <cstdio>
#include <vector>

#include "geometry/pose2.hpp"
#include "regions/goal_region.hpp"
#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"

namespace pushgrasp::planner {

namespace {

using Clock = std::chrono::steady_clock;
using geometry::PolygonSet;
using geometry::SvgStyle;

double ElapsedMs(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// The legend layout of geometry/svg.cpp (18 px rows; its 16 px of insets fit in the 40 px
// margin with room to spare) and the drawable width of a default SvgDocument (800 px less 5%
// margins).
constexpr double kLegendRowPx = 18.0;
constexpr double kDefaultDrawablePx = 720.0;

// Layer styles: light neutrals for the scene, saturated hues for the regions, so the regions
// read first; translucent fills where layers may overlap.
SvgStyle Style(const std::string& fill, double fill_opacity, const std::string& stroke, double width,
               const std::string& dash = "") {
  return SvgStyle::Of(fill, fill_opacity, stroke, width, dash);
}

}  // namespace

RegionReport ComputeRegionReport(const Scene& scene) {
  const SceneObject& goal = scene.GoalObject();
  const regions::UncertaintyOptions uncertainty_options = scene.options.Uncertainty();
  RegionReport report;
  report.goal_object = goal.name;

  Clock::time_point start = Clock::now();
  report.uncertainty = regions::UncertaintyRegionOuter(goal.shape, goal.estimate, uncertainty_options);
  report.timings.uncertainty_ms = ElapsedMs(start);

  start = Clock::now();
  report.volume = regions::FootprintVolumeOuter(goal.shape, report.uncertainty);
  report.timings.volume_ms = ElapsedMs(start);
  // VolumeOuter is this footprint extruded over the object's height; reuse it rather than sweep
  // again.
  const SceneSupport& support = scene.SupportOf(goal);
  report.workspace_volume =
      regions::WorkspaceVolume::Prism(report.volume, support.height, support.height + goal.shape.height());

  start = Clock::now();
  std::vector<regions::WorkspaceVolume> volumes;
  for (const SceneObject& object : scene.objects) {
    if (object.name == goal.name) continue;
    const regions::OuterRegion<geometry::frames::World> u =
        regions::UncertaintyRegionOuter(object.shape, object.estimate, uncertainty_options);
    volumes.push_back(regions::VolumeOuter(object.shape, u, scene.SupportOf(object).height));
  }
  report.ngr = regions::WorkspaceVolume::UnionOf(volumes);
  report.timings.ngr_ms = ElapsedMs(start);

  start = Clock::now();
  report.goal_region =
      regions::GoalRegionInner(goal.shape, support.Surface(), report.ngr, scene.options.Goal());
  report.timings.goal_region_ms = ElapsedMs(start);

  start = Clock::now();
  report.goal_contains_uncertainty = regions::CertainlyInside(report.uncertainty, report.goal_region);
  report.timings.containment_ms = ElapsedMs(start);

  report.uncertainty_measure = report.uncertainty.Measure();
  report.uncertainty_slices = static_cast<int>(report.uncertainty.slices().size());
  report.volume_area = report.volume.Area();
  report.ngr_area = report.ngr.Footprint().Area();
  report.goal_measure = report.goal_region.Measure();
  report.goal_slices = static_cast<int>(report.goal_region.slices().size());
  for (const regions::Slice& slice : report.goal_region.slices()) {
    if (slice.theta.Contains(goal.estimate.theta)) {
      report.goal_slice_at_estimate = slice;
      report.goal_slice_at_estimate_area = slice.xy.Area();
      break;
    }
  }
  return report;
}

void DrawRegionReport(const Scene& scene, const RegionReport& report, geometry::SvgDocument& svg) {
  const SceneObject& goal = scene.GoalObject();
  const std::string theta = Fixed(goal.estimate.theta, 2);
  int legend_rows = 0;
  // One legend row per layer; an empty layer still gets its row, saying so.
  const auto layer = [&](const PolygonSet& set, const SvgStyle& style, const std::string& label) {
    ++legend_rows;
    if (set.IsEmpty()) {
      svg.AddLegendEntry(label + ": empty", style);
    } else {
      svg.AddPolygons(set.ToDoubles(), style, label);
    }
  };

  const SceneSupport& support = scene.SupportOf(goal);
  layer(support.area, Style("#ececec", 1.0, "#a0a0a0", 1.5), "support '" + support.name + "'");
  layer(report.goal_slice_at_estimate ? report.goal_slice_at_estimate->xy : PolygonSet(),
        Style("#2ca02c", 0.35, "#1b7a1b", 1.0), "G at theta = " + theta + " (inner)");
  layer(report.ngr.Footprint(), Style("#8e44ad", 0.35, "#6c3483", 1.0),
        "NGR: Volume(i, U(i)) of the other objects (outer)");
  const SvgStyle others_style = Style("#ffffff", 0.6, "#2b2b2b", 1.5);
  for (const SceneObject& object : scene.objects) {
    if (object.name == goal.name) continue;
    svg.AddPolygons(FootprintAtEstimateOuter(object).ToDoubles(), others_style, "other objects at their estimates");
  }
  legend_rows += scene.objects.size() > 1 ? 1 : 0;
  layer(report.volume, Style("none", 1.0, "#e67e22", 2.0), "Volume(" + goal.name + ", U) (outer)");
  layer(report.uncertainty.Projection(), Style("#1f77b4", 0.55, "#174f7a", 1.0),
        "U(" + goal.name + ") projected over theta (outer)");
  layer(FootprintAtEstimateOuter(goal), Style("none", 1.0, "#000000", 1.5, "5 3"),
        "goal '" + goal.name + "' at its estimate");

  // Names go last so no region covers them; anchored just right of each footprint.
  for (const SceneObject& object : scene.objects) {
    const geometry::Box2d box = FootprintAtEstimateOuter(object).Bounds();
    svg.AddText({box.max.x() + 0.005, 0.5 * (box.min.y() + box.max.y())}, object.name, 11.0, "#222222");
  }

  // SvgDocument draws the legend over the top-left corner of the drawing. Keep it off the scene
  // by extending the drawing upwards with an invisible point, by the legend's height in world
  // units at the default document size.
  const geometry::Box2d bounds = svg.Bounds();
  const double legend_px = kLegendRowPx * legend_rows;
  const geometry::Vec2 size = bounds.Size();
  double band = legend_px * size.x() / kDefaultDrawablePx;
  if (size.y() + band > size.x()) band = legend_px * size.y() / (kDefaultDrawablePx - legend_px);
  svg.AddPoint({bounds.min.x(), bounds.max.y() + band}, Style("none", 0.0, "none", 0.0));

  svg.SetTitle(scene.name + ": regions for goal '" + goal.name + "' (theta = " + theta + ")");
}

}  // namespace pushgrasp::planner
