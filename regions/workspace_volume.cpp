#include "regions/workspace_volume.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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
  if (!(std::isfinite(z0) && std::isfinite(z1) && z0 < z1)) {
    throw std::invalid_argument("WorkspaceVolume::Prism: need finite z0 < z1, got z0=" + std::to_string(z0) +
                                " z1=" + std::to_string(z1));
  }
  WorkspaceVolume v;
  if (!area.IsEmpty()) v.bands_.push_back({z0, z1, std::move(area)});
  return v;
}

WorkspaceVolume WorkspaceVolume::Union(const WorkspaceVolume& other) const {
  if (other.IsEmpty()) return *this;
  if (IsEmpty()) return other;
  std::vector<double> cuts;
  for (const auto* v : {this, &other}) {
    for (const HeightBand& b : v->bands_) {
      cuts.push_back(b.z0);
      cuts.push_back(b.z1);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  WorkspaceVolume out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const HeightBand* a = Covering(bands_, cuts[i], cuts[i + 1]);
    const HeightBand* b = Covering(other.bands_, cuts[i], cuts[i + 1]);
    if (!a && !b) continue;
    PolygonSet area = a && b ? a->area.Union(b->area) : (a ? a->area : b->area);
    // Merge with the band below when it continues it with the same area (keeps the list short).
    if (!out.bands_.empty() && out.bands_.back().z1 == cuts[i] && out.bands_.back().area == area) {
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
