// `pushgrasp plan`: a lone can is planned in one step and plan.json holds what checks it (the
// GoTo from home, the push-grasp's parameters, trajectory, NGR and G); the same seed gives the
// same plan.json apart from the timings; the baseline finds no plan (exit 1, the reason, an
// overview and no step pictures); --expect decides the exit code; bad input writes nothing.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "apps/pushgrasp/cli.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;

const fs::path kLoneCan = fs::path(PUSHGRASP_TEST_DATA_DIR) / "scenes" / "actions" / "lone_can.yaml";

class PlanCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pushgrasp_plan_command_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Run(std::vector<std::string> args, const fs::path& out) {
    args.insert(args.begin(), "plan");
    for (const std::string& extra : {std::string("--out"), out.string(), std::string("--no-cache")})
      args.push_back(extra);
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }
  static nlohmann::json ReadJson(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }
  /// Writes `text` to a file in the test folder and returns its path.
  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(PlanCommandTest, PlansALoneCanAndWritesACheckablePlan) {
  const fs::path out = dir_ / "lone";
  ASSERT_EQ(Run({kLoneCan.string()}, out), kExitOk) << err_.str() << out_.str();
  EXPECT_NE(out_.str().find("1. push-grasp of 'can'"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("verified: monotone, and every step passed"), std::string::npos) << out_.str();
  const nlohmann::json plan = ReadJson(out / "plan.json");
  EXPECT_EQ(plan["status"], "found");
  EXPECT_EQ(plan["planner"], "pushing");
  EXPECT_EQ(plan["seed"], 1);
  EXPECT_TRUE(plan["failure"].is_null());
  for (const char* kind : {"goto", "pickup", "sweep", "push_grasp"}) EXPECT_TRUE(plan["time_by_action"][kind].is_number());
  EXPECT_GT(plan["time_by_action"]["push_grasp"].get<double>(), 0);
  const nlohmann::json& actions = plan["actions"];
  ASSERT_EQ(actions.size(), 2u) << "the GoTo from home, then the push-grasp";
  EXPECT_EQ(actions[0]["kind"], "goto");
  EXPECT_EQ(actions[0]["to_step"], 1);
  const nlohmann::json& grasp = actions[1];
  EXPECT_EQ(grasp["kind"], "push-grasp");
  EXPECT_EQ(grasp["object"], "can");
  EXPECT_EQ(grasp["step"], 1);
  EXPECT_EQ(grasp["moves"], nlohmann::json::array({"can"}));
  EXPECT_TRUE(grasp["clears"].empty());
  for (const char* field : {"direction_rad", "aperture_m", "distance_m"}) EXPECT_TRUE(grasp["push"][field].is_number());
  EXPECT_TRUE(grasp["push"]["hand_start"]["x"].is_number());
  EXPECT_EQ(grasp["ngr"]["bound"], "outer");
  EXPECT_TRUE(grasp["ngr"]["bands"].empty()) << "nothing comes after the goal's grasp";
  ASSERT_EQ(grasp["goal"]["supports"].size(), 1u);
  EXPECT_FALSE(grasp["goal"]["supports"][0]["free_area"].empty());
  // The GoTo from home ends where the grasp starts; times never decrease.
  const nlohmann::json& to = actions[0]["trajectory"]["configurations"];
  const nlohmann::json& from = grasp["trajectory"]["configurations"];
  ASSERT_FALSE(to.empty());
  ASSERT_FALSE(from.empty());
  for (std::size_t j = 0; j < from[0]["q"].size(); ++j)
    EXPECT_NEAR(to.back()["q"][j].get<double>(), from[0]["q"][j].get<double>(), 1e-9);
  for (std::size_t k = 1; k < from.size(); ++k) EXPECT_GE(from[k]["time"].get<double>(), from[k - 1]["time"].get<double>());
  EXPECT_TRUE(fs::is_regular_file(out / "step_1.svg"));
  EXPECT_TRUE(fs::is_regular_file(out / "overview.svg"));
}

TEST_F(PlanCommandTest, TheSameSeedGivesTheSamePlanApartFromTheTimings) {
  ASSERT_EQ(Run({kLoneCan.string(), "--seed", "7"}, dir_ / "a"), kExitOk) << err_.str();
  ASSERT_EQ(Run({kLoneCan.string(), "--seed", "7"}, dir_ / "b"), kExitOk) << err_.str();
  nlohmann::json a = ReadJson(dir_ / "a" / "plan.json"), b = ReadJson(dir_ / "b" / "plan.json");
  EXPECT_EQ(a["seed"], 7);
  for (nlohmann::json* plan : {&a, &b}) {
    plan->erase("planning_time_s");
    plan->erase("time_by_action");
  }
  EXPECT_EQ(a, b);
}

TEST_F(PlanCommandTest, TheBaselineFindsNoPlanAndSaysWhy) {
  const fs::path out = dir_ / "baseline";
  fs::create_directories(out);
  std::ofstream(out / "step_1.svg") << "<svg/>";  // left by an earlier run with a plan
  ASSERT_EQ(Run({kLoneCan.string(), "--planner", "pick-and-place"}, out), kExitFailure) << err_.str();
  EXPECT_NE(out_.str().find("no plan (no_plan)"), std::string::npos) << out_.str();
  const nlohmann::json plan = ReadJson(out / "plan.json");
  EXPECT_EQ(plan["status"], "no_plan");
  EXPECT_EQ(plan["planner"], "pick-and-place");
  EXPECT_TRUE(plan["actions"].empty());
  EXPECT_NE(plan["failure"].get<std::string>().find("could not grasp 'can'"), std::string::npos) << plan["failure"];
  EXPECT_TRUE(fs::is_regular_file(out / "overview.svg"));
  EXPECT_FALSE(fs::exists(out / "step_1.svg")) << "a stale step picture was left";
}

TEST_F(PlanCommandTest, AnExpectationDecidesTheExitCode) {
  const fs::path met = Write("met.yaml", "planner: pushing\nstatus: found\nmoves: []\nmax_moves: 0\n");
  ASSERT_EQ(Run({kLoneCan.string(), "--expect", met.string()}, dir_ / "met"), kExitOk) << err_.str() << out_.str();
  EXPECT_NE(out_.str().find("every expectation of"), std::string::npos) << out_.str();
  const fs::path unmet = Write("unmet.yaml", "planner: pick-and-place\nstatus: found\n");
  ASSERT_EQ(Run({kLoneCan.string(), "--expect", unmet.string()}, dir_ / "unmet"), kExitFailure) << out_.str();
  EXPECT_NE(out_.str().find("expectation not met (" + unmet.string() + "): status: expected found, got no_plan"),
            std::string::npos)
      << out_.str();
  // A --planner that contradicts the expectation is bad input.
  EXPECT_EQ(Run({kLoneCan.string(), "--expect", met.string(), "--planner", "pick-and-place"}, dir_ / "clash"),
            kExitBadInput);
  EXPECT_FALSE(fs::exists(dir_ / "clash"));
}

TEST_F(PlanCommandTest, BadInputWritesNothing) {
  const fs::path out = dir_ / "bad";
  EXPECT_EQ(Run({kLoneCan.string(), "--planner", "sideways"}, out), kExitBadInput);
  EXPECT_EQ(Run({kLoneCan.string(), "--time-limit", "0"}, out), kExitBadInput);
  EXPECT_NE(err_.str().find("--time-limit"), std::string::npos) << err_.str();
  const fs::path expectation = Write("bad.yaml", "planner: pushing\nstatus: maybe\nmovez: [a]\n");
  EXPECT_EQ(Run({kLoneCan.string(), "--expect", expectation.string()}, out), kExitBadInput);
  EXPECT_NE(err_.str().find(expectation.string() + ":2:9: error: status: unknown value 'maybe'"), std::string::npos)
      << err_.str();
  EXPECT_NE(err_.str().find(expectation.string() + ":3:1: error: "), std::string::npos) << err_.str();
  EXPECT_FALSE(fs::exists(out));
  const fs::path file = Write("a_file", "");
  EXPECT_EQ(Run({kLoneCan.string()}, file), kExitBadInput);
  EXPECT_NE(err_.str().find("--out: '" + file.string() + "' exists and is not a folder"), std::string::npos)
      << err_.str();
}

}  // namespace
}  // namespace pushgrasp::apps
