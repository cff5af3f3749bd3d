#include "apps/pushgrasp/plan_output.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "apps/pushgrasp/action_output.hpp"
#include "apps/pushgrasp/drawing.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::PolygonSet;
using geometry::SvgStyle;
using geometry::Vec2;
using planner::Action;
using planner::ActionEnvironment;
using planner::ActionKind;
using planner::ObjectState;
using planner::Plan;
using planner::PlanStep;

constexpr double kPictureWidthPx = 900.0;
constexpr double kPictureMargin = 0.05;

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Quoted(const std::string& name) { return "'" + name + "'"; }

/// Where the object is after its step: the footprint of Volume(o, nu[last]) on its support, or
/// on every support for a pickup's placement (outer).
PolygonSet EndFootprint(const ActionEnvironment& env, const Action& action) {
  const ObjectState& object = env.Object(action.object);
  if (action.kind != ActionKind::kPickUp)
    return ObjectVolumeOuter(object, action.nu.back().region, env.supports().at(object.support).z).Footprint();
  std::vector<PolygonSet> parts;
  for (const regions::SupportSurface& support : env.supports())
    parts.push_back(ObjectVolumeOuter(object, action.nu.back().region, support.z).Footprint());
  return PolygonSet::UnionOf(parts);
}

/// G of a step on each support, as the area the object's footprint must lie in: the support's
/// area less the NGR's area over the object's height there (an inner bound: the NGR is outer).
Json GoalJson(const ActionEnvironment& env, const PlanStep& step) {
  const ObjectState& object = env.Object(step.action.object);
  Json supports = Json::array();
  for (const regions::SupportSurface& support : step.goal.supports) {
    const PolygonSet free =
        support.area.Difference(step.goal.ngr.AreaOverlapping(support.z, support.z + object.shape.height()));
    supports.push_back({{"z", support.z}, {"free_area", PolygonsJson(free)}});
  }
  return {{"what", "StablePoses(o) - NGR: poses whose footprint lies in free_area on one support"},
          {"bound", "inner"},
          {"supports", std::move(supports)}};
}

Json StepActionJson(const PlanRun& run, std::size_t k) {
  const ActionEnvironment& env = *run.env;
  const PlanStep& step = run.plan.steps[k];
  Json json = ActionJson(env, step.action, KindName(run.plan, step.action));
  json["step"] = k + 1;
  json["planning_depth"] = step.depth;
  json["moves"] = std::vector<std::string>{step.action.object};
  json["clears"] = step.clears;
  const int for_step = ClearedFor(run.plan, k);
  json["out_of_the_way_of_step"] = for_step < 0 ? Json(nullptr) : Json(for_step + 1);
  json["avoided"] = step.avoided;
  json["ngr"] = VolumeJson(step.goal.ngr, "outer");
  json["goal"] = GoalJson(env, step);
  json["avoid_volume"] = VolumeJson(step.avoid_volume, "outer");
  return json;
}

Json GoToJson(const PlanRun& run, const Action& go_to, const regions::WorkspaceVolume& avoided, int to_step) {
  Json json = ActionJson(*run.env, go_to, "goto");
  json["to_step"] = to_step;
  json["moves"] = Json::array();
  json["avoid_volume"] = VolumeJson(avoided, "outer");
  return json;
}

// ---- pictures ----

struct Styles {
  SvgStyle volume = Style("#bdbdbd", 0.35, "#969696", 0.8);
  SvgStyle other = Style("#bdbdbd", 0.9, "#525252", 1.0);
  SvgStyle moved_from = Style("none", 1.0, "#7f0000", 1.0, "4 3");
  SvgStyle cleared = Style("#d62728", 0.45, "#7f0000", 1.4);
  SvgStyle moved_to = Style("#c7b7e0", 0.6, "#6a51a3", 1.0);
  SvgStyle ngr = Style("#fb6a4a", 0.22, "#cb181d", 0.8, "2 2");
  SvgStyle footprint = Style("#9ecae1", 0.35, "#4292c6", 0.8);
  SvgStyle capture = Style("#2ca02c", 0.3, "#1b6e1b", 1.2);
  SvgStyle uncertainty = Style("#ff7f0e", 0.45, "#a05000", 1.2);
  SvgStyle nu = Style("none", 1.0, "#9467bd", 0.8, "3 2");
  SvgStyle nu_last = Style("#9467bd", 0.6, "#3f007d", 2.5);
  SvgStyle hand_start = Style("#d9d9d9", 0.9, "#333333", 1.2);
  SvgStyle hand_end = Style("none", 1.0, "#333333", 1.2, "5 3");
  SvgStyle arrow = Style("none", 1.0, "#3f007d", 1.6);
};

/// The execution index of the step that moves `object`, or -1.
int StepMoving(const Plan& plan, const std::string& object) {
  for (std::size_t k = 0; k + 1 < plan.steps.size(); ++k)
    if (plan.steps[k].action.object == object) return static_cast<int>(k);
  return -1;
}

std::string StepLabel(const PlanRun& run, std::size_t k) {
  const Action& action = run.plan.steps[k].action;
  return KindName(run.plan, action) + " of " + Quoted(action.object);
}

Vec2 Centre(const PolygonSet& set) {
  const geometry::Box2d box = set.Bounds();
  return (box.min + box.max) / 2;
}

void DrawArrow(const Vec2& from, const Vec2& to, const SvgStyle& style, geometry::SvgDocument& svg) {
  if ((to - from).norm() < 1e-3) return;
  svg.AddPolyline({from, to}, style, false);
  const Vec2 v = (to - from).normalized(), n(-v.y(), v.x());
  const double head = 0.015;
  svg.AddPolygons({{{to, to - head * v + 0.4 * head * n, to - head * v - 0.4 * head * n}, {}}},
                  Style(style.stroke, 1.0, style.stroke, 1.0));
}

/// Without a plan: the deepest step that failed (its NGR, the object's U and each action's best
/// candidate: hand and nu). Returns the legend rows added.
int DrawFailedStep(const PlanRun& run, const Styles& s, geometry::SvgDocument& svg) {
  const Plan& plan = run.plan;
  const auto text_row = [&](const std::string& text) { svg.AddLegendEntry(text, Style("none", 0.0, "none", 0.0)); };
  int rows = 0;
  const std::string& failure = plan.failure;
  for (std::size_t at = 0; at < failure.size() && rows < 6; at += 110, ++rows)
    text_row((at == 0 ? "no plan: " : "  ") + failure.substr(at, 110));
  if (!plan.failed_step) return rows;
  const planner::FailedStep& failed = *plan.failed_step;
  const ActionEnvironment& env = *run.env;
  svg.AddPolygons(failed.goal.ngr.Footprint().ToDoubles(), s.ngr);
  svg.AddPolygons(env.Object(failed.object).uncertainty.Untyped().Projection().ToDoubles(), s.uncertainty);
  for (const Action& candidate : failed.best_candidates) {
    if (candidate.push) DrawHandMotion(env, *candidate.push, s.hand_start, s.hand_end, svg);
    if (!candidate.nu.empty()) svg.AddPolygons(candidate.nu.back().region.Untyped().Projection().ToDoubles(), s.nu_last);
  }
  svg.AddLegendEntry("the NGR " + Quoted(failed.object) + " could not be moved out of (planning step " +
                         std::to_string(failed.depth) + ")",
                     s.ngr);
  svg.AddLegendEntry("U of " + Quoted(failed.object), s.uncertainty);
  rows += 2;
  if (!failed.best_candidates.empty()) {
    svg.AddLegendEntry("each refusing action's best candidate: hand and nu's last region", s.nu_last);
    ++rows;
  }
  return rows;
}

}  // namespace

std::string KindName(const Plan& plan, const Action& action) {
  if (action.kind == ActionKind::kPushGrasp && plan.planner == planner::PlannerKind::kPickAndPlace)
    return "direct-grasp";
  return planner::ToString(action.kind);
}

int ClearedFor(const Plan& plan, std::size_t step) {
  const std::string& object = plan.steps.at(step).action.object;
  for (std::size_t j = step + 1; j < plan.steps.size(); ++j)
    if (Contains(plan.steps[j].clears, object)) return static_cast<int>(j);
  return -1;
}

Json PlanJson(const PlanRun& run) {
  const Plan& plan = run.plan;
  const ActionEnvironment& env = *run.env;
  const auto seconds = [&](const char* kind) {
    const auto it = plan.time_by_action.find(kind);
    return it == plan.time_by_action.end() ? 0.0 : it->second;
  };
  Json actions = Json::array();
  if (plan.start) actions.push_back(GoToJson(run, *plan.start, plan.start_avoid, 1));
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    actions.push_back(StepActionJson(run, k));
    if (plan.steps[k].go_to)
      actions.push_back(GoToJson(run, *plan.steps[k].go_to, plan.steps[k].go_to_avoid, static_cast<int>(k) + 2));
  }
  Json objects = Json::array();
  for (const ObjectState& o : env.objects()) objects.push_back(ObjectJson(env, o));
  Json obstacles = Json::array();
  for (const planner::SceneObstacle& o : run.scene->obstacles) obstacles.push_back(o.name);
  return {
      {"scene", run.scene->name},
      {"file", run.scene->file},
      {"robot", run.scene->robot ? Json(run.scene->robot->description) : Json(nullptr)},
      {"goal_object", run.scene->goal_object},
      {"status", planner::ToString(plan.status)},
      {"planner", planner::ToString(plan.planner)},
      {"seed", plan.seed},
      {"planning_time_s", plan.planning_time_s},
      {"time_by_action",
       {{"goto", seconds("goto")},
        {"pickup", seconds("pickup")},
        {"sweep", seconds("sweep")},
        {"push_grasp", seconds("push-grasp")}}},
      {"action_searches", plan.steps_tried},
      {"actions", std::move(actions)},
      {"failure", plan.status == planner::PlanStatus::kFound ? Json(nullptr) : Json(plan.failure)},
      {"supports", SupportsJson(env)},
      {"obstacles", std::move(obstacles)},
      {"objects", std::move(objects)},
  };
}

geometry::SvgDocument DrawPlanStep(const PlanRun& run, std::size_t k) {
  const ActionEnvironment& env = *run.env;
  const Plan& plan = run.plan;
  const PlanStep& step = plan.steps.at(k);
  const Action& action = step.action;
  const Styles s;
  geometry::SvgDocument svg(kPictureWidthPx, kPictureMargin);
  DrawSupportsAndObstacles(env, *run.scene, svg);
  svg.AddPolygons(step.goal.ngr.Footprint().ToDoubles(), s.ngr);
  svg.AddPolygons(run.arm_footprints.at(k).ToDoubles(), s.footprint);
  // The other objects as this step finds them: those moved by an earlier step where they were
  // (dashed; red if moved out of this step's way) and where that step leaves them; the others
  // where they stand.
  for (const ObjectState& o : env.objects()) {
    if (o.name == action.object) continue;
    const int moved_by = StepMoving(plan, o.name);
    const PolygonSet start = env.UncertaintyVolumeOf(o).Footprint();
    if (moved_by >= 0 && moved_by < static_cast<int>(k)) {
      svg.AddPolygons(start.ToDoubles(), Contains(step.clears, o.name) ? s.cleared : s.moved_from);
      svg.AddPolygons(EndFootprint(env, plan.steps[static_cast<std::size_t>(moved_by)].action).ToDoubles(), s.moved_to);
    } else {
      svg.AddPolygons(start.ToDoubles(), s.volume);
      const planner::SceneObject& scene_object = SceneObjectNamed(*run.scene, o.name);
      DrawObject(scene_object.shape, scene_object.estimate.x, scene_object.estimate.y, scene_object.estimate.theta,
                 s.other, svg);
    }
  }
  const ObjectState& object = env.Object(action.object);
  const std::optional<regions::InnerRegion<geometry::frames::World>> capture =
      CaptureRegionInWorld(env, action, plan.planner == planner::PlannerKind::kPickAndPlace);
  if (capture) svg.AddPolygons(capture->Untyped().Projection().ToDoubles(), s.capture);
  svg.AddPolygons(object.uncertainty.Untyped().Projection().ToDoubles(), s.uncertainty);
  for (std::size_t j = 1; j < action.nu.size(); ++j) {
    const bool last = j + 1 == action.nu.size();
    svg.AddPolygons(action.nu[j].region.Untyped().Projection().ToDoubles(), last ? s.nu_last : s.nu);
  }
  const planner::SceneObject& scene_object = SceneObjectNamed(*run.scene, action.object);
  DrawObject(scene_object.shape, scene_object.estimate.x, scene_object.estimate.y, scene_object.estimate.theta,
             Style("none", 1.0, "#a05000", 1.2), svg);
  if (action.push) DrawHandMotion(env, *action.push, s.hand_start, s.hand_end, svg);

  int rows = 0;
  const auto legend = [&](const std::string& label, const SvgStyle& style) {
    svg.AddLegendEntry(label, style);
    ++rows;
  };
  if (!step.goal.ngr.IsEmpty()) legend("NGR of this step (outer): what later steps' arm and objects sweep", s.ngr);
  legend("U of " + Quoted(action.object) + " (outer; positions of its centre)", s.uncertainty);
  if (action.push) {
    const planner::PushChoice& p = *action.push;
    legend("hand at the start: " + Fixed(Degrees(p.direction), 0) + " deg, aperture " + General(p.aperture) +
               " m; dashed: after d = " + General(p.distance) + " m",
           s.hand_start);
  }
  if (capture) {
    legend(std::string(action.kind == ActionKind::kSweep ? "sweep capture region" : "capture region") +
               " used (inner)",
           s.capture);
  }
  if (action.nu.size() > 1) {
    legend("nu during the action (outer)", s.nu);
    legend(action.kind == ActionKind::kPickUp ? "nu's last region: where it is placed, inside G"
                                              : "nu's last region, inside G",
           s.nu_last);
  }
  legend("the arm's swept footprint (outer)", s.footprint);
  if (!step.clears.empty()) {
    std::string names;
    for (const std::string& name : step.clears) names += (names.empty() ? "" : ", ") + Quoted(name);
    legend("in this step's way, moved first: " + names, s.cleared);
  }
  const bool earlier_moves = std::any_of(plan.steps.begin(), plan.steps.begin() + static_cast<std::ptrdiff_t>(k),
                                         [&](const PlanStep& earlier) { return earlier.action.object != action.object; });
  if (earlier_moves) legend("where the objects moved before this step end", s.moved_to);
  if (env.objects().size() > 1) legend("the other objects: Volume(i, U(i)) (outer) and estimates", s.volume);
  ReserveLegendBand(rows, kPictureWidthPx, kPictureMargin, svg);
  const int for_step = ClearedFor(plan, k);
  std::string title = run.scene->name + ", step " + std::to_string(k + 1) + " of " + std::to_string(plan.steps.size()) +
                      ": " + StepLabel(run, k);
  if (for_step >= 0) title += ", out of the way of step " + std::to_string(for_step + 1) + " (" +
                              StepLabel(run, static_cast<std::size_t>(for_step)) + ")";
  svg.SetTitle(title);
  return svg;
}

geometry::SvgDocument DrawPlanOverview(const PlanRun& run) {
  const ActionEnvironment& env = *run.env;
  const Plan& plan = run.plan;
  const Styles s;
  geometry::SvgDocument svg(kPictureWidthPx, kPictureMargin);
  DrawSupportsAndObstacles(env, *run.scene, svg);
  for (const ObjectState& o : env.objects()) {
    const bool acted_on = std::any_of(plan.steps.begin(), plan.steps.end(),
                                      [&](const PlanStep& step) { return step.action.object == o.name; });
    svg.AddPolygons(env.UncertaintyVolumeOf(o).Footprint().ToDoubles(), acted_on ? s.moved_from : s.volume);
    const planner::SceneObject& scene_object = SceneObjectNamed(*run.scene, o.name);
    DrawObject(scene_object.shape, scene_object.estimate.x, scene_object.estimate.y, scene_object.estimate.theta,
               o.name == run.scene->goal_object ? Style("#ff7f0e", 0.8, "#a05000", 1.2) : s.other, svg);
  }
  int rows = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Action& action = plan.steps[k].action;
    const ObjectState& object = env.Object(action.object);
    const Vec2 from = object.estimate;
    const bool last = k + 1 == plan.steps.size();
    std::string label = std::to_string(k + 1) + ". " + StepLabel(run, k);
    if (action.push && !last) label += ": " + General(action.push->distance) + " m along " +
                                       Fixed(Degrees(action.push->direction), 0) + " deg";
    if (!last) {
      const PolygonSet end = EndFootprint(env, action);
      svg.AddPolygons(end.ToDoubles(), s.moved_to);
      DrawArrow(from, Centre(end), s.arrow, svg);
      const int for_step = ClearedFor(plan, k);
      if (for_step >= 0) label += ", out of the way of step " + std::to_string(for_step + 1);
    } else if (action.push) {
      DrawHandMotion(env, *action.push, s.hand_start, s.hand_end, svg);
    }
    svg.AddText(from + Vec2(0.0, 0.05), std::to_string(k + 1), 16.0, "#3f007d");
    svg.AddLegendEntry(label, last ? s.hand_start : s.moved_to);
    ++rows;
  }
  if (plan.steps.empty()) rows += DrawFailedStep(run, s, svg);
  svg.AddLegendEntry("dashed: where the moved objects start (Volume(i, U(i)), outer)", s.moved_from);
  ++rows;
  ReserveLegendBand(rows, kPictureWidthPx, kPictureMargin, svg);
  svg.SetTitle(run.scene->name + ": " + planner::ToString(plan.planner) + " plan, " +
               (plan.status == planner::PlanStatus::kFound
                    ? std::to_string(plan.steps.size()) + " steps in execution order"
                    : planner::ToString(plan.status)) +
               " (" + Fixed(plan.planning_time_s, 1) + " s)");
  return svg;
}

}  // namespace pushgrasp::apps
