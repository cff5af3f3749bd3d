#include "regions/mechanics/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/errors/contract.hpp"
#include "regions/mechanics/contact_geometry_internal.hpp"
#include "regions/mechanics/format_internal.hpp"

namespace pushgrasp::mechanics {

namespace internal {

Body MakeBody(const RoundedPolygon& footprint, const Vec2& cof) {
  Body body;
  body.n = static_cast<int>(footprint.vertices.size());
  body.radius = footprint.radius;
  body.cof = cof;
  for (int i = 0; i < body.n; ++i) {
    body.vertices[static_cast<std::size_t>(i)] = footprint.vertices[static_cast<std::size_t>(i)];
    body.bounding_radius = std::max(body.bounding_radius, (footprint.vertices[static_cast<std::size_t>(i)] - cof).norm());
  }
  body.bounding_radius += body.radius;
  if (body.n >= 3) {
    for (int i = 0; i < body.n; ++i) {
      const Vector2d edge = body.vertices[static_cast<std::size_t>((i + 1) % body.n)] - body.vertices[static_cast<std::size_t>(i)];
      body.outward[static_cast<std::size_t>(i)] = Vector2d(edge.y(), -edge.x()).normalized();
    }
    double min_width = kInfinity;
    for (int i = 0; i < body.n; ++i) {
      const Vector2d& p0 = body.vertices[static_cast<std::size_t>(i)];
      const Vector2d edge = (body.vertices[static_cast<std::size_t>((i + 1) % body.n)] - p0).normalized();
      double width = 0;
      for (int j = 0; j < body.n; ++j) width = std::max(width, Cross(edge, body.vertices[static_cast<std::size_t>(j)] - p0));
      min_width = std::min(min_width, width);
    }
    body.penetration_window = min_width / 4;
  }
  return body;
}

std::vector<PartData> MakeParts(const PusherProfile& pusher) {
  PUSHGRASP_REQUIRE(!pusher.parts.empty() && pusher.parts.size() <= static_cast<std::size_t>(kMaxParts),
                    "SimulatePush: pusher must have 1 to 64 parts, got " + std::to_string(pusher.parts.size()));
  std::vector<PartData> parts;
  for (std::size_t j = 0; j < pusher.parts.size(); ++j) {
    const RoundedSegment& s = pusher.parts[j];
    PUSHGRASP_REQUIRE(s.a.allFinite() && s.b.allFinite() && std::isfinite(s.radius) && s.radius >= 0,
                      "SimulatePush: pusher.parts[" + std::to_string(j) +
                          "] needs finite end points and a finite radius >= 0, got a = " + Show(s.a) +
                          ", b = " + Show(s.b) + ", radius = " + Show(s.radius));
    const Vector2d ab = s.b - s.a;
    const double len2 = ab.squaredNorm();
    parts.push_back({s.a, s.b, len2 > 0 ? Vector2d(Perp(ab) / std::sqrt(len2)) : Vector2d::Zero(),
                     len2 > 0 ? Vector2d(ab / std::sqrt(len2)) : Vector2d::Zero(), len2, s.radius,
                     s.part == RoundedSegment::Part::kPalm});
  }
  return parts;
}

Placed Place(const Body& body, const Vector2d& origin, double cos_t, double sin_t) {
  Placed placed;
  placed.cos_t = cos_t;
  placed.sin_t = sin_t;
  placed.origin = origin;
  placed.centre = Vector2d::Zero();
  for (int i = 0; i < body.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    placed.v[k] = placed.VectorToPusher(body.vertices[k]) + placed.origin;
    placed.centre += placed.v[k];
  }
  placed.centre /= body.n;
  if (body.n >= 3) {
    for (int i = 0; i < body.n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      placed.outward[k] = placed.VectorToPusher(body.outward[k]);
    }
  }
  return placed;
}

namespace {

/// The interval the object's placed core vertices cover along `d`.
std::pair<double, double> ProjectedCore(const Body& body, const Placed& placed, const Vector2d& d) {
  double lo = kInfinity, hi = -kInfinity;
  for (int i = 0; i < body.n; ++i) {
    const double x = placed.v[static_cast<std::size_t>(i)].dot(d);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

}  // namespace

double GapLowerBound(const Body& body, const Placed& placed, const PartData& part) {
  double separation = -kInfinity;
  auto axis = [&](const Vector2d& d) {
    const auto [lo, hi] = ProjectedCore(body, placed, d);
    const double a = part.a.dot(d), b = part.b.dot(d);
    separation = std::max(separation, std::max(std::min(a, b) - hi, lo - std::max(a, b)));
  };
  if (part.length_squared > 0) {
    axis(part.line_normal);
    axis(part.direction);
  } else {
    axis(Vector2d(1, 0));
    axis(Vector2d(0, 1));
  }
  return separation - body.radius - part.radius;
}

void FeatureList::Collect(const Body& body, const Placed& placed, std::span<const PartData> parts, double tolerance) {
  features.clear();
  culled.clear();
  for (int j = 0; j < static_cast<int>(parts.size()); ++j) {
    const PartData& part = parts[static_cast<std::size_t>(j)];
    const double bound = GapLowerBound(body, placed, part);
    if (bound > tolerance) {
      culled.emplace_back(j, bound);
      continue;
    }
    ForEachPartFeature(body, placed, part, j, [&](const Feature& f) { features.push_back(f); });
  }
}

double CoreOverlapDepth(const Body& body, const Placed& placed, const PartData& part) {
  double depth = kInfinity;
  auto axis = [&](const Vector2d& dir) {
    const auto [lo, hi] = ProjectedCore(body, placed, dir);
    const double a = part.a.dot(dir), b = part.b.dot(dir);
    // The shorter of the two translations along dir that separate the projections.
    depth = std::min(depth, std::min(hi - std::min(a, b), std::max(a, b) - lo));
  };
  for (int i = 0; i < body.n; ++i) axis(placed.outward[static_cast<std::size_t>(i)]);
  if (part.length_squared > 0) axis(part.line_normal);
  return depth;
}

double SignedGap(const Body& body, const Placed& placed, const PartData& part, int j) {
  double gap = kInfinity;
  ForEachPartFeature(body, placed, part, j, [&](const Feature& f) { gap = std::min(gap, f.gap); });
  if (body.n >= 3) {
    const double depth = CoreOverlapDepth(body, placed, part);
    if (depth > 0) gap = std::min(gap, -depth - body.radius - part.radius);
  }
  return gap;
}

ContactSet FindContacts(const Body& body, const FeatureList& features, std::span<const PartData> parts,
                        double tolerance) {
  std::array<Feature, kMaxRawContacts> raw;
  int n_raw = 0;
  ContactSet set;
  for (const Feature& f : features.features) {
    if (f.gap > tolerance) continue;
    if (parts[static_cast<std::size_t>(f.part)].palm) set.touches_palm = true;
    if (n_raw < kMaxRawContacts) raw[static_cast<std::size_t>(n_raw++)] = f;
  }
  // The object and one part are convex, so they touch at a point or along a segment: each part
  // contributes its closest feature pair, or the two ends of a line contact (the pairs whose
  // normals are parallel to the closest one's, if they spread along it). Other pairs within the
  // tolerance (a vertex next to the edge point a fingertip touches) are not separate contacts.
  const double kLineCosine = std::cos(0.01), kLineMinLength = 10 * tolerance;
  auto along = [&](int i, const Vector2d& t) {
    const Feature& f = raw[static_cast<std::size_t>(i)];
    return (f.core - body.radius * f.normal).dot(t);
  };
  std::array<bool, kMaxRawContacts> done{};
  std::array<int, kMaxRawContacts> kept;
  int n_kept = 0;
  for (int i = 0; i < n_raw; ++i) {
    if (done[static_cast<std::size_t>(i)]) continue;
    const int part = raw[static_cast<std::size_t>(i)].part;
    int closest = i;
    for (int j = i; j < n_raw; ++j) {
      if (raw[static_cast<std::size_t>(j)].part != part) continue;
      done[static_cast<std::size_t>(j)] = true;
      if (raw[static_cast<std::size_t>(j)].gap < raw[static_cast<std::size_t>(closest)].gap) closest = j;
    }
    const Vector2d n = raw[static_cast<std::size_t>(closest)].normal, t = Perp(n);
    int lo = closest, hi = closest;
    for (int j = i; j < n_raw; ++j) {
      const Feature& f = raw[static_cast<std::size_t>(j)];
      if (f.part != part || f.normal.dot(n) < kLineCosine) continue;
      if (along(j, t) < along(lo, t)) lo = j;
      if (along(j, t) > along(hi, t)) hi = j;
    }
    if (along(hi, t) - along(lo, t) > kLineMinLength) {
      kept[static_cast<std::size_t>(n_kept++)] = lo;
      kept[static_cast<std::size_t>(n_kept++)] = hi;
    } else {
      kept[static_cast<std::size_t>(n_kept++)] = closest;
    }
  }
  if (n_kept > kMaxSimulatedContacts) {
    // More contacts than the case analysis takes: keep the closest ones, in feature order.
    std::sort(kept.begin(), kept.begin() + n_kept, [&](int x, int y) {
      return raw[static_cast<std::size_t>(x)].gap < raw[static_cast<std::size_t>(y)].gap;
    });
    n_kept = kMaxSimulatedContacts;
    std::sort(kept.begin(), kept.begin() + n_kept);
  }
  for (int i = 0; i < n_kept; ++i) {
    set.contacts[static_cast<std::size_t>(i)] = raw[static_cast<std::size_t>(kept[static_cast<std::size_t>(i)])];
  }
  set.count = n_kept;
  return set;
}

std::optional<ContactSet> ContinuedContacts(const ContactSet& mid, const ContactSet& start) {
  ContactSet result;
  result.touches_palm = mid.touches_palm;
  for (int i = 0; i < start.count; ++i) {
    const int part = start.contacts[static_cast<std::size_t>(i)].part;
    bool first_of_part = true;
    int wanted = 0;
    for (int j = 0; j < start.count; ++j) {
      const int other = start.contacts[static_cast<std::size_t>(j)].part;
      first_of_part = first_of_part && !(other == part && j < i);
      wanted += other == part;
    }
    if (!first_of_part) continue;
    std::array<int, 2> chosen{-1, -1};
    int n_chosen = 0;
    auto has_start_key = [&](int m) {
      for (int j = 0; j < start.count; ++j) {
        if (start.contacts[static_cast<std::size_t>(j)].key == mid.contacts[static_cast<std::size_t>(m)].key) return true;
      }
      return false;
    };
    for (const bool by_key : {true, false}) {
      while (n_chosen < wanted) {
        int best = -1;
        for (int m = 0; m < mid.count; ++m) {
          const Feature& f = mid.contacts[static_cast<std::size_t>(m)];
          if (f.part != part || m == chosen[0] || m == chosen[1] || (by_key && !has_start_key(m))) continue;
          if (best < 0 || f.gap < mid.contacts[static_cast<std::size_t>(best)].gap) best = m;
        }
        if (best < 0) break;
        chosen[static_cast<std::size_t>(n_chosen++)] = best;
      }
    }
    if (n_chosen == 0) return std::nullopt;
    for (int c = 0; c < n_chosen; ++c) {
      result.contacts[static_cast<std::size_t>(result.count++)] = mid.contacts[static_cast<std::size_t>(chosen[static_cast<std::size_t>(c)])];
    }
  }
  return result;
}

}  // namespace internal

RoundedPolygon RoundedPolygon::Footprint(const ObjectShape& shape) {
  if (shape.kind() == ObjectShape::Kind::kCylinder) return {{Vec2::Zero()}, shape.radius()};
  const double a = shape.size_x() / 2, b = shape.size_y() / 2;
  return {{Vec2(-a, -b), Vec2(a, -b), Vec2(a, b), Vec2(-a, b)}, 0.0};
}

void RoundedPolygon::Validate() const {
  using internal::Cross;
  using internal::Show;
  const std::size_t n = vertices.size();
  PUSHGRASP_REQUIRE(n == 1 || (n >= 3 && n <= static_cast<std::size_t>(kMaxSimulatedVertices)),
                    "RoundedPolygon: needs 1 or 3.." + std::to_string(kMaxSimulatedVertices) + " vertices, got " +
                        std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    PUSHGRASP_REQUIRE(vertices[i].allFinite(), "RoundedPolygon: vertices[" + std::to_string(i) +
                                                   "] must be finite, got " + Show(vertices[i]));
  }
  PUSHGRASP_REQUIRE(std::isfinite(radius) && radius >= 0 && (n > 1 || radius > 0),
                    "RoundedPolygon: radius must be finite and >= 0 (> 0 for a single vertex), got " + Show(radius));
  if (n == 1) return;
  double turning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = vertices[(i + 1) % n] - vertices[i], e1 = vertices[(i + 2) % n] - vertices[(i + 1) % n];
    PUSHGRASP_REQUIRE(Cross(e0, e1) > 0,
                      "RoundedPolygon: vertices must form a strictly convex counter-clockwise polygon; the turn at "
                      "vertices[" + std::to_string((i + 1) % n) + "] " + Show(vertices[(i + 1) % n]) +
                          " is not a left turn");
    turning += std::atan2(Cross(e0, e1), e0.dot(e1));
  }
  PUSHGRASP_REQUIRE(!(std::abs(turning - 2 * M_PI) > 1e-6),
                    "RoundedPolygon: vertices wind more than once (total turn " + Show(turning) + " rad)");
}

bool RoundedPolygon::Contains(const Vec2& p_O) const {
  using internal::Cross;
  using internal::kInfinity;
  const std::size_t n = vertices.size();
  if (n == 1) return (p_O - vertices[0]).norm() <= radius;
  bool inside = true;
  double distance = kInfinity;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p0 = vertices[i];
    const Vec2 edge = vertices[(i + 1) % n] - p0;
    inside = inside && Cross(edge, p_O - p0) >= 0;
    const double u = std::clamp((p_O - p0).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
    distance = std::min(distance, (p_O - p0 - u * edge).norm());
  }
  return inside || distance <= radius;
}

}  // namespace pushgrasp::mechanics
