#pragma once
/// Push-grasp capture regions and what the planner asks of them (MECHANICS.md section 6): the
/// inner bound C(a, d) in the hand frame, the minimum push distance for an uncertainty region,
/// the evolution of uncertainty nu during the push, and the direct-grasp region (no push).
///
/// Hand frame: origin at the palm centre, +y the pushing direction, x lateral (hand_profile.hpp).
/// Regions hold poses (x, y, theta) of the object frame (footprint centre) in the hand frame.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;

struct BoxCaptureOptions;

struct CaptureOptions {
  /// Cylinders: the certified gap asked for (every captured pose is within it of the region).
  double tolerance = 1e-4;
  /// Orientation slices over [-pi, pi] for shapes that are not rotationally symmetric.
  int slices = 36;
  /// Boxes: tracing resolution (box_capture.hpp); defaults when null.
  std::shared_ptr<const BoxCaptureOptions> box;
};

/// An inner bound of the capture region C(a, d) with what it was built from.
struct CaptureRegion {
  SlicedRegion region;  ///< inner bound, hand frame
  double aperture = 0;
  double distance = 0;
  /// Every captured pose lies within this distance (m) of `region`: certified by the closed
  /// form's error bounds for cylinders; for boxes the tracing resolution (x resolution, y
  /// tolerance and simulator margin), checked by the soundness and tightness tests.
  double tolerance = 0;
  std::string method;  ///< how it was computed, for reports
};

/// The smallest push distance d with U ⊆ C(a, d), for an uncertainty region U (outer bound)
/// already expressed in the hand frame.
struct MinimumPushDistance {
  bool possible = false;
  /// A certified distance: U ⊆ C(a, distance) holds exactly for the region this class builds.
  double distance = 0;
  /// No distance below this captures all of U's vertices (cylinders: the largest required
  /// travel over them; boxes: the bisection's lower end), so `distance - lower_bound` bounds the
  /// distance from the optimum.
  double lower_bound = 0;
  std::string reason;  ///< why it is impossible, if it is
};

/// An outer bound of the object's poses after push travel `travel` (MECHANICS.md section 6).
struct UncertaintyAlongPush {
  double travel = 0;
  SlicedRegion region;  ///< outer bound, hand frame
};

/// Capture regions of one object by one hand at one aperture, for any push distance. Cylinders
/// use the closed form (DiskCapture, with mu_hi and c_hi); boxes trace T(x, theta) with the
/// simulator (BoxCapture), once per slice and only for the slices asked for: traces are cached,
/// so after the first query every push distance costs polygon operations only. Not thread-safe
/// (the cache is filled lazily).
class PushGraspCapture {
 public:
  /// Throws std::invalid_argument for bad input: sizes, an aperture the hand cannot take or the
  /// object cannot pass, bad ranges or options.
  PushGraspCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                   const PushParameterRanges& ranges, const CaptureOptions& options = {});
  ~PushGraspCapture();
  PushGraspCapture(PushGraspCapture&&) noexcept;
  PushGraspCapture& operator=(PushGraspCapture&&) noexcept;

  /// C(a, d), inner bound, every slice.
  CaptureRegion Region(double distance) const;
  /// C(a, d) on the slices overlapping `theta` only (what a containment test of U needs).
  CaptureRegion RegionOver(double distance, const ThetaInterval& theta) const;

  /// The smallest d <= max_distance with U ⊆ C(a, d), certified by exact containment.
  MinimumPushDistance MinimumDistance(const SlicedRegion& uncertainty_in_hand, double max_distance) const;

  /// nu along a push of distance d: C(a, d - s) grown by its tolerance (outer up to it: exact
  /// for cylinders), united with the in-hand region; steps + 1 samples s = k d / steps.
  std::vector<UncertaintyAlongPush> UncertaintyDuringPush(double distance, int steps) const;

  /// nu[1]: the object against the palm between the fingers (boxes: a face flush with the palm,
  /// theta within `tolerance` of a multiple of pi/2), thickened by `tolerance`. Outer bound.
  SlicedRegion InHandOuter(double tolerance = 1e-4) const;

  /// Simulations run so far for box traces (0 for cylinders).
  int Simulations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: PushGraspCapture(...).Region(distance).
CaptureRegion PushGraspCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                          double distance, const PushParameterRanges& ranges,
                                          const CaptureOptions& options = {});

/// The direct-grasp region (no push; the pick-and-place baseline): poses from which closing the
/// fingers captures the object without pushing it, i.e. the footprint (swept over each slice)
/// lies between the fingers' inner sides and in front of the palm, up to the fingertips, with
/// the object's centre no further out than the fingertip circles' centres. Inner bound.
SlicedRegion DirectGraspRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                    const CaptureOptions& options = {});

}  // namespace pushgrasp::regions
