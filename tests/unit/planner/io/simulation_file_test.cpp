#include "planner/io/simulation_file.hpp"
#include "support/diagnostics.hpp"
#include "unit/planner/io/special_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <utility>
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

// Issue 10, item 10: a FIFO or an endless stream as the simulation file, or as the hand file it
// names, is refused at once; the hand file's problem is told at the field naming it.
TEST(LoadSimulation, FilesThatAreNotFilesAreRefusedAtOnce) {
  const testing::ScratchFolder folder("pushgrasp_simulation_special");
  const testing::Fifo fifo((folder.path() / "simulation.yaml").string());
  for (const auto& [path, kind] : std::vector<std::pair<std::string, std::string>>{
           {fifo.path(), "it is a FIFO"}, {"/dev/zero", "it is a character device"}}) {
    std::string errors;
    const double seconds =
        testing::SecondsTaken([&, p = path] { errors = Joined(testing::DiagnosticsOf([&] { LoadSimulation(p); })); });
    EXPECT_EQ(errors, path + ": error: cannot read the simulation file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << path;
  }
  const testing::Fifo hand((folder.path() / "hand.yaml").string());
  for (const auto& [named, kind] : std::vector<std::pair<std::string, std::string>>{
           {"hand.yaml", "it is a FIFO"}, {"/dev/zero", "it is a character device"}, {".", "it is a directory"}}) {
    const std::string path = folder.Write("sim.yaml", Edited("../hands/barrett.yaml", named));
    const std::string resolved = named[0] == '/' ? named : (folder.path() / named).lexically_normal().string();
    std::string errors;
    const double seconds =
        testing::SecondsTaken([&] { errors = Joined(testing::DiagnosticsOf([&] { LoadSimulation(path); })); });
    EXPECT_EQ(errors, path + ":7:9: error: pusher.hand: '" + resolved + "': cannot read the hand file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << named;
  }
}

TEST(ParseSimulation, SizesAndTypes) {
  ExpectProblems(Edited("[0.12, 0.033]", "[0.12, -0.033]"),
                 {{3, 22, "object.dimensions[1]: radius must be in [0.001, 1] m, got -0.033"}});
  ExpectProblems(Edited("[0.12, 0.033]", "[0.12]"),
                 {{3, 15, "object.dimensions: a cylinder needs 2 dimensions [height, radius], got 1"}});
  ExpectProblems(Edited("type: cylinder", "type: sphere"),
                 {{2, 9, "object.type: unknown type 'sphere' (allowed: box, cylinder)"}});
  ExpectProblems(Edited("distance: 0.2", "distance: 0"), {{12, 13, "motion.distance: must be in [0.001, 1] m, got 0"}});
  ExpectProblems(Edited("distance: 0.2", "distance: far"),
                 {{12, 13, "motion.distance: expected a number, got 'far'"}});
  ExpectProblems(Edited("mu: 0.5", "mu: -0.1"), {{14, 7, "physics.mu: must be in [0, 10], got -0.1"}});
  ExpectProblems(Edited("[0, 0]", "[0, 0, 0]"), {{10, 10, "motion.start: expected [x, y], got 3 numbers"}});
  ExpectProblems(Edited("yaw: 0", "yaw: .inf"), {{4, 39, "object.pose.yaw: expected a finite number, got '.inf'"}});
  ExpectProblems(Edited("[0, 1]", "[0, 0]"),
                 {{11, 14, "motion.direction: the direction vector must be non-zero, got [0, 0]"}});
  ExpectProblems(Edited("[0, 1]", "north"),
                 {{11, 14, "motion.direction: expected a yaw (rad) or a vector [dx, dy], got 'north'"}});
  const std::string circle = Edited("  type: hand\n  hand: ../hands/barrett.yaml\n  aperture: 0.16\n",
                                    "  type: circle\n  radius: 0\n");
  ExpectProblems(circle, {{7, 11, "pusher.radius: must be in [0.001, 1] m, got 0"}});
  // Any finite non-zero vector has a direction, however long or short.
  EXPECT_NEAR(ParseSimulation(Edited("[0, 1]", "[1e308, 1e308]"), BaseName()).direction.x(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(ParseSimulation(Edited("[0, 1]", "[0, 5e-324]"), BaseName()).direction.y(), 1.0);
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
  ExpectProblems(Edited("pressure: uniform", "c: -0.02"), {{15, 6, "physics.c: must be in [0.0001, 1] m, got -0.02"}});
  ExpectProblems(Edited("pressure: uniform", "c: 0.05"),
                 {{15, 6,
                   "physics.c: must be <= the object's bounding radius 0.033 m (no pressure distribution has more), "
                   "got 0.05"}});
  EXPECT_EQ(ParseSimulation(Edited("pressure: uniform", "c: 0.033"), BaseName()).c, 0.033);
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
  // A hand file that cannot be read at all: one diagnostic, at the field that names it.
  const std::string path = (DataDir() / "hands/none.yaml").lexically_normal().string();
  ExpectProblems(Edited("barrett.yaml", "none.yaml"),
                 {{7, 9, "pusher.hand: '" + path + "': cannot open the hand file: No such file or directory"}});

  // A hand file with problems inside: a diagnostic at the field, the hand's own after every
  // diagnostic of the simulation file, even later ones.
  const fs::path dir = fs::path(::testing::TempDir()) / "pushgrasp_simulation_bad_hand";
  fs::create_directories(dir);
  const fs::path hand = dir / "hand.yaml";
  std::ofstream(hand) << "name: bad\npalm_width: -0.28\nfinger_radius: 0.012\nfinger_length: 0.09\n"
                         "wrist_length: 0.12\npushing_height: 0.03\napertures: [0.08]\n";
  const std::vector<Diagnostic> both =
      Problems(Edited("../hands/barrett.yaml", hand.string(), Edited("mu: 0.5", "mu: -1")));
  ASSERT_EQ(both.size(), 3u) << Joined(both);
  EXPECT_EQ(both[0].ToString(),
            BaseName() + ":7:9: error: pusher.hand: cannot load the hand file '" + hand.string() +
                "' (its diagnostics follow this file's)");
  EXPECT_EQ(both[1].message, "physics.mu: must be in [0, 10], got -1");
  EXPECT_EQ(both[2].ToString(), hand.string() + ":2:13: error: palm_width: must be in [0.001, 1] m, got -0.28");
  fs::remove_all(dir);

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
  ExpectProblems(Edited("distance: 0.2", "distance: 1") + "options: {step: 1.0e-7}\n",
                 {{16, 17,
                   "options.step: distance / step = 1e+07 steps, more than the limit of 1e+06 (raise step or "
                   "shorten the motion)"}});
  ExpectProblems(std::string(kBase) + "options: {contact_tolerance: 0}\n",
                 {{16, 30, "options.contact_tolerance: must be in [1e-09, 0.001] m, got 0"}});
}

/// `units` x 1e-14 m as an exact decimal ("-97.99999999999999"), so that the file says exactly
/// what the test means.
std::string Decimal(long long units) {
  const unsigned long long magnitude = units < 0 ? static_cast<unsigned long long>(-units) : static_cast<unsigned long long>(units);
  std::string fraction = std::to_string(magnitude % 100000000000000ull);
  fraction.insert(0, 14 - fraction.size(), '0');
  return (units < 0 ? "-" : "") + std::to_string(magnitude / 100000000000000ull) + "." + fraction;
}

// Issue 10, item 7: a box 1e19 m long overlapping the hand passed the start check. Its vertices sat
// 5e18 m from the origin, where doubles are 1024 m apart: placing them in the pusher frame lost the
// hand's position, and the edge normals' rounding (1e-16) moved the separating-axis projections by
// hundreds of metres. With every size within [1 mm, 1 m] and every coordinate within 100 m the
// check is conservative: a start penetrating by more than the contact tolerance is refused
// wherever it lies in the workspace, even by 1e-14 m more (kStartCheckMargin covers the rounding),
// and one penetrating by 1 % less is accepted and then taken by the simulator. The files say the
// depth exactly (decimals, not rounded doubles).
TEST(ParseSimulation, StartCheckIsConservativeAtTheLimits) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pushgrasp_start_check";
  fs::create_directories(dir);
  // The largest hand: a 1 m palm, 1 mm fingers 1 m long at aperture 0.5 m.
  const fs::path hand = dir / "hand.yaml";
  std::ofstream(hand) << "name: largest\npalm_width: 1\nfinger_radius: 0.001\nfinger_length: 1\nwrist_length: 1\n"
                         "pushing_height: 0.03\napertures: [0.5]\n";
  struct Setup {
    std::string pusher;     // the pusher section
    std::string object;     // type and dimensions
    long long reach;        // distance of the object's centre from the pusher's at first contact, 1e-14 m
    std::string part;       // what it penetrates
    bool disks;             // a disk against a disk: the depth is the same in every direction
  };
  const long long kMetre = 100000000000000;
  const std::vector<Setup> setups = {
      {"{type: circle, radius: 0.001}", "type: cylinder\n  dimensions: [0.5, 0.001]", 2 * kMetre / 1000, "disk", true},
      {"{type: circle, radius: 1}", "type: cylinder\n  dimensions: [0.5, 1]", 2 * kMetre, "disk", true},
      {"{type: circle, radius: 0.001}", "type: box\n  dimensions: [1, 0.001, 1]", kMetre / 1000 + kMetre / 2000, "disk",
       false},
      {"{type: circle, radius: 1}", "type: box\n  dimensions: [0.001, 1, 0.001]", kMetre + kMetre / 2, "disk", false},
      // The palm has no thickness: the box must be thicker than the deepest penetration tried.
      {"{type: hand, hand: " + hand.string() + ", aperture: 0.5}", "type: box\n  dimensions: [0.4, 0.01, 1]",
       kMetre / 200, "palm", false},
  };
  // Where the object lies from the pusher (a unit vector in fifths) and the push direction. A box
  // faces the pusher along the push; disks are tried at any angle, with rotated pusher frames.
  struct Offset {
    int x5, y5;
    std::string direction;
  };
  const std::vector<Offset> box_offsets = {{0, 5, "[0, 1]"}, {0, -5, "[0, -1]"}};
  const std::vector<Offset> disk_offsets = {{3, 4, "1000"}, {-4, 3, "-1000"}, {0, 5, "0.3"}, {0, -5, "[0, -1]"}};
  const std::vector<std::pair<long long, long long>> starts = {{-98 * kMetre, -98 * kMetre},
                                                               {0, 0},
                                                               {98 * kMetre, 975 * kMetre / 10}};
  int accepted = 0, refused = 0;
  for (const Setup& setup : setups) {
    for (const auto& [sx, sy] : starts) {
      for (const Offset& offset : setup.disks ? disk_offsets : box_offsets) {
        for (const long long tolerance : {kMetre / 1000000000, kMetre / 1000000, kMetre / 1000}) {
          // 1 % deeper; 1, 2 and 3e-14 m deeper, where rounding goes either way (without
          // kStartCheckMargin the check passes some of these); 1 % less deep.
          for (const long long depth : {tolerance + tolerance / 100, tolerance + 1, tolerance + 2, tolerance + 3,
                                        tolerance - tolerance / 100}) {
            // Rounded down where distance is not a multiple of 5: never less deep than meant.
            const long long distance = setup.reach - depth;
            const std::string text =
                "object:\n  " + setup.object + "\n  pose: {position: [" + Decimal(sx + distance * offset.x5 / 5) +
                ", " + Decimal(sy + distance * offset.y5 / 5) + "], yaw: 0}\npusher: " + setup.pusher +
                "\nmotion:\n  start: [" + Decimal(sx) + ", " + Decimal(sy) + "]\n  direction: " + offset.direction +
                "\n  distance: 0.01\nphysics:\n  mu: 0.5\n  pressure: uniform\n"
                "options:\n  contact_tolerance: " + Decimal(tolerance) + "\n";
            const std::vector<Diagnostic> problems =
                testing::DiagnosticsOf([&] { ParseSimulation(text, (dir / "sim.yaml").string()); });
            if (depth > tolerance) {
              ASSERT_EQ(problems.size(), 1u) << text << Joined(problems);
              EXPECT_NE(problems[0].message.find("penetrates the pusher's " + setup.part), std::string::npos)
                  << text << Joined(problems);
              ++refused;
              continue;
            }
            ASSERT_TRUE(problems.empty()) << text << Joined(problems);
            const Simulation simulation = ParseSimulation(text, (dir / "sim.yaml").string());
            const Pose2PO X_PO = simulation.X_PO();
            EXPECT_NO_THROW(mechanics::SimulatePush(simulation.shape, {0, X_PO.x, X_PO.y, X_PO.theta},
                                                    simulation.pusher, simulation.Parameters(), simulation.options))
                << text;
            ++accepted;
          }
        }
      }
    }
  }
  EXPECT_EQ(refused, 4 * accepted);
  fs::remove_all(dir);
}

// The example at the largest box accepted: 1 m long and 1 mm thin, turned any way and
// crossing the palm, in a workspace corner with a turned push direction. Every such start is
// refused (before the ranges, 1e15 m boxes passed the check in 8 % of such poses, 1e17 m ones in 29 %).
TEST(ParseSimulation, LongThinBoxesCrossingThePalmAreRefused) {
  std::mt19937 random(10);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), offset(-0.5, 0.5);
  const double sx = -98, sy = 97.5, push = 1000;  // the push direction's yaw, rad
  const Pose2WP X_WP{sx, sy, geometry::WrapAngle(push - M_PI / 2)};
  int tried = 0;
  while (tried < 200) {
    const double theta = angle(random), x = offset(random) * 0.2, along = offset(random) * 0.8;
    if (std::abs(std::sin(theta)) < 0.3) continue;  // cross the palm line transversally
    // The box's axis crosses the palm line (y = 0 in P) at (x, 0), `along` from the box's centre.
    const Pose2PO X_PO{x - along * std::cos(theta), -along * std::sin(theta), theta};
    const geometry::Pose2WO X_WO = X_WP * X_PO;
    std::ostringstream text;
    text << std::setprecision(17) << "object:\n  type: box\n  dimensions: [1, 0.001, 0.2]\n  pose: {position: ["
         << X_WO.x << ", " << X_WO.y << "], yaw: " << X_WO.theta << "}\npusher:\n  type: hand\n"
         << "  hand: ../hands/barrett.yaml\n  aperture: 0.16\nmotion:\n  start: [" << sx << ", " << sy
         << "]\n  direction: " << push << "\n  distance: 0.2\nphysics:\n  mu: 0.5\n  pressure: uniform\n";
    const std::vector<Diagnostic> problems = Problems(text.str());
    ASSERT_EQ(problems.size(), 1u) << text.str() << Joined(problems);
    EXPECT_NE(problems[0].message.find("at the start the object penetrates the pusher's"), std::string::npos)
        << text.str() << Joined(problems);
    ++tried;
  }
}

// Issue 10, item 7: every size and position is checked against the physical ranges, located, with
// the range in the message (huge values used to reach the geometry as internal errors).
TEST(ParseSimulation, ValuesOutsideThePhysicalRanges) {
  ExpectProblems(Edited("[0.12, 0.033]", "[0.12, 1e308]"),
                 {{3, 22, "object.dimensions[1]: radius must be in [0.001, 1] m, got 1e+308"}});
  ExpectProblems(Edited("[0.12, 0.033]", "[1e-300, 0.033]"),
                 {{3, 16, "object.dimensions[0]: height must be in [0.001, 1] m, got 1e-300"}});
  ExpectProblems(Edited("[0.06, 0.13]", "[1e308, 0.13]"),
                 {{4, 21, "object.pose.position[0]: must be in [-100, 100] m, got 1e+308"}});
  ExpectProblems(Edited("yaw: 0", "yaw: 1e308"), {{4, 39, "object.pose.yaw: must be in [-1000, 1000] rad, got 1e+308"}});
  ExpectProblems(Edited("aperture: 0.16", "aperture: 1e308"),
                 {{8, 13, "pusher.aperture: must be in [0.001, 1] m, got 1e+308"}});
  ExpectProblems(Edited("start: [0, 0]", "start: [0, -1e308]"),
                 {{10, 14, "motion.start[1]: must be in [-100, 100] m, got -1e+308"}});
  ExpectProblems(Edited("direction: [0, 1]", "direction: 1e308"),
                 {{11, 14, "motion.direction: must be in [-1000, 1000] rad, got 1e+308"}});
  ExpectProblems(Edited("distance: 0.2", "distance: 1e308"),
                 {{12, 13, "motion.distance: must be in [0.001, 1] m, got 1e+308"}});
  ExpectProblems(Edited("mu: 0.5", "mu: 1e308"), {{14, 7, "physics.mu: must be in [0, 10], got 1e+308"}});
  ExpectProblems(Edited("pressure: uniform", "c: 1e308"), {{15, 6, "physics.c: must be in [0.0001, 1] m, got 1e+308"}});
  ExpectProblems(Edited("pressure: uniform", "pressure: uniform\n  cof_offset: [1e308, 0]"),
                 {{16, 16, "physics.cof_offset[0]: must be in [-100, 100] m, got 1e+308"}});
  ExpectProblems(std::string(kBase) + "options: {step: 1}\n",
                 {{16, 17, "options.step: must be in [1e-09, 0.01] m, got 1"}});
  ExpectProblems(std::string(kBase) + "options: {contact_tolerance: 1e308}\n",
                 {{16, 30, "options.contact_tolerance: must be in [1e-09, 0.001] m, got 1e+308"}});
  const std::string circle = Edited("  type: hand\n  hand: ../hands/barrett.yaml\n  aperture: 0.16\n",
                                    "  type: circle\n  radius: 1e308\n");
  ExpectProblems(circle, {{7, 11, "pusher.radius: must be in [0.001, 1] m, got 1e+308"}});
  // The box 1e19 m long overlapping the hand that passed the start check: refused where it is given.
  const std::string box = Edited("type: cylinder", "type: box", Edited("[0.12, 0.033]", "[1e19, 0.06, 0.2]"));
  ExpectProblems(Edited("[0.06, 0.13]", "[0.0, 0.02]", box),
                 {{3, 16, "object.dimensions[0]: x must be in [0.001, 1] m, got 1e+19"}});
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
  ExpectProblems(text, {{3, 22, "object.dimensions[1]: radius must be in [0.001, 1] m, got -0.033"},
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
