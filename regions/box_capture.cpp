#include "regions/box_capture.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace pushgrasp::regions {

namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
/// Half-width of the thin rectangle standing in for the segment the C-obstacle is swept along.
constexpr double kSweepHalfWidth = 1e-9;

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("BoxCapture: " + message);
}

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

}  // namespace

BoxCapture::BoxCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                       const PushParameterRanges& ranges, const BoxCaptureOptions& options)
    : shape_(shape), hand_(hand), aperture_(aperture), options_(options) {
  Require(shape.kind() == ObjectShape::Kind::kBox, "the shape must be a box, got " + shape.Describe());
  profile_ = hand.PushGraspProfile(aperture);
  ranges.Validate(shape);
  Require(options.theta_step > 0 && options.theta_resolution > 0, "theta_step and theta_resolution must be > 0");
  Require(options.x_grid > 0 && options.x_resolution > 0 && options.x_resolution <= options.x_grid,
          "need 0 < x_resolution <= x_grid");
  Require(options.y_tolerance > 0, "y_tolerance must be > 0");
  Require(options.max_travel_after_contact > 0, "max_travel_after_contact must be > 0");
  options.simulation.Validate();
  const double narrow = std::min(shape.size_x(), shape.size_y());
  Require(narrow < aperture - 2 * hand.finger_radius,
          "aperture " + std::to_string(aperture) + " m is too small for " + shape.Describe() +
              " (neither side fits between the fingers)");
  extremes_ = ranges.Extremes();
}

double BoxCapture::SimulationMargin() const { return std::max(1e-4, options_.simulation.step); }

double BoxCapture::CaptureLine(double x, double theta) const {
  // Start far enough in front that nothing touches; T = start height - travel at capture.
  const double far = hand_.finger_length + shape_.BoundingRadius() + 0.01;
  SimulationOptions sim = options_.simulation;
  sim.record_trajectory = false;
  sim.max_travel = far + options_.max_travel_after_contact;
  sim.max_travel_after_contact = options_.max_travel_after_contact;
  double worst = INFINITY;
  for (const PushParameters& params : extremes_) {
    const SimulationResult r = SimulatePush(shape_, {0, x, far, theta}, profile_, params, sim);
    if (r.outcome != PushOutcome::kCaptured ||
        r.capture_travel - r.first_contact_travel > options_.max_travel_after_contact) {
      return kNever;
    }
    worst = std::min(worst, far - r.capture_travel);
  }
  return worst;
}

BoxCapture::SliceLine BoxCapture::WorstOverSlice(double x, const ThetaInterval& theta) const {
  // Both ends and the middle of each theta cell, and the halves again wherever the middle dips
  // below its ends by more than half the y tolerance (a T smooth in theta between samples is
  // then caught by its ends), down to the theta resolution.
  SliceLine result;
  auto at = [&](double theta_k) {
    ++result.lines;
    return CaptureLine(x, theta_k);
  };
  std::function<double(double, double, double, double)> worst_between = [&](double lo, double hi, double t_lo,
                                                                           double t_hi) {
    const double ends = std::min(t_lo, t_hi);
    if (ends == kNever) return kNever;
    const double mid = (lo + hi) / 2, t_mid = at(mid);
    if (t_mid == kNever) return kNever;
    if (t_mid >= ends - options_.y_tolerance / 2 || hi - lo <= options_.theta_resolution) {
      return std::min(ends, t_mid);
    }
    return std::min(worst_between(lo, mid, t_lo, t_mid), worst_between(mid, hi, t_mid, t_hi));
  };
  // A uniform grid at theta_step first: T jumps where the contact sequence changes, and a dip
  // narrower than the grid could hide between samples that agree.
  const int cells = std::max(1, static_cast<int>(std::ceil(theta.Width() / options_.theta_step - 1e-9)));
  double worst = INFINITY, previous = at(theta.lo);
  for (int k = 1; k <= cells && worst > kNever; ++k) {
    const double lo = theta.lo + theta.Width() * (k - 1) / cells, hi = theta.lo + theta.Width() * k / cells;
    const double next = previous == kNever ? kNever : at(hi);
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
  // Only centres within reach of the fingers' inner sides can end between them.
  const double reach = aperture_ / 2 + hand_.finger_radius + shape_.BoundingRadius();
  const int cells = static_cast<int>(std::ceil(2 * reach / options_.x_grid));
  std::vector<Sample> grid(static_cast<std::size_t>(cells) + 1);
  tbb::parallel_for(0, cells + 1, [&](int i) {
    const double x = -reach + 2 * reach * i / cells;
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
  };
  for (std::size_t i = 0; i < grid.size(); ++i) {
    add(grid[i]);
    if (i < inside.size()) std::for_each(inside[i].begin(), inside[i].end(), add);
  }
  return trace;
}

PolygonSet BoxCapture::FrontRegion(const ThetaInterval& theta) const {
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
  const PolygonSet down = PolygonSet::Rectangle({-kSweepHalfWidth, -2.0}, {kSweepHalfWidth, 0.0});
  std::vector<PolygonSet> obstacles;
  for (const RoundedSegment& part : profile_.parts) {
    const PolygonSet hand_piece = CapsuleOuter(part);
    for (const PolygonSet& piece : sweep) obstacles.push_back(hand_piece.MinkowskiSum(piece.Reflected()).MinkowskiSum(down));
  }
  const double reach = hand_.palm_width / 2 + shape_.BoundingRadius() + 0.01;
  const PolygonSet window = PolygonSet::Rectangle({-reach, -1.0}, {reach, 2.0});
  return window.Difference(PolygonSet::UnionOf(obstacles));
}

PolygonSet BoxCapture::SliceRegion(const CaptureTrace& trace, const PolygonSet& front, double distance) const {
  const double margin = SimulationMargin(), bottom = -1.0;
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

}  // namespace pushgrasp::regions
