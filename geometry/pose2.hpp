#pragma once
/// SE(2) poses with frame-named types (Drake's monogram notation, checked by the compiler):
/// Pose2<W, H> is X_WH, the pose of frame H measured in frame W. Composition only type-checks
/// when the inner frames agree: X_WO = X_WH * X_HO. Values are doubles; the exact transform a pose
/// stands for is ToExact() (rotation rounded to the nearest rational rotation, see rotation.hpp).

#include <cmath>

#include "geometry/planar.hpp"
#include "geometry/rigid_transform.hpp"

namespace pushgrasp::geometry {

/// Frame tags. Add new ones as empty structs.
namespace frames {
struct World {};   ///< W: the workspace frame (z up).
struct Hand {};    ///< H: palm centre, +y the pushing direction, x lateral (push-grasps).
struct Sweep {};   ///< S: the sweeping surface's frame, +y the sweep direction (HandGeometry::SweepProfile).
struct Object {};  ///< O: an object's body frame (footprint centred at its origin).
/// P: a pusher's own frame, moving with it (the push simulator's frame: the pusher is fixed in P
/// and pushes along +y). For a push-grasp profile it is the hand frame, for a sweep profile the
/// sweep frame (regions/capture_region.hpp names those identities).
struct Pusher {};
}  // namespace frames

/// Wraps an angle to [-pi, pi].
inline double WrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

template <class ToFrame, class FromFrame>
struct Pose2 {
  double x = 0;
  double y = 0;
  double theta = 0;

  /// The position of FromFrame's origin in ToFrame.
  Vec2 Translation() const { return {x, y}; }

  /// Maps a point expressed in FromFrame to ToFrame (double precision).
  Vec2 operator*(const Vec2& p_F) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * p_F.x() - s * p_F.y() + x, s * p_F.x() + c * p_F.y() + y};
  }

  /// X_AC = X_AB * X_BC.
  template <class Inner>
  friend Pose2<ToFrame, Inner> operator*(const Pose2& X_AB, const Pose2<FromFrame, Inner>& X_BC) {
    const Vec2 p = X_AB * X_BC.Translation();
    return {p.x(), p.y(), WrapAngle(X_AB.theta + X_BC.theta)};
  }

  /// X_BA from X_AB.
  Pose2<FromFrame, ToFrame> Inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-(c * x + s * y), s * x - c * y, WrapAngle(-theta)};
  }

  /// The exact rigid transform this pose stands for.
  RigidTransform2 ToExact() const { return RigidTransform2::FromPose(x, y, theta); }
};

using Pose2WH = Pose2<frames::World, frames::Hand>;
using Pose2WO = Pose2<frames::World, frames::Object>;
using Pose2HO = Pose2<frames::Hand, frames::Object>;
using Pose2WS = Pose2<frames::World, frames::Sweep>;
using Pose2SO = Pose2<frames::Sweep, frames::Object>;

}  // namespace pushgrasp::geometry
