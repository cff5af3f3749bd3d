#pragma once
/// `pushgrasp plan SCENE.yaml [--planner pushing|pick-and-place] [--seed N] [--time-limit S]
/// [--out DIR] [--expect EXPECTED.yaml]`: Reconfigure (paper, Algorithm 1) on the scene's goal
/// object. Prints the plan in execution order with the time per action kind, re-checks every
/// step with the action library's independent checks (VerifyAction, VerifyPickUp, VerifyGoTo),
/// and writes DIR/plan.json (planner/README.md, "Plan files"), DIR/step_K.svg per step and
/// DIR/overview.svg. With --expect, also checks the plan against an expected outcome
/// (planner/io/expectation_file.hpp): the regression tests' runner.

#include <cstdint>
#include <iostream>
#include <ostream>
#include <string>

#include "apps/pushgrasp/capture_cache.hpp"
#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

struct PlanArguments {
  std::string scene;
  std::string planner;  ///< "pushing", "pick-and-place"; empty: the expectation's, else pushing
  std::uint64_t seed = 1;
  double time_limit_s = 300;
  std::string out = "out/plan";
  std::string expect;  ///< expected outcome file; empty: none
  CacheArguments cache;
};

CLI::App* RegisterPlan(CLI::App& app, PlanArguments& args);

/// Returns kExitOk with a plan (and, with --expect, every expectation met), kExitFailure without
/// one or with an unmet expectation; throws as Command::run documents (bad input: nothing
/// written; std::logic_error if a step fails its re-check, naming the problems).
int RunPlan(const PlanArguments& args, std::ostream& out, std::ostream& err = std::cerr);

Command AddPlanCommand(CLI::App& app);

}  // namespace pushgrasp::apps
