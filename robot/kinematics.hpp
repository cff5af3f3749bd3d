#pragma once
/// Forward kinematics over a RobotModel: every link's pose for the whole tree (collision
/// queries), and serial chains from a base link to a tool link with their geometric Jacobians
/// (inverse kinematics, Cartesian paths).
///
/// A joint moves its child by child = parent * origin * motion(axis, q): a rotation by q about
/// the axis (revolute, continuous) or a translation by q along it (prismatic). Mimic joints are
/// not variables: q = multiplier * q_followed + offset.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"

namespace pushgrasp::robot {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// The pose a joint adds after its origin, for position q.
Eigen::Isometry3d JointMotion(const Joint& joint, double q);

/// Forward kinematics of every link. The variables are the moving joints that are not mimic
/// joints, in the model's joint order.
class TreeKinematics {
 public:
  /// Throws std::invalid_argument if a joint names a link that does not exist, a link has two
  /// parents, or a mimic joint follows a joint that does not move.
  explicit TreeKinematics(const RobotModel& model);

  const std::vector<std::string>& VariableNames() const { return variable_names_; }
  /// The variable's index, or -1 if `joint` is not a variable.
  int VariableIndex(const std::string& joint) const;

  /// Pose of every link of the model (model.links order) in the world, the root link at `base`.
  /// Throws std::invalid_argument unless variables.size() == VariableNames().size().
  std::vector<Eigen::Isometry3d> LinkPoses(const Eigen::VectorXd& variables,
                                           const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity()) const;

 private:
  struct Step {
    int joint;        ///< index into joints_
    int parent_link;  ///< index into model.links
    int child_link;
    int variable;     ///< -1: fixed
    double multiplier, offset;
  };
  std::vector<Joint> joints_;
  std::vector<Step> steps_;  ///< parents before children
  std::size_t links_ = 0;
  int root_ = 0;
  std::vector<std::string> variable_names_;
};

/// The serial chain of joints from `base_link` down to `tool_link`.
class KinematicChain {
 public:
  /// Throws std::invalid_argument naming the links if either does not exist, tool_link is not
  /// below base_link, or a mimic joint on the chain follows a joint that is not on it.
  KinematicChain(const RobotModel& model, const std::string& base_link, const std::string& tool_link);

  int Dof() const { return static_cast<int>(names_.size()); }
  /// The chain's variables (moving, non-mimic joints), base to tool.
  const std::vector<std::string>& JointNames() const { return names_; }
  const Eigen::VectorXd& Lower() const { return lower_; }
  const Eigen::VectorXd& Upper() const { return upper_; }
  /// rad/s or m/s (0 where the URDF gives none).
  const Eigen::VectorXd& MaxVelocity() const { return max_velocity_; }
  const std::string& BaseLink() const { return base_; }
  const std::string& ToolLink() const { return tool_; }

  /// q within [Lower, Upper] componentwise.
  bool WithinLimits(const Eigen::VectorXd& q) const;
  /// The tool frame in the base link's frame. Throws std::invalid_argument for a q of the
  /// wrong size.
  Eigen::Isometry3d ToolPose(const Eigen::VectorXd& q) const;
  /// The geometric Jacobian at q: rows 0-2 the tool origin's linear velocity, rows 3-5 the
  /// angular velocity, both in the base frame, per unit joint velocity.
  Matrix6Xd Jacobian(const Eigen::VectorXd& q) const;

 private:
  struct Step {
    Joint joint;
    int variable;  ///< -1: fixed
    double multiplier, offset;
  };
  std::string base_, tool_;
  std::vector<Step> steps_;  ///< base to tool
  std::vector<std::string> names_;
  Eigen::VectorXd lower_, upper_, max_velocity_;
};

}  // namespace pushgrasp::robot
