// Analytic against geometric: the closed-form sticking twist, the face-contact gamma test and the
// motion-cone construction must agree to 1e-9 on random contacts; twists lie on the limit
// surface's normal; the rotation sense obeys Mason's voting theorem.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "regions/mechanics/pushing_model.hpp"

namespace pushgrasp::mechanics {
namespace {

using Eigen::Vector2d;

rc::Gen<double> GenIn(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1000001), [lo, hi](int i) { return lo + (hi - lo) * i / 1e6; });
}

/// A contact on the boundary of a footprint of size ~10 cm: r anywhere within 6 cm, n a unit
/// direction pointing into the object (n . r < 0, so the pusher is outside).
struct RandomContact {
  PointContact contact;
  double mu, c;
};

rc::Gen<RandomContact> GenContact() {
  return rc::gen::exec([] {
    const double angle = *GenIn(-M_PI, M_PI), radius = *GenIn(0.005, 0.06);
    const Vector2d r(radius * std::cos(angle), radius * std::sin(angle));
    const double tilt = *GenIn(-1.2, 1.2);  // normal within ~70 degrees of pointing at the COF
    const Vector2d n = -Vector2d(std::cos(angle + tilt), std::sin(angle + tilt));
    return RandomContact{{r, n}, *GenIn(0.05, 1.0), *GenIn(0.01, 0.08)};
  });
}

double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

RC_GTEST_PROP(PushingModel, StickingTwistMovesTheContactWithThePusher, ()) {
  const RandomContact rcnt = *GenContact();
  const LimitSurface ls(rcnt.c);
  const double a = *GenIn(-M_PI, M_PI);
  const Vector2d v_p(std::cos(a), std::sin(a));
  const Twist v = StickingTwist(rcnt.contact.r, v_p, ls);
  RC_ASSERT((PointVelocity(v, rcnt.contact.r) - v_p).norm() <= 1e-12);
  // The twist is produced by a force through the contact point: m = r x f for w = H^-1 V.
  const Wrench w = ls.WrenchFor(v);
  RC_ASSERT(std::abs(w.z() - Cross(rcnt.contact.r, w.head<2>())) <= 1e-12);
}

RC_GTEST_PROP(PushingModel, TwistsLieOnTheLimitSurfaceNormal, ()) {
  const LimitSurface ls(*GenIn(0.01, 0.1));
  const Wrench w = ls.OnSurface(Wrench(*GenIn(-1, 1), *GenIn(-1, 1), *GenIn(-0.1, 0.1) + 1e-3));
  // On the surface: w^T A w = 1 with A = diag(1, 1, 1/c^2); the normal there is A w = V.
  const Twist v = ls.TwistFor(w);
  RC_ASSERT(std::abs(w.dot(v) - 1.0) <= 1e-12);
  const Eigen::Vector3d gradient_half(w.x(), w.y(), w.z() / (ls.c() * ls.c()));
  RC_ASSERT((v - gradient_half).norm() <= 1e-12 * v.norm());
  RC_ASSERT((ls.WrenchFor(v) - w).norm() <= 1e-12);
}

RC_GTEST_PROP(PushingModel, FaceGammasAgreeWithTheMotionCone, ()) {
  const double p_x = *GenIn(-0.08, -0.005), p_y = *GenIn(-0.06, 0.06), mu = *GenIn(0.05, 1.0);
  const LimitSurface ls(*GenIn(0.01, 0.08));
  const MotionCone cone = ComputeMotionCone({{p_x, p_y}, {1, 0}}, mu, ls);
  const FaceStickingBounds g = FaceContactGammas(p_x, p_y, mu, ls);
  // Valid while both cone edges move the contact away from the pusher (see the header); the
  // ratios grow without bound as a denominator nears 0, so compare relatively.
  const double c2 = ls.c() * ls.c();
  RC_PRE(c2 + p_y * p_y - mu * p_x * p_y > 1e-6 * c2 && c2 + p_y * p_y + mu * p_x * p_y > 1e-6 * c2);
  auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  RC_ASSERT(close(cone.velocity_plus.y() / cone.velocity_plus.x(), g.gamma_plus));
  RC_ASSERT(close(cone.velocity_minus.y() / cone.velocity_minus.x(), g.gamma_minus));
}

RC_GTEST_PROP(PushingModel, StickingDecisionMatchesTheGammaTest, ()) {
  const double p_x = *GenIn(-0.08, -0.005), p_y = *GenIn(-0.06, 0.06), mu = *GenIn(0.05, 1.0);
  const LimitSurface ls(*GenIn(0.01, 0.08));
  const Vector2d v_p(1.0, *GenIn(-3, 3));
  const FaceStickingBounds g = FaceContactGammas(p_x, p_y, mu, ls);
  // The ratio form holds while both cone edges move the contact away from the pusher.
  const double c2 = ls.c() * ls.c();
  RC_PRE(c2 + p_y * p_y - mu * p_x * p_y > 1e-9 && c2 + p_y * p_y + mu * p_x * p_y > 1e-9);
  RC_PRE(std::abs(v_p.y() - g.gamma_plus) > 1e-9 && std::abs(v_p.y() - g.gamma_minus) > 1e-9);
  const bool sticks = PointPushResponse({{p_x, p_y}, {1, 0}}, v_p, mu, ls).mode == ContactMode::kSticking;
  RC_CLASSIFY(sticks);
  RC_ASSERT(sticks == (g.gamma_minus <= v_p.y() && v_p.y() <= g.gamma_plus));
}

/// A random contact pushed with a unit velocity within 86 degrees of its normal, and the
/// model's response.
struct RandomPush {
  RandomContact contact;
  Vector2d v_p, n, t;
  PushResponse response;
};

rc::Gen<RandomPush> GenPush() {
  return rc::gen::exec([] {
    RandomPush push{*GenContact(), {}, {}, {}, {}};
    const double a = *GenIn(-1.5, 1.5);
    push.n = push.contact.contact.n;
    push.t = Vector2d(-push.n.y(), push.n.x());
    push.v_p = std::cos(a) * push.n + std::sin(a) * push.t;
    push.response = PointPushResponse(push.contact.contact, push.v_p, push.contact.mu, LimitSurface(push.contact.c));
    return push;
  });
}

RC_GTEST_PROP(PushingModel, SlidingKeepsNormalVelocityAndFollowsTheConeEdge, ()) {
  const RandomPush push = *GenPush();
  const RandomContact& rcnt = push.contact;
  const LimitSurface ls(rcnt.c);
  const Vector2d &n = push.n, &t = push.t, &v_p = push.v_p;
  const PushResponse& response = push.response;
  RC_CLASSIFY(response.mode == ContactMode::kSticking, "sticking");
  const Vector2d v_contact = PointVelocity(response.twist, rcnt.contact.r);
  RC_ASSERT(std::abs(v_contact.dot(n) - v_p.dot(n)) <= 1e-12);  // no penetration, no separation
  // The pusher can only push: the contact force, M V on the limit surface, has a positive normal
  // part (a small c and a long lever can turn the nearer cone edge past the tangent).
  RC_ASSERT(ls.WrenchFor(response.twist).head<2>().dot(n) > 0);
  if (response.mode == ContactMode::kSticking) {
    RC_ASSERT((v_contact - v_p).norm() <= 1e-12);
  } else {
    const MotionCone cone = ComputeMotionCone(rcnt.contact, rcnt.mu, ls);
    const Vector2d& edge = response.mode == ContactMode::kSlidingPlus ? cone.velocity_plus : cone.velocity_minus;
    RC_ASSERT(std::abs(Cross(v_contact, edge)) <= 1e-12 * v_contact.norm() * edge.norm());
    // Coulomb: the tangential friction on the object (+mu t on the plus edge) points the way the
    // pusher slides relative to the contact point.
    const double slip = (v_p - v_contact).dot(t);
    const bool slip_agrees = response.mode == ContactMode::kSlidingPlus ? slip > 0 : slip < 0;
    RC_ASSERT(slip_agrees);
  }
}

RC_GTEST_PROP(PushingModel, RotationSenseObeysTheVotingTheorem, ()) {
  const RandomPush push = *GenPush();
  const double omega = push.response.twist.z();
  RC_PRE(std::abs(omega) > 1e-9);
  RC_ASSERT((omega > 0 ? 1 : -1) == VotedRotationSense(push.contact.contact, push.v_p, push.contact.mu));
}

}  // namespace
}  // namespace pushgrasp::mechanics

namespace pushgrasp::mechanics {

inline void showValue(const DiskPush& d, std::ostream& os) {
  os.precision(17);
  os << "DiskPush{R=" << d.radius << " r_pusher=" << d.pusher_radius << " mu=" << d.mu << " c=" << d.c
     << " beta=" << d.StickingHalfAngle() << "}";
}

namespace {

rc::Gen<DiskPush> GenDiskPush() {
  return rc::gen::exec([] {
    const double radius = *GenIn(0.02, 0.06);
    return DiskPush{radius, *GenIn(0.0, 0.02), *GenIn(0.05, 1.0), radius * *GenIn(0.3, 1.0)};
  });
}

RC_GTEST_PROP(DiskClosedForm, TiltAgreesWithThePointContactModel, ()) {
  // The disk's contact normal passes through the COF; the general model must move the centre
  // along the normal tilted by exactly DiskPush::Tilt, and the sticking cone must match beta.
  const DiskPush disk = *GenDiskPush();
  const double alpha = *GenIn(0.01, 1.5);
  const Eigen::Vector2d n(std::sin(alpha), std::cos(alpha));  // push direction is +y
  const PushResponse response = PointPushResponse({-disk.radius * n, n}, {0.0, 1.0}, disk.mu, LimitSurface(disk.c));
  const Eigen::Vector2d v = response.twist.head<2>();
  const double tilt = std::atan2(std::abs(v.x() * n.y() - v.y() * n.x()), v.dot(n));
  RC_ASSERT(std::abs(tilt - disk.Tilt(alpha)) <= 1e-9);
  RC_ASSERT((response.mode == ContactMode::kSticking) == (alpha <= disk.StickingHalfAngle()));
}

RC_GTEST_PROP(DiskClosedForm, TravelEqualsTheIntegralOfTheRate, ()) {
  const DiskPush disk = *GenDiskPush();
  const double alpha0 = *GenIn(0.05, 1.5);
  // Simpson's rule for the travel = integral of d(alpha) / rate(alpha) from alpha0 to pi/2,
  // split at beta where the integrand has a kink. The integrand is steep near small alpha
  // (~1/sin alpha), so integrate over u = ln(alpha), where it is smooth: d(alpha) = alpha du.
  auto simpson = [&](double a, double b) {
    const int n = 4000;
    const double h = (std::log(b) - std::log(a)) / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      const double alpha = std::exp(std::log(a) + i * h);
      sum += weight * alpha / disk.SlideRate(alpha);
    }
    return sum * h / 3;
  };
  const double beta = disk.StickingHalfAngle();
  const double numeric = alpha0 < beta ? simpson(alpha0, beta) + simpson(beta, M_PI / 2) : simpson(alpha0, M_PI / 2);
  RC_ASSERT(std::abs(disk.TravelToSlideOff(alpha0) - numeric) <= 1e-6 * numeric);
}

RC_GTEST_PROP(DiskClosedForm, MoreFrictionOrLargerCMeansLongerTravel, ()) {
  // Worst case for funnelling (MECHANICS.md section 4): the largest mu and c slide slowest.
  const DiskPush disk = *GenDiskPush();
  const double alpha0 = *GenIn(0.05, 1.5);
  DiskPush more_mu = disk, more_c = disk;
  more_mu.mu *= 1.5;
  more_c.c = std::min(disk.radius, disk.c * 1.2);
  RC_ASSERT(more_mu.TravelToSlideOff(alpha0) >= disk.TravelToSlideOff(alpha0));
  RC_ASSERT(more_c.TravelToSlideOff(alpha0) >= disk.TravelToSlideOff(alpha0) * (1 - 1e-12));
}

}  // namespace
}  // namespace pushgrasp::mechanics
