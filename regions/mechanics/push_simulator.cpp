#include "regions/mechanics/push_simulator.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <utility>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::mechanics {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr int kMaxParts = 64;
constexpr int kMaxRawContacts = 32;
constexpr int kMaxUnknowns = 2 * kMaxSimulatedContacts;
/// Relative tolerance of the mode solver's equalities and inequalities (pusher speed 1).
constexpr double kSolveTolerance = 1e-9;
/// A twist this close to the pusher's velocity is a rigid translation with it.
constexpr double kRigidTolerance = 1e-10;
/// A gap shrinking slower than this per unit travel is not approaching (free motion).
constexpr double kRecedingRate = -1e-9;
/// Largest rotation per step (rad): a small c spins the object fast, and the step shrinks.
constexpr double kMaxTurnPerStep = 0.02;
/// Vertex normal cones are widened by this (rad), so that a face within it of flush with a pusher
/// segment has a feature pair at both ends. An adaptive step turns by at most this much, so that
/// a face cannot turn past flush between two steps without that second pair being seen.
constexpr double kConeSlack = 0.01;
/// Most times an adaptive step is shortened and retried.
constexpr int kMaxStepAttempts = 8;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Contact modes as 2-bit codes; a mode assignment packs one code per contact.
enum ModeCode : std::uint32_t { kStick = 0, kSlidePlus = 1, kSlideMinus = 2, kSeparate = 3 };

std::uint32_t ModeAt(std::uint32_t assignment, int i) { return (assignment >> (2 * i)) & 3u; }

ContactMode ToContactMode(std::uint32_t code) {
  switch (code) {
    case kStick: return ContactMode::kSticking;
    case kSlidePlus: return ContactMode::kSlidingPlus;
    case kSlideMinus: return ContactMode::kSlidingMinus;
    default: return ContactMode::kSeparating;
  }
}

double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Vector2d Perp(const Vector2d& v) { return {-v.y(), v.x()}; }

std::string Show(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
std::string Show(const Vec2& v) { return "(" + Show(v.x()) + ", " + Show(v.y()) + ")"; }

// ---------------------------------------------------------------------------------------------
// The mode solver.

/// Every mode assignment of k contacts, all sticking first, then by the number of non-sticking
/// contacts and the number of separating ones.
const std::vector<std::uint16_t>& ModeOrder(int k) {
  static const auto tables = [] {
    std::array<std::vector<std::uint16_t>, kMaxSimulatedContacts + 1> result;
    for (int count = 0; count <= kMaxSimulatedContacts; ++count) {
      std::vector<std::uint16_t>& order = result[static_cast<std::size_t>(count)];
      for (std::uint32_t a = 0; a < (1u << (2 * count)); ++a) order.push_back(static_cast<std::uint16_t>(a));
      auto key = [count](std::uint32_t a) {
        int non_sticking = 0, separating = 0;
        for (int i = 0; i < count; ++i) {
          non_sticking += ModeAt(a, i) != kStick;
          separating += ModeAt(a, i) == kSeparate;
        }
        return std::tuple(non_sticking, separating, a);
      };
      std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return key(x) < key(y); });
    }
    return result;
  }();
  return tables[static_cast<std::size_t>(k)];
}

/// One contact as the solver sees it: the wrench rows J_n, J_t (J . V is the contact point's
/// velocity along n, t) and the pusher velocity's components along n and t.
struct SolverContact {
  Vector3d jn, jt;
  double vn, vt;
};

SolverContact MakeSolverContact(const Vector2d& r, const Vector2d& n, const Vector2d& v_p) {
  const Vector2d t = Perp(n);
  return {ContactWrench(r, n), ContactWrench(r, t), n.dot(v_p), t.dot(v_p)};
}

using Generators = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxUnknowns>;
using KinematicRows = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor, kMaxUnknowns, 3>;
using SquareMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxUnknowns, kMaxUnknowns>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxUnknowns, 1>;

bool NonNegative(double x, double scale) { return x >= -kSolveTolerance * std::max(1.0, scale); }

/// Whether w is a non-negative combination of the columns of g, by Caratheodory: then it is one
/// of at most three linearly independent columns.
bool ConeContains(const Generators& g, const Vector3d& w) {
  const double w_norm = w.norm();
  if (w_norm == 0) return true;
  const double residual_tolerance = kSolveTolerance * std::max(1.0, w_norm);
  const int m = static_cast<int>(g.cols());
  for (int a = 0; a < m; ++a) {
    const Vector3d ga = g.col(a);
    const double x = ga.dot(w) / ga.squaredNorm();
    if (x >= 0 && (x * ga - w).norm() <= residual_tolerance) return true;
  }
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      const Vector3d ga = g.col(a), gb = g.col(b);
      Eigen::Matrix2d gram;
      gram << ga.squaredNorm(), ga.dot(gb), ga.dot(gb), gb.squaredNorm();
      if (!(gram.determinant() > 1e-12 * gram(0, 0) * gram(1, 1))) continue;
      const Vector2d x = gram.inverse() * Vector2d(ga.dot(w), gb.dot(w));
      const double scale = x.cwiseAbs().maxCoeff();
      if (NonNegative(x(0), scale) && NonNegative(x(1), scale) &&
          (x(0) * ga + x(1) * gb - w).norm() <= residual_tolerance) {
        return true;
      }
    }
  }
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      for (int c = b + 1; c < m; ++c) {
        Eigen::Matrix3d s;
        s << g.col(a), g.col(b), g.col(c);
        const double det = s.determinant();
        if (!(std::abs(det) > 1e-12 * g.col(a).norm() * g.col(b).norm() * g.col(c).norm())) continue;
        const Vector3d x = s.inverse() * w;
        const double scale = x.cwiseAbs().maxCoeff();
        if (NonNegative(x(0), scale) && NonNegative(x(1), scale) && NonNegative(x(2), scale)) return true;
      }
    }
  }
  return false;
}

/// Solves one mode assignment. The forces are parameterised by the friction-cone edges
/// g = J_n +- mu J_t with coefficients alpha >= 0 (sticking: both edges; sliding: the edge that
/// opposes the slip; separating: none), so V = M^-1 G alpha and the kinematic rows (u_n = 0 for
/// touching contacts, u_t = 0 for sticking ones) give a square system in alpha. Returns true
/// and the twist when the system is consistent and every inequality holds.
bool SolveMode(std::span<const SolverContact> contacts, std::uint32_t assignment, double mu, double inv_c2,
               Twist* twist) {
  const int k = static_cast<int>(contacts.size());
  int m = 0;
  for (int i = 0; i < k; ++i) {
    const std::uint32_t mode = ModeAt(assignment, i);
    m += mode == kStick ? 2 : (mode == kSeparate ? 0 : 1);
  }
  if (m == 0) {
    for (const SolverContact& c : contacts) {
      if (!(-c.vn >= -kSolveTolerance)) return false;
    }
    *twist = Twist::Zero();
    return true;
  }
  Generators g(3, m);
  KinematicRows rows(m, 3);
  SmallVector b(m);
  int col = 0;
  for (int i = 0; i < k; ++i) {
    const SolverContact& c = contacts[static_cast<std::size_t>(i)];
    switch (ModeAt(assignment, i)) {
      case kStick:
        g.col(col) = c.jn + mu * c.jt;
        g.col(col + 1) = c.jn - mu * c.jt;
        rows.row(col) = c.jn.transpose();
        rows.row(col + 1) = c.jt.transpose();
        b(col) = c.vn;
        b(col + 1) = c.vt;
        col += 2;
        break;
      case kSlidePlus:
      case kSlideMinus:
        g.col(col) = ModeAt(assignment, i) == kSlidePlus ? Vector3d(c.jn + mu * c.jt) : Vector3d(c.jn - mu * c.jt);
        rows.row(col) = c.jn.transpose();
        b(col) = c.vn;
        ++col;
        break;
      default: break;
    }
  }
  const Vector3d inv_m(1, 1, inv_c2);
  const Generators inv_m_g = inv_m.asDiagonal() * g;
  const SquareMatrix a = rows * inv_m_g;
  SmallVector alpha;
  bool full_rank;
  if (m == 1 && a(0, 0) != 0) {
    // One unknown (most steps: a sliding contact): what the decomposition computes for it.
    alpha = SmallVector::Constant(1, b(0) / a(0, 0));
    full_rank = true;
  } else {
    Eigen::CompleteOrthogonalDecomposition<SquareMatrix> cod;
    cod.setThreshold(1e-10);
    cod.compute(a);
    alpha = cod.solve(b);
    full_rank = cod.rank() == m;
  }
  if (!((a * alpha - b).cwiseAbs().maxCoeff() <= kSolveTolerance * std::max(1.0, b.cwiseAbs().maxCoeff()))) {
    return false;
  }
  const Twist v = inv_m_g * alpha;
  for (int i = 0; i < k; ++i) {
    const SolverContact& c = contacts[static_cast<std::size_t>(i)];
    const double u_n = c.jn.dot(v) - c.vn, u_t = c.jt.dot(v) - c.vt;
    switch (ModeAt(assignment, i)) {
      case kSeparate:
        if (!(u_n >= -kSolveTolerance)) return false;
        break;
      case kSlidePlus:  // friction along +t: the contact point slides along -t
        if (!(u_t <= kSolveTolerance)) return false;
        break;
      case kSlideMinus:
        if (!(u_t >= -kSolveTolerance)) return false;
        break;
      default: break;
    }
  }
  if (full_rank) {
    const double scale = alpha.cwiseAbs().maxCoeff();
    for (int j = 0; j < m; ++j) {
      if (!NonNegative(alpha(j), scale)) return false;
    }
  } else if (!ConeContains(g, Vector3d(v.x(), v.y(), v.z() / inv_c2))) {
    // Statically indeterminate (e.g. a sticking line contact): V is fixed by the kinematics,
    // and some non-negative alpha must produce M V.
    return false;
  }
  *twist = v;
  return true;
}

struct SolvedModes {
  Twist twist;
  std::uint32_t assignment;
};

/// The first consistent mode assignment, trying `warm` (the previous step's modes) first. Each
/// contact's preferred mode is sticking, or separating where the pusher does not move into the
/// object (v_p . n <= 0: with a small c and a long lever friction can also hold such a contact
/// closed, and the pushing model takes the separating answer there); assignments are tried in
/// ModeOrder relative to the preferred one.
std::optional<SolvedModes> SolveModes(std::span<const SolverContact> contacts, double mu, double inv_c2,
                                      std::optional<std::uint32_t> warm) {
  Twist v;
  if (warm && SolveMode(contacts, *warm, mu, inv_c2, &v)) return SolvedModes{v, *warm};
  std::uint32_t preferred = 0;  // XOR-ing 3 swaps sticking with separating (and the slides)
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (contacts[i].vn <= 0) preferred |= 3u << (2 * i);
  }
  for (const std::uint32_t order : ModeOrder(static_cast<int>(contacts.size()))) {
    const std::uint32_t assignment = order ^ preferred;
    if (warm && assignment == *warm) continue;
    if (SolveMode(contacts, assignment, mu, inv_c2, &v)) return SolvedModes{v, assignment};
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Geometry: the object placed in the pusher frame and its feature pairs with the pusher parts.

struct Body {
  std::array<Vector2d, kMaxSimulatedVertices> vertices;  ///< object frame
  int n = 0;
  double radius = 0;
  Vector2d cof;
  /// Deepest penetration a feature pair may show before it is taken for the far side of the
  /// object (a quarter of the polygon's minimum width).
  double penetration_window = kInfinity;
  double bounding_radius = 0;  ///< about the COF
};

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

struct PartData {
  Vector2d a, b;
  Vector2d line_normal;  ///< unit normal of a non-degenerate segment
  Vector2d direction;    ///< unit (b - a) of a non-degenerate segment
  double length_squared;
  double radius;
  bool palm;
};

std::vector<PartData> MakeParts(const PusherProfile& pusher) {
  if (pusher.parts.empty() || pusher.parts.size() > static_cast<std::size_t>(kMaxParts)) {
    throw std::invalid_argument("SimulatePush: pusher must have 1 to 64 parts, got " +
                                std::to_string(pusher.parts.size()));
  }
  std::vector<PartData> parts;
  for (std::size_t j = 0; j < pusher.parts.size(); ++j) {
    const RoundedSegment& s = pusher.parts[j];
    if (!(s.a.allFinite() && s.b.allFinite() && std::isfinite(s.radius) && s.radius >= 0)) {
      throw std::invalid_argument("SimulatePush: pusher.parts[" + std::to_string(j) +
                                  "] needs finite end points and a finite radius >= 0, got a = " + Show(s.a) +
                                  ", b = " + Show(s.b) + ", radius = " + Show(s.radius));
    }
    const Vector2d ab = s.b - s.a;
    const double len2 = ab.squaredNorm();
    parts.push_back({s.a, s.b, len2 > 0 ? Vector2d(Perp(ab) / std::sqrt(len2)) : Vector2d::Zero(),
                     len2 > 0 ? Vector2d(ab / std::sqrt(len2)) : Vector2d::Zero(), len2, s.radius,
                     s.part == RoundedSegment::Part::kPalm});
  }
  return parts;
}

/// The object at a pose: its vertices and edge normals in the pusher frame.
struct Placed {
  double cos_t, sin_t;
  Vector2d origin;
  Vector2d centre;  ///< mean of the vertices
  std::array<Vector2d, kMaxSimulatedVertices> v;
  std::array<Vector2d, kMaxSimulatedVertices> outward;  ///< of edge v[i] -> v[i + 1]

  Vector2d VectorToPusher(const Vector2d& w) const { return {cos_t * w.x() - sin_t * w.y(), sin_t * w.x() + cos_t * w.y()}; }
  Vector2d VectorToObject(const Vector2d& w) const { return {cos_t * w.x() + sin_t * w.y(), -sin_t * w.x() + cos_t * w.y()}; }
  Vector2d ToObject(const Vector2d& p) const { return VectorToObject(p - origin); }
};

/// The object at `pose`, given cos_t = cos(pose.theta) and sin_t = sin(pose.theta).
Placed Place(const Body& body, const SimulatedPose& pose, double cos_t, double sin_t) {
  Placed placed;
  placed.cos_t = cos_t;
  placed.sin_t = sin_t;
  placed.origin = Vector2d(pose.x, pose.y);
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
      const Vector2d edge = placed.v[static_cast<std::size_t>((i + 1) % body.n)] - placed.v[k];
      placed.outward[k] = Vector2d(edge.y(), -edge.x()).normalized();
    }
  }
  return placed;
}

Placed Place(const Body& body, const SimulatedPose& pose) {
  return Place(body, pose, std::cos(pose.theta), std::sin(pose.theta));
}

/// A feature pair (object vertex vs pusher segment, or pusher segment end vs object edge).
struct Feature {
  int key;          ///< identifies the pair across steps
  int part;
  double gap;       ///< signed distance between the rounded shapes along `normal`
  Vector2d normal;  ///< unit, from the pusher into the object, pusher frame
  Vector2d core;    ///< the pair's point on the object's core polygon, pusher frame
};

int FeatureKey(int part, int kind, int index, int end) {
  return ((part * 2 + kind) * kMaxSimulatedVertices + index) * 2 + end;
}

/// Whether the unit direction d lies in the normal cone of polygon vertex i (between the outward
/// normals of its two edges), widened by kConeSlack radians so that a face within the contact
/// tolerance of flush still touches at both ends.
bool InVertexNormalCone(const Body& body, const Placed& placed, int i, const Vector2d& d) {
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

/// A lower bound on the gap of every feature pair between the object and `part`: the
/// separation of their projections on the part's normal and direction (on x and y for a point
/// part), less the roundings. Where it is positive the cores are disjoint, so no pair of the
/// part penetrates and each pair's gap is at least the distance between the cores.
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
  void Collect(const Body& body, const Placed& placed, std::span<const PartData> parts, double tolerance) {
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
};

/// How deep the object's core polygon and a part's core segment overlap (separating-axis
/// depth); <= 0 when they are disjoint. Polygons only (n >= 3).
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

/// The contacts at a pose: feature pairs within the tolerance, at most two per part.
struct ContactSet {
  std::array<Feature, kMaxSimulatedContacts> contacts;
  int count = 0;
  bool touches_palm = false;
};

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

/// The contacts as the solver sees them (object frame, r from the COF).
int ToSolverContacts(const Body& body, const Placed& placed, const ContactSet& set,
                     std::array<SolverContact, kMaxSimulatedContacts>& out) {
  const Vector2d v_p = placed.VectorToObject(Vector2d(0, 1));
  for (int i = 0; i < set.count; ++i) {
    const Feature& f = set.contacts[static_cast<std::size_t>(i)];
    const Vector2d r = placed.ToObject(f.core - body.radius * f.normal) - body.cof;
    out[static_cast<std::size_t>(i)] = MakeSolverContact(r, placed.VectorToObject(f.normal), v_p);
  }
  return set.count;
}

/// A mode assignment for `set` taken from the modes of the contacts with the same keys in a
/// previous solve; new contacts get their preferred mode (SolveModes).
std::uint32_t WarmAssignment(const ContactSet& set, std::span<const SolverContact> solver_contacts,
                             const ContactSet& previous, std::uint32_t previous_assignment) {
  std::uint32_t assignment = 0;
  for (int i = 0; i < set.count; ++i) {
    std::uint32_t mode = solver_contacts[static_cast<std::size_t>(i)].vn <= 0 ? kSeparate : kStick;
    for (int j = 0; j < previous.count; ++j) {
      if (previous.contacts[static_cast<std::size_t>(j)].key == set.contacts[static_cast<std::size_t>(i)].key) {
        mode = ModeAt(previous_assignment, j);
        break;
      }
    }
    assignment |= mode << (2 * i);
  }
  return assignment;
}

/// The contacts at a step's midpoint that continue the step's own contacts `start`: for every
/// part touching at the start, as many as it has there (pairs with start's keys first, then the
/// closest; the pair may change when a contact slides over a corner), and none from other parts
/// (a contact that arrives during the step must not act early). std::nullopt when a part that
/// touched at the start has no contact at the midpoint.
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

// ---------------------------------------------------------------------------------------------
// Motion.

/// The pose after push travel ds under the constant twist v (about the COF, object frame): the
/// exact SE(2) exponential in the world, then the pusher's displacement (0, ds) taken off.
/// c, s are cos and sin of pose.theta; *c_end, *s_end receive those of the result's theta.
SimulatedPose Advance(const Body& body, const SimulatedPose& pose, double c, double s, const Twist& v, double ds,
                      double* c_end, double* s_end) {
  const double phi = v.z() * ds;
  double sinc, cosc;  // sin(phi) / phi and (1 - cos(phi)) / phi
  if (std::abs(phi) < 1e-4) {
    sinc = 1 - phi * phi / 6;
    cosc = phi / 2 - phi * phi * phi / 24;
  } else {
    sinc = std::sin(phi) / phi;
    cosc = (1 - std::cos(phi)) / phi;
  }
  const Vector2d step_body(ds * (sinc * v.x() - cosc * v.y()), ds * (cosc * v.x() + sinc * v.y()));
  const Vector2d cof_p = Vector2d(pose.x, pose.y) + Vector2d(c * body.cof.x() - s * body.cof.y(), s * body.cof.x() + c * body.cof.y()) +
                         Vector2d(c * step_body.x() - s * step_body.y(), s * step_body.x() + c * step_body.y() - ds);
  const double theta = pose.theta + phi, c1 = std::cos(theta), s1 = std::sin(theta);
  *c_end = c1;
  *s_end = s1;
  return {pose.travel + ds, cof_p.x() - (c1 * body.cof.x() - s1 * body.cof.y()),
          cof_p.y() - (s1 * body.cof.x() + c1 * body.cof.y()), theta};
}

/// Push travel of the free motion (0, -1) until the object touches a part it approaches, by
/// conservative advancement on each part's distance (convex along a translation, so a part whose
/// distance is not decreasing is never touched again); +infinity when it approaches none. Stops
/// early once past `limit`.
double FreeTravelToContact(const Body& body, std::span<const PartData> parts, SimulatedPose pose, double tolerance,
                           double limit) {
  // Newton steps from the convex side converge quadratically for a transverse approach, so the
  // first contact is found to rounding error.
  const double touch = std::min(1e-12, tolerance);
  std::uint64_t excluded = 0;
  std::array<double, kMaxParts> gap, rate;
  rate.fill(0);
  double travel = 0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    gap.fill(kInfinity);
    const Placed placed = Place(body, {0, pose.x, pose.y - travel, pose.theta});
    ForEachFeature(body, placed, parts, [&](const Feature& f) {
      const auto j = static_cast<std::size_t>(f.part);
      if (excluded >> j & 1u) return;
      const double r = -f.normal.y();  // d gap / d travel under (0, -1)
      if (f.gap < gap[j] - 1e-12) {
        gap[j] = f.gap;
        rate[j] = r;
      } else if (f.gap <= gap[j] + 1e-12) {
        gap[j] = std::min(gap[j], f.gap);
        rate[j] = std::min(rate[j], r);
      }
    });
    double advance = kInfinity;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if ((excluded >> j & 1u) || gap[j] == kInfinity) continue;
      if (rate[j] >= kRecedingRate) {
        excluded |= std::uint64_t{1} << j;
        continue;
      }
      if (gap[j] <= touch) return travel;
      advance = std::min(advance, gap[j] / -rate[j]);
    }
    if (advance == kInfinity) return kInfinity;
    travel += advance;
    if (travel > limit) return travel;
  }
  return travel;
}

/// The largest step (<= ds) before a feature pair that is not in contact would close to half the
/// tolerance, to first order under the twist v.
///
/// With `arrival_step` > 0 (adaptive steps) the pair arrives instead where fixed steps of that
/// length would first find it in contact on average, arrival_step / 2 of travel inside the
/// tolerance (but at most half of it): a slowly closing gap then enters contact at the same
/// travel whatever the step.
///
/// The pairs of a part `features` left out are added to it where that part could arrive
/// within ds (its gap bound over a bound on the speed of the object's points).
double EventLimitedStep(const Body& body, const Placed& placed, std::span<const PartData> parts, FeatureList* features,
                        const Twist& v, double tolerance, double ds, double arrival_step = 0) {
  auto limit = [&](const Feature& f) {
    if (f.gap <= tolerance) return;
    const Vector2d r = placed.ToObject(f.core) - body.cof;
    const Vector2d velocity = placed.VectorToPusher(PointVelocity(v, r)) - Vector2d(0, 1);
    const double closing = -f.normal.dot(velocity);
    if (!(closing > 0)) return;
    const double target = arrival_step > 0 ? tolerance - std::min(tolerance / 2, closing * arrival_step / 2) : tolerance / 2;
    ds = std::min(ds, (f.gap - target) / closing);
  };
  for (const Feature& f : features->features) limit(f);
  const double speed = v.head<2>().norm() + std::abs(v.z()) * body.bounding_radius + 1;
  for (std::size_t c = 0; c < features->culled.size();) {
    const auto [j, bound] = features->culled[c];
    if ((bound - tolerance) / speed >= ds) {
      ++c;
      continue;
    }
    ForEachPartFeature(body, placed, parts[static_cast<std::size_t>(j)], j, [&](const Feature& f) {
      limit(f);
      features->features.push_back(f);
    });
    features->culled.erase(features->culled.begin() + static_cast<std::ptrdiff_t>(c));
  }
  return ds;
}

/// The step (<= ds) at which, interpolating linearly between the step's start and `end`, the
/// first feature pair that was not in contact at the start and penetrates at the end would have
/// arrived as in EventLimitedStep; ds if there is none (see also the halving below).
double ArrivalLimitedStep(const FeatureList& start, const FeatureList& end, double tolerance, double ds,
                          double arrival_step) {
  double limited = ds;
  for (const Feature& f : end.features) {
    if (!(f.gap < 0)) continue;
    bool seen = false;
    for (const Feature& g : start.features) {
      if (g.key != f.key) continue;
      if (g.gap > tolerance) {
        const double closing = (g.gap - f.gap) / ds;
        const double target = tolerance - std::min(tolerance / 2, closing * arrival_step / 2);
        limited = std::min(limited, (g.gap - target) / closing);
      }
      seen = true;
      break;
    }
    // A pair that had no feature at the start (a face turning flush) and penetrates deeper
    // than the tolerance: halve the step.
    if (!seen && f.gap < -tolerance) limited = std::min(limited, ds / 2);
  }
  return limited;
}

/// Translates the object out of every penetrating feature pair along its normal
/// (Gauss-Seidel over the pairs); `features` are the pose's. Returns whether the pose moved.
bool ProjectOutPenetration(const FeatureList& features, SimulatedPose* pose) {
  std::array<Feature, kMaxRawContacts> deep;
  int count = 0;
  for (const Feature& f : features.features) {
    if (f.gap < 0 && count < kMaxRawContacts) deep[static_cast<std::size_t>(count++)] = f;
  }
  Vector2d shift = Vector2d::Zero();
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (int i = 0; i < count; ++i) {
      const Feature& f = deep[static_cast<std::size_t>(i)];
      const double g = f.gap + shift.dot(f.normal);
      if (g < 0) {
        shift -= g * f.normal;
        moved = true;
      }
    }
    if (!moved) break;
  }
  pose->x += shift.x();
  pose->y += shift.y();
  return shift.x() != 0 || shift.y() != 0;
}

bool InCaptureStrip(const Body& body, const Placed& placed, const PusherProfile& pusher, double tolerance) {
  double lo = kInfinity, hi = -kInfinity;
  for (int i = 0; i < body.n; ++i) {
    lo = std::min(lo, placed.v[static_cast<std::size_t>(i)].x());
    hi = std::max(hi, placed.v[static_cast<std::size_t>(i)].x());
  }
  return lo - body.radius >= pusher.capture_x_lo - tolerance && hi + body.radius <= pusher.capture_x_hi + tolerance;
}

void RequireFinite(const char* what, double value) {
  PUSHGRASP_REQUIRE(std::isfinite(value), std::string("SimulatePush: ") + what + " must be finite, got " + Show(value));
}

}  // namespace

// ---------------------------------------------------------------------------------------------

RoundedPolygon RoundedPolygon::Footprint(const ObjectShape& shape) {
  if (shape.kind() == ObjectShape::Kind::kCylinder) return {{Vec2::Zero()}, shape.radius()};
  const double a = shape.size_x() / 2, b = shape.size_y() / 2;
  return {{Vec2(-a, -b), Vec2(a, -b), Vec2(a, b), Vec2(-a, b)}, 0.0};
}

void RoundedPolygon::Validate() const {
  const std::size_t n = vertices.size();
  if (!(n == 1 || (n >= 3 && n <= static_cast<std::size_t>(kMaxSimulatedVertices)))) {
    throw std::invalid_argument("RoundedPolygon: needs 1 or 3.." + std::to_string(kMaxSimulatedVertices) +
                                " vertices, got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!vertices[i].allFinite()) {
      throw std::invalid_argument("RoundedPolygon: vertices[" + std::to_string(i) + "] must be finite, got " +
                                  Show(vertices[i]));
    }
  }
  if (!(std::isfinite(radius) && radius >= 0 && (n > 1 || radius > 0))) {
    throw std::invalid_argument("RoundedPolygon: radius must be finite and >= 0 (> 0 for a single vertex), got " +
                                Show(radius));
  }
  if (n == 1) return;
  double turning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d e0 = vertices[(i + 1) % n] - vertices[i], e1 = vertices[(i + 2) % n] - vertices[(i + 1) % n];
    if (!(Cross(e0, e1) > 0)) {
      throw std::invalid_argument("RoundedPolygon: vertices must form a strictly convex counter-clockwise polygon; "
                                  "the turn at vertices[" + std::to_string((i + 1) % n) + "] " +
                                  Show(vertices[(i + 1) % n]) + " is not a left turn");
    }
    turning += std::atan2(Cross(e0, e1), e0.dot(e1));
  }
  if (std::abs(turning - 2 * M_PI) > 1e-6) {
    throw std::invalid_argument("RoundedPolygon: vertices wind more than once (total turn " + Show(turning) + " rad)");
  }
}

bool RoundedPolygon::Contains(const Vec2& p_O) const {
  const std::size_t n = vertices.size();
  if (n == 1) return (p_O - vertices[0]).norm() <= radius;
  bool inside = true;
  double distance = kInfinity;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& p0 = vertices[i];
    const Vector2d edge = vertices[(i + 1) % n] - p0;
    inside = inside && Cross(edge, p_O - p0) >= 0;
    const double u = std::clamp((p_O - p0).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
    distance = std::min(distance, (p_O - p0 - u * edge).norm());
  }
  return inside || distance <= radius;
}

void PushParameters::Validate() const {
  if (!(std::isfinite(mu) && mu >= 0)) throw std::invalid_argument("PushParameters: mu must be finite and >= 0, got " + Show(mu));
  if (!(std::isfinite(c) && c > 0)) throw std::invalid_argument("PushParameters: c must be finite and > 0, got " + Show(c));
  if (!cof_offset.allFinite()) {
    throw std::invalid_argument("PushParameters: cof_offset must be finite, got " + Show(cof_offset));
  }
}

void SimulationOptions::Validate() const {
  if (!(std::isfinite(step) && step > 0)) throw std::invalid_argument("SimulationOptions: step must be finite and > 0, got " + Show(step));
  if (!(std::isfinite(contact_tolerance) && contact_tolerance > 0)) {
    throw std::invalid_argument("SimulationOptions: contact_tolerance must be finite and > 0, got " +
                                Show(contact_tolerance));
  }
  if (!(std::isfinite(max_travel) && max_travel >= 0)) {
    throw std::invalid_argument("SimulationOptions: max_travel must be finite and >= 0, got " + Show(max_travel));
  }
  if (!(std::isfinite(max_step) && (max_step == 0 || max_step >= step))) {
    throw std::invalid_argument("SimulationOptions: max_step must be 0 (fixed steps) or finite and >= step " +
                                Show(step) + ", got " + Show(max_step));
  }
  if (!(std::isfinite(step_error) && step_error > 0)) {
    throw std::invalid_argument("SimulationOptions: step_error must be finite and > 0, got " + Show(step_error));
  }
  if (!(max_travel_after_contact >= 0)) {
    throw std::invalid_argument("SimulationOptions: max_travel_after_contact must be >= 0, got " +
                                Show(max_travel_after_contact));
  }
}

std::string ToString(PushOutcome outcome) {
  switch (outcome) {
    case PushOutcome::kCaptured: return "captured";
    case PushOutcome::kEscaped: return "escaped";
    case PushOutcome::kJammed: return "jammed";
    case PushOutcome::kMaxTravel: return "max travel";
  }
  return "unknown";
}

std::optional<QuasiStaticSolution> SolveQuasiStaticTwist(std::span<const PointContact> contacts,
                                                         const Eigen::Vector2d& v_p, double mu,
                                                         const LimitSurface& ls) {
  if (contacts.size() > static_cast<std::size_t>(kMaxSimulatedContacts)) {
    throw std::invalid_argument("SolveQuasiStaticTwist: at most " + std::to_string(kMaxSimulatedContacts) +
                                " contacts, got " + std::to_string(contacts.size()));
  }
  if (!(std::isfinite(mu) && mu >= 0)) throw std::invalid_argument("SolveQuasiStaticTwist: mu must be finite and >= 0, got " + Show(mu));
  std::array<SolverContact, kMaxSimulatedContacts> solver_contacts;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    solver_contacts[i] = MakeSolverContact(contacts[i].r, contacts[i].n, v_p);
  }
  const auto solved = SolveModes(std::span(solver_contacts.data(), contacts.size()), mu, 1 / (ls.c() * ls.c()), std::nullopt);
  if (!solved) return std::nullopt;
  QuasiStaticSolution solution;
  solution.twist = solved->twist;
  solution.modes.fill(ContactMode::kSeparating);
  for (std::size_t i = 0; i < contacts.size(); ++i) solution.modes[i] = ToContactMode(ModeAt(solved->assignment, static_cast<int>(i)));
  return solution;
}

SimulationResult SimulatePush(const ObjectShape& shape, const SimulatedPose& start, const PusherProfile& pusher,
                              const PushParameters& params, const SimulationOptions& options) {
  return SimulatePush(RoundedPolygon::Footprint(shape), start, pusher, params, options);
}

SimulationResult SimulatePush(const RoundedPolygon& footprint, const SimulatedPose& start,
                              const PusherProfile& pusher, const PushParameters& params,
                              const SimulationOptions& options) {
  footprint.Validate();
  params.Validate();
  options.Validate();
  if (!footprint.Contains(params.cof_offset)) {
    throw std::invalid_argument("PushParameters: cof_offset " + Show(params.cof_offset) + " lies outside the footprint");
  }
  RequireFinite("start.travel", start.travel);
  RequireFinite("start.x", start.x);
  RequireFinite("start.y", start.y);
  RequireFinite("start.theta", start.theta);
  const Body body = MakeBody(footprint, params.cof_offset);
  const std::vector<PartData> parts = MakeParts(pusher);
  const double tolerance = options.contact_tolerance, inv_c2 = 1 / (params.c * params.c);

  {
    const Placed placed = Place(body, start);
    std::array<double, kMaxParts> gap;
    gap.fill(kInfinity);
    ForEachFeature(body, placed, parts, [&](const Feature& f) {
      gap[static_cast<std::size_t>(f.part)] = std::min(gap[static_cast<std::size_t>(f.part)], f.gap);
    });
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if (body.n >= 3) {
        const double depth = CoreOverlapDepth(body, placed, parts[j]);
        if (depth > 0) gap[j] = std::min(gap[j], -depth - body.radius - parts[j].radius);
      }
      if (gap[j] < -tolerance) {
        throw std::invalid_argument("SimulatePush: the start pose (" + Show(start.x) + ", " + Show(start.y) + ", " +
                                    Show(start.theta) + ") penetrates pusher.parts[" + std::to_string(j) + "] by " +
                                    Show(-gap[j]) + " m");
      }
    }
  }

  SimulationResult result;
  SimulatedPose pose = start;
  const double travel_end = start.travel + options.max_travel;
  auto record = [&] {
    if (options.record_trajectory) result.trajectory.push_back(pose);
  };
  auto finish = [&](PushOutcome outcome) {
    result.outcome = outcome;
    result.final_pose = pose;
    if (outcome == PushOutcome::kCaptured) result.capture_travel = pose.travel;
    if (options.record_trajectory && result.trajectory.back().travel != pose.travel) record();
    return result;
  };
  auto free_move = [&](double ds) {
    pose.y -= ds;
    pose.travel += ds;
  };
  // Free travel to the next contact; an outcome when there is none before travel_end.
  auto skip_free_travel = [&]() -> std::optional<PushOutcome> {
    const double free = FreeTravelToContact(body, parts, pose, tolerance, travel_end - pose.travel);
    if (free == kInfinity) return PushOutcome::kEscaped;
    if (pose.travel + free >= travel_end) {
      free_move(travel_end - pose.travel);
      pose.travel = travel_end;
      return PushOutcome::kMaxTravel;
    }
    free_move(free);
    record();
    return std::nullopt;
  };

  record();
  if (const auto outcome = skip_free_travel()) return finish(*outcome);
  result.first_contact_travel = pose.travel;

  ContactSet previous;
  std::uint32_t previous_assignment = 0;
  std::array<SolverContact, kMaxSimulatedContacts> solver_contacts;
  // The pose's placement and feature pairs, kept from the end of the previous step while the
  // pose has not changed since (its penetration projection did not move it).
  double cos_t = std::cos(pose.theta), sin_t = std::sin(pose.theta);
  Placed placed;
  FeatureList features, features_mid, features_end;
  Placed placed_end;
  features.Reserve(body, parts.size());
  features_mid.Reserve(body, parts.size());
  features_end.Reserve(body, parts.size());
  bool placed_current = false;
  const bool adaptive = options.max_step > options.step;
  const double radius2 = body.bounding_radius * body.bounding_radius;
  double h = options.step;  // the next step's length before limits
  struct {
    bool valid = false;  // a step in contact whose midpoint kept its contacts
    double ds = 0;
    Twist v = Twist::Zero(), v_mid = Twist::Zero();
  } last;
  auto place = [&] {
    placed = Place(body, pose, cos_t, sin_t);
    features.Collect(body, placed, parts, tolerance);
  };
  // Projects the (just placed) pose out of penetration; its placement stays valid unless it moved.
  auto project = [&] { placed_current = !ProjectOutPenetration(features, &pose); };
  while (true) {
    if (!placed_current) place();
    placed_current = false;
    const ContactSet contacts = FindContacts(body, features, parts, tolerance);
    if (contacts.count == 0) {
      previous.count = 0;
      last.valid = false;
      if (const auto outcome = skip_free_travel()) return finish(*outcome);
      continue;
    }
    const std::span<const SolverContact> step_contacts(solver_contacts.data(),
                                                       static_cast<std::size_t>(ToSolverContacts(body, placed, contacts, solver_contacts)));
    const auto solved = SolveModes(step_contacts, params.mu, inv_c2,
                                   WarmAssignment(contacts, step_contacts, previous, previous_assignment));
    if (!solved) return finish(PushOutcome::kJammed);
    previous = contacts;
    previous_assignment = solved->assignment;
    const Twist& v = solved->twist;

    if (solved->assignment == (1u << (2 * contacts.count)) - 1) {
      // Every contact separates: the object rests in the world until the pusher reaches it again.
      last.valid = false;
      const double free = FreeTravelToContact(body, parts, pose, tolerance, travel_end - pose.travel);
      if (free == kInfinity) return finish(PushOutcome::kEscaped);
      free_move(std::min(free > 0 ? free : options.step, travel_end - pose.travel));
      place();
      project();
      if (travel_end - pose.travel <= 1e-12 * (1 + std::abs(travel_end))) {
        pose.travel = travel_end;
        return finish(PushOutcome::kMaxTravel);
      }
      record();
      continue;
    }

    const Vector2d v_p = placed.VectorToObject(Vector2d(0, 1));
    if ((v.head<2>() - v_p).norm() <= kRigidTolerance && std::abs(v.z()) * body.bounding_radius <= kRigidTolerance) {
      // Moving rigidly with the pusher: nothing changes from here on.
      if (pusher.Captures() && contacts.touches_palm && InCaptureStrip(body, placed, pusher, tolerance)) {
        return finish(PushOutcome::kCaptured);
      }
      pose.travel = travel_end;
      return finish(PushOutcome::kMaxTravel);
    }
    if (travel_end - pose.travel <= 1e-12 * (1 + std::abs(travel_end))) {
      pose.travel = travel_end;
      return finish(PushOutcome::kMaxTravel);
    }

    if (pose.travel - result.first_contact_travel > options.max_travel_after_contact) return finish(PushOutcome::kMaxTravel);

    if (adaptive) {
      // The trapezoid rule over the previous step (its start twist and this one) against the
      // midpoint rule it took: both third-order locally, so their difference sizes its error.
      if (last.valid) {
        const Twist d = 0.5 * (last.v + v) - last.v_mid;
        const double error = last.ds * std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z() * radius2);
        const double grown = error == 0 ? 2 * h : std::min(2 * h, last.ds * 0.9 * std::cbrt(options.step_error / error));
        h = std::clamp(grown, options.step, options.max_step);
      } else {
        h = options.step;
      }
    }
    double ds = std::min(h, travel_end - pose.travel);
    if (std::abs(v.z()) * ds > kMaxTurnPerStep) ds = kMaxTurnPerStep / std::abs(v.z());
    ds = EventLimitedStep(body, placed, parts, &features, v, tolerance, ds, adaptive ? options.step : 0);
    // Midpoint rule: the twist re-solved half a step ahead with the step's own contacts drives
    // the whole step (the start's twist where the midpoint loses a contact). An adaptive step
    // longer than `step` is shortened and retried where the midpoint loses a contact, turns
    // too far, or ends past the arrival of a new contact.
    Twist v_mid = v;
    bool mid_solved = false, end_placed = false;
    double cos_end = 0, sin_end = 0;
    SimulatedPose end;
    for (int attempt = 0;; ++attempt) {
      double cos_mid, sin_mid;
      const SimulatedPose mid = Advance(body, pose, cos_t, sin_t, v, ds / 2, &cos_mid, &sin_mid);
      v_mid = v;
      mid_solved = false;
      const Placed placed_mid = Place(body, mid, cos_mid, sin_mid);
      features_mid.Collect(body, placed_mid, parts, tolerance);
      if (const auto contacts_mid = ContinuedContacts(FindContacts(body, features_mid, parts, tolerance), contacts)) {
        const std::span<const SolverContact> mid_contacts(
            solver_contacts.data(), static_cast<std::size_t>(ToSolverContacts(body, placed_mid, *contacts_mid, solver_contacts)));
        const auto solved_mid = SolveModes(mid_contacts, params.mu, inv_c2,
                                           WarmAssignment(*contacts_mid, mid_contacts, contacts, solved->assignment));
        if (solved_mid) {
          v_mid = solved_mid->twist;
          mid_solved = true;
        }
      }
      end = Advance(body, pose, cos_t, sin_t, v_mid, ds, &cos_end, &sin_end);
      end_placed = false;
      if (!adaptive || ds <= options.step || attempt == kMaxStepAttempts) break;
      double shorter = ds;
      if (!mid_solved) {
        shorter = options.step;
      } else if (std::max(std::abs(v.z()), std::abs(v_mid.z())) * ds > kConeSlack) {
        shorter = kConeSlack / std::max(std::abs(v.z()), std::abs(v_mid.z()));
      } else {
        placed_end = Place(body, end, cos_end, sin_end);
        features_end.Collect(body, placed_end, parts, tolerance);
        end_placed = true;
        shorter = ArrivalLimitedStep(features, features_end, tolerance, ds, options.step);
      }
      if (!(shorter < ds)) break;
      ds = shorter;
    }
    last = {mid_solved, ds, v, v_mid};
    pose = end;
    cos_t = cos_end;
    sin_t = sin_end;
    if (end_placed) {
      placed = placed_end;
      std::swap(features, features_end);
    } else {
      place();
    }
    project();
    ++result.steps;
    record();
  }
}

}  // namespace pushgrasp::mechanics
