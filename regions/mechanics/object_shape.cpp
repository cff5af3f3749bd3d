#include "regions/mechanics/object_shape.hpp"

#include <cmath>
#include <sstream>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::mechanics {

namespace {
void RequirePositive(const char* what, const char* name, double value) {
  PUSHGRASP_REQUIRE(std::isfinite(value) && value > 0, [&] {
    std::ostringstream out;
    out << what << ": " << name << " must be finite and > 0, got " << value;
    return out.str();
  }());
}
}  // namespace

ObjectShape::ObjectShape(Kind kind, double size_x, double size_y, double height)
    : kind_(kind), size_x_(size_x), size_y_(size_y), height_(height) {
  if (kind == Kind::kBox) {
    footprint_outer_ = PolygonSet::Rectangle({-size_x / 2, -size_y / 2}, {size_x / 2, size_y / 2});
  } else {
    footprint_outer_ = PolygonSet::Disk({0, 0}, size_x / 2, kCircleSides, Bound::kOuter);
  }
}

ObjectShape ObjectShape::Box(double size_x, double size_y, double height) {
  RequirePositive("ObjectShape::Box", "size_x", size_x);
  RequirePositive("ObjectShape::Box", "size_y", size_y);
  RequirePositive("ObjectShape::Box", "height", height);
  return ObjectShape(Kind::kBox, size_x, size_y, height);
}

ObjectShape ObjectShape::Cylinder(double radius, double height) {
  RequirePositive("ObjectShape::Cylinder", "radius", radius);
  RequirePositive("ObjectShape::Cylinder", "height", height);
  return ObjectShape(Kind::kCylinder, 2 * radius, 2 * radius, height);
}

double ObjectShape::BoundingRadius() const {
  return kind_ == Kind::kBox ? std::hypot(size_x_ / 2, size_y_ / 2) : radius();
}

bool ObjectShape::FootprintContains(const geometry::Vec2& p_O) const {
  if (kind_ == Kind::kCylinder) return p_O.norm() <= radius();
  return std::abs(p_O.x()) <= size_x_ / 2 && std::abs(p_O.y()) <= size_y_ / 2;
}

std::string ObjectShape::Describe() const {
  std::ostringstream out;
  if (kind_ == Kind::kBox) {
    out << "box " << size_x_ << " x " << size_y_ << " x " << height_ << " m";
  } else {
    out << "cylinder r=" << radius() << " h=" << height_ << " m";
  }
  return out.str();
}

}  // namespace pushgrasp::mechanics
