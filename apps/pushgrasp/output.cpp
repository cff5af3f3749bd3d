#include "apps/pushgrasp/output.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

namespace pushgrasp::apps {

namespace fs = std::filesystem;

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string General(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string Count(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

Json RingJson(const geometry::Ring2d& ring) {
  Json points = Json::array();
  for (const geometry::Vec2& p : ring) points.push_back({p.x(), p.y()});
  return points;
}

Json PolygonsJson(const geometry::PolygonSet& set) {
  Json polygons = Json::array();
  for (const geometry::PolygonWithHoles2d& polygon : set.ToDoubles()) {
    Json holes = Json::array();
    for (const geometry::Ring2d& hole : polygon.holes) holes.push_back(RingJson(hole));
    polygons.push_back({{"outer", RingJson(polygon.outer)}, {"holes", std::move(holes)}});
  }
  return polygons;
}

Json SlicedJson(const regions::SlicedRegion& region, const char* bound) {
  Json slices = Json::array();
  for (const regions::Slice& slice : region.slices()) {
    slices.push_back({{"theta", {slice.theta.lo, slice.theta.hi}}, {"polygons", PolygonsJson(slice.xy)}});
  }
  return {{"bound", bound}, {"slices", std::move(slices)}};
}

std::string JsonFileText(const Json& json) { return json.dump(1, ' ', false, Json::error_handler_t::replace) + "\n"; }

void CheckOutputPaths(const std::vector<OutputPath>& outputs) {
  std::string options;
  bool any_empty = false;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    options += (i == 0 ? "" : i + 1 == outputs.size() ? " and " : ", ") + outputs[i].option;
    any_empty = any_empty || outputs[i].path.empty();
  }
  if (any_empty) throw UsageError(options + (outputs.size() == 1 ? " needs" : " need") + " a file name");
  for (std::size_t j = 0; j < outputs.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (fs::absolute(outputs[i].path).lexically_normal() == fs::absolute(outputs[j].path).lexically_normal()) {
        throw UsageError(outputs[i].option + " and " + outputs[j].option + " name the same file '" +
                         outputs[i].path + "'");
      }
    }
  }
}

void WriteFilesAtomically(const std::vector<OutputFile>& files) {
  std::vector<std::string> temporaries;
  const auto discard = [&] {
    std::error_code ignored;
    for (const std::string& tmp : temporaries) fs::remove(tmp, ignored);
  };
  for (const OutputFile& output : files) {
    const fs::path parent = fs::path(output.path).parent_path();
    std::error_code error;
    if (!parent.empty()) fs::create_directories(parent, error);
    if (error) {
      discard();
      throw OutputError("cannot create directory '" + parent.string() + "': " + error.message());
    }
    const std::string tmp = output.path + ".tmp";
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    if (file) temporaries.push_back(tmp);
    file << output.contents;
    file.close();
    if (!file) {
      discard();
      throw OutputError("cannot write '" + tmp + "'");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code error;
    fs::rename(temporaries[i], files[i].path, error);
    if (error) {
      discard();
      throw OutputError("cannot rename '" + temporaries[i] + "' to '" + files[i].path + "': " + error.message());
    }
  }
}

void PrintWritten(const std::vector<OutputFile>& files, std::ostream& out) {
  for (const OutputFile& file : files) out << "wrote " << file.path << "\n";
}

}  // namespace pushgrasp::apps
