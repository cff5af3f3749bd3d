/// collision_bench: CollisionWorld (Embree-backed culling + the exact narrow phase) against the
/// brute-force oracle (SolidsPenetrate over every triangle pair of every link and body), side by
/// side on the same configurations of the shipped arm (data/robots/wam, leaning over the clutter)
/// among 20 object prisms on a table and a shelf (bottom, two side walls, back, ceiling).
/// Reports microseconds per configuration for each, their ratio, and whether the answers agreed on every configuration; exits 1 if they
/// ever disagree. The world is also timed with Embree on every mesh and on none, to show what
/// the default threshold buys, and the oracle is also run only where posed mesh boxes meet (the
/// naive speed-up). Prints a table; `--json PATH` also writes the results;
/// `--quick` runs few configurations (the smoke test).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench_io.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_queries.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"
#include "robot/urdf_loader.hpp"

namespace {

using Eigen::Isometry3d;
using pushgrasp::geometry::Bound;
using pushgrasp::geometry::BoxMesh;
using pushgrasp::geometry::Prism;
using pushgrasp::geometry::Ring2d;
using pushgrasp::geometry::TriangleMesh;
using pushgrasp::geometry::Vec2;
using pushgrasp::geometry::Vec3;
using pushgrasp::robot::CollisionWorld;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

constexpr std::uint64_t kSeed = 20261212;
constexpr double kTableTop = 0.75;

struct RunConfig {
  bool quick = false;
  std::string json_path;
  int configurations = 1000;  // all of them checked against the oracle
  double min_seconds = 0.5;   // per timed variant of the world
};

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

TriangleMesh AxisBox(const Vec3& lo, const Vec3& hi) {
  return BoxMesh(0.5 * (hi - lo)).Transformed(Isometry3d(Eigen::Translation3d(0.5 * (lo + hi))));
}

/// A table (1.2 x 1.2 m top at 0.75 m) with a shelf at its far end and 20 prisms: cans (8 to 16
/// sided), rotated boxes, irregular convex footprints, thin plates.
void BuildScene(CollisionWorld& world, std::mt19937_64& rng, Json& scene) {
  world.AddStatic("table", AxisBox(Vec3(0.2, -0.6, 0.70), Vec3(1.4, 0.6, kTableTop)));
  const double x0 = 1.0, x1 = 1.35, y0 = -0.4, y1 = 0.4, z0 = kTableTop, z1 = 1.2, t = 0.02;
  world.AddStatic("shelf_bottom", AxisBox(Vec3(x0, y0, z0), Vec3(x1, y1, z0 + t)));
  world.AddStatic("shelf_left", AxisBox(Vec3(x0, y1, z0), Vec3(x1, y1 + t, z1)));
  world.AddStatic("shelf_right", AxisBox(Vec3(x0, y0 - t, z0), Vec3(x1, y0, z1)));
  world.AddStatic("shelf_back", AxisBox(Vec3(x1, y0 - t, z0), Vec3(x1 + t, y1 + t, z1)));
  world.AddStatic("shelf_ceiling", AxisBox(Vec3(x0, y0 - t, z1), Vec3(x1 + t, y1 + t, z1 + t)));

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int triangles = 0;
  for (int k = 0; k < 20; ++k) {
    // 16 objects on a 4 x 4 grid on the open table, 4 on the shelf's bottom board.
    const bool on_shelf = k >= 16;
    const Vec2 centre = on_shelf ? Vec2(1.1 + 0.15 * (k % 2), -0.2 + 0.4 * ((k - 16) / 2))
                                 : Vec2(0.45 + 0.16 * (k % 4), -0.36 + 0.24 * (k / 4));
    const double base = on_shelf ? z0 + t : z0;
    const double height = 0.08 + 0.17 * unit(rng);
    const double angle = 2 * M_PI * unit(rng);
    Ring2d ring;
    const int kind = k % 4;
    if (kind == 0) {  // can
      const int sides = 8 + static_cast<int>(9 * unit(rng));
      const double r = 0.03 + 0.02 * unit(rng);
      for (int s = 0; s < sides; ++s) ring.emplace_back(centre + r * Vec2(std::cos(angle + 2 * M_PI * s / sides), std::sin(angle + 2 * M_PI * s / sides)));
    } else if (kind == 1 || kind == 3) {  // rotated box; kind 3 a thin plate
      const double a = 0.03 + 0.03 * unit(rng), b = kind == 3 ? 0.004 : 0.02 + 0.03 * unit(rng);
      const Vec2 u(std::cos(angle), std::sin(angle)), v(-u.y(), u.x());
      ring = {centre - a * u - b * v, centre + a * u - b * v, centre + a * u + b * v, centre - a * u + b * v};
    } else {  // irregular convex: points on an ellipse at increasing angles
      const int n = 5 + static_cast<int>(8 * unit(rng));
      std::vector<double> angles;
      for (int s = 0; s < n; ++s) angles.push_back(2 * M_PI * unit(rng));
      std::sort(angles.begin(), angles.end());
      angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
      const double ra = 0.03 + 0.03 * unit(rng), rb = 0.02 + 0.02 * unit(rng);
      for (const double phi : angles) ring.emplace_back(centre + Vec2(ra * std::cos(phi), rb * std::sin(phi)));
      if (ring.size() < 3) ring = {centre, centre + Vec2(0.04, 0), centre + Vec2(0, 0.04)};
    }
    const int id = world.AddObject("object_" + std::to_string(k), Prism({{ring, {}}}, base, base + height));
    triangles += static_cast<int>(world.ObjectMesh(id).triangles.size());
  }
  int static_triangles = 0;
  for (int i = 0; i < world.NumStatics(); ++i) static_triangles += static_cast<int>(world.StaticMesh(i).triangles.size());
  scene = {{"statics", world.NumStatics()},
           {"static_triangles", static_triangles},
           {"objects", world.NumObjects()},
           {"object_triangles", triangles}};
}

struct Variant {
  std::string name;
  CollisionWorld::Options options;
  double us_per_config = 0;
  double is_free_us_per_config = 0;
  int passes = 0;
  int disagreements = 0;
};

/// Time per configuration of calling `query` on every configuration, passes repeated until
/// min_seconds; the median pass.
template <class F>
std::pair<double, int> TimePerConfiguration(int n, double min_seconds, F&& query) {
  std::vector<double> pass_us;
  const Clock::time_point start = Clock::now();
  while (pass_us.size() < 3 || Seconds(start) < min_seconds) {
    const Clock::time_point t0 = Clock::now();
    for (int i = 0; i < n; ++i) query(i);
    pass_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n);
  }
  std::nth_element(pass_us.begin(), pass_us.begin() + static_cast<std::ptrdiff_t>(pass_us.size() / 2), pass_us.end());
  return {pass_us[pass_us.size() / 2], static_cast<int>(pass_us.size())};
}

bool ParseArguments(int argc, char** argv, RunConfig& config) {
  pushgrasp::bench::BenchArguments args;
  const bool ok = pushgrasp::bench::ParseBenchArguments("collision_bench", argc, argv, {}, &args);
  config.quick = args.quick;
  config.json_path = args.json_path;
  if (config.quick) {
    config.configurations = 40;
    config.min_seconds = 0.02;
  }
  return ok;
}

int Run(const RunConfig& config) {
  const Clock::time_point run_start = Clock::now();
  std::mt19937_64 rng(kSeed);
  const std::string folder = std::string(PUSHGRASP_SOURCE_DATA_DIR) + "/robots/wam";
  pushgrasp::robot::RobotModel model = pushgrasp::robot::LoadUrdf(folder + "/wam7.urdf", {{{"wam_description", folder}}, {}}).model;
  pushgrasp::robot::KinematicChain chain(model, "wam_base", "bhand_grasp_frame");
  // The shoulder 25 cm above the table, behind its near edge, facing along +x.
  Isometry3d X_WBase = Isometry3d::Identity();
  X_WBase.translation() = Vec3(-0.15, 0.0, kTableTop + 0.25);
  const pushgrasp::robot::Arm arm(std::move(model), chain, X_WBase);
  const std::vector<TriangleMesh> link_meshes = arm.LinkMeshes();
  Json links = Json::array();
  int robot_triangles = 0, links_with_geometry = 0;
  for (const pushgrasp::robot::Link& l : arm.model().links) {
    links.push_back({{"name", l.name}, {"triangles", l.collision.triangles.size()}});
    robot_triangles += static_cast<int>(l.collision.triangles.size());
    links_with_geometry += l.collision.triangles.empty() ? 0 : 1;
  }

  // Same scene (same random draws) in every variant.
  std::vector<Variant> variants = {{"default (Embree for meshes >= 64 triangles)", CollisionWorld::Options{}},
                                   {"Embree on every mesh", CollisionWorld::Options{0}},
                                   {"no Embree (linear scans)", CollisionWorld::Options{1 << 30}}};
  std::vector<CollisionWorld> worlds;
  Json scene;
  for (const Variant& v : variants) {
    std::mt19937_64 scene_rng(kSeed + 1);
    worlds.emplace_back(v.options);
    BuildScene(worlds.back(), scene_rng, scene);
    worlds.back().SetRobot(link_meshes);
    worlds.back().Commit();
  }

  // Configurations: the arm leaning forward over the clutter (shoulder pitch and elbow within the
  // part of their limits that reaches down to the table; the others over their whole limits), so
  // that many configurations touch something.
  std::vector<std::pair<double, double>> ranges;
  for (int k = 0; k < chain.Dof(); ++k) ranges.emplace_back(chain.Lower()[k], chain.Upper()[k]);
  ranges[0] = {-1.0, 1.0};
  ranges[1] = {0.6, 1.9};
  ranges[3] = {0.3, 2.4};
  std::vector<std::vector<Isometry3d>> configurations;
  for (int n = 0; n < config.configurations; ++n) {
    Eigen::VectorXd q(chain.Dof());
    for (int k = 0; k < chain.Dof(); ++k) {
      q[k] = std::uniform_real_distribution<double>(ranges[static_cast<std::size_t>(k)].first,
                                                    ranges[static_cast<std::size_t>(k)].second)(rng);
    }
    configurations.push_back(arm.LinkPoses(q));
  }

  // The oracle, once per configuration.
  const int n = config.configurations;
  std::vector<CollisionWorld::Penetrations> oracle(static_cast<std::size_t>(n));
  const Clock::time_point oracle_start = Clock::now();
  for (int i = 0; i < n; ++i) oracle[static_cast<std::size_t>(i)] = worlds[0].RobotPenetrationsBruteForce(configurations[static_cast<std::size_t>(i)]);
  const double oracle_us = Seconds(oracle_start) * 1e6 / n;

  // A fairer baseline: the same oracle per link and body, but only where the posed link mesh's
  // box meets the body mesh's box (what a naive implementation would do).
  const CollisionWorld& w0 = worlds[0];
  std::vector<Eigen::AlignedBox3d> body_boxes;
  std::vector<const TriangleMesh*> body_meshes;
  std::vector<bool> body_static;
  for (int j = 0; j < w0.NumStatics(); ++j) body_meshes.push_back(&w0.StaticMesh(j)), body_static.push_back(true);
  for (int j = 0; j < w0.NumObjects(); ++j) body_meshes.push_back(&w0.ObjectMesh(j)), body_static.push_back(false);
  for (const TriangleMesh* m : body_meshes) body_boxes.push_back(m->Bounds());
  int box_filtered_disagreements = 0;
  const Clock::time_point filtered_start = Clock::now();
  for (int i = 0; i < n; ++i) {
    CollisionWorld::Penetrations hit;
    for (int l = 0; l < w0.NumLinks(); ++l) {
      const TriangleMesh posed = w0.LinkMesh(l).Transformed(configurations[static_cast<std::size_t>(i)][static_cast<std::size_t>(l)]);
      const Eigen::AlignedBox3d box = posed.Bounds();
      for (std::size_t j = 0; j < body_meshes.size(); ++j) {
        if (!box.intersects(body_boxes[j]) || !pushgrasp::geometry::SolidsPenetrate(posed, *body_meshes[j])) continue;
        if (body_static[j]) {
          hit.static_hit = true;
        } else {
          hit.objects.push_back(static_cast<int>(j) - w0.NumStatics());
        }
      }
    }
    std::sort(hit.objects.begin(), hit.objects.end());
    hit.objects.erase(std::unique(hit.objects.begin(), hit.objects.end()), hit.objects.end());
    box_filtered_disagreements += hit == oracle[static_cast<std::size_t>(i)] ? 0 : 1;
  }
  const double filtered_us = Seconds(filtered_start) * 1e6 / n;

  int free = 0, static_hits = 0, object_hits = 0;
  for (const auto& o : oracle) {
    free += o.Free() ? 1 : 0;
    static_hits += o.static_hit ? 1 : 0;
    object_hits += static_cast<int>(o.objects.size());
  }

  // The world variants: answers on every configuration against the oracle, then timings.
  int total_disagreements = 0;
  for (std::size_t k = 0; k < variants.size(); ++k) {
    Variant& v = variants[k];
    const CollisionWorld& world = worlds[k];
    for (int i = 0; i < n; ++i) {
      const auto& poses = configurations[static_cast<std::size_t>(i)];
      const auto& expected = oracle[static_cast<std::size_t>(i)];
      if (world.RobotPenetrations(poses) != expected || world.RobotIsFree(poses) != expected.Free()) {
        if (v.disagreements++ == 0) {
          std::fprintf(stderr, "collision_bench: error: %s disagrees with the oracle on configuration %d\n",
                       v.name.c_str(), i);
        }
      }
    }
    total_disagreements += v.disagreements;
    std::tie(v.us_per_config, v.passes) = TimePerConfiguration(n, config.min_seconds, [&](int i) {
      const auto hit = world.RobotPenetrations(configurations[static_cast<std::size_t>(i)]);
      if (hit.objects.size() > 1000) std::abort();  // keeps the call from being optimised away
    });
    v.is_free_us_per_config = TimePerConfiguration(n, config.min_seconds, [&](int i) {
                                if (world.RobotIsFree(configurations[static_cast<std::size_t>(i)]) && i < 0) std::abort();
                              }).first;
  }
  const double run_seconds = Seconds(run_start);

  const Variant& main = variants[0];
  const double ratio = oracle_us / main.us_per_config;
  std::printf("collision_bench (%s): CollisionWorld vs the brute-force oracle, %d configurations (%u hardware threads)\n",
              config.quick ? "quick" : "full", n, std::thread::hardware_concurrency());
  std::printf("robot: the shipped WAM, %d links (%d with collision meshes), %d triangles; scene: %d statics (%d "
              "triangles), %d object prisms (%d triangles)\n",
              static_cast<int>(arm.model().links.size()), links_with_geometry, robot_triangles, scene["statics"].get<int>(), scene["static_triangles"].get<int>(),
              scene["objects"].get<int>(), scene["object_triangles"].get<int>());
  std::printf("outcomes (oracle): %d free, %d with a static hit, %.2f objects penetrated per configuration\n\n", free,
              static_hits, static_cast<double>(object_hits) / n);
  std::printf("%-45s %18s %18s %14s %12s\n", "method", "Penetrations us", "IsFree us", "oracle / this", "disagree");
  std::printf("%-45s %18.1f %18s %14s %12s\n", "brute-force oracle (SolidsPenetrate)", oracle_us, "-", "1", "-");
  std::printf("%-45s %18.1f %18s %14.1f %12d\n", "oracle where posed mesh boxes meet", filtered_us, "-",
              oracle_us / filtered_us, box_filtered_disagreements);
  for (const Variant& v : variants) {
    std::printf("%-45s %18.2f %18.2f %14.0f %12d\n", v.name.c_str(), v.us_per_config, v.is_free_us_per_config,
                oracle_us / v.us_per_config, v.disagreements);
  }
  std::printf("\nworld vs the box-filtered oracle: %.0fx\n", filtered_us / main.us_per_config);
  std::printf("goals: %.2f us per configuration (goal < 20: %s); %.0fx faster than the oracle (goal >= 10x: %s); "
              "answers agree on every configuration: %s\n",
              main.us_per_config, main.us_per_config < 20 ? "met" : "MISSED", ratio, ratio >= 10 ? "met" : "MISSED",
              total_disagreements == 0 ? "yes" : "NO");
  std::printf("whole run: %.1f s\n", run_seconds);

  if (!config.json_path.empty()) {
    Json out;
    out["benchmark"] = "collision_bench";
    out["mode"] = config.quick ? "quick" : "full";
    out["seed"] = kSeed;
    out["hardware_threads"] = std::thread::hardware_concurrency();
    out["configurations"] = n;
    out["robot"] = {{"links", links}, {"triangles", robot_triangles}};
    out["scene"] = scene;
    out["outcomes"] = {{"free", free}, {"static_hit", static_hits}, {"objects_penetrated", object_hits}};
    out["timing_rule"] = "median over passes of (pass time / configurations); the oracle: one pass";
    out["oracle_us_per_configuration"] = oracle_us;
    out["box_filtered_oracle"] = {{"us_per_configuration", filtered_us},
                                  {"speedup_over_oracle", oracle_us / filtered_us},
                                  {"disagreements", box_filtered_disagreements}};
    Json list = Json::array();
    for (const Variant& v : variants) {
      list.push_back({{"name", v.name},
                      {"embree_min_triangles", v.options.embree_min_triangles},
                      {"penetrations_us_per_configuration", v.us_per_config},
                      {"is_free_us_per_configuration", v.is_free_us_per_config},
                      {"passes", v.passes},
                      {"speedup_over_oracle", oracle_us / v.us_per_config},
                      {"disagreements", v.disagreements}});
    }
    out["world"] = list;
    out["goals"] = {{"under_20us_met", main.us_per_config < 20},
                    {"speedup_10x_met", ratio >= 10},
                    {"agree_on_every_configuration", total_disagreements == 0}};
    out["run_seconds"] = run_seconds;
    if (!pushgrasp::bench::WriteJsonAtomically("collision_bench", config.json_path, out)) return 1;
  }
  return total_disagreements == 0 && box_filtered_disagreements == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  RunConfig config;
  if (!ParseArguments(argc, argv, config)) return 2;
  try {
    return Run(config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "collision_bench: error: %s\n", e.what());
    return 1;
  }
}
