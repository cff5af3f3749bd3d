#include "regions/sweep_capture.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/errors/contract.hpp"
#include "regions/box_capture.hpp"
#include "regions/volume.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;
using mechanics::PusherProfile;
using mechanics::RoundedSegment;

namespace {

/// Pulls the cylinder region's corners inside by this much, so that rounding can never put them
/// out.
constexpr double kMargin = 1e-9;

}  // namespace

struct SweepCapture::Impl {
  ObjectShape shape;
  HandGeometry hand;
  double aperture;
  CaptureOptions options;
  PusherProfile profile;
  std::optional<BoxCaptureSlices> box;

  Impl(const ObjectShape& s, const HandGeometry& h, double a, const PushParameterRanges& ranges,
       const CaptureOptions& o, std::shared_ptr<const CaptureTraceStore> store)
      : shape(s), hand(h), aperture(a), options(o), profile(h.SweepProfile(a)) {
    ranges.Validate(shape);
    if (shape.kind() == ObjectShape::Kind::kBox) {
      box.emplace(BoxCapture(shape, hand, aperture, ranges, options.box ? *options.box : BoxCaptureOptions{},
                             PushAction::kSweep),
                  std::move(store));
    }
  }

  const RoundedSegment& Surface() const { return profile.parts.front(); }

  /// Boxes: where U's kept poses can be on the surface: their centres' x range (U's x extent
  /// moved by the drift traced around it on the slices U overlaps, widened by the drift margin)
  /// and the slices of the capture's slicing they can turn into (those meeting the orientations
  /// traced there, widened by the turn margin).
  struct BandLimits {
    std::pair<double, double> centre_x{INFINITY, -INFINITY};
    std::vector<bool> slices;  ///< by index in UniformSlicing(options.slices)
  };
  BandLimits BoxLimits(const OuterRegion<frames::Sweep>& uncertainty_in_sweep) const;
  /// Boxes: the sweep band on the limits' slices, `tolerance` thick, its centres' x within
  /// `centre_x` (BoxCapture::SweepBandOuter).
  OuterRegion<frames::Sweep> BoxBand(double tolerance, std::pair<double, double> centre_x,
                                     const std::vector<bool>& slices) const {
    std::vector<Slice> out;
    const std::vector<ThetaInterval> slicing = UniformSlicing(options.slices, false);
    for (std::size_t i = 0; i < slicing.size(); ++i) {
      if (!slices[i]) continue;
      PolygonSet xy = box->capture().SweepBandOuter(slicing[i], tolerance, centre_x);
      if (!xy.IsEmpty()) out.push_back({slicing[i], std::move(xy)});
    }
    return OuterRegion<frames::Sweep>(SlicedRegion(std::move(out)));
  }
  /// Boxes: the footprint of the band on these slices with its centres at x = 0, by tolerance
  /// and slices (the band's footprint for any x range is this swept along x).
  PolygonSet BoxFootprintAtZero(double tolerance, const std::vector<bool>& slices) const;
  mutable std::mutex footprint_mutex;
  mutable std::map<std::pair<double, std::vector<bool>>, PolygonSet> footprints;

  CaptureRegion<frames::Sweep> RegionOn(double distance, const ThetaInterval& theta) const {
    PUSHGRASP_REQUIRE(std::isfinite(distance) && distance >= 0, "the sweep distance must be finite and >= 0");
    CaptureRegion<frames::Sweep> result;
    result.aperture = aperture;
    result.distance = distance;
    if (!box) {
      // The disk centres over the flat front, from first contact to d further out.
      const double front = Surface().a.y() + Surface().radius, r = shape.radius();
      if (distance > 2 * kMargin) {
        result.region = InnerRegion<frames::Sweep>(SlicedRegion::FullCircle(PolygonSet::Rectangle(
            {Surface().a.x() + kMargin, front + r + kMargin}, {Surface().b.x() - kMargin, front + r + distance - kMargin})));
      }
      result.tolerance = 0;
      result.method = "closed form (a disk over a flat face translates with it)";
      return result;
    }
    const BoxCaptureOptions o = options.box ? *options.box : BoxCaptureOptions{};
    PUSHGRASP_REQUIRE(distance <= o.max_travel_after_contact,
            "box sweep regions hold for sweeps up to max_travel_after_contact = " +
                std::to_string(o.max_travel_after_contact) + " m, asked for " + std::to_string(distance) + " m");
    // Traced, and shrunk by the tracing's margins (BoxCapture::SliceRegion).
    std::vector<Slice> out;
    for (const ThetaInterval& t : UniformSlicing(options.slices, false)) {
      if (t.lo <= theta.hi && theta.lo <= t.hi) out.push_back({t, box->Region(t, distance)});
    }
    result.region = InnerRegion<frames::Sweep>(SlicedRegion(std::move(out)));
    result.tracing = box->capture().Tolerance();
    result.tolerance = box->capture().Gap();
    result.method = "boundary tracing with the simulator (kept on the surface at every parameter extreme)";
    return result;
  }
};

SweepCapture::SweepCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                           const PushParameterRanges& ranges, const CaptureOptions& options)
    : SweepCapture(shape, hand, aperture, ranges, options, nullptr) {}
SweepCapture::SweepCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                           const PushParameterRanges& ranges, const CaptureOptions& options,
                           std::shared_ptr<const CaptureTraceStore> store)
    : impl_(std::make_unique<Impl>(shape, hand, aperture, ranges, options, std::move(store))) {}
SweepCapture::~SweepCapture() = default;
SweepCapture::SweepCapture(SweepCapture&&) noexcept = default;
SweepCapture& SweepCapture::operator=(SweepCapture&&) noexcept = default;

CaptureRegion<frames::Sweep> SweepCapture::Region(double distance) const {
  return impl_->RegionOn(distance, ThetaInterval{});
}

CaptureRegion<frames::Sweep> SweepCapture::RegionOver(double distance, const ThetaInterval& theta) const {
  return impl_->RegionOn(distance, theta);
}

long long SweepCapture::Simulations() const { return impl_->box ? impl_->box->Simulations() : 0; }

namespace {

/// The orientations a region's slices span.
ThetaInterval ThetaSpan(const OuterRegion<frames::Sweep>& region) {
  ThetaInterval span{M_PI, -M_PI};
  for (const Slice& slice : region.slices()) {
    span.lo = std::min(span.lo, slice.theta.lo);
    span.hi = std::max(span.hi, slice.theta.hi);
  }
  return span;
}

/// The bounding box of a region's positions: the slices' boxes merged (the box of the
/// projection, without uniting the slices).
geometry::Box2d PositionBounds(const OuterRegion<frames::Sweep>& region) {
  geometry::Box2d box;
  for (const Slice& slice : region.slices()) box.Extend(slice.xy.Bounds());
  return box;
}

void RequireTolerance(double tolerance) {
  PUSHGRASP_REQUIRE(std::isfinite(tolerance) && tolerance > 0, "tolerance must be finite and > 0");
}

}  // namespace

std::vector<PosesAfterTravel<frames::Sweep>> SweepCapture::UncertaintyDuring(
    const OuterRegion<frames::Sweep>& uncertainty_in_sweep, double distance, int steps, double tolerance) const {
  PUSHGRASP_REQUIRE(std::isfinite(distance) && distance >= 0, "the sweep distance must be finite and >= 0");
  PUSHGRASP_REQUIRE(steps >= 1, "steps must be >= 1");
  RequireTolerance(tolerance);
  const OuterRegion<frames::Sweep> band = TouchedBandOuter(uncertainty_in_sweep, tolerance);
  // U inside the region of d: every pose is touched by then (else nothing is known of when).
  const bool traced = !impl_->box || distance <= impl_->box->capture().options().max_travel_after_contact;
  const double touched_by =
      traced && CertainlyInside(uncertainty_in_sweep, RegionOver(distance, ThetaSpan(uncertainty_in_sweep)).region)
          ? distance
          : INFINITY;
  std::vector<PosesAfterTravel<frames::Sweep>> along;
  for (int k = 0; k <= steps; ++k) {
    const double travel = k == steps ? distance : distance * k / steps;
    SweepPosesAfterTravel parts = UncertaintyPartsAfter(uncertainty_in_sweep, travel, touched_by, tolerance);
    along.push_back({travel, parts.touched ? parts.untouched.Union(band) : std::move(parts.untouched)});
  }
  return along;
}

SweepPosesAfterTravel SweepCapture::UncertaintyPartsAfter(const OuterRegion<frames::Sweep>& uncertainty_in_sweep,
                                                          double travel, double touched_by, double tolerance) const {
  PUSHGRASP_REQUIRE(std::isfinite(travel) && travel >= 0, "the sweep travel must be finite and >= 0");
  PUSHGRASP_REQUIRE(!std::isnan(touched_by), "touched_by must not be NaN");
  RequireTolerance(tolerance);
  SweepPosesAfterTravel parts;
  parts.travel = travel;
  if (travel >= touched_by) {
    // Every pose of U has been touched: all are in the band now.
    parts.touched = !uncertainty_in_sweep.IsEmpty();
    return parts;
  }
  const ObjectShape& shape = impl_->shape;
  // Untouched poses certainly do not overlap the surface: a footprint's inscribed disk may not
  // reach into it.
  const double inradius = std::min(shape.size_x(), shape.size_y()) / 2;
  const InnerRegion<frames::Sweep> penetrating(SlicedRegion::FullCircle(impl_->profile.DilatedInner(inradius)));
  // Nor do poses the surface has passed over: an untouched pose p at travel s was at p + (0, s - s')
  // at travel s', so it would have penetrated the surface if p lies in `penetrating` moved by
  // (0, -t) for some t in [0, s]. The inner polygon is convex (one capsule), so its sweep is the
  // hull of its two ends (exact, still inner); a non-convex one is not swept (sound, looser).
  const PolygonSet certain = penetrating.IsEmpty() ? PolygonSet() : penetrating.Untyped().slices().front().xy;
  const InnerRegion<frames::Sweep> passed_over =
      travel <= 0 || certain.IsEmpty() || !certain.IsConvexPolygon()
          ? penetrating
          : InnerRegion<frames::Sweep>(
                SlicedRegion::FullCircle(certain.Union(certain.Translated(Vec2(0, -travel))).ConvexHull()));
  parts.untouched = uncertainty_in_sweep.Translated(Vec2(0, -travel)).Difference(passed_over);
  // Touched objects are in the band from the travel at which U's near edge can reach the surface.
  const geometry::Box2d extent = PositionBounds(uncertainty_in_sweep);
  const double reach = impl_->box ? shape.BoundingRadius() : shape.radius();
  parts.touched = !extent.IsEmpty() && extent.min.y() - travel <= reach + tolerance;
  return parts;
}

SweepCapture::Impl::BandLimits SweepCapture::Impl::BoxLimits(const OuterRegion<frames::Sweep>& uncertainty_in_sweep) const {
  BandLimits limits;
  const std::vector<ThetaInterval> slicing = UniformSlicing(options.slices, false);
  limits.slices.assign(slicing.size(), false);
  const geometry::Box2d extent = PositionBounds(uncertainty_in_sweep);
  if (extent.IsEmpty()) return limits;
  // The motions traced around U's x extent on each slice U overlaps; their orientations as
  // absolute intervals. A slice without a kept sample there gives no bound: the whole band.
  double drift_lo = 0, drift_hi = 0;
  std::vector<ThetaInterval> reached;
  bool bounded = true;
  for (const ThetaInterval& t : slicing) {
    const bool overlaps = std::any_of(uncertainty_in_sweep.slices().begin(), uncertainty_in_sweep.slices().end(),
                                      [&](const Slice& s) { return t.lo <= s.theta.hi && s.theta.lo <= t.hi; });
    if (!overlaps) continue;
    const std::optional<SweptMotion> motion = box->Slice(t).first.MotionOver(extent.min.x(), extent.max.x());
    if (!motion) {
      bounded = false;
      break;
    }
    drift_lo = std::min(drift_lo, motion->drift_lo);
    drift_hi = std::max(drift_hi, motion->drift_hi);
    reached.push_back({t.lo + motion->theta_lo, t.lo + motion->theta_hi});
  }
  if (!bounded) {
    limits.centre_x = {-INFINITY, INFINITY};
    limits.slices.assign(slicing.size(), true);
    return limits;
  }
  const double widen = box->capture().DriftMargin();
  limits.centre_x = {extent.min.x() + drift_lo - widen, extent.max.x() + drift_hi + widen};
  // A band slice is needed if it meets a reached interval, widened by the turn margin, on the circle.
  const double margin = box->capture().TurnMargin();
  for (std::size_t i = 0; i < slicing.size(); ++i) {
    for (const ThetaInterval& r : reached) {
      for (const double shift : {-2 * M_PI, 0.0, 2 * M_PI}) {
        if (slicing[i].lo <= r.hi + shift + margin && r.lo + shift - margin <= slicing[i].hi) limits.slices[i] = true;
      }
    }
  }
  return limits;
}

OuterRegion<frames::Sweep> SweepCapture::TouchedBandOuter(const OuterRegion<frames::Sweep>& uncertainty_in_sweep,
                                                          double tolerance) const {
  RequireTolerance(tolerance);
  if (impl_->box) {
    const Impl::BandLimits limits = impl_->BoxLimits(uncertainty_in_sweep);
    return impl_->BoxBand(tolerance, limits.centre_x, limits.slices);
  }
  const geometry::Box2d extent = PositionBounds(uncertainty_in_sweep);
  if (extent.IsEmpty()) return {};
  const double r = impl_->shape.radius();
  return OuterRegion<frames::Sweep>(SlicedRegion::FullCircle(
      PolygonSet::Rectangle({extent.min.x(), r - tolerance}, {extent.max.x(), r + tolerance})));
}

PolygonSet SweepCapture::TouchedFootprintOuter(const OuterRegion<frames::Sweep>& uncertainty_in_sweep,
                                               double tolerance) const {
  RequireTolerance(tolerance);
  if (!impl_->box) {
    const OuterRegion<frames::Sweep> band = TouchedBandOuter(uncertainty_in_sweep, tolerance);
    return band.IsEmpty() ? PolygonSet()
                          : band.Projection().DilatedByDisk(impl_->shape.BoundingRadius(), geometry::Bound::kOuter);
  }
  const Impl::BandLimits limits = impl_->BoxLimits(uncertainty_in_sweep);
  const std::pair<double, double> centre_x = limits.centre_x;
  if (!(centre_x.first < centre_x.second)) return {};
  const PolygonSet at_zero = impl_->BoxFootprintAtZero(tolerance, limits.slices);
  // The band's x range, as SweepBandOuter clips it, and at_zero swept along it (both outer).
  const RoundedSegment& surface = impl_->Surface();
  const double reach = impl_->shape.BoundingRadius() + surface.radius;
  const double lo = std::max(centre_x.first, surface.a.x() - reach), hi = std::min(centre_x.second, surface.b.x() + reach);
  if (!(lo < hi) || at_zero.IsEmpty()) return {};
  constexpr double kThin = 1e-9;  // the segment as a rectangle this thick
  return at_zero.MinkowskiSum(PolygonSet::Rectangle({lo, -kThin}, {hi, kThin}));
}

PolygonSet SweepCapture::Impl::BoxFootprintAtZero(double tolerance, const std::vector<bool>& slices) const {
  const std::lock_guard<std::mutex> lock(footprint_mutex);
  auto found = footprints.find({tolerance, slices});
  if (found != footprints.end()) return found->second;
  // Volume's footprint of the band (each slice's rectangle plus the footprint swept over the
  // slice), with the sweep frame taken as the world's: the band is in front of the surface, so
  // its footprints reach behind it only by how much the lowest point's depth varies in a slice.
  PolygonSet area = FootprintVolumeOuter(
      shape, BoxBand(tolerance, {0.0, 0.0}, slices).ChangedFrame(geometry::Pose2<frames::World, frames::Sweep>{}));
  // When the union is convex its hull is the same set (checked exactly) with fewer vertices,
  // and later containment tests and the Minkowski sum take the convex fast path.
  if (!area.IsEmpty()) {
    PolygonSet hull = area.ConvexHull();
    if (hull == area) area = std::move(hull);
  }
  return footprints.emplace(std::make_pair(tolerance, slices), std::move(area)).first->second;
}

}  // namespace pushgrasp::regions
