#pragma once
/// Capture of a box by the hand, traced with the forward simulator (MECHANICS.md section 6: no
/// closed form is known for boxes), for the two pushing actions:
///  - push-grasp (push-grasp profile, hand frame): captured = touching the palm between the
///    fingers and moving rigidly with the hand;
///  - sweep (sweep profile, sweep frame): captured = touched within the sweep distance and kept
///    until the sweep ends (paper, section III-B). Kept: at every simulated pose from the first
///    contact on, the footprint's lowest point is at most SweepDrop() below the front line (a
///    box tilted onto a rounded end hangs over it while it turns flush), and at
///    max_travel_after_contact after the first contact the box is DrivenByFlatFront. So the
///    region holds for sweeps up to that long, and a box that slides round an end (pushed
///    sideways off it, or grazing it beside the surface with no forward progress) is lost.
///
/// Translation invariance reduces the capture region to one function per orientation: with
/// T(x, theta) the start height of a push that is captured after exactly zero travel (push-grasp:
/// y_contact(x, theta) - d*(x, theta), d* the travel from first contact to capture; sweep: the
/// first-contact height y_contact(x, theta)), a start pose in front of the hand is captured
/// within push distance d iff y <= d + T(x, theta). T does not depend on d, so it is traced once
/// per slice and serves every push distance; regions for longer pushes contain those for
/// shorter ones exactly.
///
/// Per slice [theta_lo, theta_hi]:
///  - T is simulated for every parameter extreme (mu_lo/mu_hi x c_lo/c_hi x each COF), keeping
///    the worst (smallest) value, at orientations every theta step (half a degree) and at the middle
///    of each step, and again in the halves of every theta interval whose middle dips below its
///    ends (down to the theta resolution),
///    along x on a grid that is bisected wherever the outcome changes or T changes by more
///    than the y tolerance, down to the x resolution (tracing the boundary, not gridding the
///    plane);
///  - between x samples the top is the smaller neighbour, lowered by the simulator's step
///    error, and intervals next to an uncaptured sample are left out;
///  - the bottom is exact: poses whose footprint, swept over the slice, lies in front of the
///    hand (the hand's C-obstacle swept towards -y, removed with exact polygon operations).
/// The result is an inner bound up to the stated tolerance (sampling in x and theta, simulator
/// error). For decisions, SliceRegion lowers T further by a theta margin (ThetaMargin():
/// orientations between the traced ones), and the capture regions say so (CaptureRegion::tracing,
/// a TracingTolerance, in capture_region.hpp). The soundness test simulates 10,000 poses inside
/// with fixed 0.1 mm steps (the tracer's own simulations take adaptive steps, BoxCaptureOptions),
/// and the counterexample search simulates poses within millimetres of the boundary at
/// orientations between the traced ones (box_counterexample_test.cpp).
///
/// Cost: nearly all of it is simulation, about 46 orientations x 4 extremes per lateral sample
/// and 100 to 440 lateral samples per 10 degree slice (a=0.16 m: 15,000 to 80,000 simulations per
/// slice, 391,000 per aperture), 0.05 to 0.4 ms each. Measured on the juice box: 99.8% of the
/// simulations are of captured lines, which must all run to capture (an early exit on a failing
/// extreme or orientation saves nothing), at 150 to 220 adaptive steps each (the midpoint rule at
/// step_error 1e-8; 1e-7 would take 1.7x fewer steps but moves 1.3% of capture travels by more
/// than the 0.1 mm simulation margin against fixed 0.1 mm steps, so it is not used). Lateral
/// samples run in parallel, and so do the capture lines of each lateral sample's uniform theta
/// grid (BoxCaptureOptions::parallel_orientations; its bisection then runs as a serial one would,
/// on the same values in the same order, so the trace is identical: deterministic for any thread
/// count and either setting).

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>
#include <vector>

#include "regions/capture_region.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::regions {

using mechanics::HandGeometry;
using mechanics::ObjectShape;
using mechanics::PushParameterRanges;
using mechanics::PushParameters;
using mechanics::PusherProfile;
using mechanics::SimulationOptions;

struct BoxCaptureOptions {
  double theta_step = M_PI / 360;        ///< uniform theta samples per slice at this spacing (rad)
  double theta_resolution = M_PI / 5760;  ///< theta bisection stops at this spacing (rad)
  double x_grid = 0.01;           ///< initial spacing of lateral samples (m)
  double x_resolution = 1e-4;     ///< bisection stops at this spacing (m)
  double y_tolerance = 1e-3;      ///< bisect while neighbouring T differ by more (m)
  /// Step, contact tolerance, adaptive steps (on by default: about 6x fewer steps than fixed
  /// 0.1 mm steps for the same accuracy, see push_simulator_test.cpp); max_travel and
  /// max_travel_after_contact are set per trace.
  SimulationOptions simulation = {.max_step = 5e-3, .step_error = 1e-8};
  /// Push-grasp: d* beyond this counts as never captured (m). Sweep: the longest sweep the
  /// region holds for.
  double max_travel_after_contact = 0.3;
  /// Lowering of T (m) for decisions, covering orientations between the traced ones; default
  /// (nullopt): the bounding radius times half theta_step, twice the farthest a footprint point
  /// moves between a pose and its nearest traced orientation (samples are theta_step / 2 apart).
  std::optional<double> theta_margin;
  /// Simulate each lateral sample's uniform theta grid in parallel (TBB) before its bisection;
  /// false: one after another, stopping at the first uncaptured line. The trace is the same
  /// either way (the bisection sees the grid values in the serial order), so this is not part
  /// of what a trace depends on.
  bool parallel_orientations = true;
};

/// Sweeps: how kept boxes moved from their first contact to the end of the sweep, over every
/// recorded pose, theta sample and parameter extreme of one lateral sample: the centre's
/// sideways move x - x_start (sweep frame) and the orientation reached, measured from the
/// slice's lower end (theta - theta.lo), each as an interval. Both intervals hold the start.
struct SweptMotion {
  double drift_lo = 0, drift_hi = 0;  ///< m
  double theta_lo = 0, theta_hi = 0;  ///< rad
  /// The smallest motion holding both.
  void Extend(const SweptMotion& other);
};

/// T(x) on one slice at its x samples (increasing x); -infinity where some theta sample and
/// parameter extreme is not captured.
struct CaptureTrace {
  ThetaInterval theta;
  std::vector<double> x;
  std::vector<double> top;  ///< T(x_i): worst over the theta samples and parameter extremes
  int simulations = 0;  ///< upper bound: a failing extreme ends a capture line early
  /// Sweeps: motion[i] is how the kept lines simulated at x_i moved (SweptMotion; zero where a
  /// line is not kept, and for push-grasps). A kept box starting between two samples moves
  /// within their motions, widened by BoxCapture::DriftMargin() and TurnMargin(): this bounds
  /// the touched band of a sweep by U (SweepCapture::TouchedBandOuter).
  std::vector<SweptMotion> motion;
  /// The motions of the captured samples in [x_lo, x_hi] and of the two samples bracketing it,
  /// merged; nullopt if none of them is captured or the trace has no motions.
  std::optional<SweptMotion> MotionOver(double x_lo, double x_hi) const;
};

/// The pushing action whose capture is traced (see the file comment).
enum class PushAction { kPushGrasp, kSweep };

/// Whether `shape` at `pose` (pusher frame) is driven by the flat front of the sweeping
/// `surface`, a rounded segment parallel to x whose front is the line y = a.y + radius: some
/// point of the footprint within `tolerance` of that line (or below it, penetrating) lies over
/// the flat part, a.x <= x <= b.x. A contact on the flat part pushes along +y whatever the
/// friction, so the object's contact point moves forward with the surface; one touching only a
/// rounded end is pushed sideways off it. What a kept object of a sweep is, at every pose.
bool DrivenByFlatFront(const ObjectShape& shape, const mechanics::SimulatedPose& pose,
                       const mechanics::RoundedSegment& surface, double tolerance);
/// The y of the lowest point of `shape`'s footprint at `pose`.
double LowestPointY(const ObjectShape& shape, const mechanics::SimulatedPose& pose);

class BoxCapture {
 public:
  /// Throws std::invalid_argument for a non-box shape, an aperture the hand cannot take (for a
  /// push-grasp also one the box cannot pass), bad ranges or options.
  BoxCapture(const ObjectShape& shape, const HandGeometry& hand, double aperture, const PushParameterRanges& ranges,
             const BoxCaptureOptions& options = {}, PushAction action = PushAction::kPushGrasp);

  /// T(x, theta), worst over the parameter extremes, by simulation (-infinity if any extreme
  /// escapes, jams or needs more than max_travel_after_contact).
  double CaptureLine(double x, double theta) const;
  /// CaptureLine, and for a kept sweep line how it moved from the first contact to the end over
  /// the extremes.
  struct LineOutcome {
    double top = 0;
    /// Its theta interval absolute (theta itself for lines that are not kept sweeps).
    SweptMotion motion;
  };
  LineOutcome SimulateLine(double x, double theta) const;

  /// Traces T over a slice (see the file comment). Lateral samples are simulated in parallel
  /// (TBB, on all cores): the grid, then each interval's bisection, and within each lateral
  /// sample its uniform theta grid (parallel_orientations); the result is that of a serial trace.
  CaptureTrace Trace(const ThetaInterval& theta) const;

  /// The inner polygon of C(a, d) on the slice of `trace`: front region ∩ staircase under
  /// d + T − Tolerance().Margin() (the simulator's error and the theta margin: what decisions
  /// use). `front` is FrontRegion(trace.theta).
  PolygonSet SliceRegion(const CaptureTrace& trace, const PolygonSet& front, double distance) const;

  /// Inner bound of the positions whose footprint, at every theta of the slice, lies in front
  /// of the hand (reachable from far in front along -y without touching it): exact polygon
  /// operations on outer bounds of the hand and of the swept footprint.
  PolygonSet FrontRegion(const ThetaInterval& theta) const;

  /// Sweeps: outer bound of the positions, at the orientations of the slice, where a kept box
  /// can be at any travel from its first contact on (see the file comment), to max(`tolerance`,
  /// SimulationMargin()). A rectangle: the footprint's lowest point between SweepDrop() below
  /// the front line and the line (it touches the surface, whose top is the front line), so the
  /// centre lies that point's depth above it (bounded over the slice); and a point touching the
  /// surface, so the centre lies within the bounding radius of the surface's x extent.
  /// With `centre_x` (lo, hi), only the centres within it (an outer bound when every kept box's
  /// centre is: SweepCapture takes U's x extent widened by the traces' drift).
  PolygonSet SweepBandOuter(const ThetaInterval& theta, double tolerance,
                            std::pair<double, double> centre_x = {-INFINITY, INFINITY}) const;
  /// Sweeps: how far below the front line a kept box's lowest point may go (m), 2 cm: a box
  /// tilted onto a rounded end hangs over it while it turns flush (a 0.2 x 0.15 m box at 0.2 rad
  /// by 11 mm), one sliding round an end hangs by more. It bounds how far behind the front
  /// line Volume(o, nu) of a sweep reaches.
  double SweepDrop() const;
  /// Sweeps: what widens a trace's drift interval (CaptureTrace::MotionOver) to bound the drift
  /// of every kept pose of its slice, not only of the traced lines (m): the lateral sampling
  /// (x_grid: the drift of a line between two traced ones may exceed both) and the orientations
  /// between the traced ones (the bounding radius times theta_step). Checked by simulating
  /// region poses at interior parameters (capture_soundness_test.cpp).
  double DriftMargin() const;
  /// Sweeps: what widens a trace's theta interval, for the same reasons (rad): twice theta_step.
  double TurnMargin() const;

  /// Margin subtracted from the top for the simulator's step error (m).
  double SimulationMargin() const;
  /// Margin subtracted from the top for decisions, for orientations between the traced ones (m):
  /// BoxCaptureOptions::theta_margin.
  double ThetaMargin() const;
  /// The largest gap between the orientations traced in a slice (rad): theta_step / 2.
  double ThetaSpacing() const { return options_.theta_step / 2; }
  /// The resolutions and margins of the traced regions (capture_region.hpp).
  TracingTolerance Tolerance() const;
  /// Every captured pose lies within this distance of the slice regions (tightness, not
  /// soundness): the x resolution or the y tolerance, plus the margins.
  double Gap() const;
  const BoxCaptureOptions& options() const { return options_; }

  PushAction action() const { return action_; }
  /// Whether T(x, theta + pi) = T(x, theta) (the COF set is closed under negation) and whether
  /// T(-x, -theta) = T(x, theta) (a push-grasp, whose profile is symmetric, and every COF at the
  /// centre): slices related by them share traces.
  bool HalfTurnSymmetric() const { return half_turn_symmetric_; }
  bool MirrorSymmetric() const { return mirror_symmetric_; }

 private:
  struct SliceLine {
    double top = 0;  ///< worst T over the slice's theta samples (-infinity if one is not captured)
    int lines = 0;   ///< capture lines simulated for it
    /// Sweeps: the motions of its kept lines merged (LineOutcome; absolute theta); empty: none.
    std::optional<SweptMotion> motion;
  };
  /// The worst T at lateral offset x over the orientations of `theta` (see the file comment).
  SliceLine WorstOverSlice(double x, const ThetaInterval& theta) const;
  /// The pusher's C-obstacle over the slice (outer bound), as convex pieces.
  std::vector<PolygonSet> ObstaclePiecesOuter(const ThetaInterval& theta) const;
  struct Sample {
    double x = 0;
    SliceLine line;
  };
  /// The samples the bisection of [a.x, b.x] adds, in increasing x (both halves in parallel).
  std::vector<Sample> Refine(const Sample& a, const Sample& b, const ThetaInterval& theta) const;

  ObjectShape shape_;
  HandGeometry hand_;
  PushAction action_;
  PusherProfile profile_;
  /// Lateral range of the start positions that can end captured.
  double reach_lo_ = 0, reach_hi_ = 0;
  std::vector<PushParameters> extremes_;
  BoxCaptureOptions options_;
  bool half_turn_symmetric_ = false, mirror_symmetric_ = false;
};

/// Where BoxCaptureSlices keeps traces beyond its own life (capture_library.hpp keeps them on
/// disk): asked for a representative slice's trace before that slice is traced, and given every
/// trace made. One store serves one BoxCapture's inputs; it must be safe to call from several
/// threads at once, and it throws nothing (a store that cannot read or write only costs time).
class CaptureTraceStore {
 public:
  virtual ~CaptureTraceStore() = default;
  /// The stored trace of the representative slice `theta` (its `theta` equal to the argument,
  /// exactly), or nullopt when there is none that can be trusted.
  virtual std::optional<CaptureTrace> Load(const ThetaInterval& theta) const = 0;
  /// Keeps `trace`, the trace of the representative slice trace.theta, just traced.
  virtual void Save(const CaptureTrace& trace) const = 0;
};

/// The slices of a BoxCapture's regions, traced when first asked for and shared between slices
/// that its symmetries map onto each other (a half turn; the mirror x -> -x, theta -> -theta).
/// Thread-safe: const methods may run concurrently; each representative slice is traced once,
/// by the first thread that asks for it (others asking for it wait; other slices go on).
/// With a `store`, a representative slice is first looked up there (a stored trace costs no
/// simulation) and every trace made is given to it.
class BoxCaptureSlices {
 public:
  explicit BoxCaptureSlices(BoxCapture capture, std::shared_ptr<const CaptureTraceStore> store = nullptr)
      : capture_(std::move(capture)), store_(std::move(store)) {}

  /// The inner polygon of the region for push distance d on slice `theta`; kept per slice and
  /// distance (searches ask for the same few distances on every candidate).
  PolygonSet Region(const ThetaInterval& theta, double distance) const;
  /// The trace and front region of slice `theta` (from the caches, mirrored where needed).
  std::pair<CaptureTrace, PolygonSet> Slice(const ThetaInterval& theta) const;

  const BoxCapture& capture() const { return capture_; }
  /// Simulations run for the traces completed so far (by this object: a trace from the store
  /// counts none).
  long long Simulations() const;

 private:
  /// A value computed once, by the first thread that needs it.
  template <class T>
  struct Once {
    std::once_flag flag;
    std::atomic<bool> ready{false};  ///< set once `value` is complete
    T value;
  };
  /// The entry for `key`, made empty if there is none (under the lock; the value is filled
  /// outside it).
  template <class T>
  static std::shared_ptr<Once<T>> EntryOf(std::map<long long, std::shared_ptr<Once<T>>>& cache, long long key,
                                          std::mutex& mutex);

  BoxCapture capture_;
  std::shared_ptr<const CaptureTraceStore> store_;
  // By representative slice: its lower end in units of 1e-9 rad.
  mutable std::mutex mutex_;
  mutable std::map<long long, std::shared_ptr<Once<CaptureTrace>>> traces_;
  mutable std::map<long long, std::shared_ptr<Once<PolygonSet>>> fronts_;
  /// Region() by slice (its ends in nanoradians) and distance.
  mutable std::mutex regions_mutex_;
  mutable std::map<std::tuple<long long, long long, double>, PolygonSet> regions_;
};

}  // namespace pushgrasp::regions
