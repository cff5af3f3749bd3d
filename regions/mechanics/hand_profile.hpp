#pragma once
/// The hand as the pushing mechanics see it: a 2D profile at the pushing height, made of rounded
/// segments (capsules), in the push frame.
///
/// Push frame (MECHANICS.md section 6): origin at the palm centre, +y the pushing direction,
/// x lateral. For a push-grasp this is the hand frame; the palm is the segment y = 0 and the
/// fingers stick out along +y at x = +-a/2. For a sweep the push frame is the hand frame turned
/// so that +y is the hand's +x (see SweepProfile).

#include <string>
#include <vector>

#include "geometry/planar.hpp"
#include "geometry/polygon_set.hpp"

namespace pushgrasp::mechanics {

using geometry::Vec2;

/// The set of points within `radius` of the segment [a, b] (a disk when a == b).
struct RoundedSegment {
  enum class Part { kPalm, kFinger, kWrist, kPusher };
  Vec2 a, b;
  double radius = 0;
  Part part = Part::kPusher;
};

/// A pusher: the union of its parts, rigidly moving along +y of its own frame.
struct PusherProfile {
  std::vector<RoundedSegment> parts;
  /// Captured objects end up touching a kPalm part with their footprint inside this lateral
  /// strip (the gap between the fingers' inner sides). Empty (lo > hi) for pushers that do not
  /// capture (a circle, a sweep).
  double capture_x_lo = 1;
  double capture_x_hi = -1;

  bool Captures() const { return capture_x_lo <= capture_x_hi; }
  /// A disk of the given radius centred at the origin (a point pusher for radius 0).
  static PusherProfile Circle(double radius);

  /// Inner polygon of the points within radius + `extra` of some part: what a disk of radius
  /// `extra` centred there certainly overlaps. Parts whose grown radius is <= 0 are left out.
  geometry::PolygonSet DilatedInner(double extra) const;
};

/// A Barrett-like hand at the pushing height (data/hands/*.yaml; the robot issue ties it to the
/// URDF). All lengths in metres.
struct HandGeometry {
  std::string name;
  double palm_width = 0;      ///< length of the palm segment, centred on the hand axis
  double finger_radius = 0;   ///< fingers are capsules of this radius
  double finger_length = 0;   ///< from the palm line to the fingertip's far end
  double wrist_length = 0;    ///< from the palm line back to the end of the wrist link
  double pushing_height = 0;  ///< height of the profile above the support surface
  std::vector<double> apertures;  ///< the push-grasp apertures, increasing (9 in the paper)

  /// Throws std::invalid_argument naming the field unless the numbers are finite and
  /// positive, finger_length > 2 finger_radius, apertures are increasing and > 2 finger_radius,
  /// and the fingers lie on the palm (max aperture / 2 + finger_radius <= palm_width / 2).
  void Validate() const;

  /// The push-grasp profile at aperture a (a need not be one of `apertures`, but must satisfy
  /// the same limits): the palm segment from (-palm_width/2, 0) to (palm_width/2, 0) and two
  /// finger capsules from (+-a/2, 0) to (+-a/2, finger_length - finger_radius). The capture
  /// strip is |x| <= a/2 - finger_radius. Throws std::invalid_argument for a bad aperture.
  PusherProfile PushGraspProfile(double aperture) const;

  /// The sweep profile at aperture a, in the sweep frame: +y is the sweep direction (the hand's
  /// +x), x_sweep = -y_hand, origin where the hand's outer side (x_hand = max(a/2 +
  /// finger_radius, palm_width/2)) meets the palm line. It is the paper's approximation: the
  /// outer side of the hand from the fingertip to the end of the wrist link, one capsule of
  /// radius finger_radius with its front on y = 0, axis from x = -(finger_length -
  /// finger_radius) to x = wrist_length - finger_radius: the fingertip's round at one end, and
  /// at the other a round that ends at the wrist end rather than a radius beyond it (the paper
  /// closes that side with a straight line there; the round is inside that line, so a region
  /// traced with it holds for the square end's contacts on the flat front). Does not capture.
  PusherProfile SweepProfile(double aperture) const;
};

}  // namespace pushgrasp::mechanics
