#pragma once
/// WorkspaceVolume: a 2.5D set of workspace points, as polygon sets in disjoint height bands
/// (a union of prisms area x [z0, z1]). Used for occupied space, swept volumes and NGRs, so
/// that a tall arm link passing above a low can does not block it.

#include <vector>

#include "geometry/polygon_set.hpp"

namespace pushgrasp::regions {

using geometry::PolygonSet;

struct HeightBand {
  double z0 = 0, z1 = 0;  ///< z0 < z1, metres
  PolygonSet area;
};

class WorkspaceVolume {
 public:
  /// The empty volume.
  WorkspaceVolume() = default;
  /// area x [z0, z1]. Throws std::invalid_argument unless z0 < z1 (finite).
  static WorkspaceVolume Prism(PolygonSet area, double z0, double z1);

  bool IsEmpty() const { return bands_.empty(); }
  /// Bands sorted by z, interiors disjoint, areas non-empty.
  const std::vector<HeightBand>& bands() const { return bands_; }

  /// The union (exact), refined to the common height breakpoints.
  WorkspaceVolume Union(const WorkspaceVolume& other) const;
  /// The union of many volumes at once: one polygon union per height band (faster than folding
  /// Union). Neighbouring bands covered by the same input bands are merged.
  static WorkspaceVolume UnionOf(const std::vector<WorkspaceVolume>& volumes);
  /// The interiors of this volume and of area x [z0, z1] intersect (touching does not count).
  bool Penetrates(const PolygonSet& area, double z0, double z1) const;
  /// Union of the areas of the bands whose height range overlaps (z0, z1) with positive length:
  /// the part of the volume that an object spanning [z0, z1] must stay out of.
  PolygonSet AreaOverlapping(double z0, double z1) const;
  /// Union of all areas (top-down view).
  PolygonSet Footprint() const;

 private:
  std::vector<HeightBand> bands_;
};

}  // namespace pushgrasp::regions
