#pragma once
/// Stable poses and goal regions: where an object may be put down.
///   StablePoses(o, S): poses whose footprint lies on the support polygon S.
///   G = StablePoses(o) - NGR: ... and whose footprint stays out of the negative goal region.

#include "regions/mechanics/object_shape.hpp"
#include "regions/pose_region.hpp"
#include "regions/workspace_volume.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;

/// A horizontal support surface: the polygon it offers (world frame) at height z.
struct SupportSurface {
  PolygonSet area;
  double z = 0;
};

struct GoalRegionOptions {
  int slices = 36;          ///< theta slices over [-pi, pi] for orientation-dependent shapes
  double tolerance = 2e-4;  ///< radial overshoot of the footprint rotation sweeps (metres)
};

/// Inner bound on StablePoses(o, S): per slice, S ⊖ Sweep where Sweep is the outer bound of the
/// footprint swept over the slice (eroding by a superset gives a subset). One full-circle slice
/// for rotationally symmetric shapes.
InnerRegion<frames::World> StablePosesInner(const ObjectShape& shape, const PolygonSet& support,
                                            const GoalRegionOptions& options = {});

/// Inner bound on G = StablePoses(o, surface) - NGR: per slice,
///   (S ⊖ Sweep) - (A ⊕ -Sweep),
/// where A is the NGR's area over the object's height range [z, z + height] and -Sweep the
/// reflected outer sweep (the set of positions whose footprint could touch A's interior is
/// inside A ⊕ -Sweep). Every pose in the result has its true footprint on S and out of the NGR.
InnerRegion<frames::World> GoalRegionInner(const ObjectShape& shape, const SupportSurface& surface,
                                           const WorkspaceVolume& ngr, const GoalRegionOptions& options = {});

}  // namespace pushgrasp::regions
