#include "apps/pushgrasp/plan_command.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "apps/pushgrasp/action_output.hpp"
#include "apps/pushgrasp/arguments.hpp"
#include "apps/pushgrasp/cli.hpp"
#include "apps/pushgrasp/plan_output.hpp"
#include "geometry/errors/diagnostics.hpp"
#include "planner/actions/go_to.hpp"
#include "planner/actions/pick_up.hpp"
#include "planner/actions/scene_environment.hpp"
#include "planner/actions/verify.hpp"
#include "planner/io/expectation_file.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::apps {

namespace {

namespace fs = std::filesystem;
using planner::Action;
using planner::ActionKind;
using planner::Plan;
using planner::PlanStep;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string Quoted(const std::string& name) { return "'" + name + "'"; }

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// The plan's monotonicity, and every step through the action library's independent re-checks;
/// the problems, each prefixed with its step.
std::vector<std::string> VerifyPlan(const planner::ActionEnvironment& env, const Plan& plan) {
  std::vector<std::string> problems = planner::MonotonicityProblems(plan);
  const auto add = [&](const std::string& what, const planner::Verification& v) {
    for (const std::string& problem : v.problems) problems.push_back(what + ": " + problem);
  };
  if (plan.start) add("the GoTo from home", planner::VerifyGoTo(env, *plan.start, plan.start_avoid));
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    const std::string what = "step " + std::to_string(k + 1) + " (" + KindName(plan, step.action) + " of " +
                             Quoted(step.action.object) + ")";
    add(what, step.action.kind == ActionKind::kPickUp
                  ? planner::VerifyPickUp(env, step.action, step.goal, step.avoid_volume)
                  : planner::VerifyAction(env, step.action, step.goal, step.avoid_volume));
    if (step.go_to) add(what + "'s GoTo", planner::VerifyGoTo(env, *step.go_to, step.go_to_avoid));
  }
  return problems;
}

std::string Searches(int n) { return std::to_string(n) + (n == 1 ? " action search" : " action searches"); }

void PrintPlan(const planner::Scene& scene, const Plan& plan, std::ostream& out) {
  out << "scene '" << scene.name << "' (" << scene.file << "): " << planner::ToString(plan.planner)
      << " planner, goal '" << scene.goal_object << "', seed " << plan.seed << "\n";
  if (plan.status == planner::PlanStatus::kFound) {
    out << "plan found: " << Count(static_cast<int>(plan.steps.size()), "step") << " in "
        << Fixed(plan.planning_time_s, 1) << " s (" << Searches(plan.steps_tried) << "), in execution order:\n";
  } else {
    out << "no plan (" << planner::ToString(plan.status) << ") after " << Fixed(plan.planning_time_s, 1) << " s ("
        << Searches(plan.steps_tried) << "): " << plan.failure << "\n";
  }
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Action& action = plan.steps[k].action;
    out << "  " << k + 1 << ". " << KindName(plan, action) << " of " << Quoted(action.object);
    if (action.push) {
      const planner::PushChoice& p = *action.push;
      out << ": direction " << Fixed(Degrees(p.direction), 1) << " deg, aperture " << Fixed(p.aperture, 3)
          << " m, push distance " << Fixed(p.distance, 3) << " m";
    }
    const int for_step = ClearedFor(plan, k);
    if (for_step >= 0) {
      out << "; moves it out of the NGR of step " << for_step + 1 << " ("
          << KindName(plan, plan.steps[static_cast<std::size_t>(for_step)].action) << " of "
          << Quoted(plan.steps[static_cast<std::size_t>(for_step)].action.object) << ")";
    }
    if (!plan.steps[k].clears.empty()) out << "; its way cleared of " << Join(plan.steps[k].clears);
    out << "\n";
  }
  out << "time by action:";
  for (const char* kind : {"goto", "pickup", "sweep", "push-grasp"}) {
    const auto it = plan.time_by_action.find(kind);
    out << " " << kind << " " << Fixed(it == plan.time_by_action.end() ? 0.0 : it->second, 2) << " s";
  }
  out << "\n";
}

/// The step pictures a previous run left in `dir` beyond this run's `steps` (step_K.svg).
void RemoveStaleStepPictures(const fs::path& dir, std::size_t steps) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const std::regex name("step_([0-9]+)\\.svg");
  std::vector<fs::path> stale;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    std::smatch match;
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, match, name) && std::stoul(match[1].str()) > steps) stale.push_back(entry.path());
  }
  for (const fs::path& path : stale) fs::remove(path, ec);
}

}  // namespace

CLI::App* RegisterPlan(CLI::App& app, PlanArguments& args) {
  CLI::App* plan = app.add_subcommand(
      "plan", "Plans the scene's goal grasp and whatever must move first (Reconfigure); JSON and pictures.");
  plan->footer(
      "Runs Reconfigure (paper, Algorithm 1) on the scene's goal object with the pushing planner (push-grasp,\n"
      "sweep, pickup, goto) or the pick-and-place baseline (direct grasps only). Prints the plan in execution\n"
      "order, re-checks every step with the action library's independent checks, and writes DIR/plan.json,\n"
      "DIR/step_K.svg (one per step, like the paper's Fig. 3) and DIR/overview.svg. Progress goes to stderr\n"
      "once a run takes more than a second. Same scene and seed: the same plan.json apart from the timings.\n"
      "Example: pushgrasp plan data/scenes/fig1_table.yaml --out out/fig1\n\n"
      "Exit codes: 0 a plan was found (and every --expect expectation met); 1 no plan, an unmet expectation,\n"
      "an internal error or an unwritable output; 2 a bad scene, robot, expectation file or arguments (nothing\n"
      "written).");
  plan->add_option("scene", args.scene, "scene file (YAML) with a robot section")
      ->required()
      ->type_name("SCENE.yaml")
      ->check(FileName());
  plan->add_option("--planner", args.planner, "pushing (default) or pick-and-place")
      ->check(CLI::IsMember({"pushing", "pick-and-place"}))
      ->type_name("KIND");
  plan->add_option("--seed", args.seed, "seed of every random choice (the motion planner's)")
      ->capture_default_str()
      ->check(IntegerIn(0, 1000000000000LL));
  plan->add_option("--time-limit", args.time_limit_s, "give up after this many seconds")
      ->capture_default_str()
      ->check(RealIn(0.1, 86400, "s"))
      ->type_name("S");
  plan->add_option("--out", args.out, "folder for plan.json and the pictures")->capture_default_str()->type_name("DIR");
  plan->add_option("--expect", args.expect, "check the plan against an expected outcome (tests/regression)")
      ->type_name("EXPECTED.yaml")
      ->check(FileName());
  RegisterCacheOptions(*plan, args.cache);
  return plan;
}

int RunPlan(const PlanArguments& args, std::ostream& out, std::ostream& err) {
  const fs::path dir(args.out);
  std::error_code ec;
  if (args.out.empty()) throw UsageError("--out needs a folder name");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError("--out: '" + Printable(args.out) + "' exists and is not a folder");
  const std::string json_path = (dir / "plan.json").string(), overview_path = (dir / "overview.svg").string();
  CheckOutputPaths({{"--out", json_path}, {"--out", overview_path}});
  const planner::Scene scene = planner::LoadScene(args.scene);
  std::optional<planner::PlanExpectation> expected;
  if (!args.expect.empty()) expected = planner::LoadPlanExpectation(args.expect);
  planner::ReconfigureOptions options;
  options.planner = args.planner == "pick-and-place" ? planner::PlannerKind::kPickAndPlace
                                                     : planner::PlannerKind::kPushing;
  if (expected) {
    if (!args.planner.empty() && options.planner != expected->planner) {
      throw UsageError("--planner " + args.planner + " contradicts '" + Printable(args.expect) + "', which expects the " +
                       planner::ToString(expected->planner) + " planner");
    }
    options.planner = expected->planner;
  }
  options.seed = args.seed;
  options.time_limit_s = args.time_limit_s;
  if (!scene.robot) throw UsageError("scene '" + scene.name + "' has no robot section: plan needs the robot");
  const planner::LoadedRobot robot = planner::LoadRobot(scene.robot->description);
  const auto library =
      std::make_shared<regions::CaptureLibrary>(LibraryOptions(args.cache, regions::CaptureOptions{}, err));
  planner::ActionEnvironment env = planner::MakeActionEnvironment(scene, robot, {}, library);

  const Clock::time_point start = Clock::now();
  options.progress = [&](const std::string& message) {
    const double elapsed = SecondsSince(start);
    if (elapsed > 1.0) err << "[" << Fixed(elapsed, 1) << " s] " << message << "\n";
  };
  PlanRun run;
  run.scene = &scene;
  run.env = &env;
  run.plan = planner::Reconfigure(env, scene.goal_object, options);
  const Plan& plan = run.plan;
  if (SecondsSince(start) > 1.0) err << "[" << Fixed(SecondsSince(start), 1) << " s] planning done; re-checking\n";

  const Clock::time_point verify_start = Clock::now();
  const std::vector<std::string> problems = VerifyPlan(env, plan);
  if (!problems.empty()) throw std::logic_error("the plan fails the action library's re-check: " + Join(problems));
  const double verify_s = SecondsSince(verify_start);
  for (const PlanStep& step : plan.steps) run.arm_footprints.push_back(SweptFootprint(env, step.action));

  std::vector<OutputFile> files = {{json_path, JsonFileText(PlanJson(run))},
                                   {overview_path, DrawPlanOverview(run).ToString()}};
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    files.push_back({(dir / ("step_" + std::to_string(k + 1) + ".svg")).string(), DrawPlanStep(run, k).ToString()});
  }
  WriteFilesAtomically(files);
  RemoveStaleStepPictures(dir, plan.steps.size());

  PrintPlan(scene, plan, out);
  if (plan.status == planner::PlanStatus::kFound) {
    out << "verified: monotone, and every step passed the action library's re-check (VerifyAction, VerifyPickUp, "
           "VerifyGoTo) ["
        << Fixed(verify_s, 1) << " s]\n";
  }
  if (const std::string cache = CacheSummary(*library); !cache.empty()) out << cache << "\n";
  PrintWritten(files, out);
  if (expected) {
    const std::vector<std::string> unmet = planner::UnmetExpectations(*expected, plan);
    for (const std::string& u : unmet) out << "expectation not met (" << expected->file << "): " << u << "\n";
    if (!unmet.empty()) return kExitFailure;
    out << "every expectation of " << expected->file << " met\n";
    return kExitOk;
  }
  return plan.status == planner::PlanStatus::kFound ? kExitOk : kExitFailure;
}

Command AddPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArguments>();
  CLI::App* subcommand = RegisterPlan(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream& err) { return RunPlan(*args, out, err); }};
}

}  // namespace pushgrasp::apps
