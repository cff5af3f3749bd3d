#include "apps/pushgrasp/simulate_command.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <utility>

#include "apps/pushgrasp/cli.hpp"
#include "apps/pushgrasp/drawing.hpp"
#include "geometry/pose2.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::Ring2d;
using geometry::SvgStyle;
using geometry::Vec2;
using planner::Simulation;
using mechanics::ObjectShape;
using mechanics::PushOutcome;
using mechanics::SimulatedPose;

/// Push travel between the faint object outlines of the picture.
constexpr double kOutlineEvery = 0.01;
/// Wide enough for the title line with the parameters.
constexpr double kPictureWidthPx = 960.0;
constexpr double kPictureMargin = 0.05;

/// null for +infinity (never), else the number.
Json TravelOrNull(double travel) { return std::isfinite(travel) ? Json(travel) : Json(nullptr); }

Json PoseJson(double x, double y, double theta) { return {{"x", x}, {"y", y}, {"theta", theta}}; }

/// The object's world pose for a pose of the simulator's: `p_P` is in the pusher frame at travel
/// p_P.travel, which is P (the frame at travel 0) moved by (0, travel). Theta stays continuous:
/// the world yaw is the start's plus the rotation since the start.
SimulatedPose ToWorld(const Simulation& simulation, const SimulatedPose& p_P) {
  const Vec2 p_W = simulation.X_WP() * Vec2(p_P.x, p_P.y + p_P.travel);
  return {p_P.travel, p_W.x(), p_W.y(), simulation.X_WO.theta + (p_P.theta - simulation.X_PO().theta)};
}

std::string PusherDescription(const Simulation& simulation) {
  if (simulation.pusher_kind == Simulation::PusherKind::kCircle) {
    return "circle r=" + General(simulation.pusher_radius) + " m";
  }
  return "hand '" + simulation.hand->name + "' at aperture " + General(simulation.aperture) + " m";
}

std::string PhysicsDescription(const Simulation& simulation) {
  return "mu " + General(simulation.mu) + ", c " + General(simulation.c) + " m" +
         (simulation.pressure ? " (" + planner::ToString(*simulation.pressure) + ")" : "");
}

/// "captured at travel 0.0934 m", "escaped", ...
std::string OutcomeDescription(const SimulatedPush& push) {
  const mechanics::SimulationResult& r = push.result;
  if (r.outcome == PushOutcome::kCaptured) return "captured at travel " + Fixed(r.capture_travel, 3) + " m";
  if (r.outcome == PushOutcome::kJammed) return "jammed at travel " + Fixed(r.final_pose.travel, 3) + " m";
  if (r.outcome == PushOutcome::kEscaped && !std::isfinite(r.first_contact_travel)) return "escaped (never touched)";
  return mechanics::ToString(r.outcome);
}

void PrintSummary(const Simulation& simulation, const SimulatedPush& push, std::ostream& out) {
  const geometry::Pose2WO& X_WO = simulation.X_WO;
  const mechanics::SimulationResult& r = push.result;
  out << "simulation " << simulation.file << "\n"
      << "  object: " << simulation.shape.Describe() << " at (" << Fixed(X_WO.x, 4) << ", " << Fixed(X_WO.y, 4)
      << ", " << Fixed(X_WO.theta, 3) << " rad)\n"
      << "  pusher: " << PusherDescription(simulation) << ", from (" << Fixed(simulation.start.x(), 4) << ", "
      << Fixed(simulation.start.y(), 4) << ") along (" << Fixed(simulation.direction.x(), 3) << ", "
      << Fixed(simulation.direction.y(), 3) << ") for " << Fixed(simulation.distance, 4) << " m\n"
      << "  physics: " << PhysicsDescription(simulation) << "\n"
      << "outcome: " << mechanics::ToString(r.outcome) << "\n"
      << "  first contact: "
      << (std::isfinite(r.first_contact_travel) ? "travel " + Fixed(r.first_contact_travel, 4) + " m" : "none") << "\n"
      << "  capture: " << (std::isfinite(r.capture_travel) ? "travel " + Fixed(r.capture_travel, 4) + " m" : "none")
      << "\n"
      << "  final pose (world): (" << Fixed(push.world_final.x, 4) << ", " << Fixed(push.world_final.y, 4) << ", "
      << Fixed(push.world_final.theta, 3) << " rad) at travel " << Fixed(push.world_final.travel, 4) << " m\n"
      << "  steps: " << r.steps << "\n";
}

// Drawing ----------------------------------------------------------------------------------

/// The pusher at push travel `travel`, world frame. Zero-radius parts (the palm) are lines.
void DrawPusher(const Simulation& simulation, double travel, const SvgStyle& style, geometry::SvgDocument& svg) {
  const planner::Pose2WP X_WP = simulation.X_WP();
  const Vec2 moved(0, travel);
  DrawProfile(simulation.pusher, [&](const Vec2& p_P) { return Vec2(X_WP * Vec2(p_P + moved)); }, style, svg);
}

}  // namespace

SimulatedPush RunSimulation(const Simulation& simulation) {
  const planner::Pose2PO X_PO = simulation.X_PO();
  SimulatedPush push;
  push.result = mechanics::SimulatePush(simulation.shape, {0.0, X_PO.x, X_PO.y, X_PO.theta}, simulation.pusher,
                                      simulation.Parameters(), simulation.options);
  for (const SimulatedPose& pose : push.result.trajectory) push.world_trajectory.push_back(ToWorld(simulation, pose));
  push.world_final = ToWorld(simulation, push.result.final_pose);
  push.world_final.theta = geometry::WrapAngle(push.world_final.theta);
  return push;
}

Json SimulationJson(const Simulation& simulation, const SimulatedPush& push) {
  const ObjectShape& shape = simulation.shape;
  const bool box = shape.kind() == ObjectShape::Kind::kBox;
  Json pusher;
  if (simulation.pusher_kind == Simulation::PusherKind::kCircle) {
    pusher = {{"type", "circle"}, {"radius", simulation.pusher_radius}};
  } else {
    const mechanics::HandGeometry& hand = *simulation.hand;
    pusher = {{"type", "hand"},
              {"hand_file", simulation.hand_file},
              {"hand",
               {{"name", hand.name},
                {"palm_width", hand.palm_width},
                {"finger_radius", hand.finger_radius},
                {"finger_length", hand.finger_length}}},
              {"aperture", simulation.aperture}};
  }
  const planner::Pose2WP X_WP = simulation.X_WP();
  const mechanics::SimulationResult& r = push.result;
  const SimulatedPose& final_P = r.final_pose;
  Json trajectory = Json::array();
  for (const SimulatedPose& p : push.world_trajectory) trajectory.push_back({p.travel, p.x, p.y, p.theta});
  return {
      {"file", simulation.file},
      {"object",
       {{"type", box ? "box" : "cylinder"},
        {"dimensions", box ? Json{shape.size_x(), shape.size_y(), shape.height()}
                           : Json{shape.height(), shape.radius()}},
        {"description", shape.Describe()},
        {"pose", PoseJson(simulation.X_WO.x, simulation.X_WO.y, simulation.X_WO.theta)}}},
      {"pusher", std::move(pusher)},
      {"motion",
       {{"start", {simulation.start.x(), simulation.start.y()}},
        {"direction", {simulation.direction.x(), simulation.direction.y()}},
        {"distance", simulation.distance}}},
      {"physics",
       {{"mu", simulation.mu},
        {"pressure", simulation.pressure ? Json(planner::ToString(*simulation.pressure)) : Json(nullptr)},
        {"c", simulation.c},
        {"cof_offset", {simulation.cof_offset.x(), simulation.cof_offset.y()}}}},
      {"options", {{"step", simulation.options.step}, {"contact_tolerance", simulation.options.contact_tolerance}}},
      {"pusher_frame", PoseJson(X_WP.x, X_WP.y, X_WP.theta)},
      {"outcome", mechanics::ToString(r.outcome)},
      {"first_contact_travel", TravelOrNull(r.first_contact_travel)},
      {"capture_travel", TravelOrNull(r.capture_travel)},
      {"steps", r.steps},
      {"final",
       {{"travel", final_P.travel},
        {"world", PoseJson(push.world_final.x, push.world_final.y, push.world_final.theta)},
        {"pusher_frame", PoseJson(final_P.x, final_P.y, final_P.theta)}}},
      {"trajectory_columns", {"travel", "x", "y", "theta"}},
      {"trajectory", std::move(trajectory)},
  };
}

geometry::SvgDocument DrawSimulation(const Simulation& simulation, const SimulatedPush& push) {
  geometry::SvgDocument svg(kPictureWidthPx, kPictureMargin);
  const SvgStyle pusher_start = Style("#e3e3e3", 1.0, "#9a9a9a", 1.0);
  const SvgStyle pusher_contact = Style("none", 1.0, "#e07b00", 1.2, "4 3");
  const SvgStyle pusher_end = Style("#8c8c8c", 0.55, "#3b3b3b", 1.2);
  const SvgStyle path = Style("none", 1.0, "#7a7a7a", 1.2, "6 4");
  const SvgStyle faint = Style("none", 1.0, "#7fa6cf", 0.7);
  const SvgStyle object_start = Style("#1f77b4", 0.12, "#1f77b4", 2.0, "5 3");
  const SvgStyle object_final = Style("#1f77b4", 0.3, "#0d3d66", 2.2);
  const SvgStyle centre = Style("none", 1.0, "#d62728", 1.5);
  const SvgStyle contact = Style("#ff7f0e", 1.0, "#a34f00", 1.0);

  const double end_travel = push.result.final_pose.travel;
  DrawPusher(simulation, 0.0, pusher_start, svg);
  const Vec2 from = simulation.start, to = simulation.start + simulation.distance * simulation.direction;
  svg.AddPolyline({from, to}, path, false);
  // An arrowhead at the end of the path.
  const Vec2 d = simulation.direction, n(-d.y(), d.x());
  const double head = std::min(0.01, 0.25 * simulation.distance);
  svg.AddPolygons({{{to, to - head * d + 0.4 * head * n, to - head * d - 0.4 * head * n}, {}}},
                  Style("#7a7a7a", 1.0, "#7a7a7a", 1.0));

  double next_outline = kOutlineEvery;
  for (const SimulatedPose& pose : push.world_trajectory) {
    if (pose.travel + 1e-12 < next_outline) continue;
    DrawObject(simulation.shape, pose.x, pose.y, pose.theta, faint, svg);
    next_outline = (std::floor(pose.travel / kOutlineEvery + 1e-9) + 1) * kOutlineEvery;
  }
  const bool touched = std::isfinite(push.result.first_contact_travel);
  const bool contact_drawn = touched && push.result.first_contact_travel < end_travel;
  if (contact_drawn) DrawPusher(simulation, push.result.first_contact_travel, pusher_contact, svg);
  DrawPusher(simulation, end_travel, pusher_end, svg);

  Ring2d centres;
  for (const SimulatedPose& pose : push.world_trajectory) centres.emplace_back(pose.x, pose.y);
  const SimulatedPose start_W = push.world_trajectory.empty() ? push.world_final : push.world_trajectory.front();
  if (centres.size() < 2) centres = {{start_W.x, start_W.y}, {push.world_final.x, push.world_final.y}};
  DrawObject(simulation.shape, start_W.x, start_W.y, start_W.theta, object_start, svg);
  DrawObject(simulation.shape, push.world_final.x, push.world_final.y, push.world_final.theta, object_final, svg);
  svg.AddPolyline(centres, centre, false);
  if (touched) svg.AddPoint({start_W.x, start_W.y}, contact, 3.5);

  // The legend, pusher rows first; its row count sizes the band kept free for it below.
  int legend_rows = 0;
  const auto legend = [&](const std::string& label, const SvgStyle& style) {
    svg.AddLegendEntry(label, style);
    ++legend_rows;
  };
  const std::string first_contact = "first contact (travel " + Fixed(push.result.first_contact_travel, 3) + " m)";
  legend("pusher at travel 0", pusher_start);
  if (contact_drawn) legend("pusher at " + first_contact, pusher_contact);
  legend("pusher at travel " + Fixed(end_travel, 3) + " m (final)", pusher_end);
  legend("pusher path (" + Fixed(simulation.distance, 3) + " m)", path);
  legend("object at the start", object_start);
  legend("object every " + Fixed(kOutlineEvery * 100, 0) + " cm of travel", faint);
  legend("object final (" + mechanics::ToString(push.result.outcome) + ")", object_final);
  legend("centre's path", centre);
  if (touched) legend("centre at " + first_contact, contact);

  // Keep the legend (top-left corner) off the drawing by extending it upwards, as
  // DrawRegionReport does.
  ReserveLegendBand(legend_rows, kPictureWidthPx, kPictureMargin, svg);

  svg.SetTitle(std::filesystem::path(simulation.file).stem().string() + ": " + OutcomeDescription(push) + " | " +
               (simulation.pusher_kind == Simulation::PusherKind::kHand
                    ? "hand at aperture " + General(simulation.aperture) + " m"
                    : PusherDescription(simulation)) +
               ", " + PhysicsDescription(simulation));
  return svg;
}

CLI::App* RegisterSimulate(CLI::App& app, SimulateArguments& args) {
  CLI::App* simulate = app.add_subcommand(
      "simulate", "Simulates one straight push of one object (quasi-static); writes the trajectory (JSON) and an SVG.");
  simulate->footer(
      "The simulation file gives the object (box or cylinder and its start pose), the pusher (a circle, or a hand\n"
      "file at an aperture), the straight motion (start, direction, distance), mu and the pressure model (or c).\n"
      "Format: the top README ('pushgrasp simulate') and planner/README.md. Prints the outcome (captured,\n"
      "escaped, jammed or max travel), the first contact and capture travels and the final pose. Nothing is\n"
      "written when the file has errors; each output is replaced atomically.\n"
      "Example: pushgrasp simulate data/simulations/can_fingertip.yaml --svg out/can.svg\n\n"
      "Exit codes: 0 ok; 2 a bad simulation file or bad arguments; 1 an internal error or an unwritable output.");
  simulate->add_option("simulation", args.simulation, "simulation file (YAML)")->required()->type_name("SIM.yaml");
  simulate->add_option("--json", args.json, "where to write the inputs, outcome, final pose and trajectory")
      ->capture_default_str()
      ->type_name("PATH");
  simulate->add_option("--svg", args.svg, "where to write the top-down picture of the push")
      ->capture_default_str()
      ->type_name("PATH");
  return simulate;
}

int RunSimulate(const SimulateArguments& args, std::ostream& out) {
  CheckOutputPaths({{"--json", args.json}, {"--svg", args.svg}});
  const Simulation simulation = planner::LoadSimulation(args.simulation);
  const SimulatedPush push = RunSimulation(simulation);
  const geometry::SvgDocument svg = DrawSimulation(simulation, push);
  const std::vector<OutputFile> files = {{args.json, JsonFileText(SimulationJson(simulation, push))},
                                         {args.svg, svg.ToString()}};
  WriteFilesAtomically(files);
  PrintSummary(simulation, push, out);
  PrintWritten(files, out);
  return kExitOk;
}

Command AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArguments>();
  CLI::App* subcommand = RegisterSimulate(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream&) { return RunSimulate(*args, out); }};
}

}  // namespace pushgrasp::apps
