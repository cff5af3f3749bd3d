#pragma once
/// GoTo (paper, section III-C): the arm from one configuration to another through free space,
/// planned by robot::PlanGoTo (OMPL RRT-Connect in joint space, exact solutions only), optionally
/// carrying a grasped object.
///
/// What "free" means, as ActionWorld's semantics (action_world.hpp): at every checked
/// configuration the arm's meshes are clear of the static scene and of avoidVol, and no two
/// checked link pairs penetrate (robot::SelfCollision: adjacent links and the robot description's
/// SRDF pairs, ActionEnvironment::disabled_collisions, excepted). The other objects'
/// Volume(i, U(i)) do not make a configuration invalid: the ones the path meets are reported in
/// Action::penetrated, for the planner to move them. Motions are checked at
/// robot::CheckResolution of the (carrying) arm's lever arms, so that no point of the arm, or of
/// the carried object, moves further than CheckMotion() between two checks.
///
/// Carrying: the carried object's volume (its footprint swept over its in-hand pose region,
/// extruded over its height) is a closed prism mesh attached to the tool link, posed with the
/// tool; it is checked against the world like a link, but not against the arm's own links (it
/// sits between the fingers).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "planner/actions/action.hpp"
#include "planner/actions/action_world.hpp"
#include "planner/actions/environment.hpp"
#include "planner/actions/verify.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"
#include "robot/self_collision.hpp"

namespace pushgrasp::planner {

/// An object held in the hand: its poses in the hand frame (the hand frame of the grasp: origin at
/// the palm centre at the pushing height, +y the push direction, z up), e.g. a push-grasp's
/// PushGraspCapture::InHandOuter(). Outer bound.
struct CarriedObject {
  std::string name;                            ///< an object of the environment
  regions::OuterRegion<frames::Hand> in_hand;  ///< its poses in the hand frame (outer)
};

/// X_TH: the grasp's 3D hand frame (x lateral, y the push direction, z up; origin the tool's)
/// in the tool frame of the tool pose X_WT, whichever roll it has (environment.hpp,
/// ToolPoseOfHand): y_H = z_T, z_H = +-x_T (the sign of x_T's world z), x_H = y_H x z_H. Throws
/// std::invalid_argument unless the tool's x axis is within 1e-3 of vertical (X_WT is not a
/// hand pose of the pushing convention).
Eigen::Isometry3d HandInTool(const Eigen::Isometry3d& X_WT);

/// The carried object's volume in the tool frame of X_WT: the footprint swept over the in-hand
/// region (regions::FootprintVolumeOuter, outer), extruded from the object's base
/// (hand.pushing_height below the hand frame's origin) to its top, as the closed mesh
/// geometry::PrismMesh of that prism, mapped by HandInTool(X_WT). Outer bound of the space the
/// object occupies. Throws std::invalid_argument for an unknown object or as HandInTool does.
geometry::TriangleMesh CarriedMeshInTool(const ActionEnvironment& env, const CarriedObject& carried,
                                         const Eigen::Isometry3d& X_WT);

/// env's arm with `carried_in_tool` appended to its tool link's collision mesh (the tool frame
/// is the tool link's), so that LinkMeshes, Levers and MotionBound include it. The joints off
/// the chain take their defaults (as in env's arm built by MakeActionEnvironment).
robot::Arm CarryingArm(const ActionEnvironment& env, const geometry::TriangleMesh& carried_in_tool);

/// What an arm path meets (GoToWorld::Along).
struct PathContacts {
  Contacts world;                  ///< static scene, avoidVol, the other objects' volumes
  std::optional<std::string> self; ///< the first self-colliding pair found ("'a' and 'b'")
  bool Free() const { return world.Free() && !self; }
};

/// The collision world of one GoTo: the static scene, the other objects' Volume(i, U(i))
/// (penetrable, reported), avoidVol (not), the arm (carrying an object or not) and its
/// self-collision check.
class GoToWorld {
 public:
  /// `acting`: the object left out of the world (the carried one; empty: none).
  /// `carried_in_tool`: a closed mesh on the tool link (empty: nothing carried).
  GoToWorld(const ActionEnvironment& env, const std::string& acting, regions::WorkspaceVolume avoid,
            const geometry::TriangleMesh& carried_in_tool = {});

  /// q is valid: the arm (and what it carries) is clear of the static scene and avoidVol, and
  /// free of self-collision. Penetrating other objects' volumes is allowed.
  bool Valid(const Eigen::VectorXd& q) const;
  /// What makes q invalid, for messages: "the static body 'left_wall'", "avoidVol", "self-collision
  /// of 'a' and 'b'" (comma-separated); empty if Valid(q).
  std::string WhatHits(const Eigen::VectorXd& q) const;
  /// Everything the straight joint-space segments between `waypoints` meet, at
  /// robot::DenseConfigurations(arm(), waypoints, CheckMotion()).
  PathContacts Along(const std::vector<Eigen::VectorXd>& waypoints) const;

  /// The max_check_motion of the options, or the thinnest body of the world when thinner (m).
  double CheckMotion() const { return check_motion_; }
  /// robot::CheckResolution(arm().Levers(), CheckMotion()): PlanGoTo's resolution (rad, L2).
  double Resolution() const { return resolution_; }
  const robot::Arm& arm() const { return arm_; }

 private:
  const ActionEnvironment& env_;
  robot::Arm arm_;
  robot::SelfCollision self_;
  robot::CollisionWorld world_;
  std::vector<int> object_of_id_;  ///< world object id -> environment object index, -1: an avoid band
  std::vector<int> penetrable_;    ///< ids of the other objects' bands (ignored by Valid)
  double check_motion_ = 0;
  double resolution_ = 0;
};

/// GoTo(q_start, q_goal, avoidVol), optionally carrying an object (its mesh from the tool pose at
/// q_start: CarriedMeshInTool). On success the action (kind kGoTo, object the carried one or
/// empty, one stage "transit", nu empty) has tau the planned path timed by Timed(), every dense
/// configuration valid (GoToWorld::Valid), and `penetrated` the other objects its dense
/// configurations meet. Failures: kCollidesWithAvoid when the start or the goal is invalid (the
/// reason names what it hits), kNoPath with PlanGoTo's reason otherwise.
/// Throws std::invalid_argument for configurations of the wrong size or outside the joint limits,
/// or an unknown carried object.
ActionResult GoTo(const ActionEnvironment& env, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                  const regions::WorkspaceVolume& avoid, const std::optional<CarriedObject>& carried = std::nullopt);

/// The independent re-check of an arm path: at robot::DenseConfigurations of `waypoints` (step
/// the options' max_check_motion, or the world's thinnest body when thinner) every configuration
/// is within the joint limits, the arm (with `carried_in_tool` on the tool link when non-empty)
/// is clear of the static scene and avoidVol (CollisionWorld::RobotPenetrations, or its
/// brute-force oracle with options.brute_force), and no checked link pair self-collides
/// (SelfCollision::CollidingPairs, or CollidingPairsBruteForce). Problems name the stage label
/// and the dense index.
void VerifyArmPath(const ActionEnvironment& env, const std::vector<Eigen::VectorXd>& waypoints,
                   const regions::WorkspaceVolume& avoid, const geometry::TriangleMesh& carried_in_tool,
                   const VerifyOptions& options, const std::string& label, std::vector<std::string>& problems);

/// VerifyGoTo: tau non-empty, times non-decreasing, the kind kGoTo, and VerifyArmPath on tau
/// (carrying `carried`, its mesh from the tool pose at tau's first configuration).
Verification VerifyGoTo(const ActionEnvironment& env, const Action& action, const regions::WorkspaceVolume& avoid,
                        const std::optional<CarriedObject>& carried = std::nullopt,
                        const VerifyOptions& options = {});

}  // namespace pushgrasp::planner
