#pragma once
/// The push simulator's contact geometry: the object placed in the pusher frame, its feature
/// pairs with the pusher's parts (signed gaps along contact normals), gap bounds, core overlap
/// depth, and the contact sets the mode solver takes. Fixed capacities: nothing here allocates
/// per step. Not public API.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "regions/mechanics/contact_geometry.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/quasi_static_solver.hpp"

namespace pushgrasp::mechanics::internal {

using Eigen::Vector2d;

/// Most pusher parts (part sets are bit masks of 64 bits).
inline constexpr int kMaxParts = 64;
/// Most feature pairs within the contact tolerance that the contact search looks at.
inline constexpr int kMaxRawContacts = 32;
/// Vertex normal cones are widened by this (rad), so that a face within it of flush with a pusher
/// segment has a feature pair at both ends. An adaptive step turns by at most this much, so that
/// a face cannot turn past flush between two steps without that second pair being seen.
inline constexpr double kConeSlack = 0.01;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vector2d Perp(const Vector2d& v) { return {-v.y(), v.x()}; }

/// The object's footprint as the contact queries use it.
struct Body {
  std::array<Vector2d, kMaxSimulatedVertices> vertices;  ///< object frame
  /// Unit outward normal of edge vertices[i] -> vertices[i + 1] (object frame; polygons only),
  /// so that a placement rotates the normals instead of normalising its edges again.
  std::array<Vector2d, kMaxSimulatedVertices> outward;
  int n = 0;
  double radius = 0;
  Vector2d cof;
  /// Deepest penetration a feature pair may show before it is taken for the far side of the
  /// object (a quarter of the polygon's minimum width).
  double penetration_window = kInfinity;
  double bounding_radius = 0;  ///< about the COF
};

/// The footprint with its centre of friction `cof` (object frame).
Body MakeBody(const RoundedPolygon& footprint, const Vec2& cof);

/// A pusher part as the contact queries use it.
struct PartData {
  Vector2d a, b;
  Vector2d line_normal;  ///< unit normal of a non-degenerate segment
  Vector2d direction;    ///< unit (b - a) of a non-degenerate segment
  double length_squared;
  double radius;
  bool palm;
};

/// The pusher's parts. Throws std::invalid_argument (ContractViolation) unless there are 1 to
/// kMaxParts parts with finite end points and finite radii >= 0.
std::vector<PartData> MakeParts(const PusherProfile& pusher);

/// The object at a pose: its vertices and edge normals in the pusher frame.
struct Placed {
  double cos_t, sin_t;
  Vector2d origin;
  Vector2d centre;  ///< mean of the vertices
  std::array<Vector2d, kMaxSimulatedVertices> v;
  std::array<Vector2d, kMaxSimulatedVertices> outward;  ///< of edge v[i] -> v[i + 1]: Body::outward turned

  Vector2d VectorToPusher(const Vector2d& w) const { return {cos_t * w.x() - sin_t * w.y(), sin_t * w.x() + cos_t * w.y()}; }
  Vector2d VectorToObject(const Vector2d& w) const { return {cos_t * w.x() + sin_t * w.y(), -sin_t * w.x() + cos_t * w.y()}; }
  Vector2d ToObject(const Vector2d& p) const { return VectorToObject(p - origin); }
};

/// The object with its origin at `origin` (pusher frame), turned by the angle whose cosine and
/// sine are cos_t and sin_t.
Placed Place(const Body& body, const Vector2d& origin, double cos_t, double sin_t);

/// A feature pair (object vertex vs pusher segment, or pusher segment end vs object edge).
struct Feature {
  int key;          ///< identifies the pair across steps
  int part;
  double gap;       ///< signed distance between the rounded shapes along `normal`
  Vector2d normal;  ///< unit, from the pusher into the object, pusher frame
  Vector2d core;    ///< the pair's point on the object's core polygon, pusher frame
};

inline int FeatureKey(int part, int kind, int index, int end) {
  return ((part * 2 + kind) * kMaxSimulatedVertices + index) * 2 + end;
}

/// Whether the unit direction d lies in the normal cone of polygon vertex i (between the outward
/// normals of its two edges), widened by kConeSlack radians so that a face within the contact
/// tolerance of flush still touches at both ends.
inline bool InVertexNormalCone(const Body& body, const Placed& placed, int i, const Vector2d& d) {
  const Vector2d& before = placed.outward[static_cast<std::size_t>((i + body.n - 1) % body.n)];
  const Vector2d& after = placed.outward[static_cast<std::size_t>(i)];
  const double slack = std::sin(kConeSlack);
  return Cross(before, d) >= -slack && Cross(d, after) >= -slack && d.dot(before + after) > 0;
}

/// Calls visit(feature) for every feature pair whose signed gap is meaningful, following the
/// Voronoi regions of the polygon's features: a vertex against a segment when the direction to
/// the segment is in the vertex's normal cone (the normal of the segment's line, or from the
/// nearest segment end), and a segment end against an edge whose slab it lies in (the edge's
/// inward normal; an end inside the polygon only against its least penetrated edge). For
/// disjoint cores the smallest gap per part is the exact distance between the rounded shapes.
template <class Visit>
void ForEachPartFeature(const Body& body, const Placed& placed, const PartData& part, int j, Visit&& visit) {
  const int n = body.n;
  const double rounding = part.radius + body.radius;
  const Vector2d ab = part.b - part.a;
  for (int i = 0; i < n; ++i) {
    const Vector2d& p = placed.v[static_cast<std::size_t>(i)];
    const double u = part.length_squared > 0 ? std::clamp((p - part.a).dot(ab) / part.length_squared, 0.0, 1.0) : 0.0;
    const Vector2d q = part.a + u * ab;
    Vector2d normal;
    double gap;
    if (u > 0 && u < 1) {
      if (n == 1) {
        normal = (p - q).dot(part.line_normal) >= 0 ? part.line_normal : Vector2d(-part.line_normal);
      } else if (InVertexNormalCone(body, placed, i, -part.line_normal)) {
        normal = part.line_normal;
      } else if (InVertexNormalCone(body, placed, i, part.line_normal)) {
        normal = -part.line_normal;
      } else {
        continue;  // the segment can touch this vertex only at its ends
      }
      gap = (p - q).dot(normal);
      if (gap < -body.penetration_window) continue;
    } else {
      Vector2d delta = p - q;
      gap = delta.norm();
      if (gap == 0) {
        delta = placed.centre - q;
        if (delta.norm() == 0) continue;
      }
      normal = delta.normalized();
      if (n > 1 && !InVertexNormalCone(body, placed, i, -normal)) continue;  // an edge is nearer
    }
    visit(Feature{FeatureKey(j, 0, i, 0), j, gap - rounding, normal, p});
  }
  if (n < 3) return;
  for (int e = 0; e < (part.length_squared > 0 ? 2 : 1); ++e) {
    const Vector2d& point = e == 0 ? part.a : part.b;
    std::array<double, kMaxSimulatedVertices> side;
    bool inside = true;
    int least = 0;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      side[k] = (point - placed.v[k]).dot(placed.outward[k]);
      inside = inside && side[k] <= 0;
      if (side[k] > side[static_cast<std::size_t>(least)]) least = i;
    }
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (inside ? (i != least || side[k] < -body.penetration_window) : side[k] < 0) continue;
      const Vector2d& p0 = placed.v[k];
      const Vector2d edge = placed.v[static_cast<std::size_t>((i + 1) % n)] - p0;
      const double u = (point - p0).dot(edge) / edge.squaredNorm();
      if (!(u > 0 && u < 1)) continue;
      visit(Feature{FeatureKey(j, 1, i, e), j, side[k] - rounding, Vector2d(-placed.outward[k]), p0 + u * edge});
    }
  }
}

/// ForEachPartFeature over every part.
template <class Visit>
void ForEachFeature(const Body& body, const Placed& placed, std::span<const PartData> parts, Visit&& visit) {
  for (int j = 0; j < static_cast<int>(parts.size()); ++j) {
    ForEachPartFeature(body, placed, parts[static_cast<std::size_t>(j)], j, visit);
  }
}

/// A lower bound on the gap of every feature pair between the object and `part`: the
/// separation of their projections on the part's normal and direction (on x and y for a point
/// part), less the roundings. Where it is positive the cores are disjoint, so no pair of the
/// part penetrates and each pair's gap is at least the distance between the cores.
double GapLowerBound(const Body& body, const Placed& placed, const PartData& part);

/// The feature pairs at one placement, in ForEachFeature's order, collected once per pose and
/// shared by the contact search, the event-limited step and the penetration projection. Parts
/// whose GapLowerBound exceeds the contact tolerance are left out (they touch nothing and
/// penetrate nothing) with that bound, for EventLimitedStep to add where they could matter.
struct FeatureList {
  // Capacities reserved for the most pairs and parts: no allocation per step.
  std::vector<Feature> features;
  std::vector<std::pair<int, double>> culled;  // part, lower bound on its gaps

  void Reserve(const Body& body, std::size_t parts) {
    features.reserve(parts * static_cast<std::size_t>(body.n + 2));
    culled.reserve(parts);
  }
  /// The pairs of the object at `placed` with `parts`, replacing the previous ones.
  void Collect(const Body& body, const Placed& placed, std::span<const PartData> parts, double tolerance);
};

/// How deep the object's core polygon and a part's core segment overlap (separating-axis
/// depth); <= 0 when they are disjoint. Polygons only (n >= 3).
double CoreOverlapDepth(const Body& body, const Placed& placed, const PartData& part);

/// The signed gap between the object and `part` (index j): the smallest gap of the part's
/// feature pairs, and for polygons at most minus the cores' overlap depth less the roundings.
/// Negative values are penetration depths; the start of a push is checked with it.
double SignedGap(const Body& body, const Placed& placed, const PartData& part, int j);

/// The contacts at a pose: feature pairs within the tolerance, at most two per part.
struct ContactSet {
  std::array<Feature, kMaxSimulatedContacts> contacts;
  int count = 0;
  bool touches_palm = false;
};

/// The contacts among `features` (of `parts`): the pairs within `tolerance`, per part its
/// closest pair or the two ends of a line contact, at most kMaxSimulatedContacts in all (the
/// closest ones).
ContactSet FindContacts(const Body& body, const FeatureList& features, std::span<const PartData> parts,
                        double tolerance);

/// The contacts at a step's midpoint that continue the step's own contacts `start`: for every
/// part touching at the start, as many as it has there (pairs with start's keys first, then the
/// closest; the pair may change when a contact slides over a corner), and none from other parts
/// (a contact that arrives during the step must not act early). std::nullopt when a part that
/// touched at the start has no contact at the midpoint.
std::optional<ContactSet> ContinuedContacts(const ContactSet& mid, const ContactSet& start);

}  // namespace pushgrasp::mechanics::internal
