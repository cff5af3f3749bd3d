#include "apps/pushgrasp/capture_cache.hpp"

#include <CLI/CLI.hpp>

#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

void RegisterCacheOptions(CLI::App& command, CacheArguments& args) {
  CLI::Option* cache =
      command
          .add_option("--cache", args.cache,
                      "writable folder of traced box capture regions (default: $XDG_CACHE_HOME/pushgrasp, else "
                      "$HOME/.cache/pushgrasp)")
          ->type_name("DIR");
  command.add_flag("--no-cache", args.no_cache, "keep traces in memory only (no folder read or written)")
      ->excludes(cache);
  command.add_flag("--no-shipped", args.no_shipped, "do not read the traces shipped in data/captures");
}

std::filesystem::path ShippedCapturesDir() { return PUSHGRASP_SHIPPED_CAPTURES_DIR; }

regions::CaptureLibrary::Options LibraryOptions(const CacheArguments& args, const regions::CaptureOptions& capture,
                                                std::ostream& err) {
  regions::CaptureLibrary::Options options;
  options.disk = !args.no_cache;
  if (!args.cache.empty()) options.cache_dir = args.cache;
  if (!args.no_shipped) options.read_only_dirs = {ShippedCapturesDir()};
  options.capture = capture;
  options.warn = [&err](const std::string& line) { err << "pushgrasp: warning: " << line << "\n" << std::flush; };
  return options;
}

std::string CacheSummary(const regions::CaptureLibrary& library) {
  const regions::CaptureLibraryStats s = library.stats();
  if (s.disk_hits + s.disk_misses == 0) return {};
  std::string line = "cache: " + Count(static_cast<int>(s.disk_hits), "slice") + " read, " +
                     std::to_string(s.disk_misses) + " traced, " + std::to_string(s.writes) + " written";
  if (s.write_failures > 0) line += ", " + std::to_string(s.write_failures) + " not written";
  if (s.RejectedFiles() > 0) line += ", " + Count(static_cast<int>(s.RejectedFiles()), "file") + " refused";
  line += library.cache_dir().empty() ? " (no writable folder)" : " (" + library.cache_dir().string() + ")";
  return line;
}

}  // namespace pushgrasp::apps
