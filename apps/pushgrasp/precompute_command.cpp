#include "apps/pushgrasp/precompute_command.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "apps/pushgrasp/arguments.hpp"
#include "apps/pushgrasp/cli.hpp"
#include "geometry/errors/contract.hpp"
#include "geometry/errors/diagnostics.hpp"
#include "geometry/physical_limits.hpp"
#include "planner/io/hand_file.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "planner/scene.hpp"
#include "regions/capture_library.hpp"
#include "regions/sliced_region.hpp"

namespace pushgrasp::apps {

namespace {

using mechanics::ObjectShape;

/// One region to fill: an object, an action, an aperture.
struct Job {
  const planner::SceneObject* object = nullptr;
  bool sweep = false;
  double aperture = 0;

  std::string Name() const {
    return object->name + (sweep ? " sweep" : " push-grasp a=" + General(aperture) + " m");
  }
};

/// Everything checked before any work.
struct Plan {
  planner::Scene scene;
  mechanics::HandGeometry hand;
  std::vector<Job> jobs;
  std::vector<std::string> skipped;  ///< what was left out and why, for the summary
};

mechanics::HandGeometry HandFor(const PrecomputeArguments& args, const planner::Scene& scene) {
  if (!args.hand.empty()) return planner::LoadHand(args.hand);
  if (!scene.robot) {
    throw UsageError("scene '" + scene.name + "' names no robot: give the hand with --hand PATH");
  }
  return planner::LoadRobot(scene.robot->description).hand;
}

Plan MakePlan(const PrecomputeArguments& args) {
  if (args.action != "all" && args.action != "push-grasp" && args.action != "sweep") {
    throw UsageError("--action must be all, push-grasp or sweep, got '" + args.action + "'");
  }
  if (args.cache.no_cache) throw UsageError("--no-cache: precompute fills the cache, it cannot do without one");
  Plan plan{planner::LoadScene(args.scene), {}, {}, {}};
  plan.hand = HandFor(args, plan.scene);
  std::vector<const planner::SceneObject*> objects;
  for (const std::string& name : args.objects) {
    const auto found = std::find_if(plan.scene.objects.begin(), plan.scene.objects.end(),
                                    [&](const planner::SceneObject& o) { return o.name == name; });
    if (found == plan.scene.objects.end()) {
      std::string names;
      for (const planner::SceneObject& o : plan.scene.objects) names += (names.empty() ? "" : ", ") + o.name;
      throw UsageError("--object: no object '" + Printable(name) + "' in scene '" + plan.scene.name + "' (objects: " +
                       names + ")");
    }
    if (std::find(objects.begin(), objects.end(), &*found) == objects.end()) objects.push_back(&*found);
  }
  if (args.objects.empty()) {
    for (const planner::SceneObject& o : plan.scene.objects)
      if (o.movable) objects.push_back(&o);
  }
  std::vector<double> apertures = args.apertures.empty() ? plan.hand.apertures : args.apertures;
  for (const double a : apertures) {
    try {
      plan.hand.PushGraspProfile(a);
    } catch (const std::invalid_argument&) {
      throw UsageError("--aperture: hand '" + plan.hand.name + "' cannot take aperture " + General(a) + " m (its apertures: " +
                       General(plan.hand.apertures.front()) + " to " + General(plan.hand.apertures.back()) + " m)");
    }
  }
  const bool grasps = args.action != "sweep", sweeps = args.action != "push-grasp";
  for (const planner::SceneObject* object : objects) {
    if (object->shape.kind() != ObjectShape::Kind::kBox) {
      plan.skipped.push_back(object->name + ": a cylinder (closed form, nothing to store)");
      continue;
    }
    if (grasps) {
      std::vector<std::string> too_small;
      for (const double a : apertures) {
        try {
          regions::PushGraspCapture(object->shape, plan.hand, a, PushRanges(*object));  // cheap: traces nothing
          plan.jobs.push_back({object, false, a});
        } catch (const std::invalid_argument&) {
          too_small.push_back(General(a));
        }
      }
      if (!too_small.empty()) {
        std::string list;
        for (const std::string& a : too_small) list += (list.empty() ? "" : ", ") + a;
        plan.skipped.push_back(object->name + ": push-grasp at aperture " + list + " m (the box does not fit)");
      }
    }
    if (sweeps) {
      if (std::max(object->shape.size_x(), object->shape.size_y()) > limits::kMaxSweptBoxSize) {
        plan.skipped.push_back(object->name + ": sweep (box sweep regions are traced for sides up to " +
                               General(limits::kMaxSweptBoxSize) + " m)");
      } else {
        // The sweep profile does not depend on the aperture: any one the hand takes.
        plan.jobs.push_back({object, true, apertures.front()});
      }
    }
  }
  return plan;
}

/// Progress on stderr: one line redrawn with carriage returns on a terminal, else a line per
/// finished region.
class Progress {
 public:
  Progress(std::ostream& err, bool terminal, int total) : err_(err), terminal_(terminal), total_(total) {}

  void Slice(const std::string& job) {
    ++done_;
    if (!terminal_) return;
    const int width = 30, filled = total_ > 0 ? width * done_ / total_ : width;
    err_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done_ << "/" << total_ << " slices, "
         << Fixed(Seconds(), 0) << " s  " << job << "\x1b[K" << std::flush;
  }
  void Finished(const std::string& job, long long traced, long long read) {
    if (terminal_) return;
    err_ << "precompute: " << job << ": " << traced << " traced, " << read << " read (" << done_ << "/" << total_
         << " slices, " << Fixed(Seconds(), 1) << " s)\n"
         << std::flush;
  }
  void End() {
    if (terminal_ && done_ > 0) err_ << "\n" << std::flush;
  }
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::ostream& err_;
  bool terminal_;
  int total_, done_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

CLI::App* RegisterPrecompute(CLI::App& app, PrecomputeArguments& args) {
  CLI::App* command = app.add_subcommand(
      "precompute", "Traces and stores the box capture regions of a scene's objects, so that planning reads them.");
  command->footer(
      "Capture regions depend on the object's shape, the hand, the aperture, the parameter ranges and the action,\n"
      "never on where the object is: each is traced once (boxes: tens of seconds of CPU per aperture) and kept in\n"
      "the cache folder, one file per traced slice, which later runs read instead of simulating. For every box (or\n"
      "those named with --object): the push-grasp region at every aperture of the hand it fits (or those given with\n"
      "--aperture) and the sweep region. Cylinders have a closed form and need nothing stored. Example:\n"
      "  pushgrasp precompute data/scenes/tabletop.yaml --object juice_box --aperture 0.16\n\n"
      "Exit codes: 0 ok; 2 a bad scene, hand or arguments (nothing written); 1 an internal error or traces that\n"
      "could not be written to the cache folder.");
  command->add_option("scene", args.scene, "scene file (YAML)")->required()->type_name("SCENE")->check(FileName());
  command->add_option("--hand", args.hand, "hand description file (default: the hand of the scene's robot)")
      ->type_name("PATH")
      ->check(FileName());
  command->add_option("--object", args.objects, "only this object (repeatable)")->type_name("NAME");
  command->add_option("--aperture", args.apertures, "only this aperture (m, repeatable; default: the hand's)")
      ->type_name("A")
      ->check(HandSize());
  command->add_option("--action", args.action, "all, push-grasp or sweep")->capture_default_str();
  RegisterCacheOptions(*command, args.cache);
  return command;
}

int RunPrecompute(const PrecomputeArguments& args, std::ostream& out, std::ostream& err, bool err_is_terminal) {
  std::optional<Plan> plan;
  try {
    plan = MakePlan(args);
  } catch (const ContractViolation& e) {
    throw UsageError(e.message());
  }
  regions::CaptureLibrary library(LibraryOptions(args.cache, regions::CaptureOptions{}, err));
  if (library.cache_dir().empty()) {
    throw UsageError("no cache folder: neither XDG_CACHE_HOME nor HOME is set; give --cache DIR");
  }
  const std::vector<regions::ThetaInterval> slicing = regions::UniformSlicing(library.options().capture.slices, false);
  Progress progress(err, err_is_terminal, static_cast<int>(plan->jobs.size() * slicing.size()));
  out << "precompute: scene '" << plan->scene.name << "', hand '" << plan->hand.name << "', cache "
      << library.cache_dir().string() << "\n";
  for (const Job& job : plan->jobs) {
    const regions::CaptureLibraryStats before = library.stats();
    const mechanics::PushParameterRanges ranges = PushRanges(*job.object);
    for (const regions::ThetaInterval& slice : slicing) {
      const double middle = (slice.lo + slice.hi) / 2;
      // Distance 0: only the traces are wanted; the polygon work is a fraction of a slice's cost.
      if (job.sweep) {
        library.Sweep(job.object->shape, plan->hand, job.aperture, ranges).RegionOver(0, {middle, middle});
      } else {
        library.PushGrasp(job.object->shape, plan->hand, job.aperture, ranges).RegionOver(0, {middle, middle});
      }
      progress.Slice(job.Name());
    }
    const regions::CaptureLibraryStats after = library.stats();
    const long long traced = after.disk_misses - before.disk_misses, read = after.disk_hits - before.disk_hits;
    progress.Finished(job.Name(), traced, read);
    out << "  " << job.Name() << ": " << traced << " traced, " << read << " read\n";
  }
  progress.End();
  for (const std::string& s : plan->skipped) out << "  skipped " << s << "\n";
  const regions::CaptureLibraryStats stats = library.stats();
  if (const std::string summary = CacheSummary(library); !summary.empty()) out << summary << "\n";
  out << Count(static_cast<int>(plan->jobs.size()), "region") << " in " << Fixed(progress.Seconds(), 1) << " s\n";
  if (stats.write_failures > 0) {
    throw OutputError("could not write " + Count(static_cast<int>(stats.write_failures), "trace file") + " to " +
                      library.cache_dir().string() + " (see the warning above)");
  }
  return kExitOk;
}

Command AddPrecomputeCommand(CLI::App& app) {
  auto args = std::make_shared<PrecomputeArguments>();
  CLI::App* subcommand = RegisterPrecompute(app, *args);
  return {subcommand, [args](std::ostream& out, std::ostream& err) {
            return RunPrecompute(*args, out, err, &err == &std::cerr && ::isatty(STDERR_FILENO) == 1);
          }};
}

}  // namespace pushgrasp::apps
