#pragma once
/// `pushgrasp capture (--cylinder R | --box SX SY) --aperture A --distance D [--action sweep]
/// [...]`: the push-grasp capture region C(a, d) of one object by a hand
/// (regions::PushGraspCapture, hand frame), or the sweep capture region (regions::SweepCapture,
/// sweep frame), as JSON (slices with polygon vertices, parameters, tolerance) and an SVG drawn
/// like the paper's Fig. 4b / 5c (pusher, region, a few simulated trajectories).

#include <ostream>
#include <string>
#include <vector>

#include "apps/pushgrasp/capture_cache.hpp"
#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

struct CaptureArguments {
  double cylinder_radius = 0;       ///< > 0 selects a cylinder
  std::vector<double> box_size;     ///< {sx, sy} selects a box
  double height = 0.12;             ///< object height (m); does not change the region
  std::string hand = "data/hands/barrett.yaml";
  std::string action = "push-grasp";  ///< "push-grasp" or "sweep"
  double aperture = 0;
  double distance = 0;
  std::vector<double> mu = {0.0, 1.0};  ///< [lo, hi]
  std::vector<double> c;                ///< [lo, hi]; empty: the shape's defaults
  double tolerance = 1e-4;
  int slices = 36;
  double theta = 0;       ///< boxes: the orientation whose slice is drawn
  int trajectories = 5;   ///< simulated starts drawn
  std::string json = "out/capture.json";
  std::string svg = "out/capture.svg";
  CacheArguments cache;  ///< where box traces are kept (capture_cache.hpp)
};

/// Adds the `capture` subcommand to `app`, parsing into `args` (which must outlive the parse).
CLI::App* RegisterCapture(CLI::App& app, CaptureArguments& args);

/// Computes the region (through the capture library: box traces are read from the cache
/// folders when there, and written to the writable one when traced), simulates the drawn
/// trajectories, writes both files (all-or-nothing, nothing on bad input) and prints a summary;
/// cache warnings go to `err`. Returns kExitOk; throws as Command::run says.
int RunCapture(const CaptureArguments& args, std::ostream& out, std::ostream& err);

/// RegisterCapture and RunCapture as a Command owning its arguments.
Command AddCaptureCommand(CLI::App& app);

}  // namespace pushgrasp::apps
