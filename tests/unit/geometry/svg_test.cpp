#include "geometry/svg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushgrasp::geometry {
namespace {

namespace fs = std::filesystem;

/// A small XML well-formedness check: balanced and properly nested tags, quoted attributes,
/// no raw '<' or bare '&' in text. Returns an empty string when well formed, else the problem.
std::string XmlProblem(const std::string& xml) {
  std::vector<std::string> open;
  bool seen_root = false;
  std::size_t i = 0;
  const std::regex entity("^&(amp|lt|gt|quot|apos|#[0-9]+);");
  while (i < xml.size()) {
    if (xml[i] == '&') {
      if (!std::regex_search(xml.substr(i, 8), entity)) return "bare & at " + std::to_string(i);
      ++i;
      continue;
    }
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    // Find the end of the tag, skipping '>' inside quoted attribute values.
    std::size_t j = i + 1;
    char quote = 0;
    for (; j < xml.size(); ++j) {
      if (quote != 0) {
        if (xml[j] == quote) quote = 0;
        if (xml[j] == '<') return "raw < inside attribute at " + std::to_string(j);
      } else if (xml[j] == '"' || xml[j] == '\'') {
        quote = xml[j];
      } else if (xml[j] == '>') {
        break;
      } else if (xml[j] == '<') {
        return "raw < inside tag at " + std::to_string(j);
      }
    }
    if (j == xml.size()) return "unterminated tag at " + std::to_string(i);
    std::string tag = xml.substr(i + 1, j - i - 1);
    i = j + 1;
    if (!tag.empty() && tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "unbalanced </" + name + ">";
      open.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (name.empty()) return "empty tag name";
    if (open.empty() && seen_root) return "second root <" + name + ">";
    seen_root = true;
    if (!self_closing) open.push_back(name);
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  return "";
}

std::size_t Count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = haystack.find(needle); pos != std::string::npos;
       pos = haystack.find(needle, pos + needle.size())) {
    ++n;
  }
  return n;
}

/// All values of attribute `name` in the elements whose tag is `tag`, in document order.
std::vector<double> Attribute(const std::string& svg, const std::string& tag,
                              const std::string& name) {
  std::vector<double> values;
  const std::regex element("<" + tag + "\\b[^>]*>");
  const std::regex attribute("\\s" + name + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element);
       it != std::sregex_iterator(); ++it) {
    std::smatch m;
    const std::string text = it->str();
    if (std::regex_search(text, m, attribute)) values.push_back(std::stod(m[1]));
  }
  return values;
}

/// Pixel coordinates of the vertices of the first <path> element, in order.
std::vector<Vec2> FirstPathPoints(const std::string& svg) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(svg, m, std::regex("<path d=\"([^\"]*)\"")));
  std::vector<Vec2> points;
  const std::string d = m[1];
  const std::regex pair("(-?[0-9.eE+-]+),(-?[0-9.eE+-]+)");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), pair); it != std::sregex_iterator();
       ++it) {
    points.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  }
  return points;
}

PolygonWithHoles2d Rect(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

PolygonWithHoles2d SquareWithHole() {
  PolygonWithHoles2d p = Rect(0.0, 0.0, 0.3, 0.3);
  p.holes.push_back({{0.1, 0.1}, {0.1, 0.2}, {0.2, 0.2}, {0.2, 0.1}});
  return p;
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SvgDocument, EmptyDocumentIsWellFormedSvg) {
  const SvgDocument doc;
  const std::string svg = doc.ToString();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg;
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  EXPECT_TRUE(doc.Bounds().IsEmpty());
  EXPECT_EQ(Count(svg, "<path"), 0u);
}

TEST(SvgDocument, WellFormedCheckerRejectsBrokenXml) {
  // The oracle itself must be able to fail.
  EXPECT_NE(XmlProblem("<svg><g></svg>"), "");
  EXPECT_NE(XmlProblem("<svg>a < b</svg>"), "");
  EXPECT_NE(XmlProblem("<svg>a & b</svg>"), "");
  EXPECT_NE(XmlProblem("<svg/><svg/>"), "");
  EXPECT_EQ(XmlProblem("<svg><g a=\"1\"/>x &amp; y</svg>"), "");
}

TEST(SvgDocument, OnePathPerPolygonWithHolesAsSubpaths) {
  SvgDocument doc;
  doc.AddPolygons({SquareWithHole(), Rect(1.0, 0.0, 1.2, 0.2), Rect(0.0, 1.0, 0.2, 1.1)},
                  {.fill = "#c33", .fill_opacity = 0.5});
  const std::string svg = doc.ToString();
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  EXPECT_EQ(Count(svg, "<path"), 3u);
  EXPECT_EQ(Count(svg, "fill-rule=\"evenodd\""), 3u);
  // The first path holds the outer ring and the hole: two closed subpaths.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("<path d=\"([^\"]*)\"")));
  EXPECT_EQ(Count(m[1], "M"), 2u);
  EXPECT_EQ(Count(m[1], "Z"), 2u);
}

TEST(SvgDocument, YIsFlippedAndXIsNot) {
  SvgDocument doc;
  const SvgStyle style{.fill = "#000"};
  doc.AddPoint({0.0, 0.0}, style, 2.0);
  doc.AddPoint({0.0, 1.0}, style, 2.0);
  doc.AddPoint({1.0, 0.0}, style, 2.0);
  const std::string svg = doc.ToString();
  const std::vector<double> cx = Attribute(svg, "circle", "cx");
  const std::vector<double> cy = Attribute(svg, "circle", "cy");
  ASSERT_EQ(cy.size(), 3u);
  EXPECT_LT(cy[1], cy[0]);  // Larger world y -> smaller pixel y.
  EXPECT_DOUBLE_EQ(cy[2], cy[0]);
  EXPECT_GT(cx[2], cx[0]);
  EXPECT_DOUBLE_EQ(cx[1], cx[0]);
}

TEST(SvgDocument, UniformScaleKeepsAspectRatioAndFitsViewBox) {
  SvgDocument doc(800.0, 0.05);
  doc.AddPolygons({Rect(-1.0, 2.0, 1.0, 3.0)}, {});  // 2 m x 1 m.
  const std::string svg = doc.ToString();
  const std::vector<Vec2> p = FirstPathPoints(svg);
  ASSERT_EQ(p.size(), 4u);
  const double w = std::abs(p[1].x() - p[0].x());
  const double h = std::abs(p[2].y() - p[1].y());
  EXPECT_NEAR(w / h, 2.0, 1e-4);
  EXPECT_NEAR(w, 800.0 * 0.9, 1e-3);  // The wider extent fills the width inside the margins.
  const double height = Attribute(svg, "svg", "height").at(0);
  for (const Vec2& q : p) {
    EXPECT_GE(q.x(), 40.0 - 1e-3);
    EXPECT_LE(q.x(), 760.0 + 1e-3);
    EXPECT_GT(q.y(), 0.0);
    EXPECT_LT(q.y(), height);
  }
}

TEST(SvgDocument, StrokeWidthIsInPixelsWhateverTheScale) {
  const SvgStyle style{.stroke_width_px = 2.5};
  SvgDocument small;
  small.AddPolygons({Rect(0.0, 0.0, 0.01, 0.01)}, style);
  SvgDocument large;
  large.AddPolygons({Rect(0.0, 0.0, 100.0, 100.0)}, style);
  EXPECT_EQ(Attribute(small.ToString(), "path", "stroke-width"), std::vector<double>{2.5});
  EXPECT_EQ(Attribute(large.ToString(), "path", "stroke-width"), std::vector<double>{2.5});
}

TEST(SvgDocument, EscapesTextTitleLegendAndStyleStrings) {
  SvgDocument doc;
  doc.SetTitle("title <&>");
  doc.AddText({0.0, 0.0}, "a<&>b \"q\"");
  doc.AddLegendEntry("legend <&>", {.fill = "url(\"x\")"});
  doc.AddPolygons({Rect(0.0, 0.0, 1.0, 1.0)}, {}, "poly <&>");
  const std::string svg = doc.ToString();
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  EXPECT_EQ(Count(svg, "<&>"), 0u);
  EXPECT_NE(svg.find("a&lt;&amp;&gt;b &quot;q&quot;"), std::string::npos);
  EXPECT_NE(svg.find("title &lt;&amp;&gt;"), std::string::npos);
  EXPECT_NE(svg.find("legend &lt;&amp;&gt;"), std::string::npos);
  EXPECT_NE(svg.find("poly &lt;&amp;&gt;"), std::string::npos);
}

TEST(SvgDocument, PolygonLabelsAddOneLegendEntryPerDistinctLabelInOrder) {
  SvgDocument doc;
  doc.AddPolygons({Rect(0.0, 0.0, 1.0, 1.0)}, {.fill = "#f00"}, "objects");
  doc.AddPolygons({Rect(2.0, 0.0, 3.0, 1.0)}, {.fill = "#f00"}, "objects");
  doc.AddPolygons({Rect(4.0, 0.0, 5.0, 1.0)}, {.fill = "#00f"}, "capture region");
  doc.AddPolygons({Rect(6.0, 0.0, 7.0, 1.0)}, {.fill = "#0f0"});
  const std::string svg = doc.ToString();
  EXPECT_EQ(Count(svg, ">objects</text>"), 1u);
  EXPECT_EQ(Count(svg, ">capture region</text>"), 1u);
  EXPECT_LT(svg.find(">objects</text>"), svg.find(">capture region</text>"));
  EXPECT_EQ(Count(svg, "<path"), 4u);
}

TEST(SvgDocument, ScaleBarIsARoundLengthNearAFifthOfTheWidth) {
  struct Case {
    double width_m;
    std::string label;
    double length_m;
  };
  for (const Case& c : {Case{0.5, "10 cm", 0.1}, Case{0.05, "1 cm", 0.01},
                        Case{0.25, "5 cm", 0.05}, Case{10.0, "2 m", 2.0},
                        Case{0.004, "1 mm", 0.001}}) {
    SvgDocument doc(800.0, 0.05);
    doc.AddPolygons({Rect(0.0, 0.0, c.width_m, c.width_m / 2.0)}, {});
    const std::string svg = doc.ToString();
    EXPECT_NE(svg.find(">" + c.label + "</text>"), std::string::npos) << c.width_m << "\n" << svg;
    const std::vector<double> x1 = Attribute(svg, "line", "x1");
    const std::vector<double> x2 = Attribute(svg, "line", "x2");
    ASSERT_FALSE(x1.empty());
    EXPECT_NEAR(x2[0] - x1[0], c.length_m * 720.0 / c.width_m, 1e-3) << c.width_m;
  }
}

TEST(SvgDocument, BoundsIncludeCircleRadiusButNotPixelSizedMarks) {
  SvgDocument doc;
  doc.AddCircle({1.0, 2.0}, 0.5, {});
  doc.AddPoint({3.0, 2.0}, {}, 50.0);
  const Box2d b = doc.Bounds();
  EXPECT_DOUBLE_EQ(b.min.x(), 0.5);
  EXPECT_DOUBLE_EQ(b.min.y(), 1.5);
  EXPECT_DOUBLE_EQ(b.max.x(), 3.0);
  EXPECT_DOUBLE_EQ(b.max.y(), 2.5);
  const std::string svg = doc.ToString();
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  // 2.5 m drawn across 720 px: the circle's pixel radius is 0.5 m * 288 px/m.
  EXPECT_NEAR(Attribute(svg, "circle", "r").at(0), 144.0, 1e-3);
}

TEST(SvgDocument, PolylineOpenAndClosed) {
  SvgDocument doc;
  doc.AddPolyline({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, {.dash = "4 2"}, false);
  doc.AddPolyline({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, {}, true);
  const std::string svg = doc.ToString();
  EXPECT_EQ(XmlProblem(svg), "") << svg;
  EXPECT_EQ(Count(svg, "Z\""), 1u);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"4 2\""), 1u);
}

TEST(SvgDocument, RejectsInvalidArguments) {
  EXPECT_THROW(SvgDocument(0.0), std::invalid_argument);
  EXPECT_THROW(SvgDocument(800.0, 0.5), std::invalid_argument);
  SvgDocument doc;
  EXPECT_THROW(doc.AddPolygons({{{{0.0, 0.0}, {1.0, 0.0}}, {}}}, {}), std::invalid_argument);
  EXPECT_THROW(doc.AddPolyline({{0.0, NAN}, {1.0, 0.0}}, {}, false), std::invalid_argument);
  EXPECT_THROW(doc.AddCircle({0.0, 0.0}, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(doc.AddPoint({0.0, 0.0}, {.fill_opacity = 2.0}), std::invalid_argument);
  EXPECT_THROW(doc.AddText({0.0, 0.0}, "x", -1.0), std::invalid_argument);
  // A rejected call adds nothing.
  EXPECT_TRUE(doc.Bounds().IsEmpty());
  EXPECT_EQ(Count(doc.ToString(), "<path"), 0u);
}

class SvgWriteFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test_name =
        ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::path(::testing::TempDir()) / ("svg_test_" + test_name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SvgWriteFileTest, WritesWholeDocumentAndNoTemporary) {
  SvgDocument doc;
  doc.SetTitle("step 1");
  doc.AddPolygons({SquareWithHole()}, {.fill = "#c33"}, "object");
  const fs::path path = dir_ / "a.svg";
  std::ofstream(path) << "old contents";
  doc.WriteFile(path.string());
  EXPECT_EQ(ReadAll(path), doc.ToString());
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(SvgWriteFileTest, MissingDirectoryThrowsNamingPathAndCreatesNothing) {
  SvgDocument doc;
  const fs::path path = dir_ / "missing" / "a.svg";
  try {
    doc.WriteFile(path.string());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(SvgWriteFileTest, FailedRenameLeavesTargetUntouchedAndNoTemporary) {
  // A directory at the target path cannot be replaced by a file.
  const fs::path path = dir_ / "target";
  fs::create_directories(path / "child");
  SvgDocument doc;
  EXPECT_THROW(doc.WriteFile(path.string()), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(path / "child"));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

}  // namespace
}  // namespace pushgrasp::geometry
