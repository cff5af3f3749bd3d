#include "regions/volume.hpp"

namespace pushgrasp::regions {

PolygonSet FootprintVolumeOuter(const ObjectShape& shape, const SlicedRegion& poses, double tolerance) {
  return poses.SweptFootprintSumOuter(shape.FootprintOuter(), shape.IsRotationallySymmetric(), tolerance)
      .Projection();
}

WorkspaceVolume VolumeOuter(const ObjectShape& shape, const SlicedRegion& poses, double surface_z, double tolerance) {
  return WorkspaceVolume::Prism(FootprintVolumeOuter(shape, poses, tolerance), surface_z, surface_z + shape.height());
}

}  // namespace pushgrasp::regions
