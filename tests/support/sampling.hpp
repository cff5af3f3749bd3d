#pragma once
// Double-precision samplers of the true sets that bounds are tested against.

#include <cmath>
#include <random>

#include "geometry/planar.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/uncertainty_region.hpp"

namespace pushgrasp::testing {

using geometry::Vec2;

/// Fraction by which samples of a true set are pulled towards its centre, so that double
/// rounding of a sample on the true boundary cannot be mistaken for a bound violation.
inline constexpr double kShrink = 1 - 1e-9;

inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A point uniformly distributed in the unit ball of dimension `dim` (2 or 3).
inline Eigen::Vector3d InUnitBall(std::mt19937_64& rng, int dim) {
  for (;;) {
    Eigen::Vector3d v(Uniform(rng, -1, 1), Uniform(rng, -1, 1), dim == 3 ? Uniform(rng, -1, 1) : 0.0);
    if (v.squaredNorm() <= 1) return v;
  }
}

/// Degrees of freedom of the uncertainty ellipsoid of `shape` (uncertainty_region.hpp).
inline int EllipsoidDof(const mechanics::ObjectShape& shape) { return shape.IsRotationallySymmetric() ? 2 : 3; }

/// The pose at the unit-ball point `u` (dimension EllipsoidDof) of the true ellipsoid scaled by
/// kShrink; theta is uniform when the shape is rotationally symmetric.
inline Eigen::Vector3d EllipsoidPose(std::mt19937_64& rng, const mechanics::ObjectShape& shape,
                                     const regions::PoseGaussian& e, const regions::UncertaintyOptions& o,
                                     const Eigen::Vector3d& u) {
  const int dof = EllipsoidDof(shape);
  const double k = regions::MahalanobisRadius(o.epsilon, dof) * kShrink;
  const double theta = dof == 3 ? e.theta + k * e.sigma_theta * u.z() : Uniform(rng, -M_PI, M_PI);
  return {e.x + k * e.sigma_x * u.x(), e.y + k * e.sigma_y * u.y(), theta};
}

/// A pose (x, y, theta) uniformly distributed in the true uncertainty ellipsoid.
inline Eigen::Vector3d PoseInEllipsoid(std::mt19937_64& rng, const mechanics::ObjectShape& shape,
                                       const regions::PoseGaussian& e, const regions::UncertaintyOptions& o) {
  return EllipsoidPose(rng, shape, e, o, InUnitBall(rng, EllipsoidDof(shape)));
}

/// A point uniformly distributed on the unit sphere of dimension `dim` (2: the circle, or 3).
inline Eigen::Vector3d OnUnitSphere(std::mt19937_64& rng, int dim) {
  for (;;) {
    const Eigen::Vector3d v = InUnitBall(rng, dim);
    if (v.squaredNorm() > 1e-6) return v.normalized();
  }
}

/// A pose on the surface of the true uncertainty ellipsoid, pulled in by kShrink: a true member
/// on the true set's boundary, where an outer bound that is slightly too small fails.
inline Eigen::Vector3d PoseOnEllipsoid(std::mt19937_64& rng, const mechanics::ObjectShape& shape,
                                       const regions::PoseGaussian& e, const regions::UncertaintyOptions& o) {
  return EllipsoidPose(rng, shape, e, o, OnUnitSphere(rng, EllipsoidDof(shape)));
}

/// A point uniformly distributed in the true footprint (object frame), shrunk by kShrink.
inline Vec2 PointInFootprint(std::mt19937_64& rng, const mechanics::ObjectShape& shape) {
  if (shape.IsRotationallySymmetric()) return InUnitBall(rng, 2).head<2>() * shape.radius() * kShrink;
  return Vec2(Uniform(rng, -0.5, 0.5) * shape.size_x(), Uniform(rng, -0.5, 0.5) * shape.size_y()) * kShrink;
}

/// Rotates p by theta (double precision).
inline Vec2 Rotate(double theta, const Vec2& p) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

}  // namespace pushgrasp::testing
