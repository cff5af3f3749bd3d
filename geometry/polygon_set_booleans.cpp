// The Boolean operations of PolygonSet. This translation unit instantiates CGAL's Polygon_set_2
// (arrangements and sweeps) on the exact kernel: heavy to compile, so nothing else lives here.

#include <CGAL/Polygon_set_2.h>

#include "geometry/internal/exact.hpp"
#include "geometry/polygon_set.hpp"

namespace pushgrasp::geometry {

using internal::PolygonSetAccess;
using internal::Pwh;
using CgalSet = CGAL::Polygon_set_2<internal::Kernel>;

namespace {

CgalSet ToCgal(const PolygonSet& s) {
  CgalSet set;
  const auto& polygons = PolygonSetAccess::Polygons(s);
  // Canonical polygons have disjoint interiors, which is what insert() requires.
  set.insert(polygons.begin(), polygons.end());
  return set;
}

PolygonSet FromCgal(const CgalSet& set) {
  std::vector<Pwh> polygons;
  polygons.reserve(set.number_of_polygons_with_holes());
  set.polygons_with_holes(std::back_inserter(polygons));
  return PolygonSetAccess::Make(std::move(polygons));
}

template <class Op>
PolygonSet Apply(const PolygonSet& a, const PolygonSet& b, Op op) {
  CgalSet set = ToCgal(a);
  op(set, ToCgal(b));
  return FromCgal(set);
}

}  // namespace

PolygonSet PolygonSet::Union(const PolygonSet& other) const {
  if (other.IsEmpty()) return *this;
  if (IsEmpty()) return other;
  return Apply(*this, other, [](CgalSet& s, const CgalSet& o) { s.join(o); });
}

PolygonSet PolygonSet::Intersection(const PolygonSet& other) const {
  if (IsEmpty() || other.IsEmpty()) return {};
  return Apply(*this, other, [](CgalSet& s, const CgalSet& o) { s.intersection(o); });
}

PolygonSet PolygonSet::Difference(const PolygonSet& other) const {
  if (IsEmpty() || other.IsEmpty()) return *this;
  return Apply(*this, other, [](CgalSet& s, const CgalSet& o) { s.difference(o); });
}

PolygonSet PolygonSet::SymmetricDifference(const PolygonSet& other) const {
  if (other.IsEmpty()) return *this;
  if (IsEmpty()) return other;
  return Apply(*this, other, [](CgalSet& s, const CgalSet& o) { s.symmetric_difference(o); });
}

PolygonSet PolygonSet::UnionOf(const std::vector<PolygonSet>& sets) {
  std::vector<Pwh> all;
  for (const PolygonSet& s : sets) {
    const auto& polygons = PolygonSetAccess::Polygons(s);
    all.insert(all.end(), polygons.begin(), polygons.end());
  }
  if (sets.size() == 1 || all.empty()) return sets.empty() ? PolygonSet() : sets[0];
  return PolygonSetAccess::Make(internal::UnionOf(all));
}

namespace internal {

std::vector<Pwh> UnionOf(const std::vector<Pwh>& polygons) {
  CgalSet set;
  set.join(polygons.begin(), polygons.end());
  std::vector<Pwh> out;
  set.polygons_with_holes(std::back_inserter(out));
  return out;
}

}  // namespace internal
}  // namespace pushgrasp::geometry
