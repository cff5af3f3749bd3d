#include "geometry/svg.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pushgrasp::geometry {
namespace {

constexpr double kTitleBandPx = 32.0;
constexpr double kTitleSizePx = 16.0;
constexpr double kScaleBarBandPx = 32.0;
constexpr double kLegendInsetPx = 8.0;
constexpr double kLegendRowPx = 18.0;
constexpr double kLegendSwatchWidthPx = 24.0;
constexpr double kLegendSwatchHeightPx = 12.0;
constexpr double kLegendTextSizePx = 12.0;
constexpr double kLegendCharWidthPx = 7.0;  // Rough advance of a 12 px sans-serif glyph.

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string Pt(const Vec2& p) { return "(" + Num(p.x()) + ", " + Num(p.y()) + ")"; }

/// Escapes XML metacharacters (safe in text and in quoted attributes) and drops the control
/// characters that XML 1.0 forbids.
std::string Escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') {
          out += c;
        }
    }
  }
  return out;
}

/// Number of UTF-8 code points, used to size the legend box.
std::size_t CodePoints(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

void CheckFinite(const Vec2& p, const std::string& what) {
  if (!p.allFinite()) throw std::invalid_argument(what + " is not finite: " + Pt(p));
}

void CheckStyle(const SvgStyle& style, const std::string& where) {
  if (!(style.fill_opacity >= 0.0 && style.fill_opacity <= 1.0)) {
    throw std::invalid_argument(where + ": SvgStyle::fill_opacity must be in [0, 1], got " +
                                Num(style.fill_opacity));
  }
  if (!(style.stroke_width_px >= 0.0 && std::isfinite(style.stroke_width_px))) {
    throw std::invalid_argument(where +
                                ": SvgStyle::stroke_width_px must be finite and >= 0, got " +
                                Num(style.stroke_width_px));
  }
}

void CheckRing(const Ring2d& ring, std::size_t min_points, const std::string& what) {
  if (ring.size() < min_points) {
    throw std::invalid_argument(what + " needs at least " + std::to_string(min_points) +
                                " points, got " + std::to_string(ring.size()));
  }
  for (std::size_t i = 0; i < ring.size(); ++i) {
    CheckFinite(ring[i], what + " point " + std::to_string(i));
  }
}

std::string StyleAttributes(const SvgStyle& style) {
  std::string a = " fill=\"" + Escape(style.fill) + "\"";
  if (style.fill_opacity != 1.0) a += " fill-opacity=\"" + Num(style.fill_opacity) + "\"";
  a += " stroke=\"" + Escape(style.stroke) + "\" stroke-width=\"" + Num(style.stroke_width_px) +
       "\" stroke-linejoin=\"round\"";
  if (!style.dash.empty()) a += " stroke-dasharray=\"" + Escape(style.dash) + "\"";
  return a;
}

/// A round length (1, 2 or 5 times a power of ten metres) nearest to `target_m` in ratio,
/// with its label in mm, cm or m.
std::pair<double, std::string> RoundLength(double target_m) {
  const double exponent = std::floor(std::log10(target_m));
  double best = 0.0;
  for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
    const double candidate = mantissa * std::pow(10.0, exponent);
    if (best == 0.0 ||
        std::abs(std::log(candidate / target_m)) < std::abs(std::log(best / target_m))) {
      best = candidate;
    }
  }
  if (best < 0.01 - 1e-15) return {best, Num(best * 1000.0) + " mm"};
  if (best < 1.0 - 1e-15) return {best, Num(best * 100.0) + " cm"};
  return {best, Num(best) + " m"};
}

/// The uniform world-to-pixel map of one rendering: y flipped so that +y points up on screen.
struct PixelMap {
  double scale;  // Pixels per metre.
  double x0_px;
  double y0_px;
  Vec2 world_min;
  Vec2 world_max;

  double X(double x) const { return x0_px + (x - world_min.x()) * scale; }
  double Y(double y) const { return y0_px + (world_max.y() - y) * scale; }
  std::string P(const Vec2& p) const { return Num(X(p.x())) + "," + Num(Y(p.y())); }
};

}  // namespace

SvgDocument::SvgDocument(double width_px, double margin_fraction)
    : width_px_(width_px), margin_fraction_(margin_fraction) {
  if (!(std::isfinite(width_px) && width_px > 0.0)) {
    throw std::invalid_argument("SvgDocument: width_px must be finite and > 0, got " +
                                Num(width_px));
  }
  if (!(margin_fraction >= 0.0 && margin_fraction < 0.5)) {
    throw std::invalid_argument("SvgDocument: margin_fraction must be in [0, 0.5), got " +
                                Num(margin_fraction));
  }
}

void SvgDocument::AddPolygons(const std::vector<PolygonWithHoles2d>& polygons,
                              const SvgStyle& style, const std::string& label) {
  CheckStyle(style, "SvgDocument::AddPolygons");
  std::vector<Item> added;
  added.reserve(polygons.size());
  Box2d box;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::string what = "SvgDocument::AddPolygons: polygon " + std::to_string(i);
    PathItem item{{polygons[i].outer}, true, style};
    CheckRing(polygons[i].outer, 3, what + " outer ring");
    for (std::size_t h = 0; h < polygons[i].holes.size(); ++h) {
      CheckRing(polygons[i].holes[h], 3, what + " hole " + std::to_string(h));
      item.rings.push_back(polygons[i].holes[h]);
    }
    for (const Ring2d& ring : item.rings) {
      for (const Vec2& p : ring) box.Extend(p);
    }
    added.emplace_back(std::move(item));
  }
  items_.insert(items_.end(), std::make_move_iterator(added.begin()),
                std::make_move_iterator(added.end()));
  bounds_.Extend(box);
  const bool seen = std::any_of(legend_.begin(), legend_.end(),
                                [&](const LegendEntry& e) { return e.label == label; });
  if (!label.empty() && !seen) legend_.push_back({label, style});
}

void SvgDocument::AddPolyline(const Ring2d& points, const SvgStyle& style, bool closed) {
  CheckStyle(style, "SvgDocument::AddPolyline");
  CheckRing(points, 2, "SvgDocument::AddPolyline: polyline");
  for (const Vec2& p : points) bounds_.Extend(p);
  items_.emplace_back(PathItem{{points}, closed, style});
}

void SvgDocument::AddCircle(const Vec2& centre, double radius_m, const SvgStyle& style) {
  CheckStyle(style, "SvgDocument::AddCircle");
  CheckFinite(centre, "SvgDocument::AddCircle: centre");
  if (!(std::isfinite(radius_m) && radius_m > 0.0)) {
    throw std::invalid_argument("SvgDocument::AddCircle: radius_m must be finite and > 0, got " +
                                Num(radius_m));
  }
  bounds_.Extend(Vec2(centre - Vec2::Constant(radius_m)));
  bounds_.Extend(Vec2(centre + Vec2::Constant(radius_m)));
  items_.emplace_back(CircleItem{centre, radius_m, style});
}

void SvgDocument::AddPoint(const Vec2& p, const SvgStyle& style, double radius_px) {
  CheckStyle(style, "SvgDocument::AddPoint");
  CheckFinite(p, "SvgDocument::AddPoint: point");
  if (!(std::isfinite(radius_px) && radius_px > 0.0)) {
    throw std::invalid_argument("SvgDocument::AddPoint: radius_px must be finite and > 0, got " +
                                Num(radius_px));
  }
  bounds_.Extend(p);
  items_.emplace_back(PointItem{p, radius_px, style});
}

void SvgDocument::AddText(const Vec2& anchor, const std::string& text, double size_px,
                          const std::string& colour) {
  CheckFinite(anchor, "SvgDocument::AddText: anchor");
  if (!(std::isfinite(size_px) && size_px > 0.0)) {
    throw std::invalid_argument("SvgDocument::AddText: size_px must be finite and > 0, got " +
                                Num(size_px));
  }
  bounds_.Extend(anchor);
  items_.emplace_back(TextItem{anchor, text, size_px, colour});
}

void SvgDocument::AddLegendEntry(const std::string& label, const SvgStyle& style) {
  CheckStyle(style, "SvgDocument::AddLegendEntry");
  legend_.push_back({label, style});
}

void SvgDocument::SetTitle(const std::string& title) { title_ = title; }

Box2d SvgDocument::Bounds() const { return bounds_; }

std::string SvgDocument::ToString() const {
  const double margin_px = margin_fraction_ * width_px_;
  const double title_band_px = title_.empty() ? 0.0 : kTitleBandPx;
  const double scale_band_px = bounds_.IsEmpty() ? 0.0 : kScaleBarBandPx;
  const double drawable_px = width_px_ - 2.0 * margin_px;

  // A zero-size (or empty) drawing is shown as a 1 m square around its centre.
  Vec2 world_min = bounds_.IsEmpty() ? Vec2(0.0, 0.0) : bounds_.min;
  Vec2 world_max = bounds_.IsEmpty() ? Vec2(1.0, 1.0) : bounds_.max;
  const double span = (world_max - world_min).maxCoeff();
  if (!(span > 0.0)) {
    world_min -= Vec2::Constant(0.5);
    world_max += Vec2::Constant(0.5);
  }
  const Vec2 size = world_max - world_min;
  const double scale = drawable_px / size.maxCoeff();
  const PixelMap map{scale, margin_px + 0.5 * (drawable_px - size.x() * scale),
                     title_band_px + margin_px, world_min, world_max};
  const double height_px = title_band_px + 2.0 * margin_px + size.y() * scale + scale_band_px;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(width_px_) << "\" height=\""
      << Num(height_px) << "\" viewBox=\"0 0 " << Num(width_px_) << " " << Num(height_px)
      << "\">\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << Num(width_px_) << "\" height=\"" << Num(height_px)
      << "\" fill=\"#fff\"/>\n";

  for (const Item& item : items_) {
    if (const auto* path = std::get_if<PathItem>(&item)) {
      std::string d;
      for (const Ring2d& ring : path->rings) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
          d += (i == 0 ? (d.empty() ? "M" : " M") : " L") + map.P(ring[i]);
        }
        if (path->closed) d += " Z";
      }
      svg << "<path d=\"" << d << "\" fill-rule=\"evenodd\"" << StyleAttributes(path->style)
          << "/>\n";
    } else if (const auto* circle = std::get_if<CircleItem>(&item)) {
      svg << "<circle cx=\"" << Num(map.X(circle->centre.x())) << "\" cy=\""
          << Num(map.Y(circle->centre.y())) << "\" r=\"" << Num(circle->radius_m * scale) << "\""
          << StyleAttributes(circle->style) << "/>\n";
    } else if (const auto* point = std::get_if<PointItem>(&item)) {
      svg << "<circle cx=\"" << Num(map.X(point->p.x())) << "\" cy=\"" << Num(map.Y(point->p.y()))
          << "\" r=\"" << Num(point->radius_px) << "\"" << StyleAttributes(point->style) << "/>\n";
    } else {
      const auto& text = std::get<TextItem>(item);
      svg << "<text x=\"" << Num(map.X(text.anchor.x())) << "\" y=\""
          << Num(map.Y(text.anchor.y())) << "\" font-family=\"sans-serif\" font-size=\""
          << Num(text.size_px) << "\" fill=\"" << Escape(text.colour) << "\">"
          << Escape(text.text) << "</text>\n";
    }
  }

  if (!bounds_.IsEmpty()) {
    const auto [length_m, label] = RoundLength(drawable_px / scale / 5.0);
    const double x0 = margin_px;
    const double x1 = margin_px + length_m * scale;
    const double y = height_px - 0.5 * kScaleBarBandPx;
    svg << "<g class=\"scale-bar\" stroke=\"#000\" stroke-width=\"2\">"
        << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y) << "\" x2=\"" << Num(x1)
        << "\" y2=\"" << Num(y) << "\"/>"
        << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y - 5) << "\" x2=\"" << Num(x0)
        << "\" y2=\"" << Num(y + 5) << "\"/>"
        << "<line x1=\"" << Num(x1) << "\" y1=\"" << Num(y - 5) << "\" x2=\"" << Num(x1)
        << "\" y2=\"" << Num(y + 5) << "\"/></g>\n";
    svg << "<text x=\"" << Num(x1 + 8) << "\" y=\"" << Num(y + 4)
        << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#000\">" << Escape(label)
        << "</text>\n";
  }

  if (!legend_.empty()) {
    std::size_t max_chars = 0;
    for (const LegendEntry& entry : legend_) {
      max_chars = std::max(max_chars, CodePoints(entry.label));
    }
    const double box_x = kLegendInsetPx;
    const double box_y = title_band_px + kLegendInsetPx;
    const double box_w = 3.0 * kLegendInsetPx + kLegendSwatchWidthPx +
                         kLegendCharWidthPx * static_cast<double>(max_chars);
    const double box_h = kLegendInsetPx + kLegendRowPx * static_cast<double>(legend_.size());
    svg << "<g class=\"legend\">\n<rect x=\"" << Num(box_x) << "\" y=\"" << Num(box_y)
        << "\" width=\"" << Num(box_w) << "\" height=\"" << Num(box_h)
        << "\" fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#888\" stroke-width=\"1\"/>\n";
    for (std::size_t i = 0; i < legend_.size(); ++i) {
      const double row_y = box_y + 0.5 * kLegendInsetPx + kLegendRowPx * static_cast<double>(i);
      const double swatch_x = box_x + kLegendInsetPx;
      svg << "<rect x=\"" << Num(swatch_x) << "\" y=\""
          << Num(row_y + 0.5 * (kLegendRowPx - kLegendSwatchHeightPx)) << "\" width=\""
          << Num(kLegendSwatchWidthPx) << "\" height=\"" << Num(kLegendSwatchHeightPx) << "\""
          << StyleAttributes(legend_[i].style) << "/>\n";
      svg << "<text x=\"" << Num(swatch_x + kLegendSwatchWidthPx + kLegendInsetPx) << "\" y=\""
          << Num(row_y + 0.5 * kLegendRowPx + 0.35 * kLegendTextSizePx)
          << "\" font-family=\"sans-serif\" font-size=\"" << Num(kLegendTextSizePx)
          << "\" fill=\"#000\">" << Escape(legend_[i].label) << "</text>\n";
    }
    svg << "</g>\n";
  }

  if (!title_.empty()) {
    svg << "<text x=\"" << Num(0.5 * width_px_) << "\" y=\""
        << Num(0.5 * kTitleBandPx + 0.35 * kTitleSizePx)
        << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\""
        << Num(kTitleSizePx) << "\" font-weight=\"bold\" fill=\"#000\">" << Escape(title_)
        << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

void SvgDocument::WriteFile(const std::string& path) const {
  const std::string contents = ToString();
  const std::string tmp = path + ".tmp";
  const auto fail = [&](const std::string& what, int error) {
    std::remove(tmp.c_str());
    throw std::runtime_error("SvgDocument::WriteFile: " + what + " '" + path +
                             "': " + std::strerror(error));
  };
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) fail("cannot open temporary file for", errno);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) fail("cannot write", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename temporary file onto", errno);
}

}  // namespace pushgrasp::geometry
