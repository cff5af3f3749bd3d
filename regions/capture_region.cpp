#include "regions/capture_region.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "regions/disk_capture.hpp"
#include "regions/pushing_model.hpp"

namespace pushgrasp::regions {

namespace {

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

std::vector<ThetaInterval> Slicing(const ObjectShape& shape, const CaptureOptions& options) {
  Require(options.slices >= 1, "CaptureOptions: slices must be >= 1");
  if (shape.IsRotationallySymmetric()) return {{-M_PI, M_PI}};
  std::vector<ThetaInterval> slicing;
  for (int i = 0; i < options.slices; ++i) {
    const double lo = -M_PI + 2 * M_PI * i / options.slices;
    const double hi = i + 1 == options.slices ? M_PI : -M_PI + 2 * M_PI * (i + 1) / options.slices;
    slicing.push_back({lo, hi});
  }
  return slicing;
}

DiskCapture MakeDiskCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                            const PushParameterRanges& ranges) {
  ranges.Validate(shape);
  return DiskCapture(shape.radius(), hand, aperture, ranges.mu_hi, ranges.c_hi);
}

void RequireCylinder(const ObjectShape& shape, const char* what) {
  Require(shape.kind() == ObjectShape::Kind::kCylinder,
          std::string(what) + ": only cylinders are supported so far, got " + shape.Describe());
}

}  // namespace

PushParameterRanges PushParameterRanges::Defaults(const ObjectShape& shape) {
  PushParameterRanges ranges;
  ranges.c_lo = LimitSurfaceC(shape, PressureModel::kUniform) / 2;
  ranges.c_hi = shape.BoundingRadius();
  return ranges;
}

void PushParameterRanges::Validate(const ObjectShape& shape) const {
  Require(std::isfinite(mu_lo) && std::isfinite(mu_hi) && 0 <= mu_lo && mu_lo <= mu_hi,
          "parameter ranges: need 0 <= mu_lo <= mu_hi (finite), got [" + std::to_string(mu_lo) + ", " +
              std::to_string(mu_hi) + "]");
  Require(std::isfinite(c_lo) && std::isfinite(c_hi) && 0 < c_lo && c_lo <= c_hi &&
              c_hi <= shape.BoundingRadius() * (1 + 1e-12),
          "parameter ranges: need 0 < c_lo <= c_hi <= the bounding radius " + std::to_string(shape.BoundingRadius()) +
              " m (no pressure distribution has more), got [" + std::to_string(c_lo) + ", " + std::to_string(c_hi) + "]");
  Require(!cof_offsets.empty(), "parameter ranges: cof_offsets must not be empty");
  for (const Vec2& cof : cof_offsets) {
    Require(cof.allFinite() && shape.FootprintContains(cof), "parameter ranges: the centre of friction (" +
                                                                 std::to_string(cof.x()) + ", " + std::to_string(cof.y()) +
                                                                 ") is outside the footprint");
    Require(!shape.IsRotationallySymmetric() || cof.isZero(),
            "parameter ranges: a cylinder's centre of friction must be its centre (the closed form assumes it)");
  }
}

CaptureRegion PushGraspCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                          double distance, const PushParameterRanges& ranges,
                                          const CaptureOptions& options) {
  RequireCylinder(shape, "PushGraspCaptureRegionInner");
  Require(std::isfinite(distance) && distance >= 0, "push distance must be finite and >= 0");
  const DiskCapture capture = MakeDiskCapture(shape, hand, aperture, ranges);
  DiskCapture::InnerPolygonResult inner = capture.InnerPolygon(distance, options.tolerance);
  CaptureRegion result;
  result.region = SlicedRegion::FullCircle(std::move(inner.polygon));
  result.aperture = aperture;
  result.distance = distance;
  result.tolerance = inner.certified_gap;
  result.method = "closed form (disk sliding round the fingertips, mu_hi and c_hi)";
  return result;
}

MinimumPushDistance MinimumPushDistanceFor(const SlicedRegion& uncertainty_in_hand, const ObjectShape& shape,
                                           const HandGeometry& hand, double aperture,
                                           const PushParameterRanges& ranges, double max_distance,
                                           const CaptureOptions& options) {
  RequireCylinder(shape, "MinimumPushDistanceFor");
  Require(std::isfinite(max_distance) && max_distance > 0, "max_distance must be finite and > 0");
  const DiskCapture capture = MakeDiskCapture(shape, hand, aperture, ranges);
  MinimumPushDistance result;
  if (uncertainty_in_hand.IsEmpty()) {
    result.possible = true;
    return result;
  }
  const PolygonSet positions = uncertainty_in_hand.Projection();
  // The required travel D is convex along segments wherever the capture region's top is
  // concave, so its maximum over U is usually at a vertex; that is a lower bound in any case.
  auto raise_to_ring = [&](const geometry::Ring2d& ring) {
    for (const Vec2& v : ring) result.lower_bound = std::max(result.lower_bound, capture.RequiredTravel(v.x(), v.y()));
  };
  for (const geometry::PolygonWithHoles2d& polygon : positions.ToDoubles()) {
    raise_to_ring(polygon.outer);
    for (const geometry::Ring2d& hole : polygon.holes) raise_to_ring(hole);
  }
  if (!std::isfinite(result.lower_bound)) {
    result.reason = "U reaches poses no push captures (outside the fingers, head-on at a fingertip, or penetrating the hand)";
    return result;
  }
  if (result.lower_bound > max_distance) {
    result.reason = "U needs a push of at least " + std::to_string(result.lower_bound) + " m, more than the maximum " +
                    std::to_string(max_distance) + " m";
    return result;
  }
  // Certify by exact containment, stepping up from the lower bound by growing multiples of
  // the tolerance (the region's top lies within the tolerance of the exact one).
  for (double step = options.tolerance;; step *= 2) {
    const double d = std::min(max_distance, result.lower_bound + step);
    if (capture.InnerPolygon(d, options.tolerance).polygon.Contains(positions)) {
      result.possible = true;
      result.distance = d;
      return result;
    }
    if (d >= max_distance) break;
  }
  result.reason = "U is not inside the capture region even at the maximum push distance (it penetrates the hand or "
                  "reaches past the fingers)";
  return result;
}

std::vector<UncertaintyAlongPush> UncertaintyDuringPushOuter(const ObjectShape& shape, const HandGeometry& hand,
                                                             double aperture, double distance,
                                                             const PushParameterRanges& ranges, int steps,
                                                             const CaptureOptions& options) {
  RequireCylinder(shape, "UncertaintyDuringPushOuter");
  Require(steps >= 1, "steps must be >= 1");
  Require(std::isfinite(distance) && distance >= 0, "push distance must be finite and >= 0");
  const DiskCapture capture = MakeDiskCapture(shape, hand, aperture, ranges);
  const SlicedRegion in_hand = InHandRegionOuter(shape, hand, aperture, options.tolerance, options);
  std::vector<UncertaintyAlongPush> along;
  for (int k = 0; k <= steps; ++k) {
    const double travel = k == steps ? distance : distance * k / steps;
    const DiskCapture::InnerPolygonResult inner = capture.InnerPolygon(distance - travel, options.tolerance);
    // C(a, d - s) lies within the certified gap of its inner polygon; when that is empty, it is
    // at most the contact line on the palm, which the in-hand region covers.
    SlicedRegion region = in_hand;
    if (!inner.polygon.IsEmpty()) {
      region = region.Union(
          SlicedRegion::FullCircle(inner.polygon.DilatedByDisk(inner.certified_gap, geometry::Bound::kOuter)));
    }
    along.push_back({travel, std::move(region)});
  }
  return along;
}

SlicedRegion InHandRegionOuter(const ObjectShape& shape, const HandGeometry& hand, double aperture, double tolerance,
                               const CaptureOptions& /*options*/) {
  RequireCylinder(shape, "InHandRegionOuter");
  Require(std::isfinite(tolerance) && tolerance > 0, "tolerance must be finite and > 0");
  const DiskCapture capture(shape.radius(), hand, aperture, 0.0, shape.radius());
  const double g = capture.GapHalfWidth() + tolerance, r = shape.radius();
  return SlicedRegion::FullCircle(PolygonSet::Rectangle({-g, r - tolerance}, {g, r + tolerance}));
}

SlicedRegion DirectGraspRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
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
  return SlicedRegion(std::move(slices));
}

}  // namespace pushgrasp::regions
