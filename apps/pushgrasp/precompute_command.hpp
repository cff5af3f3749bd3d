#pragma once
/// `pushgrasp precompute SCENE.yaml [--cache DIR] [--hand PATH] [--object NAME]... [--aperture A]...
/// [--action all|push-grasp|sweep]`: traces and stores the box capture regions the planner will
/// ask for in a scene, so that planning reads them instead of simulating (the paper computes them
/// offline). For every box of the scene (or those named): the push-grasp region at every aperture
/// of the hand the box fits (those PushGraspCapture accepts), and the sweep region (boxes with
/// sides up to limits::kMaxSweptBoxSize), every slice, through regions::CaptureLibrary into the
/// writable cache folder. Cylinders have a closed form and nothing to store. A progress bar on
/// stderr (one line redrawn when stderr is a terminal, a line per region otherwise), a summary
/// on stdout.

#include <ostream>
#include <string>
#include <vector>

#include "apps/pushgrasp/capture_cache.hpp"
#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

struct PrecomputeArguments {
  std::string scene;
  std::string hand;                   ///< empty: the hand of the scene's robot description
  std::vector<std::string> objects;   ///< empty: every object of the scene
  std::vector<double> apertures;      ///< empty: every aperture of the hand
  std::string action = "all";         ///< "all", "push-grasp" or "sweep"
  CacheArguments cache;
};

/// Adds the `precompute` subcommand to `app`, parsing into `args` (which must outlive the parse).
CLI::App* RegisterPrecompute(CLI::App& app, PrecomputeArguments& args);

/// Checks everything (scene, hand, names, apertures, the cache folder) before any work, then
/// fills the cache, printing progress to `err` (redrawn in place when `err_is_terminal`) and a
/// summary to `out`. Returns kExitOk; throws as Command::run says: InputError or UsageError
/// (nothing written), OutputError when traces could not be written to the cache folder.
int RunPrecompute(const PrecomputeArguments& args, std::ostream& out, std::ostream& err, bool err_is_terminal);

/// RegisterPrecompute and RunPrecompute as a Command owning its arguments (a terminal is
/// assumed when `err` is std::cerr and file descriptor 2 is a terminal).
Command AddPrecomputeCommand(CLI::App& app);

}  // namespace pushgrasp::apps
