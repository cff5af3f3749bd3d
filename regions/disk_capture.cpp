#include "regions/disk_capture.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::regions {

using geometry::Vec2;
using mechanics::HandGeometry;

using geometry::PolygonSet;
using geometry::Ring2d;

namespace {

/// Every vertex is pulled this far inside the exact region, so that rounding in the closed
/// form (relative 1e-16 of coordinates ~0.1 m) can never put it outside.
constexpr double kMargin = 1e-9;
/// Smallest tolerance honoured, and the smallest arc piece (rad) refinement goes down to.
constexpr double kMinTolerance = 1e-6;
constexpr double kMinPiece = 1e-9;
/// Vertical clearance required between the top and bottom chains of a piece.
constexpr double kClearance = 1e-9;
/// The fingertip band is cut at a contact angle of at least this (rad). Below the cut the top is
/// so steep in x (slope up to 2 / alpha, as d* grows like -log(alpha)) that rounding an x near
/// the fingertip (1e-16 m) would move it by more than the clearance: long pushes reach such
/// angles (alpha ~ 1e-8 at d = 1.7 m for a 3.3 cm can) and gave self-intersecting rings.
constexpr double kMinCutAngle = 1e-5;

/// Intersection of the lines p + s u and q + t v (not parallel).
Vec2 LineIntersection(const Vec2& p, const Vec2& u, const Vec2& q, const Vec2& v) {
  const double den = u.x() * v.y() - u.y() * v.x();
  const Vec2 w = q - p;
  return p + u * ((w.x() * v.y() - w.y() * v.x()) / den);
}

/// The largest y of the polyline `chain` (x-monotone up to vertical steps) at x; -inf outside.
double ChainY(const std::vector<Vec2>& chain, double x) {
  double y = -INFINITY;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const Vec2 &p = chain[i], &q = chain[i + 1];
    const double lo = std::min(p.x(), q.x()), hi = std::max(p.x(), q.x());
    if (x < lo || x > hi) continue;
    if (hi - lo <= 0) {
      y = std::max({y, p.y(), q.y()});
    } else {
      y = std::max(y, p.y() + (q.y() - p.y()) * (x - p.x()) / (q.x() - p.x()));
    }
  }
  return y;
}

}  // namespace

DiskCapture::DiskCapture(double radius, const HandGeometry& hand, double aperture, double mu_hi, double c_hi)
    : radius_(radius),
      half_aperture_(aperture / 2),
      tip_y_(hand.finger_length - hand.finger_radius),
      rho_(radius + hand.finger_radius),
      palm_half_width_(hand.palm_width / 2),
      push_{radius, hand.finger_radius, mu_hi, c_hi} {
  PUSHGRASP_REQUIRE(std::isfinite(radius) && radius > 0, "radius must be finite and > 0, got " + std::to_string(radius));
  PUSHGRASP_REQUIRE(std::isfinite(mu_hi) && mu_hi >= 0, "mu_hi must be finite and >= 0, got " + std::to_string(mu_hi));
  PUSHGRASP_REQUIRE(std::isfinite(c_hi) && c_hi > 0 && c_hi <= radius,
          "c_hi must be in (0, radius]: no pressure distribution on a disk has c > R; got " + std::to_string(c_hi));
  hand.PushGraspProfile(aperture);  // validates the aperture against the hand
  PUSHGRASP_REQUIRE(half_aperture_ - rho_ > 0, "aperture " + std::to_string(aperture) + " m is too small for a disk of radius " +
                                         std::to_string(radius) + " m (need aperture/2 - finger_radius > radius)");
  PUSHGRASP_REQUIRE(tip_y_ >= radius, "the fingers are too short for this disk (need finger_length - finger_radius >= radius)");
}

double DiskCapture::Alpha(double x) const {
  return std::asin(std::clamp((half_aperture_ - std::abs(x)) / rho_, 0.0, 1.0));
}

double DiskCapture::SlideRateAt(double alpha) const { return push_.SlideRate(alpha); }

double DiskCapture::TravelAfterContactAt(double alpha) const {
  return push_.TravelToSlideOff(alpha) + (tip_y_ - radius_);
}

double DiskCapture::FirstContactY(double x) const {
  const double ax = std::abs(x);
  if (ax <= GapHalfWidth()) return radius_;
  if (ax < half_aperture_ + rho_) {
    const double dx = ax - half_aperture_;
    return tip_y_ + std::sqrt(std::max(0.0, rho_ * rho_ - dx * dx));
  }
  if (ax <= palm_half_width_) return radius_;
  if (ax < palm_half_width_ + radius_) {
    const double dx = ax - palm_half_width_;
    return std::sqrt(std::max(0.0, radius_ * radius_ - dx * dx));
  }
  return INFINITY;
}

double DiskCapture::TravelAfterContact(double x) const {
  const double ax = std::abs(x);
  if (ax <= GapHalfWidth()) return 0;
  if (ax < half_aperture_) return TravelAfterContactAt(Alpha(x));
  return INFINITY;
}

double DiskCapture::RequiredTravel(double x, double y) const {
  const double contact = FirstContactY(x);
  if (!(y >= contact)) return INFINITY;
  return y - contact + TravelAfterContact(x);
}

DiskCapture::InnerPolygonResult DiskCapture::InnerPolygon(double distance, double tolerance) const {
  PUSHGRASP_REQUIRE(std::isfinite(distance), "push distance must be finite");
  PUSHGRASP_REQUIRE(tolerance > 0, "tolerance must be > 0");
  const double g = GapHalfWidth(), R = radius_, L = tip_y_, rho = rho_, h = half_aperture_;
  // The band stops at alpha_cut (a cut of the piece grid, independent of d). Every pose it loses,
  // arc(alpha) + (0, t) with alpha < alpha_cut and t <= H(alpha) <= H(alpha_cut), lies within
  // rho alpha_cut = tolerance / 4 of the captured pose arc(alpha_cut) + (0, t).
  tolerance = std::max({tolerance, kMinTolerance, 4 * rho * kMinCutAngle});
  const double alpha_cut = std::min(M_PI / 4, tolerance / (4 * rho)), cut_gap = rho * alpha_cut;
  InnerPolygonResult result;
  const double d = distance - kMargin;  // the travel the top chain is computed for
  if (!(d > 2 * kMargin)) {
    result.certified_gap = INFINITY;  // C(a, d) is at most a sliver on the palm line
    return result;
  }
  const double slide_budget = d - (L - R);  // travel left for sliding round a fingertip
  const double mu = push_.mu, k = push_.K();

  auto height = [&](double a) { return slide_budget - push_.TravelToSlideOff(a); };  // H(alpha)
  auto arc = [&](double a) { return Vec2(h - rho * std::sin(a), L + rho * std::cos(a)); };
  auto top = [&](double a) { return Vec2(arc(a) + Vec2(0, height(a) - kMargin)); };
  auto top_tangent = [&](double a) {
    return Vec2(-rho * std::cos(a), -rho * std::sin(a) + 1 / SlideRateAt(a));
  };
  // The top is convex in x on (alpha_v, alpha_s), the sticking branch past its inflection, and
  // concave elsewhere; both are cuts of the piece grid, so no piece mixes the two.
  const double alpha_v = std::atan(1 / std::sqrt(k)), alpha_s = push_.StickingHalfAngle();
  const bool has_convex_stretch = alpha_v < alpha_s;
  // The grid of arc pieces depends on the hand, the disk, mu, c and the tolerance, but not on d,
  // so regions for longer pushes contain those for shorter ones exactly (finer pieces would
  // only enlarge them: chords of a concave function rise, tangent polylines of a convex one
  // rise, and the tangent polyline under the arc sinks). A piece is fine enough when
  // 2 (top gap + bottom gap) <= tolerance: the factor 2 covers the tip (below).
  // |Q''(alpha)| <= rho + rho q'max / q(a)^2 on [a, b]: the slide rate is q / rho with q
  // increasing (sticking (1 - k) sin, sliding sin - mu cos), |q'| <= sqrt(1 + mu^2).
  const double q_slope_max = std::sqrt(1 + mu * mu);
  auto piece_gaps = [&](double a, double b) {
    const double span = b - a, q_min = SlideRateAt(a) * rho;
    const double curvature = rho + rho * q_slope_max / (q_min * q_min);
    const bool convex = has_convex_stretch && a >= alpha_v && b <= alpha_s;
    const double top_gap = span * span * (convex ? 0.5 : 0.125) * curvature;
    const double bottom_gap = rho * (1 / std::cos(span / 2) - 1);
    return std::array<double, 2>{top_gap, bottom_gap};
  };
  // The piece next to the cut also pays for the poses lost beyond it.
  auto fine_enough = [&](double a, double b) {
    const auto [top_gap, bottom_gap] = piece_gaps(a, b);
    return 2 * (top_gap + bottom_gap) + 4 * kMargin + (a == alpha_cut ? cut_gap : 0) <= tolerance ||
           b - a <= kMinPiece;
  };

  // Chains in x-increasing order (alpha decreasing), margins applied.
  std::vector<Vec2> bottom_chain, top_chain;
  double certified_gap = 2 * kMargin;
  bool band_open = height(M_PI / 2) - 2 * kMargin > kClearance;
  if (band_open) {
    bottom_chain.push_back(arc(M_PI / 2) + Vec2(0, kMargin));
    top_chain.push_back(top(M_PI / 2));
  }
  // Emits piece [a, b] (b already emitted); returns false where the band ends inside it.
  auto emit = [&](double a, double b) {
    const double half = (b - a) / 2, mid = (a + b) / 2;
    const Vec2 corner = Vec2(h, L) + rho / std::cos(half) * Vec2(-std::sin(mid), std::cos(mid));
    const std::vector<Vec2> bottom = {arc(b) + Vec2(0, kMargin), corner + Vec2(0, kMargin), arc(a) + Vec2(0, kMargin)};
    std::vector<Vec2> upper = {top(b)};
    if (has_convex_stretch && a >= alpha_v && b <= alpha_s) {
      upper.push_back(LineIntersection(top(b), top_tangent(b), top(a), top_tangent(a)) - Vec2(0, kMargin));
    }
    upper.push_back(top(a));
    const auto [top_gap, bottom_gap] = piece_gaps(a, b);
    const double piece_gap = 2 * (top_gap + bottom_gap) + 4 * kMargin;
    certified_gap = std::max(certified_gap, piece_gap);
    // Walk the breakpoints of both chains; stop where the top comes within kClearance of the
    // bottom. Lost beyond that: poses of height H <= top gap + bottom gap over an arc
    // rho (alpha* - alpha_c) <= H q <= H (H' = rho / q), all within 2 (top + bottom gap).
    std::vector<double> xs;
    for (const std::vector<Vec2>* chain : {&bottom, static_cast<const std::vector<Vec2>*>(&upper)}) {
      for (const Vec2& v : *chain) xs.push_back(v.x());
    }
    std::sort(xs.begin(), xs.end());
    auto clearance = [&](double x) { return ChainY(upper, x) - ChainY(bottom, x) - kClearance; };
    for (std::size_t i = 1; i < xs.size(); ++i) {
      if (xs[i] <= xs[i - 1]) continue;
      const double c0 = clearance(xs[i - 1]), c1 = clearance(xs[i]);
      if (c1 < 0) {
        const double x_end = c0 <= 0 ? xs[i - 1] : xs[i - 1] + (xs[i] - xs[i - 1]) * c0 / (c0 - c1);
        // Both end points are pulled a quarter clearance off their chains, so that rounding
        // cannot put them outside the region of a longer push (which shares the bottom chain).
        bottom_chain.emplace_back(x_end, ChainY(bottom, x_end) + kClearance / 4);
        top_chain.emplace_back(x_end, ChainY(upper, x_end) - kClearance / 4);
        return false;
      }
      for (const Vec2& v : bottom) {
        if (v.x() == xs[i] && v != bottom.front()) bottom_chain.push_back(v);
      }
      for (const Vec2& v : upper) {
        if (v.x() == xs[i] && v != upper.front()) top_chain.push_back(v);
      }
    }
    if (a == alpha_cut) certified_gap = std::max(certified_gap, piece_gap + cut_gap);
    return true;
  };
  // Pieces from alpha = pi/2 (next to the gap) outwards, refining each cell depth first.
  std::vector<double> cuts = {M_PI / 2};
  for (const double c : {alpha_s, alpha_v}) {
    if (c > alpha_cut && c < cuts.back()) cuts.push_back(c);
  }
  std::function<bool(double, double)> refine = [&](double a, double b) {
    if (!fine_enough(a, b)) return refine((a + b) / 2, b) && refine(a, (a + b) / 2);
    return emit(a, b);
  };
  for (std::size_t i = 0; band_open; ++i) {
    // Below the last cut the cells halve towards alpha = 0, where d* diverges, down to alpha_cut.
    const double b = i + 1 < cuts.size() ? cuts[i] : cuts.back() * std::ldexp(1.0, -static_cast<int>(i + 1 - cuts.size()));
    const double a = std::max(alpha_cut, i + 1 < cuts.size() ? cuts[i + 1] : b / 2);
    if (!refine(a, b) || a == alpha_cut) break;
  }

  // The right half of the boundary: up the gap edge, out along the bottom of the fingertip band,
  // back along its top; the left half is its mirror image.
  std::vector<Vec2> right = {Vec2(g - kMargin, R + kMargin)};
  if (bottom_chain.empty()) {
    right.emplace_back(g - kMargin, R + d - kMargin);
  } else {
    right.emplace_back(g - kMargin, L + kMargin);
    right.insert(right.end(), bottom_chain.begin(), bottom_chain.end());
    right.insert(right.end(), top_chain.rbegin(), top_chain.rend());
  }
  Ring2d ring;
  for (auto v = right.rbegin(); v != right.rend(); ++v) ring.emplace_back(-v->x(), v->y());
  ring.insert(ring.end(), right.begin(), right.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();

  result.polygon = PolygonSet::FromRing(ring);
  result.certified_gap = certified_gap;
  result.pieces = static_cast<int>(bottom_chain.size());
  return result;
}

}  // namespace pushgrasp::regions
