#pragma once
/// Quasi-static pushing with an ellipsoidal limit surface (MECHANICS.md sections 2-3): how an
/// object on a support moves when a pusher touches it at one point.
///
/// Conventions: everything is in the object frame with the origin at the centre of friction
/// (COF). Forces are normalised so that f_max = 1; then the limit surface is
///   fx^2 + fy^2 + (m / c)^2 = 1,   c = m_max / f_max,
/// and the twist (vx, vy, omega) produced by a wrench w on it is along its normal,
///   V ∝ (fx, fy, m / c^2),   conversely   w ∝ (vx, vy, c^2 omega).
/// The support friction coefficient scales forces only, so it does not appear.

#include <Eigen/Core>

#include "regions/mechanics/object_shape.hpp"

namespace pushgrasp::mechanics {

/// Object twist (vx, vy, omega) about the COF, object frame.
using Twist = Eigen::Vector3d;
/// Friction wrench (fx, fy, m), moment about the COF.
using Wrench = Eigen::Vector3d;

/// How the object's weight is spread over its footprint.
enum class PressureModel {
  kUniform,  ///< uniform over the footprint
  kRim,      ///< all on the boundary (rim of a can, edges of a box)
  kPoint,    ///< all at the COF: c -> 0 (returned as 0)
};

/// c = m_max / f_max for the shape's footprint under a pressure model, COF at the centre:
/// disk 2R/3 (uniform), R (rim); rectangle with half-sides a, b, d = sqrt(a^2 + b^2):
/// d/3 + (a^3 ln((b+d)/a) + b^3 ln((a+d)/b)) / (6ab) (uniform), perimeter mean of |r| (rim).
double LimitSurfaceC(const ObjectShape& shape, PressureModel model);

/// The ellipsoidal limit surface for a given c > 0.
class LimitSurface {
 public:
  /// Throws std::invalid_argument unless c is finite and > 0.
  explicit LimitSurface(double c);
  double c() const { return c_; }
  /// The twist direction a wrench produces (the normal of the limit surface at w): (fx, fy, m/c^2).
  Twist TwistFor(const Wrench& w) const { return {w.x(), w.y(), w.z() / (c_ * c_)}; }
  /// The wrench direction that produces a twist: (vx, vy, c^2 omega).
  Wrench WrenchFor(const Twist& v) const { return {v.x(), v.y(), c_ * c_ * v.z()}; }
  /// w scaled onto the limit surface (w != 0).
  Wrench OnSurface(const Wrench& w) const;

 private:
  double c_;
};

/// A pusher contact: the contact point r (object frame, from the COF) and the unit normal n
/// pointing into the object (the direction the pusher can push).
struct PointContact {
  Eigen::Vector2d r;
  Eigen::Vector2d n;
};

/// The wrench a unit force f applied at r exerts about the COF: (fx, fy, r x f).
Wrench ContactWrench(const Eigen::Vector2d& r, const Eigen::Vector2d& f);
/// Velocity of the object point at r under twist v: (vx - omega ry, vy + omega rx).
Eigen::Vector2d PointVelocity(const Twist& v, const Eigen::Vector2d& r);

/// The motion cone at a contact with friction coefficient mu: the object twists produced by the
/// friction-cone edges f = n ± mu t (t = n rotated by +90 degrees) and the contact-point
/// velocities they give. A pusher velocity between the two contact-point velocities sticks.
struct MotionCone {
  Twist twist_plus, twist_minus;            ///< from f = n + mu t and f = n - mu t
  Eigen::Vector2d velocity_plus, velocity_minus;  ///< contact-point velocities of those twists
};
MotionCone ComputeMotionCone(const PointContact& contact, double mu, const LimitSurface& ls);

/// The sticking twist (contact point moves exactly with the pusher, v_p) in closed form:
///   vx = ((c^2 + rx^2) vpx + rx ry vpy) / (c^2 + rx^2 + ry^2),
///   vy = (rx ry vpx + (c^2 + ry^2) vpy) / (c^2 + rx^2 + ry^2),   omega = (rx vy - ry vx) / c^2.
Twist StickingTwist(const Eigen::Vector2d& r, const Eigen::Vector2d& v_p, const LimitSurface& ls);

enum class ContactMode { kSticking, kSlidingPlus, kSlidingMinus, kSeparating };

struct PushResponse {
  ContactMode mode;
  Twist twist;  ///< zero when separating
};

/// The object's twist when a point pusher moving with v_p pushes at `contact`: sticking inside
/// the motion cone; otherwise sliding along a cone edge, scaled so that the normal velocities
/// agree (kappa = v_p.n / v_e.n): the nearer edge, unless (small c, long lever) it would need a
/// pulling force or slip with its friction, then the other; separating when v_p.n <= 0.
PushResponse PointPushResponse(const PointContact& contact, const Eigen::Vector2d& v_p, double mu,
                               const LimitSurface& ls);

/// Face-contact form of the sticking test for a pusher at (p_x, p_y) on a face with normal +x
/// (tangent +y): sticking iff gamma_minus <= v_t / v_n <= gamma_plus, with
///   gamma_± = (±mu c^2 - p_x p_y ± mu p_x^2) / (c^2 + p_y^2 ∓ mu p_x p_y).
/// The ratio form is valid only while both denominators are positive (each friction-cone edge
/// moves the contact point away from the pusher); with a small c and a long lever an edge can
/// turn past the face tangent, and then only PointPushResponse's cone test decides.
struct FaceStickingBounds {
  double gamma_minus, gamma_plus;
};
FaceStickingBounds FaceContactGammas(double p_x, double p_y, double mu, const LimitSurface& ls);

/// Mason's voting theorem: the sense of rotation (+1 counter-clockwise, -1 clockwise, 0 none)
/// of the object pushed with v_p at `contact`, from the signs of the moments about the COF of the
/// two friction-cone edges and of the push direction (the majority of the three votes).
int VotedRotationSense(const PointContact& contact, const Eigen::Vector2d& v_p, double mu);

}  // namespace pushgrasp::mechanics

namespace pushgrasp::mechanics {

/// A disk (cylinder footprint) of radius R, COF at its centre, pushed at its rim by a circular
/// pusher of radius r_pusher moving straight (MECHANICS.md section 4). alpha is the angle between
/// the contact normal and the push direction (|alpha| < pi/2 while in contact).
struct DiskPush {
  double radius;         ///< R > 0
  double pusher_radius;  ///< r_pusher >= 0 (0: a point pusher)
  double mu;             ///< pusher-object friction, >= 0
  double c;              ///< limit-surface constant, > 0

  /// k = c^2 / (c^2 + R^2).
  double K() const { return c * c / (c * c + radius * radius); }
  /// Half-angle of the sticking cone: tan(beta) = mu (1 + R^2 / c^2).
  double StickingHalfAngle() const;
  /// Tilt of the centre's motion from the contact normal: min(atan(mu), atan(k tan|alpha|)).
  double Tilt(double alpha) const;
  /// d|alpha|/ds per unit push travel s: (sin|a| - cos|a| tan(tilt)) / (R + r_pusher) >= 0.
  double SlideRate(double alpha) const;
  /// Push travel after which a contact that starts at alpha0 has slid to |alpha| = pi/2 (the
  /// disk leaves the pusher's side), in closed form (log-tangent terms of the sticking and
  /// sliding branches). +infinity for alpha0 = 0: a head-on contact is pushed forever.
  double TravelToSlideOff(double alpha0) const;
};

}  // namespace pushgrasp::mechanics
