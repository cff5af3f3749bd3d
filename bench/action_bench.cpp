// Action benchmarks: the push-grasp search of the default scene's goal object (the can of
// data/scenes/tabletop.yaml) with everything else left where it is, as `pushgrasp grasp` runs it,
// split into its stages (direction ordering, capture tests, IK, collision checks); warm (the
// environment and its capture regions already built, as inside a planner) and cold (a fresh
// environment and an empty in-memory capture library per run); the direct grasp of the
// pick-and-place baseline on the same scene and a PickUp of the can onto a second table, both
// warm. The paper's Table I gives 1.92 s per push-grasp and 6.76 s per PickUp (their machine).
//
// Prints a table; `--json PATH` also writes the results. `--quick` runs each case once (the smoke
// test, which also fails if the push-grasp is no longer found). `--data DIR` points at the data
// folder (default: the source tree's), `--scene PATH` at another scene, `--pick-scene PATH` at
// another two-support scene for the PickUp (its support 1 is G).

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_io.hpp"
#include "planner/actions/pick_up.hpp"
#include "planner/actions/push_grasp.hpp"
#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace {

using namespace pushgrasp::planner;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

/// This thread's CPU time: unlike wall time, it does not count the time other processes on a
/// shared machine hold the cores (the actions run on one thread).
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// The environment with an in-memory capture library that also reads the shipped traces.
ActionEnvironment Environment(const Scene& scene, const LoadedRobot& robot, const std::string& data_dir) {
  pushgrasp::regions::CaptureLibrary::Options library;
  library.cache_dir = std::filesystem::path();
  library.read_only_dirs = {data_dir + "/captures"};
  return MakeActionEnvironment(scene, robot, {}, std::make_shared<pushgrasp::regions::CaptureLibrary>(library));
}

/// One timed action call.
struct Run {
  double total_ms = 0;
  double cpu_ms = 0;
  StageTimes stages;
  bool found = false;
};

/// The run of median total time among `runs` calls of `call`.
template <class Call>
Run MedianRun(int runs, Call&& call) {
  std::vector<Run> all;
  for (int k = 0; k < runs; ++k) {
    const Clock::time_point start = Clock::now();
    const double cpu_start = ThreadCpuMs();
    const ActionResult result = call();
    all.push_back({MsSince(start), ThreadCpuMs() - cpu_start, result.times, result.Succeeded()});
  }
  std::sort(all.begin(), all.end(), [](const Run& a, const Run& b) { return a.cpu_ms < b.cpu_ms; });
  return all[all.size() / 2];
}

Json ToJson(const std::string& name, const Run& run, double paper_ms) {
  Json j;
  j["case"] = name;
  j["found"] = run.found;
  j["total_ms"] = run.total_ms;
  j["cpu_ms"] = run.cpu_ms;
  j["ordering_ms"] = run.stages.ordering_ms;
  j["capture_ms"] = run.stages.capture_ms;
  j["ik_ms"] = run.stages.ik_ms;
  j["collision_ms"] = run.stages.collision_ms;
  j["planning_ms"] = run.stages.planning_ms;
  j["candidates"] = run.stages.candidates;
  if (paper_ms > 0) {
    j["paper_ms"] = paper_ms;
    j["paper_over_ours"] = paper_ms / run.cpu_ms;
  }
  return j;
}

void PrintRow(const std::string& name, const Run& run, double paper_ms) {
  std::printf("%-26s %-5s %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %6d", name.c_str(), run.found ? "yes" : "NO",
              run.cpu_ms, run.total_ms, run.stages.ordering_ms, run.stages.capture_ms, run.stages.ik_ms, run.stages.collision_ms,
              run.stages.candidates);
  if (paper_ms > 0) std::printf("   %6.0f (x%.1f)", paper_ms, paper_ms / run.cpu_ms);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) try {
  pushgrasp::bench::BenchArguments args;
  if (!pushgrasp::bench::ParseBenchArguments("action_bench", argc, argv, {"--data", "--scene", "--pick-scene"}, &args))
    return 2;
  const auto path_or = [&](const std::string& option, const std::string& fallback) {
    const auto it = args.paths.find(option);
    return it == args.paths.end() ? fallback : it->second;
  };
  const std::string data_dir = path_or("--data", PUSHGRASP_SOURCE_DATA_DIR);
  const std::string scene_path = path_or("--scene", data_dir + "/scenes/tabletop.yaml");
  const std::string pick_path =
      path_or("--pick-scene", std::string(PUSHGRASP_TEST_DATA_DIR) + "/scenes/actions/can_two_tables.yaml");
  const int runs = args.quick ? 1 : 5;

  const Scene scene = LoadScene(scene_path);
  const LoadedRobot robot = LoadRobot(scene.robot->description);
  const std::string goal_object = scene.goal_object;

  // Warm: one environment, one call first to fill its caches.
  const ActionEnvironment warm_env = Environment(scene, robot, data_dir);
  const GoalSpec goal = StableGoal(warm_env);
  const pushgrasp::regions::WorkspaceVolume avoid = AllOtherObjects(warm_env, goal_object);
  PushGrasp(warm_env, goal_object, goal, avoid);
  const Run push_warm = MedianRun(runs, [&] { return PushGrasp(warm_env, goal_object, goal, avoid); });
  // Cold: everything from the scene file on, as a first `pushgrasp grasp` does.
  const Run push_cold = MedianRun(runs, [&] {
    const ActionEnvironment env = Environment(scene, robot, data_dir);
    return PushGrasp(env, goal_object, StableGoal(env), AllOtherObjects(env, goal_object));
  });
  DirectGrasp(warm_env, goal_object, goal, avoid);
  const Run direct_warm = MedianRun(runs, [&] { return DirectGrasp(warm_env, goal_object, goal, avoid); });

  // PickUp onto the second table of the two-table test scene (the can alone).
  const Scene pick_scene = LoadScene(pick_path);
  const ActionEnvironment pick_env = Environment(pick_scene, LoadRobot(pick_scene.robot->description), data_dir);
  const GoalSpec side_table{{pick_env.supports().at(1)}, {}};
  PickUp(pick_env, "can", side_table, {});
  const Run pick_warm = MedianRun(runs, [&] { return PickUp(pick_env, "can", side_table, {}); });

  std::printf("action_bench: %s, object '%s', the run of median CPU time of %d (ms; stages: wall)\n", scene_path.c_str(), goal_object.c_str(), runs);
  std::printf("%-26s %-5s %9s %9s %9s %9s %9s %9s %6s   %s\n", "case", "found", "cpu", "wall", "ordering", "capture",
              "ik", "collision", "cands", "paper (paper/ours, cpu)");
  PrintRow("push-grasp, warm", push_warm, 1920);
  PrintRow("push-grasp, cold", push_cold, 1920);
  PrintRow("direct grasp, warm", direct_warm, 0);
  PrintRow("pickup (two tables), warm", pick_warm, 6760);

  Json results;
  results["scene"] = scene_path;
  results["object"] = goal_object;
  results["runs"] = runs;
  results["cases"] = Json::array({ToJson("push_grasp_warm", push_warm, 1920), ToJson("push_grasp_cold", push_cold, 1920),
                                  ToJson("direct_grasp_warm", direct_warm, 0), ToJson("pickup_warm", pick_warm, 6760)});
  if (!args.json_path.empty() && !pushgrasp::bench::WriteJsonAtomically("action_bench", args.json_path, results))
    return 1;
  // The smoke test fails when the default scene's can is no longer push-graspable.
  return push_warm.found && push_cold.found && pick_warm.found ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "action_bench: error: %s\n", e.what());
  return 2;
}
