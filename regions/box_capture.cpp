#include "regions/box_capture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_group.h>

#include "geometry/errors/contract.hpp"
#include "geometry/pose2.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushOutcome;
using mechanics::PushParameterRanges;
using mechanics::PushParameters;
using mechanics::RoundedSegment;
using mechanics::SimulatePush;
using mechanics::SimulationOptions;
using mechanics::SimulationResult;
using mechanics::kCircleSides;

namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
/// How far below a sweep's front line a kept box may hang (BoxCapture::SweepDrop).
constexpr double kSweepDrop = 0.02;
/// Half-width of the thin rectangle standing in for the segment the C-obstacle is swept along.
constexpr double kSweepHalfWidth = 1e-9;

/// Outer polygon of the capsule of `part`.
PolygonSet CapsuleOuter(const RoundedSegment& part) {
  if (part.radius <= 0) {
    // The palm: a segment; give it the wrist's depth behind the palm line (nothing is captured
    // from behind, and the obstacle is swept towards -y anyway).
    return PolygonSet::Rectangle(part.a.cwiseMin(part.b) - Vec2(0, 1e-3), part.a.cwiseMax(part.b));
  }
  const PolygonSet ends = PolygonSet::Disk(part.a, part.radius, kCircleSides, Bound::kOuter)
                              .Union(PolygonSet::Disk(part.b, part.radius, kCircleSides, Bound::kOuter));
  return ends.ConvexHull();
}

/// The largest value of rho sin(t + phi) over t in [lo, hi].
double MaxSinusoid(double rho, double phi, double lo, double hi) {
  // Its peak at t + phi = pi/2 + 2 pi k, if one lies in the interval; else an end.
  const double first_peak = M_PI / 2 - phi + 2 * M_PI * std::ceil((lo - (M_PI / 2 - phi)) / (2 * M_PI));
  if (first_peak <= hi) return rho;
  return std::max(rho * std::sin(lo + phi), rho * std::sin(hi + phi));
}

/// A slice interval up to symmetries: a half turn and the mirror x -> -x, theta -> -theta.
/// `mirrored` says whether the representative's region must be mirrored to give this slice's.
struct Representative {
  long long key;  // the representative's lower end in units of 1e-9 rad
  ThetaInterval theta;
  bool mirrored;
};

Representative RepresentativeOf(const ThetaInterval& t, bool use_half_turn, bool use_mirror) {
  std::vector<Representative> variants;
  for (const bool mirror : {false, true}) {
    if (mirror && !use_mirror) continue;
    const double lo = mirror ? -t.hi : t.lo, hi = mirror ? -t.lo : t.hi;
    for (const double shift : {0.0, M_PI, -M_PI}) {
      if (shift != 0 && !use_half_turn) continue;
      const double a = lo + shift, b = hi + shift;
      if (a < -M_PI - 1e-12 || b > M_PI + 1e-12) continue;
      variants.push_back({std::llround(a * 1e9), {std::max(-M_PI, a), std::min(M_PI, b)}, mirror});
    }
  }
  return *std::min_element(variants.begin(), variants.end(),
                           [](const Representative& x, const Representative& y) { return x.key < y.key; });
}

CaptureTrace MirroredTrace(const CaptureTrace& trace) {
  CaptureTrace mirrored;
  for (std::size_t i = trace.x.size(); i-- > 0;) {
    mirrored.x.push_back(-trace.x[i]);
    mirrored.top.push_back(trace.top[i]);
  }
  // x -> -x and theta -> -theta: drift intervals flip, and an orientation theta.lo + t of the
  // slice maps to -theta.lo - t, which is t' = width - t from the mirrored slice's lower end.
  const double width = trace.theta.Width();
  for (std::size_t i = trace.motion.size(); i-- > 0;) {
    const SweptMotion& m = trace.motion[i];
    mirrored.motion.push_back({-m.drift_hi, -m.drift_lo, width - m.theta_hi, width - m.theta_lo});
  }
  mirrored.simulations = trace.simulations;
  return mirrored;
}

}  // namespace

void SweptMotion::Extend(const SweptMotion& other) {
  drift_lo = std::min(drift_lo, other.drift_lo);
  drift_hi = std::max(drift_hi, other.drift_hi);
  theta_lo = std::min(theta_lo, other.theta_lo);
  theta_hi = std::max(theta_hi, other.theta_hi);
}

std::optional<SweptMotion> CaptureTrace::MotionOver(double x_lo, double x_hi) const {
  if (motion.size() != x.size() || x.empty()) return std::nullopt;
  // The last sample at or below x_lo and the first at or above x_hi bracket the interval.
  const std::size_t first = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::upper_bound(x.begin(), x.end(), x_lo) - x.begin() - 1));
  const std::size_t last = std::min<std::size_t>(
      x.size() - 1, static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), x_hi) - x.begin()));
  std::optional<SweptMotion> merged;
  for (std::size_t i = first; i <= last; ++i) {
    if (top[i] == kNever) continue;
    if (merged) {
      merged->Extend(motion[i]);
    } else {
      merged = motion[i];
    }
  }
  return merged;
}

BoxCapture::BoxCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                       const PushParameterRanges& ranges, const BoxCaptureOptions& options, PushAction action)
    : shape_(shape), hand_(hand), action_(action), options_(options) {
  PUSHGRASP_REQUIRE(shape.kind() == ObjectShape::Kind::kBox, "the shape must be a box, got " + shape.Describe());
  const bool grasp = action == PushAction::kPushGrasp;
  profile_ = grasp ? hand.PushGraspProfile(aperture) : hand.SweepProfile(aperture);
  ranges.Validate(shape);
  PUSHGRASP_REQUIRE(options.theta_step > 0 && options.theta_resolution > 0, "theta_step and theta_resolution must be > 0");
  PUSHGRASP_REQUIRE(options.x_grid > 0 && options.x_resolution > 0 && options.x_resolution <= options.x_grid,
          "need 0 < x_resolution <= x_grid");
  PUSHGRASP_REQUIRE(options.y_tolerance > 0, "y_tolerance must be > 0");
  PUSHGRASP_REQUIRE(options.max_travel_after_contact > 0, "max_travel_after_contact must be > 0");
  options.simulation.Validate();
  const double narrow = std::min(shape.size_x(), shape.size_y());
  PUSHGRASP_REQUIRE(!grasp || narrow < aperture - 2 * hand.finger_radius,
          "aperture " + std::to_string(aperture) + " m is too small for " + shape.Describe() +
              " (neither side fits between the fingers)");
  extremes_ = ranges.Extremes();
  const double r = shape.BoundingRadius();
  if (grasp) {
    // Only centres within reach of the fingers' inner sides can end between them.
    reach_hi_ = aperture / 2 + hand.finger_radius + r;
    reach_lo_ = -reach_hi_;
  } else {
    // Only centres within reach of the sweeping surface are touched.
    reach_lo_ = INFINITY, reach_hi_ = -INFINITY;
    for (const RoundedSegment& part : profile_.parts) {
      reach_lo_ = std::min(reach_lo_, std::min(part.a.x(), part.b.x()) - part.radius - r);
      reach_hi_ = std::max(reach_hi_, std::max(part.a.x(), part.b.x()) + part.radius + r);
    }
  }
  auto has = [&](const Vec2& c) {
    return std::any_of(ranges.cof_offsets.begin(), ranges.cof_offsets.end(),
                       [&](const Vec2& d) { return (d - c).norm() <= 1e-12; });
  };
  half_turn_symmetric_ = std::all_of(ranges.cof_offsets.begin(), ranges.cof_offsets.end(),
                                     [&](const Vec2& c) { return has(-c); });
  mirror_symmetric_ = grasp && std::all_of(ranges.cof_offsets.begin(), ranges.cof_offsets.end(),
                                           [](const Vec2& c) { return c.isZero(); });
}

namespace {

/// The footprint's corners at `pose` (a box).
std::array<Vec2, 4> PlacedCorners(const ObjectShape& box, const mechanics::SimulatedPose& pose) {
  const double hx = box.size_x() / 2, hy = box.size_y() / 2, c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::array<Vec2, 4> placed = {Vec2(hx, hy), Vec2(-hx, hy), Vec2(-hx, -hy), Vec2(hx, -hy)};
  for (Vec2& p : placed) p = Vec2(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
  return placed;
}

}  // namespace

double LowestPointY(const ObjectShape& shape, const mechanics::SimulatedPose& pose) {
  if (shape.kind() == ObjectShape::Kind::kCylinder) return pose.y - shape.radius();
  double lowest = INFINITY;
  for (const Vec2& p : PlacedCorners(shape, pose)) lowest = std::min(lowest, p.y());
  return lowest;
}

bool DrivenByFlatFront(const ObjectShape& shape, const mechanics::SimulatedPose& pose, const RoundedSegment& surface,
                       double tolerance) {
  const double line = surface.a.y() + surface.radius + tolerance;
  const double lo = std::min(surface.a.x(), surface.b.x()), hi = std::max(surface.a.x(), surface.b.x());
  // The x extent of the footprint's part on or below `line`, if any.
  double x_min = INFINITY, x_max = -INFINITY;
  if (shape.kind() == ObjectShape::Kind::kCylinder) {
    const double below = line - (pose.y - shape.radius());
    if (below < 0) return false;
    const double half_chord = below >= shape.radius() ? shape.radius()
                                                      : std::sqrt(below * (2 * shape.radius() - below));
    x_min = pose.x - half_chord;
    x_max = pose.x + half_chord;
  } else {
    const std::array<Vec2, 4> placed = PlacedCorners(shape, pose);
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec2& p = placed[i];
      const Vec2& q = placed[(i + 1) % 4];
      if (p.y() <= line) {
        x_min = std::min(x_min, p.x());
        x_max = std::max(x_max, p.x());
      }
      if ((p.y() - line) * (q.y() - line) < 0) {  // the edge crosses the line
        const double x = p.x() + (q.x() - p.x()) * (line - p.y()) / (q.y() - p.y());
        x_min = std::min(x_min, x);
        x_max = std::max(x_max, x);
      }
    }
  }
  return x_min <= hi && x_max >= lo;
}

double BoxCapture::SimulationMargin() const { return std::max(1e-4, options_.simulation.step); }

TracingTolerance BoxCapture::Tolerance() const {
  return {.x_resolution = options_.x_resolution,
          .theta_spacing = ThetaSpacing(),
          .simulator = SimulationMargin(),
          .theta_margin = ThetaMargin()};
}

double BoxCapture::Gap() const {
  return std::max(options_.x_resolution, options_.y_tolerance) + Tolerance().Margin();
}

double BoxCapture::ThetaMargin() const {
  return options_.theta_margin ? *options_.theta_margin : shape_.BoundingRadius() * options_.theta_step / 2;
}

double BoxCapture::CaptureLine(double x, double theta) const { return SimulateLine(x, theta).top; }

namespace {

/// The motion from a start at (x, theta) to `pose` (absolute theta, unwrapped near the start).
SweptMotion MotionTo(const mechanics::SimulatedPose& pose, double x, double theta) {
  const double reached = theta + geometry::WrapAngle(pose.theta - theta);
  return {std::min(0.0, pose.x - x), std::max(0.0, pose.x - x), std::min(theta, reached), std::max(theta, reached)};
}

}  // namespace

BoxCapture::LineOutcome BoxCapture::SimulateLine(double x, double theta) const {
  // Start far enough in front that nothing touches; T = start height - travel at capture.
  const double far = hand_.finger_length + shape_.BoundingRadius() + 0.01;
  SimulationOptions sim = options_.simulation;
  sim.record_trajectory = action_ == PushAction::kSweep;  // every pose is checked
  sim.max_travel = far + options_.max_travel_after_contact;
  sim.max_travel_after_contact = options_.max_travel_after_contact;
  const LineOutcome never{kNever, {0, 0, theta, theta}};
  LineOutcome worst{INFINITY, {0, 0, theta, theta}};
  for (const PushParameters& params : extremes_) {
    const SimulationResult r = SimulatePush(shape_, {0, x, far, theta}, profile_, params, sim);
    if (action_ == PushAction::kSweep) {
      // Kept: touched, not escaped or jammed, never more than SweepDrop() below the front line
      // from the first contact on, and driven by the flat front at the end.
      if (!(r.outcome == PushOutcome::kMaxTravel && r.first_contact_travel < INFINITY)) return never;
      const RoundedSegment& surface = profile_.parts.front();
      const double lowest_allowed = surface.a.y() + surface.radius - SweepDrop();
      for (const mechanics::SimulatedPose& pose : r.trajectory) {
        if (pose.travel < r.first_contact_travel) continue;
        if (LowestPointY(shape_, pose) < lowest_allowed) return never;
        worst.motion.Extend(MotionTo(pose, x, theta));
      }
      if (!DrivenByFlatFront(shape_, r.final_pose, surface, SimulationMargin())) return never;
      worst.motion.Extend(MotionTo(r.final_pose, x, theta));
      worst.top = std::min(worst.top, far - r.first_contact_travel);
      continue;
    }
    if (r.outcome != PushOutcome::kCaptured ||
        r.capture_travel - r.first_contact_travel > options_.max_travel_after_contact) {
      return never;
    }
    worst.top = std::min(worst.top, far - r.capture_travel);
  }
  return worst;
}

BoxCapture::SliceLine BoxCapture::WorstOverSlice(double x, const ThetaInterval& theta) const {
  // Both ends and the middle of each theta cell, and the halves again wherever the middle dips
  // below its ends by more than half the y tolerance (a T smooth in theta between samples is
  // then caught by its ends) or, within the y tolerance of the lowest T so far, neighbouring
  // samples differ by more than the y tolerance (a steep stretch next to the minimum, where a
  // kink of T can hide: the counterexample search found 0.1-0.4 mm dips there), down to the
  // theta resolution.
  //
  // A uniform grid at theta_step comes first: T jumps where the contact sequence changes, and a
  // dip narrower than the grid could hide between samples that agree. Its capture lines are
  // independent, so they are simulated in parallel (options_.parallel_orientations); the cells
  // are then bisected left to right exactly as a serial run does, the grid values taken in the
  // order that run would simulate them (`lowest` sees them in that order), so the result is
  // the same either way.
  const int cells = std::max(1, static_cast<int>(std::ceil(theta.Width() / options_.theta_step - 1e-9)));
  auto grid_theta = [&](int k) { return k == 0 ? theta.lo : theta.lo + theta.Width() * k / cells; };
  std::vector<double> grid;
  std::vector<SweptMotion> grid_motion;
  SliceLine result;
  if (options_.parallel_orientations) {
    // An uncaptured grid line makes the whole sample uncaptured (the serial run reaches it or
    // stops earlier): the other lines are then cancelled, and the count stays the upper bound.
    grid.assign(static_cast<std::size_t>(cells) + 1, INFINITY);
    grid_motion.assign(grid.size(), SweptMotion{});
    tbb::task_group_context context;
    tbb::parallel_for(
        0, cells + 1,
        [&](int k) {
          const LineOutcome line = SimulateLine(x, grid_theta(k));
          grid[static_cast<std::size_t>(k)] = line.top;
          grid_motion[static_cast<std::size_t>(k)] = line.motion;
          if (line.top == kNever) context.cancel_group_execution();
        },
        context);
    result.lines = cells + 1;
    if (context.is_group_execution_cancelled()) {
      result.top = kNever;
      return result;
    }
  }
  double lowest = INFINITY;
  const auto Merge = [&](const SweptMotion& m) {
    if (result.motion) {
      result.motion->Extend(m);
    } else {
      result.motion = m;
    }
  };
  auto at = [&](double theta_k) {
    ++result.lines;
    const LineOutcome line = SimulateLine(x, theta_k);
    lowest = std::min(lowest, line.top);
    Merge(line.motion);
    return line.top;
  };
  auto at_grid = [&](int k) {
    if (grid.empty()) return at(grid_theta(k));
    const double t = grid[static_cast<std::size_t>(k)];
    lowest = std::min(lowest, t);
    Merge(grid_motion[static_cast<std::size_t>(k)]);
    return t;
  };
  std::function<double(double, double, double, double)> worst_between = [&](double lo, double hi, double t_lo,
                                                                           double t_hi) {
    const double ends = std::min(t_lo, t_hi);
    if (ends == kNever) return kNever;
    const double mid = (lo + hi) / 2, t_mid = at(mid);
    if (t_mid == kNever) return kNever;
    const bool dips = t_mid < ends - options_.y_tolerance / 2;
    const bool steep = std::min(ends, t_mid) <= lowest + options_.y_tolerance &&
                       std::max(std::abs(t_lo - t_mid), std::abs(t_mid - t_hi)) > options_.y_tolerance;
    if (!(dips || steep) || hi - lo <= options_.theta_resolution) {
      return std::min(ends, t_mid);
    }
    return std::min(worst_between(lo, mid, t_lo, t_mid), worst_between(mid, hi, t_mid, t_hi));
  };
  double worst = INFINITY, previous = at_grid(0);
  for (int k = 1; k <= cells && worst > kNever; ++k) {
    const double lo = grid_theta(k - 1), hi = grid_theta(k);
    const double next = previous == kNever ? kNever : at_grid(k);
    worst = std::min(worst, worst_between(lo, hi, previous, next));
    previous = next;
  }
  result.top = worst;
  return result;
}

std::vector<BoxCapture::Sample> BoxCapture::Refine(const Sample& a, const Sample& b, const ThetaInterval& theta) const {
  const bool captured_a = a.line.top > kNever, captured_b = b.line.top > kNever;
  const bool split = (captured_a != captured_b || (captured_a && std::abs(a.line.top - b.line.top) > options_.y_tolerance)) &&
                     b.x - a.x > options_.x_resolution;
  if (!split) return {};
  const double x = (a.x + b.x) / 2;
  const Sample mid{x, WorstOverSlice(x, theta)};
  std::vector<Sample> left, right;
  tbb::parallel_invoke([&] { left = Refine(a, mid, theta); }, [&] { right = Refine(mid, b, theta); });
  left.push_back(mid);
  left.insert(left.end(), right.begin(), right.end());
  return left;
}

CaptureTrace BoxCapture::Trace(const ThetaInterval& theta) const {
  // Lateral samples are independent, and whether an interval is bisected depends on its ends
  // only: the grid and then every interval's bisection run in parallel, and give the samples
  // and values of a serial left-to-right run.
  const int cells = static_cast<int>(std::ceil((reach_hi_ - reach_lo_) / options_.x_grid));
  std::vector<Sample> grid(static_cast<std::size_t>(cells) + 1);
  tbb::parallel_for(0, cells + 1, [&](int i) {
    const double x = reach_lo_ + (reach_hi_ - reach_lo_) * i / cells;
    grid[static_cast<std::size_t>(i)] = {x, WorstOverSlice(x, theta)};
  });
  // Bisect where the outcome changes or T varies by more than the y tolerance.
  std::vector<std::vector<Sample>> inside(grid.size() - 1);
  tbb::parallel_for(std::size_t{0}, inside.size(), [&](std::size_t i) { inside[i] = Refine(grid[i], grid[i + 1], theta); });
  CaptureTrace trace;
  trace.theta = theta;
  auto add = [&](const Sample& sample) {
    trace.x.push_back(sample.x);
    trace.top.push_back(sample.line.top);
    trace.simulations += sample.line.lines * static_cast<int>(extremes_.size());
    // Only captured samples' lines: an uncaptured sample's x is outside the region.
    SweptMotion motion;
    if (sample.line.top > kNever && sample.line.motion) {
      motion = *sample.line.motion;
      motion.theta_lo -= theta.lo;
      motion.theta_hi -= theta.lo;
    }
    trace.motion.push_back(motion);
  };
  for (std::size_t i = 0; i < grid.size(); ++i) {
    add(grid[i]);
    if (i < inside.size()) std::for_each(inside[i].begin(), inside[i].end(), add);
  }
  return trace;
}

std::vector<PolygonSet> BoxCapture::ObstaclePiecesOuter(const ThetaInterval& theta) const {
  // Each convex piece of a sweep is a hull over its sub-interval, which also fills the wedge
  // between a face's first and last positions (depth about the bounding radius times the
  // sub-interval): sub-intervals short enough keep that within the y tolerance.
  const int parts = std::max(1, static_cast<int>(std::ceil(theta.Width() * shape_.BoundingRadius() /
                                                           options_.y_tolerance)));
  std::vector<PolygonSet> sweep;
  for (int k = 0; k < parts; ++k) {
    const ThetaInterval sub{theta.lo + theta.Width() * k / parts,
                            k + 1 == parts ? theta.hi : theta.lo + theta.Width() * (k + 1) / parts};
    for (PolygonSet& piece : SweptFootprintPiecesOuter(shape_.FootprintOuter(), sub, false, options_.y_tolerance / 4)) {
      sweep.push_back(std::move(piece));
    }
  }
  std::vector<PolygonSet> obstacles;
  for (const RoundedSegment& part : profile_.parts) {
    const PolygonSet hand_piece = CapsuleOuter(part);
    for (const PolygonSet& piece : sweep) obstacles.push_back(hand_piece.MinkowskiSum(piece.Reflected()));
  }
  return obstacles;
}

PolygonSet BoxCapture::FrontRegion(const ThetaInterval& theta) const {
  const PolygonSet down = PolygonSet::Rectangle({-kSweepHalfWidth, -2.0}, {kSweepHalfWidth, 0.0});
  std::vector<PolygonSet> obstacles = ObstaclePiecesOuter(theta);
  for (PolygonSet& piece : obstacles) piece = piece.MinkowskiSum(down);
  const PolygonSet window = PolygonSet::Rectangle({reach_lo_ - 0.01, -1.0}, {reach_hi_ + 0.01, 2.0});
  return window.Difference(PolygonSet::UnionOf(obstacles));
}

double BoxCapture::SweepDrop() const { return kSweepDrop; }

double BoxCapture::TurnMargin() const { return 2 * options_.theta_step; }

double BoxCapture::DriftMargin() const { return options_.x_grid + shape_.BoundingRadius() * options_.theta_step; }

PolygonSet BoxCapture::SweepBandOuter(const ThetaInterval& theta, double tolerance,
                                      std::pair<double, double> centre_x) const {
  PUSHGRASP_REQUIRE(std::isfinite(tolerance) && tolerance > 0, "the contact tolerance must be finite and > 0");
  PUSHGRASP_REQUIRE(action_ == PushAction::kSweep, "the sweep band is a sweep's");
  const RoundedSegment& surface = profile_.parts.front();
  const double front = surface.a.y() + surface.radius, t = std::max(tolerance, SimulationMargin());
  // The lowest point's depth below the centre, depth(theta) = hx |sin theta| + hy |cos theta|,
  // bounded exactly over the slice: its largest value is the largest of a corner's depth
  // -(R(theta) c).y = rho sin(theta + phi + pi) (rho, phi the corner's polar coordinates); it is
  // concave between multiples of pi/2, so its smallest value is at an end or at one of those.
  const double hx = shape_.size_x() / 2, hy = shape_.size_y() / 2;
  const auto depth = [&](double a) { return hx * std::abs(std::sin(a)) + hy * std::abs(std::cos(a)); };
  double deepest = 0, shallowest = std::min(depth(theta.lo), depth(theta.hi));
  for (const Vec2& c : {Vec2(hx, hy), Vec2(-hx, hy), Vec2(-hx, -hy), Vec2(hx, -hy)})
    deepest = std::max(deepest, MaxSinusoid(c.norm(), std::atan2(c.y(), c.x()) + M_PI, theta.lo, theta.hi));
  for (double k = std::ceil(theta.lo / (M_PI / 2)); k * M_PI / 2 <= theta.hi; ++k)
    shallowest = std::min(shallowest, depth(k * M_PI / 2));
  const double reach = shape_.BoundingRadius() + surface.radius;
  const double x_lo = std::max(surface.a.x() - reach, centre_x.first - t);
  const double x_hi = std::min(surface.b.x() + reach, centre_x.second + t);
  if (!(x_lo < x_hi)) return {};
  return PolygonSet::Rectangle({x_lo, front - SweepDrop() + shallowest - t}, {x_hi, front + deepest + t});
}

PolygonSet BoxCapture::SliceRegion(const CaptureTrace& trace, const PolygonSet& front, double distance) const {
  const double margin = Tolerance().Margin(), bottom = -1.0;
  std::vector<PolygonSet> runs;
  std::size_t i = 0;
  const std::size_t intervals = trace.x.empty() ? 0 : trace.x.size() - 1;
  while (i < intervals) {
    auto top_of = [&](std::size_t k) { return distance + std::min(trace.top[k], trace.top[k + 1]) - margin; };
    if (!(top_of(i) > bottom)) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end + 1 < intervals && top_of(end + 1) > bottom) ++end;
    geometry::Ring2d ring = {Vec2(trace.x[i], bottom), Vec2(trace.x[end + 1], bottom)};
    for (std::size_t k = end + 1; k-- > i;) {
      ring.emplace_back(trace.x[k + 1], top_of(k));
      ring.emplace_back(trace.x[k], top_of(k));
    }
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    runs.push_back(PolygonSet::FromRing(ring));
    i = end + 1;
  }
  if (runs.empty()) return {};
  return front.Intersection(PolygonSet::UnionOf(runs));
}

std::pair<CaptureTrace, PolygonSet> BoxCaptureSlices::Slice(const ThetaInterval& theta) const {
  // The front region is geometry only: a rectangle maps onto itself under a half turn, and the
  // push-grasp profile is mirror symmetric. T also depends on the COFs (BoxCapture's flags).
  const bool grasp = capture_.action() == PushAction::kPushGrasp;
  const Representative geometric = RepresentativeOf(theta, true, grasp);
  const auto front = EntryOf(fronts_, geometric.key, mutex_);
  std::call_once(front->flag, [&] {
    front->value = capture_.FrontRegion(geometric.theta);
    front->ready.store(true, std::memory_order_release);
  });
  const Representative mechanical = RepresentativeOf(theta, capture_.HalfTurnSymmetric(), capture_.MirrorSymmetric());
  const auto trace = EntryOf(traces_, mechanical.key, mutex_);
  std::call_once(trace->flag, [&] {
    std::optional<CaptureTrace> stored = store_ ? store_->Load(mechanical.theta) : std::nullopt;
    if (stored) {
      trace->value = std::move(*stored);
      trace->value.simulations = 0;  // none run here
    } else {
      trace->value = capture_.Trace(mechanical.theta);
      if (store_) store_->Save(trace->value);
    }
    trace->ready.store(true, std::memory_order_release);
  });
  CaptureTrace trace_here = mechanical.mirrored ? MirroredTrace(trace->value) : trace->value;
  trace_here.theta = theta;
  return {std::move(trace_here), geometric.mirrored ? front->value.MirroredX() : front->value};
}

long long BoxCaptureSlices::Simulations() const {
  long long total = 0;
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, trace] : traces_) {
    if (trace->ready.load(std::memory_order_acquire)) total += trace->value.simulations;
  }
  return total;
}

template <class T>
std::shared_ptr<BoxCaptureSlices::Once<T>> BoxCaptureSlices::EntryOf(
    std::map<long long, std::shared_ptr<Once<T>>>& cache, long long key, std::mutex& mutex) {
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<Once<T>>& entry = cache[key];
  if (!entry) entry = std::make_shared<Once<T>>();
  return entry;
}

PolygonSet BoxCaptureSlices::Region(const ThetaInterval& theta, double distance) const {
  const std::tuple<long long, long long, double> key{std::llround(theta.lo * 1e9), std::llround(theta.hi * 1e9),
                                                     distance};
  {
    const std::lock_guard<std::mutex> lock(regions_mutex_);
    const auto found = regions_.find(key);
    if (found != regions_.end()) return found->second;
  }
  const auto [trace, front] = Slice(theta);
  PolygonSet region = capture_.SliceRegion(trace, front, distance);
  const std::lock_guard<std::mutex> lock(regions_mutex_);
  return regions_.emplace(key, std::move(region)).first->second;
}

}  // namespace pushgrasp::regions
