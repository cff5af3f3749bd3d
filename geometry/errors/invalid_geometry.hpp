#pragma once
/// Error types of the geometry layer.

#include <stdexcept>
#include <string>

namespace pushgrasp::geometry {

/// Invalid geometric input (self-intersecting ring, zero area, non-finite coordinate, ...).
/// The message names the problem and where it is ("ring 0, edges 2 and 5 cross at (0.1, 0.2)").
class InvalidGeometry : public std::invalid_argument {
 public:
  explicit InvalidGeometry(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace pushgrasp::geometry
