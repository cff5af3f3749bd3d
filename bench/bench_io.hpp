#pragma once
// What the benchmarks share: their command line (--quick, --json PATH and named PATH options),
// median timing, and writing their JSON results without ever leaving half a file.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace pushgrasp::bench {

/// Writes PATH.tmp and renames it over PATH, so a reader never sees a half-written file. Prints
/// "PROGRAM: error: ..." and returns false on failure.
template <class Json>
bool WriteJsonAtomically(const std::string& program, const std::string& path, const Json& json) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    file << json.dump(2) << '\n';
    file.close();
    if (!file) {
      std::fprintf(stderr, "%s: error: cannot write '%s'\n", program.c_str(), tmp.c_str());
      return false;
    }
  }
  std::error_code error;
  std::filesystem::rename(tmp, path, error);
  if (error) {
    std::fprintf(stderr, "%s: error: cannot rename '%s' to '%s': %s\n", program.c_str(), tmp.c_str(), path.c_str(),
                 error.message().c_str());
    return false;
  }
  return true;
}

/// A median call time and how many calls it was taken over.
struct Timing {
  double median_us = 0;
  int repetitions = 0;
};

/// Median wall time of `run`, each call timed on its own, repeated until both the time budget
/// and the repetition count are reached.
template <class F>
Timing TimeMedian(int min_repetitions, double min_seconds, F&& run) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> call_us;
  const Clock::time_point start = Clock::now();
  while (static_cast<int>(call_us.size()) < min_repetitions ||
         std::chrono::duration<double>(Clock::now() - start).count() < min_seconds) {
    const Clock::time_point t0 = Clock::now();
    run();
    call_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  const auto middle = call_us.begin() + static_cast<std::ptrdiff_t>(call_us.size() / 2);
  std::nth_element(call_us.begin(), middle, call_us.end());
  return {*middle, static_cast<int>(call_us.size())};
}

/// What a benchmark was asked for.
struct BenchArguments {
  bool quick = false;      ///< --quick: a few cases (the smoke test)
  std::string json_path;   ///< --json PATH, or empty
  /// Each of the benchmark's own PATH options that was given, by option ("--hand" -> path).
  std::map<std::string, std::string> paths;
  /// Each of the benchmark's own flags (options without a value) that was given.
  std::set<std::string> flags;
};

/// Parses --quick, --json PATH, the PATH options in `path_options` (e.g. {"--hand"}) and the
/// flags in `flag_options`. Reports every problem as "PROGRAM: error: ...", then a usage line,
/// and returns false.
inline bool ParseBenchArguments(const std::string& program, int argc, char** argv,
                                const std::vector<std::string>& path_options, BenchArguments* out,
                                const std::vector<std::string>& flag_options = {}) {
  bool ok = true;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    bool takes_path = arg == "--json";
    for (const std::string& option : path_options) takes_path = takes_path || arg == option;
    const bool is_flag = std::find(flag_options.begin(), flag_options.end(), arg) != flag_options.end();
    if (arg == "--quick") {
      out->quick = true;
    } else if (is_flag) {
      out->flags.insert(std::string(arg));
    } else if (takes_path) {
      if (i + 1 < argc) {
        const std::string path = argv[++i];
        if (arg == "--json") {
          out->json_path = path;
        } else {
          out->paths[std::string(arg)] = path;
        }
      } else {
        std::fprintf(stderr, "%s: error: %s needs a PATH\n", program.c_str(), argv[i]);
        ok = false;
      }
    } else {
      std::fprintf(stderr, "%s: error: unknown argument '%s'\n", program.c_str(), argv[i]);
      ok = false;
    }
  }
  if (!ok) {
    std::string usage = "usage: " + program + " [--quick] [--json PATH]";
    for (const std::string& option : path_options) usage += " [" + option + " PATH]";
    for (const std::string& option : flag_options) usage += " [" + option + "]";
    std::fprintf(stderr, "%s\n", usage.c_str());
  }
  return ok;
}

}  // namespace pushgrasp::bench
