#include "regions/volume.hpp"

namespace pushgrasp::regions {

using mechanics::ObjectShape;

PolygonSet FootprintVolumeOuter(const ObjectShape& shape, const OuterRegion<frames::World>& poses, double tolerance) {
  // One union over every (slice ⊕ convex sweep piece): the per-slice unions of
  // SlicedRegion::SweptFootprintSumOuter would only be united again.
  std::vector<PolygonSet> sums;
  for (const Slice& s : poses.slices()) {
    for (const PolygonSet& piece :
         SweptFootprintPiecesOuter(shape.FootprintOuter(), s.theta, shape.IsRotationallySymmetric(), tolerance)) {
      sums.push_back(s.xy.MinkowskiSum(piece));
    }
  }
  return PolygonSet::UnionOf(sums);
}

WorkspaceVolume VolumeOuter(const ObjectShape& shape, const OuterRegion<frames::World>& poses, double surface_z,
                            double tolerance) {
  return WorkspaceVolume::Prism(FootprintVolumeOuter(shape, poses, tolerance), surface_z, surface_z + shape.height());
}

}  // namespace pushgrasp::regions
