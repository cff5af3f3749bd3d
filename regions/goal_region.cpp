#include "regions/goal_region.hpp"

#include <optional>
#include <stdexcept>

namespace pushgrasp::regions {

using mechanics::ObjectShape;

namespace {

std::vector<ThetaInterval> GoalSlicing(const ObjectShape& shape, const GoalRegionOptions& options) {
  return UniformSlicing(options.slices, shape.IsRotationallySymmetric());
}

}  // namespace

InnerRegion<frames::World> StablePosesInner(const ObjectShape& shape, const PolygonSet& support,
                                            const GoalRegionOptions& options) {
  return GoalRegionInner(shape, {support, 0.0}, WorkspaceVolume(), options);
}

InnerRegion<frames::World> GoalRegionInner(const ObjectShape& shape, const SupportSurface& surface,
                                           const WorkspaceVolume& ngr, const GoalRegionOptions& options) {
  const PolygonSet blocked = ngr.AreaOverlapping(surface.z, surface.z + shape.height());
  std::vector<Slice> slices;
  for (const ThetaInterval& t : GoalSlicing(shape, options)) {
    // The sweep is a union of convex pieces K_j. Eroding by a union is intersecting the
    // erosions, and growing by it is uniting the sums, so each operation sees only convex K_j.
    const std::vector<PolygonSet> pieces =
        SweptFootprintPiecesOuter(shape.FootprintOuter(), t, shape.IsRotationallySymmetric(), options.tolerance);
    std::optional<PolygonSet> eroded;
    std::vector<PolygonSet> grown;
    for (const PolygonSet& piece : pieces) {
      const PolygonSet by_piece = surface.area.ErodedBy(piece);
      eroded = eroded ? eroded->Intersection(by_piece) : by_piece;
      if (!blocked.IsEmpty()) grown.push_back(blocked.MinkowskiSum(piece.Reflected()));
    }
    PolygonSet xy = *eroded;  // the sweep has at least one piece
    if (!xy.IsEmpty() && !grown.empty()) xy = xy.Difference(PolygonSet::UnionOf(grown));
    slices.push_back({t, std::move(xy)});
  }
  return InnerRegion<frames::World>(SlicedRegion(std::move(slices)));
}

}  // namespace pushgrasp::regions
