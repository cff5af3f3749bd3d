#pragma once
/// Reconfigure (paper, Algorithm 1): the backward, recursive, monotone planner. It plans the
/// goal object's grasp first, then moves whatever that action's volumes penetrate out of the
/// way (out of the negative goal region NGR), recursively, and returns the actions in execution
/// order: the deepest planning step runs first.
///
/// One planning step for object o with goal G (reconfigure.cpp follows the algorithm's lines):
///  - avoidVol = the union of Volume(i, U(i)) over `avoid`, the objects acted on later in
///    execution, which are still where they started (line 2);
///  - each action of the library in order, a(o, G, avoidVol) (line 3), asked first with every
///    other object added to avoidVol, so that it returns a candidate that penetrates nothing
///    when one exists (an action returns its first valid candidate). The goal object is
///    grasped: push-grasp (pushing planner) or direct grasp (pick-and-place). An object moved out
///    of the way is swept or picked up and placed (pushing), or picked up directly
///    (pick-and-place); a push-grasp in the order is skipped for it, since it would end holding
///    the object (PickUp is a push-grasp that puts it down);
///  - GoTo from the action's last configuration to the start of the action after it in
///    execution, avoiding avoidVol and the object where the action leaves it, Volume(o, nu[last])
///    (line 7). The first action in execution instead gets a GoTo from the arm's home
///    configuration to its start, avoiding every object where it stands;
///  - vol = Volume(robot, tau) (ArmVolumeOuter; an object carried by a PickUp rides on the tool
///    link for the whole of tau) + Volume(o, nu) (line 10);
///  - move_next = move + the objects the action and its GoTo penetrate (line 11). The actions
///    report them exactly (the arm's meshes and Volume(o, nu) against each Volume(i, U(i)));
///    vol, a 2.5D outer bound, would also name objects the arm only passes near;
///  - empty: done (line 13). Else NGR_next = NGR + vol, avoid_next = avoid + {o}, and for each i
///    of move_next, Reconfigure(i, StablePoses(i) - NGR_next, NGR_next, move_next - {i},
///    avoid_next, tau[0]) (lines 15-20): the orderings of move_next are searched by
///    backtracking.
/// Monotone: an object in avoid is never penetrated (the actions avoid avoidVol), so no object
/// is moved twice.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"

namespace pushgrasp::planner {

enum class PlannerKind {
  kPushing,      ///< push-grasp the goal; sweep or pick up what is in the way (the paper's)
  kPickAndPlace  ///< the baseline: direct grasps only (paper, section IV-B)
};
/// "pushing", "pick-and-place".
std::string ToString(PlannerKind kind);

struct ReconfigureOptions {
  PlannerKind planner = PlannerKind::kPushing;
  /// The action library's order for objects moved out of an NGR (the paper's: push-grasp and
  /// sweep before pickup; a push-grasp is skipped for them, see the file comment).
  std::vector<ActionKind> order = {ActionKind::kPushGrasp, ActionKind::kSweep, ActionKind::kPickUp};
  /// Wall time: checked before every action search and, through ActionOptions::deadline, at
  /// every candidate inside one and by the motion planner.
  double time_limit_s = 60;
  std::uint64_t seed = 1;    ///< for every random choice (GoTo's motion planner)
  /// Called before every action search with what it is about to search (e.g. "planning step 1:
  /// sweep of 'box'"); empty: silent.
  std::function<void(const std::string&)> progress;
  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

enum class PlanStatus { kFound, kNoPlan, kTimeLimit };
/// "found", "no_plan", "time_limit".
std::string ToString(PlanStatus status);

/// One planning step of a plan: its action, the GoTo that follows it in execution (to the next
/// action's start; absent for the last), and what the step planned against.
struct PlanStep {
  Action action;
  std::optional<Action> go_to;
  int depth = 0;                     ///< planning depth: 0 for the goal object's grasp
  GoalSpec goal;                     ///< G = StablePoses - ngr of this step
  std::vector<std::string> avoided;  ///< the objects avoided (moved later in execution)
  /// The objects the step's volumes penetrated: moved out of its way earlier in execution.
  std::vector<std::string> clears;
  /// avoidVol as the step's line 2 built it: Volume(i, U(i)) of `avoided` and of the fixed
  /// objects. The action and its GoTo are free of it (the action may have been asked with more).
  regions::WorkspaceVolume avoid_volume;
  /// What the GoTo avoided: avoid_volume and Volume(o, nu[last]), the object where the action
  /// leaves it.
  regions::WorkspaceVolume go_to_avoid;
};

/// The deepest planning step that failed, for pictures of why there is no plan.
struct FailedStep {
  std::string object;
  int depth = 0;
  GoalSpec goal;                         ///< the G the object could not be moved into
  regions::WorkspaceVolume avoid_volume; ///< avoidVol of the step
  /// Each refusing action's best candidate (the one that got furthest), where it had one.
  std::vector<Action> best_candidates;
};

struct Plan {
  PlanStatus status = PlanStatus::kNoPlan;
  PlannerKind planner = PlannerKind::kPushing;
  std::uint64_t seed = 1;
  /// The GoTo from the arm's home configuration to the first action (when found), which avoids
  /// start_avoid: every object's Volume(i, U(i)).
  std::optional<Action> start;
  regions::WorkspaceVolume start_avoid;
  std::vector<PlanStep> steps;  ///< execution order
  /// Without a plan: the deepest planning step that failed, which object could not be moved out
  /// of which step's way, and why each action refused.
  std::string failure;
  std::optional<FailedStep> failed_step;  ///< set with `failure`
  double planning_time_s = 0;
  /// Seconds spent in each action's searches ("push-grasp", "sweep", "pickup", "goto").
  std::map<std::string, double> time_by_action;
  int steps_tried = 0;  ///< action searches run
};

/// What breaks monotonicity in a found plan (empty: none): an object acted on twice, or an object
/// moved (any step but the last) that no later step's volumes penetrated (`clears`).
std::vector<std::string> MonotonicityProblems(const Plan& plan);

/// Plans the grasp of `goal_object` (with G = its stable poses, nothing placed) and everything
/// it needs moved first. The GoTos draw from seeds derived from options.seed (set in env's GoTo
/// options while planning, restored after). Throws std::invalid_argument for an unknown object
/// or bad options.
Plan Reconfigure(ActionEnvironment& env, const std::string& goal_object, const ReconfigureOptions& options = {});

}  // namespace pushgrasp::planner
