#include "robot/kinematics.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::robot {

namespace {

}  // namespace

Eigen::Isometry3d JointMotion(const Joint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      motion.translation() = q * joint.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return motion;
}

TreeKinematics::TreeKinematics(const RobotModel& model) : joints_(model.joints), links_(model.links.size()) {
  std::map<std::string, int> link_index;
  for (std::size_t i = 0; i < model.links.size(); ++i) link_index[model.links[i].name] = static_cast<int>(i);
  PUSHGRASP_REQUIRE(link_index.count(model.root_link) == 1, "kinematics: the root link '" + model.root_link + "' does not exist");
  root_ = link_index.at(model.root_link);
  std::map<std::string, int> variable_of;
  for (const Joint& j : joints_) {
    PUSHGRASP_REQUIRE(link_index.count(j.parent) && link_index.count(j.child),
            "kinematics: joint '" + j.name + "' connects links that do not exist");
    if (j.IsMoving() && !j.mimic) {
      variable_of[j.name] = static_cast<int>(variable_names_.size());
      variable_names_.push_back(j.name);
    }
  }
  // Order the joints parents first (breadth-first from the root).
  std::vector<int> parent_count(links_, 0);
  for (const Joint& j : joints_) ++parent_count[static_cast<std::size_t>(link_index.at(j.child))];
  for (std::size_t i = 0; i < links_; ++i) {
    PUSHGRASP_REQUIRE(parent_count[i] <= 1, "kinematics: link '" + model.links[i].name + "' has more than one parent joint");
  }
  std::vector<int> frontier = {root_};
  while (!frontier.empty()) {
    std::vector<int> next;
    for (const int link : frontier) {
      for (std::size_t k = 0; k < joints_.size(); ++k) {
        const Joint& j = joints_[k];
        if (link_index.at(j.parent) != link) continue;
        Step step{static_cast<int>(k), link, link_index.at(j.child), -1, 1, 0};
        if (j.IsMoving()) {
          const std::string& driver = j.mimic ? j.mimic->joint : j.name;
          PUSHGRASP_REQUIRE(variable_of.count(driver) == 1, "kinematics: joint '" + j.name + "' follows '" + driver +
                                                      "', which is not a moving joint");
          step.variable = variable_of.at(driver);
          if (j.mimic) {
            step.multiplier = j.mimic->multiplier;
            step.offset = j.mimic->offset;
          }
        }
        steps_.push_back(step);
        next.push_back(step.child_link);
      }
    }
    frontier = std::move(next);
  }
}

int TreeKinematics::VariableIndex(const std::string& joint) const {
  const auto it = std::find(variable_names_.begin(), variable_names_.end(), joint);
  return it == variable_names_.end() ? -1 : static_cast<int>(it - variable_names_.begin());
}

std::vector<Eigen::Isometry3d> TreeKinematics::LinkPoses(const Eigen::VectorXd& variables,
                                                         const Eigen::Isometry3d& base) const {
  PUSHGRASP_REQUIRE(variables.size() == static_cast<Eigen::Index>(variable_names_.size()),
          "kinematics: expected " + std::to_string(variable_names_.size()) + " joint values, got " +
              std::to_string(variables.size()));
  std::vector<Eigen::Isometry3d> poses(links_, base);
  for (const Step& s : steps_) {
    const Joint& j = joints_[static_cast<std::size_t>(s.joint)];
    const double q = s.variable < 0 ? 0.0 : s.multiplier * variables[s.variable] + s.offset;
    poses[static_cast<std::size_t>(s.child_link)] = poses[static_cast<std::size_t>(s.parent_link)] * j.origin * JointMotion(j, q);
  }
  return poses;
}

KinematicChain::KinematicChain(const RobotModel& model, const std::string& base_link, const std::string& tool_link)
    : base_(base_link), tool_(tool_link) {
  PUSHGRASP_REQUIRE(model.FindLink(base_link) != nullptr, "chain: base link '" + base_link + "' does not exist");
  PUSHGRASP_REQUIRE(model.FindLink(tool_link) != nullptr, "chain: tool link '" + tool_link + "' does not exist");
  // Walk up from the tool to the base.
  std::vector<const Joint*> path;
  std::string link = tool_link;
  while (link != base_link) {
    const Joint* parent = model.ParentJoint(link);
    PUSHGRASP_REQUIRE(parent != nullptr, "chain: tool link '" + tool_link + "' is not below base link '" + base_link + "'");
    PUSHGRASP_REQUIRE(path.size() <= model.joints.size(), "chain: the joints form a cycle");
    path.push_back(parent);
    link = parent->parent;
  }
  std::reverse(path.begin(), path.end());
  std::map<std::string, int> variable_of;
  for (const Joint* j : path) {
    if (j->IsMoving() && !j->mimic) {
      variable_of[j->name] = static_cast<int>(names_.size());
      names_.push_back(j->name);
    }
  }
  const auto dof = static_cast<Eigen::Index>(names_.size());
  lower_.resize(dof);
  upper_.resize(dof);
  max_velocity_.resize(dof);
  for (const Joint* j : path) {
    Step step{*j, -1, 1, 0};
    if (j->IsMoving()) {
      const std::string& driver = j->mimic ? j->mimic->joint : j->name;
      PUSHGRASP_REQUIRE(variable_of.count(driver) == 1,
              "chain: joint '" + j->name + "' mimics '" + driver + "', which is not on the chain from '" + base_link +
                  "' to '" + tool_link + "'");
      step.variable = variable_of.at(driver);
      if (j->mimic) {
        step.multiplier = j->mimic->multiplier;
        step.offset = j->mimic->offset;
      } else {
        lower_[step.variable] = j->lower;
        upper_[step.variable] = j->upper;
        max_velocity_[step.variable] = j->max_velocity;
      }
    }
    steps_.push_back(std::move(step));
  }
}

bool KinematicChain::WithinLimits(const Eigen::VectorXd& q) const {
  return q.size() == lower_.size() && (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
}

Eigen::Isometry3d KinematicChain::ToolPose(const Eigen::VectorXd& q) const {
  PUSHGRASP_REQUIRE(q.size() == Dof(), "chain: expected " + std::to_string(Dof()) + " joint values, got " + std::to_string(q.size()));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (const Step& s : steps_) {
    pose = pose * s.joint.origin * JointMotion(s.joint, s.variable < 0 ? 0.0 : s.multiplier * q[s.variable] + s.offset);
  }
  return pose;
}

Matrix6Xd KinematicChain::Jacobian(const Eigen::VectorXd& q) const {
  PUSHGRASP_REQUIRE(q.size() == Dof(), "chain: expected " + std::to_string(Dof()) + " joint values, got " + std::to_string(q.size()));
  // Joint frames and axes in the base frame, then each joint's contribution at the tool origin.
  std::vector<std::pair<Vec3, Vec3>> axes;  // (point on axis, unit axis)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (const Step& s : steps_) {
    const Eigen::Isometry3d frame = pose * s.joint.origin;
    axes.emplace_back(frame.translation(), frame.linear() * s.joint.axis);
    pose = frame * JointMotion(s.joint, s.variable < 0 ? 0.0 : s.multiplier * q[s.variable] + s.offset);
  }
  const Vec3 tool = pose.translation();
  Matrix6Xd jacobian = Matrix6Xd::Zero(6, Dof());
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const Step& s = steps_[k];
    if (s.variable < 0) continue;
    const auto& [point, axis] = axes[k];
    Eigen::Matrix<double, 6, 1> column;
    if (s.joint.type == JointType::kPrismatic) {
      column << axis, Vec3::Zero();
    } else {
      column << axis.cross(tool - point), axis;
    }
    jacobian.col(s.variable) += s.multiplier * column;
  }
  return jacobian;
}

}  // namespace pushgrasp::robot
