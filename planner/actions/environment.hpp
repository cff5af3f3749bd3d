#pragma once
/// What every action of the library knows (paper, section III): the arm and its hand, the support
/// surfaces, the static scene, and the objects with their uncertainty regions. Nothing here is
/// specific to the shipped WAM: the robot description (chain, tool link, hand file, payload) is
/// all the actions use, so another arm with its own URDF plans the same way.
///
/// Frames: U and nu in the world frame; capture regions in the hand frame (push-grasps) or the
/// sweep frame (sweeps); the arm's tool frame is tied to the hand frame by ToolPoseOfHand.

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/mesh.hpp"
#include "regions/capture_library.hpp"
#include "regions/capture_region.hpp"
#include "regions/goal_region.hpp"
#include "regions/sweep_capture.hpp"
#include "regions/workspace_volume.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/motion_planner.hpp"
#include "robot/srdf_loader.hpp"

namespace pushgrasp::planner {

namespace frames = geometry::frames;

/// Search resolutions and path parameters of the actions (DESIGN.md section 5).
struct ActionOptions {
  int directions = 36;             ///< push directions over the circle (pi/18 apart)
  double lateral_step = 0.01;      ///< m between lateral offsets, over [-a, a]
  double max_push_distance = 0.5;  ///< m: the longest push-grasp or sweep considered
  double back_off_margin = 0.002;  ///< m between the hand and Volume(o, U) at the push's start
  double approach_distance = 0.05; ///< m the hand travels along v before the push starts
  double lift_height = 0.05;       ///< m the grasped object is lifted after a push-grasp
  /// m the hand backs off along -v after a sweep or a placement, at least; a placement backs off
  /// until the fingertips are past the object (RetreatClearingTheObject).
  double retreat_distance = 0.05;
  double nu_step = 0.02;           ///< m of travel between the sampled regions of nu
  double sweep_step = 0.01;        ///< m between the sweep distances tried
  double speed_fraction = 0.5;     ///< of the joints' velocity limits, for tau's times
  /// Dense checks of tau: no point of the arm moves further than this between two checked
  /// configurations (m); the thinnest body of the world is used when it is thinner.
  double max_check_motion = 0.01;
  robot::IkOptions ik;             ///< for the first hand pose of each path
  int ik_attempts = 3;             ///< IK solutions tried per hand roll for a path clear of the static scene
  robot::CartesianPathOptions path;
  robot::GoToOptions go_to;
  /// When set, a search gives up at its first candidate after this time (kTimeLimit), and a
  /// GoTo plans for no longer than what is left: how Reconfigure keeps its time limit.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// An object as the actions see it.
struct ObjectState {
  std::string name;
  mechanics::ObjectShape shape = mechanics::ObjectShape::Cylinder(0.03, 0.1);
  mechanics::PushParameterRanges ranges;         ///< the ranges capture regions hold for
  regions::OuterRegion<frames::World> uncertainty;  ///< U(o), outer bound
  geometry::Vec2 estimate = geometry::Vec2::Zero();  ///< the estimated position (ordering only)
  int support = 0;    ///< index of the support surface it rests on
  double mass = 0.5;  ///< kg
  bool movable = true;
};

/// G = StablePoses(o) - NGR, decided where nu is (CertainlyInGoal), never built whole.
struct GoalSpec {
  std::vector<regions::SupportSurface> supports;  ///< where the object may rest
  regions::WorkspaceVolume ngr;                   ///< negative goal region (outer)
};

/// A static body of the scene in the world frame (support slab, shelf wall).
struct StaticBody {
  std::string name;
  geometry::TriangleMesh mesh;
};

class ActionEnvironment {
 public:
  /// Capture regions come from `captures` (shared: the on-disk cache and the shipped traces,
  /// regions/capture_library.hpp); null: a library of its own in memory only. Throws
  /// std::invalid_argument for an empty support list, an object whose support index is out of
  /// range, or duplicate object names. `disabled_collisions`: the robot description's SRDF pairs.
  ActionEnvironment(robot::Arm arm, mechanics::HandGeometry hand, double payload,
                    std::vector<robot::DisabledCollision> disabled_collisions,
                    std::vector<regions::SupportSurface> supports, std::vector<StaticBody> statics,
                    std::vector<ObjectState> objects, ActionOptions options = {},
                    std::shared_ptr<regions::CaptureLibrary> captures = nullptr);

  const robot::Arm& arm() const { return arm_; }
  const mechanics::HandGeometry& hand() const { return hand_; }
  double payload() const { return payload_; }
  /// The link pairs the self-collision checks skip besides adjacent ones (the robot description's
  /// SRDF). Empty: every other pair is checked. The setter is for tests that compare both.
  const std::vector<robot::DisabledCollision>& disabled_collisions() const { return disabled_collisions_; }
  void SetDisabledCollisions(std::vector<robot::DisabledCollision> pairs) { disabled_collisions_ = std::move(pairs); }
  const std::vector<regions::SupportSurface>& supports() const { return supports_; }
  const std::vector<StaticBody>& statics() const { return statics_; }
  const std::vector<ObjectState>& objects() const { return objects_; }
  const ActionOptions& options() const { return options_; }
  const regions::CaptureLibrary& captures() const { return *captures_; }
  ActionOptions& mutable_options() { return options_; }
  /// Throws std::invalid_argument naming the object if there is none of that name.
  const ObjectState& Object(const std::string& name) const;
  /// The configuration IK starts from: the middle of the joint ranges.
  const Eigen::VectorXd& HomeConfiguration() const { return home_; }

  /// The push-grasp capture regions of `object` at `aperture`, from the capture library
  /// (computed once; safe to call from several threads). Throws std::invalid_argument for an
  /// aperture the object cannot pass.
  const regions::PushGraspCapture& PushGraspCaptureOf(const ObjectState& object, double aperture) const;
  /// The sweep capture regions of `object`, from the capture library (the sweep profile does not
  /// depend on the aperture; the largest is used).
  const regions::SweepCapture& SweepCaptureOf(const ObjectState& object) const;

  /// Volume(o, U(o)) as a 2.5D prism over the object's support (outer), computed once.
  const regions::WorkspaceVolume& UncertaintyVolumeOf(const ObjectState& object) const;

  /// The height of the pushing profile above `support` (world z).
  double PushingHeight(int support) const { return supports_.at(support).z + hand_.pushing_height; }

 private:
  robot::Arm arm_;
  mechanics::HandGeometry hand_;
  double payload_;
  std::vector<robot::DisabledCollision> disabled_collisions_;
  std::vector<regions::SupportSurface> supports_;
  std::vector<StaticBody> statics_;
  std::vector<ObjectState> objects_;
  ActionOptions options_;
  Eigen::VectorXd home_;
  std::shared_ptr<regions::CaptureLibrary> captures_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::unique_ptr<regions::WorkspaceVolume>> volumes_;
};

/// How the hand is rolled about its push direction. The pushing profile is symmetric under
/// x -> -x, so both rolls push alike; the arm may reach one and not the other (a wrist that would
/// dip into the table in one roll clears it in the other).
enum class HandRoll { kToolXUp, kToolXDown };

/// The arm's tool pose (world) for the hand frame X_WH at height z: the tool frame's origin at
/// the hand frame's origin lifted to z, its z axis the push direction (the hand's +y), and its
/// x axis up and y the hand's lateral x (kToolXUp), or x down and y the hand's -x (kToolXDown).
/// This is the convention of the robot description's tool link: the palm's centre, z the palm
/// normal (data/robots/README.md).
Eigen::Isometry3d ToolPoseOfHand(const geometry::Pose2<frames::World, frames::Hand>& X_WH, double z,
                                 HandRoll roll = HandRoll::kToolXUp);

/// The hand frame whose push direction (+y) points at `direction` (rad, world) with its origin
/// at `origin`.
geometry::Pose2<frames::World, frames::Hand> HandFrame(const geometry::Vec2& origin, double direction);

/// How far a PickUp's hand backs off from the object it let go: retreat_distance, and at least
/// the finger length and 2 cm, so that the open fingers no longer reach along the object's sides
/// (the next GoTo starts there, clear of it).
inline double RetreatClearingTheObject(const ActionEnvironment& env) {
  return std::max(env.options().retreat_distance, env.hand().finger_length + 0.02);
}

/// The area Volume(o, R) covers (an outer bound of the union of the footprints of R's poses).
/// Footprints move rigidly with their poses, so the area of X R is X applied to R's: a search may
/// compute it once in the hand frame and move it.
geometry::PolygonSet FootprintAreaOuter(const ObjectState& object, const regions::OuterRegion<frames::World>& poses);

/// Volume(o, R) as a 2.5D prism over the object's support: FootprintVolumeOuter x [z, z + h].
regions::WorkspaceVolume ObjectVolumeOuter(const ObjectState& object, const regions::OuterRegion<frames::World>& poses,
                                           double support_z);

/// nu[last] inside G, decided where nu is: Volume(o, nu_last) lies on one of G's supports whose
/// height is the object's support height, and is disjoint from the NGR over the object's height.
/// Sound: an outer volume on the support and out of the NGR means every pose of the true set is
/// a stable pose outside the NGR (the footprint volume bounds every footprint).
bool CertainlyInGoal(const ObjectState& object, const regions::OuterRegion<frames::World>& nu_last, double support_z,
                     const GoalSpec& goal);
/// CertainlyInGoal for nu[last]'s footprint area (FootprintAreaOuter), already computed.
bool AreaCertainlyInGoal(const ObjectState& object, const geometry::PolygonSet& area, double support_z,
                         const GoalSpec& goal);

}  // namespace pushgrasp::planner
