#pragma once
/// Internal to apps/: what `pushgrasp plan` writes: plan.json (schema in planner/README.md,
/// "Plan files"), one picture per planning step drawn like the paper's Fig. 3, and an overview
/// of the whole plan numbered in execution order.

#include <string>
#include <vector>

#include "apps/pushgrasp/output.hpp"
#include "geometry/polygon_set.hpp"
#include "geometry/svg.hpp"
#include "planner/actions/environment.hpp"
#include "planner/reconfigure.hpp"
#include "planner/scene.hpp"

namespace pushgrasp::apps {

/// A plan and what it was planned on, for the files.
struct PlanRun {
  const planner::Scene* scene = nullptr;
  const planner::ActionEnvironment* env = nullptr;
  planner::Plan plan;
  /// Per step (execution order): the arm's swept footprint over the step's action (outer).
  std::vector<geometry::PolygonSet> arm_footprints;
};

/// The kind as the files name it: "push-grasp", "direct-grasp" (a push-grasp of the
/// pick-and-place planner), "sweep", "pickup", "goto".
std::string KindName(const planner::Plan& plan, const planner::Action& action);

/// The step (execution index) whose volumes `step`'s object was moved out of: the first later
/// step that clears it. -1 for the last step (the goal's grasp) or if none.
int ClearedFor(const planner::Plan& plan, std::size_t step);

/// plan.json.
Json PlanJson(const PlanRun& run);

/// The picture of planning step `step` (execution index).
geometry::SvgDocument DrawPlanStep(const PlanRun& run, std::size_t step);

/// The whole plan: each step's object from U to where it ends, numbered in execution order.
geometry::SvgDocument DrawPlanOverview(const PlanRun& run);

}  // namespace pushgrasp::apps
