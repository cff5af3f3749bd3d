#pragma once
/// Where a URDF's mesh references point: `package://NAME/rest` through a package map and a search
/// path (ROS style, without ROS), `file://` URIs, absolute paths, and paths relative to the URDF.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pushgrasp::robot {

struct PackagePaths {
  /// Package name -> its folder. Tried first; the folder's name need not be the package's.
  std::map<std::string, std::filesystem::path> folders;
  /// Folders searched in order: a package NAME is DIR/NAME, or any direct subfolder of DIR whose
  /// package.xml declares <name>NAME</name>.
  std::vector<std::filesystem::path> search_path;

  /// The package's folder, or std::nullopt if neither the map nor the search path has it.
  std::optional<std::filesystem::path> Find(const std::string& package) const;
};

/// The file `uri` names, resolved as the file comment says (relative paths against
/// `relative_to`, the URDF's folder). Throws std::invalid_argument with a message naming the
/// URI for an unknown package, a malformed package URI or an unsupported scheme (http, ...).
/// Does not check that the file exists.
std::filesystem::path ResolveMeshUri(const std::string& uri, const std::filesystem::path& relative_to,
                                     const PackagePaths& packages);

}  // namespace pushgrasp::robot
