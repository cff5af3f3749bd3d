#pragma once
/// `pushgrasp regions SCENE.yaml [--svg PATH] [--json PATH]`: the regions of a scene's goal
/// object (U, Volume(o, U), the NGR and G), a summary on stdout, a top-down SVG and a JSON file.

#include <ostream>
#include <string>

#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

struct RegionsArguments {
  std::string scene;
  std::string svg = "out/regions.svg";
  std::string json = "out/regions.json";
};

/// Adds the `regions` subcommand to `app`, parsing into `args` (which must outlive the parse).
CLI::App* RegisterRegions(CLI::App& app, RegionsArguments& args);

/// Loads the scene, computes the region report, writes both files (all-or-nothing, nothing on
/// bad input) and prints the summary. Returns kExitOk; throws as Command::run documents.
int RunRegions(const RegionsArguments& args, std::ostream& out);

/// RegisterRegions and RunRegions as a Command owning its arguments.
Command AddRegionsCommand(CLI::App& app);

}  // namespace pushgrasp::apps
