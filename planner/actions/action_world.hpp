#pragma once
/// The collision world of one action call: the static scene, the other objects' volumes
/// Volume(i, U(i)) (which an action may penetrate: they are reported, so that the planner can move
/// them) and avoidVol (which it must not), for the arm's 3D meshes (robot::CollisionWorld, exact at
/// densely checked configurations) and for 2.5D volumes (the hand's pushing profile, Volume(o, nu):
/// exact polygon tests per height band).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planner/actions/environment.hpp"
#include "regions/workspace_volume.hpp"
#include "robot/collision_world.hpp"

namespace pushgrasp::planner {

/// What a trajectory or a volume meets.
struct Contacts {
  bool static_hit = false;              ///< the static scene (supports, obstacles)
  bool avoid_hit = false;               ///< avoidVol
  std::vector<std::string> penetrated;  ///< other objects' Volume(i, U(i)), in the environment's order
  bool Free() const { return !static_hit && !avoid_hit; }
  /// Adds `other`'s hits and names (keeping the environment's order, no duplicates).
  void Merge(const Contacts& other, const std::vector<ObjectState>& order);
};

/// FindPenetrated(vol, obj) of the paper: the objects other than `acting` whose Volume(i, U(i))
/// meets `volume` (interiors intersect, per height band; exact). In the environment's order.
std::vector<std::string> FindPenetrated(const ActionEnvironment& env, const regions::WorkspaceVolume& volume,
                                        const std::string& acting);

class ActionWorld {
 public:
  /// The world for acting on `acting` (left out: the action moves it) while avoiding `avoid`.
  ActionWorld(const ActionEnvironment& env, const std::string& acting, regions::WorkspaceVolume avoid);

  /// The arm along `waypoints` (straight joint-space segments), checked at the dense
  /// configurations of robot::DenseConfigurations (no point of the arm moves further than
  /// CheckMotion() between two of them).
  Contacts ArmAlong(const std::vector<Eigen::VectorXd>& waypoints) const;
  /// Whether the arm along `waypoints` is clear of the static scene, at the same dense
  /// configurations as ArmAlong. Stops at the first hit and visits the configurations coarse to
  /// fine (ends, middle, quarters, ...), so a path that hits is usually refused after a few
  /// checks: the pushing actions try several IK solutions per candidate and most hit the table.
  bool ArmClearOfStatics(const std::vector<Eigen::VectorXd>& waypoints) const;
  /// Whether a volume within `box` x [z0, z1] may meet avoidVol or another object's volume: false
  /// only when the box misses the bounding box of every one of their polygons over that height
  /// (then VolumeMeets finds nothing). Lets a search skip building a volume it would only test.
  bool MayMeet(const geometry::Box2d& box, double z0, double z1) const;
  /// A 2.5D volume (the hand's profile, Volume(o, nu)).
  Contacts VolumeMeets(const regions::WorkspaceVolume& volume) const;

  /// The dense-check resolution: the environment's max_check_motion, or the thinnest body when
  /// that is thinner.
  double CheckMotion() const { return check_motion_; }
  const regions::WorkspaceVolume& avoid() const { return avoid_; }
  const std::string& acting() const { return acting_; }

 private:
  const ActionEnvironment& env_;
  std::string acting_;
  regions::WorkspaceVolume avoid_;
  robot::CollisionWorld world_;
  std::vector<int> object_of_id_;  ///< world object id -> environment object index, -1: an avoid band
  std::vector<int> all_object_ids_;  ///< 0 .. world objects - 1 (ignored by ArmClearOfStatics)
  struct BoxedBand {
    geometry::Box2d box;
    double z0, z1;
  };
  std::vector<BoxedBand> boxes_;  ///< every polygon of avoidVol and of the other objects' volumes
  double check_motion_ = 0;
};

}  // namespace pushgrasp::planner
