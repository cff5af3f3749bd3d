#include "regions/sweep_capture.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushgrasp::regions {

namespace {

/// Pulls the region's corners inside by this much, so that rounding can never put them out.
constexpr double kMargin = 1e-9;

void RequireCylinder(const ObjectShape& shape, const char* what) {
  if (shape.kind() != ObjectShape::Kind::kCylinder) {
    throw std::invalid_argument(std::string(what) + ": only cylinders are supported so far, got " + shape.Describe());
  }
}

}  // namespace

SlicedRegion SweepCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                     double distance) {
  RequireCylinder(shape, "SweepCaptureRegionInner");
  if (!(std::isfinite(distance) && distance >= 0)) {
    throw std::invalid_argument("SweepCaptureRegionInner: the sweep distance must be finite and >= 0");
  }
  const PusherProfile profile = hand.SweepProfile(aperture);
  const RoundedSegment& surface = profile.parts.front();
  const double front = surface.a.y() + surface.radius, r = shape.radius();
  if (distance <= 2 * kMargin) return {};
  return SlicedRegion::FullCircle(PolygonSet::Rectangle({surface.a.x() + kMargin, front + r + kMargin},
                                                        {surface.b.x() - kMargin, front + r + distance - kMargin}));
}

std::vector<UncertaintyAlongPush> UncertaintyDuringSweepOuter(const SlicedRegion& uncertainty_in_sweep,
                                                              const ObjectShape& shape, double distance, int steps,
                                                              double tolerance) {
  RequireCylinder(shape, "UncertaintyDuringSweepOuter");
  if (steps < 1) throw std::invalid_argument("UncertaintyDuringSweepOuter: steps must be >= 1");
  if (!(std::isfinite(tolerance) && tolerance > 0)) {
    throw std::invalid_argument("UncertaintyDuringSweepOuter: tolerance must be finite and > 0");
  }
  const double r = shape.radius();
  const geometry::Box2d extent = uncertainty_in_sweep.Projection().Bounds();
  std::vector<UncertaintyAlongPush> along;
  for (int k = 0; k <= steps; ++k) {
    const double travel = k == steps ? distance : distance * k / steps;
    // Untouched poses have moved by -travel relative to the surface; touched ones ride on it
    // at y = R with their x unchanged (the flat front pushes straight).
    SlicedRegion region = uncertainty_in_sweep.Translated(Vec2(0, -travel));
    const PolygonSet in_front = PolygonSet::Rectangle({extent.min.x() - 1, r}, {extent.max.x() + 1, extent.max.y() + 1});
    region = region.Intersection(SlicedRegion::FullCircle(in_front));
    if (!extent.IsEmpty() && extent.min.y() - travel <= r + tolerance) {
      region = region.Union(SlicedRegion::FullCircle(
          PolygonSet::Rectangle({extent.min.x(), r - tolerance}, {extent.max.x(), r + tolerance})));
    }
    along.push_back({travel, std::move(region)});
  }
  return along;
}

}  // namespace pushgrasp::regions
