#pragma once
/// Push-grasp (paper, section III-A): push the object with the hand along a straight line until
/// every pose of its uncertainty region U is funnelled between the fingers, then close and lift.
///
/// The search, in order (DESIGN.md section 5):
///  1. directions v: `directions` over the circle, ordered by how many other objects the hand's
///     pushing profile meets when rotated about the object (a heuristic on bounding discs: the
///     order only decides what is tried first; every decision below is exact);
///  2. the hand's apertures the object fits, largest first (the widest capture region);
///  3. lateral offsets in [-a, a] every lateral_step, nearest the object's estimate first;
///  4. the hand backed off along -v until its profile clears Volume(o, U) (by back_off_margin);
///  5. U expressed exactly in the hand frame and the smallest push distance d with U inside
///     C(a, d) (PushGraspCapture::MinimumDistance: exact containment on the traced or closed-form
///     capture line, not a scan over d);
///  6. nu along the push (PushGraspCapture::UncertaintyDuringPush in the moving hand frame, moved
///     to the world) and its last region inside G (CertainlyInGoal);
///  7. IK for the approach pose and straight Cartesian paths: approach (approach_distance along
///     v), push (d along v), lift (lift_height up);
///  8. the arm's meshes along tau, the hand's pushing profile swept over the push and Volume(o, nu)
///     against avoidVol and the static scene.
/// The first candidate passing every test is returned.

#include <string>
#include <vector>

#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"

namespace pushgrasp::planner {

/// Push-grasp(o, G, avoidVol). Throws std::invalid_argument for an unknown object.
ActionResult PushGrasp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                       const regions::WorkspaceVolume& avoid);

/// The direct grasp of the pick-and-place baseline (no push): the same search, but the hand is
/// placed with the object's estimate at the middle depth of the direct-grasp region
/// (regions::DirectGraspRegionInner), U must lie inside that region, and the hand approaches
/// along v from where it clears Volume(o, U) to that pose, closes and lifts. The action's kind is
/// kPushGrasp with push distance 0 and no "push" stage; nu is U throughout.
ActionResult DirectGrasp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                         const regions::WorkspaceVolume& avoid);

/// The hand's pushing profile at `aperture` as outer convex pieces in the hand frame (palm,
/// fingers: each rounded segment's circumscribed hull).
std::vector<geometry::PolygonSet> PushGraspProfilePiecesOuter(const mechanics::HandGeometry& hand, double aperture);
/// Their union.
geometry::PolygonSet PushGraspProfileOuter(const mechanics::HandGeometry& hand, double aperture);

/// Convex pieces given in a frame F, swept along F's +y over [from, to] (m of travel) and placed
/// in the world by X_WF, as a 2.5D volume over [z0, z1]: an outer bound of the swept area (each
/// piece's sweep is the hull of its two ends, exact for convex pieces).
regions::WorkspaceVolume SweptAlongYOuter(const std::vector<geometry::PolygonSet>& convex_pieces_in_frame,
                                          const geometry::RigidTransform2& X_WF, double from, double to, double z0,
                                          double z1);

/// The hand's profile pieces swept from the hand frame X_WH along its +y over [from, to].
inline regions::WorkspaceVolume SweptProfileOuter(const std::vector<geometry::PolygonSet>& pieces_in_hand,
                                                  const geometry::Pose2<frames::World, frames::Hand>& X_WH,
                                                  double from, double to, double z0, double z1) {
  return SweptAlongYOuter(pieces_in_hand, X_WH.ToExact(), from, to, z0, z1);
}

}  // namespace pushgrasp::planner
