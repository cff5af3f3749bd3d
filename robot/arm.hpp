#pragma once
/// The arm as the planner moves it: a robot model, its arm chain, where its base stands in the
/// world, and the values of the joints that are not on the chain (the fingers), so that a chain
/// configuration q gives every link's world pose. Also how far q may step before any point of the
/// arm moves more than a given distance (collision-check and swept-volume resolution).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "robot/kinematics.hpp"
#include "robot/robot_model.hpp"

namespace pushgrasp::robot {

class Arm {
 public:
  /// Joints off the chain start at 0 clamped into their limits. Throws std::invalid_argument as
  /// TreeKinematics does, or if `chain` names links `model` does not have.
  Arm(RobotModel model, KinematicChain chain, const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

  const RobotModel& model() const { return model_; }
  const KinematicChain& chain() const { return chain_; }
  const Eigen::Isometry3d& base() const { return base_; }
  int Dof() const { return chain_.Dof(); }

  /// Sets a joint that is not on the chain (e.g. a finger). Throws std::invalid_argument for an
  /// unknown joint, a chain joint, a mimic joint, or a value outside its limits.
  void SetOtherJoint(const std::string& joint, double value);

  /// Every link's world pose (model().links order) at chain configuration q.
  std::vector<Eigen::Isometry3d> LinkPoses(const Eigen::VectorXd& q) const;
  /// The tool frame in the world.
  Eigen::Isometry3d ToolPose(const Eigen::VectorXd& q) const;
  /// The link meshes in their link frames (model().links order), for CollisionWorld::SetRobot.
  std::vector<geometry::TriangleMesh> LinkMeshes() const;

  /// LeverArms(model, chain): a chain change dq moves no point of the arm further than
  /// sum_i lever_i |dq_i|.
  const Eigen::VectorXd& Levers() const { return levers_; }
  /// How far (in sum_i lever_i |dq_i|) the straight joint-space motion from a to b can move a
  /// point of the arm (m).
  double MotionBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

 private:
  RobotModel model_;
  KinematicChain chain_;
  TreeKinematics tree_;
  Eigen::Isometry3d base_;
  Eigen::VectorXd variables_;  ///< the tree's variables; chain entries overwritten per query
  std::vector<int> chain_in_tree_;
  Eigen::VectorXd levers_;
};

}  // namespace pushgrasp::robot
