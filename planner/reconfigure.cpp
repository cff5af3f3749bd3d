#include "planner/reconfigure.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "planner/actions/arm_volume.hpp"
#include "planner/actions/go_to.hpp"
#include "planner/actions/pick_up.hpp"
#include "planner/actions/push_grasp.hpp"
#include "planner/actions/sweep.hpp"

namespace pushgrasp::planner {

using Clock = std::chrono::steady_clock;
using regions::WorkspaceVolume;

std::string ToString(PlannerKind kind) { return kind == PlannerKind::kPushing ? "pushing" : "pick-and-place"; }

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoPlan:
      return "no_plan";
    case PlanStatus::kTimeLimit:
      return "time_limit";
  }
  return "?";
}

void ReconfigureOptions::Validate() const {
  if (!(time_limit_s > 0) || !std::isfinite(time_limit_s))
    throw std::invalid_argument("Reconfigure: time_limit_s must be finite and > 0, got " + std::to_string(time_limit_s));
  if (order.empty()) throw std::invalid_argument("Reconfigure: the action order must not be empty");
  for (const ActionKind kind : order) {
    if (kind == ActionKind::kGoTo)
      throw std::invalid_argument("Reconfigure: goto is not an action that moves an object out of the way");
  }
}

namespace {

/// The outcome of one planning step and everything below it: the steps in execution order and
/// the GoTo from home to the first of them.
struct SubPlan {
  std::vector<PlanStep> steps;
  Action start;
  WorkspaceVolume start_avoid;
};

template <class T>
bool Contains(const std::vector<T>& items, const T& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

std::string Quoted(const std::string& name) { return "'" + name + "'"; }

class Search {
 public:
  Search(ActionEnvironment& env, const std::string& goal_object, const ReconfigureOptions& options, Plan& plan)
      : env_(env), goal_object_(goal_object), options_(options), plan_(plan),
        deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(options.time_limit_s))) {
    // Objects stand between the lowest support and the tallest object on the highest one.
    z_lo_ = INFINITY;
    z_hi_ = -INFINITY;
    double tallest = 0;
    for (const ObjectState& object : env.objects()) tallest = std::max(tallest, object.shape.height());
    for (const regions::SupportSurface& support : env.supports()) {
      z_lo_ = std::min(z_lo_, support.z);
      z_hi_ = std::max(z_hi_, support.z);
    }
    z_hi_ += tallest + 0.02;
    for (const ObjectState& object : env.objects())
      if (!object.movable) fixed_.push_back(object.name);
  }

  /// Algorithm 1 for object `o`: its step and everything it needs moved before it. `why`: what
  /// the object is moved out of the way of (for failure messages).
  std::optional<SubPlan> Step(const std::string& o, const GoalSpec& goal, const WorkspaceVolume& ngr,
                              const std::vector<std::string>& move, const std::vector<std::string>& avoid,
                              const std::optional<Eigen::VectorXd>& next_start, int depth, const std::string& why) {
    const ObjectState& object = env_.Object(o);
    // Line 2: avoidVol, with the fixed objects, which no action may move.
    std::vector<WorkspaceVolume> avoid_parts;
    for (const std::string& name : avoid) avoid_parts.push_back(env_.UncertaintyVolumeOf(env_.Object(name)));
    for (const std::string& name : fixed_)
      if (name != o) avoid_parts.push_back(env_.UncertaintyVolumeOf(env_.Object(name)));
    const WorkspaceVolume avoid_vol = WorkspaceVolume::UnionOf(avoid_parts);
    std::vector<std::string> refusals;
    std::vector<Action> best_candidates;
    for (const ActionKind kind : ActionsFor(o)) {  // line 1
      if (TimedOut()) return std::nullopt;
      // Line 3. The action's own search returns its first valid candidate; asked first to avoid
      // every other object too, it returns one that penetrates nothing when there is one (the
      // paper orders candidates by the objects they penetrate), else it is asked as written.
      Report(depth, kind, o, "avoiding every other object");
      ActionResult result = Run(kind, o, goal, avoid_vol.Union(Others(o, avoid)));
      if (!result.Succeeded() && !TimedOut()) {
        Report(depth, kind, o, "allowed to penetrate the objects not yet planned");
        result = Run(kind, o, goal, avoid_vol);
      }
      if (!result.Succeeded()) {
        refusals.push_back(Name(kind) + ": " + ToString(result.status) + ": " + result.reason);
        if (result.best_candidate) best_candidates.push_back(std::move(*result.best_candidate));
        continue;  // line 5
      }
      const Action& action = *result.action;
      // Line 7: to the start of the action after this one in execution.
      std::optional<Action> go_to;
      WorkspaceVolume go_to_avoid;
      if (next_start) {
        const WorkspaceVolume left = avoid_vol.Union(NuLastVolume(object, action));
        const ActionResult transit = RunGoTo(action.trajectory.back().q, *next_start, left);
        if (!transit.Succeeded()) {
          refusals.push_back(Name(kind) + " found, but no GoTo from its end to the next action: " + transit.reason);
          continue;  // line 9
        }
        go_to = *transit.action;
        go_to_avoid = left;
      }
      // Line 11: what the action and its GoTo penetrate, exactly (the file comment).
      std::vector<std::string> move_next = move;
      const auto add = [&](const std::vector<std::string>& names) {
        for (const std::string& name : names)
          if (name != o && !Contains(move_next, name)) move_next.push_back(name);
      };
      add(action.penetrated);
      if (go_to) add(go_to->penetrated);
      PlanStep step{action, go_to, depth, goal, avoid, {}, avoid_vol, go_to_avoid};
      for (const std::string& name : move_next)
        if (!Contains(move, name)) step.clears.push_back(name);
      if (move_next.empty()) {
        // Line 13: the first action in execution; the arm comes to it from home.
        WorkspaceVolume all_objects = AllObjects();
        const ActionResult from_home = RunGoTo(env_.HomeConfiguration(), action.trajectory.front().q, all_objects);
        if (!from_home.Succeeded()) {
          refusals.push_back(Name(kind) + " found, but no GoTo from home to its start: " + from_home.reason);
          continue;
        }
        return SubPlan{{std::move(step)}, *from_home.action, std::move(all_objects)};
      }
      if (TimedOut()) return std::nullopt;
      // Line 10: vol = Volume(robot, tau) + Volume(o, nu), needed from here on only.
      const WorkspaceVolume vol =
          WorkspaceVolume::UnionOf({ArmVolume(action, go_to), HandProfileVolume(object, action), NuVolume(object, action)});
      // Lines 15-16.
      const WorkspaceVolume ngr_next = ngr.Union(vol);
      std::vector<std::string> avoid_next = avoid;
      avoid_next.push_back(o);
      GoalSpec goal_next{env_.supports(), ngr_next};
      const std::string clearing = "the " + Name(kind) + " of " + Quoted(o);
      // Lines 17-20: every object of move_next first in turn.
      for (const std::string& i : move_next) {
        if (TimedOut()) return std::nullopt;
        std::vector<std::string> rest;
        for (const std::string& name : move_next)
          if (name != i) rest.push_back(name);
        std::optional<SubPlan> below =
            Step(i, goal_next, ngr_next, rest, avoid_next, action.trajectory.front().q, depth + 1, clearing);
        if (below) {
          below->steps.push_back(std::move(step));
          return below;
        }
      }
      refusals.push_back(Name(kind) + " found, but what it penetrates (" + Join(move_next) +
                         ") could not be moved out of its way");
    }
    // Line 22: nothing worked here. The deepest step that failed explains the failure.
    if (depth >= deepest_) {
      deepest_ = depth;
      const std::string what = o == goal_object_ ? "could not grasp " + Quoted(o)
                                                 : "could not move " + Quoted(o) + " out of the way of " + why +
                                                       " (planning step " + std::to_string(depth) + ")";
      failure_ = what + ": " + (refusals.empty() ? "no action applies" : Join(refusals, "; "));
      failed_step_ = FailedStep{o, depth, goal, avoid_vol, std::move(best_candidates)};
    }
    return std::nullopt;
  }

  Clock::time_point deadline() const { return deadline_; }

  bool TimedOut() {
    if (Clock::now() >= deadline_) timed_out_ = true;
    return timed_out_;
  }
  bool timed_out() const { return timed_out_; }
  const std::string& failure() const { return failure_; }
  const std::optional<FailedStep>& failed_step() const { return failed_step_; }

 private:
  /// The action as messages name it: the baseline's grasp is a direct grasp.
  std::string Name(ActionKind kind) const {
    if (kind == ActionKind::kPushGrasp && options_.planner == PlannerKind::kPickAndPlace) return "direct-grasp";
    return ToString(kind);
  }

  static std::string Join(const std::vector<std::string>& parts, const std::string& separator = ", ") {
    std::string text;
    for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
    return text;
  }

  /// The action library for `o`, in order (the file comment of reconfigure.hpp).
  std::vector<ActionKind> ActionsFor(const std::string& o) const {
    if (o == goal_object_) return {ActionKind::kPushGrasp};
    std::vector<ActionKind> kinds;
    for (const ActionKind kind : options_.order) {
      if (kind == ActionKind::kPushGrasp) continue;  // it would end holding the object
      if (options_.planner == PlannerKind::kPickAndPlace && kind != ActionKind::kPickUp) continue;
      if (!Contains(kinds, kind)) kinds.push_back(kind);
    }
    return kinds;
  }

  void Report(int depth, ActionKind kind, const std::string& o, const std::string& how) const {
    if (options_.progress)
      options_.progress("planning step " + std::to_string(depth) + ": " + Name(kind) + " of " + Quoted(o) + ", " + how);
  }

  ActionResult Run(ActionKind kind, const std::string& o, const GoalSpec& goal, const WorkspaceVolume& avoid) {
    const bool direct = options_.planner == PlannerKind::kPickAndPlace;
    const Clock::time_point start = Clock::now();
    ActionResult result;
    switch (kind) {
      case ActionKind::kPushGrasp:
        result = direct ? DirectGrasp(env_, o, goal, avoid) : PushGrasp(env_, o, goal, avoid);
        break;
      case ActionKind::kSweep:
        result = Sweep(env_, o, goal, avoid);
        break;
      case ActionKind::kPickUp:
        env_.mutable_options().go_to.seed = NextSeed();
        result = direct ? DirectPickUp(env_, o, goal, avoid) : PickUp(env_, o, goal, avoid);
        break;
      case ActionKind::kGoTo:
        break;  // refused by Validate
    }
    plan_.time_by_action[ToString(kind)] += std::chrono::duration<double>(Clock::now() - start).count();
    ++plan_.steps_tried;
    return result;
  }

  ActionResult RunGoTo(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const WorkspaceVolume& avoid) {
    env_.mutable_options().go_to.seed = NextSeed();
    const Clock::time_point start = Clock::now();
    ActionResult result = GoTo(env_, from, to, avoid);
    plan_.time_by_action[ToString(ActionKind::kGoTo)] += std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }

  /// Seeds of the motion planner, one per call in the search's (deterministic) order.
  std::uint64_t NextSeed() { return options_.seed + 7919 * static_cast<std::uint64_t>(motion_plans_++); }

  /// Volume(i, U(i)) of the objects other than `o` and those of `avoid` (already in avoidVol).
  WorkspaceVolume Others(const std::string& o, const std::vector<std::string>& avoid) const {
    std::vector<WorkspaceVolume> parts;
    for (const ObjectState& object : env_.objects())
      if (object.name != o && !Contains(avoid, object.name)) parts.push_back(env_.UncertaintyVolumeOf(object));
    return WorkspaceVolume::UnionOf(parts);
  }

  /// Every object where it stands: what the arm avoids on its way from home to the first action.
  WorkspaceVolume AllObjects() const {
    std::vector<WorkspaceVolume> parts;
    for (const ObjectState& object : env_.objects()) parts.push_back(env_.UncertaintyVolumeOf(object));
    return WorkspaceVolume::UnionOf(parts);
  }

  /// Volume(o, R) for a region of nu: on the object's support, and for a pickup's placement (the
  /// last region) on every support, since it may rest on any.
  WorkspaceVolume RegionVolume(const ObjectState& object, const regions::OuterRegion<frames::World>& region,
                               bool any_support) const {
    if (!any_support) return ObjectVolumeOuter(object, region, env_.supports().at(object.support).z);
    std::vector<WorkspaceVolume> parts;
    for (const regions::SupportSurface& support : env_.supports())
      parts.push_back(ObjectVolumeOuter(object, region, support.z));
    return WorkspaceVolume::UnionOf(parts);
  }
  WorkspaceVolume NuLastVolume(const ObjectState& object, const Action& action) const {
    return RegionVolume(object, action.nu.back().region, action.kind == ActionKind::kPickUp);
  }
  WorkspaceVolume NuVolume(const ObjectState& object, const Action& action) const {
    std::vector<WorkspaceVolume> parts;
    for (std::size_t k = 0; k < action.nu.size(); ++k) {
      parts.push_back(
          RegionVolume(object, action.nu[k].region, action.kind == ActionKind::kPickUp && k + 1 == action.nu.size()));
    }
    return WorkspaceVolume::UnionOf(parts);
  }

  /// The hand's planar pushing profile (palm and fingers at the push's aperture, which the arm's
  /// meshes do not hold) swept over the approach and the push or sweep, from the pushing height
  /// to the lift: where the fingers go, which an object moved earlier must not be left in.
  WorkspaceVolume HandProfileVolume(const ObjectState& object, const Action& action) const {
    if (!action.push) return {};
    const PushChoice& push = *action.push;
    const ActionOptions& options = env_.options();
    const double pushing_z = env_.PushingHeight(object.support), r = env_.hand().finger_radius;
    const double z0 = pushing_z - r, z1 = pushing_z + r + options.lift_height;
    const std::vector<geometry::PolygonSet> pieces = PushGraspProfilePiecesOuter(env_.hand(), push.aperture);
    if (action.kind == ActionKind::kSweep && push.sweep_start) {
      // In the sweep frame, whose +y is the sweep's direction.
      const geometry::RigidTransform2 X_SH = SweepFrameInHand(env_.hand(), push.aperture).Inverse().ToExact();
      std::vector<geometry::PolygonSet> in_sweep;
      for (const geometry::PolygonSet& piece : pieces) in_sweep.push_back(piece.Transformed(X_SH));
      return SweptAlongYOuter(in_sweep, push.sweep_start->ToExact(), -options.approach_distance, push.distance, z0, z1);
    }
    return SweptProfileOuter(pieces, push.hand_start, -options.approach_distance, push.distance, z0, z1);
  }

  /// Volume(robot, tau) of the action and the GoTo after it; a pickup's arm carries the object
  /// on its tool link throughout (a superset of the transit's).
  WorkspaceVolume ArmVolume(const Action& action, const std::optional<Action>& go_to) const {
    std::vector<TimedConfiguration> tau = action.trajectory;
    if (go_to) tau.insert(tau.end(), go_to->trajectory.begin(), go_to->trajectory.end());
    if (action.kind != ActionKind::kPickUp || !action.push) return ArmVolumeOuter(env_.arm(), tau, z_lo_, z_hi_);
    const ObjectState& object = env_.Object(action.object);
    const PushChoice& push = *action.push;
    const CarriedObject carried{object.name, push.distance == 0
                                                 ? object.uncertainty.ChangedFrame(push.hand_start.Inverse())
                                                 : env_.PushGraspCaptureOf(object, push.aperture).InHandOuter()};
    const Eigen::Isometry3d X_WT = env_.arm().ToolPose(TransitStart(action));
    return ArmVolumeOuter(CarryingArm(env_, CarriedMeshInTool(env_, carried, X_WT)), tau, z_lo_, z_hi_);
  }

  /// The configuration where a pickup's transit starts (the object is held from there on).
  static Eigen::VectorXd TransitStart(const Action& action) {
    for (const TrajectoryStage& stage : action.stages)
      if (stage.name == "transit") return action.trajectory.at(static_cast<std::size_t>(stage.first)).q;
    return action.trajectory.back().q;
  }

  ActionEnvironment& env_;
  std::string goal_object_;
  const ReconfigureOptions& options_;
  Plan& plan_;
  Clock::time_point deadline_;
  double z_lo_ = 0, z_hi_ = 0;
  std::vector<std::string> fixed_;
  int deepest_ = -1;
  std::string failure_;
  std::optional<FailedStep> failed_step_;
  bool timed_out_ = false;
  int motion_plans_ = 0;
};

}  // namespace

std::vector<std::string> MonotonicityProblems(const Plan& plan) {
  std::vector<std::string> problems;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const std::string& object = plan.steps[k].action.object;
    for (std::size_t j = k + 1; j < plan.steps.size(); ++j) {
      if (plan.steps[j].action.object == object)
        problems.push_back(Quoted(object) + " is acted on twice (steps " + std::to_string(k + 1) + " and " +
                           std::to_string(j + 1) + ")");
    }
    if (k + 1 == plan.steps.size()) continue;
    const bool cleared = std::any_of(plan.steps.begin() + static_cast<std::ptrdiff_t>(k) + 1, plan.steps.end(),
                                     [&](const PlanStep& later) { return Contains(later.clears, object); });
    if (!cleared) {
      problems.push_back(Quoted(object) + " is moved (step " + std::to_string(k + 1) +
                         ") but no later step's volumes penetrated it");
    }
  }
  return problems;
}

Plan Reconfigure(ActionEnvironment& env, const std::string& goal_object, const ReconfigureOptions& options) {
  options.Validate();
  env.Object(goal_object);  // throws for an unknown object
  const Clock::time_point start = Clock::now();
  Plan plan;
  plan.planner = options.planner;
  plan.seed = options.seed;
  const std::uint64_t saved_seed = env.options().go_to.seed;
  const std::optional<Clock::time_point> saved_deadline = env.options().deadline;
  Search search(env, goal_object, options, plan);
  // The actions stop at the deadline too (ActionOptions::deadline), so a search under way does
  // not overrun the limit.
  env.mutable_options().deadline = search.deadline();
  // The initial call: G = the goal object's stable poses, nothing in the NGR, move and avoid
  // empty, and any final arm configuration.
  std::optional<SubPlan> found =
      search.Step(goal_object, GoalSpec{env.supports(), {}}, WorkspaceVolume(), {}, {}, std::nullopt, 0, "");
  env.mutable_options().go_to.seed = saved_seed;
  env.mutable_options().deadline = saved_deadline;
  if (found) {
    plan.status = PlanStatus::kFound;
    plan.steps = std::move(found->steps);
    plan.start = std::move(found->start);
    plan.start_avoid = std::move(found->start_avoid);
  } else if (search.timed_out()) {
    plan.status = PlanStatus::kTimeLimit;
    plan.failure = "the time limit of " + std::to_string(options.time_limit_s) + " s was reached" +
                   (search.failure().empty() ? "" : "; the deepest failure so far: " + search.failure());
  } else {
    plan.status = PlanStatus::kNoPlan;
    plan.failure = search.failure();
  }
  if (!found) plan.failed_step = search.failed_step();
  plan.planning_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return plan;
}

}  // namespace pushgrasp::planner
