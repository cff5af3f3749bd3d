#pragma once
/// PickUp (paper, section III-D): push-grasp the object (PushGrasp), lift it (the lift the
/// push-grasp ends with), carry it with a GoTo to a placement inside G on any of G's supports,
/// lower it and let go, and retreat. DirectPickUp is the pick-and-place baseline: the same with
/// DirectGrasp (no push).
///
/// The placement search (documented order, first success returned):
///  1. the grasp: the first push-grasp (direct grasp) the search returns, with G = StablePoses on
///     every support (the object only has to rest stably until it is lifted); the in-hand region
///     is PushGraspCapture::InHandOuter() (direct grasps: U in the hand frame of the grasp);
///  2. candidates: for each support of G, the object's in-hand centre (the middle of the in-hand
///     region's projection) on a grid of `grid_step` over the support's bounding box, times
///     `directions` hand directions spaced evenly from the grasp's (the grasp's first); sorted by
///     |centre - the object's lifted centre| + direction_cost |turn| (nearest first);
///  3. each candidate: the in-hand region moved to the placement hand pose must be certainly in G
///     (CertainlyInGoal; this is nu.back()), and its volume lowered from the carrying height clear
///     of avoidVol (2.5D, ActionWorld::VolumeMeets);
///  4. IK for the pre-place tool pose (the placement hand frame, lift_height + kPlaceClearance
///     above the grasp's height over the support, the grasp's roll, seeded by the lifted
///     configuration), then straight paths "place" (down by lift_height: the object's base ends
///     kPlaceClearance above the support, from where it is let go) and "retreat" (along -v by
///     RetreatClearingTheObject, the hand open): the place stage carrying the object (GoToWorld), the
///     retreat without it (ActionWorld), both clear of the static scene and avoidVol;
///  5. GoTo from the lifted configuration to the pre-place configuration, carrying the object;
///     up to `max_transits` candidates get this far (and up to `max_ik` to step 4) before the
///     search gives up.
/// The action (kind kPickUp) concatenates the grasp's tau (approach, push, lift), the transit,
/// the place and the retreat, with continuous times; nu is the grasp's nu followed by the in-hand
/// region at the placement (world frame); push the grasp's parameters; penetrated the union.

#include <string>

#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"
#include "planner/actions/go_to.hpp"
#include "planner/actions/verify.hpp"

namespace pushgrasp::planner {

/// m the object's base is above its support when the hand lets go: the place stage ends there,
/// so that every checked configuration of the carried object is exactly clear of the support.
inline constexpr double kPlaceClearance = 0.002;

/// The placement search of PickUp (pick_up.hpp's file comment).
struct PlacementSearch {
  double grid_step = 0.04;       ///< m between candidate object centres
  int directions = 8;            ///< hand directions tried per centre
  double direction_cost = 0.1;   ///< m per rad of turn, in the nearest-first order
  int max_ik = 200;              ///< candidates whose place path is solved before giving up
  int max_transits = 3;          ///< candidates planned with GoTo before giving up
  void Validate() const;         ///< throws std::invalid_argument naming the field
};

/// PickUp(o, G, avoidVol). Failures: kNotLiftable (heavier than the payload or not movable),
/// the grasp's (its status and reason, prefixed), kNotInGoal
/// (no candidate's in-hand region is certainly in G), kNoIk (no placement reachable),
/// kCollidesWithAvoid or kNoPath (the last candidate's). Throws std::invalid_argument for an
/// unknown object or bad search options.
ActionResult PickUp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                    const regions::WorkspaceVolume& avoid, const PlacementSearch& search = {});

/// The pick-and-place baseline: PickUp with DirectGrasp instead of PushGrasp.
ActionResult DirectPickUp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const PlacementSearch& search = {});

/// The independent re-check of a pick-up: the grasp part (the stages before "transit") through
/// VerifyAction as a push-grasp with G = StablePoses; the in-hand region re-derived (its own
/// PushGraspCapture, or U in the recorded hand frame for direct grasps), moved to the hand frame
/// read off the tool pose at the place stage's start, lies inside G (GoalRegionInner,
/// CertainlyInside); the transit and place stages, carrying the object (its mesh from the tool
/// pose at the transit's start), and the retreat without it, pass VerifyArmPath; nu.back() is
/// inside G too.
Verification VerifyPickUp(const ActionEnvironment& env, const Action& action, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const VerifyOptions& options = {});

}  // namespace pushgrasp::planner
