#pragma once
/// Top-down SVG drawings of planar sets (world y up, drawn with +y pointing up on screen), used
/// for the per-step planning pictures (DESIGN.md section 6).

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "geometry/planar.hpp"

namespace pushgrasp::geometry {

/// How a shape is painted; colours are any SVG colour string ("#c33", "red", "none").
/// The Add* methods throw std::invalid_argument if a field is out of its stated range.
struct SvgStyle {
  std::string fill = "none";
  std::string stroke = "#000";
  double fill_opacity = 1.0;    ///< In [0, 1].
  double stroke_width_px = 1.0; ///< Screen pixels, independent of the drawing's scale; >= 0.
  std::string dash{};           ///< SVG stroke-dasharray in pixels, e.g. "4 2"; empty = solid.

  /// A style in one expression: SvgStyle::Of("#2ca02c", 0.35, "#1b6e1b", 1.2, "4 3").
  static SvgStyle Of(std::string fill, double fill_opacity, std::string stroke, double stroke_width_px,
                     std::string dash = "") {
    return {std::move(fill), std::move(stroke), fill_opacity, stroke_width_px, std::move(dash)};
  }
};

/// An SVG document collecting shapes in world coordinates (metres); the world-to-pixel map is
/// chosen only when the document is rendered, so shapes may be added in any order.
/// Shapes are drawn in the order added; the legend, title and scale bar are drawn on top.
class SvgDocument {
 public:
  /// Creates an empty document `width_px` pixels wide whose geometry is inset by
  /// `margin_fraction * width_px` pixels on every side. Throws std::invalid_argument unless
  /// width_px is finite and > 0 and margin_fraction is in [0, 0.5).
  explicit SvgDocument(double width_px = 800.0, double margin_fraction = 0.05);

  /// Adds one filled <path> per polygon (fill-rule evenodd, so holes show as holes, whatever the
  /// ring orientation); a non-empty `label` adds a legend entry the first time it is seen.
  /// Precondition: every ring has >= 3 finite vertices (else std::invalid_argument). O(vertices).
  void AddPolygons(const std::vector<PolygonWithHoles2d>& polygons, const SvgStyle& style,
                   const std::string& label = "");

  /// Adds a polyline through `points`, closed back to the first point when `closed`.
  /// Precondition: >= 2 finite points (else std::invalid_argument). O(points).
  void AddPolyline(const Ring2d& points, const SvgStyle& style, bool closed);

  /// Adds a circle of world radius `radius_m` (> 0, finite) about `centre`. O(1).
  void AddCircle(const Vec2& centre, double radius_m, const SvgStyle& style);

  /// Adds a dot of fixed screen radius `radius_px` (> 0) at `p`; only `p` counts towards Bounds.
  /// O(1).
  void AddPoint(const Vec2& p, const SvgStyle& style, double radius_px = 3.0);

  /// Adds `text` (XML-escaped; control characters dropped) with its baseline starting at world
  /// point `anchor`, `size_px` (> 0) pixels high; only `anchor` counts towards Bounds. O(text).
  void AddText(const Vec2& anchor, const std::string& text, double size_px = 12.0,
               const std::string& colour = "#000");

  /// Appends a legend row (a swatch painted with `style`, then `label`) to the legend box in the
  /// top-left corner; rows appear in the order added. O(1).
  void AddLegendEntry(const std::string& label, const SvgStyle& style);

  /// Sets the title drawn centred along the top edge (empty = no title). O(1).
  void SetTitle(const std::string& title);

  /// World-space bounding box of all added geometry (circles include their radius); empty when
  /// nothing was added. O(1).
  Box2d Bounds() const;

  /// Renders the whole document: a uniform-scale world-to-pixel map fitting Bounds() plus the
  /// margin, with y flipped, and a scale bar of a round length (1-2-5 series) near 1/5 of the
  /// drawn width. Always a well-formed SVG, also when empty. O(size of the document).
  std::string ToString() const;

  /// Writes ToString() to `path` atomically: writes `path + ".tmp"` then renames it over `path`.
  /// Throws std::runtime_error naming the path on any failure, leaving `path` untouched and no
  /// temporary file behind.
  void WriteFile(const std::string& path) const;

 private:
  struct PathItem {
    std::vector<Ring2d> rings;
    bool closed;
    SvgStyle style;
  };
  struct CircleItem {
    Vec2 centre;
    double radius_m;
    SvgStyle style;
  };
  struct PointItem {
    Vec2 p;
    double radius_px;
    SvgStyle style;
  };
  struct TextItem {
    Vec2 anchor;
    std::string text;
    double size_px;
    std::string colour;
  };
  struct LegendEntry {
    std::string label;
    SvgStyle style;
  };
  using Item = std::variant<PathItem, CircleItem, PointItem, TextItem>;

  double width_px_;
  double margin_fraction_;
  std::string title_;
  std::vector<Item> items_;
  std::vector<LegendEntry> legend_;
  Box2d bounds_;
};

}  // namespace pushgrasp::geometry
