// Planner benchmark: Reconfigure, as `pushgrasp plan` runs it, with both planners (pushing and
// the pick-and-place baseline) on the paper's four figure scenes (data/scenes/fig*.yaml):
// planning time (median over seeds 1, 2, 3), time per action kind of the median run, plan
// length and outcome, with a warm capture cache (an environment whose library reads the shipped
// traces and keeps what it built: the scene planned once before, untimed) and cold (a fresh
// in-memory library that reads nothing, seed 1: every box capture region traced in the run).
// The paper reports 16.6 s (Fig. 6, pushing), 27.8 s (Fig. 6, pick-and-place) and 51.2 s
// (Fig. 7, pushing) on their machine.
//
// Prints a table; `--json PATH` also writes the results. `--quick` plans the lone can of
// tests/data once with each planner (the smoke test, which fails if the pushing planner stops
// finding its plan). `--data DIR` points at the data folder (default: the source tree's),
// `--scene PATH` benchmarks one scene instead of the four.

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_io.hpp"
#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "planner/reconfigure.hpp"

namespace {

using namespace pushgrasp::planner;
using Json = nlohmann::ordered_json;

/// Peak resident memory of the process so far (MB).
double PeakMemoryMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// A capture library reading the shipped traces (warm) or nothing (cold); it writes nothing.
std::shared_ptr<pushgrasp::regions::CaptureLibrary> Library(const std::string& data_dir, bool shipped) {
  pushgrasp::regions::CaptureLibrary::Options options;
  options.cache_dir = std::filesystem::path();
  if (shipped) options.read_only_dirs = {data_dir + "/captures"};
  return std::make_shared<pushgrasp::regions::CaptureLibrary>(options);
}

double Seconds(const Plan& plan, const char* kind) {
  const auto it = plan.time_by_action.find(kind);
  return it == plan.time_by_action.end() ? 0.0 : it->second;
}

/// One benchmark row: a scene, a planner, a cache state, the plans of its seeds.
struct Row {
  std::string scene;
  PlannerKind planner = PlannerKind::kPushing;
  bool warm = true;
  std::vector<Plan> plans;  ///< one per seed, in seed order
  double paper_s = 0;       ///< the paper's planning time for this case, 0 if none

  /// The plan of median planning time.
  const Plan& Median() const {
    std::vector<const Plan*> sorted;
    for (const Plan& plan : plans) sorted.push_back(&plan);
    std::sort(sorted.begin(), sorted.end(),
              [](const Plan* a, const Plan* b) { return a->planning_time_s < b->planning_time_s; });
    return *sorted[sorted.size() / 2];
  }
};

double PaperSeconds(const std::string& scene, PlannerKind planner) {
  if (scene == "fig6_clutter") return planner == PlannerKind::kPushing ? 16.6 : 27.8;
  if (scene == "fig7_shelf" && planner == PlannerKind::kPushing) return 51.2;
  return 0;
}

Row Measure(const Scene& scene, const LoadedRobot& robot, const std::string& data_dir, PlannerKind planner, bool warm,
            const std::vector<std::uint64_t>& seeds) {
  Row row{scene.name, planner, warm, {}, PaperSeconds(scene.name, planner)};
  ReconfigureOptions options;
  options.planner = planner;
  options.time_limit_s = 600;
  if (warm) {
    ActionEnvironment env = MakeActionEnvironment(scene, robot, {}, Library(data_dir, true));
    Reconfigure(env, scene.goal_object, options);  // fills the environment's caches, untimed
    for (const std::uint64_t seed : seeds) {
      options.seed = seed;
      row.plans.push_back(Reconfigure(env, scene.goal_object, options));
    }
  } else {
    ActionEnvironment env = MakeActionEnvironment(scene, robot, {}, Library(data_dir, false));
    options.seed = seeds.front();
    row.plans.push_back(Reconfigure(env, scene.goal_object, options));
  }
  return row;
}

void PrintRow(const Row& row) {
  const Plan& plan = row.Median();
  std::printf("%-18s %-15s %-5s %-10s %5zu %8.2f %7.2f %7.2f %7.2f %7.2f %5d", row.scene.c_str(),
              ToString(row.planner).c_str(), row.warm ? "warm" : "cold", ToString(plan.status).c_str(),
              plan.steps.size(), plan.planning_time_s, Seconds(plan, "goto"), Seconds(plan, "pickup"),
              Seconds(plan, "sweep"), Seconds(plan, "push-grasp"), static_cast<int>(row.plans.size()));
  if (row.paper_s > 0) std::printf("   %6.1f (x%.1f)", row.paper_s, row.paper_s / plan.planning_time_s);
  std::printf("\n");
}

Json RowJson(const Row& row) {
  const Plan& median = row.Median();
  Json runs = Json::array();
  for (const Plan& plan : row.plans) {
    runs.push_back({{"seed", plan.seed},
                    {"status", ToString(plan.status)},
                    {"steps", plan.steps.size()},
                    {"planning_time_s", plan.planning_time_s},
                    {"action_searches", plan.steps_tried}});
  }
  return {{"scene", row.scene},
          {"planner", ToString(row.planner)},
          {"cache", row.warm ? "warm" : "cold"},
          {"status", ToString(median.status)},
          {"steps", median.steps.size()},
          {"median_planning_time_s", median.planning_time_s},
          {"time_by_action_s",
           {{"goto", Seconds(median, "goto")},
            {"pickup", Seconds(median, "pickup")},
            {"sweep", Seconds(median, "sweep")},
            {"push_grasp", Seconds(median, "push-grasp")}}},
          {"paper_s", row.paper_s > 0 ? Json(row.paper_s) : Json(nullptr)},
          {"runs", std::move(runs)}};
}

}  // namespace

int main(int argc, char** argv) try {
  pushgrasp::bench::BenchArguments args;
  if (!pushgrasp::bench::ParseBenchArguments("plan_bench", argc, argv, {"--data", "--scene"}, &args)) return 2;
  const auto path_or = [&](const std::string& option, const std::string& fallback) {
    const auto it = args.paths.find(option);
    return it == args.paths.end() ? fallback : it->second;
  };
  const std::string data_dir = path_or("--data", PUSHGRASP_SOURCE_DATA_DIR);
  std::vector<std::string> scenes;
  if (args.quick) {
    scenes = {std::string(PUSHGRASP_TEST_DATA_DIR) + "/scenes/actions/lone_can.yaml"};
  } else if (args.paths.count("--scene")) {
    scenes = {args.paths.at("--scene")};
  } else {
    for (const char* name : {"fig1_table", "fig6_clutter", "fig7_shelf", "fig8_uncertainty"})
      scenes.push_back(data_dir + "/scenes/" + name + ".yaml");
  }
  const std::vector<std::uint64_t> seeds = args.quick ? std::vector<std::uint64_t>{1} : std::vector<std::uint64_t>{1, 2, 3};

  std::vector<Row> rows;
  for (const std::string& path : scenes) {
    const Scene scene = LoadScene(path);
    const LoadedRobot robot = LoadRobot(scene.robot->description);
    for (const PlannerKind planner : {PlannerKind::kPushing, PlannerKind::kPickAndPlace}) {
      rows.push_back(Measure(scene, robot, data_dir, planner, true, seeds));
      if (!args.quick) rows.push_back(Measure(scene, robot, data_dir, planner, false, seeds));
    }
  }
  const double peak_mb = PeakMemoryMb();

  std::printf("plan_bench: Reconfigure, median planning time (wall, s) over %zu seed(s) warm, seed 1 cold\n",
              seeds.size());
  std::printf("%-18s %-15s %-5s %-10s %5s %8s %7s %7s %7s %7s %5s   %s\n", "scene", "planner", "cache", "status",
              "steps", "total", "goto", "pickup", "sweep", "p-grasp", "runs", "paper (paper/ours)");
  for (const Row& row : rows) PrintRow(row);
  std::printf("peak memory: %.0f MB\n", peak_mb);

  Json results;
  results["seeds"] = seeds;
  results["peak_memory_mb"] = peak_mb;
  results["rows"] = Json::array();
  for (const Row& row : rows) results["rows"].push_back(RowJson(row));
  if (!args.json_path.empty() && !pushgrasp::bench::WriteJsonAtomically("plan_bench", args.json_path, results)) return 1;
  // The smoke test fails when the pushing planner no longer plans the lone can.
  if (args.quick) return rows.front().Median().status == PlanStatus::kFound ? 0 : 1;
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "plan_bench: error: %s\n", e.what());
  return 2;
}
