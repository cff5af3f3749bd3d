#include "robot/motion_planner.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>

#include "geometry/errors/contract.hpp"
#include "robot/internal/text.hpp"

namespace pushgrasp::robot {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using internal::Printf;

namespace {

/// "(0.1, -0.25, 2)": a configuration in a failure reason.
std::string ToText(const Eigen::VectorXd& q) {
  std::string text = "(";
  for (Eigen::Index k = 0; k < q.size(); ++k) text += Printf(k == 0 ? "%.6g" : ", %.6g", q[k]);
  return text + ")";
}

/// OMPL's global generator is seeded once, before the first planner exists; our own sampler
/// and neighbour search make each plan independent of it anyway.
void PrepareOmpl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::RNG::setSeed(20261212);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

/// Uniform samples from our own seeded generator (OMPL's samplers draw from its global one).
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), rng_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = space->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < b.low.size(); ++k) values[k] = std::uniform_real_distribution<double>(b.low[k], b.high[k])(rng_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = space->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* centre = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < b.low.size(); ++k) {
      const double lo = std::max(b.low[k], centre[k] - distance), hi = std::min(b.high[k], centre[k] + distance);
      values[k] = std::uniform_real_distribution<double>(lo, hi)(rng_);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    sampleUniformNear(state, mean, 2 * stddev);
  }

 private:
  std::mt19937_64 rng_;
};

Eigen::VectorXd ToVector(const ob::State* state, int dof) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(values, dof);
}

/// Greedy shortcutting: from each kept waypoint, jump to the farthest later one that a valid
/// straight motion reaches.
std::vector<Eigen::VectorXd> Shortcut(const std::vector<Eigen::VectorXd>& path, const StateValidity& valid,
                                      double resolution) {
  if (path.size() <= 2) return path;
  std::vector<Eigen::VectorXd> out = {path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !MotionIsValid(path[i], path[j], valid, resolution)) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

void GoToOptions::Validate() const {
  PUSHGRASP_REQUIRE(std::isfinite(time_limit) && time_limit > 0, "goto: time_limit must be > 0");
  PUSHGRASP_REQUIRE(std::isfinite(resolution) && resolution > 0, "goto: resolution must be > 0");
  PUSHGRASP_REQUIRE(std::isfinite(range) && range >= 0, "goto: range must be >= 0");
  PUSHGRASP_REQUIRE(std::isfinite(start_escape_radius) && start_escape_radius >= 0, "goto: start_escape_radius must be >= 0");
}

std::string ToString(GoToStatus status) {
  switch (status) {
    case GoToStatus::kSucceeded:
      return "succeeded";
    case GoToStatus::kInvalidStart:
      return "invalid start";
    case GoToStatus::kInvalidGoal:
      return "invalid goal";
    case GoToStatus::kNoPath:
      return "no path";
    case GoToStatus::kTimedOut:
      return "timed out";
  }
  return "unknown";
}

bool MotionIsValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const StateValidity& valid, double resolution) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  for (int k = 0; k <= steps; ++k) {
    if (!valid(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

GoToResult PlanGoTo(const GoToRequest& request, const GoToOptions& options) {
  options.Validate();
  const auto dof = request.start.size();
  PUSHGRASP_REQUIRE(dof > 0 && request.goal.size() == dof && request.lower.size() == dof && request.upper.size() == dof,
          "goto: start, goal and limits must have the same size");
  PUSHGRASP_REQUIRE(request.lower.allFinite() && request.upper.allFinite() && (request.lower.array() < request.upper.array()).all(),
          "goto: limits must be finite with lower < upper");
  for (const Eigen::VectorXd* q : {&request.start, &request.goal}) {
    PUSHGRASP_REQUIRE((q->array() >= request.lower.array()).all() && (q->array() <= request.upper.array()).all(),
            std::string("goto: the ") + (q == &request.start ? "start" : "goal") + " is outside the joint limits");
  }
  PUSHGRASP_REQUIRE(static_cast<bool>(request.valid), "goto: a validity function is needed");
  const auto t0 = std::chrono::steady_clock::now();
  GoToResult result;
  auto finish = [&](GoToStatus status, std::string reason) {
    if (status != GoToStatus::kSucceeded) result.Fail(status, std::move(reason));
    result.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };

  // The validity used everywhere: relaxed near a start in contact.
  bool escape = false;
  if (!request.valid(request.start)) {
    if (!request.valid_near_start || !request.valid_near_start(request.start)) {
      return finish(GoToStatus::kInvalidStart, "the start configuration " + ToText(request.start) + " is in collision" +
                                                   (request.valid_near_start ? ", also when contacts are ignored" : ""));
    }
    escape = true;
  }
  const StateValidity valid = [&](const Eigen::VectorXd& q) {
    ++result.states_checked;
    if (escape && (q - request.start).norm() <= options.start_escape_radius) return request.valid_near_start(q);
    return request.valid(q);
  };
  if (!valid(request.goal)) {
    return finish(GoToStatus::kInvalidGoal, "the goal configuration " + ToText(request.goal) + " is in collision");
  }
  if (MotionIsValid(request.start, request.goal, valid, options.resolution)) {
    result.path = {request.start, request.goal};
    return finish(GoToStatus::kSucceeded, "");
  }

  PrepareOmpl();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  for (Eigen::Index k = 0; k < dof; ++k) {
    bounds.setLow(static_cast<unsigned>(k), request.lower[k]);
    bounds.setHigh(static_cast<unsigned>(k), request.upper[k]);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  og::SimpleSetup setup(space);
  const int n = static_cast<int>(dof);
  setup.setStateValidityChecker([&](const ob::State* state) { return valid(ToVector(state, n)); });
  // OMPL's discrete motion check steps at this fraction of the space's extent.
  setup.getSpaceInformation()->setStateValidityCheckingResolution(options.resolution / space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  for (int k = 0; k < n; ++k) {
    start[static_cast<unsigned>(k)] = request.start[k];
    goal[static_cast<unsigned>(k)] = request.goal[k];
  }
  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(setup.getSpaceInformation());
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  if (options.range > 0) planner->setRange(options.range);
  setup.setPlanner(planner);
  const ob::PlannerStatus status = setup.solve(options.time_limit);
  if (status == ob::PlannerStatus::TIMEOUT) {
    return finish(GoToStatus::kTimedOut,
                  Printf("RRT-Connect's start tree did not grow within the time limit of %.3g s (%d states checked)",
                         options.time_limit, result.states_checked));
  }
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    const double closest = setup.getProblemDefinition()->getSolutionDifference();
    return finish(GoToStatus::kNoPath,
                  Printf("RRT-Connect found no exact path within %.3g s (%d states checked, OMPL: %s)", options.time_limit,
                         result.states_checked, status.asString().c_str()) +
                      (closest >= 0 ? Printf("; its start tree came within %.3g rad of the goal", closest) : ""));
  }
  const og::PathGeometric& found = setup.getSolutionPath();
  for (std::size_t k = 0; k < found.getStateCount(); ++k) result.path.push_back(ToVector(found.getState(k), n));
  if (options.simplify) result.path = Shortcut(result.path, valid, options.resolution);
  result.planned = true;
  return finish(GoToStatus::kSucceeded, "");
}

Eigen::VectorXd LeverArms(const RobotModel& model, const KinematicChain& chain) {
  std::multimap<std::string, const Joint*> children;  // link -> joints below it
  for (const Joint& j : model.joints) children.emplace(j.parent, &j);
  auto farthest_vertex = [&](const std::string& link) {
    double r = 0;
    if (const Link* l = model.FindLink(link)) {
      for (const Vec3& v : l->collision.vertices) r = std::max(r, v.norm());
    }
    return r;
  };
  // The largest distance from the frame of `link` (reached after `so_far` metres) to any point
  // of it or below it.
  std::function<double(const std::string&, double)> reach = [&](const std::string& link, double so_far) {
    double best = so_far + farthest_vertex(link);
    const auto [lo, hi] = children.equal_range(link);
    for (auto it = lo; it != hi; ++it) {
      const Joint& j = *it->second;
      double step = j.origin.translation().norm();
      if (j.type == JointType::kPrismatic) step += std::max(std::abs(j.lower), std::abs(j.upper));
      best = std::max(best, reach(j.child, so_far + step));
    }
    return best;
  };
  Eigen::VectorXd levers(chain.Dof());
  for (int k = 0; k < chain.Dof(); ++k) {
    const Joint* j = model.FindJoint(chain.JointNames()[static_cast<std::size_t>(k)]);
    levers[k] = j->type == JointType::kPrismatic ? 1.0 : reach(j->child, 0.0);
  }
  return levers;
}

double CheckResolution(const Eigen::VectorXd& lever_arms, double max_motion) {
  PUSHGRASP_REQUIRE(std::isfinite(max_motion) && max_motion > 0, "check resolution: max_motion must be > 0");
  PUSHGRASP_REQUIRE(lever_arms.allFinite() && lever_arms.norm() > 0, "check resolution: lever arms must be finite, not all 0");
  return max_motion / lever_arms.norm();
}

}  // namespace pushgrasp::robot
