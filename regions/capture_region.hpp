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

#include "geometry/errors/outcome.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/pose_region.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;

struct BoxCaptureOptions;
class CaptureTraceStore;

struct CaptureOptions {
  /// Cylinders: the certified gap asked for (every captured pose is within it of the region).
  double tolerance = 1e-4;
  /// Orientation slices over [-pi, pi] for shapes that are not rotationally symmetric.
  int slices = 36;
  /// Boxes: tracing resolution (box_capture.hpp); defaults when null.
  std::shared_ptr<const BoxCaptureOptions> box;
};

/// The simulator's pusher frame is the hand frame for the push-grasp profile
/// (HandGeometry::PushGraspProfile) and the sweep frame for the sweep profile (SweepProfile):
/// the identities that carry simulated poses (SimulatedPose::X_PO) into capture-region frames.
inline constexpr geometry::Pose2<frames::Hand, frames::Pusher> kX_HP_PushGrasp{};
inline constexpr geometry::Pose2<frames::Sweep, frames::Pusher> kX_SP_Sweep{};

/// What a traced capture region rests on, and the margin it is shrunk by.
struct TracingTolerance {
  double x_resolution = 0;    ///< m: lateral samples are at most this far apart where T changes
  double theta_spacing = 0;   ///< rad: the largest gap between the orientations traced per slice
  double simulator = 0;       ///< m: the simulator's step error, subtracted from T
  double theta_margin = 0;    ///< m: subtracted from T for the orientations between the samples
  /// Everything subtracted from the traced capture line before decisions (m): the region is
  /// the traced one lowered by this along the push direction.
  double Margin() const { return simulator + theta_margin; }
};

/// An inner bound of the capture region C(a, d), in the action's frame (frames::Hand for
/// push-grasps, frames::Sweep for sweeps), with what it was built from.
template <class Frame>
struct CaptureRegion {
  /// What decisions use: certified (cylinders), or traced and shrunk by tracing->Margin() (boxes).
  InnerRegion<Frame> region;
  /// How the inner bound is known (README, The soundness invariant). Empty: certified, a closed
  /// form with certified error bounds, inner under the pushing model (cylinders). Set: traced
  /// with the simulator at these resolutions and shrunk by their margin, inner under the model
  /// wherever the tracing resolves the true boundary, which the counterexample search checks
  /// (boxes).
  std::optional<TracingTolerance> tracing;
  bool Traced() const { return tracing.has_value(); }
  double aperture = 0;
  double distance = 0;
  /// Tightness, not soundness: every captured pose lies within this distance (m) of `region`:
  /// certified by the closed form's error bounds for cylinders; for boxes the tracing resolution
  /// (x resolution, y tolerance, simulator and theta margins), checked by the tightness tests.
  double tolerance = 0;
  std::string method;  ///< how it was computed, for reports
};

/// Why no push distance captures U.
enum class PushDistanceStatus {
  kSucceeded,
  kBeyondMaximum,  ///< U needs a longer push than the maximum allowed
  kNotCapturable,  ///< U holds poses no push captures (outside the fingers, escaping, penetrating)
};

/// The smallest push distance d with U ⊆ C(a, d), for an uncertainty region U (outer bound)
/// already expressed in the hand frame.
struct MinimumPushDistance : Outcome<PushDistanceStatus> {
  /// A certified distance: U ⊆ C(a, distance) holds exactly for the region this class builds.
  double distance = 0;
  /// No distance below this captures all of U's vertices (cylinders: the largest required
  /// travel over them; boxes: the bisection's lower end), so `distance - lower_bound` bounds the
  /// distance from the optimum.
  double lower_bound = 0;
};

/// "succeeded", "beyond the maximum distance", "not capturable".
std::string ToString(PushDistanceStatus status);

/// An outer bound of the object's poses after travel `travel` of a push or sweep (MECHANICS.md
/// section 6), in the action's frame.
template <class Frame>
struct PosesAfterTravel {
  double travel = 0;
  OuterRegion<Frame> region;
};

/// Capture regions of one object by one hand at one aperture, for any push distance. Cylinders
/// use the closed form (DiskCapture, with mu_hi and c_hi); boxes trace T(x, theta) with the
/// simulator (BoxCapture), once per slice and only for the slices asked for: traces are cached,
/// so after the first query every push distance costs polygon operations only. Safe to share
/// between threads: const methods may run concurrently (each slice is traced once, by the first
/// thread that needs it).
class PushGraspCapture {
 public:
  /// Throws std::invalid_argument for bad input: sizes, an aperture the hand cannot take or the
  /// object cannot pass, bad ranges or options.
  PushGraspCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                   const PushParameterRanges& ranges, const CaptureOptions& options = {});
  /// The same, with box traces looked up in `store` before they are traced and kept there after
  /// (box_capture.hpp, CaptureTraceStore: it must hold traces of exactly these inputs;
  /// capture_library.hpp makes such stores). Ignored for cylinders; null: no store.
  PushGraspCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                   const PushParameterRanges& ranges, const CaptureOptions& options,
                   std::shared_ptr<const CaptureTraceStore> store);
  ~PushGraspCapture();
  PushGraspCapture(PushGraspCapture&&) noexcept;
  PushGraspCapture& operator=(PushGraspCapture&&) noexcept;

  /// C(a, d), inner bound, every slice.
  CaptureRegion<frames::Hand> Region(double distance) const;
  /// C(a, d) on the slices overlapping `theta` only (what a containment test of U needs).
  CaptureRegion<frames::Hand> RegionOver(double distance, const ThetaInterval& theta) const;

  /// The smallest d <= max_distance with U ⊆ C(a, d), certified by CertainlyInside.
  MinimumPushDistance MinimumDistance(const OuterRegion<frames::Hand>& uncertainty_in_hand,
                                      double max_distance) const;

  /// nu along a push of distance d: C(a, d - s) grown by its tolerance (outer up to it: exact
  /// for cylinders), united with the in-hand region; steps + 1 samples s = k d / steps.
  std::vector<PosesAfterTravel<frames::Hand>> UncertaintyDuringPush(double distance, int steps) const;

  /// nu[1]: the object against the palm between the fingers (boxes: a face flush with the palm,
  /// theta within `tolerance` of a multiple of pi/2), thickened by `tolerance`. Outer bound.
  OuterRegion<frames::Hand> InHandOuter(double tolerance = 1e-4) const;

  /// Simulations run so far for box traces (0 for cylinders).
  int Simulations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: PushGraspCapture(...).Region(distance).
CaptureRegion<frames::Hand> PushGraspCaptureRegionInner(const ObjectShape& shape, const HandGeometry& hand,
                                                        double aperture, double distance,
                                                        const PushParameterRanges& ranges,
                                                        const CaptureOptions& options = {});

/// The direct-grasp region (no push; the pick-and-place baseline): poses from which closing the
/// fingers captures the object without pushing it, i.e. the footprint (swept over each slice)
/// lies between the fingers' inner sides and in front of the palm, up to the fingertips, with
/// the object's centre no further out than the fingertip circles' centres. Inner bound.
InnerRegion<frames::Hand> DirectGraspRegionInner(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                                 const CaptureOptions& options = {});

}  // namespace pushgrasp::regions
