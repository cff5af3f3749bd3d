/// region_bench: "is the object's uncertainty inside the goal region?" decided exactly
/// (outer(U) ⊆ G, one CertainlyInside call) against the paper's check of N sampled poses,
/// on the same inputs in one run, plus the PolygonSet operations behind G at realistic sizes.
/// Prints tables to stdout; `--json PATH` also writes the results as JSON. See bench/README.md.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench_io.hpp"
#include "geometry/polygon_set.hpp"
#include "regions/goal_region.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/sliced_region.hpp"
#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"
#include "regions/workspace_volume.hpp"

namespace {

using pushgrasp::geometry::Bound;
using pushgrasp::geometry::PolygonSet;
using pushgrasp::geometry::Vec2;
using pushgrasp::regions::GoalRegionInner;
using pushgrasp::regions::InUncertaintyEllipsoid;
using pushgrasp::regions::MahalanobisRadius;
using pushgrasp::mechanics::ObjectShape;
using pushgrasp::regions::PoseGaussian;
using pushgrasp::regions::Slice;
using pushgrasp::regions::SlicedRegion;
using GoalRegion = pushgrasp::regions::InnerRegion<pushgrasp::geometry::frames::World>;
using Uncertainty = pushgrasp::regions::OuterRegion<pushgrasp::geometry::frames::World>;
using pushgrasp::regions::CertainlyInside;
using pushgrasp::regions::SupportSurface;
using pushgrasp::regions::SweptFootprintPiecesOuter;
using pushgrasp::regions::ThetaInterval;
using pushgrasp::regions::UncertaintyOptions;
using pushgrasp::regions::UncertaintyRegionOuter;
using pushgrasp::regions::VolumeOuter;
using pushgrasp::regions::WorkspaceVolume;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

constexpr double kTableSizeX = 1.2;
constexpr double kTableSizeY = 0.8;
constexpr double kSurfaceZ = 0.75;
constexpr double kSigmaXy = 0.01;
constexpr double kSigmaTheta = 0.05;
constexpr double kSweepTolerance = 2e-4;  // the library default, so the operations match G's build
constexpr std::array<std::size_t, 2> kSampleCounts = {100, 1000};
constexpr std::array<double, 5> kDeltasMm = {1, 2, 3, 4, 5};
constexpr std::uint64_t kSeed = 20240611;
// The first exit along a ray is found by stepping (so a later re-entry into G is not picked up)
// and then bisecting the last step down to 0.01 mm.
constexpr double kRayStep = 5e-3;
constexpr double kBisectionTolerance = 1e-5;
constexpr double kRayLimit = 2.0;  // past the table's diagonal: no translation of U is inside G there
// Sides of the polygons bracketing the true ellipse: gap to it <= 3.4 cm * (1 - cos(pi/256)) < 3 um.
constexpr int kTrueEllipseSides = 256;

struct RunConfig {
  bool quick = false;
  std::string json_path;
  double min_seconds = 0.2;
  int min_repetitions = 5;
  int cases_per_delta = 200;
};

using pushgrasp::bench::Timing;

/// TimeMedian with the run's repetition count and time budget.
template <class F>
Timing TimeMedian(const RunConfig& config, F&& run) {
  return pushgrasp::bench::TimeMedian(config.min_repetitions, config.min_seconds, std::forward<F>(run));
}

double ElapsedMs(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

PoseGaussian Estimate(double x, double y, double theta) {
  return {x, y, theta, kSigmaXy, kSigmaXy, kSigmaTheta};
}

struct ClutterObject {
  ObjectShape shape;
  PoseGaussian estimate;
};

/// Hand-picked poses: the nearest objects leave the goal's uncertainty a few centimetres of
/// slack, so G's boundary around U is shaped by clutter, and no two volumes overlap.
std::vector<ClutterObject> Clutter() {
  const ObjectShape tall_box = ObjectShape::Box(0.10, 0.06, 0.20);
  const ObjectShape square_box = ObjectShape::Box(0.08, 0.08, 0.15);
  return {
      {tall_box, Estimate(0.22, 0.05, 0.4)},
      {square_box, Estimate(-0.21, 0.10, 0.8)},
      {ObjectShape::Cylinder(0.035, 0.12), Estimate(0.05, 0.23, 0)},
      {ObjectShape::Cylinder(0.040, 0.12), Estimate(-0.05, -0.22, 0)},
      {tall_box, Estimate(0.20, -0.18, -0.6)},
      {ObjectShape::Cylinder(0.033, 0.12), Estimate(-0.24, -0.15, 0)},
      {square_box, Estimate(0.42, 0.22, 0.2)},
      {ObjectShape::Cylinder(0.038, 0.12), Estimate(-0.42, 0.25, 0)},
  };
}

struct Scene {
  PolygonSet table;
  std::vector<ClutterObject> clutter;
  WorkspaceVolume ngr;
  double ngr_build_ms = 0;
};

Scene BuildScene() {
  Scene scene;
  scene.table = PolygonSet::Rectangle({-kTableSizeX / 2, -kTableSizeY / 2}, {kTableSizeX / 2, kTableSizeY / 2});
  scene.clutter = Clutter();
  const Clock::time_point start = Clock::now();
  std::vector<WorkspaceVolume> volumes;
  for (const ClutterObject& o : scene.clutter) {
    volumes.push_back(VolumeOuter(o.shape, UncertaintyRegionOuter(o.shape, o.estimate), kSurfaceZ));
  }
  scene.ngr = WorkspaceVolume::UnionOf(volumes);
  scene.ngr_build_ms = ElapsedMs(start);
  return scene;
}

struct SampledPose {
  double x = 0, y = 0, theta = 0;
};

/// `count` poses from the estimate's Gaussian truncated to the true ellipsoid U (rejection).
std::vector<SampledPose> SampleUncertainty(const ObjectShape& shape, const PoseGaussian& e, std::size_t count,
                                           std::mt19937_64& rng) {
  std::normal_distribution<double> unit;
  std::vector<SampledPose> poses;
  poses.reserve(count);
  while (poses.size() < count) {
    const SampledPose p{e.x + e.sigma_x * unit(rng), e.y + e.sigma_y * unit(rng),
                        e.theta + e.sigma_theta * unit(rng)};
    if (InUncertaintyEllipsoid(shape, e, {}, p.x, p.y, p.theta)) poses.push_back(p);
  }
  return poses;
}

/// The paper's test: are the first `n` sampled poses all in G? Stops at the first one outside,
/// as a planner would.
bool FirstPosesInside(const GoalRegion& g, const std::vector<SampledPose>& poses, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!g.ContainsPose(poses[i].x, poses[i].y, poses[i].theta)) return false;
  }
  return true;
}

enum class TrueCrossing { kInside, kLeaves, kUndecided };

/// Whether the true ellipsoid U (not its sliced outer bound) leaves G, computed independently of
/// UncertaintyRegionOuter: the positions U reaches at the thetas of one G slice form a single
/// ellipse (cross-sections are concentric; the largest is at the dtheta nearest 0). Its inscribed
/// polygon not inside the slice proves U leaves G; circumscribed polygons inside every slice prove
/// it does not. Preconditions: sigma_theta > 0 and e.theta +- k sigma_theta inside (-pi, pi).
TrueCrossing ClassifyTrueUncertainty(const ObjectShape& shape, const PoseGaussian& e, const GoalRegion& g) {
  const double epsilon = UncertaintyOptions{}.epsilon;
  const bool symmetric = shape.IsRotationallySymmetric();
  const double k = MahalanobisRadius(epsilon, symmetric ? 2 : 3);
  const double half_width = k * e.sigma_theta;
  bool all_inside = true;
  for (const Slice& s : g.slices()) {
    double scale = 1;
    if (!symmetric) {
      const double lo = std::max(s.theta.lo - e.theta, -half_width);
      const double hi = std::min(s.theta.hi - e.theta, half_width);
      if (lo >= hi) continue;
      const double nearest = lo <= 0 && 0 <= hi ? 0.0 : std::min(std::abs(lo), std::abs(hi));
      scale = std::sqrt(1 - (nearest / half_width) * (nearest / half_width));
    }
    const Vec2 centre(e.x, e.y);
    const double a = k * e.sigma_x * scale, b = k * e.sigma_y * scale;
    if (!s.xy.Contains(PolygonSet::Ellipse(centre, a, b, kTrueEllipseSides, Bound::kInner))) {
      return TrueCrossing::kLeaves;
    }
    all_inside = all_inside && s.xy.Contains(PolygonSet::Ellipse(centre, a, b, kTrueEllipseSides, Bound::kOuter));
  }
  return all_inside ? TrueCrossing::kInside : TrueCrossing::kUndecided;
}

/// The first translation t along the unit `direction` at which CertainlyInside(U + t direction, G) turns
/// false, starting from t = 0 where it holds: located to kRayStep by stepping, then bisected to
/// kBisectionTolerance; the returned t is on the "not contained" side.
double FirstExit(const GoalRegion& g, const Uncertainty& u, const Vec2& direction) {
  double lo = 0, hi = kRayStep;
  while (CertainlyInside(u.Translated(hi * direction), g)) {
    lo = hi;
    hi += kRayStep;
    if (hi > kRayLimit) throw std::logic_error("FirstExit: U stays inside G beyond the table");
  }
  while (hi - lo > kBisectionTolerance) {
    const double mid = (lo + hi) / 2;
    (CertainlyInside(u.Translated(mid * direction), g) ? lo : hi) = mid;
  }
  return hi;
}

struct FalseAcceptRow {
  double delta_mm = 0;
  int cases = 0;
  int exact_accepts = 0;  // the exact test saying "contained": must stay 0
  int true_leaves = 0;
  int true_undecided = 0;
  std::array<int, kSampleCounts.size()> sampled_accepts{};
  std::array<int, kSampleCounts.size()> sampled_accepts_true_leaves{};
};

std::size_t TotalVertices(const SlicedRegion& r) {
  std::size_t n = 0;
  for (const Slice& s : r.slices()) n += s.xy.NumVertices();
  return n;
}

std::size_t MaxSliceVertices(const SlicedRegion& r) {
  std::size_t n = 0;
  for (const Slice& s : r.slices()) n = std::max(n, s.xy.NumVertices());
  return n;
}

/// The first slice of `r` whose interval contains theta (the region must have one).
const Slice& SliceAt(const SlicedRegion& r, double theta) {
  for (const Slice& s : r.slices()) {
    if (s.theta.Contains(theta)) return s;
  }
  throw std::logic_error("SliceAt: no slice contains theta " + std::to_string(theta));
}

struct ShapeReport {
  std::string shape;
  std::size_t g_slices = 0, g_vertices = 0, g_max_slice_vertices = 0;
  std::size_t u_slices = 0, u_vertices = 0;
  double g_build_ms = 0, u_build_ms = 0;
  Timing exact;
  std::array<Timing, kSampleCounts.size()> sampled;
  int inside_samples_rejected = 0;  // samples of a contained U that ContainsPose refuses: must be 0
  std::vector<FalseAcceptRow> rows;
};

/// One goal object with its goal region and uncertainty region, built once.
struct GoalCase {
  ObjectShape shape;
  PoseGaussian estimate;
  GoalRegion g;
  Uncertainty u;
  double g_build_ms = 0, u_build_ms = 0;
};

GoalCase BuildGoalCase(const ObjectShape& shape, const PoseGaussian& estimate, const Scene& scene) {
  GoalCase c{shape, estimate, {}, {}, 0, 0};
  Clock::time_point start = Clock::now();
  c.g = GoalRegionInner(shape, SupportSurface{scene.table, kSurfaceZ}, scene.ngr);
  c.g_build_ms = ElapsedMs(start);
  start = Clock::now();
  c.u = UncertaintyRegionOuter(shape, estimate);
  c.u_build_ms = ElapsedMs(start);
  if (!CertainlyInside(c.u, c.g)) throw std::logic_error("setup: U of " + shape.Describe() + " is not inside G at its start pose");
  return c;
}

ShapeReport BenchGoalShape(const GoalCase& goal, const RunConfig& config, std::mt19937_64& rng) {
  const GoalRegion& g = goal.g;
  const Uncertainty& u = goal.u;
  ShapeReport report;
  report.shape = goal.shape.Describe();
  report.g_build_ms = goal.g_build_ms;
  report.u_build_ms = goal.u_build_ms;
  report.g_slices = g.slices().size();
  report.g_vertices = TotalVertices(g.Untyped());
  report.g_max_slice_vertices = MaxSliceVertices(g.Untyped());
  report.u_slices = u.slices().size();
  report.u_vertices = TotalVertices(u.Untyped());

  bool contained = false;
  report.exact = TimeMedian(config, [&] { contained = CertainlyInside(u, g); });
  if (!contained) throw std::logic_error("exact test changed its answer between repetitions");

  const std::vector<SampledPose> poses = SampleUncertainty(goal.shape, goal.estimate, kSampleCounts.back(), rng);
  for (const SampledPose& p : poses) report.inside_samples_rejected += g.ContainsPose(p.x, p.y, p.theta) ? 0 : 1;
  for (std::size_t i = 0; i < kSampleCounts.size(); ++i) {
    bool all_inside = false;
    report.sampled[i] = TimeMedian(config, [&] { all_inside = FirstPosesInside(g, poses, kSampleCounts[i]); });
    if (all_inside != (report.inside_samples_rejected == 0)) {
      throw std::logic_error("sampled check disagrees with per-pose ContainsPose");
    }
  }

  for (const double delta_mm : kDeltasMm) report.rows.push_back({.delta_mm = delta_mm});
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int c = 0; c < config.cases_per_delta; ++c) {
    const double phi = angle(rng);
    const Vec2 direction(std::cos(phi), std::sin(phi));
    const double t_exit = FirstExit(g, u, direction);
    for (FalseAcceptRow& row : report.rows) {
      const Vec2 offset = (t_exit + row.delta_mm * 1e-3) * direction;
      PoseGaussian shifted = goal.estimate;
      shifted.x += offset.x();
      shifted.y += offset.y();
      ++row.cases;
      row.exact_accepts += CertainlyInside(u.Translated(offset), g) ? 1 : 0;
      const TrueCrossing truth = ClassifyTrueUncertainty(goal.shape, shifted, g);
      row.true_leaves += truth == TrueCrossing::kLeaves ? 1 : 0;
      row.true_undecided += truth == TrueCrossing::kUndecided ? 1 : 0;
      const std::vector<SampledPose> case_poses = SampleUncertainty(goal.shape, shifted, kSampleCounts.back(), rng);
      for (std::size_t i = 0; i < kSampleCounts.size(); ++i) {
        if (!FirstPosesInside(g, case_poses, kSampleCounts[i])) continue;
        ++row.sampled_accepts[i];
        row.sampled_accepts_true_leaves[i] += truth == TrueCrossing::kLeaves ? 1 : 0;
      }
    }
  }
  return report;
}

struct OperationReport {
  std::string name;
  std::vector<std::size_t> input_vertices;
  std::optional<std::size_t> result_vertices;  // none for a predicate
  Timing timing;
};

/// The PolygonSet operations GoalRegionInner and CertainlyInside perform, on the box's
/// inputs at the G slice that holds the estimate's orientation.
std::vector<OperationReport> BenchOperations(const GoalCase& box, const Scene& scene, const RunConfig& config) {
  const double theta = box.estimate.theta;
  const ThetaInterval interval = SliceAt(box.g.Untyped(), theta).theta;
  const std::vector<PolygonSet> pieces = SweptFootprintPiecesOuter(box.shape.FootprintOuter(), interval,
                                                                   box.shape.IsRotationallySymmetric(), kSweepTolerance);
  const PolygonSet sweep = PolygonSet::UnionOf(pieces);
  const PolygonSet reflected_sweep = sweep.Reflected();
  // Every clutter object stands on the table, so this equals the area G is built against.
  const PolygonSet ngr_area = scene.ngr.Footprint();
  const PolygonSet& u_slice = SliceAt(box.u.Untyped(), theta).xy;
  const PolygonSet& g_slice = SliceAt(box.g.Untyped(), theta).xy;

  std::vector<OperationReport> ops;
  PolygonSet result;
  auto bench = [&](std::string name, std::vector<std::size_t> inputs, auto&& run) {
    OperationReport op{std::move(name), std::move(inputs), {}, TimeMedian(config, [&] { result = run(); })};
    op.result_vertices = result.NumVertices();
    ops.push_back(std::move(op));
  };
  bench("Minkowski sum: U slice + swept footprint piece (convex)",
        {u_slice.NumVertices(), pieces.front().NumVertices()}, [&] { return u_slice.MinkowskiSum(pieces.front()); });
  bench("Minkowski sum: NGR area + reflected sweep", {ngr_area.NumVertices(), reflected_sweep.NumVertices()},
        [&] { return ngr_area.MinkowskiSum(reflected_sweep); });
  const PolygonSet grown_ngr = result;
  bench("Erosion: table - sweep", {scene.table.NumVertices(), sweep.NumVertices()},
        [&] { return scene.table.ErodedBy(sweep); });
  const PolygonSet eroded_table = result;
  bench("Difference: eroded table - grown NGR", {eroded_table.NumVertices(), grown_ngr.NumVertices()},
        [&] { return eroded_table.Difference(grown_ngr); });

  bool contained = false;
  OperationReport containment{"Containment: G slice contains U slice",
                              {g_slice.NumVertices(), u_slice.NumVertices()},
                              {},
                              TimeMedian(config, [&] { contained = g_slice.Contains(u_slice); })};
  if (!contained) throw std::logic_error("operations: the G slice does not contain the U slice");
  ops.push_back(std::move(containment));
  return ops;
}

double Rate(int count, int cases) { return cases > 0 ? static_cast<double>(count) / cases : 0.0; }

const char* const kBaselineNote =
    "Sampled check favours the baseline: poses are drawn before timing and only the N ContainsPose "
    "calls are timed; it stops at the first pose outside G.";

void PrintTables(const RunConfig& config, const Scene& scene, const std::vector<ShapeReport>& shapes,
                 const std::vector<OperationReport>& ops) {
  const PolygonSet ngr_area = scene.ngr.Footprint();
  std::printf("region_bench (%s): exact outer(U) in G vs N sampled poses\n", config.quick ? "quick" : "full");
  std::printf("scene: table %.2f x %.2f m at z = %.2f, %zu clutter objects (sigma %.2f m, %.2f rad); "
              "NGR %zu bands, footprint %zu polygons / %zu vertices, built in %.1f ms\n",
              kTableSizeX, kTableSizeY, kSurfaceZ, scene.clutter.size(), kSigmaXy, kSigmaTheta,
              scene.ngr.bands().size(), ngr_area.NumPolygons(), ngr_area.NumVertices(), scene.ngr_build_ms);
  std::printf("timing: median per call, >= %d repetitions and >= %.2f s each\n%s\n\n", config.min_repetitions,
              config.min_seconds, kBaselineNote);

  std::printf("%-26s %8s %8s %10s %8s %8s %10s %9s\n", "shape", "G slices", "G verts", "max/slice", "U slices",
              "U verts", "G build ms", "U build ms");
  for (const ShapeReport& s : shapes) {
    std::printf("%-26s %8zu %8zu %10zu %8zu %8zu %10.1f %9.2f\n", s.shape.c_str(), s.g_slices, s.g_vertices,
                s.g_max_slice_vertices, s.u_slices, s.u_vertices, s.g_build_ms, s.u_build_ms);
  }

  std::printf("\n%-26s %10s %10s %10s %11s %12s %7s\n", "containment (U inside G)", "exact us", "N=100 us",
              "N=1000 us", "exact/N=100", "exact/N=1000", "goal");
  for (const ShapeReport& s : shapes) {
    const double r100 = s.exact.median_us / s.sampled[0].median_us;
    const double r1000 = s.exact.median_us / s.sampled[1].median_us;
    std::printf("%-26s %10.1f %10.1f %10.1f %11.3f %12.3f %7s\n", s.shape.c_str(), s.exact.median_us,
                s.sampled[0].median_us, s.sampled[1].median_us, r100, r1000, r1000 <= 1 ? "met" : "MISSED");
  }
  std::printf("(goal: exact no slower than the 1000-sample check; samples of the contained U that "
              "ContainsPose rejected: ");
  for (const ShapeReport& s : shapes) std::printf("%d ", s.inside_samples_rejected);
  std::printf("- must be 0)\n");

  std::printf("\nfalse accepts: outer(U) moved delta past its first exit from G along a random direction\n");
  std::printf("%-26s %6s %6s %13s %13s %15s %15s %17s\n", "shape", "delta", "cases", "exact accepts", "true U leaves",
              "N=100 accepts", "N=1000 accepts", "N=1000 acc|leaves");
  for (const ShapeReport& s : shapes) {
    for (const FalseAcceptRow& r : s.rows) {
      char leaves[32], acc100[32], acc1000[32], acc_leaves[32];
      std::snprintf(leaves, sizeof leaves, "%d (+%d ?)", r.true_leaves, r.true_undecided);
      std::snprintf(acc100, sizeof acc100, "%d (%.0f%%)", r.sampled_accepts[0],
                    100 * Rate(r.sampled_accepts[0], r.cases));
      std::snprintf(acc1000, sizeof acc1000, "%d (%.0f%%)", r.sampled_accepts[1],
                    100 * Rate(r.sampled_accepts[1], r.cases));
      std::snprintf(acc_leaves, sizeof acc_leaves, "%d / %d", r.sampled_accepts_true_leaves[1], r.true_leaves);
      std::printf("%-26s %3.0f mm %6d %13d %13s %15s %15s %17s\n", s.shape.c_str(), r.delta_mm, r.cases,
                  r.exact_accepts, leaves, acc100, acc1000, acc_leaves);
    }
  }

  std::printf("\n%-56s %16s %8s %12s %6s\n", "operation (box, G slice at the estimate's theta)", "input verts",
              "result", "median us", "reps");
  for (const OperationReport& op : ops) {
    std::string inputs;
    for (const std::size_t n : op.input_vertices) inputs += (inputs.empty() ? "" : " + ") + std::to_string(n);
    const std::string result = op.result_vertices ? std::to_string(*op.result_vertices) : "-";
    std::printf("%-56s %16s %8s %12.1f %6d\n", op.name.c_str(), inputs.c_str(), result.c_str(), op.timing.median_us,
                op.timing.repetitions);
  }
}

Json TimingJson(const Timing& t) { return {{"median_us", t.median_us}, {"repetitions", t.repetitions}}; }

Json ResultsJson(const RunConfig& config, const Scene& scene, const std::vector<ShapeReport>& shapes,
                 const std::vector<OperationReport>& ops) {
  const PolygonSet ngr_area = scene.ngr.Footprint();
  Json clutter = Json::array();
  for (const ClutterObject& o : scene.clutter) {
    clutter.push_back({{"shape", o.shape.Describe()}, {"x", o.estimate.x}, {"y", o.estimate.y},
                       {"theta", o.estimate.theta}});
  }
  Json out;
  out["benchmark"] = "region_bench";
  out["mode"] = config.quick ? "quick" : "full";
  out["seed"] = kSeed;
  out["timing_rule"] = {{"statistic", "median per call"},
                        {"min_repetitions", config.min_repetitions},
                        {"min_seconds", config.min_seconds}};
  out["notes"] = {kBaselineNote,
                  "false-accept cases: U is moved delta beyond the first translation (bisected to 0.01 mm) "
                  "along a random direction at which outer(U) leaves G; the same directions serve every delta"};
  out["scene"] = {{"table_size_m", {kTableSizeX, kTableSizeY}},
                  {"surface_z", kSurfaceZ},
                  {"sigma_xy", kSigmaXy},
                  {"sigma_theta", kSigmaTheta},
                  {"clutter", clutter},
                  {"ngr_bands", scene.ngr.bands().size()},
                  {"ngr_footprint_polygons", ngr_area.NumPolygons()},
                  {"ngr_footprint_vertices", ngr_area.NumVertices()},
                  {"ngr_build_ms", scene.ngr_build_ms}};
  Json shape_list = Json::array();
  for (const ShapeReport& s : shapes) {
    Json rows = Json::array();
    for (const FalseAcceptRow& r : s.rows) {
      Json sampled = Json::object();
      for (std::size_t i = 0; i < kSampleCounts.size(); ++i) {
        sampled[std::to_string(kSampleCounts[i])] = {
            {"false_accepts", r.sampled_accepts[i]},
            {"rate", Rate(r.sampled_accepts[i], r.cases)},
            {"false_accepts_where_true_U_leaves", r.sampled_accepts_true_leaves[i]}};
      }
      rows.push_back({{"delta_mm", r.delta_mm},
                      {"cases", r.cases},
                      {"exact_accepts", r.exact_accepts},
                      {"true_U_leaves_G", r.true_leaves},
                      {"true_U_undecided", r.true_undecided},
                      {"sampled", sampled}});
    }
    Json sampled = Json::object();
    Json ratio = Json::object();
    for (std::size_t i = 0; i < kSampleCounts.size(); ++i) {
      sampled[std::to_string(kSampleCounts[i])] = TimingJson(s.sampled[i]);
      ratio[std::to_string(kSampleCounts[i])] = s.exact.median_us / s.sampled[i].median_us;
    }
    shape_list.push_back({{"shape", s.shape},
                          {"goal_region", {{"slices", s.g_slices},
                                           {"vertices", s.g_vertices},
                                           {"max_slice_vertices", s.g_max_slice_vertices},
                                           {"build_ms", s.g_build_ms}}},
                          {"uncertainty_region", {{"slices", s.u_slices},
                                                  {"vertices", s.u_vertices},
                                                  {"build_ms", s.u_build_ms}}},
                          {"exact_contains", TimingJson(s.exact)},
                          {"sampled_check", sampled},
                          {"ratio_exact_over_sampled", ratio},
                          {"goal_exact_not_slower_than_1000", s.exact.median_us <= s.sampled[1].median_us},
                          {"inside_samples_rejected", s.inside_samples_rejected},
                          {"false_accepts", rows}});
  }
  out["shapes"] = shape_list;
  Json op_list = Json::array();
  for (const OperationReport& op : ops) {
    op_list.push_back({{"operation", op.name},
                       {"input_vertices", op.input_vertices},
                       {"result_vertices", op.result_vertices ? Json(*op.result_vertices) : Json()},
                       {"timing", TimingJson(op.timing)}});
  }
  out["operations"] = op_list;
  return out;
}

bool WriteJsonAtomically(const std::string& path, const Json& json) {
  return pushgrasp::bench::WriteJsonAtomically("region_bench", path, json);
}

/// Parses the command line; reports every problem (as "region_bench: error: ...") and returns
/// false if there was one.
bool ParseArguments(int argc, char** argv, RunConfig& config) {
  pushgrasp::bench::BenchArguments args;
  const bool ok = pushgrasp::bench::ParseBenchArguments("region_bench", argc, argv, {}, &args);
  config.quick = args.quick;
  config.json_path = args.json_path;
  if (config.quick) {
    config.min_seconds = 0.02;
    config.min_repetitions = 3;
    config.cases_per_delta = 20;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  RunConfig config;
  if (!ParseArguments(argc, argv, config)) return 2;
  try {
    const Scene scene = BuildScene();
    // Both goal objects start in the free space the clutter leaves around (0, 0.02).
    const GoalCase box = BuildGoalCase(ObjectShape::Box(0.10, 0.06, 0.20), Estimate(0.0, 0.02, 0.3), scene);
    const GoalCase cylinder = BuildGoalCase(ObjectShape::Cylinder(0.033, 0.12), Estimate(0.0, 0.02, 0.0), scene);
    std::mt19937_64 rng(kSeed);
    const std::vector<ShapeReport> shapes = {BenchGoalShape(box, config, rng), BenchGoalShape(cylinder, config, rng)};
    const std::vector<OperationReport> ops = BenchOperations(box, scene, config);

    PrintTables(config, scene, shapes, ops);
    if (!config.json_path.empty() && !WriteJsonAtomically(config.json_path, ResultsJson(config, scene, shapes, ops))) {
      return 1;
    }
    int disagreements = 0;
    for (const ShapeReport& s : shapes) {
      disagreements += s.inside_samples_rejected;
      for (const FalseAcceptRow& r : s.rows) disagreements += r.exact_accepts;
    }
    if (disagreements > 0) {
      std::fprintf(stderr, "region_bench: error: %d disagreements between the exact test and the truth\n",
                   disagreements);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "region_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
