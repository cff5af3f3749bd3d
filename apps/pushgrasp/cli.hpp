#pragma once
/// The `pushgrasp` command line, as a function so that tests run it in-process.

#include <ostream>
#include <string>
#include <vector>

namespace pushgrasp::apps {

/// Exit codes of RunPushgrasp.
inline constexpr int kExitOk = 0;
/// An internal error, or an output file that could not be written.
inline constexpr int kExitFailure = 1;
/// A bad scene file or bad command-line arguments.
inline constexpr int kExitBadInput = 2;

/// Runs `pushgrasp` with `args` (the arguments after the program name): the summary goes to
/// `out`, diagnostics to `err`, one per line as `file:line:column: error: message` (CLI problems
/// as `pushgrasp: error: ...`). Subcommands: `regions SCENE.yaml [--svg PATH] [--json PATH]`.
/// Arguments are checked while parsing (numbers against geometry/physical_limits.hpp, outputs are
/// regular files or new; arguments.hpp, output.hpp). Everything is computed before anything is
/// written, each file is written atomically (a temporary, then a rename; through symbolic links),
/// and on bad input nothing is written. Returns kExitOk, kExitBadInput or kExitFailure; never
/// throws.
int RunPushgrasp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace pushgrasp::apps
