#include "apps/pushgrasp/cli.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/pushgrasp/capture_command.hpp"
#include "apps/pushgrasp/grasp_command.hpp"
#include "apps/pushgrasp/output.hpp"
#include "apps/pushgrasp/plan_command.hpp"
#include "apps/pushgrasp/precompute_command.hpp"
#include "apps/pushgrasp/regions_command.hpp"
#include "apps/pushgrasp/robot_command.hpp"
#include "apps/pushgrasp/simulate_command.hpp"
#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp::apps {

namespace {

/// Every subcommand, in the order `pushgrasp --help` lists them. A new command is its
/// Add*Command function (output.hpp, Command) and one entry here.
using AddCommand = Command (*)(CLI::App&);
constexpr AddCommand kCommands[] = {
    AddRegionsCommand,
    AddSimulateCommand,
    AddCaptureCommand,
    AddRobotCommand,
    AddPrecomputeCommand,
    AddGraspCommand,
    AddPlanCommand,
};

/// Prints a command-line or output problem the way file diagnostics are printed.
void PrintError(const std::string& message, std::ostream& err) {
  err << pushgrasp::Diagnostic{"pushgrasp", 0, 0, message}.ToString() << "\n";
}

}  // namespace

int RunPushgrasp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app("Plans push-grasps in clutter with exact regions (CGAL).", "pushgrasp");
  app.set_version_flag("--version", std::string("pushgrasp ") + PUSHGRASP_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Run 'pushgrasp COMMAND --help' for a command's arguments.\n"
      "Exit codes: 0 ok; 2 a bad input file or bad arguments (diagnostics on stderr, one per line:\n"
      "file:line:column: error: message); 1 an internal error or an output that could not be written.");

  std::vector<Command> commands;
  try {
    for (const AddCommand add : kCommands) commands.push_back(add(app));
    // CLI11 consumes the arguments from the back.
    app.parse(std::vector<std::string>(args.rbegin(), args.rend()));
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e, out, err);
    PrintError(e.what(), err);
    err << "Run 'pushgrasp --help' for usage.\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "pushgrasp: internal error: " << e.what() << "\n";
    return kExitFailure;
  }

  try {
    for (const Command& command : commands) {
      if (command.subcommand->parsed()) return command.run(out, err);
    }
    throw std::logic_error("no subcommand was parsed");
  } catch (const pushgrasp::InputError& e) {
    for (const pushgrasp::Diagnostic& d : e.diagnostics()) err << d.ToString() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    PrintError(e.what(), err);
    return kExitBadInput;
  } catch (const OutputError& e) {
    PrintError(e.what(), err);
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "pushgrasp: internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace pushgrasp::apps
