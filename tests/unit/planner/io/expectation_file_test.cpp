// Expectation files (tests/regression/*/expected.yaml): every field read, every bad field reported
// at its line, and UnmetExpectations names what a plan misses.

#include "planner/io/expectation_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp::planner {
namespace {

std::string Messages(const std::string& text) {
  try {
    ParsePlanExpectation(text, "e.yaml");
  } catch (const InputError& e) {
    std::string all;
    for (const Diagnostic& d : e.diagnostics()) all += d.ToString() + "\n";
    return all;
  }
  return "";
}

Plan TwoStepPlan() {
  Plan plan;
  plan.status = PlanStatus::kFound;
  PlanStep sweep;
  sweep.action.kind = ActionKind::kSweep;
  sweep.action.object = "box";
  PlanStep grasp;
  grasp.action.kind = ActionKind::kPushGrasp;
  grasp.action.object = "can";
  grasp.clears = {"box"};
  plan.steps = {sweep, grasp};
  return plan;
}

TEST(ExpectationFile, ReadsEveryField) {
  const PlanExpectation e = ParsePlanExpectation(
      "planner: pick-and-place\nstatus: no_plan\nmoves: [a, b]\nmoved_by: {a: pickup, b: sweep}\nmax_moves: 2\n"
      "failure_contains: \"could not grasp\"\n",
      "e.yaml");
  EXPECT_EQ(e.planner, PlannerKind::kPickAndPlace);
  EXPECT_EQ(e.status, PlanStatus::kNoPlan);
  ASSERT_TRUE(e.moves);
  EXPECT_EQ(*e.moves, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(e.moved_by.at("a"), ActionKind::kPickUp);
  EXPECT_EQ(e.moved_by.at("b"), ActionKind::kSweep);
  EXPECT_EQ(e.max_moves, 2);
  EXPECT_EQ(e.failure_contains, "could not grasp");
}

TEST(ExpectationFile, ReportsBadFieldsAtTheirLines) {
  EXPECT_EQ(Messages("status: found\n"), "e.yaml:1:1: error: missing field 'planner'\n");
  EXPECT_EQ(Messages("planner: pushing\nstatus: done\n"),
            "e.yaml:2:9: error: status: unknown value 'done' (allowed: found, no_plan, time_limit)\n");
  EXPECT_EQ(Messages("planner: pushing\nstatus: found\nmoved_by: {box: throw}\n"),
            "e.yaml:3:17: error: moved_by.box: unknown value 'throw' (allowed: sweep, pickup, push-grasp)\n");
  EXPECT_NE(Messages("planner: pushing\nstatus: found\nmoves: box\n").find("e.yaml:3:8: error: moves: expected a sequence"),
            std::string::npos);
  EXPECT_NE(Messages("planner: pushing\nstatus: found\nmax_move: 1\n").find("e.yaml:3:1: error: "), std::string::npos);
}

TEST(ExpectationFile, UnmetExpectationsNameWhatThePlanMisses) {
  const Plan plan = TwoStepPlan();
  PlanExpectation e;
  e.moves = std::vector<std::string>{"box"};
  e.moved_by = {{"box", ActionKind::kSweep}};
  e.max_moves = 1;
  EXPECT_TRUE(UnmetExpectations(e, plan).empty());
  e.moved_by = {{"box", ActionKind::kPickUp}, {"can", ActionKind::kSweep}};
  e.moves = std::vector<std::string>{"box", "mug"};
  e.max_moves = 0;
  e.status = PlanStatus::kNoPlan;
  const std::vector<std::string> unmet = UnmetExpectations(e, plan);
  ASSERT_EQ(unmet.size(), 5u);
  EXPECT_EQ(unmet[0], "status: expected no_plan, got found");
  EXPECT_EQ(unmet[1], "moves: expected box, mug, the plan moves box");
  EXPECT_EQ(unmet[2], "moved_by: expected 'box' moved by a pickup, it is moved by a sweep");
  EXPECT_EQ(unmet[3], "moved_by: expected 'can' moved by a sweep, it is not moved");
  EXPECT_EQ(unmet[4], "max_moves: expected at most 0, the plan moves 1 (box)");
}

}  // namespace
}  // namespace pushgrasp::planner
