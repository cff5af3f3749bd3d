// The quasi-static push simulator: step-size convergence (fixed and adaptive steps), the disk
// closed form, the point-contact model, line contacts and funnelling, capture, and input checks.

#include "regions/mechanics/push_simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

#include "geometry/errors/contract.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "support/hand.hpp"

namespace pushgrasp::mechanics {
namespace {

constexpr double kDeg = M_PI / 180;

HandGeometry TestHand() { return testing::BarrettLikeHand(); }

SimulationOptions WithStep(double step) {
  SimulationOptions options;
  options.step = step;
  return options;
}

/// Adaptive steps as the box capture tracer takes them (BoxCaptureOptions::simulation) at base
/// step h; the error target scales like the midpoint rule's local error, h^3.
SimulationOptions AdaptiveSteps(double h = 1e-4) {
  SimulationOptions options;
  options.step = h;
  options.max_step = 5e-3;
  options.step_error = 1e-8 * std::pow(h / 1e-4, 3);
  return options;
}

struct Case {
  const char* name;
  ObjectShape shape;
  SimulatedPose start;
  PushParameters params;
};

/// Pose differences between a run at step h and one at h / 2; returns the run at h.
SimulationResult ExpectStepConverged(const Case& c, const PusherProfile& pusher, PushOutcome expected) {
  const auto t0 = std::chrono::steady_clock::now();
  const SimulationResult coarse = SimulatePush(c.shape, c.start, pusher, c.params, WithStep(1e-4));
  const double microseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  const SimulationResult fine = SimulatePush(c.shape, c.start, pusher, c.params, WithStep(5e-5));
  const double dx = fine.final_pose.x - coarse.final_pose.x, dy = fine.final_pose.y - coarse.final_pose.y;
  const double dtheta = fine.final_pose.theta - coarse.final_pose.theta;
  const double dtravel = fine.final_pose.travel - coarse.final_pose.travel;
  std::printf("[ %s ] %s after %.4f m (%d steps, %.2f us/step): h vs h/2: |dp| = %.3g mm, dtheta = %.3g deg, "
              "dtravel = %.3g mm; final (%.4f, %.4f, %.2f deg)\n",
              c.name, ToString(coarse.outcome).c_str(), coarse.final_pose.travel, coarse.steps,
              microseconds / std::max(coarse.steps, 1),
              1e3 * std::hypot(dx, dy), dtheta / kDeg, 1e3 * dtravel, coarse.final_pose.x, coarse.final_pose.y,
              coarse.final_pose.theta / kDeg);
  EXPECT_EQ(coarse.outcome, expected) << c.name;
  EXPECT_EQ(fine.outcome, expected) << c.name;
  EXPECT_LT(std::hypot(dx, dy), 1e-4) << c.name;
  EXPECT_LT(std::abs(dtheta), 0.1 * kDeg) << c.name;
  EXPECT_GT(coarse.steps, 10) << c.name << ": the case should exercise contact";
  return coarse;
}

/// Pushes by the 0.16 m aperture that are captured after contact with the fingertip or the palm.
std::vector<Case> ConvergenceCases() {
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.2);
  const double c_can = LimitSurfaceC(can, PressureModel::kUniform), c_box = LimitSurfaceC(box, PressureModel::kUniform);
  // The can's centre is 0.035 m inside the right finger's axis: it first touches the fingertip
  // on the inner side, slides off it, and is carried to the palm.
  return {{"can on inner fingertip", can, {0, 0.045, 0.2, 0}, {0.4, c_can, {0, 0}}},
          {"box on palm at 20 deg", box, {0, 0.0, 0.15, 20 * kDeg}, {0.4, c_box, {0, 0}}},
          {"box on palm, COF off", box, {0, 0.01, 0.15, -25 * kDeg}, {0.6, c_box, {0.01, -0.005}}},
          {"box on fingertip", box, {0, 0.03, 0.2, 10 * kDeg}, {0.3, c_box, {0, 0}}}};
}

TEST(PushSimulatorConvergence, StepHalvingChangesFinalPoseLittle) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const std::vector<Case> cases = ConvergenceCases();
  const SimulationResult can_run = ExpectStepConverged(cases[0], hand, PushOutcome::kCaptured);
  // First contact with the fingertip circle (centre (0.08, 0.078), radius 0.012 + 0.033).
  EXPECT_NEAR(can_run.first_contact_travel, 0.2 - 0.078 - std::sqrt(0.045 * 0.045 - 0.035 * 0.035), 1e-11);
  // Captured against the finger's inner side, on the palm.
  EXPECT_NEAR(can_run.final_pose.x, 0.08 - 0.012 - 0.033, 2e-5);
  EXPECT_NEAR(can_run.final_pose.y, 0.033, 2e-5);
  for (std::size_t i = 1; i < cases.size(); ++i) ExpectStepConverged(cases[i], hand, PushOutcome::kCaptured);
}

TEST(PushSimulatorAdaptive, ConvergesAndAgreesWithFixedStepsInFarFewerSteps) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  for (const Case& c : ConvergenceCases()) {
    const SimulationResult fixed = SimulatePush(c.shape, c.start, hand, c.params, WithStep(1e-4));
    const SimulationResult fine = SimulatePush(c.shape, c.start, hand, c.params, WithStep(5e-5));
    const auto t0 = std::chrono::steady_clock::now();
    const SimulationResult adaptive = SimulatePush(c.shape, c.start, hand, c.params, AdaptiveSteps());
    const double microseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    const SimulationResult half = SimulatePush(c.shape, c.start, hand, c.params, AdaptiveSteps(5e-5));
    auto distance = [](const SimulationResult& a, const SimulationResult& b) {
      return std::hypot(a.final_pose.x - b.final_pose.x, a.final_pose.y - b.final_pose.y);
    };
    std::printf("[ %s ] adaptive: %d steps (fixed 0.1 mm: %d), %.2f us/step; vs h/2: |dp| = %.3g mm, dtravel = %.3g mm; "
                "vs fixed 0.05 mm: |dp| = %.3g mm, dtheta = %.3g deg, dtravel = %.3g mm\n",
                c.name, adaptive.steps, fixed.steps, microseconds / std::max(adaptive.steps, 1), 1e3 * distance(adaptive, half),
                1e3 * (half.final_pose.travel - adaptive.final_pose.travel), 1e3 * distance(adaptive, fine),
                (fine.final_pose.theta - adaptive.final_pose.theta) / kDeg, 1e3 * (fine.final_pose.travel - adaptive.final_pose.travel));
    EXPECT_EQ(adaptive.outcome, PushOutcome::kCaptured) << c.name;
    EXPECT_EQ(half.outcome, PushOutcome::kCaptured) << c.name;
    // h against h/2 (the error target scaled with it).
    EXPECT_LT(distance(adaptive, half), 1e-4) << c.name;
    EXPECT_LT(std::abs(adaptive.final_pose.theta - half.final_pose.theta), 0.1 * kDeg) << c.name;
    EXPECT_LT(std::abs(adaptive.final_pose.travel - half.final_pose.travel), 1e-4) << c.name;
    // Against fixed steps. The box on the fingertip turns slowly past an unstable balance on the
    // palm for 0.2 m, which stretches small differences in its turn into 0.17 mm of travel.
    EXPECT_LT(distance(adaptive, fine), 1e-4) << c.name;
    EXPECT_LT(std::abs(adaptive.final_pose.theta - fine.final_pose.theta), 0.1 * kDeg) << c.name;
    EXPECT_LT(std::abs(adaptive.final_pose.travel - fine.final_pose.travel), 2e-4) << c.name;
    EXPECT_LT(4 * adaptive.steps, fixed.steps) << c.name;
  }
}

TEST(PushSimulatorAdaptive, CaptureTravelsMatchFixedStepsOverRandomBoxPushes) {
  // What box capture tracing needs: capture travels (T = start height - capture travel) that
  // agree with fixed 0.1 mm steps, over starts in front of the hand at every parameter extreme.
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.2);
  const std::vector<PushParameters> extremes = PushParameterRanges::Defaults(box).Extremes();
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> differences;
  int mismatches = 0, runs = 0;
  long fixed_steps = 0, adaptive_steps = 0;
  for (const double aperture : {0.16, 0.24}) {
    const PusherProfile hand = TestHand().PushGraspProfile(aperture);
    for (int i = 0; i < 40; ++i) {
      const SimulatedPose start{0, (unit(rng) - 0.5) * 0.14, 0.16, (unit(rng) - 0.5) * M_PI};
      for (const PushParameters& params : extremes) {
        SimulationOptions fixed_options = WithStep(1e-4), adaptive_options = AdaptiveSteps();
        for (SimulationOptions* o : {&fixed_options, &adaptive_options}) {
          o->record_trajectory = false;
          o->max_travel = 0.46;
          o->max_travel_after_contact = 0.3;
        }
        const SimulationResult fixed = SimulatePush(box, start, hand, params, fixed_options);
        const SimulationResult adaptive = SimulatePush(box, start, hand, params, adaptive_options);
        ++runs;
        fixed_steps += fixed.steps;
        adaptive_steps += adaptive.steps;
        const bool both = fixed.outcome == PushOutcome::kCaptured && adaptive.outcome == PushOutcome::kCaptured;
        if (both) {
          differences.push_back(std::abs(adaptive.capture_travel - fixed.capture_travel));
        } else if ((fixed.outcome == PushOutcome::kCaptured) != (adaptive.outcome == PushOutcome::kCaptured)) {
          ++mismatches;
        }
      }
    }
  }
  ASSERT_GT(differences.size(), 200u);
  std::sort(differences.begin(), differences.end());
  double mean = 0;
  for (const double d : differences) mean += d / static_cast<double>(differences.size());
  const double p95 = differences[differences.size() * 95 / 100];
  std::printf("[ adaptive vs fixed ] %d runs, %zu captured by both: |dtravel| mean %.4f mm, 95%% %.4f mm, max %.4f mm; "
              "%d outcome mismatches; %.1fx fewer steps\n",
              runs, differences.size(), 1e3 * mean, 1e3 * p95, 1e3 * differences.back(), mismatches,
              static_cast<double>(fixed_steps) / static_cast<double>(adaptive_steps));
  EXPECT_LT(mean, 2e-5);
  EXPECT_LT(p95, 5e-5);
  EXPECT_LE(mismatches, runs / 100);
  EXPECT_GT(fixed_steps, 4 * adaptive_steps);
}

TEST(PushSimulatorOptions, TravelAfterContactIsCapped) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const std::vector<Case> cases = ConvergenceCases();
  const Case& slow = cases[3];  // captured 0.3 m after first contact
  SimulationOptions capped;
  capped.max_travel_after_contact = 0.1;
  const SimulationResult stopped = SimulatePush(slow.shape, slow.start, hand, slow.params, capped);
  EXPECT_EQ(stopped.outcome, PushOutcome::kMaxTravel);
  EXPECT_GT(stopped.final_pose.travel - stopped.first_contact_travel, 0.1);
  EXPECT_LE(stopped.final_pose.travel - stopped.first_contact_travel, 0.1 + capped.step);
  // A push captured within the cap is not changed by it.
  const Case& quick = cases[1];
  const SimulationResult free_run = SimulatePush(quick.shape, quick.start, hand, quick.params);
  const SimulationResult capped_run = SimulatePush(quick.shape, quick.start, hand, quick.params, capped);
  ASSERT_EQ(free_run.outcome, PushOutcome::kCaptured);
  EXPECT_EQ(capped_run.outcome, PushOutcome::kCaptured);
  EXPECT_EQ(capped_run.capture_travel, free_run.capture_travel);
  EXPECT_EQ(capped_run.steps, free_run.steps);
}

/// The push travel at which the disk's contact angle alpha = atan2(x, y) (about the circle
/// pusher at the origin) first reaches pi/2, interpolated linearly between trajectory poses.
double TravelAtSlideOff(const SimulationResult& result) {
  for (std::size_t i = 1; i < result.trajectory.size(); ++i) {
    const SimulatedPose& p0 = result.trajectory[i - 1];
    const SimulatedPose& p1 = result.trajectory[i];
    const double a0 = std::atan2(std::abs(p0.x), p0.y), a1 = std::atan2(std::abs(p1.x), p1.y);
    if (a0 < M_PI / 2 && a1 >= M_PI / 2) return p0.travel + (M_PI / 2 - a0) / (a1 - a0) * (p1.travel - p0.travel);
  }
  return INFINITY;
}

TEST(PushSimulatorDisk, SlideOffTravelMatchesClosedForm) {
  const double radius = 0.033, pusher_radius = 0.01, lever = radius + pusher_radius;
  const ObjectShape can = ObjectShape::Cylinder(radius, 0.12);
  const PusherProfile pusher = PusherProfile::Circle(pusher_radius);
  double worst = 0;
  for (const double c : {radius, 2 * radius / 3}) {
    for (const double mu : {0.0, 0.25, 0.6}) {
      for (const double alpha0 : {0.25, 0.6, 1.0, -0.8}) {
        const DiskPush disk{radius, pusher_radius, mu, c};
        const SimulationResult result =
            SimulatePush(can, {0, lever * std::sin(alpha0), 0.1, 0.3}, pusher, {mu, c, {0, 0}});
        ASSERT_EQ(result.outcome, PushOutcome::kEscaped) << "mu " << mu << " c " << c << " alpha0 " << alpha0;
        // Free travel is exact: the first contact is where the centres are `lever` apart.
        EXPECT_NEAR(result.first_contact_travel, 0.1 - lever * std::cos(alpha0), 1e-11);
        const double simulated = TravelAtSlideOff(result) - result.first_contact_travel;
        const double expected = disk.TravelToSlideOff(alpha0);
        worst = std::max(worst, std::abs(simulated - expected));
        EXPECT_NEAR(simulated, expected, 2e-4) << "mu " << mu << " c " << c << " alpha0 " << alpha0;
        // The escape is declared within a step of the slide-off.
        EXPECT_NEAR(result.final_pose.travel - result.first_contact_travel, expected, 2e-4);
      }
    }
  }
  std::printf("[ disk closed form ] worst |simulated - TravelToSlideOff| = %.3g mm\n", 1e3 * worst);
}

TEST(PushSimulatorSolver, SingleContactAgreesWithPointPushResponse) {
  const Eigen::Vector2d v_p(0, 1);
  int sticking = 0, sliding = 0, separating = 0;
  for (const double c : {0.02, 0.05}) {
    for (const double mu : {0.0, 0.2, 0.8}) {
      for (const double angle : {-1.3, -0.7, -0.2, 0.0, 0.35, 0.9, 1.4, 2.0}) {
        for (const Eigen::Vector2d& r : {Eigen::Vector2d(0.0, -0.03), Eigen::Vector2d(0.02, -0.03), Eigen::Vector2d(-0.05, -0.01)}) {
          const PointContact contact{r, Eigen::Vector2d(std::sin(angle), std::cos(angle))};
          const LimitSurface ls(c);
          const PushResponse expected = PointPushResponse(contact, v_p, mu, ls);
          const auto solved = SolveQuasiStaticTwist(std::span(&contact, 1), v_p, mu, ls);
          ASSERT_TRUE(solved.has_value());
          EXPECT_EQ(solved->modes[0], expected.mode) << "c " << c << " mu " << mu << " angle " << angle;
          EXPECT_LT((solved->twist - expected.twist).norm(), 1e-9)
              << "c " << c << " mu " << mu << " angle " << angle << ": " << solved->twist.transpose() << " vs "
              << expected.twist.transpose();
          sticking += expected.mode == ContactMode::kSticking;
          sliding += expected.mode == ContactMode::kSlidingPlus || expected.mode == ContactMode::kSlidingMinus;
          separating += expected.mode == ContactMode::kSeparating;
        }
      }
    }
  }
  // Every branch is exercised.
  EXPECT_GT(sticking, 10);
  EXPECT_GT(sliding, 10);
  EXPECT_GT(separating, 5);
}

TEST(PushSimulatorSolver, SingleContactSolutionsSatisfyTheContactConditions) {
  // With one contact the force is recoverable from the twist (M V), so the complementarity and
  // Coulomb conditions can be checked independently, also where a small c, a long lever and a
  // large mu turn a friction-cone edge's contact velocity away from the pusher (v_e . n < 0),
  // where PointPushResponse's sliding answer would need a pulling force.
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> unit(0, 1);
  int turned_edges = 0;
  for (int i = 0; i < 20000; ++i) {
    const double c = 0.001 + 0.06 * unit(rng), mu = 1.5 * unit(rng), angle = (unit(rng) - 0.5) * 2 * M_PI;
    const PointContact contact{{(unit(rng) - 0.5) * 0.2, (unit(rng) - 0.5) * 0.2}, {std::cos(angle), std::sin(angle)}};
    const LimitSurface ls(c);
    const Eigen::Vector2d v_p(0, 1), t(-contact.n.y(), contact.n.x());
    const MotionCone cone = ComputeMotionCone(contact, mu, ls);
    turned_edges += cone.velocity_plus.dot(contact.n) < 0 || cone.velocity_minus.dot(contact.n) < 0;
    const auto solved = SolveQuasiStaticTwist(std::span(&contact, 1), v_p, mu, ls);
    ASSERT_TRUE(solved.has_value()) << i;
    const Wrench w = ls.WrenchFor(solved->twist);
    const Eigen::Vector2d f(w.x(), w.y()), u = PointVelocity(solved->twist, contact.r) - v_p;
    const double f_n = f.dot(contact.n), f_t = f.dot(t), u_n = u.dot(contact.n), u_t = u.dot(t);
    const double scale = 1 + f.norm();
    EXPECT_NEAR(w.z(), contact.r.x() * f.y() - contact.r.y() * f.x(), 1e-9 * scale) << i << ": not a contact force";
    EXPECT_GE(f_n, -1e-9 * scale) << i;
    EXPECT_LE(std::abs(f_t), mu * f_n + 1e-9 * scale) << i;
    EXPECT_GE(u_n, -1e-9) << i;
    EXPECT_LE(std::abs(u_n * f_n), 1e-9 * scale) << i;
    if (std::abs(u_t) > 1e-7) {
      EXPECT_NEAR(f_t, -mu * f_n * (u_t > 0 ? 1 : -1), 1e-9 * scale) << i << ": slip not opposed";
    }
  }
  EXPECT_GT(turned_edges, 200);
}

TEST(PushSimulatorLineContact, FlatFaceOnThePalmTranslatesWithIt) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.2);
  const double c = LimitSurfaceC(box, PressureModel::kUniform);
  for (const Vec2& cof : {Vec2(0, 0), Vec2(0.03, 0.02), Vec2(-0.045, -0.01)}) {
    // The face y = -0.03 is flush with the palm after 0.05 of free travel; the two ends carry the
    // push whatever the COF between them, so the box translates and is captured at once.
    const SimulationResult result = SimulatePush(box, {0, 0.01, 0.08, 0}, hand, {0.3, c, cof});
    EXPECT_EQ(result.outcome, PushOutcome::kCaptured) << cof.transpose();
    EXPECT_NEAR(result.capture_travel, 0.05, 1e-12);
    EXPECT_EQ(result.steps, 0);
    EXPECT_EQ(result.final_pose.theta, 0.0);
    EXPECT_NEAR(result.final_pose.x, 0.01, 1e-15);
  }
  // The same line contact through the solver: both ends stick, the twist is the palm's velocity.
  const std::array<PointContact, 2> ends{PointContact{{-0.08, -0.03}, {0, 1}}, PointContact{{0.02, -0.03}, {0, 1}}};
  const auto solved = SolveQuasiStaticTwist(ends, Eigen::Vector2d(0, 1), 0.3, LimitSurface(c));
  ASSERT_TRUE(solved.has_value());
  EXPECT_EQ(solved->modes[0], ContactMode::kSticking);
  EXPECT_EQ(solved->modes[1], ContactMode::kSticking);
  EXPECT_LT((solved->twist - Twist(0, 1, 0)).norm(), 1e-12);
  // With the COF outside the two ends the box pivots about the nearer end instead (MECHANICS 5).
  const std::array<PointContact, 2> one_side{PointContact{{0.02, -0.03}, {0, 1}}, PointContact{{0.08, -0.03}, {0, 1}}};
  const auto pivot = SolveQuasiStaticTwist(one_side, Eigen::Vector2d(0, 1), 0.3, LimitSurface(c));
  ASSERT_TRUE(pivot.has_value());
  EXPECT_EQ(pivot->modes[1], ContactMode::kSeparating);
  EXPECT_GT(std::abs(pivot->twist.z()), 1.0);
}

TEST(PushSimulatorLineContact, TiltedBoxFunnelsFlushAndIsCaptured) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.2);
  const double c = LimitSurfaceC(box, PressureModel::kUniform);
  for (const double theta0 : {15 * kDeg, -30 * kDeg, 60 * kDeg}) {
    const SimulationResult result = SimulatePush(box, {0, 0.005, 0.2, theta0}, hand, {0.5, c, {0, 0}});
    ASSERT_EQ(result.outcome, PushOutcome::kCaptured) << theta0 / kDeg;
    // It turned to the nearer face: flush to within the contact tolerance over the face length.
    const double face = std::abs(theta0) < 45 * kDeg ? 0 : M_PI / 2 * (theta0 > 0 ? 1 : -1);
    EXPECT_NEAR(result.final_pose.theta, face, 0.05 * kDeg) << theta0 / kDeg;
    EXPECT_GT(result.steps, 50) << "the box must have rotated in contact";
    EXPECT_GT(result.capture_travel, result.first_contact_travel);
    // At capture its lowest point lies on the palm.
    const double half_height = std::abs(face) > 0 ? 0.05 : 0.03;
    EXPECT_NEAR(result.final_pose.y, half_height, 3e-5) << theta0 / kDeg;
  }
}

TEST(PushSimulatorCapture, DiskOnTheAxisIsCapturedAtTheGap) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const PushParameters params{0.4, LimitSurfaceC(can, PressureModel::kUniform), {0, 0}};
  const SimulationResult result = SimulatePush(can, {0, 0, 0.2, 0.7}, hand, params);
  EXPECT_EQ(result.outcome, PushOutcome::kCaptured);
  EXPECT_NEAR(result.capture_travel, 0.2 - 0.033, 1e-12);
  EXPECT_NEAR(result.first_contact_travel, 0.2 - 0.033, 1e-12);
  EXPECT_EQ(result.final_pose.x, 0.0);
  EXPECT_EQ(result.final_pose.theta, 0.7);
  // Translation invariance (MECHANICS 6): starting 0.05 further away costs exactly 0.05 more.
  const SimulationResult farther = SimulatePush(can, {0, 0, 0.25, 0.7}, hand, params);
  EXPECT_NEAR(farther.capture_travel - result.capture_travel, 0.05, 1e-12);
  // The same outside the fingers' reach: never touched, it escapes.
  const SimulationResult missed = SimulatePush(can, {0, 0.25, 0.2, 0}, hand, params);
  EXPECT_EQ(missed.outcome, PushOutcome::kEscaped);
  EXPECT_EQ(missed.first_contact_travel, INFINITY);
}

TEST(PushSimulatorCapture, OuterFingertipAndTooWideBoxAreNotCaptured) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const PushParameters can_params{0.4, LimitSurfaceC(can, PressureModel::kUniform), {0, 0}};
  // Centre 0.02 outside the right finger's axis: the can slides off the fingertip outwards.
  const SimulationResult outer = SimulatePush(can, {0, 0.10, 0.2, 0}, hand, can_params);
  EXPECT_NE(outer.outcome, PushOutcome::kCaptured) << ToString(outer.outcome);
  EXPECT_GT(outer.final_pose.x, 0.08 + 0.012 + 0.033 - 1e-4);
  EXPECT_EQ(outer.capture_travel, INFINITY);
  // A box wider than the fingers' gap rests on both fingertips and is pushed along.
  const ObjectShape wide = ObjectShape::Box(0.20, 0.06, 0.2);
  const SimulationResult rests =
      SimulatePush(wide, {0, 0, 0.2, 0}, hand, {0.4, LimitSurfaceC(wide, PressureModel::kUniform), {0, 0}});
  EXPECT_EQ(rests.outcome, PushOutcome::kMaxTravel);
  EXPECT_NEAR(rests.final_pose.y, 0.09 + 0.03, 1e-9);
  EXPECT_EQ(rests.final_pose.travel, 0.5);
  // Just longer than the gap between the fingers' inner sides (0.23 vs 0.216): pushed off
  // centre it turns and wedges diagonally between the fingers, never reaching the palm.
  const PusherProfile widest = TestHand().PushGraspProfile(0.24);
  const ObjectShape long_box = ObjectShape::Box(0.23, 0.04, 0.2);
  const SimulationResult wedged = SimulatePush(long_box, {0, 0.03, 0.2, 5 * kDeg}, widest,
                                               {0.4, LimitSurfaceC(long_box, PressureModel::kUniform), {0, 0}});
  EXPECT_EQ(wedged.outcome, PushOutcome::kMaxTravel) << ToString(wedged.outcome);
  EXPECT_GT(wedged.final_pose.theta, 20 * kDeg);
  EXPECT_GT(wedged.final_pose.y, 0.05);
}

TEST(PushSimulatorPolygon, HexagonFunnelsFlushAndLabellingDoesNotMatter) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  RoundedPolygon hexagon;
  for (int i = 0; i < 6; ++i) hexagon.vertices.emplace_back(0.04 * std::cos(i * M_PI / 3), 0.04 * std::sin(i * M_PI / 3));
  const PushParameters params{0.5, 0.02, {0.003, 0.002}};
  const SimulationResult result = SimulatePush(hexagon, {0, 0.01, 0.2, 12 * kDeg}, hand, params);
  ASSERT_EQ(result.outcome, PushOutcome::kCaptured);
  // A face on the palm: theta is a multiple of 60 degrees (faces have normals at 30 + 60 k).
  EXPECT_NEAR(std::remainder(result.final_pose.theta, M_PI / 3), 0, 0.05 * kDeg);
  EXPECT_NEAR(result.final_pose.y, 0.04 * std::cos(M_PI / 6), 3e-5);
  // The same hexagon listed from another vertex is the same object.
  RoundedPolygon relabelled = hexagon;
  std::rotate(relabelled.vertices.begin(), relabelled.vertices.begin() + 2, relabelled.vertices.end());
  const SimulationResult same = SimulatePush(relabelled, {0, 0.01, 0.2, 12 * kDeg}, hand, params);
  EXPECT_EQ(same.outcome, result.outcome);
  EXPECT_NEAR(same.capture_travel, result.capture_travel, 1e-9);
  EXPECT_NEAR(same.final_pose.x, result.final_pose.x, 1e-9);
  EXPECT_NEAR(same.final_pose.theta, result.final_pose.theta, 1e-9);
}

TEST(PushSimulatorSymmetry, MirroredStartGivesMirroredEnd) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape box = ObjectShape::Box(0.10, 0.06, 0.2);
  const PushParameters params{0.4, LimitSurfaceC(box, PressureModel::kUniform), {0, 0}};
  const SimulationResult right = SimulatePush(box, {0, 0.03, 0.2, 10 * kDeg}, hand, params);
  const SimulationResult left = SimulatePush(box, {0, -0.03, 0.2, -10 * kDeg}, hand, params);
  EXPECT_EQ(right.outcome, left.outcome);
  EXPECT_NEAR(right.final_pose.travel, left.final_pose.travel, 1e-9);
  EXPECT_NEAR(right.final_pose.x, -left.final_pose.x, 1e-9);
  EXPECT_NEAR(right.final_pose.y, left.final_pose.y, 1e-9);
  EXPECT_NEAR(right.final_pose.theta, -left.final_pose.theta, 1e-9);
}

TEST(PushSimulatorInputs, BadParametersThrow) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape can = ObjectShape::Cylinder(0.033, 0.12);
  const SimulatedPose start{0, 0, 0.2, 0};
  const PushParameters good{0.4, 0.022, {0, 0}};
  auto throws_naming = [&](const std::string& field, auto&& call) {
    try {
      call();
      ADD_FAILURE() << "no exception for " << field;
    } catch (const ContractViolation& e) {
      // The message alone: what() also quotes the condition, which names the field anyway.
      EXPECT_NE(e.message().find(field), std::string::npos) << e.what();
    }
  };
  throws_naming("mu", [&] { SimulatePush(can, start, hand, {-0.1, 0.022, {0, 0}}); });
  throws_naming("mu", [&] { SimulatePush(can, start, hand, {NAN, 0.022, {0, 0}}); });
  throws_naming("c", [&] { SimulatePush(can, start, hand, {0.4, 0.0, {0, 0}}); });
  throws_naming("cof_offset", [&] { SimulatePush(can, start, hand, {0.4, 0.022, {0.05, 0}}); });
  throws_naming("cof_offset", [&] { SimulatePush(can, start, hand, {0.4, 0.022, {INFINITY, 0}}); });
  SimulationOptions bad;
  bad.step = 0;
  throws_naming("step", [&] { SimulatePush(can, start, hand, good, bad); });
  bad = {};
  bad.contact_tolerance = -1e-5;
  throws_naming("contact_tolerance", [&] { SimulatePush(can, start, hand, good, bad); });
  bad = {};
  bad.max_travel = NAN;
  throws_naming("max_travel", [&] { SimulatePush(can, start, hand, good, bad); });
  bad = {};
  bad.max_step = bad.step / 2;
  throws_naming("max_step", [&] { SimulatePush(can, start, hand, good, bad); });
  bad = AdaptiveSteps();
  bad.step_error = 0;
  throws_naming("step_error", [&] { SimulatePush(can, start, hand, good, bad); });
  bad = {};
  bad.max_travel_after_contact = -0.1;
  throws_naming("max_travel_after_contact", [&] { SimulatePush(can, start, hand, good, bad); });
  throws_naming("start.x", [&] { SimulatePush(can, {0, NAN, 0.2, 0}, hand, good); });
  throws_naming("penetrates", [&] { SimulatePush(can, {0, 0, 0.02, 0}, hand, good); });
  throws_naming("penetrates", [&] {
    SimulatePush(ObjectShape::Box(0.1, 0.06, 0.1), {0, 0, 0.0, 0}, hand, good);
  });
  throws_naming("parts", [&] { SimulatePush(can, start, PusherProfile{}, good); });
  throws_naming("RoundedPolygon", [&] {
    SimulatePush(RoundedPolygon{{Vec2(0, 0), Vec2(0, 0.1), Vec2(0.1, 0)}, 0}, start, hand, good);  // clockwise
  });
  const std::array<PointContact, kMaxSimulatedContacts + 1> many{};
  throws_naming("contacts", [&] { SolveQuasiStaticTwist(many, Eigen::Vector2d(0, 1), 0.3, LimitSurface(0.02)); });
}

TEST(StartPenetration, DiskDepthIsItsOverlapWithTheNearestCapsule) {
  // Oracle: a disk of radius R overlaps a capsule of radius r by R + r - (the distance from its
  // centre to the capsule's axis); the first part (in order) overlapped beyond the tolerance is
  // reported.
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const double radius = 0.033, tolerance = 2e-5;
  const RoundedPolygon can = RoundedPolygon::Footprint(ObjectShape::Cylinder(radius, 0.12));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-0.15, 0.15), y(-0.05, 0.12);
  int penetrating = 0, clear = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(x(rng), y(rng));
    std::optional<PartPenetration> expected;
    for (std::size_t j = 0; j < hand.parts.size() && !expected; ++j) {
      const RoundedSegment& s = hand.parts[j];
      const Vec2 ab = s.b - s.a;
      const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double depth = radius + s.radius - (p - (s.a + t * ab)).norm();
      if (depth > tolerance) expected = PartPenetration{j, depth};
    }
    const std::optional<PartPenetration> got = StartPenetration(can, {0, p.x(), p.y(), 0.3}, hand, tolerance);
    ASSERT_EQ(got.has_value(), expected.has_value()) << p.transpose();
    if (!got) {
      ++clear;
      continue;
    }
    ++penetrating;
    EXPECT_EQ(got->part, expected->part) << p.transpose();
    EXPECT_NEAR(got->depth, expected->depth, 1e-12) << p.transpose();
  }
  EXPECT_GT(penetrating, 200);
  EXPECT_GT(clear, 200);
}

TEST(StartPenetration, IsWhatSimulatePushRefuses) {
  const PusherProfile hand = TestHand().PushGraspProfile(0.16);
  const ObjectShape box = ObjectShape::Box(0.1, 0.06, 0.1);
  const RoundedPolygon footprint = RoundedPolygon::Footprint(box);
  const PushParameters params{0.4, 0.03, {0, 0}};
  // The box's corner 0.02 m behind the palm line at yaw 0.5: half its diagonal projection.
  const SimulatedPose start{0, 0, 0.02, 0.5};
  const std::optional<PartPenetration> penetration = StartPenetration(footprint, start, hand, 2e-5);
  ASSERT_TRUE(penetration.has_value());
  EXPECT_EQ(penetration->part, 0u);  // the palm
  EXPECT_NEAR(penetration->depth, 0.05 * std::sin(0.5) + 0.03 * std::cos(0.5) - 0.02, 1e-12);
  try {
    SimulatePush(box, start, hand, params);
    ADD_FAILURE() << "SimulatePush took a penetrating start";
  } catch (const ContractViolation& e) {
    EXPECT_NE(e.message().find("penetrates pusher.parts[0]"), std::string::npos) << e.message();
  }
  // Touching within the tolerance is clear.
  EXPECT_FALSE(StartPenetration(footprint, {0, 0, 0.03 + 1e-5, 0}, hand, 2e-5).has_value());
  EXPECT_TRUE(StartPenetration(footprint, {0, 0, 0.03 - 3e-5, 0}, hand, 2e-5).has_value());
}

}  // namespace
}  // namespace pushgrasp::mechanics
