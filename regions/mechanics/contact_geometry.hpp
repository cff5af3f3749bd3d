#pragma once
/// The shapes the push simulator moves against each other: the object's footprint as a rounded
/// convex polygon (the pusher's parts are RoundedSegments, hand_profile.hpp). The distance,
/// overlap and contact queries between them are internal (contact_geometry_internal.hpp).

#include <vector>

#include "geometry/planar.hpp"
#include "regions/mechanics/object_shape.hpp"

namespace pushgrasp::mechanics {

using geometry::Vec2;

/// Most vertices of a simulated footprint polygon.
inline constexpr int kMaxSimulatedVertices = 16;

/// The footprint as the simulator sees it: the points within `radius` of a convex polygon given
/// by its vertices in the object frame (counter-clockwise; a single vertex is a disk).
struct RoundedPolygon {
  std::vector<Vec2> vertices;
  double radius = 0;

  /// A box's rectangle (radius 0) or a cylinder's disk (one vertex at the origin, radius R).
  static RoundedPolygon Footprint(const ObjectShape& shape);
  /// Throws std::invalid_argument (ContractViolation) naming the problem unless there are 1 or
  /// 3..16 finite vertices forming a strictly convex counter-clockwise polygon and radius is
  /// finite, >= 0 (> 0 for a single vertex).
  void Validate() const;
  /// True when the object-frame point p_O lies in the rounded polygon (boundary included).
  bool Contains(const Vec2& p_O) const;
};

}  // namespace pushgrasp::mechanics
