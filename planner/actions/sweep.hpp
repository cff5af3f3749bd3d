#pragma once
/// Sweep (paper, section III-B): push the object with the outer side of the hand, from the
/// fingertip to the end of the wrist (HandGeometry::SweepProfile), so that it ends inside G.
/// Sweeps move objects too large to grasp, and need no minimum distance: the sweep capture region
/// only guarantees that every pose of U is touched within d and stays in front of the sweeping
/// surface, and the search takes the shortest d whose nu[last] lies inside G.
///
/// The search, in order:
///  1. directions v as for push-grasps (fewest other objects met first);
///  2. lateral offsets of the object's estimate along the flat front of the sweeping surface,
///     from its middle outwards every lateral_step;
///  3. the sweep frame backed off along -v until the surface clears Volume(o, U);
///  4. U expressed exactly in the sweep frame; distances d = sweep_step, 2 sweep_step, ... up to
///     the longest sweep (max_push_distance, and for boxes the tracing's
///     max_travel_after_contact): the shortest d with U inside the sweep capture region (by
///     bisection: the regions nest in d), then from it upwards the first d whose nu[last]
///     (SweepCapture::UncertaintyDuring) is inside G. nu's touched part is the same band in the
///     moving sweep frame at every travel, so its footprints (SweepCapture::TouchedFootprintOuter,
///     kept for boxes) are moved, not rebuilt, for each goal test and each sample of nu;
///  5. the arm (approach, sweep, retreat by retreat_distance, lift) clear of the static scene,
///     the hand's profile swept over the approach and the sweep (the retreat goes back over the
///     sweep), and Volume(o, nu) against avoidVol.

#include <string>

#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"

namespace pushgrasp::planner {

/// Sweep(o, G, avoidVol). Throws std::invalid_argument for an unknown object.
ActionResult Sweep(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                   const regions::WorkspaceVolume& avoid);

/// X_HS: the sweep frame in the hand frame at `aperture` (HandGeometry::SweepProfile): its origin
/// where the hand's outer side meets the palm line, +y along the hand's +x.
geometry::Pose2<frames::Hand, frames::Sweep> SweepFrameInHand(const mechanics::HandGeometry& hand, double aperture);

/// nu along a sweep of distance d from the sweep frame X_WS in the world, `steps` + 1 samples:
/// outer bounds (SweepCapture::UncertaintyDuring moved with the sweep frame), for a U inside the
/// sweep capture region.
std::vector<regions::PosesAfterTravel<frames::World>> SweepUncertainty(
    const regions::SweepCapture& capture, const regions::OuterRegion<frames::World>& uncertainty,
    const geometry::Pose2<frames::World, frames::Sweep>& X_WS, double distance, int steps);

}  // namespace pushgrasp::planner
