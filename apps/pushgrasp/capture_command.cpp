#include "apps/pushgrasp/capture_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "apps/pushgrasp/arguments.hpp"
#include "apps/pushgrasp/cli.hpp"
#include "apps/pushgrasp/drawing.hpp"
#include "geometry/errors/contract.hpp"
#include "geometry/physical_limits.hpp"
#include "planner/io/hand_file.hpp"
#include "regions/box_capture.hpp"
#include "regions/capture_library.hpp"
#include "regions/capture_region.hpp"
#include "regions/mechanics/push_simulator.hpp"
#include "regions/sweep_capture.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::SvgStyle;
using geometry::Vec2;
using mechanics::ObjectShape;

constexpr double kPictureWidthPx = 900.0;
constexpr double kPictureMargin = 0.05;
/// Drawn trajectories start this far inside the region's top at their x (push-grasps: the
/// longest funnel) or its bottom (sweeps: pushed the whole distance).
constexpr double kStartInside = 1e-3;

/// Everything RunCapture needs, validated: a bad value is a UsageError naming the option.
struct CaptureSetup {
  bool sweep = false;
  ObjectShape shape;
  mechanics::HandGeometry hand;
  mechanics::PushParameterRanges ranges;
  regions::CaptureOptions options;
};

/// Upper bounds of --slices and --trajectories: what a box run meets in its worst case (README,
/// "Limits of the command line").
constexpr int kMaxSlices = 72;
constexpr int kMaxTrajectories = 50;

/// The numbers themselves are checked while parsing (arguments.hpp); this is their order.
void RequireRange(const std::vector<double>& range, const std::string& option) {
  if (range.size() != 2 || range[0] > range[1]) {
    throw UsageError(option + " needs two numbers LO HI with LO <= HI, got " + General(range.at(0)) + " " +
                     General(range.at(1)));
  }
}

CaptureSetup Setup(const CaptureArguments& args) {
  if (args.action != "push-grasp" && args.action != "sweep") {
    throw UsageError("--action must be push-grasp or sweep, got '" + args.action + "'");
  }
  // Every number is in its range already (RegisterCapture's validators); the object must be one.
  const bool cylinder = args.cylinder_radius != 0, box = !args.box_size.empty();
  if (cylinder == box) throw UsageError("give exactly one object: --cylinder RADIUS or --box SX SY");
  if (box && args.box_size.size() != 2) throw UsageError("--box needs two sizes SX SY");
  if (args.action == "sweep" && box && std::max(args.box_size[0], args.box_size[1]) > limits::kMaxSweptBoxSize) {
    throw UsageError("--box: box sweep regions are traced for sides up to " + General(limits::kMaxSweptBoxSize) +
                     " m (the cost grows with the box), got " + General(args.box_size[0]) + " x " +
                     General(args.box_size[1]));
  }
  if (args.action == "sweep" && box && args.distance > regions::BoxCaptureOptions{}.max_travel_after_contact) {
    throw UsageError("--distance: box sweep regions are traced for sweeps up to " +
                     General(regions::BoxCaptureOptions{}.max_travel_after_contact) + " m, got " + General(args.distance));
  }
  RequireRange(args.mu, "--mu");
  if (!args.c.empty()) RequireRange(args.c, "--c");
  CaptureSetup setup{args.action == "sweep",
                     cylinder ? ObjectShape::Cylinder(args.cylinder_radius, args.height)
                              : ObjectShape::Box(args.box_size[0], args.box_size[1], args.height),
                     planner::LoadHand(args.hand), {}, {}};
  setup.ranges = mechanics::PushParameterRanges::Defaults(setup.shape);
  setup.ranges.mu_lo = args.mu[0];
  setup.ranges.mu_hi = args.mu[1];
  if (!args.c.empty()) {
    setup.ranges.c_lo = args.c[0];
    setup.ranges.c_hi = args.c[1];
  }
  setup.options.tolerance = args.tolerance;
  setup.options.slices = args.slices;
  return setup;
}

/// The slice drawn: the only one for a cylinder, else the one containing args.theta.
const regions::Slice* DrawnSlice(const regions::SlicedRegion& region, double theta) {
  for (const regions::Slice& slice : region.slices()) {
    if (slice.theta.Contains(geometry::WrapAngle(theta))) return &slice;
  }
  return nullptr;
}

struct Trajectory {
  mechanics::SimulatedPose start;
  mechanics::SimulationResult result;
};

mechanics::PusherProfile Pusher(const CaptureSetup& setup, double aperture) {
  return setup.sweep ? setup.hand.SweepProfile(aperture) : setup.hand.PushGraspProfile(aperture);
}

/// Whether a drawn trajectory did what the action promises: captured in the hand, or (a sweep)
/// touched and still being pushed at the end.
bool Succeeded(const CaptureSetup& setup, const mechanics::SimulationResult& r) {
  return setup.sweep ? r.outcome == mechanics::PushOutcome::kMaxTravel && std::isfinite(r.first_contact_travel)
                     : r.outcome == mechanics::PushOutcome::kCaptured;
}

/// A few starts spread across the drawn slice just inside its top (sweeps: its bottom),
/// simulated at the slowest sliding extreme (mu_hi, c_hi).
std::vector<Trajectory> SimulateTrajectories(const CaptureSetup& setup, const CaptureArguments& args,
                                             const regions::Slice& slice) {
  std::vector<Trajectory> trajectories;
  const geometry::Box2d box = slice.xy.Bounds();
  const mechanics::PusherProfile profile = Pusher(setup, args.aperture);
  for (int k = 0; k < args.trajectories; ++k) {
    const double x = box.min.x() + box.Size().x() * (k + 0.5) / args.trajectories;
    const geometry::PolygonSet column =
        slice.xy.Intersection(geometry::PolygonSet::Rectangle({x - 1e-6, box.min.y() - 1}, {x + 1e-6, box.max.y() + 1}));
    if (column.IsEmpty()) continue;
    const double theta = (slice.theta.lo + slice.theta.hi) / 2;
    const double lo = column.Bounds().min.y(), hi = column.Bounds().max.y();
    const double y = setup.sweep ? std::min(hi, lo + kStartInside) : std::max(lo, hi - kStartInside);
    const mechanics::SimulatedPose start{0, x, y, setup.shape.IsRotationallySymmetric() ? 0.0 : theta};
    mechanics::SimulationOptions options;
    options.max_travel = args.distance + 0.02;
    trajectories.push_back({start, mechanics::SimulatePush(setup.shape, start, profile,
                                                         {setup.ranges.mu_hi, setup.ranges.c_hi}, options)});
  }
  return trajectories;
}

/// How the region's inner bound is known, and for traced regions what it rests on.
Json CertaintyJson(const std::optional<regions::TracingTolerance>& tracing) {
  if (!tracing) return {{"kind", "certified"}};
  return {{"kind", "traced"},
          {"x_resolution", tracing->x_resolution},
          {"theta_spacing", tracing->theta_spacing},
          {"simulator_margin", tracing->simulator},
          {"theta_margin", tracing->theta_margin},
          {"margin", tracing->Margin()}};
}

/// One line for people: how the region's inner bound is known.
std::string CertaintyText(const std::optional<regions::TracingTolerance>& tracing) {
  if (!tracing) return "certified (closed form, under the model)";
  return "traced under the model (x " + General(tracing->x_resolution * 1e3) + " mm, theta samples " +
         General(tracing->theta_spacing * 180 / M_PI) + " deg apart), shrunk by " + General(tracing->Margin() * 1e3) +
         " mm for decisions";
}

template <class Frame>
Json CaptureJson(const CaptureArguments& args, const CaptureSetup& setup, const regions::CaptureRegion<Frame>& capture,
                 const std::vector<Trajectory>& trajectories, double milliseconds, long long simulations) {
  const ObjectShape& shape = setup.shape;
  const bool box = shape.kind() == ObjectShape::Kind::kBox;
  Json slices = Json::array();
  for (const regions::Slice& slice : capture.region.slices()) {
    slices.push_back({{"theta", {slice.theta.lo, slice.theta.hi}}, {"area", slice.xy.Area()}, {"polygons", PolygonsJson(slice.xy)}});
  }
  Json cofs = Json::array();
  for (const Vec2& cof : setup.ranges.cof_offsets) cofs.push_back({cof.x(), cof.y()});
  Json drawn = Json::array();
  for (const Trajectory& t : trajectories) {
    drawn.push_back({{"start", {t.start.x, t.start.y, t.start.theta}},
                     {"outcome", mechanics::ToString(t.result.outcome)},
                     {"succeeded", Succeeded(setup, t.result)},
                     {"capture_travel", std::isfinite(t.result.capture_travel) ? Json(t.result.capture_travel) : Json(nullptr)}});
  }
  return {{"object", {{"type", box ? "box" : "cylinder"},
                      {"size", box ? Json{shape.size_x(), shape.size_y()} : Json{shape.radius()}},
                      {"description", shape.Describe()}}},
          {"hand", {{"file", args.hand}, {"name", setup.hand.name}}},
          {"action", args.action},
          {"frame", setup.sweep ? "sweep: +y the sweep direction (the hand's +x), origin where the hand's outer side meets "
                                  "the palm line; poses of the object centre"
                                : "hand: origin at the palm centre, +y the push direction, x lateral; poses of the object centre"},
          {"aperture", capture.aperture},
          {"distance", capture.distance},
          {"parameters", {{"mu", {setup.ranges.mu_lo, setup.ranges.mu_hi}},
                          {"c", {setup.ranges.c_lo, setup.ranges.c_hi}},
                          {"cof_offsets", std::move(cofs)}}},
          {"method", capture.method},
          {"bound", "inner"},
          {"certainty", CertaintyJson(capture.tracing)},
          {"tolerance", capture.tolerance},
          {"measure", capture.region.Measure()},
          {"compute_ms", milliseconds},
          {"simulations", simulations},
          {"slices", std::move(slices)},
          {"trajectories", std::move(drawn)}};
}

template <class Frame>
geometry::SvgDocument DrawCapture(const CaptureArguments& args, const CaptureSetup& setup,
                                  const regions::CaptureRegion<Frame>& capture, const regions::Slice* slice,
                                  const std::vector<Trajectory>& trajectories) {
  geometry::SvgDocument svg(kPictureWidthPx, kPictureMargin);
  const SvgStyle hand = Style("#d9d9d9", 1.0, "#6b6b6b", 1.0);
  const SvgStyle region = Style("#2ca02c", 0.35, "#1b6e1b", 1.2);
  const SvgStyle path = Style("none", 1.0, "#d62728", 1.4);
  const SvgStyle start = Style("none", 1.0, "#1f77b4", 1.0, "4 3");
  const SvgStyle end = Style("#1f77b4", 0.15, "#0d3d66", 1.2);
  const SvgStyle arrow = Style("none", 1.0, "#555555", 1.4, "6 4");
  const mechanics::PusherProfile profile = Pusher(setup, args.aperture);
  DrawProfile(profile, [](const Vec2& p) { return p; }, hand, svg);
  if (slice) svg.AddPolygons(slice->xy.ToDoubles(), region);
  for (const Trajectory& t : trajectories) {
    geometry::Ring2d centres;
    for (const mechanics::SimulatedPose& p : t.result.trajectory) centres.emplace_back(p.x, p.y);
    svg.AddPolyline(centres, path, false);
    DrawObject(setup.shape, t.start.x, t.start.y, t.start.theta, start, svg);
    const mechanics::SimulatedPose& f = t.result.final_pose;
    DrawObject(setup.shape, f.x, f.y, f.theta, end, svg);
  }
  // The push direction, below the palm: a dashed shaft and a head.
  svg.AddPolyline({Vec2(0, -0.04), Vec2(0, -0.012)}, arrow, false);
  svg.AddPolygons({{{Vec2(0, -0.006), Vec2(-0.003, -0.013), Vec2(0.003, -0.013)}, {}}}, Style("#555555", 1.0, "#555555", 1.0));
  svg.AddText(Vec2(0.006, -0.03), setup.sweep ? "sweep direction (+y)" : "push direction (+y)", 11, "#555555");
  svg.AddLegendEntry(setup.sweep ? "sweeping side of the hand (fingertip to wrist end)"
                                 : "hand at aperture " + General(args.aperture) + " m",
                     hand);
  svg.AddLegendEntry(std::string(setup.sweep ? "sweep " : "") + "capture region, inner bound" +
                         (setup.shape.IsRotationallySymmetric() || !slice
                              ? std::string()
                              : " for theta in [" + Fixed(slice->theta.lo, 3) + ", " + Fixed(slice->theta.hi, 3) + "]") +
                         " (tolerance " + General(capture.tolerance * 1e3) + " mm)",
                     region);
  svg.AddLegendEntry("simulated start at mu " + General(setup.ranges.mu_hi) + ", c " + General(setup.ranges.c_hi) + " m",
                     start);
  svg.AddLegendEntry("centre's path", path);
  svg.AddLegendEntry(setup.sweep ? "pose at the end of the sweep" : "pose at capture", end);
  ReserveLegendBand(5, kPictureWidthPx, kPictureMargin, svg);
  svg.SetTitle((setup.sweep ? "Sweep capture region (d = " + General(args.distance) + " m)"
                            : "C(a = " + General(args.aperture) + " m, d = " + General(args.distance) + " m)") +
               " of a " +
               setup.shape.Describe() + ", mu in [" + General(setup.ranges.mu_lo) + ", " +
               General(setup.ranges.mu_hi) + "]");
  return svg;
}

/// Computes the region of `capture` (a PushGraspCapture or a SweepCapture), writes and prints it.
template <class Capture>
int Report(const CaptureArguments& args, const CaptureSetup& setup, const Capture& capture,
           const regions::CaptureLibrary& library, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto region = capture.Region(args.distance);
  const double milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const long long simulations = capture.Simulations();
  const regions::Slice* slice = DrawnSlice(region.region.Untyped(), args.theta);
  const std::vector<Trajectory> trajectories = slice ? SimulateTrajectories(setup, args, *slice) : std::vector<Trajectory>{};
  const geometry::SvgDocument svg = DrawCapture(args, setup, region, slice, trajectories);
  const std::vector<OutputFile> files = {
      {args.json, JsonFileText(CaptureJson(args, setup, region, trajectories, milliseconds, simulations))},
      {args.svg, svg.ToString()}};
  WriteFilesAtomically(files);
  int captured = 0;
  for (const Trajectory& t : trajectories) captured += Succeeded(setup, t.result);
  out << (setup.sweep ? "sweep capture region of " : "capture region of ") << setup.shape.Describe() << " by '" << setup.hand.name << "' at aperture "
      << General(args.aperture) << " m, push " << General(args.distance) << " m\n"
      << "  method: " << region.method << "\n"
      << "  certainty: " << CertaintyText(region.tracing) << "\n"
      << "  " << Count(static_cast<int>(region.region.slices().size()), "slice") << ", measure "
      << General(region.region.Measure()) << " m^2 rad, tolerance " << General(region.tolerance * 1e3) << " mm, "
      << Fixed(milliseconds, 1) << " ms\n"
      << (setup.sweep ? "  drawn trajectories kept on the surface: " : "  drawn trajectories captured: ") << captured << " of " << trajectories.size() << "\n";
  if (const std::string cache = CacheSummary(library); !cache.empty()) out << "  " << cache << "\n";
  PrintWritten(files, out);
  return kExitOk;
}

}  // namespace

CLI::App* RegisterCapture(CLI::App& app, CaptureArguments& args) {
  CLI::App* capture = app.add_subcommand(
      "capture", "Computes the push-grasp capture region C(a, d) of a cylinder or box; writes JSON and an SVG.");
  capture->footer(
      "C(a, d) is the set of object poses (hand frame: origin at the palm centre, +y the push direction) that a\n"
      "push of distance d with the hand at aperture a funnels between the fingers, for every parameter in the\n"
      "ranges (an inner bound). Cylinders: exact closed form, certified to --tolerance (milliseconds). Boxes:\n"
      "traced with the simulator per theta slice (one to three minutes; sweeps: seconds), once: traces are kept\n"
      "in the cache folder (--cache) and read from there, or from the traces shipped in data/captures. Example:\n"
      "  pushgrasp capture --cylinder 0.033 --aperture 0.16 --distance 0.15 --svg out/capture.svg\n\n"
      "--action sweep gives the sweep capture region instead (paper, Fig. 5c): the poses a sweep of distance d with\n"
      "the outer side of the hand touches and keeps on its surface (sweep frame: +y the sweep direction).\n\n"
      "Exit codes: 0 ok; 2 bad arguments or a bad hand file; 1 an internal error or an unwritable output.");
  capture->add_option("--cylinder", args.cylinder_radius, "a cylinder of this radius (m)")->type_name("R")->check(ObjectSize());
  capture->add_option("--box", args.box_size, "a box with these side lengths (m)")
      ->expected(2)
      ->type_name("SX SY")
      ->check(ObjectSize());
  capture->add_option("--height", args.height, "object height (m); does not change the region")
      ->capture_default_str()
      ->check(ObjectSize());
  capture->add_option("--hand", args.hand, "hand description file (YAML)")
      ->capture_default_str()
      ->type_name("PATH")
      ->check(FileName());
  capture->add_option("--action", args.action, "push-grasp (hand frame) or sweep (sweep frame)")->capture_default_str();
  capture->add_option("--aperture", args.aperture, "hand aperture a (m): distance between the finger axes")
      ->required()
      ->check(HandSize());
  capture->add_option("--distance", args.distance, "push distance d (m); box sweeps up to 0.3")
      ->required()
      ->check(PushDistance());
  capture->add_option("--mu", args.mu, "pusher-object friction range")
      ->expected(2)
      ->type_name("LO HI")
      ->capture_default_str()
      ->check(Friction());
  capture->add_option("--c", args.c, "limit-surface constant range (m); default: the shape's")
      ->expected(2)
      ->type_name("LO HI")
      ->check(LimitSurfaceC());
  capture->add_option("--tolerance", args.tolerance, "cylinders: certified gap (m)")
      ->capture_default_str()
      ->check(CaptureTolerance());
  capture->add_option("--slices", args.slices, "boxes: theta slices over [-pi, pi]")
      ->capture_default_str()
      ->check(IntegerIn(1, kMaxSlices));
  capture->add_option("--theta", args.theta, "boxes: the orientation whose slice is drawn (rad)")
      ->capture_default_str()
      ->check(Angle());
  capture->add_option("--trajectories", args.trajectories, "simulated starts drawn")
      ->capture_default_str()
      ->check(IntegerIn(0, kMaxTrajectories));
  capture->add_option("--json", args.json, "where to write the region and its parameters")->capture_default_str()->type_name("PATH");
  capture->add_option("--svg", args.svg, "where to write the picture")->capture_default_str()->type_name("PATH");
  RegisterCacheOptions(*capture, args.cache);
  return capture;
}

int RunCapture(const CaptureArguments& args, std::ostream& out, std::ostream& err) {
  CheckOutputPaths({{"--json", args.json}, {"--svg", args.svg}});
  std::optional<CaptureSetup> setup;
  std::optional<regions::CaptureLibrary> library;
  const regions::PushGraspCapture* push_grasp = nullptr;
  const regions::SweepCapture* sweep = nullptr;
  try {
    setup = Setup(args);
    library.emplace(LibraryOptions(args.cache, setup->options, err));
    if (setup->sweep) {
      sweep = &library->Sweep(setup->shape, setup->hand, args.aperture, setup->ranges);
    } else {
      push_grasp = &library->PushGrasp(setup->shape, setup->hand, args.aperture, setup->ranges);
    }
  } catch (const ContractViolation& e) {
    throw UsageError(e.message());  // the argument's problem, without our source location
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return sweep ? Report(args, *setup, *sweep, *library, out) : Report(args, *setup, *push_grasp, *library, out);
}

Command AddCaptureCommand(CLI::App& app) {
  auto args = std::make_shared<CaptureArguments>();
  CLI::App* subcommand = RegisterCapture(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream& err) { return RunCapture(*args, out, err); }};
}

}  // namespace pushgrasp::apps
