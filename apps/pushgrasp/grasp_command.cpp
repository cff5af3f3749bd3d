#include "apps/pushgrasp/grasp_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "apps/pushgrasp/action_output.hpp"
#include "apps/pushgrasp/arguments.hpp"
#include "apps/pushgrasp/cli.hpp"
#include "apps/pushgrasp/drawing.hpp"
#include "geometry/errors/diagnostics.hpp"
#include "geometry/svg.hpp"
#include "planner/actions/push_grasp.hpp"
#include "planner/actions/scene_environment.hpp"
#include "planner/actions/verify.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "robot/trajectory_checks.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::PolygonSet;
using geometry::SvgStyle;
using geometry::Vec2;
using planner::Action;
using planner::ActionEnvironment;
using planner::ActionResult;
using Clock = std::chrono::steady_clock;

constexpr double kPictureWidthPx = 900.0;
constexpr double kPictureMargin = 0.05;
double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Everything one run computed, for the summary, the JSON and the picture.
struct GraspRun {
  planner::Scene scene;
  std::string object;
  bool direct = false;
  const ActionEnvironment* env = nullptr;
  ActionResult result;
  double search_ms = 0;
  double verify_ms = 0;
  /// The drawn action (the one found, else the best candidate, if any), with its capture region
  /// in the world and the arm's swept footprint.
  const Action* drawn = nullptr;
  std::optional<regions::InnerRegion<geometry::frames::World>> capture_world;
  PolygonSet footprint;
  double footprint_ms = 0;
};

// ---- JSON ----

Json GraspJson(const GraspRun& run) {
  const ActionEnvironment& env = *run.env;
  const ActionResult& r = run.result;
  Json objects = Json::array();
  for (const planner::ObjectState& o : env.objects()) objects.push_back(ObjectJson(env, o));
  Json avoid = Json::array();
  for (const planner::ObjectState& o : env.objects())
    if (o.name != run.object) avoid.push_back(o.name);
  const planner::StageTimes& t = r.times;
  const std::string kind = run.direct ? "direct-grasp" : "push-grasp";
  Json json = {
      {"scene", run.scene.name},
      {"file", run.scene.file},
      {"robot", run.scene.robot->description},
      {"object", run.object},
      {"search", run.direct ? "direct-grasp" : "push-grasp"},
      {"avoid", {{"description", "the other objects' Volume(i, U(i))"}, {"objects", std::move(avoid)}}},
      {"goal", "StablePoses(o) on every support, NGR empty"},
      {"found", r.Succeeded()},
      {"status", planner::ToString(r.status)},
      {"reason", r.reason},
      {"verified", r.Succeeded() ? Json(true) : Json(nullptr)},
      {"times_ms",
       {{"search", run.search_ms},
        {"ordering", t.ordering_ms},
        {"capture_tests", t.capture_ms},
        {"ik", t.ik_ms},
        {"collision_checks", t.collision_ms},
        {"planning", t.planning_ms},
        {"verify", run.verify_ms}}},
      {"times_note", "ik includes the arm's collision checks of its paths, which collision_checks counts too"},
      {"candidates_tried", t.candidates},
      {"action", r.action ? ActionJson(env, *r.action, kind) : Json(nullptr)},
      // Only for a failure: on success the search may have kept an earlier candidate, which says nothing.
      {"best_candidate", !r.Succeeded() && r.best_candidate ? ActionJson(env, *r.best_candidate, kind) : Json(nullptr)},
      {"capture_region",
       run.capture_world ? Json{{"of", r.Succeeded() ? "action" : "best_candidate"},
                                {"what", run.direct ? "the direct-grasp region at the hand's start (world)"
                                                    : "C(a, d) at the hand's start (world)"},
                                {"region", RegionJson(*run.capture_world)}}
                         : Json(nullptr)},
      {"supports", SupportsJson(env)},
      {"objects", std::move(objects)},
  };
  return json;
}

// ---- SVG ----

geometry::SvgDocument DrawGrasp(const GraspRun& run) {
  const ActionEnvironment& env = *run.env;
  geometry::SvgDocument svg(kPictureWidthPx, kPictureMargin);
  const SvgStyle volume = Style("#bdbdbd", 0.35, "#969696", 0.8);
  const SvgStyle other = Style("#bdbdbd", 0.9, "#525252", 1.0);
  const SvgStyle penetrated = Style("#d62728", 0.45, "#7f0000", 1.4);
  const SvgStyle footprint = Style("#9ecae1", 0.35, "#4292c6", 0.8);
  const SvgStyle capture = Style("#2ca02c", 0.3, "#1b6e1b", 1.2);
  const SvgStyle uncertainty = Style("#ff7f0e", 0.45, "#a05000", 1.2);
  const SvgStyle nu = Style("none", 1.0, "#9467bd", 0.8, "3 2");
  const SvgStyle nu_last = Style("#9467bd", 0.6, "#3f007d", 2.5);
  const SvgStyle hand_start = Style("#d9d9d9", 0.9, "#333333", 1.2);
  const SvgStyle hand_capture = Style("none", 1.0, "#333333", 1.2, "5 3");

  DrawSupportsAndObstacles(env, run.scene, svg);
  const Action* action = run.drawn;
  if (action) svg.AddPolygons(run.footprint.ToDoubles(), footprint);
  for (const planner::ObjectState& o : env.objects()) {
    if (o.name == run.object) continue;
    const bool hit = action && std::find(action->penetrated.begin(), action->penetrated.end(), o.name) !=
                                   action->penetrated.end();
    svg.AddPolygons(env.UncertaintyVolumeOf(o).Footprint().ToDoubles(), hit ? penetrated : volume);
  }
  // Every object at its estimate, over the volumes.
  for (const planner::SceneObject& o : run.scene.objects) {
    if (o.name == run.object) continue;
    DrawObject(o.shape, o.estimate.x, o.estimate.y, o.estimate.theta, other, svg);
  }
  const planner::ObjectState& object = env.Object(run.object);
  svg.AddPolygons(env.UncertaintyVolumeOf(object).Footprint().ToDoubles(), volume);
  if (run.capture_world) svg.AddPolygons(run.capture_world->Untyped().Projection().ToDoubles(), capture);
  svg.AddPolygons(object.uncertainty.Untyped().Projection().ToDoubles(), uncertainty);
  if (action) {
    for (std::size_t k = 1; k < action->nu.size(); ++k) {
      const bool last = k + 1 == action->nu.size();
      svg.AddPolygons(action->nu[k].region.Untyped().Projection().ToDoubles(), last ? nu_last : nu);
    }
  }
  const planner::SceneObject& scene_object = SceneObjectNamed(run.scene, run.object);
  DrawObject(scene_object.shape, scene_object.estimate.x, scene_object.estimate.y, scene_object.estimate.theta,
             Style("none", 1.0, "#a05000", 1.2), svg);
  if (action && action->push) DrawHandMotion(env, *action->push, hand_start, hand_capture, svg);

  const bool found = run.result.Succeeded();
  const std::string what = run.direct ? "direct grasp" : "push-grasp";
  int rows = 0;
  const auto legend = [&](const std::string& label, const SvgStyle& style) {
    svg.AddLegendEntry(label, style);
    ++rows;
  };
  legend("U of '" + run.object + "' (outer; positions of its centre)", uncertainty);
  legend("Volume(i, U(i)) of every object (outer), objects at their estimates", volume);
  if (action) {
    const planner::PushChoice& p = *action->push;
    legend("hand at the push's start: " + Fixed(Degrees(p.direction), 0) + " deg, aperture " + General(p.aperture) +
               " m, offset " + General(p.lateral_offset) + " m",
           hand_start);
    if (p.distance > 0) legend("hand at capture, after pushing d = " + General(p.distance) + " m", hand_capture);
    legend(std::string(run.direct ? "direct-grasp region" : "capture region C(a, d)") +
               " at the hand's start (inner)",
           capture);
    if (action->nu.size() > 1) {
      legend("nu: U during the push (outer)", nu);
      legend("nu's last region, inside G", nu_last);
    }
    legend("the arm's swept footprint over tau (outer)", footprint);
    if (!action->penetrated.empty()) legend("penetrated by the best candidate", penetrated);
  } else {
    legend("no candidate got as far as a trajectory", Style("none", 0.0, "none", 0.0));
  }
  ReserveLegendBand(rows, kPictureWidthPx, kPictureMargin, svg);
  std::string title = run.scene.name + ": " + what + " of '" + run.object + "' ";
  if (found) {
    title += "found (" + Fixed(run.search_ms / 1000, 1) + " s)";
  } else {
    title += "not found: " + planner::ToString(run.result.status) + (action ? " (best candidate drawn)" : "");
  }
  svg.SetTitle(title);
  return svg;
}

// ---- Summary ----

std::string Names(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void PrintAction(const GraspRun& run, const Action& action, std::ostream& out) {
  const planner::PushChoice& p = *action.push;
  const auto row = [&](const std::string& name, const std::string& value) {
    out << "  " << name << std::string(name.size() < 16 ? 16 - name.size() : 1, ' ') << value << "\n";
  };
  row("direction", Fixed(Degrees(p.direction), 1) + " deg");
  row("aperture", Fixed(p.aperture, 3) + " m");
  row("lateral offset", Fixed(p.lateral_offset, 3) + " m");
  row("back-off", Fixed(p.back_off, 3) + " m");
  row("push distance", Fixed(p.distance, 3) + " m");
  row("hand start", "(" + Fixed(p.hand_start.x, 3) + ", " + Fixed(p.hand_start.y, 3) + ") m, push along " +
                        Fixed(Degrees(p.direction), 1) + " deg, at z = " +
                        Fixed(run.env->PushingHeight(run.env->Object(action.object).support), 3) + " m");
  row("trajectory", Count(static_cast<int>(action.trajectory.size()), "waypoint") + ", " +
                        Fixed(action.trajectory.empty() ? 0.0 : action.trajectory.back().time, 2) + " s");
  std::string stages;
  for (const planner::TrajectoryStage& s : action.stages) {
    stages += (stages.empty() ? "" : ", ") + s.name + " [" + std::to_string(s.first) + ", " + std::to_string(s.last) +
              "]";
  }
  row("stages", stages);
  row("nu", Count(static_cast<int>(action.nu.size()), "region") + " from U to the end of the push");
  if (!action.penetrated.empty()) row("penetrates", Names(action.penetrated));
}

void PrintSummary(const GraspRun& run, std::ostream& out) {
  const ActionResult& r = run.result;
  const std::string what = run.direct ? "direct grasp" : "push-grasp";
  const int others = static_cast<int>(run.env->objects().size()) - 1;
  out << "scene '" << run.scene.name << "' (" << run.scene.file << "): " << what << " of '" << run.object
      << "' with everything else left where it is (avoidVol: Volume(i, U(i)) of " << Count(others, "other object")
      << "; G: StablePoses on " << Count(static_cast<int>(run.env->supports().size()), "support")
      << ")\n";
  if (r.Succeeded()) {
    out << "found: " << what << " of '" << run.object << "'\n";
    PrintAction(run, *r.action, out);
  } else {
    out << "no " << what << " of '" << run.object << "': " << planner::ToString(r.status) << ": " << r.reason << "\n";
    if (r.best_candidate) {
      const Action& best = *r.best_candidate;
      out << "best candidate (fewest penetrated objects): penetrates "
          << Count(static_cast<int>(best.penetrated.size()), "object")
          << (best.penetrated.empty() ? "" : " (" + Names(best.penetrated) + ")") << "\n";
      PrintAction(run, best, out);
    } else {
      out << "no candidate got as far as a trajectory\n";
    }
  }
  const planner::StageTimes& t = r.times;
  out << "search: " << Fixed(run.search_ms, 0) << " ms; ordering " << Fixed(t.ordering_ms, 1) << " ms, capture tests "
      << Fixed(t.capture_ms, 1) << " ms, IK " << Fixed(t.ik_ms, 1) << " ms (with the arm's checks of its paths), "
      << "collision checks " << Fixed(t.collision_ms, 1) << " ms; " << Count(t.candidates, "candidate") << " tried\n";
  if (r.Succeeded()) {
    out << "verified: VerifyAction re-derived both postconditions (nu's last region inside G; tau and nu free of "
           "avoidVol) ["
        << Fixed(run.verify_ms, 0) << " ms]\n";
  }
  if (run.drawn) out << "arm's swept footprint drawn [" << Fixed(run.footprint_ms, 0) << " ms]\n";
}

}  // namespace

CLI::App* RegisterGrasp(CLI::App& app, GraspArguments& args) {
  CLI::App* grasp = app.add_subcommand(
      "grasp", "Can this object be grasped now, with everything else left where it is? Push-grasp search; SVG + JSON.");
  grasp->footer(
      "Runs the action library's push-grasp (paper, section III-A) on the scene's robot: avoidVol is every other\n"
      "object's Volume(i, U(i)), G is StablePoses on the supports. Prints the action (direction, aperture, lateral\n"
      "offset, back-off, push distance, trajectory and its stages) with the search's time per stage, re-checks it with\n"
      "VerifyAction, or says why there is none and which objects the best candidate would penetrate. The JSON holds\n"
      "the trajectory (joint names, times, values), the hand's start and nu's regions; the SVG draws them. A box's\n"
      "capture regions are traced during the search (a minute or more per aperture: the action library does not\n"
      "read the capture cache); cylinders take seconds.\n"
      "Example: pushgrasp grasp data/scenes/tabletop.yaml --svg out/grasp.svg\n\n"
      "Exit codes: 0 a grasp was found; 1 none was found (the files say why), an internal error or an unwritable\n"
      "output; 2 a bad scene, robot or arguments (nothing written).");
  grasp->add_option("scene", args.scene, "scene file (YAML) with a robot section")
      ->required()
      ->type_name("SCENE.yaml")
      ->check(FileName());
  grasp->add_option("--object", args.object, "the object to grasp (default: the scene's goal object)")->type_name("NAME");
  grasp->add_flag("--direct", args.direct, "a direct grasp (the pick-and-place baseline: no push) instead");
  grasp->add_option("--json", args.json, "where to write the action, its trajectory and nu")
      ->capture_default_str()
      ->type_name("PATH");
  grasp->add_option("--svg", args.svg, "where to write the top-down picture")->capture_default_str()->type_name("PATH");
  RegisterCacheOptions(*grasp, args.cache);
  return grasp;
}

int RunGrasp(const GraspArguments& args, std::ostream& out, std::ostream& err) {
  CheckOutputPaths({{"--json", args.json}, {"--svg", args.svg}});
  GraspRun run;
  run.scene = planner::LoadScene(args.scene);
  const planner::Scene& scene = run.scene;
  run.direct = args.direct;
  run.object = args.object.empty() ? scene.goal_object : args.object;
  if (std::none_of(scene.objects.begin(), scene.objects.end(),
                   [&](const planner::SceneObject& o) { return o.name == run.object; })) {
    std::string names;
    for (const planner::SceneObject& o : scene.objects) names += (names.empty() ? "" : ", ") + o.name;
    throw UsageError("--object: no object '" + Printable(run.object) + "' in scene '" + scene.name + "' (objects: " +
                     names + ")");
  }
  if (!scene.robot) throw UsageError("scene '" + scene.name + "' has no robot section: grasp needs the robot");
  const planner::LoadedRobot robot = planner::LoadRobot(scene.robot->description);
  // Box capture regions come from the cache and the shipped traces when they are there.
  const auto library =
      std::make_shared<regions::CaptureLibrary>(LibraryOptions(args.cache, regions::CaptureOptions{}, err));
  const ActionEnvironment env = planner::MakeActionEnvironment(scene, robot, {}, library);
  run.env = &env;
  const planner::GoalSpec goal = planner::StableGoal(env);
  const regions::WorkspaceVolume avoid = planner::AllOtherObjects(env, run.object);

  Clock::time_point start = Clock::now();
  run.result = args.direct ? planner::DirectGrasp(env, run.object, goal, avoid)
                           : planner::PushGrasp(env, run.object, goal, avoid);
  run.search_ms = MsSince(start);
  if (run.result.Succeeded()) {
    start = Clock::now();
    const planner::Verification verification = planner::VerifyAction(env, *run.result.action, goal, avoid);
    run.verify_ms = MsSince(start);
    if (!verification.Ok()) {
      throw std::logic_error("VerifyAction refused the " + std::string(args.direct ? "direct grasp" : "push-grasp") +
                             " the search returned: " + Names(verification.problems));
    }
  }
  run.drawn = run.result.action ? &*run.result.action : run.result.best_candidate ? &*run.result.best_candidate : nullptr;
  if (run.drawn && run.drawn->push) {
    run.capture_world = CaptureRegionInWorld(env, *run.drawn, args.direct);
    start = Clock::now();
    run.footprint = SweptFootprint(env, *run.drawn);
    run.footprint_ms = MsSince(start);
  }

  const std::vector<OutputFile> files = {{args.json, JsonFileText(GraspJson(run))},
                                         {args.svg, DrawGrasp(run).ToString()}};
  WriteFilesAtomically(files);
  PrintSummary(run, out);
  if (const std::string cache = CacheSummary(*library); !cache.empty()) out << cache << "\n";
  PrintWritten(files, out);
  return run.result.Succeeded() ? kExitOk : kExitFailure;
}

Command AddGraspCommand(CLI::App& app) {
  auto args = std::make_shared<GraspArguments>();
  CLI::App* subcommand = RegisterGrasp(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream& err) { return RunGrasp(*args, out, err); }};
}

}  // namespace pushgrasp::apps
