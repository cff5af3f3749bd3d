#pragma once
/// Exact rigid motions of the plane: p -> R p + t with R a rational rotation (rotation.hpp) and t
/// an exact rational vector. Composition and inversion are exact, so a change of frame followed
/// by its inverse gives back exactly the same set.

#include <memory>

#include "geometry/planar.hpp"
#include "geometry/rotation.hpp"

namespace pushgrasp::geometry {

namespace internal {
struct RigidTransformImpl;
}

class RigidTransform2 {
 public:
  /// The identity.
  RigidTransform2();
  /// p -> rotation * p + translation (translation converted exactly from doubles).
  RigidTransform2(const Rotation2& rotation, const Vec2& translation);
  /// The exact transform of a double pose (x, y, theta): Rotation2::Nearest(theta) and (x, y).
  static RigidTransform2 FromPose(double x, double y, double theta);

  /// The exact inverse.
  RigidTransform2 Inverse() const;
  /// (this * other)(p) = this(other(p)), exact.
  RigidTransform2 operator*(const RigidTransform2& other) const;

  /// Nearest double to the rotation angle.
  double Angle() const;
  /// Applies the transform in double precision (for drawing and sampling).
  Vec2 ApplyApprox(const Vec2& p) const;

  const internal::RigidTransformImpl& impl() const { return *impl_; }

 private:
  explicit RigidTransform2(std::shared_ptr<const internal::RigidTransformImpl> impl);
  std::shared_ptr<const internal::RigidTransformImpl> impl_;
};

}  // namespace pushgrasp::geometry
