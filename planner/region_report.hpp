#pragma once
/// The regions the planner's first decision rests on, for a scene's goal object o: where o may be
/// (U), the space it may occupy (Volume(o, U)), the space the other objects may occupy (the NGR)
/// and where o may be put down (G), with their sizes and build times, and a top-down picture.

#include <optional>
#include <string>

#include "geometry/polygon_set.hpp"
#include "geometry/svg.hpp"
#include "planner/scene.hpp"
#include "regions/pose_region.hpp"
#include "regions/workspace_volume.hpp"

namespace pushgrasp::planner {

/// Wall-clock build times, milliseconds.
struct RegionTimings {
  double uncertainty_ms = 0;  ///< U(o)
  double volume_ms = 0;       ///< Volume(o, U)
  double ngr_ms = 0;          ///< U(i) and Volume(i, U(i)) of every other object i, and their union
  double goal_region_ms = 0;  ///< G
  double containment_ms = 0;  ///< CertainlyInside(U, G)
};

struct RegionReport {
  std::string goal_object;
  /// U(o) = UncertaintyRegionOuter(o) (outer).
  regions::OuterRegion<geometry::frames::World> uncertainty;
  /// Volume(o, U) = FootprintVolumeOuter(o, U) (outer): the area o's footprint may cover.
  geometry::PolygonSet volume;
  /// Volume(o, U) extruded from the height of o's support to o's top (outer).
  regions::WorkspaceVolume workspace_volume;
  /// NGR = union over the other objects i of VolumeOuter(i, U(i), height of i's support) (outer).
  regions::WorkspaceVolume ngr;
  /// G = GoalRegionInner(o, o's support, NGR) (inner): poses of o on its support clear of the NGR.
  regions::InnerRegion<geometry::frames::World> goal_region;

  double uncertainty_measure = 0;  ///< of U, m^2 rad
  int uncertainty_slices = 0;
  double volume_area = 0;          ///< of Volume(o, U), m^2
  double ngr_area = 0;             ///< of the NGR's top-down footprint, m^2
  double goal_measure = 0;         ///< of G, m^2 rad
  int goal_slices = 0;             ///< non-empty slices of G
  /// G's slice whose interval contains the estimate's theta (the first, on a shared endpoint);
  /// nullopt when G is empty at that theta.
  std::optional<regions::Slice> goal_slice_at_estimate;
  double goal_slice_at_estimate_area = 0;  ///< m^2; 0 when there is no such slice
  /// CertainlyInside(U, G): o is already somewhere it could be put down, whichever pose of U it
  /// is in. Exact.
  bool goal_contains_uncertainty = false;
  RegionTimings timings;
};

/// Computes the report for scene.GoalObject() with the scene's options. Precondition: `scene`
/// satisfies the checks of ParseScene (the region constructors throw std::invalid_argument on
/// values it rejects). Cost: dominated by G, one erosion and one Minkowski sum per slice.
RegionReport ComputeRegionReport(const Scene& scene);

/// Draws the report top-down, like the paper's figures, bottom layer first: the goal's support polygon,
/// G's slice at the estimated theta, the NGR, the other objects' footprints at their estimates
/// (with names), Volume(o, U), U's projection and o's footprint at its estimate; a legend naming
/// each layer and its bound, and a title with the scene name. Adds to `svg`; sets its title.
void DrawRegionReport(const Scene& scene, const RegionReport& report, geometry::SvgDocument& svg);

}  // namespace pushgrasp::planner
