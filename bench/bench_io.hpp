#pragma once
// What the benchmarks share: writing their JSON results without ever leaving half a file.

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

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

}  // namespace pushgrasp::bench
