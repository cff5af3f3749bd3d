#include "robot/arm.hpp"

#include <algorithm>
#include <string>

#include "geometry/errors/contract.hpp"
#include "robot/motion_planner.hpp"

namespace pushgrasp::robot {

Arm::Arm(RobotModel model, KinematicChain chain, const Eigen::Isometry3d& base)
    : model_(std::move(model)), chain_(std::move(chain)), tree_(model_), base_(base) {
  variables_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree_.VariableNames().size()));
  for (std::size_t i = 0; i < tree_.VariableNames().size(); ++i) {
    const Joint* j = model_.FindJoint(tree_.VariableNames()[i]);
    variables_[static_cast<Eigen::Index>(i)] = std::clamp(0.0, j->lower, j->upper);
  }
  for (const std::string& name : chain_.JointNames()) {
    const int index = tree_.VariableIndex(name);
    PUSHGRASP_REQUIRE(index >= 0, "arm: chain joint '" + name + "' is not a joint of the model");
    chain_in_tree_.push_back(index);
  }
  levers_ = LeverArms(model_, chain_);
}

void Arm::SetOtherJoint(const std::string& joint, double value) {
  const int index = tree_.VariableIndex(joint);
  PUSHGRASP_REQUIRE(index >= 0, "arm: '" + joint + "' is not a moving, non-mimic joint of the model");
  PUSHGRASP_REQUIRE(std::find(chain_in_tree_.begin(), chain_in_tree_.end(), index) == chain_in_tree_.end(),
                    "arm: '" + joint + "' is on the chain; pass it in q");
  const Joint* j = model_.FindJoint(joint);
  PUSHGRASP_REQUIRE(value >= j->lower && value <= j->upper,
                    "arm: " + joint + " = " + std::to_string(value) + " is outside its limits");
  variables_[index] = value;
}

std::vector<Eigen::Isometry3d> Arm::LinkPoses(const Eigen::VectorXd& q) const {
  PUSHGRASP_REQUIRE(q.size() == Dof(),
                    "arm: expected " + std::to_string(Dof()) + " joint values, got " + std::to_string(q.size()));
  Eigen::VectorXd v = variables_;
  for (int k = 0; k < Dof(); ++k) v[chain_in_tree_[static_cast<std::size_t>(k)]] = q[k];
  return tree_.LinkPoses(v, base_);
}

Eigen::Isometry3d Arm::ToolPose(const Eigen::VectorXd& q) const {
  const Link* base_link = model_.FindLink(chain_.BaseLink());
  const std::vector<Eigen::Isometry3d> poses = LinkPoses(q);
  return poses[static_cast<std::size_t>(base_link - model_.links.data())] * chain_.ToolPose(q);
}

std::vector<geometry::TriangleMesh> Arm::LinkMeshes() const {
  std::vector<geometry::TriangleMesh> meshes;
  for (const Link& link : model_.links) meshes.push_back(link.collision);
  return meshes;
}

double Arm::MotionBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return levers_.dot((b - a).cwiseAbs());
}

}  // namespace pushgrasp::robot
