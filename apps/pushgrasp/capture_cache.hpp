#pragma once
/// Internal to apps/: the capture-region library as the commands use it (`--cache DIR`,
/// `--no-cache`, `--no-shipped`): the writable cache folder (default regions::DefaultCacheDir()),
/// the shipped traces read after it (data/captures of the source tree this binary was built
/// from: PUSHGRASP_SHIPPED_CAPTURES_DIR, compiled in; a binary moved elsewhere finds none, which
/// only costs time), and warnings printed once on stderr.

#include <filesystem>
#include <ostream>
#include <string>

#include "regions/capture_library.hpp"

namespace CLI {
class App;
}

namespace pushgrasp::apps {

struct CacheArguments {
  std::string cache;        ///< --cache DIR; empty: regions::DefaultCacheDir()
  bool no_cache = false;    ///< --no-cache: memory only, no folder read or written
  bool no_shipped = false;  ///< --no-shipped: do not read the shipped traces
};

/// Adds --cache, --no-cache and --no-shipped to `command`, parsing into `args`.
void RegisterCacheOptions(CLI::App& command, CacheArguments& args);

/// The folder of the shipped traces (data/captures of the source tree), whether or not it exists.
std::filesystem::path ShippedCapturesDir();

/// Library options for `args`: the cache folders, `capture` as the capture options, and
/// warnings printed to `err` as "pushgrasp: warning: ..." (`err` must outlive the library).
regions::CaptureLibrary::Options LibraryOptions(const CacheArguments& args, const regions::CaptureOptions& capture,
                                                std::ostream& err);

/// One line for people about what the library did: "cache: 9 slices read, 0 traced, 0 written
/// (DIR)"; empty when it touched no slice.
std::string CacheSummary(const regions::CaptureLibrary& library);

}  // namespace pushgrasp::apps
