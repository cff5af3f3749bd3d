// `pushgrasp grasp`: the tabletop's can is push-grasped and the action is written as JSON that
// holds everything needed to check it (finite numbers, the trajectory with joint names, nu); a
// direct grasp of a can with high uncertainty is refused with a reason (exit 1); an unknown
// object is bad input (exit 2, the scene's objects listed, nothing written).

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "apps/pushgrasp/cli.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;

const fs::path kTabletop = fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "scenes" / "tabletop.yaml";
const fs::path kLoneCan = fs::path(PUSHGRASP_TEST_DATA_DIR) / "scenes" / "actions" / "lone_can.yaml";

class GraspCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pushgrasp_grasp_command_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Run(std::vector<std::string> args) {
    args.insert(args.begin(), "grasp");
    for (const std::string& extra : {std::string("--json"), Json(), std::string("--svg"), Svg()}) args.push_back(extra);
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }
  nlohmann::json ReadJson() const {
    std::ifstream in(Json());
    return nlohmann::json::parse(in);
  }
  std::string Json() const { return (dir_ / "grasp.json").string(); }
  std::string Svg() const { return (dir_ / "grasp.svg").string(); }
  bool NothingWritten() const { return fs::is_empty(dir_); }
  fs::path dir_;
  std::ostringstream out_, err_;
};

/// Every number in `json` is finite and nothing is null (JSON would hold a non-finite number as
/// null, so a null inside an action is a number lost).
void ExpectFiniteNumbers(const nlohmann::json& json, const std::string& where) {
  EXPECT_FALSE(json.is_null()) << where;
  if (json.is_number_float()) {
    EXPECT_TRUE(std::isfinite(json.get<double>())) << where;
  } else if (json.is_structured()) {
    for (const auto& [key, value] : json.items()) ExpectFiniteNumbers(value, where + "." + key);
  }
}

TEST_F(GraspCommandTest, FindsAPushGraspOfTheTabletopCanAndWritesACheckableAction) {
  ASSERT_EQ(Run({kTabletop.string()}), kExitOk) << err_.str() << out_.str();
  const nlohmann::json json = ReadJson();
  ExpectFiniteNumbers(json["action"], "action");
  ExpectFiniteNumbers(json["times_ms"], "times_ms");
  ExpectFiniteNumbers(json["capture_region"], "capture_region");
  EXPECT_EQ(json["object"], "can");
  EXPECT_TRUE(json["found"].get<bool>());
  EXPECT_EQ(json["status"], "succeeded");
  EXPECT_TRUE(json["verified"].get<bool>());
  EXPECT_TRUE(json["best_candidate"].is_null());
  EXPECT_EQ(json["avoid"]["objects"].size(), 6u);  // everything but the can
  const nlohmann::json& action = json["action"];
  ASSERT_TRUE(action.is_object());
  EXPECT_EQ(action["kind"], "push-grasp");
  EXPECT_TRUE(action["penetrated"].empty());
  const nlohmann::json& push = action["push"];
  for (const char* field : {"direction_rad", "direction_deg", "aperture_m", "lateral_offset_m", "back_off_m",
                            "distance_m", "pushing_height_m"}) {
    EXPECT_TRUE(push[field].is_number()) << field;
  }
  EXPECT_GT(push["distance_m"].get<double>(), 0);
  EXPECT_FALSE(push["hand_profile"]["polygons"].empty());
  // The hand at capture is the start moved by d along the push direction.
  const double v = push["direction_rad"].get<double>(), d = push["distance_m"].get<double>();
  EXPECT_NEAR(push["hand_at_end"]["x"].get<double>(), push["hand_start"]["x"].get<double>() + d * std::cos(v), 1e-9);
  EXPECT_NEAR(push["hand_at_end"]["y"].get<double>(), push["hand_start"]["y"].get<double>() + d * std::sin(v), 1e-9);
  // The trajectory: joint names, increasing times, one value per joint.
  const nlohmann::json& tau = action["trajectory"];
  ASSERT_EQ(tau["joint_names"].size(), 7u);
  EXPECT_EQ(tau["joint_names"][0], "wam_j1");
  ASSERT_FALSE(tau["configurations"].empty());
  EXPECT_EQ(tau["waypoints"].get<std::size_t>(), tau["configurations"].size());
  double previous = -1;
  for (const nlohmann::json& c : tau["configurations"]) {
    EXPECT_EQ(c["q"].size(), 7u);
    EXPECT_GT(c["time"].get<double>(), previous);
    previous = c["time"].get<double>();
  }
  EXPECT_DOUBLE_EQ(tau["duration_s"].get<double>(), previous);
  ASSERT_EQ(action["stages"].size(), 3u);
  EXPECT_EQ(action["stages"][1]["name"], "push");
  // nu: U first, then regions along the push, each with polygons.
  ASSERT_GE(action["nu"].size(), 2u);
  EXPECT_EQ(action["nu"][0]["travel_m"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(action["nu"].back()["travel_m"].get<double>(), d);
  for (const nlohmann::json& sample : action["nu"]) {
    EXPECT_EQ(sample["region"]["bound"], "outer");
    EXPECT_FALSE(sample["region"]["slices"].empty());
  }
  EXPECT_FALSE(json["capture_region"]["region"]["slices"].empty());
  EXPECT_GE(json["times_ms"]["search"].get<double>(), 0);
  EXPECT_GT(json["candidates_tried"].get<int>(), 0);
  // What is printed.
  for (const char* text : {"found: push-grasp of 'can'", "push distance", "stages ", "candidates tried",
                           "verified: VerifyAction"}) {
    EXPECT_NE(out_.str().find(text), std::string::npos) << text << "\n" << out_.str();
  }
  // The picture draws the hand at both ends of the push, C(a, d), nu and the arm's footprint.
  std::ifstream svg_in(Svg());
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), std::istreambuf_iterator<char>());
  for (const char* label : {"hand at the push&apos;s start", "hand at capture", "capture region C(a, d)",
                            "nu&apos;s last region", "the arm&apos;s swept footprint"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
}

TEST_F(GraspCommandTest, CanBehindTheCanIsRefusedAndTheBestCandidateNamesWhatItPenetrates) {
  // can_2 stands behind the can, near the juice box: every candidate's arm, hand or nu meets another
  // object's volume (avoidVol here), so the search reports the one that meets the fewest.
  ASSERT_EQ(Run({kTabletop.string(), "--object", "can_2"}), kExitFailure) << err_.str() << out_.str();
  const nlohmann::json json = ReadJson();
  EXPECT_FALSE(json["found"].get<bool>());
  EXPECT_EQ(json["status"], "collides with avoidVol");
  EXPECT_TRUE(json["action"].is_null());
  const nlohmann::json& best = json["best_candidate"];
  ASSERT_TRUE(best.is_object());
  ExpectFiniteNumbers(best, "best_candidate");
  ASSERT_FALSE(best["penetrated"].empty());
  std::string names;
  for (const nlohmann::json& name : best["penetrated"]) names += (names.empty() ? "" : ", ") + name.get<std::string>();
  EXPECT_NE(out_.str().find("best candidate (fewest penetrated objects): penetrates " +
                            std::to_string(best["penetrated"].size()) +
                            (best["penetrated"].size() == 1 ? " object (" : " objects (") + names + ")"),
            std::string::npos)
      << out_.str();
}

TEST_F(GraspCommandTest, DirectGraspOfTheLoneCanIsRefusedWithAReason) {
  ASSERT_EQ(Run({kLoneCan.string(), "--direct"}), kExitFailure) << err_.str() << out_.str();
  const nlohmann::json json = ReadJson();
  ExpectFiniteNumbers(json["times_ms"], "times_ms");
  ExpectFiniteNumbers(json["objects"], "objects");
  EXPECT_FALSE(json["found"].get<bool>());
  EXPECT_EQ(json["search"], "direct-grasp");
  EXPECT_EQ(json["status"], "not capturable");
  EXPECT_NE(json["reason"].get<std::string>().find("direct-grasp region"), std::string::npos) << json["reason"];
  EXPECT_TRUE(json["action"].is_null());
  EXPECT_TRUE(json["verified"].is_null());
  EXPECT_NE(out_.str().find("no direct grasp of 'can': not capturable: "), std::string::npos) << out_.str();
  EXPECT_TRUE(fs::is_regular_file(Svg()));
}

TEST_F(GraspCommandTest, UnknownObjectIsBadInputAndWritesNothing) {
  EXPECT_EQ(Run({kTabletop.string(), "--object", "teapot"}), kExitBadInput);
  EXPECT_EQ(err_.str(),
            "pushgrasp: error: --object: no object 'teapot' in scene 'tabletop' (objects: can, juice_box, "
            "cereal_box, can_2, mug, dumbbell, spice_jar)\n");
  EXPECT_TRUE(NothingWritten());
}

TEST_F(GraspCommandTest, ASceneWithoutARobotIsBadInputAndWritesNothing) {
  // The lone can without its robot section, beside (not in) the output folder.
  const fs::path scene = fs::temp_directory_path() / ("pushgrasp_grasp_no_robot_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ifstream in(kLoneCan);
    std::ofstream text(scene);
    for (std::string line; std::getline(in, line) && line.rfind("robot:", 0) != 0;) text << line << "\n";
  }
  EXPECT_EQ(Run({scene.string()}), kExitBadInput);
  fs::remove(scene);
  EXPECT_EQ(err_.str(), "pushgrasp: error: scene 'lone_can' has no robot section: grasp needs the robot\n");
  EXPECT_TRUE(NothingWritten());
}

}  // namespace
}  // namespace pushgrasp::apps
