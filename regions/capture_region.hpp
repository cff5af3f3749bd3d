#pragma once
/// Push-grasp capture regions and what the planner asks of them (MECHANICS.md section 6): the
/// inner bound C(a, d) in the hand frame, the minimum push distance for an uncertainty region,
/// the evolution of uncertainty nu during the push, and the direct-grasp region (no push).
///
/// Hand frame: origin at the palm centre, +y the pushing direction, x lateral (hand_profile.hpp).
/// Regions hold poses (x, y, theta) of the object frame (footprint centre) in the hand frame.

#include <optional>
#include <string>
#include <vector>

#include "regions/hand_profile.hpp"
#include "regions/object_shape.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::regions {

/// The admissible physical parameters: ranges, not values (MECHANICS.md section 1). A capture
/// region is valid for every combination inside them.
struct PushParameterRanges {
  double mu_lo = 0.0;  ///< pusher-object Coulomb friction, lower end
  double mu_hi = 1.0;  ///< upper end: dry contacts without adhesives stay below 1
  double c_lo = 0;     ///< limit-surface constant m_max / f_max, lower end (m)
  double c_hi = 0;     ///< upper end (m); at most the shape's bounding radius
  /// Centres of friction (object frame) the region must hold for; boxes only (the disk closed
  /// form assumes the COF at the centre).
  std::vector<Vec2> cof_offsets = {Vec2::Zero()};

  /// The documented defaults for a shape: mu in [0, 1]; c from half the uniform-pressure value
  /// (weight concentrated towards the centre) to the bounding radius (all weight on the rim of a
  /// can or at the corners of a box: no distribution has more); the COF at the centre.
  static PushParameterRanges Defaults(const ObjectShape& shape);
  /// Throws std::invalid_argument naming the field unless 0 <= mu_lo <= mu_hi (finite),
  /// 0 < c_lo <= c_hi <= shape.BoundingRadius(), and every COF lies inside the footprint
  /// (cylinders: only the centre).
  void Validate(const ObjectShape& shape) const;
};

struct CaptureOptions {
  /// Cylinders: the certified gap asked for (every captured pose is within it of the region).
  double tolerance = 1e-4;
  /// Orientation slices over [-pi, pi] for shapes that are not rotationally symmetric.
  int slices = 36;
};

/// An inner bound of the capture region C(a, d) with what it was built from.
struct CaptureRegion {
  SlicedRegion region;  ///< inner bound, hand frame
  double aperture = 0;
  double distance = 0;
  /// Every captured pose lies within this distance (m) of `region` (cylinders: certified by
  /// the closed form's error bounds).
  double tolerance = 0;
  std::string method;  ///< how it was computed, for reports
};

/// C(a, d) for `shape` pushed by `hand` at `aperture` over push distance `distance` (inner
/// bound: every pose inside is captured for every parameter in `ranges`). Cylinders: exact
/// closed form (DiskCapture) with mu_hi and c_hi. Throws std::invalid_argument for bad input
/// (sizes, an aperture the hand cannot take or the object cannot pass, bad ranges).
CaptureRegion PushGraspCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                          double distance, const PushParameterRanges& ranges,
                                          const CaptureOptions& options = {});

/// The smallest push distance d with U ⊆ C(a, d), for an uncertainty region U (outer bound)
/// already expressed in the hand frame.
struct MinimumPushDistance {
  bool possible = false;
  /// A certified distance: U ⊆ PushGraspCaptureRegionInner(..., distance) holds exactly.
  double distance = 0;
  /// No distance below this captures all of U's vertices (max of the required travel over
  /// them), so `distance - lower_bound` bounds how far `distance` is from the optimum.
  double lower_bound = 0;
  std::string reason;  ///< why it is impossible, if it is
};
MinimumPushDistance MinimumPushDistanceFor(const SlicedRegion& uncertainty_in_hand, const ObjectShape& shape,
                                           const HandGeometry& hand, double aperture,
                                           const PushParameterRanges& ranges, double max_distance,
                                           const CaptureOptions& options = {});

/// Outer bounds of the object's poses during a push-grasp of distance d that captures U
/// (MECHANICS.md section 6): after travel s the object lies in C(a, d - s), grown by the
/// region's tolerance to make the inner bound an outer one. steps + 1 samples s = k d / steps.
struct UncertaintyAlongPush {
  double travel = 0;
  SlicedRegion region;  ///< outer bound, hand frame
};
std::vector<UncertaintyAlongPush> UncertaintyDuringPushOuter(const ObjectShape& shape, const HandGeometry& hand,
                                                             double aperture, double distance,
                                                             const PushParameterRanges& ranges, int steps,
                                                             const CaptureOptions& options = {});

/// nu[1]: where a captured object is in the hand at the end of the push (outer bound, hand
/// frame): against the palm, between the fingers. `tolerance` thickens the contact line.
SlicedRegion InHandRegionOuter(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                               double tolerance = 1e-4, const CaptureOptions& options = {});

/// The direct-grasp region (no push; the pick-and-place baseline): poses from which closing the
/// fingers captures the object without pushing it, i.e. the footprint (swept over each slice)
/// lies between the fingers' inner sides and in front of the palm, up to the fingertips, with
/// the object's centre no further out than the fingertip circles' centres. Inner bound.
SlicedRegion DirectGraspRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                    const CaptureOptions& options = {});

}  // namespace pushgrasp::regions
