#include "regions/mechanics/quasi_static_solver.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/errors/contract.hpp"
#include "regions/mechanics/format_internal.hpp"
#include "regions/mechanics/quasi_static_solver_internal.hpp"

namespace pushgrasp::mechanics {

namespace internal {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr int kMaxUnknowns = 2 * kMaxSimulatedContacts;
/// Relative tolerance of the mode solver's equalities and inequalities (pusher speed 1).
constexpr double kSolveTolerance = 1e-9;
/// A 2 x 2 system with |det| at least this times its largest entry squared is solved in closed
/// form (Cramer's rule); the decomposition handles the others and decides their rank.
constexpr double kWellConditioned = 1e-6;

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

using Generators = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxUnknowns>;
using KinematicRows = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor, kMaxUnknowns, 3>;
using SquareMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxUnknowns, kMaxUnknowns>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxUnknowns, 1>;

bool NonNegative(double x, double scale) { return x >= -kSolveTolerance * std::max(1.0, scale); }

/// Whether the 2 x 2 matrix a is so far from singular (|det| >= kWellConditioned times its
/// largest entry squared) that the decomposition's rank test (threshold 1e-10) certainly finds
/// rank 2.
bool WellConditioned2x2(const SquareMatrix& a) {
  const double scale = a.cwiseAbs().maxCoeff();
  return std::abs(a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)) >= kWellConditioned * scale * scale;
}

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

/// SolveMode for one touching contact (most calls), in fixed-size arithmetic: the same system,
/// the same solution and the same tests. Sticking: both cone edges against both kinematic rows;
/// sliding: the edge that opposes the slip against the normal row. std::nullopt where the system
/// is singular or nearly so (or the contact separates), for SolveMode's decomposition to decide.
std::optional<bool> SolveSingleContactMode(const SolverContact& c, std::uint32_t mode, double mu, double inv_c2,
                                           Twist* twist) {
  if (mode == kSeparate) return std::nullopt;
  const Vector3d inv_m(1, 1, inv_c2);
  std::array<double, 2> alpha{0, 0};
  Twist v;
  if (mode == kStick) {
    const Vector3d h0 = inv_m.cwiseProduct(c.jn + mu * c.jt), h1 = inv_m.cwiseProduct(c.jn - mu * c.jt);
    const double a00 = c.jn.dot(h0), a01 = c.jn.dot(h1), a10 = c.jt.dot(h0), a11 = c.jt.dot(h1);
    const double scale = std::max({std::abs(a00), std::abs(a01), std::abs(a10), std::abs(a11)});
    const double det = a00 * a11 - a01 * a10;
    if (!(std::abs(det) >= kWellConditioned * scale * scale)) return std::nullopt;
    alpha = {(c.vn * a11 - a01 * c.vt) / det, (a00 * c.vt - c.vn * a10) / det};
    const double residual = std::max(std::abs(a00 * alpha[0] + a01 * alpha[1] - c.vn),
                                     std::abs(a10 * alpha[0] + a11 * alpha[1] - c.vt));
    if (!(residual <= kSolveTolerance * std::max({1.0, std::abs(c.vn), std::abs(c.vt)}))) return false;
    v = h0 * alpha[0] + h1 * alpha[1];
  } else {
    const Vector3d h0 = inv_m.cwiseProduct(mode == kSlidePlus ? Vector3d(c.jn + mu * c.jt) : Vector3d(c.jn - mu * c.jt));
    const double a00 = c.jn.dot(h0);
    if (a00 == 0) return std::nullopt;
    alpha[0] = c.vn / a00;
    if (!(std::abs(a00 * alpha[0] - c.vn) <= kSolveTolerance * std::max(1.0, std::abs(c.vn)))) return false;
    v = h0 * alpha[0];
    const double u_t = c.jt.dot(v) - c.vt;  // sliding along -t under friction along +t
    if (mode == kSlidePlus ? !(u_t <= kSolveTolerance) : !(u_t >= -kSolveTolerance)) return false;
  }
  const double scale = std::max(std::abs(alpha[0]), std::abs(alpha[1]));
  if (!NonNegative(alpha[0], scale) || !NonNegative(alpha[1], scale)) return false;
  *twist = v;
  return true;
}

/// Solves one mode assignment. The forces are parameterised by the friction-cone edges
/// g = J_n +- mu J_t with coefficients alpha >= 0 (sticking: both edges; sliding: the edge that
/// opposes the slip; separating: none), so V = M^-1 G alpha and the kinematic rows (u_n = 0 for
/// touching contacts, u_t = 0 for sticking ones) give a square system in alpha. Returns true
/// and the twist when the system is consistent and every inequality holds.
bool SolveMode(std::span<const SolverContact> contacts, std::uint32_t assignment, double mu, double inv_c2,
               Twist* twist) {
  const int k = static_cast<int>(contacts.size());
  if (k == 1) {
    if (const std::optional<bool> solved = SolveSingleContactMode(contacts[0], ModeAt(assignment, 0), mu, inv_c2, twist)) {
      return *solved;
    }
  }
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
  } else if (m == 2 && WellConditioned2x2(a)) {
    // Two unknowns far from singular (two sliding contacts): Cramer's rule, the unique solution
    // the decomposition would give up to rounding.
    const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    alpha.resize(2);
    alpha << (b(0) * a(1, 1) - a(0, 1) * b(1)) / det, (a(0, 0) * b(1) - b(0) * a(1, 0)) / det;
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

}  // namespace

ContactMode ToContactMode(std::uint32_t code) {
  switch (code) {
    case kStick: return ContactMode::kSticking;
    case kSlidePlus: return ContactMode::kSlidingPlus;
    case kSlideMinus: return ContactMode::kSlidingMinus;
    default: return ContactMode::kSeparating;
  }
}

SolverContact MakeSolverContact(const Vector2d& r, const Vector2d& n, const Vector2d& v_p) {
  const Vector2d t(-n.y(), n.x());
  return {ContactWrench(r, n), ContactWrench(r, t), n.dot(v_p), t.dot(v_p)};
}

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

}  // namespace internal

std::optional<QuasiStaticSolution> SolveQuasiStaticTwist(std::span<const PointContact> contacts,
                                                         const Eigen::Vector2d& v_p, double mu,
                                                         const LimitSurface& ls) {
  using namespace internal;
  PUSHGRASP_REQUIRE(contacts.size() <= static_cast<std::size_t>(kMaxSimulatedContacts),
                    "SolveQuasiStaticTwist: at most " + std::to_string(kMaxSimulatedContacts) + " contacts, got " +
                        std::to_string(contacts.size()));
  PUSHGRASP_REQUIRE(std::isfinite(mu) && mu >= 0, "SolveQuasiStaticTwist: mu must be finite and >= 0, got " + Show(mu));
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

}  // namespace pushgrasp::mechanics
