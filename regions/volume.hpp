#pragma once
/// The Volume operator of the paper: the workspace an object occupies at every pose of a region.

#include "regions/mechanics/object_shape.hpp"
#include "regions/pose_region.hpp"
#include "regions/workspace_volume.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;

/// Outer bound on the area (world frame) covered by the object's footprint at every pose of
/// `poses` (an outer bound, so that the result is one):
/// the union over slices of slice ⊕ (footprint swept over the slice's theta interval).
/// `tolerance` bounds the radial overshoot of each rotation sweep (metres).
PolygonSet FootprintVolumeOuter(const ObjectShape& shape, const OuterRegion<frames::World>& poses,
                                double tolerance = 2e-4);

/// Outer bound on Volume(o, R) as a workspace volume: the footprint volume extruded from the
/// support surface height `surface_z` to surface_z + height.
WorkspaceVolume VolumeOuter(const ObjectShape& shape, const OuterRegion<frames::World>& poses, double surface_z,
                            double tolerance = 2e-4);

}  // namespace pushgrasp::regions
