// Robot benchmarks: inverse kinematics of the shipped arm (random reachable poses), straight
// Cartesian push paths, self-collision checks of random configurations (against the brute-force
// oracle), and GoTo (OMPL RRT-Connect with the Embree world) into a shelf.
//
// Prints a table; `--json PATH` also writes the results. `--quick` runs a few cases only (the
// smoke test). `--data DIR` points at the data folder (default: the source tree's).

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_io.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/motion_planner.hpp"
#include "robot/self_collision.hpp"
#include "robot/srdf_loader.hpp"
#include "robot/trajectory_checks.hpp"
#include "robot/urdf_loader.hpp"

namespace {

using namespace pushgrasp::robot;
namespace geometry = pushgrasp::geometry;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

geometry::TriangleMesh Box(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  return geometry::BoxMesh((max - min) / 2).Transformed(Eigen::Isometry3d(Eigen::Translation3d((min + max) / 2)));
}

/// A shelf in front of the robot (0.55-0.95 m out, 0.5 m wide, board at 0.55 m, ceiling at
/// 0.9 m) with four cans on the board.
void AddShelf(CollisionWorld* world) {
  world->AddStatic("board", Box({0.55, -0.25, 0.50}, {0.95, 0.25, 0.55}));
  world->AddStatic("ceiling", Box({0.55, -0.25, 0.90}, {0.95, 0.25, 0.92}));
  world->AddStatic("back", Box({0.95, -0.25, 0.50}, {0.97, 0.25, 0.92}));
  world->AddStatic("left", Box({0.55, 0.25, 0.50}, {0.95, 0.27, 0.92}));
  world->AddStatic("right", Box({0.55, -0.27, 0.50}, {0.95, -0.25, 0.92}));
  int k = 0;
  for (const double y : {-0.16, 0.16}) {
    for (const double x : {0.82, 0.9}) {
      std::vector<geometry::Vec2> ring;
      for (int s = 0; s < 16; ++s) ring.emplace_back(x + 0.033 * std::cos(s * M_PI / 8), y + 0.033 * std::sin(s * M_PI / 8));
      world->AddObject("can" + std::to_string(k++), geometry::Prism({{ring, {}}}, 0.55, 0.67));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  pushgrasp::bench::BenchArguments args;
  if (!pushgrasp::bench::ParseBenchArguments("robot_bench", argc, argv, {"--data"}, &args)) return 2;
  const bool quick = args.quick;
  const std::string& json_path = args.json_path;
  const std::string data = args.paths.count("--data") ? args.paths.at("--data") : PUSHGRASP_SOURCE_DATA_DIR;
  const std::string folder = data + "/robots/wam";
  RobotModel model = LoadUrdf(folder + "/wam7.urdf", {{{"wam_description", folder}}, {}}).model;
  const SrdfModel srdf = LoadSrdf(folder + "/wam7.srdf", model);
  const SelfCollision self_collision(model, srdf.disabled_collisions);
  const SelfCollision every_pair(model);  // the SRDF's pairs checked too: which pairs always touch
  KinematicChain chain(model, "wam_base", "bhand_grasp_frame");
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, 0, 0.6);
  const Arm arm(std::move(model), chain, base);
  std::mt19937_64 rng(11);
  auto random_q = [&] {
    Eigen::VectorXd q(7);
    for (int k = 0; k < 7; ++k) q[k] = std::uniform_real_distribution<double>(chain.Lower()[k], chain.Upper()[k])(rng);
    return q;
  };

  // IK: random reachable poses, from the zero configuration.
  const int ik_cases = quick ? 20 : 1000;
  std::vector<double> ik_ms;
  int ik_solved = 0, ik_attempts = 0;
  for (int c = 0; c < ik_cases; ++c) {
    const Eigen::Isometry3d target = chain.ToolPose(random_q());
    const auto t0 = Clock::now();
    const IkResult r = SolveIk(chain, target, Eigen::VectorXd::Zero(7));
    ik_ms.push_back(1e3 * Seconds(t0));
    ik_solved += r.Succeeded();
    ik_attempts += r.attempts;
  }

  // Cartesian pushes: 20 cm along the palm normal from random configurations (some cannot).
  const int push_cases = quick ? 10 : 200;
  std::vector<double> push_ms;
  int push_ok = 0;
  for (int c = 0; c < push_cases; ++c) {
    const Eigen::VectorXd q = random_q();
    const auto t0 = Clock::now();
    const CartesianPath p = StraightLinePath(chain, q, chain.ToolPose(q).linear().col(2), 0.2);
    push_ms.push_back(1e3 * Seconds(t0));
    push_ok += p.Succeeded();
  }

  // Self-collision: random arm configurations with the hand open (fingers at 0, as GoTo moves
  // the arm) and with the fingers anywhere in their limits; per-configuration cost of the link
  // poses, CollidingPairs, IsFree and the oracle; every answer must be the oracle's.
  struct SelfStats {
    const char* name;
    std::vector<double> poses_us, pairs_us, free_us, oracle_us;
    int colliding = 0;
  };
  SelfStats self_stats[2] = {{"hand open", {}, {}, {}, {}}, {"fingers random", {}, {}, {}, {}}};
  const int self_cases = quick ? 25 : 2500;  // per mode
  const int oracle_every = quick ? 1 : 10;   // the oracle is slow: on every tenth case
  int self_mismatches = 0;
  std::vector<int> pair_hits(every_pair.CheckedPairs().size(), 0);
  for (int mode = 0; mode < 2; ++mode) {
    SelfStats& stats = self_stats[mode];
    Arm hand_arm = arm;
    for (int c = 0; c < self_cases; ++c) {
      for (const char* finger : {"bhand_spread", "bhand_finger1_proximal", "bhand_finger2_proximal", "bhand_finger3_proximal"}) {
        const Joint* joint = arm.model().FindJoint(finger);
        if (mode == 1) hand_arm.SetOtherJoint(finger, std::uniform_real_distribution<double>(joint->lower, joint->upper)(rng));
      }
      const Eigen::VectorXd q = random_q();
      auto t0 = Clock::now();
      const std::vector<Eigen::Isometry3d> poses = hand_arm.LinkPoses(q);
      stats.poses_us.push_back(1e6 * Seconds(t0));
      t0 = Clock::now();
      const std::vector<SelfCollision::LinkPair> pairs = self_collision.CollidingPairs(poses);
      stats.pairs_us.push_back(1e6 * Seconds(t0));
      t0 = Clock::now();
      const bool free = self_collision.IsFree(poses);
      stats.free_us.push_back(1e6 * Seconds(t0));
      stats.colliding += free ? 0 : 1;
      self_mismatches += free != pairs.empty();
      for (const SelfCollision::LinkPair& p : every_pair.CollidingPairs(poses)) {
        const auto& all = every_pair.CheckedPairs();
        ++pair_hits[static_cast<std::size_t>(std::find(all.begin(), all.end(), p) - all.begin())];
      }
      if (c % oracle_every == 0) {
        t0 = Clock::now();
        const std::vector<SelfCollision::LinkPair> oracle = self_collision.CollidingPairsBruteForce(poses);
        stats.oracle_us.push_back(1e6 * Seconds(t0));
        self_mismatches += oracle != pairs;
      }
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (const double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };

  // GoTo into the shelf: from a folded start to hand poses between the cans, found by IK.
  CollisionWorld world;
  AddShelf(&world);
  world.SetRobot(arm.LinkMeshes());
  world.Commit();
  const double max_motion = ThinnestBody(world);
  GoToOptions options;
  options.resolution = CheckResolution(arm.Levers(), max_motion);
  options.time_limit = 10;
  GoToRequest request;
  request.lower = chain.Lower();
  request.upper = chain.Upper();
  request.valid = [&](const Eigen::VectorXd& q) { return world.RobotIsFree(arm.LinkPoses(q)); };
  request.start = Eigen::VectorXd::Zero(7);
  request.start << 0, -0.8, 0, 2.6, 0, 0.3, 0;  // folded up beside the body
  std::vector<double> goto_ms;
  int goto_solved = 0, goal_cases = 0, goto_planned = 0;
  const int goals = quick ? 2 : 10;
  for (int g = 0; goal_cases < goals && g < 200; ++g) {
    // The palm facing +x (into the shelf), the hand between the cans, 10 cm above the board.
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // columns: x -> -z, y -> y, z -> +x
    target.translation() = Eigen::Vector3d(0.62 + 0.1 * (g % 3), -0.05 + 0.05 * (g % 3), 0.7) - base.translation();
    IkOptions ik;
    ik.seed = static_cast<std::uint64_t>(g + 1);
    const IkResult r = SolveIk(chain, target, request.start, ik);
    if (!r.Succeeded() || !request.valid(r.q)) continue;
    request.goal = r.q;
    ++goal_cases;
    options.seed = static_cast<std::uint64_t>(g + 1);
    const auto t0 = Clock::now();
    const GoToResult result = PlanGoTo(request, options);
    goto_ms.push_back(1e3 * Seconds(t0));
    if (result.Succeeded() && TrajectoryPenetrations(arm, world, result.path, max_motion).Free()) ++goto_solved;
    goto_planned += result.Succeeded() && result.planned;
  }

  std::printf("robot_bench (%s)\n", quick ? "quick" : "full");
  std::printf("  IK            %5d poses   solved %5d   median %.3f ms   mean attempts %.2f\n", ik_cases, ik_solved,
              Median(ik_ms), static_cast<double>(ik_attempts) / ik_cases);
  std::printf("  push 20 cm    %5d starts  straight %4d   median %.3f ms\n", push_cases, push_ok, Median(push_ms));
  std::printf("  self-collision %zu pairs checked, %d configurations per mode, %d mismatches with the oracle\n",
              self_collision.CheckedPairs().size(), self_cases, self_mismatches);
  Json self_json = Json::array();
  for (const SelfStats& st : self_stats) {
    std::printf("    %-15s colliding %4d   link poses %.2f us   CollidingPairs median %.2f us (mean %.2f)   IsFree "
                "median %.2f us (mean %.2f)   oracle median %.0f us (%.0fx CollidingPairs)\n",
                st.name, st.colliding, Median(st.poses_us), Median(st.pairs_us), mean(st.pairs_us), Median(st.free_us),
                mean(st.free_us), Median(st.oracle_us), Median(st.oracle_us) / std::max(Median(st.pairs_us), 1e-3));
    self_json.push_back({{"mode", st.name}, {"configurations", self_cases}, {"colliding", st.colliding},
                         {"link_poses_median_us", Median(st.poses_us)}, {"colliding_pairs_median_us", Median(st.pairs_us)},
                         {"colliding_pairs_mean_us", mean(st.pairs_us)}, {"is_free_median_us", Median(st.free_us)},
                         {"is_free_mean_us", mean(st.free_us)}, {"oracle_median_us", Median(st.oracle_us)}});
  }
  // Non-adjacent pairs that touch in some sampled configuration; one touching in all of them
  // belongs in the SRDF (data/robots/README.md, "Self-collision").
  int always_touching_unlisted = 0;
  Json touching = Json::array();
  for (std::size_t k = 0; k < pair_hits.size(); ++k) {
    if (pair_hits[k] == 0) continue;
    const SelfCollision::LinkPair& p = every_pair.CheckedPairs()[k];
    const bool always = pair_hits[k] == 2 * self_cases;
    const bool listed = std::find(self_collision.CheckedPairs().begin(), self_collision.CheckedPairs().end(), p) ==
                        self_collision.CheckedPairs().end();
    always_touching_unlisted += always && !listed;
    std::printf("      %-40s touching in %5.1f %% of them%s\n", every_pair.Describe(p).c_str(),
                50.0 * pair_hits[k] / self_cases, always ? (listed ? " (always; disabled in the SRDF)" : " (always!)") : "");
    touching.push_back({{"pair", every_pair.Describe(p)}, {"fraction", 0.5 * pair_hits[k] / self_cases}});
  }
  std::printf("  GoTo shelf    %5d goals   solved %5d (%d by RRT-Connect)   median %.1f ms (check step %.1f mm, %.4f rad)\n",
              goal_cases, goto_solved, goto_planned, Median(goto_ms), 1e3 * max_motion, options.resolution);
  if (!json_path.empty()) {
    const Json json = {{"mode", quick ? "quick" : "full"},
                       {"ik", {{"cases", ik_cases}, {"solved", ik_solved}, {"median_ms", Median(ik_ms)},
                               {"mean_attempts", static_cast<double>(ik_attempts) / ik_cases}}},
                       {"cartesian_push", {{"cases", push_cases}, {"straight", push_ok}, {"median_ms", Median(push_ms)}}},
                       {"self_collision", {{"pairs_checked", self_collision.CheckedPairs().size()},
                                           {"mismatches", self_mismatches}, {"modes", self_json}, {"touching_pairs", touching}}},
                       {"goto_shelf", {{"goals", goal_cases}, {"solved_and_free", goto_solved}, {"needed_rrt_connect", goto_planned}, {"median_ms", Median(goto_ms)},
                                       {"check_step_m", max_motion}, {"resolution_rad", options.resolution}}}};
    if (!pushgrasp::bench::WriteJsonAtomically("robot_bench", json_path, json)) return 1;
  }
  // The smoke test fails if IK stops converging, GoTo stops finding free paths, the
  // self-collision check disagrees with its oracle, or a pair that always touches is checked.
  return ik_solved == ik_cases && goto_solved == goal_cases && goal_cases > 0 && self_mismatches == 0 &&
                 always_touching_unlisted == 0
             ? 0
             : 1;
}
