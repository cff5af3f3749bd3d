#include "regions/capture_region.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/errors/contract.hpp"
#include "regions/box_capture.hpp"
#include "regions/disk_capture.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;

namespace {

std::vector<ThetaInterval> Slicing(const ObjectShape& shape, const CaptureOptions& options) {
  return UniformSlicing(options.slices, shape.IsRotationallySymmetric());
}

}  // namespace

std::string ToString(PushDistanceStatus status) {
  switch (status) {
    case PushDistanceStatus::kSucceeded: return "succeeded";
    case PushDistanceStatus::kBeyondMaximum: return "beyond the maximum distance";
    case PushDistanceStatus::kNotCapturable: return "not capturable";
  }
  return "unknown";
}

struct PushGraspCapture::Impl {
  ObjectShape shape;
  HandGeometry hand;
  double aperture;
  PushParameterRanges ranges;
  CaptureOptions options;
  std::vector<ThetaInterval> slicing;
  std::optional<DiskCapture> disk;
  std::optional<BoxCaptureSlices> box;

  Impl(const ObjectShape& s, const HandGeometry& h, double a, const PushParameterRanges& r, const CaptureOptions& o,
       std::shared_ptr<const CaptureTraceStore> store)
      : shape(s), hand(h), aperture(a), ranges(r), options(o), slicing(Slicing(s, o)) {
    ranges.Validate(shape);
    if (shape.kind() == ObjectShape::Kind::kCylinder) {
      disk.emplace(shape.radius(), hand, aperture, ranges.mu_hi, ranges.c_hi);
    } else {
      box.emplace(BoxCapture(shape, hand, aperture, ranges, options.box ? *options.box : BoxCaptureOptions{}),
                  std::move(store));
    }
  }

  CaptureRegion<frames::Hand> RegionOn(double distance, const std::vector<ThetaInterval>& slices) const {
    PUSHGRASP_REQUIRE(std::isfinite(distance) && distance >= 0, "push distance must be finite and >= 0");
    CaptureRegion<frames::Hand> result;
    result.aperture = aperture;
    result.distance = distance;
    if (disk) {
      DiskCapture::InnerPolygonResult inner = disk->InnerPolygon(distance, options.tolerance);
      // Inner by the closed form's certified error bounds (disk_capture.hpp).
      result.region = InnerRegion<frames::Hand>(SlicedRegion::FullCircle(std::move(inner.polygon)));
      result.tolerance = inner.certified_gap;
      result.method = "closed form (disk sliding round the fingertips at mu_hi, c_hi)";
      return result;
    }
    // Traced, and shrunk by the tracing's margins (BoxCapture::SliceRegion).
    std::vector<Slice> out;
    for (const ThetaInterval& t : slices) out.push_back({t, box->Region(t, distance)});
    result.region = InnerRegion<frames::Hand>(SlicedRegion(std::move(out)));
    result.tracing = box->capture().Tolerance();
    result.tolerance = box->capture().Gap();
    result.method = "boundary tracing with the simulator (worst of the parameter extremes)";
    return result;
  }

  std::vector<ThetaInterval> SlicesOver(const ThetaInterval& theta) const {
    std::vector<ThetaInterval> over;
    for (const ThetaInterval& t : slicing) {
      if (t.lo <= theta.hi && theta.lo <= t.hi) over.push_back(t);
    }
    return over;
  }
};

PushGraspCapture::PushGraspCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                   const PushParameterRanges& ranges, const CaptureOptions& options)
    : PushGraspCapture(shape, hand, aperture, ranges, options, nullptr) {}
PushGraspCapture::PushGraspCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                   const PushParameterRanges& ranges, const CaptureOptions& options,
                                   std::shared_ptr<const CaptureTraceStore> store)
    : impl_(std::make_unique<Impl>(shape, hand, aperture, ranges, options, std::move(store))) {}
PushGraspCapture::~PushGraspCapture() = default;
PushGraspCapture::PushGraspCapture(PushGraspCapture&&) noexcept = default;
PushGraspCapture& PushGraspCapture::operator=(PushGraspCapture&&) noexcept = default;

CaptureRegion<frames::Hand> PushGraspCapture::Region(double distance) const {
  return impl_->RegionOn(distance, impl_->slicing);
}

CaptureRegion<frames::Hand> PushGraspCapture::RegionOver(double distance, const ThetaInterval& theta) const {
  return impl_->RegionOn(distance, impl_->SlicesOver(theta));
}

int PushGraspCapture::Simulations() const {
  return impl_->box ? static_cast<int>(impl_->box->Simulations()) : 0;
}

MinimumPushDistance PushGraspCapture::MinimumDistance(const OuterRegion<frames::Hand>& uncertainty_in_hand,
                                                      double max_distance) const {
  PUSHGRASP_REQUIRE(std::isfinite(max_distance) && max_distance > 0, "max_distance must be finite and > 0");
  MinimumPushDistance result;
  if (uncertainty_in_hand.IsEmpty()) return result;
  const double tolerance = impl_->options.tolerance;
  std::vector<ThetaInterval> needed;
  for (const Slice& s : uncertainty_in_hand.slices()) {
    for (const ThetaInterval& t : impl_->SlicesOver(s.theta)) {
      if (std::find(needed.begin(), needed.end(), t) == needed.end()) needed.push_back(t);
    }
  }
  auto contains = [&](double d) { return CertainlyInside(uncertainty_in_hand, impl_->RegionOn(d, needed).region); };
  if (impl_->disk) {
    // D is convex along segments wherever the region's top is concave, so its maximum over U
    // is usually at a vertex; a lower bound in any case.
    const PolygonSet positions = uncertainty_in_hand.Projection();
    auto raise_to_ring = [&](const geometry::Ring2d& ring) {
      for (const Vec2& v : ring) {
        result.lower_bound = std::max(result.lower_bound, impl_->disk->RequiredTravel(v.x(), v.y()));
      }
    };
    for (const geometry::PolygonWithHoles2d& polygon : positions.ToDoubles()) {
      raise_to_ring(polygon.outer);
      for (const geometry::Ring2d& hole : polygon.holes) raise_to_ring(hole);
    }
    if (!std::isfinite(result.lower_bound)) {
      result.Fail(PushDistanceStatus::kNotCapturable,
                  "U reaches poses no push captures (outside the fingers, head-on at a fingertip, or penetrating "
                  "the hand)");
      return result;
    }
  }
  if (result.lower_bound > max_distance) {
    result.Fail(PushDistanceStatus::kBeyondMaximum, "U needs a push of at least " + std::to_string(result.lower_bound) +
                                                        " m, more than the maximum " + std::to_string(max_distance) +
                                                        " m");
    return result;
  }
  // The vertices usually decide (cylinders): try just above their lower bound first, which
  // settles most successful queries with one containment test.
  if (impl_->disk) {
    const double d = std::min(max_distance, result.lower_bound + tolerance);
    if (contains(d)) {
      result.distance = d;
      return result;
    }
  }
  if (!contains(max_distance)) {
    result.Fail(PushDistanceStatus::kNotCapturable,
                "U is not inside the capture region even at the maximum push distance " +
                    std::to_string(max_distance) +
                    " m (it penetrates the hand, reaches past the fingers, or holds poses that escape)");
    return result;
  }
  if (impl_->disk) {
    // Step up from the lower bound by growing multiples of the tolerance (the region's top is
    // within it of the exact one), then certify by exact containment.
    for (double step = 2 * tolerance;; step *= 2) {
      const double d = std::min(max_distance, result.lower_bound + step);
      if (d >= max_distance || contains(d)) {
        result.distance = d;
        return result;
      }
    }
  }
  // Boxes: bisection on d; containment is monotone because regions nest exactly in d.
  double lo = 0, hi = max_distance;
  while (hi - lo > tolerance) {
    const double mid = (lo + hi) / 2;
    (contains(mid) ? hi : lo) = mid;
  }
  result.lower_bound = lo;
  result.distance = hi;
  return result;
}

std::vector<PosesAfterTravel<frames::Hand>> PushGraspCapture::UncertaintyDuringPush(double distance, int steps) const {
  PUSHGRASP_REQUIRE(steps >= 1, "steps must be >= 1");
  PUSHGRASP_REQUIRE(std::isfinite(distance) && distance >= 0, "push distance must be finite and >= 0");
  const OuterRegion<frames::Hand> in_hand = InHandOuter(impl_->options.tolerance);
  std::vector<PosesAfterTravel<frames::Hand>> along;
  for (int k = 0; k <= steps; ++k) {
    const double travel = k == steps ? distance : distance * k / steps;
    const CaptureRegion<frames::Hand> c = Region(distance - travel);
    // C(a, d - s) lies within the tolerance of its inner region; when that is empty, it is at
    // most the contact line on the palm, which the in-hand region covers.
    std::vector<Slice> grown;
    for (const Slice& slice : c.region.slices()) {
      if (std::isfinite(c.tolerance)) {
        grown.push_back({slice.theta, slice.xy.DilatedByDisk(c.tolerance, geometry::Bound::kOuter)});
      }
    }
    // Every captured pose is within c.tolerance of the region (its tightness), so the grown
    // region is an outer bound of C(a, d - s).
    along.push_back({travel, in_hand.Union(OuterRegion<frames::Hand>(SlicedRegion(std::move(grown))))});
  }
  return along;
}

OuterRegion<frames::Hand> PushGraspCapture::InHandOuter(double tolerance) const {
  PUSHGRASP_REQUIRE(std::isfinite(tolerance) && tolerance > 0, "tolerance must be finite and > 0");
  const Impl& m = *impl_;
  if (m.disk) {
    const double g = m.disk->GapHalfWidth() + tolerance, r = m.shape.radius();
    return OuterRegion<frames::Hand>(
        SlicedRegion::FullCircle(PolygonSet::Rectangle({-g, r - tolerance}, {g, r + tolerance})));
  }
  // Captured boxes touch the palm with the footprint inside the strip. Per slice: the centre's
  // |x| is at most the strip's half-width minus the smallest half-extent in x over the slice
  // (exact: the half-extents are concave between quarter turns, so their minimum is at an end
  // or a quarter turn), and its y lies between the smallest half-extent in y and the largest
  // (bounded by the samples plus the bounding radius times half their spacing).
  const double sx = m.shape.size_x() / 2, sy = m.shape.size_y() / 2, br = m.shape.BoundingRadius();
  const double strip = m.aperture / 2 - m.hand.finger_radius;
  auto extent_x = [&](double t) { return sx * std::abs(std::cos(t)) + sy * std::abs(std::sin(t)); };
  auto extent_y = [&](double t) { return sx * std::abs(std::sin(t)) + sy * std::abs(std::cos(t)); };
  std::vector<Slice> slices;
  for (const ThetaInterval& t : m.slicing) {
    std::vector<double> corners = {t.lo, t.hi};
    for (int q = -4; q <= 4; ++q) {
      if (q * M_PI / 2 > t.lo && q * M_PI / 2 < t.hi) corners.push_back(q * M_PI / 2);
    }
    double min_x = INFINITY, min_y = INFINITY, max_y = 0;
    for (const double c : corners) {
      min_x = std::min(min_x, extent_x(c));
      min_y = std::min(min_y, extent_y(c));
    }
    const int samples = 16;
    for (int k = 0; k <= samples; ++k) max_y = std::max(max_y, extent_y(t.lo + t.Width() * k / samples));
    max_y = std::min(br, max_y + br * t.Width() / (2 * samples));
    const double half = strip - min_x;
    if (half < 0) continue;
    slices.push_back({t, PolygonSet::Rectangle({-half - tolerance, min_y - tolerance}, {half + tolerance, max_y + tolerance})});
  }
  return OuterRegion<frames::Hand>(SlicedRegion(std::move(slices)));
}

CaptureRegion<frames::Hand> PushGraspCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand,
                                                        double aperture, double distance,
                                                        const PushParameterRanges& ranges,
                                                        const CaptureOptions& options) {
  return PushGraspCapture(shape, hand, aperture, ranges, options).Region(distance);
}

InnerRegion<frames::Hand> DirectGraspRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                                 const CaptureOptions& options) {
  hand.PushGraspProfile(aperture);  // validates the aperture
  const double inner_side = aperture / 2 - hand.finger_radius;
  const double tip_centre = hand.finger_length - hand.finger_radius;
  // The object's centre may not be beyond the fingertip circles' centres, so the zone for the
  // footprint is cut there on top of the footprint's own reach.
  const PolygonSet zone = PolygonSet::Rectangle({-inner_side, 0}, {inner_side, hand.finger_length});
  const PolygonSet centre_limit =
      PolygonSet::Rectangle({-inner_side, -shape.BoundingRadius()}, {inner_side, tip_centre});
  std::vector<Slice> slices;
  for (const ThetaInterval& t : Slicing(shape, options)) {
    std::optional<PolygonSet> eroded;
    for (const PolygonSet& piece :
         SweptFootprintPiecesOuter(shape.FootprintOuter(), t, shape.IsRotationallySymmetric(), options.tolerance)) {
      const PolygonSet by_piece = zone.ErodedBy(piece);
      eroded = eroded ? eroded->Intersection(by_piece) : by_piece;
    }
    slices.push_back({t, eroded->Intersection(centre_limit)});
  }
  return InnerRegion<frames::Hand>(SlicedRegion(std::move(slices)));
}

}  // namespace pushgrasp::regions
