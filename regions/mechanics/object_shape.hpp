#pragma once
/// The shapes of movable objects as the region code sees them: a footprint in the object frame
/// (origin at the footprint centre, which is also the default centre of friction) and a height.

#include <string>

#include "geometry/polygon_set.hpp"

namespace pushgrasp::mechanics {

using geometry::Bound;
using geometry::PolygonSet;

/// Sides of the polygons that bound circles (cylinder footprints).
inline constexpr int kCircleSides = 32;

class ObjectShape {
 public:
  enum class Kind { kBox, kCylinder };

  /// A box with full side lengths size_x, size_y and a height. Throws std::invalid_argument
  /// naming the value unless all are finite and > 0.
  static ObjectShape Box(double size_x, double size_y, double height);
  /// An upright cylinder. Throws std::invalid_argument unless radius, height are finite and > 0.
  static ObjectShape Cylinder(double radius, double height);

  Kind kind() const { return kind_; }
  double size_x() const { return size_x_; }  ///< box: full x size; cylinder: diameter
  double size_y() const { return size_y_; }  ///< box: full y size; cylinder: diameter
  double radius() const { return size_x_ / 2; }  ///< cylinder radius (box: half size_x)
  double height() const { return height_; }
  bool IsRotationallySymmetric() const { return kind_ == Kind::kCylinder; }
  /// Radius of the smallest origin-centred disk containing the footprint.
  double BoundingRadius() const;

  /// Outer bound of the footprint in the object frame: the exact rectangle for a box, the
  /// circumscribed kCircleSides-gon for a cylinder. Convex.
  const PolygonSet& FootprintOuter() const { return footprint_outer_; }
  /// True membership of an object-frame point in the footprint (for tests and sampling).
  bool FootprintContains(const geometry::Vec2& p_O) const;

  /// "box 0.1 x 0.06 x 0.2 m" / "cylinder r=0.033 h=0.12 m".
  std::string Describe() const;

 private:
  ObjectShape(Kind kind, double size_x, double size_y, double height);
  Kind kind_;
  double size_x_, size_y_, height_;
  PolygonSet footprint_outer_;
};

}  // namespace pushgrasp::mechanics
