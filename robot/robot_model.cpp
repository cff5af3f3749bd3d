#include "robot/robot_model.hpp"

#include <algorithm>

namespace pushgrasp::robot {

std::string ToString(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "unknown";
}

const Link* RobotModel::FindLink(const std::string& link_name) const {
  const auto it = std::find_if(links.begin(), links.end(), [&](const Link& l) { return l.name == link_name; });
  return it == links.end() ? nullptr : &*it;
}

const Joint* RobotModel::FindJoint(const std::string& joint_name) const {
  const auto it = std::find_if(joints.begin(), joints.end(), [&](const Joint& j) { return j.name == joint_name; });
  return it == joints.end() ? nullptr : &*it;
}

const Joint* RobotModel::ParentJoint(const std::string& link) const {
  const auto it = std::find_if(joints.begin(), joints.end(), [&](const Joint& j) { return j.child == link; });
  return it == joints.end() ? nullptr : &*it;
}

}  // namespace pushgrasp::robot
