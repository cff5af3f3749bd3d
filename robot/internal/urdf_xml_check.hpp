#pragma once
/// The strict pass over a URDF's XML before urdfdom sees it: every element the loader interprets
/// is checked against the accepted subset (robot/README.md, "The URDF subset"): its children,
/// its attributes, and every number in them (arity, finiteness, range). Each problem is one
/// located diagnostic; a misspelt name gets the nearest allowed one. Private to robot/.

#include <tinyxml2.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp::robot::internal {

/// Where the later stages find things, from the XML pass (lines are 1-based).
struct UrdfSourceLines {
  std::map<std::string, int> links, joints;
  /// Per link, the line of each <collision>'s <geometry> (the <collision>'s own line if it has
  /// none), in document order (urdfdom keeps that order); the same for <visual>.
  std::map<std::string, std::vector<int>> collisions, visuals;
};

/// Checks the URDF in `doc` (already well-formed XML), appending a diagnostic for `file` to
/// `errors` for every problem found, and returns the lines of its links, joints and geometry.
/// Duplicate link or joint names are reported here (the later ones keep the first's line).
UrdfSourceLines CheckUrdfXml(const tinyxml2::XMLDocument& doc, const std::string& file,
                             std::vector<Diagnostic>* errors);

/// The candidate nearest to `name` within 2 edits (Levenshtein), preferring those in `preferred`
/// among equally near ones, then the first listed; "" if none is that near.
std::string NearestName(std::string_view name, const std::vector<std::string_view>& candidates,
                        const std::vector<std::string_view>& preferred = {});

}  // namespace pushgrasp::robot::internal
