#include "robot/package_paths.hpp"

#include <stdexcept>

#include "geometry/errors/diagnostics.hpp"
#include "geometry/errors/input_file.hpp"

namespace pushgrasp::robot {

namespace fs = std::filesystem;

namespace {

/// The largest package.xml read.
constexpr std::size_t kMaxPackageXmlBytes = std::size_t{1} << 20;

/// The <name> a package.xml declares, or "" (a missing, unreadable or oversized file, or a FIFO,
/// is not an error here: the folder is just not that package).
std::string DeclaredPackageName(const fs::path& package_xml) {
  std::error_code ec;
  if (!fs::exists(package_xml, ec)) return "";
  std::string content;
  try {
    content = ReadInputFile(package_xml.string(), "package.xml", kMaxPackageXmlBytes);
  } catch (const InputError&) {
    return "";
  }
  // The first <name>...</name>, trimmed (a scan: std::regex recurses per character).
  const std::size_t open = content.find("<name>");
  const std::size_t close = open == std::string::npos ? open : content.find("</name>", open);
  if (close == std::string::npos) return "";
  const std::string name = content.substr(open + 6, close - open - 6);
  const std::size_t first = name.find_first_not_of(" \t\r\n"), last = name.find_last_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const std::string trimmed = name.substr(first, last - first + 1);
  return trimmed.find_first_of(" \t\r\n<") == std::string::npos ? trimmed : "";
}

}  // namespace

std::optional<fs::path> PackagePaths::Find(const std::string& package) const {
  if (const auto it = folders.find(package); it != folders.end()) return it->second;
  std::error_code ec;
  for (const fs::path& dir : search_path) {
    if (fs::is_directory(dir / package, ec)) return dir / package;
  }
  for (const fs::path& dir : search_path) {
    if (!fs::is_directory(dir, ec)) continue;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
      if (entry.is_directory(ec) && DeclaredPackageName(entry.path() / "package.xml") == package) return entry.path();
    }
  }
  return std::nullopt;
}

fs::path ResolveMeshUri(const std::string& uri, const fs::path& relative_to, const PackagePaths& packages) {
  static const std::string kPackage = "package://", kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) {
      throw std::invalid_argument("malformed package URI '" + uri + "' (expected package://NAME/PATH)");
    }
    const std::string name = rest.substr(0, slash);
    const std::optional<fs::path> folder = packages.Find(name);
    if (!folder) {
      throw std::invalid_argument("unknown package '" + name + "' in '" + uri +
                                  "' (not in the package map, and no folder of the search path is that package)");
    }
    return *folder / rest.substr(slash + 1);
  }
  if (uri.rfind(kFile, 0) == 0) return fs::path(uri.substr(kFile.size()));
  if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos) {
    throw std::invalid_argument("unsupported URI scheme in '" + uri + "' (use package://, file:// or a path)");
  }
  const fs::path path(uri);
  return path.is_absolute() ? path : relative_to / path;
}

}  // namespace pushgrasp::robot
