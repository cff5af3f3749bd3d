#include "robot/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/errors/contract.hpp"
#include "robot/internal/text.hpp"

namespace pushgrasp::robot {

using internal::Printf;

namespace {

bool Positive(double v) { return std::isfinite(v) && v > 0; }

/// The 6-vector from the tool pose to the target: position error, then the rotation vector of
/// target * current^-1 (both in the base frame).
Eigen::Matrix<double, 6, 1> PoseError(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target) {
  Eigen::Matrix<double, 6, 1> e;
  const Eigen::AngleAxisd turn(target.linear() * current.linear().transpose());
  e << target.translation() - current.translation(), turn.angle() * turn.axis();
  return e;
}

Eigen::VectorXd Clamped(const KinematicChain& chain, const Eigen::VectorXd& q) {
  return q.cwiseMax(chain.Lower()).cwiseMin(chain.Upper());
}

}  // namespace

std::string ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kSucceeded:
      return "succeeded";
    case IkStatus::kNotConverged:
      return "not converged";
  }
  return "unknown";
}

std::string ToString(CartesianPathStatus status) {
  switch (status) {
    case CartesianPathStatus::kSucceeded:
      return "succeeded";
    case CartesianPathStatus::kNoIk:
      return "no IK";
    case CartesianPathStatus::kJointJump:
      return "joint jump";
    case CartesianPathStatus::kLeftTheSegment:
      return "left the segment";
  }
  return "unknown";
}

void IkOptions::Validate() const {
  PUSHGRASP_REQUIRE(Positive(position_tolerance), "ik: position_tolerance must be > 0");
  PUSHGRASP_REQUIRE(Positive(orientation_tolerance), "ik: orientation_tolerance must be > 0");
  PUSHGRASP_REQUIRE(max_iterations >= 1, "ik: max_iterations must be >= 1");
  PUSHGRASP_REQUIRE(restarts >= 0, "ik: restarts must be >= 0");
  PUSHGRASP_REQUIRE(Positive(damping), "ik: damping must be > 0");
  PUSHGRASP_REQUIRE(Positive(max_step), "ik: max_step must be > 0");
}

void CartesianPathOptions::Validate() const {
  PUSHGRASP_REQUIRE(Positive(waypoint_spacing), "cartesian path: waypoint_spacing must be > 0");
  PUSHGRASP_REQUIRE(Positive(tolerance), "cartesian path: tolerance must be > 0");
  PUSHGRASP_REQUIRE(Positive(max_joint_step), "cartesian path: max_joint_step must be > 0");
  PUSHGRASP_REQUIRE(checks_between >= 0, "cartesian path: checks_between must be >= 0");
  ik.Validate();
}

IkResult SolveIk(const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed_q,
                 const IkOptions& options) {
  options.Validate();
  PUSHGRASP_REQUIRE(seed_q.size() == chain.Dof(), "ik: the seed has " + std::to_string(seed_q.size()) + " values, the chain " +
                                            std::to_string(chain.Dof()) + " joints");
  std::mt19937_64 rng(options.seed);
  auto random_start = [&] {
    Eigen::VectorXd q(chain.Dof());
    for (int k = 0; k < chain.Dof(); ++k) {
      const double lo = std::isfinite(chain.Lower()[k]) ? chain.Lower()[k] : -M_PI;
      const double hi = std::isfinite(chain.Upper()[k]) ? chain.Upper()[k] : M_PI;
      q[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    return q;
  };
  IkResult best;
  double best_score = INFINITY;
  // Score in metres, a radian counted as 0.1 m (the hand's size), to keep the best try.
  auto score_of = [](const Eigen::Matrix<double, 6, 1>& e) { return e.head<3>().norm() + 0.1 * e.tail<3>().norm(); };
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    Eigen::VectorXd q = Clamped(chain, attempt == 0 ? seed_q : random_start());
    Eigen::Matrix<double, 6, 1> e = PoseError(chain.ToolPose(q), target);
    double lambda = options.damping;
    for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
      const double position = e.head<3>().norm(), orientation = e.tail<3>().norm();
      if (score_of(e) < best_score) {
        best_score = score_of(e);
        best.q = q;
        best.position_error = position;
        best.orientation_error = orientation;
      }
      if (position <= options.position_tolerance && orientation <= options.orientation_tolerance) {
        // This q, even if an earlier one scored lower (missing the orientation by little).
        best.q = q;
        best.position_error = position;
        best.orientation_error = orientation;
        best.attempts = attempt + 1;
        return best;
      }
      if (iteration == options.max_iterations) break;
      ++best.iterations;
      // Damped least squares; joints held at a limit that the step pushes further are taken out
      // of the Jacobian and the step solved again, so the others do the work (clamping alone
      // stalls there).
      Matrix6Xd j = chain.Jacobian(q);
      Eigen::VectorXd dq;
      for (int pass = 0; pass < 3; ++pass) {
        dq = j.transpose() * (j * j.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
        bool blocked = false;
        for (int k = 0; k < chain.Dof(); ++k) {
          const bool at_lower = q[k] <= chain.Lower()[k] && dq[k] < 0, at_upper = q[k] >= chain.Upper()[k] && dq[k] > 0;
          if ((at_lower || at_upper) && !j.col(k).isZero()) {
            j.col(k).setZero();
            blocked = true;
          }
        }
        if (!blocked) break;
      }
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > options.max_step) dq *= options.max_step / largest;
      const Eigen::VectorXd next = Clamped(chain, q + dq);
      const Eigen::Matrix<double, 6, 1> next_e = PoseError(chain.ToolPose(next), target);
      // Levenberg-Marquardt: keep a step that helps and trust the linearisation more; refuse
      // one that does not and damp harder.
      if (score_of(next_e) < score_of(e)) {
        q = next;
        e = next_e;
        lambda = std::max(lambda / 2, 1e-4);
      } else {
        lambda = std::min(lambda * 4, 10.0);
      }
    }
  }
  best.attempts = options.restarts + 1;
  best.Fail(IkStatus::kNotConverged,
            Printf("no configuration within %.3g mm and %.3g mrad of the target after %d attempts (%d iterations): "
                   "the closest is %.3g mm and %.3g mrad off",
                   1e3 * options.position_tolerance, 1e3 * options.orientation_tolerance, best.attempts,
                   best.iterations, 1e3 * best.position_error, 1e3 * best.orientation_error));
  return best;
}

CartesianPath StraightLinePath(const KinematicChain& chain, const Eigen::VectorXd& q_start, const Vec3& direction,
                               double distance, const CartesianPathOptions& options) {
  options.Validate();
  PUSHGRASP_REQUIRE(std::isfinite(distance) && distance >= 0, "cartesian path: distance must be finite and >= 0");
  PUSHGRASP_REQUIRE(direction.allFinite() && direction.norm() > 1e-12, "cartesian path: direction must be a non-zero vector");
  PUSHGRASP_REQUIRE(chain.WithinLimits(q_start), "cartesian path: q_start is outside the joint limits");
  const Vec3 u = direction.normalized();
  const Eigen::Isometry3d start = chain.ToolPose(q_start);
  CartesianPath path;
  path.waypoints.push_back(q_start);
  // How far a hand pose is from the segment and from the start orientation.
  auto deviation = [&](const Eigen::Isometry3d& pose) {
    const Vec3 offset = pose.translation() - start.translation();
    const double along = std::clamp(offset.dot(u), 0.0, distance);
    return std::make_pair((offset - along * u).norm(), Eigen::AngleAxisd(pose.linear() * start.linear().transpose()).angle());
  };
  const int segments = std::max(1, static_cast<int>(std::ceil(distance / options.waypoint_spacing - 1e-9)));
  for (int k = 1; k <= segments; ++k) {
    Eigen::Isometry3d target = start;
    target.translation() += distance * k / segments * u;
    const Eigen::VectorXd& previous = path.waypoints.back();
    const IkResult ik = SolveIk(chain, target, previous, options.ik);
    const std::string where = Printf("waypoint %d of %d (%.4g m along): ", k, segments, distance * k / segments);
    if (!ik.Succeeded()) {
      path.Fail(CartesianPathStatus::kNoIk, where + "no IK solution near the previous waypoint: " + ik.reason);
      return path;
    }
    Eigen::Index jumping = 0;
    const double jump = (ik.q - previous).cwiseAbs().maxCoeff(&jumping);
    if (jump > options.max_joint_step) {
      path.Fail(CartesianPathStatus::kJointJump,
                where + Printf("joint %s would move %.3g from the previous waypoint (at most %.3g)",
                               chain.JointNames()[static_cast<std::size_t>(jumping)].c_str(), jump,
                               options.max_joint_step));
      return path;
    }
    for (int c = 0; c <= options.checks_between + 1; ++c) {
      const double t = static_cast<double>(c) / (options.checks_between + 1);
      const auto [off, turn] = deviation(chain.ToolPose((1 - t) * previous + t * ik.q));
      path.max_deviation = std::max(path.max_deviation, off);
      path.max_turn = std::max(path.max_turn, turn);
      if (off > options.tolerance || turn > options.tolerance) {
        path.Fail(CartesianPathStatus::kLeftTheSegment,
                  where + Printf("the hand leaves the segment between waypoints: %.3g mm from it and turned by "
                                 "%.3g mrad at %.0f%% of the step (tolerance %.3g mm, %.3g mrad)",
                                 1e3 * off, 1e3 * turn, 100 * t, 1e3 * options.tolerance, 1e3 * options.tolerance));
        return path;
      }
    }
    path.waypoints.push_back(ik.q);
  }
  return path;
}

}  // namespace pushgrasp::robot
