#pragma once
/// Volume(robot, tau) of the paper as a 2.5D workspace volume: where the arm may be at some time
/// of a trajectory, within the heights where objects stand. Reconfigure adds it to the negative
/// goal region (paper, Algorithm 1, line 9): objects moved earlier in execution must stay out
/// of the way of a later action's arm.
///
/// Outer bound, from the arm's lever bound (robot::Arm::MotionBound): along the straight
/// joint-space motion between two configurations of tau no point of the arm travels further
/// than L = sum_i lever_i |dq_i|, so at every intermediate time it lies within L / 2 of where it
/// was at one end or the other. Long steps are cut into parts of at most step_motion first.
/// Configurations are grouped into windows of consecutive ones
/// whose motion bounds sum to at most ArmVolumeOptions::window_motion; per window and link, the
/// convex hull of the link mesh's vertices at every configuration of the window (exact, in xy),
/// dilated by half the window's largest step bound (circumscribed polygon), over the vertices'
/// height range widened by the same, is one prism. Heights are clipped to [z_lo, z_hi] and
/// rounded outwards to multiples of z_step, so that the union has few height bands.
///
/// Cost: the union dominates. The WAM turning and bending over a table (150 configurations after
/// cutting, 174 prisms between 0.7 and 1.4 m): about 0.6 s under load, 2 s with 32-gon
/// dilations and 3.5 s with 1 cm bands (arm_volume_test.cpp).

#include <vector>

#include "planner/actions/action.hpp"
#include "regions/workspace_volume.hpp"
#include "robot/arm.hpp"

namespace pushgrasp::planner {

struct ArmVolumeOptions {
  /// Steps of tau whose motion bound exceeds this (m) are cut into equal parts first, so that
  /// the dilation of each hull (half a part's bound) stays at most half of it.
  double step_motion = 0.01;
  /// Consecutive configurations whose motion bounds sum to at most this (m) share one hull per
  /// link (a straight push is one hull of the hand however long; a transit is cut every 5 cm).
  double window_motion = 0.05;
  /// Band ends are rounded outwards to multiples of this (m).
  double z_step = 0.02;
};

/// Outer bound on the space the arm sweeps along `trajectory` (chain configurations, linear in
/// joint space between them), between heights z_lo < z_hi. Empty for an empty trajectory.
/// Throws std::invalid_argument for non-finite or reversed heights, bad options, or
/// configurations of the wrong size.
regions::WorkspaceVolume ArmVolumeOuter(const robot::Arm& arm, const std::vector<TimedConfiguration>& trajectory,
                                        double z_lo, double z_hi, const ArmVolumeOptions& options = {});

}  // namespace pushgrasp::planner
