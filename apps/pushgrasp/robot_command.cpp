#include "apps/pushgrasp/robot_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "apps/pushgrasp/arguments.hpp"
#include "apps/pushgrasp/cli.hpp"
#include "apps/pushgrasp/drawing.hpp"
#include "geometry/polygon_set.hpp"
#include "geometry/svg.hpp"
#include "planner/collision_scene.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::Vec2;

constexpr double kPictureWidthPx = 900.0;
constexpr double kPictureMargin = 0.05;

Json PoseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return {{"position", {pose.translation().x(), pose.translation().y(), pose.translation().z()}},
          {"orientation", {q.x(), q.y(), q.z(), q.w()}}};  // MoveIt's order
}

/// A joint limit: null for none (continuous joints: -inf, inf; JSON has no infinity).
Json LimitJson(double limit) { return std::isfinite(limit) ? Json(limit) : Json(nullptr); }

std::string Vector(const Eigen::Vector3d& v) {
  return "(" + Fixed(v.x(), 4) + ", " + Fixed(v.y(), 4) + ", " + Fixed(v.z(), 4) + ")";
}

/// The chain's configuration from --q, checked against its size and limits.
Eigen::VectorXd Configuration(const RobotArguments& args, const robot::KinematicChain& chain) {
  if (args.q.empty()) return Eigen::VectorXd::Zero(chain.Dof());
  if (static_cast<int>(args.q.size()) != chain.Dof()) {
    throw UsageError("--q needs " + std::to_string(chain.Dof()) + " values (" + std::to_string(chain.Dof()) +
                     " chain joints), got " + std::to_string(args.q.size()));
  }
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(args.q.data(), chain.Dof());
  for (int k = 0; k < chain.Dof(); ++k) {
    if (!(std::isfinite(q[k]) && q[k] >= chain.Lower()[k] && q[k] <= chain.Upper()[k])) {
      throw UsageError("--q: " + chain.JointNames()[static_cast<std::size_t>(k)] + " = " + General(q[k]) +
                       " is outside its limits [" + General(chain.Lower()[k]) + ", " + General(chain.Upper()[k]) + "]");
    }
  }
  return q;
}

}  // namespace

CLI::App* RegisterRobot(CLI::App& app, RobotArguments& args) {
  CLI::App* robot = app.add_subcommand(
      "robot", "Loads a robot description; prints its arm chain, joint limits and forward kinematics; draws it.");
  robot->footer(
      "The robot description file names the URDF, the arm chain (base link to tool link) and the hand\n"
      "(planner/README.md, \"Robot description files\"). Example:\n"
      "  pushgrasp robot data/robots/wam.yaml --q 0 0.9 0 1.6 0 0.6 0 --svg out/robot.svg\n\n"
      "Exit codes: 0 ok; 2 bad arguments or a bad robot, URDF, mesh or hand file; 1 an internal error or an\n"
      "unwritable output.");
  robot->add_option("robot", args.robot, "robot description file (YAML); not with --scene")
      ->capture_default_str()
      ->check(FileName())
      ->each([&args](const std::string&) { args.robot_given = true; });
  robot->add_option("--scene", args.scene, "take the robot and its base from this scene, draw it, check penetrations")
      ->type_name("PATH")
      ->check(FileName());
  robot->add_option("--q", args.q, "the chain's joint values (rad or m), base to tool; default all 0")
      ->type_name("Q...")
      ->check(Angle());
  robot->add_option("--base", args.base, "the base pose in the world: x y (m) yaw (rad)")
      ->expected(3)
      ->type_name("X Y YAW")
      ->check(Coordinate("X").application_index(0))
      ->check(Coordinate("Y").application_index(1))
      ->check(Angle("YAW").application_index(2));
  robot->add_option("--json", args.json, "where to write the link poses")->capture_default_str()->type_name("PATH");
  robot->add_option("--svg", args.svg, "where to write the top-down picture")->capture_default_str()->type_name("PATH");
  return robot;
}

int RunRobot(const RobotArguments& args, std::ostream& out) {
  if (args.robot_given && !args.scene.empty()) {
    throw UsageError("give a robot description file or --scene (whose robot section names one), not both");
  }
  CheckOutputPaths({{"--json", args.json}, {"--svg", args.svg}});
  std::optional<planner::Scene> scene;
  std::string description = args.robot;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(args.base[0], args.base[1], 0);
  base.linear() = Eigen::AngleAxisd(args.base[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (!args.scene.empty()) {
    scene = planner::LoadScene(args.scene);
    if (!scene->robot) throw UsageError("--scene: '" + args.scene + "' has no robot section");
    if (args.base != RobotArguments{}.base) throw UsageError("--base and --scene both give the base pose");
    description = scene->robot->description;
    base = scene->robot->base;
  }
  const planner::LoadedRobot robot = planner::LoadRobot(description);
  const robot::KinematicChain& chain = robot.chain;
  const Eigen::VectorXd q = Configuration(args, chain);
  const robot::Arm arm(robot.model, chain, base);
  const std::vector<Eigen::Isometry3d> poses = arm.LinkPoses(q);
  const Eigen::Isometry3d tool = chain.ToolPose(q);

  // What the arm penetrates in the scene, objects at their estimates.
  Json penetrations;
  std::string penetration_summary;
  geometry::SvgDocument svg(kPictureWidthPx, kPictureMargin);
  if (scene) {
    const planner::CollisionScene world = planner::BuildCollisionScene(*scene, arm, planner::ObjectPlacement::kAtEstimate);
    const robot::CollisionWorld::Penetrations hit = world.world.RobotPenetrations(poses);
    Json objects = Json::array();
    for (const int id : hit.objects) objects.push_back(world.object_names[static_cast<std::size_t>(id)]);
    penetrations = {{"support", hit.static_hit}, {"objects", objects}};
    // The world says whether some static body is hit, not which: name it when there is only one.
    const bool one_static = scene->supports.size() == 1 && scene->obstacles.empty();
    const std::string statics = one_static ? "the support " + scene->supports[0].name : "a support or obstacle";
    penetration_summary = hit.Free() ? "free" : std::string(hit.static_hit ? statics : "");
    for (const int id : hit.objects) {
      if (!penetration_summary.empty()) penetration_summary += ", ";
      penetration_summary += world.object_names[static_cast<std::size_t>(id)];
    }
    for (const planner::SceneSupport& support : scene->supports) {
      svg.AddPolygons(support.area.ToDoubles(), Style("#f2efe6", 1.0, "#8c7b5a", 1.0));
    }
    for (const planner::SceneObject& object : scene->objects) {
      const bool hit_here = std::find(objects.begin(), objects.end(), object.name) != objects.end();
      svg.AddPolygons(planner::FootprintAtEstimateOuter(object).ToDoubles(),
                      hit_here ? Style("#d62728", 0.6, "#7f0000", 1.2) : Style("#bdbdbd", 0.8, "#525252", 1.0));
    }
  }

  // The picture: each link's collision vertices projected on the floor, as a convex hull.
  const geometry::SvgStyle link_style = Style("#9ecae1", 0.55, "#08519c", 1.0);
  Json links = Json::array();
  for (std::size_t i = 0; i < robot.model.links.size(); ++i) {
    const robot::Link& link = robot.model.links[i];
    links.push_back({{"name", link.name}, {"pose", PoseJson(poses[i])}, {"triangles", link.collision.triangles.size()}});
    if (link.collision.triangles.empty()) continue;
    std::vector<Vec2> projected;
    for (const geometry::Vec3& v : link.collision.vertices) projected.push_back((poses[i] * v).head<2>());
    svg.AddPolygons(geometry::PolygonSet::ConvexHullOf(projected).ToDoubles(), link_style);
  }
  // Penetrated objects again on top of the arm, outlined, so that the arm does not hide them.
  if (scene) {
    for (const planner::SceneObject& object : scene->objects) {
      if (std::find(penetrations["objects"].begin(), penetrations["objects"].end(), object.name) ==
          penetrations["objects"].end()) {
        continue;
      }
      svg.AddPolygons(planner::FootprintAtEstimateOuter(object).ToDoubles(), Style("none", 1.0, "#d62728", 2.0));
    }
  }
  const Eigen::Isometry3d tool_world = arm.ToolPose(q);
  svg.AddPoint(tool_world.translation().head<2>(), Style("#d62728", 1.0, "#d62728", 1.0), 4);
  svg.AddPoint(base.translation().head<2>(), Style("#333333", 1.0, "#333333", 1.0), 4);
  // Axis arrows of the base, 10 cm: x red, y green.
  svg.AddPolyline({base.translation().head<2>(), (base * Eigen::Vector3d(0.1, 0, 0)).head<2>()},
                  Style("none", 1.0, "#d62728", 2.0), false);
  svg.AddPolyline({base.translation().head<2>(), (base * Eigen::Vector3d(0, 0.1, 0)).head<2>()},
                  Style("none", 1.0, "#2ca02c", 2.0), false);
  svg.AddLegendEntry("link collision meshes, seen from above (convex hulls)", link_style);
  svg.AddLegendEntry("tool frame '" + chain.ToolLink() + "' at " + Vector(tool_world.translation()) + " m",
                     Style("#d62728", 1.0, "#d62728", 1.0));
  svg.AddLegendEntry("base '" + chain.BaseLink() + "' (x red, y green)", Style("#333333", 1.0, "#333333", 1.0));
  if (scene) {
    svg.AddLegendEntry("scene objects at their estimates (red: penetrated by the arm)", Style("#bdbdbd", 0.8, "#525252", 1.0));
  }
  ReserveLegendBand(scene ? 4 : 3, kPictureWidthPx, kPictureMargin, svg);
  svg.SetTitle(robot.description.name + " top-down at q = [" + [&] {
    std::string s;
    for (int k = 0; k < chain.Dof(); ++k) s += (k ? ", " : "") + Fixed(q[k], 2);
    return s;
  }() + "]");

  Json joints = Json::array();
  for (int k = 0; k < chain.Dof(); ++k) {
    joints.push_back({{"name", chain.JointNames()[static_cast<std::size_t>(k)]},
                      {"lower", LimitJson(chain.Lower()[k])},
                      {"upper", LimitJson(chain.Upper()[k])},
                      {"max_velocity", chain.MaxVelocity()[k]},
                      {"q", q[k]}});
  }
  const Json json = {{"robot", robot.description.name},
                     {"description", description},
                     {"urdf", robot.description.urdf.string()},
                     {"base_link", chain.BaseLink()},
                     {"tool_link", chain.ToolLink()},
                     {"base_pose", PoseJson(base)},
                     {"chain", std::move(joints)},
                     {"tool_pose_in_base", PoseJson(tool)},
                     {"links", std::move(links)},
                     {"scene", scene ? Json(args.scene) : Json(nullptr)},
                     {"penetrations", scene ? penetrations : Json(nullptr)},
                     {"warnings", robot.warnings}};
  const std::vector<OutputFile> files = {{args.json, JsonFileText(json)}, {args.svg, svg.ToString()}};
  WriteFilesAtomically(files);

  out << robot.description.name << ": " << robot.model.links.size() << " links, " << robot.model.joints.size()
      << " joints (URDF " << robot.description.urdf.string() << ")\n";
  for (const std::string& w : robot.warnings) out << "  " << w << "\n";
  out << "chain " << chain.BaseLink() << " -> " << chain.ToolLink() << ", " << chain.Dof() << " joints:\n";
  for (int k = 0; k < chain.Dof(); ++k) {
    out << "  " << chain.JointNames()[static_cast<std::size_t>(k)] << "  [" << Fixed(chain.Lower()[k], 3) << ", "
        << Fixed(chain.Upper()[k], 3) << "]  max " << Fixed(chain.MaxVelocity()[k], 2) << "/s  q = " << Fixed(q[k], 4)
        << "\n";
  }
  const Eigen::AngleAxisd turn(tool.linear());
  out << "tool in base frame: position " << Vector(tool.translation()) << " m, rotation " << Fixed(turn.angle(), 4)
      << " rad about " << Vector(turn.axis()) << "\n";
  out << "hand: " << robot.hand.name << " (" << robot.hand.apertures.size() << " apertures)\n";
  out << "payload " << General(robot.payload()) << " kg, " << robot.disabled_collisions.size()
      << " disabled collision pairs"
      << (robot.description.srdf.empty() ? std::string(" (no SRDF)") : " (SRDF " + robot.description.srdf.string() + ")")
      << "\n";
  if (scene) out << "in scene '" << scene->name << "': " << penetration_summary << "\n";
  PrintWritten(files, out);
  return kExitOk;
}

Command AddRobotCommand(CLI::App& app) {
  auto args = std::make_shared<RobotArguments>();
  CLI::App* subcommand = RegisterRobot(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream&) { return RunRobot(*args, out); }};
}

}  // namespace pushgrasp::apps
