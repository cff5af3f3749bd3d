#include "regions/mechanics/hand_profile.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::mechanics {

namespace {

void RequirePositive(const std::string& field, double value) {
  PUSHGRASP_REQUIRE(std::isfinite(value) && value > 0,
                    "hand: " + field + " must be finite and > 0, got " + std::to_string(value));
}

}  // namespace

PusherProfile PusherProfile::Circle(double radius) {
  PUSHGRASP_REQUIRE(std::isfinite(radius) && radius >= 0,
                    "pusher: radius must be finite and >= 0, got " + std::to_string(radius));
  PusherProfile profile;
  profile.parts.push_back({Vec2::Zero(), Vec2::Zero(), radius, RoundedSegment::Part::kPusher});
  return profile;
}

geometry::PolygonSet PusherProfile::DilatedInner(double extra) const {
  using geometry::PolygonSet;
  constexpr int kSides = 32;
  std::vector<PolygonSet> grown;
  for (const RoundedSegment& part : parts) {
    const double radius = part.radius + extra;
    if (radius <= 0) continue;
    grown.push_back(PolygonSet::Disk(part.a, radius, kSides, geometry::Bound::kInner)
                        .Union(PolygonSet::Disk(part.b, radius, kSides, geometry::Bound::kInner))
                        .ConvexHull());
  }
  return PolygonSet::UnionOf(grown);
}

void HandGeometry::Validate() const {
  RequirePositive("palm_width", palm_width);
  RequirePositive("finger_radius", finger_radius);
  RequirePositive("finger_length", finger_length);
  RequirePositive("wrist_length", wrist_length);
  RequirePositive("pushing_height", pushing_height);
  PUSHGRASP_REQUIRE(finger_length > 2 * finger_radius, "hand: finger_length must exceed twice finger_radius");
  PUSHGRASP_REQUIRE(!apertures.empty(), "hand: apertures must not be empty");
  for (std::size_t i = 0; i < apertures.size(); ++i) {
    const std::string field = "apertures[" + std::to_string(i) + "]";
    RequirePositive(field, apertures[i]);
    PUSHGRASP_REQUIRE(i == 0 || apertures[i] > apertures[i - 1],
                      "hand: " + field + " must be greater than the aperture before it");
  }
  PUSHGRASP_REQUIRE(apertures.front() > 2 * finger_radius,
                    "hand: apertures must exceed twice finger_radius (the fingers would overlap)");
  PUSHGRASP_REQUIRE(apertures.back() / 2 + finger_radius <= palm_width / 2,
                    "hand: the largest aperture puts the fingers beyond the palm (need aperture/2 + finger_radius <= "
                    "palm_width/2)");
}

PusherProfile HandGeometry::PushGraspProfile(double aperture) const {
  PUSHGRASP_REQUIRE(std::isfinite(aperture) && aperture > 2 * finger_radius && aperture / 2 + finger_radius <= palm_width / 2,
                    "hand: aperture " + std::to_string(aperture) + " m is outside (2 finger_radius, " +
                        "palm_width - 2 finger_radius]");
  using Part = RoundedSegment::Part;
  const double half = aperture / 2, axis_end = finger_length - finger_radius;
  PusherProfile profile;
  profile.parts.push_back({Vec2(-palm_width / 2, 0), Vec2(palm_width / 2, 0), 0.0, Part::kPalm});
  profile.parts.push_back({Vec2(-half, 0), Vec2(-half, axis_end), finger_radius, Part::kFinger});
  profile.parts.push_back({Vec2(half, 0), Vec2(half, axis_end), finger_radius, Part::kFinger});
  profile.capture_x_lo = -(half - finger_radius);
  profile.capture_x_hi = half - finger_radius;
  return profile;
}

PusherProfile HandGeometry::SweepProfile(double aperture) const {
  PushGraspProfile(aperture);  // the same limits on the aperture
  PusherProfile profile;
  // The cap ends at the wrist end, not beyond it (issue 14): the axis stops a radius short of it.
  profile.parts.push_back({Vec2(-(finger_length - finger_radius), -finger_radius),
                           Vec2(wrist_length - finger_radius, -finger_radius), finger_radius,
                           RoundedSegment::Part::kFinger});
  return profile;
}

}  // namespace pushgrasp::mechanics
