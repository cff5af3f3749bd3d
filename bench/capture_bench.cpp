/// capture_bench: our push-grasp capture regions (closed form for the can, boundary tracing for
/// the box) against the paper's method (simulate a grid of start poses and keep the captured
/// cells), side by side in one run: time, area, and soundness against finer simulation.
/// Prints tables to stdout; `--json PATH` also writes the results as JSON. See bench/README.md.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <sys/resource.h>
#include <tbb/parallel_for.h>

#include <nlohmann/json.hpp>

#include "bench/bench_io.hpp"
#include "geometry/polygon_set.hpp"
#include "planner/io/hand_file.hpp"
#include "regions/box_capture.hpp"
#include "regions/capture_region.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/sliced_region.hpp"
#include "regions/sweep_capture.hpp"

namespace {

using pushgrasp::geometry::PolygonSet;
using pushgrasp::geometry::PolygonWithHoles2d;
using pushgrasp::geometry::Ring2d;
using pushgrasp::geometry::Vec2;
using HandCaptureRegion = pushgrasp::regions::CaptureRegion<pushgrasp::geometry::frames::Hand>;
using pushgrasp::mechanics::HandGeometry;
using pushgrasp::mechanics::ObjectShape;
using pushgrasp::mechanics::PusherProfile;
using pushgrasp::regions::PushGraspCapture;
using pushgrasp::regions::PushGraspCaptureRegionInner;
using pushgrasp::mechanics::PushOutcome;
using pushgrasp::mechanics::PushParameterRanges;
using pushgrasp::mechanics::PushParameters;
using pushgrasp::mechanics::RoundedPolygon;
using pushgrasp::mechanics::SimulatedPose;
using pushgrasp::mechanics::SimulatePush;
using pushgrasp::mechanics::SimulationOptions;
using pushgrasp::regions::BoxCaptureOptions;
using pushgrasp::regions::CaptureTrace;
using pushgrasp::regions::CaptureTraceStore;
using pushgrasp::regions::CaptureOptions;
using pushgrasp::regions::Slice;
using pushgrasp::regions::SweepCapture;
using pushgrasp::regions::SlicedRegion;
using pushgrasp::regions::ThetaInterval;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

constexpr double kPushDistance = 0.15;
constexpr double kSecondDistance = 0.10;  // d' of the cached box query
constexpr double kCylinderSlack = 1e-4;   // the simulator's step error; the box region already subtracts it
constexpr double kBoxSliceMiddle = M_PI / 36;  // the benchmarked slice is the default one holding it: [0, pi/18]
constexpr int kPosesPerCell = 4;
// The box's 36 default slices reduce to 9 up to its half-turn and the hand's mirror symmetry: our
// Region(d) traces 9, and a grid method can simulate the same 9; per-aperture grid times are
// the one benchmarked slice's time times this.
constexpr int kRepresentativeSlices = 9;
constexpr std::uint64_t kSeed = 20240612;

struct GridPlan {
  double cell = 0;          // m
  int soundness_cells = 0;  // captured cells re-simulated; 0: all of them
};

struct RunConfig {
  bool quick = false;
  std::string json_path;
  std::string hand_path = PUSHGRASP_SOURCE_DATA_DIR "/hands/barrett.yaml";
  std::vector<double> can_apertures = {0.10, 0.16, 0.24};
  std::vector<double> box_apertures = {0.16, 0.20, 0.24};
  std::vector<GridPlan> grids = {{5e-3, 0}, {1e-3, 500}};
  bool full_region = true;  // boxes: also time a fresh Region(d) on every slice (a minute each)
  bool grids_and_cases = true;  // false with --cold-only
  // The cold box: push-grasp regions at these apertures (the hand's, when empty) plus the sweep
  // region, on these slices of the 36 (all when empty); --quick: one aperture and one slice.
  std::vector<double> cold_apertures;
  std::vector<int> cold_slices;
  int our_samples = 1000;
  double min_seconds = 0.2;
  int min_repetitions = 5;
};

using pushgrasp::bench::TimeMedian;
using pushgrasp::bench::Timing;

double ElapsedSeconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// One object, hand and aperture, with what every simulation of it needs.
struct Setup {
  ObjectShape shape;
  HandGeometry hand;
  double aperture = 0;
  PushParameterRanges ranges;
  RoundedPolygon footprint;
  PusherProfile profile;
  std::vector<PushParameters> extremes;
  double slack = 0;  // extra travel allowed over d when checking a capture

  Setup(const ObjectShape& s, const HandGeometry& h, double a)
      : shape(s),
        hand(h),
        aperture(a),
        ranges(PushParameterRanges::Defaults(s)),
        footprint(RoundedPolygon::Footprint(s)),
        profile(h.PushGraspProfile(a)),
        extremes(ranges.Extremes()),
        slack(s.IsRotationallySymmetric() ? kCylinderSlack : 0) {}

  bool IsBox() const { return !shape.IsRotationallySymmetric(); }
  std::string Name() const {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s a=%.2f", IsBox() ? "box" : "can", aperture);
    return buffer;
  }
};

/// The paper's capture test of one start pose: every parameter extreme captures within
/// `limit` of push travel (stopping at the first that does not); a start that penetrates the
/// hand is not captured. Adds the simulations run to `simulations`.
bool CapturedWithin(const Setup& setup, double x, double y, double theta, double limit, long& simulations) {
  SimulationOptions options;
  options.max_travel = limit;
  options.record_trajectory = false;
  for (const PushParameters& params : setup.extremes) {
    ++simulations;
    try {
      const auto result = SimulatePush(setup.footprint, SimulatedPose{0, x, y, theta}, setup.profile, params, options);
      if (result.outcome != PushOutcome::kCaptured || result.capture_travel > limit) return false;
    } catch (const std::invalid_argument& e) {
      if (std::string_view(e.what()).find("penetrates") == std::string_view::npos) throw;
      return false;
    }
  }
  return true;
}

/// Distance from p to the boundary of a polygon set given by its rings.
double DistanceToBoundary(const std::vector<PolygonWithHoles2d>& polygons, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  auto ring_distance = [&](const Ring2d& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2& a = ring[i];
      const Vec2& b = ring[(i + 1) % ring.size()];
      const Vec2 ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      best = std::min(best, (a + t * ab - p).norm());
    }
  };
  for (const PolygonWithHoles2d& polygon : polygons) {
    ring_distance(polygon.outer);
    for (const Ring2d& hole : polygon.holes) ring_distance(hole);
  }
  return best;
}

/// The bounding rectangle of where capture is possible: x in +-(a/2 + bounding radius), y from
/// 0 to finger_length + bounding radius + d.
struct GridBounds {
  double x_half = 0, y_max = 0;
};

GridBounds BoundsOf(const Setup& setup) {
  const double r = setup.shape.BoundingRadius();
  return {setup.aperture / 2 + r, setup.hand.finger_length + r + kPushDistance};
}

struct GridReport {
  double cell = 0;
  long cells = 0;       // in the whole rectangle
  long captured_cells = 0;
  long simulations = 0;
  double seconds = 0;
  double area = 0;      // captured cells x cell area
  // Soundness: captured cells re-simulated at kPosesPerCell random poses inside the cell (boxes:
  // theta random in the slice; and again at the grid's theta, to separate the two effects).
  int checked_cells = 0;
  int disagreeing_cells = 0;
  int checked_cells_fixed_theta = 0;
  int disagreeing_cells_fixed_theta = 0;
  double soundness_seconds = 0;
  // Tightness against ours: captured cell centres outside our region.
  long centres_outside_ours = 0;
  double max_outside_ours = 0;  // m, largest distance of such a centre from our region
  std::vector<Vec2> captured;  // centres
};

/// The paper's method on one orientation: every cell centre of the grid over BoundsOf(setup) is
/// simulated; captured cells are those whose centre is captured within d at every extreme.
GridReport RunGrid(const Setup& setup, const GridPlan& plan, double theta) {
  GridReport g;
  g.cell = plan.cell;
  const GridBounds b = BoundsOf(setup);
  const long nx = static_cast<long>(std::ceil(2 * b.x_half / plan.cell - 1e-9));
  const long ny = static_cast<long>(std::ceil(b.y_max / plan.cell - 1e-9));
  g.cells = nx * ny;
  const Clock::time_point start = Clock::now();
  for (long j = 0; j < ny; ++j) {
    const double y = (static_cast<double>(j) + 0.5) * plan.cell;
    for (long i = 0; i < nx; ++i) {
      const double x = (static_cast<double>(i) - static_cast<double>(nx) / 2 + 0.5) * plan.cell;
      if (CapturedWithin(setup, x, y, theta, kPushDistance, g.simulations)) {
        ++g.captured_cells;
        g.captured.emplace_back(x, y);
      }
    }
  }
  g.seconds = ElapsedSeconds(start);
  g.area = static_cast<double>(g.captured_cells) * plan.cell * plan.cell;
  return g;
}

/// Soundness of the grid: each checked captured cell is simulated at kPosesPerCell uniform poses
/// inside it, at theta uniform in the slice (`vary_theta`, boxes) or at the grid's own theta;
/// it disagrees if one is not captured within d + slack. Returns {checked, disagreeing}.
std::pair<int, int> CheckGridSoundness(const Setup& setup, const GridPlan& plan, const ThetaInterval& slice,
                                       double grid_theta, bool vary_theta, const GridReport& g,
                                       std::mt19937_64& rng) {
  std::vector<std::size_t> order(g.captured.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (plan.soundness_cells > 0 && order.size() > static_cast<std::size_t>(plan.soundness_cells)) {
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(static_cast<std::size_t>(plan.soundness_cells));
  }
  std::uniform_real_distribution<double> offset(-plan.cell / 2, plan.cell / 2);
  std::uniform_real_distribution<double> angle(slice.lo, slice.hi);
  long simulations = 0;
  int disagreeing = 0;
  for (const std::size_t index : order) {
    const Vec2& c = g.captured[index];
    bool agrees = true;
    for (int k = 0; k < kPosesPerCell && agrees; ++k) {
      const double theta = vary_theta ? angle(rng) : grid_theta;
      agrees = CapturedWithin(setup, c.x() + offset(rng), c.y() + offset(rng), theta, kPushDistance + setup.slack,
                              simulations);
    }
    disagreeing += agrees ? 0 : 1;
  }
  return {static_cast<int>(order.size()), disagreeing};
}

void CompareWithOurs(const PolygonSet& ours, GridReport& g) {
  const std::vector<PolygonWithHoles2d> rings = ours.ToDoubles();
  for (const Vec2& c : g.captured) {
    if (ours.ContainsPoint(c)) continue;
    ++g.centres_outside_ours;
    g.max_outside_ours = std::max(g.max_outside_ours, DistanceToBoundary(rings, c));
  }
}

struct OurReport {
  std::string method;
  double tolerance = 0;
  Timing time;     // can: PushGraspCaptureRegionInner; box: fresh PushGraspCapture + RegionOver(d, slice)
  Timing cached_slice;  // box: RegionOver(d', slice) again on that object (its traces cached)
  double area = 0; // m^2, the slice polygon
  int simulations = 0;  // box traces behind the timed call
  // Soundness: uniform samples inside our region (boxes: theta uniform in the slice).
  int samples = 0;
  int failures = 0;
  double max_failure_depth = 0;  // m, deepest failing sample's distance to our region's boundary
  double soundness_seconds = 0;
  // Boxes, per aperture: a fresh Region(d) on all slices, then Region(d') with the traces cached.
  double full_region_ms = 0;
  int full_region_simulations = 0;
  int full_region_slices = 0;
  Timing cached_region;
};

/// Uniform samples inside `polygon` (rejection in its bounding box), each checked as in the
/// paper's test within d + slack.
void CheckOurSoundness(const Setup& setup, const PolygonSet& polygon, const ThetaInterval& slice, int samples,
                       OurReport& ours, std::mt19937_64& rng) {
  if (polygon.IsEmpty()) return;
  const auto box = polygon.Bounds();
  const std::vector<PolygonWithHoles2d> rings = polygon.ToDoubles();
  std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
  std::uniform_real_distribution<double> angle(slice.lo, slice.hi);
  long simulations = 0;
  const Clock::time_point start = Clock::now();
  while (ours.samples < samples) {
    const Vec2 p(ux(rng), uy(rng));
    if (!polygon.ContainsPoint(p)) continue;
    const double theta = setup.IsBox() ? angle(rng) : 0.0;
    ++ours.samples;
    if (CapturedWithin(setup, p.x(), p.y(), theta, kPushDistance + setup.slack, simulations)) continue;
    ++ours.failures;
    ours.max_failure_depth = std::max(ours.max_failure_depth, DistanceToBoundary(rings, p));
  }
  ours.soundness_seconds = ElapsedSeconds(start);
}

struct CaseReport {
  std::string name;
  bool box = false;
  std::string shape;
  double aperture = 0;
  ThetaInterval slice;  // where the areas and soundness are measured (the can: the full circle)
  double grid_theta = 0;
  OurReport ours;
  std::vector<GridReport> grids;
};

const Slice& SliceAt(const SlicedRegion& r, double theta) {
  for (const Slice& s : r.slices()) {
    if (s.theta.Contains(theta)) return s;
  }
  throw std::logic_error("no slice of the capture region contains theta " + std::to_string(theta));
}

CaseReport RunCase(const Setup& setup, const RunConfig& config, std::mt19937_64& rng) {
  CaseReport report;
  report.name = setup.Name();
  report.box = setup.IsBox();
  report.shape = setup.shape.Describe();
  report.aperture = setup.aperture;
  OurReport& ours = report.ours;
  HandCaptureRegion region;
  if (!setup.IsBox()) {
    ours.time = TimeMedian(config.min_repetitions, config.min_seconds, [&] {
      region = PushGraspCaptureRegionInner(setup.shape, setup.hand, setup.aperture, kPushDistance, setup.ranges);
    });
    report.grid_theta = 0;
  } else {
    // One slice from a fresh object: the traces of that slice and its polygon work.
    const ThetaInterval probe{kBoxSliceMiddle - 1e-3, kBoxSliceMiddle + 1e-3};
    {
      const PushGraspCapture capture(setup.shape, setup.hand, setup.aperture, setup.ranges);
      const Clock::time_point start = Clock::now();
      region = capture.RegionOver(kPushDistance, probe);
      ours.time = {ElapsedSeconds(start) * 1e6, 1};
      ours.simulations = capture.Simulations();
      ours.cached_slice = TimeMedian(config.min_repetitions, config.min_seconds,
                                     [&] { (void)capture.RegionOver(kSecondDistance, probe); });
    }
    if (config.full_region) {
      const PushGraspCapture capture(setup.shape, setup.hand, setup.aperture, setup.ranges);
      const Clock::time_point start = Clock::now();
      const HandCaptureRegion full = capture.Region(kPushDistance);
      ours.full_region_ms = ElapsedSeconds(start) * 1e3;
      ours.full_region_simulations = capture.Simulations();
      ours.full_region_slices = static_cast<int>(full.region.slices().size());
      ours.cached_region = TimeMedian(config.min_repetitions, config.min_seconds,
                                      [&] { (void)capture.Region(kSecondDistance); });
      std::fprintf(stderr, "capture_bench: %s, full Region(d): %.1f s\n", report.name.c_str(),
                   ours.full_region_ms * 1e-3);
    }
    report.grid_theta = kBoxSliceMiddle;
  }
  const Slice& slice = SliceAt(region.region.Untyped(), report.grid_theta);
  report.slice = slice.theta;
  if (setup.IsBox()) report.grid_theta = (slice.theta.lo + slice.theta.hi) / 2;
  ours.method = region.method;
  ours.tolerance = region.tolerance;
  ours.area = slice.xy.Area();
  CheckOurSoundness(setup, slice.xy, slice.theta, config.our_samples, ours, rng);

  for (const GridPlan& plan : config.grids) {
    GridReport g = RunGrid(setup, plan, report.grid_theta);
    const Clock::time_point start = Clock::now();
    std::tie(g.checked_cells, g.disagreeing_cells) =
        CheckGridSoundness(setup, plan, slice.theta, report.grid_theta, setup.IsBox(), g, rng);
    if (setup.IsBox()) {
      std::tie(g.checked_cells_fixed_theta, g.disagreeing_cells_fixed_theta) =
          CheckGridSoundness(setup, plan, slice.theta, report.grid_theta, false, g, rng);
    }
    g.soundness_seconds = ElapsedSeconds(start);
    CompareWithOurs(slice.xy, g);
    std::fprintf(stderr, "capture_bench: %s, %.0f mm grid: %.1f s, %ld captured cells\n", report.name.c_str(),
                 plan.cell * 1e3, g.seconds, g.captured_cells);
    report.grids.push_back(std::move(g));
  }
  return report;
}

double Fraction(long count, long total) {
  return total > 0 ? static_cast<double>(count) / static_cast<double>(total) : 0.0;
}

/// Our time (seconds) that the grid times are compared with: a can's whole region, a box's
/// slice from a fresh object.
double OurSeconds(const CaseReport& c) { return c.ours.time.median_us * 1e-6; }

/// The finest grid's time for a whole aperture: the can's grid; the box's slice times
/// kRepresentativeSlices.
double FineGridSecondsPerAperture(const CaseReport& c) {
  if (c.grids.empty()) return 0;
  return c.grids.back().seconds * (c.box ? kRepresentativeSlices : 1);
}

const char* const kComparisonNote =
    "Box: our time is one RegionOver(d) call for one slice on a fresh PushGraspCapture (its traces "
    "included); the grid is simulated at the slice's middle orientation only, while our region holds "
    "for every orientation in the slice. Both soundness checks count a pose as captured within "
    "d + slack (slack 0.1 mm for the can, the simulator's step error; 0 for the box). The grid runs "
    "on one thread; the box traces run their lateral samples in parallel (TBB, every hardware thread).";

std::string Ratio(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, value >= 100 ? "%.0f" : "%.3g", value);
  return buffer;
}

/// User plus system CPU time of the process so far (s).
double CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

/// The traces of one capture object, as they are made: a store that holds nothing to start with
/// (the objects stay cold) and keeps every trace it is given, by representative slice.
class RecordingStore : public CaptureTraceStore {
 public:
  using Traces = std::map<long long, std::pair<std::vector<double>, std::vector<double>>>;  // x, T by slice

  std::optional<CaptureTrace> Load(const ThetaInterval&) const override { return std::nullopt; }
  void Save(const CaptureTrace& trace) const override {
    const std::lock_guard<std::mutex> lock(mutex_);
    traces_[std::llround(trace.theta.lo * 1e9)] = {trace.x, trace.top};
  }
  Traces traces() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return traces_;
  }

 private:
  mutable std::mutex mutex_;
  mutable Traces traces_;
};

/// One way of computing the cold box's regions, timed.
struct ColdRun {
  std::string method;
  double wall_s = 0, cpu_s = 0;
  long long simulations = 0;     // BoxCapture's count: an upper bound (a failing line stops early)
  std::vector<double> areas;     // per (region, slice), in the order of ColdBox's loops
  std::vector<RecordingStore::Traces> traces;  // per region: every trace it made
  std::size_t regions = 0;
};

/// The cold box: the push-grasp regions of the juice box (0.10 x 0.06 x 0.20 m, default ranges)
/// at every aperture of the hand and its sweep region at the first aperture, for push distance
/// kPushDistance on every default slice, from fresh capture objects (no trace cached).
/// "serial": the regions one after another, each Region(d) slice after slice, each lateral
/// sample's orientations one after another (the method before parallel_orientations; only the
/// lateral samples of a trace run in parallel). "parallel": every (region, slice) pair a TBB task
/// on the same fresh objects, each lateral sample's orientation grid in parallel too. Both give
/// the same traces, hence the same areas (checked).
ColdRun RunColdBox(const HandGeometry& hand, const RunConfig& config, bool parallel) {
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(box);
  auto box_options = std::make_shared<BoxCaptureOptions>();
  box_options->parallel_orientations = parallel;
  CaptureOptions options;
  options.box = box_options;
  const std::vector<double> apertures = config.cold_apertures.empty() ? hand.apertures : config.cold_apertures;
  const std::vector<ThetaInterval> all = pushgrasp::regions::UniformSlicing(options.slices, false);
  std::vector<int> slices = config.cold_slices;
  if (slices.empty()) {
    for (int i = 0; i < static_cast<int>(all.size()); ++i) slices.push_back(i);
  }
  ColdRun run;
  run.method = parallel ? "parallel" : "serial";
  const double cpu_start = CpuSeconds();
  const Clock::time_point start = Clock::now();
  std::vector<PushGraspCapture> grasps;
  std::vector<std::shared_ptr<RecordingStore>> stores;
  for (const double a : apertures) {
    // An aperture the box cannot pass (0.08 m for the 6 cm side and 1.2 cm fingers) has no region.
    if (std::min(box.size_x(), box.size_y()) < a - 2 * hand.finger_radius) {
      stores.push_back(std::make_shared<RecordingStore>());
      grasps.emplace_back(box, hand, a, ranges, options, stores.back());
    }
  }
  stores.push_back(std::make_shared<RecordingStore>());
  const SweepCapture sweep(box, hand, apertures.front(), ranges, options, stores.back());
  const std::size_t regions = grasps.size() + 1, n = slices.size();
  run.areas.assign(regions * n, 0);
  run.regions = regions;
  auto region_slice = [&](std::size_t k) {
    const std::size_t r = k / n;
    const ThetaInterval& t = all[static_cast<std::size_t>(slices[k % n])];
    const ThetaInterval middle{(t.lo + t.hi) / 2 - 1e-6, (t.lo + t.hi) / 2 + 1e-6};
    const auto slice_area = [](const auto& region) {
      double area = 0;
      for (const Slice& s : region.region.Untyped().slices()) area += s.xy.Area();
      return area;
    };
    run.areas[k] = r < grasps.size() ? slice_area(grasps[r].RegionOver(kPushDistance, middle))
                                     : slice_area(sweep.RegionOver(kPushDistance, middle));
  };
  if (parallel) {
    tbb::parallel_for(std::size_t{0}, regions * n, region_slice);
  } else {
    for (std::size_t k = 0; k < regions * n; ++k) region_slice(k);
  }
  run.wall_s = ElapsedSeconds(start);
  run.cpu_s = CpuSeconds() - cpu_start;
  for (const PushGraspCapture& g : grasps) run.simulations += g.Simulations();
  run.simulations += sweep.Simulations();
  for (const auto& store : stores) run.traces.push_back(store->traces());
  std::fprintf(stderr, "capture_bench: cold box (%zu apertures + sweep, %zu slices), %s: %.1f s wall, %.1f s CPU\n",
               grasps.size(), n, run.method.c_str(), run.wall_s, run.cpu_s);
  return run;
}

struct ColdReport {
  std::vector<double> apertures;
  int slices = 0;
  std::vector<ColdRun> runs;  // serial, then parallel
  std::size_t regions = 0;    // push-grasp apertures the box passes, plus the sweep
  bool same_traces = false;   // every trace bit for bit
  bool same_regions = false;  // the traces, and the areas to kAreaAgreement
  double max_area_difference = 0;  // relative, over the (region, slice) pairs
  bool full = false;  // the goal set: every aperture of the hand and every slice
};

/// The areas of equal regions agree to this (relative): they are the double approximations of
/// lazy exact sums, which depend on what other operations have made exact before (the
/// schedules differ in that order), not on the regions.
constexpr double kAreaAgreement = 1e-9;

/// Compares the two runs' traces and areas, and says on stderr which differ.
void CompareColdRuns(ColdReport* report) {
  const ColdRun &a = report->runs[0], &b = report->runs[1];
  report->same_traces = a.traces == b.traces;
  for (std::size_t r = 0; r < a.traces.size() && r < b.traces.size(); ++r) {
    if (a.traces[r] == b.traces[r]) continue;
    for (const auto& [key, trace] : a.traces[r]) {
      const auto other = b.traces[r].find(key);
      if (other == b.traces[r].end() || other->second != trace) {
        std::fprintf(stderr, "capture_bench: region %zu: the trace of the slice at %.9f rad differs\n", r, key * 1e-9);
      }
    }
  }
  bool areas_agree = a.areas.size() == b.areas.size();
  for (std::size_t k = 0; k < std::min(a.areas.size(), b.areas.size()); ++k) {
    const double difference = std::abs(a.areas[k] - b.areas[k]) / std::max(std::abs(a.areas[k]), 1e-300);
    report->max_area_difference = std::max(report->max_area_difference, a.areas[k] == b.areas[k] ? 0.0 : difference);
    if (difference > kAreaAgreement) {
      std::fprintf(stderr, "capture_bench: (region, slice) %zu: areas %.17g and %.17g\n", k, a.areas[k], b.areas[k]);
      areas_agree = false;
    }
  }
  report->same_regions = report->same_traces && areas_agree;
}

ColdReport RunColdComparison(const HandGeometry& hand, const RunConfig& config) {
  ColdReport report;
  report.apertures = config.cold_apertures.empty() ? hand.apertures : config.cold_apertures;
  report.slices = config.cold_slices.empty() ? CaptureOptions{}.slices : static_cast<int>(config.cold_slices.size());
  report.runs.push_back(RunColdBox(hand, config, false));
  report.runs.push_back(RunColdBox(hand, config, true));
  report.regions = report.runs.back().regions;
  CompareColdRuns(&report);
  report.full = config.cold_apertures.empty() && config.cold_slices.empty();
  return report;
}

void PrintCold(const ColdReport& cold) {
  std::printf("\ncold box 0.10 x 0.06 x 0.20: %zu push-grasp apertures (of %zu; the others do not pass the box) + the "
              "sweep, %d slices each, fresh objects, d = %.2f m (%u hardware threads)\n",
              cold.regions - 1, cold.apertures.size(), cold.slices, kPushDistance, std::thread::hardware_concurrency());
  std::printf("%-10s %9s %9s %9s %12s %13s\n", "method", "wall s", "CPU s", "CPU/wall", "sims", "per region");
  for (const ColdRun& r : cold.runs) {
    std::printf("%-10s %9.1f %9.1f %9.2f %12lld %11.1f s\n", r.method.c_str(), r.wall_s, r.cpu_s,
                r.cpu_s / r.wall_s, r.simulations, r.wall_s / static_cast<double>(cold.regions));
  }
  const ColdRun &old_run = cold.runs.front(), &new_run = cold.runs.back();
  std::printf("serial/parallel: wall %sx, CPU %sx; traces %s, areas %s (largest relative difference %.2g); goal (9 "
              "apertures + sweep, 36 slices) < 60 s wall: %s\n",
              Ratio(old_run.wall_s / new_run.wall_s).c_str(), Ratio(old_run.cpu_s / new_run.cpu_s).c_str(),
              cold.same_traces ? "identical" : "DIFFER", cold.same_regions ? "agree" : "DIFFER", cold.max_area_difference,
              cold.full ? (new_run.wall_s < 60 ? "met" : "MISSED") : "not measured (a reduced set)");
}

Json ColdJson(const ColdReport& cold) {
  Json runs = Json::array();
  for (const ColdRun& r : cold.runs) {
    runs.push_back({{"method", r.method}, {"wall_s", r.wall_s}, {"cpu_s", r.cpu_s}, {"simulations", r.simulations}});
  }
  return {{"apertures", cold.apertures},
          {"regions", cold.regions},
          {"slices", cold.slices},
          {"push_distance_m", kPushDistance},
          {"runs", runs},
          {"identical_traces", cold.same_traces},
          {"identical_regions", cold.same_regions},
          {"max_relative_area_difference", cold.max_area_difference},
          {"ratio_wall_serial_over_parallel", cold.runs.front().wall_s / cold.runs.back().wall_s},
          {"goal_under_60s_wall_met", cold.full ? Json(cold.runs.back().wall_s < 60) : Json()}};
}


std::string Count(int count, int total) { return std::to_string(count) + "/" + std::to_string(total); }

void PrintTables(const RunConfig& config, const HandGeometry& hand, const std::vector<CaseReport>& cases,
                 double run_seconds) {
  std::printf("capture_bench (%s): capture regions vs the paper's grid of simulated start poses (%u hardware "
              "threads)\n",
              config.quick ? "quick" : "full", std::thread::hardware_concurrency());
  std::printf("hand %s (%s), push distance d = %.2f m (d' = %.2f m for cached queries), parameter ranges: "
              "PushParameterRanges::Defaults; a pose is captured if it is at every parameter extreme\n%s\n\n",
              hand.name.c_str(), config.hand_path.c_str(), kPushDistance, kSecondDistance, kComparisonNote);

  std::printf("%-12s %11s %10s %9s %6s %10s %10s\n", "ours", "time ms", "cached ms", "area cm2", "sims", "fail",
              "max depth");
  for (const CaseReport& c : cases) {
    char cached[32] = "-";
    if (c.box) std::snprintf(cached, sizeof cached, "%.2f", c.ours.cached_slice.median_us * 1e-3);
    std::printf("%-12s %11.3f %10s %9.2f %6d %10s %8.2fmm\n", c.name.c_str(), c.ours.time.median_us * 1e-3, cached,
                c.ours.area * 1e4, c.ours.simulations, Count(c.ours.failures, c.ours.samples).c_str(),
                c.ours.max_failure_depth * 1e3);
  }

  std::printf("\n%-12s %5s %8s %8s %9s %9s %11s %12s %12s %s\n", "grid", "cell", "time s", "sims", "area cm2",
              "disagree", "theta fixed", "grid/ours t", "ours/grid A", "captured outside ours");
  for (const CaseReport& c : cases) {
    for (const GridReport& g : c.grids) {
      char outside[48], cell[16];
      std::snprintf(cell, sizeof cell, "%.0fmm", g.cell * 1e3);
      std::snprintf(outside, sizeof outside, "%ld (max %.1f mm)", g.centres_outside_ours, g.max_outside_ours * 1e3);
      const std::string fixed = c.box ? Count(g.disagreeing_cells_fixed_theta, g.checked_cells_fixed_theta) : "-";
      std::printf("%-12s %5s %8.2f %8ld %9.2f %9s %11s %12s %12.3f %s\n", c.name.c_str(), cell, g.seconds,
                  g.simulations, g.area * 1e4, Count(g.disagreeing_cells, g.checked_cells).c_str(), fixed.c_str(),
                  Ratio(g.seconds / OurSeconds(c)).c_str(), c.ours.area / g.area, outside);
    }
  }

  bool any_full = false;
  for (const CaseReport& c : cases) any_full = any_full || c.ours.full_region_slices > 0;
  if (any_full) {
    std::printf("\n%-17s %13s %7s %7s %14s %14s %10s\n", "box, per aperture", "Region(d) ms", "slices", "sims",
                "Region(d') ms", "fine grid x9 s", "grid/ours");
    for (const CaseReport& c : cases) {
      if (c.ours.full_region_slices == 0) continue;
      std::printf("%-17s %13.0f %7d %7d %14.1f %14.0f %10s\n", c.name.c_str(), c.ours.full_region_ms,
                  c.ours.full_region_slices, c.ours.full_region_simulations, c.ours.cached_region.median_us * 1e-3,
                  FineGridSecondsPerAperture(c),
                  Ratio(FineGridSecondsPerAperture(c) / (c.ours.full_region_ms * 1e-3)).c_str());
    }
  }

  std::printf("\ngoals:\n");
  for (const CaseReport& c : cases) {
    const double fine_seconds = c.grids.empty() ? 0 : c.grids.back().seconds;
    const double fine_cell = c.grids.empty() ? 0 : c.grids.back().cell;
    const double speedup = fine_seconds / OurSeconds(c);
    const double ms = c.ours.time.median_us * 1e-3;
    if (!c.box) {
      std::printf("  %-12s region %.3f ms (goal < 1 ms: %s); %.0f mm grid / ours = %sx (goal >= 1000x: %s)\n",
                  c.name.c_str(), ms, ms < 1 ? "met" : "MISSED", fine_cell * 1e3, Ratio(speedup).c_str(),
                  speedup >= 1000 ? "met" : "MISSED");
      continue;
    }
    std::printf("  %-12s one slice %.0f ms fresh, %.2f ms cached; ", c.name.c_str(), ms,
                c.ours.cached_slice.median_us * 1e-3);
    if (c.ours.full_region_slices > 0) {
      const double cached_ms = c.ours.cached_region.median_us * 1e-3;
      std::printf("Region(d) %.0f ms fresh, %.1f ms cached (goal < 50 ms per aperture: %s fresh, %s cached); ",
                  c.ours.full_region_ms, cached_ms, c.ours.full_region_ms < 50 ? "met" : "MISSED",
                  cached_ms < 50 ? "met" : "MISSED");
    } else {
      std::printf("Region(d) not timed (goal < 50 ms per aperture, fresh: %s); ",
                  ms >= 50 ? "MISSED, one slice alone exceeds it" : "not measured");
    }
    std::printf("%.0f mm grid / ours = %sx per slice (goal >= 1000x: %s)", fine_cell * 1e3, Ratio(speedup).c_str(),
                speedup >= 1000 ? "met" : "MISSED");
    if (c.ours.full_region_slices > 0) {
      std::printf(", %sx per aperture",
                  Ratio(FineGridSecondsPerAperture(c) / (c.ours.full_region_ms * 1e-3)).c_str());
    }
    std::printf("\n");
  }
  std::printf("\nwhole run: %.0f s\n", run_seconds);
}

Json TimingJson(const Timing& t) { return {{"median_us", t.median_us}, {"repetitions", t.repetitions}}; }

Json ResultsJson(const RunConfig& config, const HandGeometry& hand, const std::vector<CaseReport>& cases,
                 double run_seconds) {
  Json out;
  out["benchmark"] = "capture_bench";
  out["mode"] = config.quick ? "quick" : "full";
  out["run_seconds"] = run_seconds;
  out["hardware_threads"] = std::thread::hardware_concurrency();
  out["seed"] = kSeed;
  out["hand"] = {{"file", config.hand_path}, {"name", hand.name}};
  out["push_distance_m"] = kPushDistance;
  out["second_distance_m"] = kSecondDistance;
  out["poses_per_cell"] = kPosesPerCell;
  out["timing_rule"] = {{"statistic", "median per call"},
                        {"min_repetitions", config.min_repetitions},
                        {"min_seconds", config.min_seconds},
                        {"box_slice_fresh", "one call on a fresh object (it takes seconds)"},
                        {"box_full_region_fresh", "one call on a fresh object"},
                        {"grids", "one pass"}};
  out["notes"] = {kComparisonNote,
                  "grid rectangle: x in +-(a/2 + bounding radius), y in [0, finger_length + bounding radius + d]; "
                  "a cell is captured if its centre is captured within d at every parameter extreme; a start "
                  "penetrating the hand is not captured",
                  "box per-aperture grid time: the benchmarked slice's grid time times 9 (the slices up to the "
                  "symmetries our Region(d) also uses)"};
  Json list = Json::array();
  for (const CaseReport& c : cases) {
    const OurReport& o = c.ours;
    Json ours = {{"method", o.method},
                 {"tolerance_m", o.tolerance},
                 {"time", TimingJson(o.time)},
                 {"time_ms", o.time.median_us * 1e-3},
                 {"area_m2", o.area},
                 {"simulations", o.simulations},
                 {"soundness", {{"samples", o.samples},
                                {"failures", o.failures},
                                {"failure_fraction", Fraction(o.failures, o.samples)},
                                {"max_failure_depth_m", o.max_failure_depth},
                                {"seconds", o.soundness_seconds}}}};
    if (c.box) {
      ours["cached_slice_second_distance"] = TimingJson(o.cached_slice);
      ours["cached_slice_second_distance_ms"] = o.cached_slice.median_us * 1e-3;
    }
    if (o.full_region_slices > 0) {
      ours["full_region"] = {{"fresh_ms", o.full_region_ms},
                             {"slices", o.full_region_slices},
                             {"simulations", o.full_region_simulations},
                             {"cached_second_distance", TimingJson(o.cached_region)},
                             {"cached_second_distance_ms", o.cached_region.median_us * 1e-3}};
    }
    Json grids = Json::array();
    for (const GridReport& g : c.grids) {
      Json soundness = {{"checked_cells", g.checked_cells},
                        {"disagreeing_cells", g.disagreeing_cells},
                        {"disagreeing_fraction", Fraction(g.disagreeing_cells, g.checked_cells)},
                        {"seconds", g.soundness_seconds}};
      if (c.box) {
        soundness["theta_fixed"] = {
            {"checked_cells", g.checked_cells_fixed_theta},
            {"disagreeing_cells", g.disagreeing_cells_fixed_theta},
            {"disagreeing_fraction", Fraction(g.disagreeing_cells_fixed_theta, g.checked_cells_fixed_theta)}};
      }
      grids.push_back({{"cell_m", g.cell},
                       {"cells", g.cells},
                       {"captured_cells", g.captured_cells},
                       {"simulations", g.simulations},
                       {"time_s", g.seconds},
                       {"area_m2", g.area},
                       {"soundness", soundness},
                       {"captured_centres_outside_ours", g.centres_outside_ours},
                       {"max_distance_outside_ours_m", g.max_outside_ours},
                       {"ratio_grid_time_over_ours", g.seconds / OurSeconds(c)},
                       {"ratio_our_area_over_grid", g.area > 0 ? Json(o.area / g.area) : Json()}});
    }
    Json entry = {{"case", c.name},
                  {"shape", c.shape},
                  {"aperture", c.aperture},
                  {"slice", {c.slice.lo, c.slice.hi}},
                  {"grid_theta", c.grid_theta},
                  {"ours", ours},
                  {"grids", grids}};
    Json goals = Json::object();
    if (!c.grids.empty()) {
      const double speedup = c.grids.back().seconds / OurSeconds(c);
      goals["speedup_over_finest_grid"] = speedup;
      goals["speedup_1000x_met"] = speedup >= 1000;
    }
    if (!c.box) {
      goals["region_under_1ms_met"] = o.time.median_us < 1000;
    } else if (o.full_region_slices == 0) {
      // Not timed: a fresh Region(d) takes at least its one slice.
      goals["region_under_50ms_fresh_met"] = o.time.median_us >= 50e3 ? Json(false) : Json();
    } else {
      goals["region_under_50ms_fresh_met"] = o.full_region_ms < 50;
      goals["region_under_50ms_cached_met"] = o.cached_region.median_us < 50e3;
      goals["speedup_per_aperture"] = FineGridSecondsPerAperture(c) / (o.full_region_ms * 1e-3);
    }
    entry["goals"] = goals;
    list.push_back(std::move(entry));
  }
  out["cases"] = list;
  return out;
}

bool WriteJsonAtomically(const std::string& path, const Json& json) {
  return pushgrasp::bench::WriteJsonAtomically("capture_bench", path, json);
}

/// Parses the command line; reports every problem (as "capture_bench: error: ...") and returns
/// false if there was one.
bool ParseArguments(int argc, char** argv, RunConfig& config) {
  pushgrasp::bench::BenchArguments args;
  const bool ok =
      pushgrasp::bench::ParseBenchArguments("capture_bench", argc, argv, {"--hand"}, &args, {"--cold-only"});
  config.grids_and_cases = args.flags.count("--cold-only") == 0;
  config.quick = args.quick;
  config.json_path = args.json_path;
  if (args.paths.count("--hand")) config.hand_path = args.paths.at("--hand");
  if (config.quick) {
    config.can_apertures = {0.16};
    config.box_apertures = {0.20};
    config.grids = {{1e-2, 20}};
    config.full_region = false;
    config.our_samples = 50;
    config.min_seconds = 0.02;
    config.min_repetitions = 3;
    config.cold_apertures = {0.20};
    config.cold_slices = {0};
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  RunConfig config;
  if (!ParseArguments(argc, argv, config)) return 2;
  const Clock::time_point start = Clock::now();
  try {
    const HandGeometry hand = pushgrasp::planner::LoadHand(config.hand_path);
    const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
    const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.20);
    std::mt19937_64 rng(kSeed);
    std::vector<CaseReport> cases;
    if (config.grids_and_cases) {
      for (const double a : config.can_apertures) cases.push_back(RunCase(Setup(can, hand, a), config, rng));
      for (const double a : config.box_apertures) cases.push_back(RunCase(Setup(box, hand, a), config, rng));
    }
    const ColdReport cold = RunColdComparison(hand, config);

    const double run_seconds = ElapsedSeconds(start);
    if (config.grids_and_cases) PrintTables(config, hand, cases, run_seconds);
    PrintCold(cold);
    if (!config.json_path.empty()) {
      Json json = config.grids_and_cases ? ResultsJson(config, hand, cases, run_seconds) : Json::object();
      json["cold_box"] = ColdJson(cold);
      if (!WriteJsonAtomically(config.json_path, json)) return 1;
    }
    // The two schedules must trace the same regions (the smoke run checks it).
    if (!cold.same_regions) {
      std::fprintf(stderr, "capture_bench: error: the serial and parallel cold-box %s differ\n",
                   cold.same_traces ? "region areas" : "traces");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capture_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
