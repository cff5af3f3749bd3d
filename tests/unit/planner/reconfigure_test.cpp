#include "planner/reconfigure.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "planner/actions/scene_environment.hpp"
#include "planner/actions/go_to.hpp"
#include "planner/actions/pick_up.hpp"
#include "planner/actions/verify.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "support/action_environment.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kData = PUSHGRASP_SOURCE_DATA_DIR;
const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

ActionEnvironment Environment(const std::string& path) { return testing::EnvironmentWithShippedCaptures(path, kData); }

std::string Describe(const Plan& plan) {
  std::string text = ToString(plan.status) + " in " + std::to_string(plan.planning_time_s) + " s, " +
                     std::to_string(plan.steps_tried) + " action searches";
  for (const PlanStep& step : plan.steps) {
    text += "\n  " + ToString(step.action.kind) + " " + step.action.object + " (depth " + std::to_string(step.depth) +
            ", penetrates";
    for (const std::string& name : step.clears) text += " " + name;
    text += ")";
  }
  if (!plan.failure.empty()) text += "\n  failure: " + plan.failure;
  for (const auto& [kind, seconds] : plan.time_by_action) text += "\n  " + kind + ": " + std::to_string(seconds) + " s";
  return text;
}

// Nothing in the way: one planning step, the goal's push-grasp, which penetrates nothing; the
// arm comes to it from home; both pass the action library's re-checks.
TEST(ReconfigureTest, GraspsALoneCanInOneStep) {
  ActionEnvironment env = Environment(kTestData + "/scenes/actions/lone_can.yaml");
  const Plan plan = Reconfigure(env, "can");
  ASSERT_EQ(plan.status, PlanStatus::kFound) << Describe(plan);
  ASSERT_EQ(plan.steps.size(), 1u) << Describe(plan);
  const PlanStep& step = plan.steps.front();
  EXPECT_EQ(step.action.kind, ActionKind::kPushGrasp);
  EXPECT_EQ(step.action.object, "can");
  EXPECT_EQ(step.depth, 0);
  EXPECT_TRUE(step.clears.empty());
  EXPECT_FALSE(step.go_to) << "the last action needs no GoTo after it";
  const Verification grasp = VerifyAction(env, step.action, step.goal, {});
  for (const std::string& problem : grasp.problems) ADD_FAILURE() << "grasp: " << problem;
  ASSERT_TRUE(plan.start);
  EXPECT_EQ(plan.start->kind, ActionKind::kGoTo);
  EXPECT_TRUE(plan.start->trajectory.back().q.isApprox(step.action.trajectory.front().q, 1e-9));
  const Verification start = VerifyGoTo(env, *plan.start, AllOtherObjects(env, ""));
  for (const std::string& problem : start.problems) ADD_FAILURE() << "start: " << problem;
  EXPECT_GT(plan.time_by_action.at("push-grasp"), 0);
  EXPECT_GT(plan.time_by_action.at("goto"), 0);
}

// A box right behind the can: the push-grasp that goes round it is found first (the action is
// asked to avoid every other object before it may penetrate them), so nothing has to move.
TEST(ReconfigureTest, GraspsACanBesideABoxWithoutMovingTheBox) {
  ActionEnvironment env = Environment(kTestData + "/scenes/actions/can_box_behind.yaml");
  const Plan plan = Reconfigure(env, "can");
  ASSERT_EQ(plan.status, PlanStatus::kFound) << Describe(plan);
  ASSERT_EQ(plan.steps.size(), 1u) << Describe(plan);
  EXPECT_TRUE(plan.steps.front().action.penetrated.empty()) << Describe(plan);
}

// The pick-and-place baseline cannot grasp the can: U (sigma 2 cm) is wider than the direct-grasp
// region. No plan, and the reason names the step and the action's refusal.
TEST(ReconfigureTest, PickAndPlaceFindsNoCertainDirectGraspOfAnUncertainCan) {
  ActionEnvironment env = Environment(kTestData + "/scenes/actions/lone_can.yaml");
  ReconfigureOptions options;
  options.planner = PlannerKind::kPickAndPlace;
  const Plan plan = Reconfigure(env, "can", options);
  EXPECT_EQ(plan.status, PlanStatus::kNoPlan) << Describe(plan);
  EXPECT_TRUE(plan.steps.empty());
  EXPECT_NE(plan.failure.find("could not grasp 'can'"), std::string::npos) << plan.failure;
  EXPECT_NE(plan.failure.find("direct-grasp: not capturable"), std::string::npos) << plan.failure;
  EXPECT_EQ(plan.planner, PlannerKind::kPickAndPlace);
}

// A time limit already reached before the first action search: reported as such.
TEST(ReconfigureTest, ReportsTheTimeLimit) {
  ActionEnvironment env = Environment(kTestData + "/scenes/actions/lone_can.yaml");
  ReconfigureOptions options;
  options.time_limit_s = 1e-9;
  const Plan plan = Reconfigure(env, "can", options);
  EXPECT_EQ(plan.status, PlanStatus::kTimeLimit) << Describe(plan);
  EXPECT_NE(plan.failure.find("time limit"), std::string::npos) << plan.failure;
  EXPECT_EQ(plan.steps_tried, 0);
  EXPECT_THROW(Reconfigure(env, "no_such_object"), std::invalid_argument);
  options.time_limit_s = 0;
  EXPECT_THROW(Reconfigure(env, "can", options), std::invalid_argument);
}

// The time limit holds within 10 % although the search is inside an action when it runs out:
// the actions stop at the deadline too. Unlimited, this search takes over a minute.
TEST(ReconfigureTest, HonoursTheTimeLimitWithinTenPercent) {
  ActionEnvironment env = Environment(kTestData + "/scenes/reconfigure/can_behind_can.yaml");
  for (const double limit : {2.0, 5.0}) {
    ReconfigureOptions options;
    options.time_limit_s = limit;
    const Plan plan = Reconfigure(env, "can", options);
    EXPECT_EQ(plan.status, PlanStatus::kTimeLimit) << Describe(plan);
    EXPECT_LE(plan.planning_time_s, 1.1 * limit) << Describe(plan);
    EXPECT_GE(plan.planning_time_s, limit) << Describe(plan);
    EXPECT_FALSE(env.options().deadline) << "the environment's deadline is restored";
  }
}

// One object in the way: the goal can sits in a pocket of fixed boxes open towards the robot,
// and a second can stands in its mouth. Every push-grasp of the goal goes through the second can,
// so the plan picks it up and puts it out of the way first: two steps, in execution order the
// deeper one first, each passing the action library's re-check against what it had to avoid.
// (PickUp only: sweeping the can out of the pocket fails, the arm meets the table, and takes
// 40 s of the search.)
// Monotonicity as MonotonicityProblems checks it: each object acted on once, and every moved
// object penetrated by a later step's volumes.
TEST(ReconfigureTest, MonotonicityProblemsNameObjectsMovedTwiceOrForNothing) {
  Plan plan;
  plan.status = PlanStatus::kFound;
  PlanStep box, can;
  box.action.object = "box";
  can.action.object = "can";
  can.clears = {"box"};
  plan.steps = {box, can};
  EXPECT_TRUE(MonotonicityProblems(plan).empty());
  plan.steps.back().clears.clear();
  ASSERT_EQ(MonotonicityProblems(plan).size(), 1u);
  EXPECT_EQ(MonotonicityProblems(plan)[0], "'box' is moved (step 1) but no later step's volumes penetrated it");
  plan.steps = {box, box, can};
  plan.steps.back().clears = {"box"};
  ASSERT_EQ(MonotonicityProblems(plan).size(), 1u);
  EXPECT_EQ(MonotonicityProblems(plan)[0], "'box' is acted on twice (steps 1 and 2)");
}

TEST(ReconfigureTest, MovesTheCanInTheWayFirst) {
  ActionEnvironment env = Environment(kTestData + "/scenes/reconfigure/can_behind_can.yaml");
  ReconfigureOptions options;
  options.order = {ActionKind::kPickUp};
  options.time_limit_s = 300;
  const Plan plan = Reconfigure(env, "can", options);
  ASSERT_EQ(plan.status, PlanStatus::kFound) << Describe(plan);
  ASSERT_EQ(plan.steps.size(), 2u) << Describe(plan);
  const PlanStep& first = plan.steps[0];
  const PlanStep& last = plan.steps[1];
  EXPECT_EQ(first.action.kind, ActionKind::kPickUp);
  EXPECT_EQ(first.action.object, "blocker");
  EXPECT_EQ(first.depth, 1);
  EXPECT_EQ(last.action.kind, ActionKind::kPushGrasp);
  EXPECT_EQ(last.action.object, "can");
  EXPECT_EQ(last.depth, 0);
  // The grasp penetrates the blocker, which is what the first step moves; the first step itself
  // moves nothing else, and avoids the can (moved later in execution).
  EXPECT_EQ(last.clears, std::vector<std::string>{"blocker"});
  EXPECT_TRUE(first.clears.empty());
  EXPECT_EQ(first.avoided, std::vector<std::string>{"can"});
  // Monotone: each object is acted on once, and the moved one was in the grasp's way.
  EXPECT_NE(first.action.object, last.action.object);
  for (const std::string& problem : MonotonicityProblems(plan)) ADD_FAILURE() << problem;
  // The GoTo after the first step ends where the grasp starts; the plan starts at home.
  ASSERT_TRUE(first.go_to);
  EXPECT_TRUE(first.go_to->trajectory.back().q.isApprox(last.action.trajectory.front().q, 1e-9));
  EXPECT_FALSE(last.go_to);
  ASSERT_TRUE(plan.start);
  EXPECT_TRUE(plan.start->trajectory.back().q.isApprox(first.action.trajectory.front().q, 1e-9));
  // The blocker's placement is out of the grasp's way: G of its step excludes the NGR, which
  // holds Volume(robot, tau) and Volume(can, nu) of the grasp.
  EXPECT_FALSE(first.goal.ngr.IsEmpty());
  std::vector<regions::WorkspaceVolume> avoided = {env.UncertaintyVolumeOf(env.Object("can"))};
  for (const ObjectState& object : env.objects())
    if (!object.movable) avoided.push_back(env.UncertaintyVolumeOf(object));
  const Verification pickup =
      VerifyPickUp(env, first.action, first.goal, regions::WorkspaceVolume::UnionOf(avoided));
  for (const std::string& problem : pickup.problems) ADD_FAILURE() << "pickup: " << problem;
  const Verification grasp = VerifyAction(env, last.action, last.goal, {});
  for (const std::string& problem : grasp.problems) ADD_FAILURE() << "grasp: " << problem;
}

}  // namespace
}  // namespace pushgrasp::planner
