#include "planner/actions/action.hpp"

namespace pushgrasp::planner {

std::string ToString(ActionKind kind) {
  switch (kind) {
    case ActionKind::kPushGrasp: return "push-grasp";
    case ActionKind::kSweep: return "sweep";
    case ActionKind::kGoTo: return "goto";
    case ActionKind::kPickUp: return "pickup";
  }
  return "unknown";
}

std::string ToString(ActionStatus status) {
  switch (status) {
    case ActionStatus::kSucceeded: return "succeeded";
    case ActionStatus::kNoAperture: return "no aperture fits";
    case ActionStatus::kNotLiftable: return "not liftable";
    case ActionStatus::kNotCapturable: return "not capturable";
    case ActionStatus::kNotInGoal: return "not in the goal region";
    case ActionStatus::kNoIk: return "no IK";
    case ActionStatus::kCollidesWithAvoid: return "collides with avoidVol";
    case ActionStatus::kNoPath: return "no path";
    case ActionStatus::kTimeLimit: return "time limit reached";
  }
  return "unknown";
}

}  // namespace pushgrasp::planner
