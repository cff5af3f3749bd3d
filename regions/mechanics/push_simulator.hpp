#pragma once
/// A step-converged quasi-static forward simulator of one object pushed by one rigid pusher
/// profile (MECHANICS.md sections 2, 3, 5 and 7), for validating capture regions.
///
/// Everything is simulated in the pusher frame P (hand_profile.hpp): the pusher is fixed and
/// moves along +y of P in the world, so an object at rest in the world moves by (0, -1) in P per
/// unit of push travel s. The pusher does not rotate, so P is a translating frame. The object is
/// a rounded convex polygon (box: its rectangle; cylinder: a point dilated by the radius) at pose
/// X_PO = (x, y, theta), origin at the footprint centre.
///
/// Per step: find the contacts (feature pairs within a tolerance; per pusher part the closest
/// pair, or the two ends of a line contact), solve the quasi-static twist by exact case analysis
/// over the contact modes (ellipsoidal limit surface, Coulomb friction), integrate it in SE(2)
/// with the midpoint rule (exact exponential per stage), and project out penetration along the
/// contact normals. Free travel (no contact) is skipped exactly (conservative advancement).
///
/// The footprint type is contact_geometry.hpp's, the twist solver quasi_static_solver.hpp's
/// (both included here); this file holds the stepping.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "geometry/planar.hpp"
#include "geometry/pose2.hpp"
#include "regions/mechanics/contact_geometry.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/pushing_model.hpp"
#include "regions/mechanics/quasi_static_solver.hpp"

namespace pushgrasp::mechanics {

/// Physical parameters of a push.
struct PushParameters {
  double mu = 0;                   ///< pusher-object friction coefficient, finite and >= 0
  double c = 0;                    ///< limit-surface constant m_max / f_max, finite and > 0
  Vec2 cof_offset = Vec2::Zero();  ///< centre of friction in the object frame (in the footprint)

  /// Throws std::invalid_argument naming the field unless mu, c and cof_offset are valid
  /// (SimulatePush also checks that cof_offset lies in the footprint).
  void Validate() const;
};

struct SimulationOptions {
  double step = 1e-4;               ///< push travel per integration step (m), > 0
  double contact_tolerance = 2e-5;  ///< feature pairs closer than this are in contact (m), > 0
  double max_travel = 0.5;          ///< push travel after which the simulation stops (m), >= 0
  bool record_trajectory = true;    ///< keep every step's pose in the result
  /// Adaptive steps (see SimulatePush): up to this long (m) where the twist changes slowly,
  /// never shorter than `step` but where the fixed-step limits apply; 0 (the default) for fixed
  /// steps. 0 or finite and >= step.
  double max_step = 0;
  /// Adaptive steps: the local error estimate a step aims at (m, the largest difference over
  /// the object between the midpoint and trapezoid rules), finite and > 0.
  double step_error = 1e-8;
  /// Stop (max travel) at the first step that starts more than this travel after the first
  /// contact (m), >= 0; a simulation stops at most one step later than that.
  double max_travel_after_contact = std::numeric_limits<double>::infinity();

  /// Throws std::invalid_argument naming the field unless all values are finite and in range.
  void Validate() const;
};

/// An object pose in the pusher frame after a push travel (theta is not wrapped).
struct SimulatedPose {
  double travel = 0;
  double x = 0, y = 0, theta = 0;  ///< the object's pose in the pusher frame

  /// X_PO: the object frame's pose in the pusher frame (geometry::frames::Pusher).
  geometry::Pose2<geometry::frames::Pusher, geometry::frames::Object> X_PO() const { return {x, y, theta}; }
};

enum class PushOutcome {
  kCaptured,   ///< touching the palm, inside the capture strip, moving rigidly with the pusher
  kEscaped,    ///< out of contact and the free motion can never touch the pusher again
  kJammed,     ///< no contact-mode assignment is consistent
  kMaxTravel,  ///< still being pushed (or still ahead of the pusher) at max_travel
};

/// "captured", "escaped", "jammed" or "max travel".
std::string ToString(PushOutcome outcome);

struct SimulationResult {
  PushOutcome outcome = PushOutcome::kMaxTravel;
  /// Travel at capture; +infinity unless captured.
  double capture_travel = std::numeric_limits<double>::infinity();
  /// Travel at the first contact (exact: free travel is skipped analytically); +infinity if the
  /// object was never touched.
  double first_contact_travel = std::numeric_limits<double>::infinity();
  /// The pose where the outcome was decided: at capture, at the jam, at max_travel, or for an
  /// escape where the object lost its last contact (the start pose if it never touched).
  SimulatedPose final_pose;
  /// The start, the first contact, every step and the final pose (if record_trajectory).
  std::vector<SimulatedPose> trajectory;
  int steps = 0;  ///< integration steps taken in contact
};

/// Simulates pushing `footprint` from `start` by `pusher` until it is captured (only if
/// pusher.Captures()), escapes, jams, or the travel reaches start.travel + max_travel. All
/// travels in the result are start.travel plus the push travel.
/// - Capture: a contact with a kPalm part, the footprint inside [capture_x_lo, capture_x_hi]
///   widened by contact_tolerance, and a solved twist equal to the pusher's velocity to 1e-10
///   (an object that only approaches rigid motion asymptotically is not captured: the
///   decision errs on the side of an inner capture region).
/// - A rigid translation with the pusher that is not a capture never changes (the pose is
///   constant in the pusher frame), so it is fast-forwarded to max_travel.
/// - Steps are `step` long, shortened so that a feature pair not yet in contact arrives at half
///   the tolerance at the end of a step, and so that no step turns the object by more than
///   0.02 rad. Each step's modes are tried first from the previous step's (continuity where
///   several mode assignments are consistent), then in SolveQuasiStaticTwist's order.
/// - Adaptive steps (max_step > step): after each step the midpoint rule it took is compared
///   with the trapezoid rule over it (the twists at its start and end, both third order), and
///   the next step is sized for that difference to be step_error (at most doubling, between
///   step and max_step; `step` again after free travel or a lost contact). A step longer than
///   `step` is shortened and retried where its midpoint loses a contact, it turns by more than
///   0.01 rad (a face could turn flush and past it between two steps unseen), or a feature
///   pair that was apart ends it penetrating (cut to where it arrives). A pair closing slowly
///   arrives where fixed steps of `step` would first find it in contact, on average. On box
///   pushes into the hand this takes about 6x fewer steps than fixed 0.1 mm steps, with capture
///   travels within 0.02 mm of theirs for 95% of the pushes (push_simulator_test.cpp).
/// - A face within contact_tolerance of flush counts as flush: a box funnelled onto the palm
///   ends up to about contact_tolerance / face length rad off exactly flush.
/// Throws std::invalid_argument (ContractViolation) for invalid inputs, a pusher with no parts
/// (or more than 64), or a start pose penetrating the pusher by more than contact_tolerance
/// (StartPenetration).
/// Cost: about 0.6 microseconds per fixed step in contact, 1 per adaptive step (no heap
/// allocation in the step loop); free travel costs a few distance evaluations whatever its
/// length.
SimulationResult SimulatePush(const RoundedPolygon& footprint, const SimulatedPose& start,
                              const PusherProfile& pusher, const PushParameters& params,
                              const SimulationOptions& options = {});
/// The same for an ObjectShape (RoundedPolygon::Footprint(shape)).
SimulationResult SimulatePush(const ObjectShape& shape, const SimulatedPose& start, const PusherProfile& pusher,
                              const PushParameters& params, const SimulationOptions& options = {});

/// A pusher part that an object penetrates.
struct PartPenetration {
  std::size_t part = 0;  ///< index into PusherProfile::parts
  double depth = 0;      ///< how deep (m), > the tolerance
};

/// The start check SimulatePush makes: the first part of `pusher` (in order) that `footprint`
/// at `start` (pusher frame; travel ignored) penetrates by more than `tolerance`, or
/// std::nullopt. A part's depth is the deepest of its feature pairs (contact normal gaps) and,
/// for polygons, the cores' separating-axis overlap, plus both roundings. Throws
/// std::invalid_argument (ContractViolation) for an invalid footprint or pusher, a non-finite
/// pose or a negative tolerance. Cost: O(parts x vertices).
std::optional<PartPenetration> StartPenetration(const RoundedPolygon& footprint, const SimulatedPose& start,
                                                const PusherProfile& pusher, double tolerance);

}  // namespace pushgrasp::mechanics
