#include "regions/workspace_volume.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::regions {

namespace {
const HeightBand* Covering(const std::vector<HeightBand>& bands, double z0, double z1) {
  for (const HeightBand& b : bands) {
    if (b.z0 <= z0 && z1 <= b.z1) return &b;
  }
  return nullptr;
}
}  // namespace

WorkspaceVolume WorkspaceVolume::Prism(PolygonSet area, double z0, double z1) {
  PUSHGRASP_REQUIRE(std::isfinite(z0) && std::isfinite(z1) && z0 < z1,
                    "WorkspaceVolume::Prism: need finite z0 < z1, got z0=" + std::to_string(z0) +
                        " z1=" + std::to_string(z1));
  WorkspaceVolume v;
  if (!area.IsEmpty()) v.bands_.push_back({z0, z1, std::move(area)});
  return v;
}

WorkspaceVolume WorkspaceVolume::Union(const WorkspaceVolume& other) const { return UnionOf({*this, other}); }

WorkspaceVolume WorkspaceVolume::UnionOf(const std::vector<WorkspaceVolume>& volumes) {
  std::vector<double> cuts;
  for (const WorkspaceVolume& v : volumes) {
    for (const HeightBand& b : v.bands_) {
      cuts.push_back(b.z0);
      cuts.push_back(b.z1);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  WorkspaceVolume out;
  std::vector<const HeightBand*> previous;  // input bands covering the last output band
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    std::vector<const HeightBand*> covering;
    for (const WorkspaceVolume& v : volumes) {
      if (const HeightBand* b = Covering(v.bands_, cuts[i], cuts[i + 1])) covering.push_back(b);
    }
    if (covering.empty()) {
      previous.clear();
      continue;
    }
    // The same input bands give the same area: extend the band below instead of recomputing.
    if (covering == previous && !out.bands_.empty() && out.bands_.back().z1 == cuts[i]) {
      out.bands_.back().z1 = cuts[i + 1];
      continue;
    }
    std::vector<PolygonSet> areas;
    for (const HeightBand* b : covering) areas.push_back(b->area);
    PolygonSet area = PolygonSet::UnionOf(areas);
    previous = std::move(covering);
    // Different inputs may still give the same area (a shelf seen twice); the vertex count is a
    // cheap filter in front of the exact comparison.
    if (!out.bands_.empty() && out.bands_.back().z1 == cuts[i] &&
        out.bands_.back().area.NumVertices() == area.NumVertices() && out.bands_.back().area == area) {
      out.bands_.back().z1 = cuts[i + 1];
    } else {
      out.bands_.push_back({cuts[i], cuts[i + 1], std::move(area)});
    }
  }
  return out;
}

bool WorkspaceVolume::Penetrates(const PolygonSet& area, double z0, double z1) const {
  for (const HeightBand& b : bands_) {
    if (b.z0 < z1 && z0 < b.z1 && b.area.Intersects(area)) return true;
  }
  return false;
}

PolygonSet WorkspaceVolume::AreaOverlapping(double z0, double z1) const {
  std::vector<PolygonSet> areas;
  for (const HeightBand& b : bands_) {
    if (b.z0 < z1 && z0 < b.z1) areas.push_back(b.area);
  }
  return PolygonSet::UnionOf(areas);
}

PolygonSet WorkspaceVolume::Footprint() const { return AreaOverlapping(-INFINITY, INFINITY); }

}  // namespace pushgrasp::regions
