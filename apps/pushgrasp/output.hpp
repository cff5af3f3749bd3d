#pragma once
/// Internal to apps/ (includes nlohmann json, which pushgrasp_cli links PRIVATE): what the
/// `pushgrasp` subcommands share. The command interface RunPushgrasp dispatches on, the errors
/// it maps to exit codes, number formatting for summaries, JSON of polygons and regions, and
/// writing a command's output files all-or-nothing.

#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/planar.hpp"
#include "geometry/polygon_set.hpp"
#include "regions/pose_region.hpp"

namespace CLI {
class App;
}

namespace pushgrasp::apps {

/// Key order as inserted, so that files read top-down in the order the code writes them.
using Json = nlohmann::ordered_json;

/// A subcommand registered on the app: `subcommand` is the CLI11 subcommand (owned by the app),
/// `run` runs it once the app has parsed (its arguments live in the closure). `run` returns
/// kExitOk, or throws: pushgrasp::InputError (bad input file, exit 2), UsageError (bad
/// arguments, exit 2), OutputError (exit 1); anything else is an internal error (exit 1).
struct Command {
  CLI::App* subcommand = nullptr;
  std::function<int(std::ostream& out, std::ostream& err)> run;
};

/// A command-line problem found after parsing (e.g. two outputs naming the same file); printed
/// as `pushgrasp: error: <what>`, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that could not be written: the user's environment, not a bug, so it gets a plain
/// message rather than "internal error" (exit code 1).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `value` with `digits` digits after the point ("0.250").
std::string Fixed(double value, int digits);

/// `value` with 4 significant digits ("0.0123", "1.235e+05").
std::string General(double value);

/// "1 slice", "3 slices".
std::string Count(int n, const std::string& noun);

/// [[x, y], ...].
Json RingJson(const geometry::Ring2d& ring);

/// [{"outer": ring, "holes": [ring, ...]}, ...], the set's polygons in double precision.
Json PolygonsJson(const geometry::PolygonSet& set);

/// {"bound": bound, "slices": [{"theta": [lo, hi], "polygons": ...}, ...]}.
Json SlicedJson(const regions::SlicedRegion& region, const char* bound);
/// SlicedJson with the bound the region's type says.
template <geometry::Bound B, class Frame>
Json RegionJson(const regions::PoseRegion<B, Frame>& region) {
  return SlicedJson(region.Untyped(), B == geometry::Bound::kInner ? "inner" : "outer");
}

/// `json` as the text of an output file: indented by one space, with a final newline. Invalid
/// UTF-8 (a file name need not be valid) is replaced, not thrown on. Throws std::logic_error
/// (an internal error) naming the field if a number is not finite: JSON would hold it as null,
/// and inputs are checked so that none can reach it.
std::string JsonFileText(const Json& json);

/// An output a command was asked for: the option naming it (for messages) and its path.
struct OutputPath {
  std::string option;  ///< e.g. "--svg"
  std::string path;
};

/// Throws UsageError unless every path is non-empty ("--svg and --json need a file name"), names
/// a regular file or nothing yet (a directory, FIFO, socket or device is refused; a symbolic link
/// is followed to its final target, which must be one of the two), and no two name the same file
/// ("--svg and --json name the same file 'p'"). Opens nothing. Call before any work.
void CheckOutputPaths(const std::vector<OutputPath>& outputs);

/// One output file and its full contents.
struct OutputFile {
  std::string path;
  std::string contents;
};

/// Writes every file or none: all temporaries first, then the renames (which do not fail on one
/// file system short of a vanished directory). A path that is a symbolic link is written
/// through: the temporary (TARGET.tmp, or TARGET.tmp.N if that exists) goes next to the link's
/// final target and replaces it, so the link stays. Creates missing parent directories. Every
/// write and the close are checked: throws OutputError naming the path and the reason (e.g. "No
/// space left on device"), leaving no temporary behind; UsageError as CheckOutputPaths if a path
/// has become something other than a regular file since.
void WriteFilesAtomically(const std::vector<OutputFile>& files);

/// Prints "wrote PATH" for each file.
void PrintWritten(const std::vector<OutputFile>& files, std::ostream& out);

}  // namespace pushgrasp::apps
