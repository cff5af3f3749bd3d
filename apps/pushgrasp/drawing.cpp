#include "apps/pushgrasp/drawing.hpp"

#include <cmath>
#include <utility>

#include "geometry/pose2.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::Ring2d;
using geometry::SvgStyle;
using geometry::Vec2;

/// Points on each half circle of a drawn capsule.
constexpr int kCapsuleArcPoints = 12;
// The legend rows of geometry/svg.cpp (as in planner/region_report.cpp).
constexpr double kLegendRowPx = 18.0;

}  // namespace

SvgStyle Style(const std::string& fill, double fill_opacity, const std::string& stroke, double width,
               const std::string& dash) {
  return SvgStyle::Of(fill, fill_opacity, stroke, width, dash);
}

Ring2d CapsuleRing(const Vec2& a, const Vec2& b, double r) {
  const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
  Ring2d ring;
  for (const auto& [centre, from] : {std::pair(b, heading - M_PI / 2), std::pair(a, heading + M_PI / 2)}) {
    for (int i = 0; i <= kCapsuleArcPoints; ++i) {
      const double angle = from + M_PI * i / kCapsuleArcPoints;
      ring.emplace_back(centre + r * Vec2(std::cos(angle), std::sin(angle)));
    }
  }
  return ring;
}

void DrawProfile(const mechanics::PusherProfile& profile, const std::function<Vec2(const Vec2&)>& to_world,
                 const SvgStyle& style, geometry::SvgDocument& svg) {
  SvgStyle line = style;
  line.stroke_width_px = 3.0 * style.stroke_width_px;
  for (const mechanics::RoundedSegment& part : profile.parts) {
    const Vec2 a = to_world(part.a), b = to_world(part.b);
    if (part.radius == 0) {
      svg.AddPolyline({a, b}, line, false);
    } else if (a == b) {
      svg.AddCircle(a, part.radius, style);
    } else {
      svg.AddPolygons({{CapsuleRing(a, b, part.radius), {}}}, style);
    }
  }
}

void DrawObject(const mechanics::ObjectShape& shape, double x, double y, double theta, const SvgStyle& style,
                geometry::SvgDocument& svg) {
  const geometry::Pose2WO X_WO{x, y, theta};
  if (shape.kind() == mechanics::ObjectShape::Kind::kCylinder) {
    svg.AddCircle(X_WO.Translation(), shape.radius(), style);
    SvgStyle tick = style;
    tick.fill = "none";
    svg.AddPolyline({X_WO.Translation(), X_WO * Vec2(shape.radius(), 0)}, tick, false);
    return;
  }
  const double hx = shape.size_x() / 2, hy = shape.size_y() / 2;
  svg.AddPolygons({{{X_WO * Vec2(-hx, -hy), X_WO * Vec2(hx, -hy), X_WO * Vec2(hx, hy), X_WO * Vec2(-hx, hy)}, {}}},
                  style);
}

void ReserveLegendBand(int legend_rows, double width_px, double margin_fraction, geometry::SvgDocument& svg) {
  const geometry::Box2d bounds = svg.Bounds();
  const double legend_px = kLegendRowPx * legend_rows;
  const double drawable_px = width_px * (1 - 2 * margin_fraction);
  const Vec2 size = bounds.Size();
  double band = legend_px * size.x() / drawable_px;
  if (size.y() + band > size.x()) band = legend_px * size.y() / (drawable_px - legend_px);
  svg.AddPoint({bounds.min.x(), bounds.max.y() + band}, Style("none", 0.0, "none", 0.0));
}

}  // namespace pushgrasp::apps
