#include "apps/pushgrasp/simulate_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "apps/pushgrasp/cli.hpp"
#include "geometry/pose2.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;
using planner::Simulation;
using mechanics::SimulatedPose;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

std::string DataFile(const std::string& name) { return (DataDir() / "simulations" / name).string(); }

std::string Fixture(const std::string& name) {
  return std::string(PUSHGRASP_TEST_DATA_DIR) + "/simulations/" + name;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh empty directory per test, removed afterwards.
class SimulateCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("pushgrasp_simulate_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(const std::vector<std::string>& args) {
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }

  /// Runs `simulate file` into dir_ and returns the parsed JSON (after checking the exit code).
  nlohmann::json Simulate(const std::string& file) {
    const std::string json = (dir_ / "sim.json").string(), svg = (dir_ / "sim.svg").string();
    EXPECT_EQ(Run({"simulate", file, "--json", json, "--svg", svg}), kExitOk) << err_.str();
    EXPECT_EQ(err_.str(), "");
    return nlohmann::json::parse(ReadText(json));
  }

  std::vector<std::string> Listing() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir_)) {
      names.push_back(fs::relative(entry.path(), dir_).string());
    }
    return names;
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

/// The checks every simulate JSON file passes: all fields present and consistent with each other.
void ExpectCompleteJson(const nlohmann::json& j) {
  for (const char* key : {"file", "object", "pusher", "motion", "physics", "options", "pusher_frame", "outcome",
                          "first_contact_travel", "capture_travel", "steps", "final", "trajectory_columns",
                          "trajectory"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j.at("physics").at("c").get<double>(), 0.0);
  EXPECT_TRUE(j.at("physics").contains("pressure"));
  EXPECT_EQ(j.at("physics").at("cof_offset").size(), 2u);
  EXPECT_EQ(j.at("trajectory_columns"), (nlohmann::json{"travel", "x", "y", "theta"}));
  const nlohmann::json& rows = j.at("trajectory");
  ASSERT_GE(rows.size(), 2u);
  double previous = -1;
  for (const nlohmann::json& row : rows) {
    ASSERT_EQ(row.size(), 4u);
    EXPECT_GE(row[0].get<double>(), previous);
    previous = row[0].get<double>();
  }
  // The first row is the start pose, the last the final pose (in the world; theta wrapped there).
  const nlohmann::json& pose = j.at("object").at("pose");
  EXPECT_EQ(rows.front()[0].get<double>(), 0.0);
  EXPECT_NEAR(rows.front()[1].get<double>(), pose.at("x").get<double>(), 1e-12);
  EXPECT_NEAR(rows.front()[2].get<double>(), pose.at("y").get<double>(), 1e-12);
  EXPECT_NEAR(rows.front()[3].get<double>(), pose.at("theta").get<double>(), 1e-12);
  const nlohmann::json& final_pose = j.at("final");
  const nlohmann::json& world = final_pose.at("world");
  EXPECT_EQ(rows.back()[0].get<double>(), final_pose.at("travel").get<double>());
  EXPECT_NEAR(rows.back()[1].get<double>(), world.at("x").get<double>(), 1e-12);
  EXPECT_NEAR(rows.back()[2].get<double>(), world.at("y").get<double>(), 1e-12);
  EXPECT_NEAR(geometry::WrapAngle(rows.back()[3].get<double>()), world.at("theta").get<double>(), 1e-12);
  // The final world pose is the pusher-frame one moved by the pusher frame at that travel.
  const nlohmann::json& X_WP = j.at("pusher_frame");
  const geometry::Pose2<geometry::frames::World, geometry::frames::Pusher> pusher{
      X_WP.at("x").get<double>(), X_WP.at("y").get<double>(), X_WP.at("theta").get<double>()};
  const nlohmann::json& in_P = final_pose.at("pusher_frame");
  const double travel = final_pose.at("travel").get<double>();
  const geometry::Vec2 p_W =
      pusher * geometry::Vec2(in_P.at("x").get<double>(), in_P.at("y").get<double>() + travel);
  EXPECT_NEAR(p_W.x(), world.at("x").get<double>(), 1e-12);
  EXPECT_NEAR(p_W.y(), world.at("y").get<double>(), 1e-12);
  EXPECT_NEAR(geometry::WrapAngle(pusher.theta + in_P.at("theta").get<double>() - world.at("theta").get<double>()), 0.0,
              1e-12);
}

TEST_F(SimulateCommandTest, CanTouchesAFingertipRollsInAndIsCaptured) {
  const nlohmann::json j = Simulate(DataFile("can_fingertip.yaml"));
  ExpectCompleteJson(j);
  EXPECT_EQ(j.at("outcome"), "captured");
  EXPECT_EQ(j.at("pusher").at("type"), "hand");
  EXPECT_EQ(j.at("pusher").at("hand").at("name"), "barrett_like");
  EXPECT_EQ(j.at("physics").at("pressure"), "uniform");
  EXPECT_NEAR(j.at("physics").at("c").get<double>(), 0.022, 1e-12);
  const double first = j.at("first_contact_travel").get<double>(), capture = j.at("capture_travel").get<double>();
  // The fingertip's far end (y = 0.09) meets the can (bottom at 0.13 - 0.033 - a little, as it
  // is off the finger's axis) after about 1 cm; the palm after most of the push.
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 0.13 - 0.033 - 0.09 + 0.012);
  EXPECT_GT(capture, first + 0.05);
  EXPECT_LE(capture, 0.2);
  EXPECT_EQ(j.at("final").at("travel").get<double>(), capture);
  // Captured: against the palm (y = radius) and against the right finger's inner side
  // (x = 0.08 - 0.012 - 0.033), having rolled (turned) on the way in.
  const nlohmann::json& in_P = j.at("final").at("pusher_frame");
  EXPECT_NEAR(in_P.at("y").get<double>(), 0.033, 1e-4);
  EXPECT_NEAR(in_P.at("x").get<double>(), 0.035, 1e-4);
  EXPECT_GT(std::abs(in_P.at("theta").get<double>()), 0.5);
  EXPECT_GT(j.at("steps").get<int>(), 100);

  const std::string summary = out_.str();
  EXPECT_NE(summary.find("outcome: captured"), std::string::npos) << summary;
  EXPECT_NE(summary.find("hand 'barrett_like' at aperture 0.16 m"), std::string::npos) << summary;
  EXPECT_NE(summary.find("first contact: travel"), std::string::npos) << summary;
  EXPECT_NE(summary.find("final pose (world)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("wrote " + (dir_ / "sim.json").string()), std::string::npos) << summary;

  const std::string picture = ReadText(dir_ / "sim.svg");
  EXPECT_EQ(picture.rfind("<svg ", 0), 0u);
  EXPECT_EQ(picture.substr(picture.size() - 7), "</svg>\n");
  EXPECT_NE(picture.find("can_fingertip: captured at travel"), std::string::npos);
  EXPECT_NE(picture.find("object every 1 cm of travel"), std::string::npos);
  for (const std::string& name : Listing()) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
}

TEST_F(SimulateCommandTest, BoxHitsThePalmAtAnAngleAndTurnsFlush) {
  const nlohmann::json j = Simulate(DataFile("box_palm.yaml"));
  ExpectCompleteJson(j);
  EXPECT_EQ(j.at("outcome"), "captured");
  EXPECT_EQ(j.at("object").at("type"), "box");
  EXPECT_EQ(j.at("object").at("dimensions"), (nlohmann::json{0.10, 0.06, 0.20}));
  // Starts 0.35 rad off the palm (in the pusher frame) and ends flush: theta ~ 0, its 6 cm
  // side's half (0.03) from the palm line.
  const nlohmann::json& in_P = j.at("final").at("pusher_frame");
  EXPECT_NEAR(in_P.at("theta").get<double>(), 0.0, 1e-3);
  EXPECT_NEAR(in_P.at("y").get<double>(), 0.03, 1e-4);
  EXPECT_NEAR(j.at("pusher_frame").at("theta").get<double>(), -M_PI / 3, 1e-9);
  EXPECT_NEAR(j.at("final").at("world").at("theta").get<double>(), -M_PI / 3, 1e-3);
  EXPECT_LT(j.at("first_contact_travel").get<double>(), j.at("capture_travel").get<double>());
}

TEST_F(SimulateCommandTest, DefaultOutputsGoToOutInTheWorkingDirectory) {
  const fs::path previous = fs::current_path();
  fs::current_path(dir_);
  const int code = Run({"simulate", DataFile("box_palm.yaml")});
  fs::current_path(previous);
  ASSERT_EQ(code, kExitOk) << err_.str();
  EXPECT_TRUE(fs::is_regular_file(dir_ / "out/simulate.json"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "out/simulate.svg"));
}

/// The simulation of `text` (named as if in data/simulations, for the hand path).
Simulation Parse(const std::string& text) {
  return planner::ParseSimulation(text, DataFile("generated.yaml"));
}

/// box_palm.yaml's push with the whole world moved by the rigid motion (tx, ty, turn).
std::string MovedBoxPush(double tx, double ty, double turn) {
  const geometry::Pose2<geometry::frames::World, geometry::frames::World> T{tx, ty, turn};
  const geometry::Vec2 object = T * geometry::Vec2(0.24, 0.03), start = T * geometry::Vec2(0.1, -0.05);
  std::ostringstream text;
  text.precision(17);
  text << "object: {type: box, dimensions: [0.1, 0.06, 0.2], pose: {position: [" << object.x() << ", " << object.y()
       << "], yaw: " << -0.7 + turn << "}}\n"
       << "pusher: {type: hand, hand: ../hands/barrett.yaml, aperture: 0.16}\n"
       << "motion: {start: [" << start.x() << ", " << start.y() << "], direction: " << M_PI / 6 + turn
       << ", distance: 0.2}\n"
       << "physics: {mu: 0.5, pressure: uniform}\n";
  return text.str();
}

TEST(RunSimulation, MovingTheWorldMovesTheResult) {
  // Equivariance: the push is the same in the pusher frame wherever the world puts it; the world
  // poses move with the world.
  const SimulatedPush reference = RunSimulation(Parse(MovedBoxPush(0, 0, 0)));
  const double tx = -0.4, ty = 0.25, turn = 2.2;
  const SimulatedPush moved = RunSimulation(Parse(MovedBoxPush(tx, ty, turn)));
  EXPECT_EQ(moved.result.outcome, reference.result.outcome);
  EXPECT_NEAR(moved.result.first_contact_travel, reference.result.first_contact_travel, 1e-9);
  EXPECT_NEAR(moved.result.capture_travel, reference.result.capture_travel, 1e-6);
  const SimulatedPose& a = reference.result.final_pose;
  const SimulatedPose& b = moved.result.final_pose;
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
  EXPECT_NEAR(a.theta, b.theta, 1e-6);
  const geometry::Pose2<geometry::frames::World, geometry::frames::World> T{tx, ty, turn};
  const geometry::Vec2 expected = T * geometry::Vec2(reference.world_final.x, reference.world_final.y);
  EXPECT_NEAR(moved.world_final.x, expected.x(), 1e-6);
  EXPECT_NEAR(moved.world_final.y, expected.y(), 1e-6);
  EXPECT_NEAR(geometry::WrapAngle(moved.world_final.theta - reference.world_final.theta - turn), 0.0, 1e-6);
}

TEST(RunSimulation, AnUntouchedObjectStaysWhereItIs) {
  // A small disk pushed past the can: it escapes untouched, and in the world the can never moves.
  const Simulation s = Parse(
      "object: {type: cylinder, dimensions: [0.12, 0.033], pose: {position: [0.3, 0.2], yaw: 0.4}}\n"
      "pusher: {type: circle, radius: 0.01}\n"
      "motion: {start: [0.2, 0.0], direction: [0, 1], distance: 0.5}\n"
      "physics: {mu: 0.5, pressure: rim}\n");
  const SimulatedPush push = RunSimulation(s);
  EXPECT_EQ(push.result.outcome, mechanics::PushOutcome::kEscaped);
  EXPECT_FALSE(std::isfinite(push.result.first_contact_travel));
  ASSERT_FALSE(push.world_trajectory.empty());
  for (const SimulatedPose& pose : push.world_trajectory) {
    EXPECT_NEAR(pose.x, 0.3, 1e-12);
    EXPECT_NEAR(pose.y, 0.2, 1e-12);
    EXPECT_NEAR(pose.theta, 0.4, 1e-12);
  }
  const Json j = SimulationJson(s, push);
  EXPECT_TRUE(j.at("first_contact_travel").is_null());
  EXPECT_TRUE(j.at("capture_travel").is_null());
  EXPECT_EQ(j.at("pusher").at("type"), "circle");
  EXPECT_EQ(j.at("physics").at("pressure"), "rim");
  // The picture still draws (no contact: no first-contact dot).
  const std::string svg = DrawSimulation(s, push).ToString();
  EXPECT_NE(svg.find("escaped (never touched)"), std::string::npos);
  EXPECT_EQ(svg.find("first contact"), std::string::npos);
}

TEST(RunSimulation, APushedDiskMovesAheadOfTheCircle) {
  // Head-on, centred: the can is pushed straight ahead, never captured (a circle does not
  // capture), and in the world it moves along the push direction by the travel after contact.
  const Simulation s = Parse(
      "object: {type: cylinder, dimensions: [0.12, 0.033], pose: {position: [0.1, 0.1], yaw: 0}}\n"
      "pusher: {type: circle, radius: 0.01}\n"
      "motion: {start: [0.0, 0.0], direction: [1, 1], distance: 0.2}\n"
      "physics: {mu: 0.5, pressure: uniform}\n");
  const SimulatedPush push = RunSimulation(s);
  EXPECT_EQ(push.result.outcome, mechanics::PushOutcome::kMaxTravel);
  const double first = push.result.first_contact_travel;
  EXPECT_NEAR(first, std::hypot(0.1, 0.1) - 0.043, 1e-9);
  const double ahead = (0.2 - first) / std::sqrt(2.0);
  EXPECT_NEAR(push.world_final.x, 0.1 + ahead, 1e-6);
  EXPECT_NEAR(push.world_final.y, 0.1 + ahead, 1e-6);
}

TEST_F(SimulateCommandTest, BadFilesReturn2WithLocatedDiagnosticsAndWriteNothing) {
  const fs::path out = dir_ / "out";
  const auto run = [&](const std::string& file) {
    return Run({"simulate", file, "--json", (out / "s.json").string(), "--svg", (out / "s.svg").string()});
  };
  const std::string several = Fixture("several_problems.yaml");
  EXPECT_EQ(run(several), kExitBadInput);
  EXPECT_EQ(err_.str(),
            several + ":4:22: error: object.dimensions[1]: radius must be in [0.001, 1] m, got -0.033\n" + several +
                ":7:9: error: pusher.type: unknown pusher type 'paddle' (allowed: circle, hand)\n" + several +
                ":9:3: error: motion: missing field 'distance'\n" + several +
                ":11:3: error: motion: unknown field 'distanse' (did you mean 'distance'?)\n" + several +
                ":14:13: error: physics.pressure: unknown pressure model 'soft' (allowed: uniform, rim, point)\n");

  const std::string missing_hand = Fixture("missing_hand.yaml");
  const std::string no_hand = fs::path(Fixture("hands/no_such_hand.yaml")).lexically_normal().string();
  EXPECT_EQ(run(missing_hand), kExitBadInput);
  EXPECT_EQ(err_.str(), missing_hand + ":7:9: error: pusher.hand: '" + no_hand +
                            "': cannot open the hand file: No such file or directory\n");

  const std::string bad_hand = Fixture("bad_hand.yaml");
  const std::string broken = fs::path(Fixture("hands/broken_hand.yaml")).lexically_normal().string();
  EXPECT_EQ(run(bad_hand), kExitBadInput);
  EXPECT_EQ(err_.str(), bad_hand + ":7:9: error: pusher.hand: cannot load the hand file '" + broken +
                            "' (its diagnostics follow this file's)\n" + broken +
                            ":1:1: error: missing field 'apertures'\n" + broken +
                            ":3:16: error: finger_radius: must be in [0.001, 1] m, got -0.012\n" + broken +
                            ":7:1: error: unknown field 'aperture' (did you mean 'apertures'?)\n");

  const std::string penetrating = Fixture("penetrating.yaml");
  EXPECT_EQ(run(penetrating), kExitBadInput);
  EXPECT_EQ(err_.str(), penetrating +
                            ":5:9: error: object.pose: at the start the object penetrates the pusher's right finger by "
                            "0.035 m (object at (0.09, 0.05, 0) in the pusher frame); move it or the motion's start\n");

  const std::string narrow = Fixture("narrow_aperture.yaml");
  EXPECT_EQ(run(narrow), kExitBadInput);
  EXPECT_EQ(err_.str(), narrow +
                            ":6:72: error: pusher.aperture: the cylinder (radius 0.033) does not fit between the "
                            "fingers: needs radius < aperture/2 - finger_radius = 0.028, got aperture 0.08\n");

  const std::string syntax = Fixture("syntax_error.yaml");
  EXPECT_EQ(run(syntax), kExitBadInput);
  EXPECT_EQ(err_.str(), syntax + ":4:7: error: invalid YAML: end of sequence flow not found\n");

  const std::string absent = (dir_ / "absent.yaml").string();
  EXPECT_EQ(run(absent), kExitBadInput);
  EXPECT_EQ(err_.str(), absent + ": error: cannot open the simulation file: No such file or directory\n");

  EXPECT_EQ(out_.str(), "");
  EXPECT_TRUE(Listing().empty()) << "the output directory was created";
}

TEST_F(SimulateCommandTest, BadArgumentsReturn2) {
  const std::string file = DataFile("box_palm.yaml");
  const std::string path = (dir_ / "s.out").string();
  EXPECT_EQ(Run({"simulate", file, "--json", path, "--svg", path}), kExitBadInput);
  EXPECT_EQ(err_.str(), "pushgrasp: error: --json and --svg name the same file '" + path + "'\n");
  EXPECT_EQ(Run({"simulate", file, "--json", ""}), kExitBadInput);
  EXPECT_EQ(err_.str(), "pushgrasp: error: --json and --svg need a file name\n");
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"simulate"}, {"simulate", file, "other.yaml"}, {"simulate", file, "--png", "x.png"}}) {
    EXPECT_EQ(Run(args), kExitBadInput);
    EXPECT_EQ(err_.str().rfind("pushgrasp: error: ", 0), 0u) << err_.str();
    EXPECT_NE(err_.str().find("--help"), std::string::npos) << err_.str();
  }
  EXPECT_TRUE(Listing().empty());
}

TEST_F(SimulateCommandTest, UnwritableOutputReturns1AndWritesNeitherFile) {
  std::ofstream(dir_ / "blocker") << "not a directory\n";
  EXPECT_EQ(Run({"simulate", DataFile("box_palm.yaml"), "--json", (dir_ / "s.json").string(), "--svg",
                 (dir_ / "blocker/s.svg").string()}),
            kExitFailure);
  EXPECT_EQ(err_.str().rfind("pushgrasp: error: cannot create directory", 0), 0u) << err_.str();
  EXPECT_EQ(Listing(), std::vector<std::string>{"blocker"});
}

TEST_F(SimulateCommandTest, Help) {
  EXPECT_EQ(Run({"--help"}), kExitOk);
  EXPECT_NE(out_.str().find("simulate"), std::string::npos) << out_.str();
  EXPECT_EQ(Run({"simulate", "--help"}), kExitOk);
  EXPECT_NE(out_.str().find("out/simulate.json"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("out/simulate.svg"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("Exit codes"), std::string::npos) << out_.str();
}

}  // namespace
}  // namespace pushgrasp::apps
