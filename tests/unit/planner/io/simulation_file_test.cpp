#include "planner/io/simulation_file.hpp"
#include "support/diagnostics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace pushgrasp::planner {
namespace {

namespace fs = std::filesystem;
using mechanics::ObjectShape;
using mechanics::PressureModel;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

/// The name the base text is parsed under: in data/simulations, so that its relative hand path
/// finds data/hands/barrett.yaml (the file itself need not exist).
std::string BaseName() { return (DataDir() / "simulations/test.yaml").string(); }

/// A valid simulation (data/simulations/can_fingertip.yaml without comments); the bad-input
/// cases below edit it. Lines and columns in the expectations refer to it.
constexpr const char* kBase =
    "object:\n"                                   // 1
    "  type: cylinder\n"                          // 2: value at column 9
    "  dimensions: [0.12, 0.033]\n"               // 3: '[' at 15, 0.12 at 16, 0.033 at 22
    "  pose: {position: [0.06, 0.13], yaw: 0}\n"  // 4: '{' at 9, '[' at 20, yaw's 0 at 39
    "pusher:\n"                                   // 5
    "  type: hand\n"                              // 6: value at 9
    "  hand: ../hands/barrett.yaml\n"             // 7: value at 9
    "  aperture: 0.16\n"                          // 8: value at 13
    "motion:\n"                                   // 9
    "  start: [0, 0]\n"                           // 10: '[' at 10
    "  direction: [0, 1]\n"                       // 11: '[' at 14
    "  distance: 0.2\n"                           // 12: value at 13
    "physics:\n"                                  // 13
    "  mu: 0.5\n"                                 // 14: value at 7
    "  pressure: uniform\n";                      // 15: value at 13

/// kBase with the single occurrence of `from` replaced by `to`.
using testing::Joined;

std::string Edited(const std::string& from, const std::string& to, const std::string& base = kBase) {
  return testing::EditedOnce(base, from, to, "simulation");
}

/// The diagnostics ParseSimulation reports for `text` (empty if it loads).
std::vector<Diagnostic> Problems(const std::string& text) {
  return testing::DiagnosticsOf([&] { ParseSimulation(text, BaseName()); });
}


/// One expected diagnostic in the base file: line, column, message.
struct Expected {
  int line;
  int column;
  std::string message;
};

void ExpectProblems(const std::string& text, const std::vector<Expected>& expected) {
  const std::vector<Diagnostic> problems = Problems(text);
  ASSERT_EQ(problems.size(), expected.size()) << Joined(problems);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(problems[i].file, BaseName());
    EXPECT_EQ(problems[i].line, expected[i].line) << problems[i].ToString();
    EXPECT_EQ(problems[i].column, expected[i].column) << problems[i].ToString();
    EXPECT_EQ(problems[i].message, expected[i].message);
  }
}

TEST(ParseSimulation, BaseLoads) {
  const Simulation s = ParseSimulation(kBase, BaseName());
  EXPECT_EQ(s.file, BaseName());
  EXPECT_EQ(s.shape.kind(), ObjectShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(s.shape.radius(), 0.033);
  EXPECT_DOUBLE_EQ(s.shape.height(), 0.12);
  EXPECT_DOUBLE_EQ(s.X_WO.x, 0.06);
  EXPECT_DOUBLE_EQ(s.X_WO.y, 0.13);
  EXPECT_EQ(s.X_WO.theta, 0.0);
  ASSERT_EQ(s.pusher_kind, Simulation::PusherKind::kHand);
  EXPECT_EQ(s.hand_file, (DataDir() / "hands/barrett.yaml").lexically_normal().string());
  ASSERT_TRUE(s.hand.has_value());
  EXPECT_EQ(s.hand->name, "barrett_like");
  EXPECT_DOUBLE_EQ(s.aperture, 0.16);
  ASSERT_EQ(s.pusher.parts.size(), 3u);  // palm and two fingers
  EXPECT_TRUE(s.pusher.Captures());
  EXPECT_DOUBLE_EQ(s.pusher.capture_x_hi, 0.08 - 0.012);
  EXPECT_EQ(s.direction, geometry::Vec2(0, 1));
  EXPECT_DOUBLE_EQ(s.distance, 0.2);
  EXPECT_DOUBLE_EQ(s.mu, 0.5);
  EXPECT_EQ(s.pressure, PressureModel::kUniform);
  EXPECT_DOUBLE_EQ(s.c, 2 * 0.033 / 3);
  EXPECT_EQ(s.cof_offset, geometry::Vec2::Zero());
  const mechanics::SimulationOptions defaults;
  EXPECT_EQ(s.options.step, defaults.step);
  EXPECT_EQ(s.options.contact_tolerance, defaults.contact_tolerance);
  EXPECT_DOUBLE_EQ(s.options.max_travel, 0.2);
  // Pushing along world +y: the pusher frame is the world frame moved to the start.
  const Pose2WP X_WP = s.X_WP();
  EXPECT_NEAR(X_WP.theta, 0.0, 1e-15);
  EXPECT_NEAR(s.X_PO().x, 0.06, 1e-15);
  EXPECT_NEAR(s.X_PO().y, 0.13, 1e-15);
}

TEST(ParseSimulation, DirectionAsYawOrVector) {
  const Simulation vector = ParseSimulation(Edited("[0, 1]", "[0, 2.5]"), BaseName());
  const Simulation yaw = ParseSimulation(Edited("[0, 1]", "1.5707963267948966"), BaseName());
  EXPECT_NEAR((vector.direction - geometry::Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((yaw.direction - geometry::Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(yaw.X_WP().theta, 0.0, 1e-15);
  // Along world +x, the pusher frame's +y is world +x: theta = -pi/2.
  const Simulation along_x = ParseSimulation(
      Edited("[0, 1]", "0", Edited("[0.06, 0.13]", "[0.13, -0.06]")), BaseName());
  EXPECT_NEAR(along_x.X_WP().theta, -M_PI / 2, 1e-15);
  EXPECT_NEAR(along_x.X_PO().x, 0.06, 1e-12);
  EXPECT_NEAR(along_x.X_PO().y, 0.13, 1e-12);
  EXPECT_NEAR(along_x.X_PO().theta, M_PI / 2, 1e-12);
}

TEST(ParseSimulation, PressureModelsAndC) {
  EXPECT_DOUBLE_EQ(ParseSimulation(Edited("uniform", "rim"), BaseName()).c, 0.033);
  const Simulation point = ParseSimulation(Edited("uniform", "point"), BaseName());
  EXPECT_EQ(point.pressure, PressureModel::kPoint);
  EXPECT_DOUBLE_EQ(point.c, kPointPressureCFraction * 0.033);
  const Simulation given = ParseSimulation(Edited("pressure: uniform", "c: 0.02"), BaseName());
  EXPECT_FALSE(given.pressure.has_value());
  EXPECT_DOUBLE_EQ(given.c, 0.02);
  const Simulation box = ParseSimulation(
      Edited("uniform", "point", Edited("type: cylinder", "type: box", Edited("[0.12, 0.033]", "[0.1, 0.06, 0.2]"))),
      BaseName());
  EXPECT_DOUBLE_EQ(box.c, kPointPressureCFraction * std::hypot(0.05, 0.03));
  const Simulation offset =
      ParseSimulation(Edited("pressure: uniform", "pressure: uniform\n  cof_offset: [0.01, -0.02]"), BaseName());
  EXPECT_EQ(offset.cof_offset, geometry::Vec2(0.01, -0.02));
}

TEST(ParseSimulation, CirclePusherAndOptions) {
  const std::string circle = Edited("  type: hand\n  hand: ../hands/barrett.yaml\n  aperture: 0.16\n",
                                    "  type: circle\n  radius: 0.01\n");
  const Simulation s =
      ParseSimulation(circle + "options:\n  step: 2.0e-4\n  contact_tolerance: 1.0e-5\n", BaseName());
  EXPECT_EQ(s.pusher_kind, Simulation::PusherKind::kCircle);
  EXPECT_DOUBLE_EQ(s.pusher_radius, 0.01);
  EXPECT_FALSE(s.hand.has_value());
  ASSERT_EQ(s.pusher.parts.size(), 1u);
  EXPECT_DOUBLE_EQ(s.pusher.parts[0].radius, 0.01);
  EXPECT_FALSE(s.pusher.Captures());
  EXPECT_DOUBLE_EQ(s.options.step, 2e-4);
  EXPECT_DOUBLE_EQ(s.options.contact_tolerance, 1e-5);
}

TEST(ParseSimulation, AbsoluteHandPath) {
  const std::string hand = (DataDir() / "hands/barrett.yaml").string();
  const Simulation s = ParseSimulation(Edited("../hands/barrett.yaml", hand), "elsewhere/sim.yaml");
  EXPECT_EQ(s.hand->name, "barrett_like");
}

TEST(LoadSimulation, DataFiles) {
  const Simulation can = LoadSimulation((DataDir() / "simulations/can_fingertip.yaml").string());
  EXPECT_EQ(can.shape.kind(), ObjectShape::Kind::kCylinder);
  EXPECT_EQ(can.pusher_kind, Simulation::PusherKind::kHand);
  EXPECT_DOUBLE_EQ(can.aperture, 0.16);

  const Simulation box = LoadSimulation((DataDir() / "simulations/box_palm.yaml").string());
  EXPECT_EQ(box.shape.kind(), ObjectShape::Kind::kBox);
  EXPECT_DOUBLE_EQ(box.shape.size_x(), 0.10);
  EXPECT_DOUBLE_EQ(box.shape.size_y(), 0.06);
  EXPECT_NEAR(box.direction.x(), std::sqrt(3.0) / 2, 1e-10);
  EXPECT_NEAR(box.direction.y(), 0.5, 1e-10);
  // Frames: X_WP * X_PO = X_WO, and X_PO by hand: the offset (0.14, 0.08) from the start turned
  // by +pi/3 (the inverse of the pusher frame's -pi/3).
  const Pose2WP X_WP = box.X_WP();
  const Pose2PO X_PO = box.X_PO();
  EXPECT_NEAR(X_WP.theta, -M_PI / 3, 1e-10);
  const geometry::Pose2WO back = X_WP * X_PO;
  EXPECT_NEAR(back.x, box.X_WO.x, 1e-15);
  EXPECT_NEAR(back.y, box.X_WO.y, 1e-15);
  EXPECT_NEAR(back.theta, box.X_WO.theta, 1e-15);
  const double c = 0.5, s = std::sqrt(3.0) / 2;
  EXPECT_NEAR(X_PO.x, c * 0.14 - s * 0.08, 1e-10);
  EXPECT_NEAR(X_PO.y, s * 0.14 + c * 0.08, 1e-10);
  EXPECT_NEAR(X_PO.theta, -0.7 + M_PI / 3, 1e-10);
}

TEST(LoadSimulation, UnreadableFile) {
  const std::string missing = (DataDir() / "simulations/no_such_simulation.yaml").string();
  try {
    LoadSimulation(missing);
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].ToString(),
              missing + ": error: cannot open the simulation file: No such file or directory");
  }
}

TEST(ParseSimulation, SizesAndTypes) {
  ExpectProblems(Edited("[0.12, 0.033]", "[0.12, -0.033]"),
                 {{3, 22, "object.dimensions[1]: radius must be > 0, got -0.033"}});
  ExpectProblems(Edited("[0.12, 0.033]", "[0.12]"),
                 {{3, 15, "object.dimensions: a cylinder needs 2 dimensions [height, radius], got 1"}});
  ExpectProblems(Edited("type: cylinder", "type: sphere"),
                 {{2, 9, "object.type: unknown type 'sphere' (allowed: box, cylinder)"}});
  ExpectProblems(Edited("distance: 0.2", "distance: 0"), {{12, 13, "motion.distance: must be > 0, got 0"}});
  ExpectProblems(Edited("distance: 0.2", "distance: far"),
                 {{12, 13, "motion.distance: expected a number, got 'far'"}});
  ExpectProblems(Edited("mu: 0.5", "mu: -0.1"), {{14, 7, "physics.mu: must be >= 0, got -0.1"}});
  ExpectProblems(Edited("[0, 0]", "[0, 0, 0]"), {{10, 10, "motion.start: expected [x, y], got 3 numbers"}});
  ExpectProblems(Edited("yaw: 0", "yaw: .inf"), {{4, 39, "object.pose.yaw: expected a finite number, got '.inf'"}});
  ExpectProblems(Edited("[0, 1]", "[0, 0]"),
                 {{11, 14, "motion.direction: the direction vector must be non-zero (and finite), got [0, 0]"}});
  ExpectProblems(Edited("[0, 1]", "north"),
                 {{11, 14, "motion.direction: expected a yaw (rad) or a vector [dx, dy], got 'north'"}});
  const std::string circle = Edited("  type: hand\n  hand: ../hands/barrett.yaml\n  aperture: 0.16\n",
                                    "  type: circle\n  radius: 0\n");
  ExpectProblems(circle, {{7, 11, "pusher.radius: must be > 0, got 0"}});
}

TEST(ParseSimulation, UnknownMisspeltAndDuplicateFields) {
  ExpectProblems(Edited("aperture: 0.16", "aperure: 0.16"),
                 {{6, 3, "pusher: missing field 'aperture'"},
                  {8, 3, "pusher: unknown field 'aperure' (did you mean 'aperture'?)"}});
  ExpectProblems(Edited("  mu: 0.5\n", "  mu: 0.5\n  mu: 0.6\n"),
                 {{15, 3, "physics: duplicate field 'mu' (first given at line 14)"}});
  ExpectProblems(std::string(kBase) + "colour: red\n",
                 {{16, 1, "unknown field 'colour' (allowed fields: object, pusher, motion, physics, options)"}});
  ExpectProblems(std::string(kBase) + "options: {stepp: 1.0e-4}\n",
                 {{16, 11, "options: unknown field 'stepp' (did you mean 'step'?)"}});
  ExpectProblems(Edited("yaw: 0", "orientation: [0, 0, 0, 1]"),
                 {{4, 34, "object.pose: unknown field 'orientation' (allowed fields: position, yaw)"}});
  ExpectProblems(Edited("aperture: 0.16", "aperture: 0.16\n  radius: 0.01"),
                 {{9, 3, "pusher: a hand pusher has no 'radius' (its fields: type, hand, aperture)"}});
  ExpectProblems(Edited("physics:\n  mu: 0.5\n  pressure: uniform\n", ""), {{1, 1, "missing field 'physics'"}});
}

TEST(ParseSimulation, PusherTypesAndPressureModels) {
  ExpectProblems(Edited("type: hand", "type: paddle"),
                 {{6, 9, "pusher.type: unknown pusher type 'paddle' (allowed: circle, hand)"}});
  ExpectProblems(Edited("pressure: uniform", "pressure: soft"),
                 {{15, 13, "physics.pressure: unknown pressure model 'soft' (allowed: uniform, rim, point)"}});
  ExpectProblems(Edited("pressure: uniform", "pressure: uniform\n  c: 0.02"),
                 {{16, 3, "physics: give either 'pressure' or 'c', not both"}});
  ExpectProblems(Edited("  pressure: uniform\n", ""),
                 {{14, 3, "physics: missing field 'pressure' (uniform, rim or point) or 'c' (metres)"}});
  ExpectProblems(Edited("pressure: uniform", "c: -0.02"), {{15, 6, "physics.c: must be > 0, got -0.02"}});
  ExpectProblems(Edited("pressure: uniform", "pressure: uniform\n  cof_offset: [0.05, 0]"),
                 {{16, 15,
                   "physics.cof_offset: the centre of friction must lie in the footprint (cylinder r=0.033 h=0.12 m), "
                   "got [0.05, 0]"}});
}

TEST(ParseSimulation, ApertureLimits) {
  ExpectProblems(Edited("aperture: 0.16", "aperture: 0.3"),
                 {{8, 13,
                   "pusher.aperture: hand 'barrett_like' cannot take this aperture: it must be in (2 finger_radius, "
                   "palm_width - 2 finger_radius] = (0.024, 0.256], got 0.3"}});
  ExpectProblems(Edited("aperture: 0.16", "aperture: 0.02"),
                 {{8, 13,
                   "pusher.aperture: hand 'barrett_like' cannot take this aperture: it must be in (2 finger_radius, "
                   "palm_width - 2 finger_radius] = (0.024, 0.256], got 0.02"}});
  // The can: radius 0.033 against 0.08/2 - 0.012 = 0.028; the box's 6 cm side against 0.056.
  ExpectProblems(Edited("aperture: 0.16", "aperture: 0.08"),
                 {{8, 13,
                   "pusher.aperture: the cylinder (radius 0.033) does not fit between the fingers: needs radius < "
                   "aperture/2 - finger_radius = 0.028, got aperture 0.08"}});
  ExpectProblems(
      Edited("aperture: 0.16", "aperture: 0.08",
             Edited("type: cylinder", "type: box", Edited("[0.12, 0.033]", "[0.1, 0.06, 0.2]"))),
      {{8, 13,
        "pusher.aperture: the box's smaller side (0.06) does not fit between the fingers: needs side < aperture - 2 "
        "finger_radius = 0.056, got aperture 0.08"}});
  // The limit is strict: at aperture 0.09 the gap's half is exactly the radius.
  ExpectProblems(Edited("aperture: 0.16", "aperture: 0.09"),
                 {{8, 13,
                   "pusher.aperture: the cylinder (radius 0.033) does not fit between the fingers: needs radius < "
                   "aperture/2 - finger_radius = 0.033, got aperture 0.09"}});
  EXPECT_NO_THROW(ParseSimulation(Edited("aperture: 0.16", "aperture: 0.0905"), BaseName()));
}

TEST(ParseSimulation, HandFileProblemsComeWithTheHandsDiagnostics) {
  const std::vector<Diagnostic> missing = Problems(Edited("barrett.yaml", "none.yaml"));
  const std::string path = (DataDir() / "hands/none.yaml").lexically_normal().string();
  ASSERT_EQ(missing.size(), 2u) << Joined(missing);
  EXPECT_EQ(missing[0].line, 7);
  EXPECT_EQ(missing[0].column, 9);
  EXPECT_EQ(missing[0].message,
            "pusher.hand: cannot load the hand file '" + path + "' (its diagnostics follow this file's)");
  EXPECT_EQ(missing[1].ToString(), path + ": error: cannot open the hand file: No such file or directory");

  // The hand's diagnostics come after every diagnostic of the simulation file, even later ones.
  const std::vector<Diagnostic> both = Problems(Edited("barrett.yaml", "none.yaml", Edited("mu: 0.5", "mu: -1")));
  ASSERT_EQ(both.size(), 3u) << Joined(both);
  EXPECT_EQ(both[1].message, "physics.mu: must be >= 0, got -1");
  EXPECT_EQ(both[2].file, path);

  ExpectProblems(Edited("hand: ../hands/barrett.yaml", "hand: [a, b]"),
                 {{7, 9, "pusher.hand: expected a non-empty name, got a sequence"}});
}

TEST(ParseSimulation, StartPosePenetratingThePusher) {
  // The right finger's axis is x = 0.08, y in [0, 0.078]; the can (r 0.033) at (0.09, 0.05)
  // overlaps it by 0.012 + 0.033 - 0.01 = 0.035.
  ExpectProblems(Edited("[0.06, 0.13]", "[0.09, 0.05]"),
                 {{4, 9,
                   "object.pose: at the start the object penetrates the pusher's right finger by 0.035 m (object at "
                   "(0.09, 0.05, 0) in the pusher frame); move it or the motion's start"}});
  // Behind the palm line (the palm has no thickness): the box's corner crosses it.
  const std::string box = Edited("type: cylinder", "type: box", Edited("[0.12, 0.033]", "[0.1, 0.06, 0.2]"));
  ExpectProblems(Edited("[0.06, 0.13], yaw: 0", "[0.0, 0.02], yaw: 0.5", box),
                 {{4, 9,
                   "object.pose: at the start the object penetrates the pusher's palm by 0.0302988 m (object at (0, "
                   "0.02, 0.5) in the pusher frame); move it or the motion's start"}});
  // Touching (within the contact tolerance) is fine: the can resting against the palm.
  EXPECT_NO_THROW(ParseSimulation(Edited("[0.06, 0.13]", "[0.0, 0.033]"), BaseName()));
  EXPECT_NO_THROW(ParseSimulation(Edited("[0.06, 0.13]", "[0.0, 0.03299]"), BaseName()));
  EXPECT_FALSE(Problems(Edited("[0.06, 0.13]", "[0.0, 0.0329]")).empty());
  // Entirely behind the pusher: never touched, but not an error.
  EXPECT_NO_THROW(ParseSimulation(Edited("[0.06, 0.13]", "[0.0, -0.2]"), BaseName()));
}

TEST(ParseSimulation, TooManySteps) {
  ExpectProblems(std::string(kBase) + "options: {step: 1.0e-9}\n",
                 {{16, 17,
                   "options.step: distance / step = 2e+08 steps, more than the limit of 1e+06 (raise step or "
                   "shorten the motion)"}});
  ExpectProblems(Edited("distance: 0.2", "distance: 1000"),
                 {{12, 13,
                   "motion.distance: distance / step = 1e+07 steps, more than the limit of 1e+06 (raise step or "
                   "shorten the motion)"}});
  ExpectProblems(std::string(kBase) + "options: {contact_tolerance: 0}\n",
                 {{16, 30, "options.contact_tolerance: must be > 0, got 0"}});
}

TEST(ParseSimulation, MalformedDocuments) {
  const auto only = [](const std::string& text) {
    const std::vector<Diagnostic> problems = Problems(text);
    return problems.size() == 1 ? problems[0].ToString() : Joined(problems);
  };
  EXPECT_EQ(only(""), BaseName() + ": error: the simulation file is empty");
  EXPECT_EQ(only("# nothing\n"), BaseName() + ": error: the simulation file is empty");
  EXPECT_EQ(only("- 1\n- 2\n"),
            BaseName() + ":1:1: error: expected a map of simulation fields (object, pusher, motion, physics, "
                         "options), got a sequence");
  EXPECT_EQ(only("object: {type: box\n"), BaseName() + ":2:1: error: invalid YAML: end of map flow not found");
  const std::string scalar_pusher =
      Edited("pusher:\n  type: hand\n  hand: ../hands/barrett.yaml\n  aperture: 0.16\n", "pusher: 3\n");
  EXPECT_EQ(only(scalar_pusher), BaseName() + ":5:9: error: pusher: expected a map, got '3'");
}

TEST(ParseSimulation, EveryProblemIsReportedSorted) {
  std::string text = Edited("[0.12, 0.033]", "[0.12, -0.033]");
  text = Edited("type: hand", "type: paddle", text);
  text = Edited("distance: 0.2", "distanse: 0.2", text);
  text = Edited("pressure: uniform", "pressure: soft", text);
  ExpectProblems(text, {{3, 22, "object.dimensions[1]: radius must be > 0, got -0.033"},
                        {6, 9, "pusher.type: unknown pusher type 'paddle' (allowed: circle, hand)"},
                        {10, 3, "motion: missing field 'distance'"},
                        {12, 3, "motion: unknown field 'distanse' (did you mean 'distance'?)"},
                        {15, 13, "physics.pressure: unknown pressure model 'soft' (allowed: uniform, rim, point)"}});
}

TEST(ParseSimulation, NeverCrashesOnTruncations) {
  // Every prefix of the base either loads or reports diagnostics; nothing else escapes.
  const std::string base = kBase;
  for (std::size_t n = 0; n <= base.size(); ++n) {
    try {
      ParseSimulation(base.substr(0, n), BaseName());
    } catch (const InputError& e) {
      EXPECT_FALSE(e.diagnostics().empty()) << n;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "prefix of " << n << " bytes: " << e.what();
    }
  }
}

}  // namespace
}  // namespace pushgrasp::planner
