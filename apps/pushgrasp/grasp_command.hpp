#pragma once
/// `pushgrasp grasp SCENE.yaml [--object NAME] [--direct] [--json PATH] [--svg PATH]`: can this
/// object be grasped now, with everything else left where it is? Runs the action library's
/// PushGrasp (or, with --direct, DirectGrasp) on the scene's robot with avoidVol = every other
/// object's Volume(i, U(i)) and G = StablePoses on the supports (planner/actions/), re-checks
/// the action found with VerifyAction, prints it with the search's times, and writes it as JSON
/// (parameters, trajectory with joint names, nu's regions) and as a top-down SVG (the hand at
/// the push's start and at capture, the capture region used, the arm's swept footprint, nu).

#include <iostream>
#include <ostream>
#include <string>

#include "apps/pushgrasp/capture_cache.hpp"
#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

struct GraspArguments {
  std::string scene;
  std::string object;   ///< empty: the scene's goal object
  bool direct = false;  ///< DirectGrasp (no push) instead of PushGrasp
  std::string json = "out/grasp.json";
  std::string svg = "out/grasp.svg";
  CacheArguments cache;  ///< --cache, --no-cache, --no-shipped (capture_cache.hpp)
};

/// Adds the `grasp` subcommand to `app`, parsing into `args` (which must outlive the parse).
CLI::App* RegisterGrasp(CLI::App& app, GraspArguments& args);

/// Loads the scene and its robot, searches for the grasp, writes both files (all-or-nothing;
/// nothing on bad input) and prints the action or why there is none. Returns kExitOk when an
/// action was found and re-checked, kExitFailure when there is none (the files describe the
/// failure and its best candidate); throws as Command::run documents (UsageError for an unknown
/// --object or a scene without a robot; std::logic_error, an internal error, if VerifyAction
/// refuses the action found, naming its problems).
/// Capture-cache warnings go to `err`.
int RunGrasp(const GraspArguments& args, std::ostream& out, std::ostream& err = std::cerr);

/// RegisterGrasp and RunGrasp as a Command owning its arguments.
Command AddGraspCommand(CLI::App& app);

}  // namespace pushgrasp::apps
