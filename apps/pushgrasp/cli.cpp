#include "apps/pushgrasp/cli.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "geometry/diagnostics.hpp"
#include "geometry/svg.hpp"
#include "planner/region_report.hpp"
#include "planner/scene.hpp"

namespace pushgrasp::apps {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using geometry::PolygonSet;
using planner::RegionReport;
using planner::Scene;

/// A file that could not be written: the user's environment, not a bug, so it gets a plain
/// message rather than "internal error".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string General(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string Count(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

Json RingJson(const geometry::Ring2d& ring) {
  Json points = Json::array();
  for (const geometry::Vec2& p : ring) points.push_back({p.x(), p.y()});
  return points;
}

Json PolygonsJson(const PolygonSet& set) {
  Json polygons = Json::array();
  for (const geometry::PolygonWithHoles2d& polygon : set.ToDoubles()) {
    Json holes = Json::array();
    for (const geometry::Ring2d& hole : polygon.holes) holes.push_back(RingJson(hole));
    polygons.push_back({{"outer", RingJson(polygon.outer)}, {"holes", std::move(holes)}});
  }
  return polygons;
}

Json SlicedJson(const regions::SlicedRegion& region, const char* bound) {
  Json slices = Json::array();
  for (const regions::Slice& slice : region.slices()) {
    slices.push_back({{"theta", {slice.theta.lo, slice.theta.hi}}, {"polygons", PolygonsJson(slice.xy)}});
  }
  return {{"bound", bound}, {"slices", std::move(slices)}};
}

Json ReportJson(const Scene& scene, const RegionReport& report) {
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
      {"support", {{"name", scene.support.name}, {"height", scene.support.height}, {"polygon", RingJson(scene.support.ring)}}},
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
       {{"uncertainty", SlicedJson(report.uncertainty, "outer")},
        {"volume", {{"bound", "outer"}, {"polygons", PolygonsJson(report.volume)}}},
        {"ngr_footprint", {{"bound", "outer"}, {"polygons", PolygonsJson(report.ngr.Footprint())}}},
        {"goal_region", SlicedJson(report.goal_region, "inner")}}},
  };
}

void PrintSummary(const Scene& scene, const RegionReport& report, std::ostream& out) {
  const planner::SceneObject& goal = scene.GoalObject();
  out << "scene '" << scene.name << "' (" << scene.file << "): " << scene.objects.size() << " objects on '"
      << scene.support.name << "' at z = " << Fixed(scene.support.height, 3) << " m, goal '" << goal.name << "'\n";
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

/// Writes every file or none: all temporaries first, then the renames (which do not fail on one
/// file system short of a vanished directory). Creates missing parent directories.
void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temporaries;
  const auto discard = [&] {
    std::error_code ignored;
    for (const std::string& tmp : temporaries) fs::remove(tmp, ignored);
  };
  for (const auto& [path, contents] : files) {
    const fs::path parent = fs::path(path).parent_path();
    std::error_code error;
    if (!parent.empty()) fs::create_directories(parent, error);
    if (error) {
      discard();
      throw OutputError("cannot create directory '" + parent.string() + "': " + error.message());
    }
    const std::string tmp = path + ".tmp";
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    if (file) temporaries.push_back(tmp);
    file << contents;
    file.close();
    if (!file) {
      discard();
      throw OutputError("cannot write '" + tmp + "'");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code error;
    fs::rename(temporaries[i], files[i].first, error);
    if (error) {
      discard();
      throw OutputError("cannot rename '" + temporaries[i] + "' to '" + files[i].first + "': " + error.message());
    }
  }
}

struct RegionsArguments {
  std::string scene;
  std::string svg = "out/regions.svg";
  std::string json = "out/regions.json";
};

/// Prints a command-line problem the way scene diagnostics are printed, and returns kExitBadInput.
int BadArguments(const std::string& message, std::ostream& err) {
  err << geometry::Diagnostic{"pushgrasp", 0, 0, message}.ToString() << "\n";
  return kExitBadInput;
}

int RunRegions(const RegionsArguments& args, std::ostream& out, std::ostream& err) {
  if (args.svg.empty() || args.json.empty()) return BadArguments("--svg and --json need a file name", err);
  if (fs::absolute(args.svg).lexically_normal() == fs::absolute(args.json).lexically_normal()) {
    return BadArguments("--svg and --json name the same file '" + args.svg + "'", err);
  }
  Scene scene;
  try {
    scene = planner::LoadScene(args.scene);
  } catch (const geometry::InputError& e) {
    for (const geometry::Diagnostic& d : e.diagnostics()) err << d.ToString() << "\n";
    return kExitBadInput;
  }
  const RegionReport report = planner::ComputeRegionReport(scene);
  geometry::SvgDocument svg;
  planner::DrawRegionReport(scene, report, svg);
  // Names are valid UTF-8 (the loader checks), but a file name need not be: replace, don't throw.
  const std::string json = ReportJson(scene, report).dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
  WriteFilesAtomically({{args.svg, svg.ToString()}, {args.json, json}});
  PrintSummary(scene, report, out);
  out << "wrote " << args.svg << "\nwrote " << args.json << "\n";
  return kExitOk;
}

}  // namespace

int RunPushgrasp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app("Plans push-grasps in clutter with exact regions (CGAL).", "pushgrasp");
  app.set_version_flag("--version", std::string("pushgrasp ") + PUSHGRASP_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Run 'pushgrasp regions --help' for the regions subcommand.\n"
      "Exit codes: 0 ok; 2 a bad scene file or bad arguments (diagnostics on stderr, one per line:\n"
      "file:line:column: error: message); 1 an internal error or an output that could not be written.");

  RegionsArguments regions_args;
  CLI::App* regions = app.add_subcommand(
      "regions", "Computes the regions of a scene's goal object o: U, Volume(o, U), the NGR and G; writes SVG + JSON.");
  regions->footer(
      "U(o): where o may be (outer bound). Volume(o, U): the area o may cover (outer). NGR: the area the other\n"
      "objects may cover (outer). G: where o may be put down, on the support and clear of the NGR (inner).\n"
      "Prints a summary with sizes and build times. Everything is computed before anything is written;\n"
      "each file is replaced atomically, and nothing is written when the scene has errors.\n"
      "Example: pushgrasp regions data/scenes/tabletop.yaml --svg out/tabletop.svg\n\n"
      "Exit codes: 0 ok; 2 a bad scene file or bad arguments; 1 an internal error or an unwritable output.");
  regions->add_option("scene", regions_args.scene, "scene file (YAML; format in planner/README.md)")
      ->required()
      ->type_name("SCENE.yaml");
  regions->add_option("--svg", regions_args.svg, "where to write the top-down picture")
      ->capture_default_str()
      ->type_name("PATH");
  regions->add_option("--json", regions_args.json, "where to write the numbers and every polygon as JSON")
      ->capture_default_str()
      ->type_name("PATH");

  try {
    // CLI11 consumes the arguments from the back.
    app.parse(std::vector<std::string>(args.rbegin(), args.rend()));
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e, out, err);
    const int code = BadArguments(e.what(), err);
    err << "Run 'pushgrasp --help' for usage.\n";
    return code;
  }

  try {
    return RunRegions(regions_args, out, err);
  } catch (const OutputError& e) {
    err << geometry::Diagnostic{"pushgrasp", 0, 0, e.what()}.ToString() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "pushgrasp: internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace pushgrasp::apps
