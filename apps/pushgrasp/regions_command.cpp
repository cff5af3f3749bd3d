#include "apps/pushgrasp/regions_command.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "apps/pushgrasp/cli.hpp"
#include "geometry/svg.hpp"
#include "planner/region_report.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::apps {

namespace {

using planner::RegionReport;
using planner::Scene;

Json ReportJson(const Scene& scene, const RegionReport& report) {
  const planner::SceneSupport& support = scene.SupportOf(scene.GoalObject());
  Json objects = Json::array();
  for (const planner::SceneObject& object : scene.objects) {
    const regions::PoseGaussian& e = object.estimate;
    objects.push_back({{"name", object.name},
                       {"shape", object.shape.Describe()},
                       {"estimate", {e.x, e.y, e.theta}},
                       {"sigma", {e.sigma_x, e.sigma_y, e.sigma_theta}}});
  }
  Json slice_at_estimate = nullptr;
  if (report.goal_slice_at_estimate) {
    const regions::ThetaInterval& t = report.goal_slice_at_estimate->theta;
    slice_at_estimate = {{"theta", {t.lo, t.hi}}, {"area_m2", report.goal_slice_at_estimate_area}};
  }
  const planner::RegionTimings& t = report.timings;
  return {
      {"scene", scene.name},
      {"file", scene.file},
      {"goal_object", report.goal_object},
      {"support",  // the goal's
       {{"name", support.name}, {"height", support.height}, {"polygon", RingJson(support.ring)}}},
      {"objects", std::move(objects)},
      {"options",
       {{"epsilon", scene.options.epsilon},
        {"uncertainty_slices", scene.options.uncertainty_slices},
        {"goal_slices", scene.options.goal_slices}}},
      {"numbers",
       {{"uncertainty_measure_m2rad", report.uncertainty_measure},
        {"uncertainty_slices", report.uncertainty_slices},
        {"volume_area_m2", report.volume_area},
        {"ngr_area_m2", report.ngr_area},
        {"goal_measure_m2rad", report.goal_measure},
        {"goal_slices", report.goal_slices},
        {"goal_slice_at_estimate", std::move(slice_at_estimate)},
        {"goal_contains_uncertainty", report.goal_contains_uncertainty}}},
      {"timings_ms",
       {{"uncertainty", t.uncertainty_ms},
        {"volume", t.volume_ms},
        {"ngr", t.ngr_ms},
        {"goal_region", t.goal_region_ms},
        {"containment", t.containment_ms}}},
      {"regions",
       {{"uncertainty", RegionJson(report.uncertainty)},
        {"volume", {{"bound", "outer"}, {"polygons", PolygonsJson(report.volume)}}},
        {"ngr_footprint", {{"bound", "outer"}, {"polygons", PolygonsJson(report.ngr.Footprint())}}},
        {"goal_region", RegionJson(report.goal_region)}}},
  };
}

void PrintSummary(const Scene& scene, const RegionReport& report, std::ostream& out) {
  const planner::SceneObject& goal = scene.GoalObject();
  const planner::SceneSupport& support = scene.SupportOf(goal);
  out << "scene '" << scene.name << "' (" << scene.file << "): " << scene.objects.size() << " objects on '"
      << support.name << "' at z = " << Fixed(support.height, 3) << " m";
  if (scene.supports.size() > 1) out << " (the goal's support, of " << scene.supports.size() << ")";
  out << ", goal '" << goal.name << "'\n";
  for (const planner::SceneObject& object : scene.objects) {
    const regions::PoseGaussian& e = object.estimate;
    out << "  " << (object.name == goal.name ? "* " : "  ") << object.name << ": " << object.shape.Describe()
        << " at (" << Fixed(e.x, 3) << ", " << Fixed(e.y, 3) << ", " << Fixed(e.theta, 2) << " rad), sigma ("
        << Fixed(e.sigma_x, 3) << ", " << Fixed(e.sigma_y, 3) << ", " << Fixed(e.sigma_theta, 3) << ")\n";
  }
  const planner::RegionTimings& t = report.timings;
  const auto row = [&](const std::string& name, const std::string& what, double ms) {
    out << "  " << name << std::string(name.size() < 22 ? 22 - name.size() : 1, ' ') << what << "  ["
        << Fixed(ms, 1) << " ms]\n";
  };
  out << "regions of '" << goal.name << "' (epsilon " << General(scene.options.epsilon) << "):\n";
  row("U (outer)", Count(report.uncertainty_slices, "slice") + ", measure " +
                       General(report.uncertainty_measure) + " m^2 rad",
      t.uncertainty_ms);
  row("Volume(o, U) (outer)", "area " + General(report.volume_area) + " m^2", t.volume_ms);
  row("NGR (outer)",
      "from " + Count(static_cast<int>(scene.objects.size()) - 1, "object") + ", area " + General(report.ngr_area) +
          " m^2",
      t.ngr_ms);
  std::string at_estimate = "empty at theta = " + Fixed(goal.estimate.theta, 2);
  if (report.goal_slice_at_estimate) {
    const regions::ThetaInterval& slice = report.goal_slice_at_estimate->theta;
    at_estimate = "area " + General(report.goal_slice_at_estimate_area) + " m^2 in the slice [" +
                  Fixed(slice.lo, 2) + ", " + Fixed(slice.hi, 2) + "] of theta = " + Fixed(goal.estimate.theta, 2);
  }
  row("G (inner)",
      Count(report.goal_slices, "slice") + ", measure " + General(report.goal_measure) + " m^2 rad; " +
          at_estimate,
      t.goal_region_ms);
  row("G contains U", report.goal_contains_uncertainty ? "yes" : "no", t.containment_ms);
}

}  // namespace

CLI::App* RegisterRegions(CLI::App& app, RegionsArguments& args) {
  CLI::App* regions = app.add_subcommand(
      "regions", "Computes the regions of a scene's goal object o: U, Volume(o, U), the NGR and G; writes SVG + JSON.");
  regions->footer(
      "U(o): where o may be (outer bound). Volume(o, U): the area o may cover (outer). NGR: the area the other\n"
      "objects may cover (outer). G: where o may be put down, on the support and clear of the NGR (inner).\n"
      "Prints a summary with sizes and build times. Everything is computed before anything is written;\n"
      "each file is replaced atomically, and nothing is written when the scene has errors.\n"
      "Example: pushgrasp regions data/scenes/tabletop.yaml --svg out/tabletop.svg\n\n"
      "Exit codes: 0 ok; 2 a bad scene file or bad arguments; 1 an internal error or an unwritable output.");
  regions->add_option("scene", args.scene, "scene file (YAML; format in planner/README.md)")
      ->required()
      ->type_name("SCENE.yaml");
  regions->add_option("--svg", args.svg, "where to write the top-down picture")
      ->capture_default_str()
      ->type_name("PATH");
  regions->add_option("--json", args.json, "where to write the numbers and every polygon as JSON")
      ->capture_default_str()
      ->type_name("PATH");
  return regions;
}

int RunRegions(const RegionsArguments& args, std::ostream& out) {
  CheckOutputPaths({{"--svg", args.svg}, {"--json", args.json}});
  const Scene scene = planner::LoadScene(args.scene);
  const RegionReport report = planner::ComputeRegionReport(scene);
  geometry::SvgDocument svg;
  planner::DrawRegionReport(scene, report, svg);
  // Names are valid UTF-8 (the loader checks), but a file name need not be: JsonFileText replaces.
  const std::vector<OutputFile> files = {{args.svg, svg.ToString()},
                                         {args.json, JsonFileText(ReportJson(scene, report))}};
  WriteFilesAtomically(files);
  PrintSummary(scene, report, out);
  PrintWritten(files, out);
  return kExitOk;
}

Command AddRegionsCommand(CLI::App& app) {
  auto args = std::make_shared<RegionsArguments>();
  CLI::App* subcommand = RegisterRegions(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream&) { return RunRegions(*args, out); }};
}

}  // namespace pushgrasp::apps
