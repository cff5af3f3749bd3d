#include "regions/mechanics/pushing_model.hpp"

#include <cmath>
#include <string>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::mechanics {

using Eigen::Vector2d;

namespace {
double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
int Sign(double v) { return (v > 0) - (v < 0); }
}  // namespace

double LimitSurfaceC(const ObjectShape& shape, PressureModel model) {
  if (model == PressureModel::kPoint) return 0.0;
  if (shape.kind() == ObjectShape::Kind::kCylinder) {
    const double r = shape.radius();
    return model == PressureModel::kUniform ? 2 * r / 3 : r;
  }
  const double a = shape.size_x() / 2, b = shape.size_y() / 2, d = std::hypot(a, b);
  const double log_a = std::log((b + d) / a), log_b = std::log((a + d) / b);
  if (model == PressureModel::kUniform) return d / 3 + (a * a * a * log_a + b * b * b * log_b) / (6 * a * b);
  // Rim: the mean of |r| over the perimeter; a side at x = a contributes
  // the integral of sqrt(a^2 + y^2) over y in [-b, b] = b d + a^2 ln((b + d) / a).
  return d / 2 + (a * a * log_a + b * b * log_b) / (2 * (a + b));
}

LimitSurface::LimitSurface(double c) : c_(c) {
  PUSHGRASP_REQUIRE(std::isfinite(c) && c > 0, "LimitSurface: c must be finite and > 0, got " + std::to_string(c));
}

Wrench LimitSurface::OnSurface(const Wrench& w) const {
  const double norm = std::sqrt(w.x() * w.x() + w.y() * w.y() + (w.z() / c_) * (w.z() / c_));
  return w / norm;
}

Wrench ContactWrench(const Vector2d& r, const Vector2d& f) { return {f.x(), f.y(), Cross(r, f)}; }

Vector2d PointVelocity(const Twist& v, const Vector2d& r) {
  return {v.x() - v.z() * r.y(), v.y() + v.z() * r.x()};
}

MotionCone ComputeMotionCone(const PointContact& contact, double mu, const LimitSurface& ls) {
  const Vector2d t(-contact.n.y(), contact.n.x());
  MotionCone cone;
  cone.twist_plus = ls.TwistFor(ContactWrench(contact.r, contact.n + mu * t));
  cone.twist_minus = ls.TwistFor(ContactWrench(contact.r, contact.n - mu * t));
  cone.velocity_plus = PointVelocity(cone.twist_plus, contact.r);
  cone.velocity_minus = PointVelocity(cone.twist_minus, contact.r);
  return cone;
}

Twist StickingTwist(const Vector2d& r, const Vector2d& v_p, const LimitSurface& ls) {
  const double c2 = ls.c() * ls.c(), rx = r.x(), ry = r.y();
  const double den = c2 + rx * rx + ry * ry;
  const double vx = ((c2 + rx * rx) * v_p.x() + rx * ry * v_p.y()) / den;
  const double vy = (rx * ry * v_p.x() + (c2 + ry * ry) * v_p.y()) / den;
  return {vx, vy, (rx * vy - ry * vx) / c2};
}

PushResponse PointPushResponse(const PointContact& contact, const Vector2d& v_p, double mu, const LimitSurface& ls) {
  if (v_p.dot(contact.n) <= 0) return {ContactMode::kSeparating, Twist::Zero()};
  const MotionCone cone = ComputeMotionCone(contact, mu, ls);
  // The map from contact force to contact-point velocity is positive definite, so it keeps the
  // orientation of the friction cone: velocity_minus -> velocity_plus is counter-clockwise.
  if (Cross(cone.velocity_minus, v_p) >= 0 && Cross(v_p, cone.velocity_plus) >= 0) {
    return {ContactMode::kSticking, StickingTwist(contact.r, v_p, ls)};
  }
  // Sliding on an edge of the friction cone: the edge must push (its contact-point velocity
  // has a positive normal part, so kappa > 0) and the contact must slip against the friction it
  // carries (f = n + mu t slips along -t, f = n - mu t along +t). The edge nearer v_p is that
  // edge except when a small c and a long lever turn an edge past the face tangent.
  const Vector2d t(-contact.n.y(), contact.n.x());
  const bool nearer_plus = Cross(v_p, cone.velocity_plus) < 0;
  for (const bool plus : {nearer_plus, !nearer_plus}) {
    const Vector2d& v_e = plus ? cone.velocity_plus : cone.velocity_minus;
    if (!(v_e.dot(contact.n) > 0)) continue;
    const double kappa = v_p.dot(contact.n) / v_e.dot(contact.n);
    const double slip = (kappa * v_e - v_p).dot(t);
    if (plus ? slip <= 0 : slip >= 0) {
      return {plus ? ContactMode::kSlidingPlus : ContactMode::kSlidingMinus,
              kappa * (plus ? cone.twist_plus : cone.twist_minus)};
    }
  }
  const Vector2d& v_e = nearer_plus ? cone.velocity_plus : cone.velocity_minus;
  const double kappa = v_p.dot(contact.n) / v_e.dot(contact.n);
  return {nearer_plus ? ContactMode::kSlidingPlus : ContactMode::kSlidingMinus,
          kappa * (nearer_plus ? cone.twist_plus : cone.twist_minus)};
}

FaceStickingBounds FaceContactGammas(double p_x, double p_y, double mu, const LimitSurface& ls) {
  const double c2 = ls.c() * ls.c();
  return {(-mu * c2 - p_x * p_y - mu * p_x * p_x) / (c2 + p_y * p_y + mu * p_x * p_y),
          (mu * c2 - p_x * p_y + mu * p_x * p_x) / (c2 + p_y * p_y - mu * p_x * p_y)};
}

int VotedRotationSense(const PointContact& contact, const Vector2d& v_p, double mu) {
  const Vector2d t(-contact.n.y(), contact.n.x());
  const int votes = Sign(Cross(contact.r, contact.n + mu * t)) + Sign(Cross(contact.r, contact.n - mu * t)) +
                    Sign(Cross(contact.r, v_p));
  return Sign(votes);
}

}  // namespace pushgrasp::mechanics

namespace pushgrasp::mechanics {

double DiskPush::StickingHalfAngle() const { return std::atan(mu * (1 + radius * radius / (c * c))); }

double DiskPush::Tilt(double alpha) const {
  const double a = std::abs(alpha);
  // At and beyond pi/2 (reached by rounding) tan changes sign; the limit there is sliding.
  if (a >= M_PI / 2) return std::atan(mu);
  return std::min(std::atan(mu), std::atan(K() * std::tan(a)));
}

double DiskPush::SlideRate(double alpha) const {
  const double a = std::abs(alpha);
  return (std::sin(a) - std::cos(a) * std::tan(Tilt(a))) / (radius + pusher_radius);
}

double DiskPush::TravelToSlideOff(double alpha0) const {
  const double a0 = std::abs(alpha0);
  if (a0 == 0) return INFINITY;
  const double lever = radius + pusher_radius, beta = StickingHalfAngle(), psi = std::atan(mu);
  // Sliding branch: d alpha / ds = sqrt(1 + mu^2) sin(alpha - psi) / lever, integrated to pi/2.
  auto slide_from = [&](double a) {
    return lever / std::sqrt(1 + mu * mu) *
           (std::log(std::tan((M_PI / 2 - psi) / 2)) - std::log(std::tan((a - psi) / 2)));
  };
  if (a0 >= beta) return slide_from(a0);
  // Sticking branch up to beta: d alpha / ds = (1 - k) sin(alpha) / lever.
  return lever / (1 - K()) * (std::log(std::tan(beta / 2)) - std::log(std::tan(a0 / 2))) + slide_from(beta);
}

}  // namespace pushgrasp::mechanics
