#pragma once
/// Numbers as the mechanics library's contract messages print them (ostream defaults, six
/// significant digits). Not public API.

#include <sstream>
#include <string>

#include "geometry/planar.hpp"

namespace pushgrasp::mechanics::internal {

inline std::string Show(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
inline std::string Show(const geometry::Vec2& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ")";
  return out.str();
}

}  // namespace pushgrasp::mechanics::internal
