// The SRDF loader: the disabled collision pairs of a MoveIt SRDF, the other MoveIt elements
// ignored, and every problem located at its line naming the element and attribute (exact texts
// for typical cases are also in the bad-input corpus, tests/data/bad/srdf/).

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "robot/srdf_loader.hpp"
#include "support/diagnostics.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

namespace fs = std::filesystem;

/// A model with the links the SRDFs below name (ParseSrdf reads only names).
RobotModel Model() {
  RobotModel model;
  model.name = "arm";
  model.root_link = "base";
  for (const char* name : {"base", "upper_arm", "forearm", "palm", "finger"}) model.links.push_back({name, {}});
  return model;
}

const std::string kSrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <virtual_joint name="world_joint" type="fixed" parent_frame="world" child_link="base"/>
  <group name="arm"><chain base_link="base" tip_link="palm"/></group>
  <group_state name="home" group="arm"><joint name="j1" value="0"/></group_state>
  <end_effector name="hand" parent_link="palm" group="hand"/>
  <passive_joint name="p"/>
  <link_sphere_approximation link="base"><sphere center="0 0 0" radius="0.1"/></link_sphere_approximation>
  <disable_collisions link1="palm" link2="finger" reason="Adjacent"/>
  <disable_collisions link1="base" link2="forearm"/>
</robot>
)";

std::string Edited(const std::string& from, const std::string& to) { return testing::EditedOnce(kSrdf, from, to, "SRDF"); }

std::string Errors(const std::string& text) {
  return testing::Joined(testing::DiagnosticsOf([&] { ParseSrdf(text, "arm.srdf", Model()); }));
}

TEST(SrdfLoaderTest, ReadsTheDisabledPairsAndIgnoresTheOtherMoveItElements) {
  const SrdfModel srdf = ParseSrdf(kSrdf, "arm.srdf", Model());
  EXPECT_EQ(srdf.name, "arm");
  ASSERT_EQ(srdf.disabled_collisions.size(), 2u);
  EXPECT_EQ(srdf.disabled_collisions[0].link1, "palm");
  EXPECT_EQ(srdf.disabled_collisions[0].link2, "finger");
  EXPECT_EQ(srdf.disabled_collisions[0].reason, "Adjacent");
  EXPECT_EQ(srdf.disabled_collisions[0].line, 9);
  EXPECT_EQ(srdf.disabled_collisions[1].link1, "base");
  EXPECT_EQ(srdf.disabled_collisions[1].reason, "");
  EXPECT_EQ(srdf.disabled_collisions[1].line, 10);
}

TEST(SrdfLoaderTest, AnSrdfWithoutPairsIsValid) {
  EXPECT_TRUE(ParseSrdf("<robot name=\"arm\"/>", "arm.srdf", Model()).disabled_collisions.empty());
}

TEST(SrdfLoaderTest, UnknownElementsAndAttributesAreErrorsWithSuggestions) {
  EXPECT_EQ(Errors(Edited("<passive_joint name=\"p\"/>", "<disable_colisions link1=\"palm\" link2=\"base\"/>")),
            "arm.srdf:7: error: <robot>: unknown element <disable_colisions> (did you mean <disable_collisions>?)\n");
  EXPECT_EQ(Errors(Edited("<passive_joint name=\"p\"/>", "<enable_collisions link1=\"palm\" link2=\"base\"/>")),
            "arm.srdf:7: error: <robot>: <enable_collisions> is not supported (of the collision elements only "
            "<disable_collisions> is read)\n");
  EXPECT_EQ(Errors(Edited("link1=\"base\"", "lnk1=\"base\"")),
            "arm.srdf:10: error: <disable_collisions>: unknown attribute 'lnk1' (did you mean 'link1'?)\n");
  EXPECT_EQ(Errors(Edited("reason=\"Adjacent\"", "why=\"Adjacent\"")),
            "arm.srdf:9: error: <disable_collisions>: unknown attribute 'why'\n");
  EXPECT_EQ(Errors(Edited("<robot name=\"arm\">", "<robot name=\"arm\" version=\"1\">")),
            "arm.srdf:2: error: <robot>: unknown attribute 'version'\n");
  EXPECT_EQ(Errors(Edited("<disable_collisions link1=\"base\" link2=\"forearm\"/>",
                          "<disable_collisions link1=\"base\" link2=\"forearm\"><x/></disable_collisions>")),
            "arm.srdf:10: error: <disable_collisions>: unexpected element <x> (it has no children)\n");
}

TEST(SrdfLoaderTest, MissingOrEmptyAttributesAreErrors) {
  EXPECT_EQ(Errors(Edited(" link2=\"forearm\"", "")),
            "arm.srdf:10: error: <disable_collisions>: missing attribute 'link2'\n");
  EXPECT_EQ(Errors(Edited("link2=\"forearm\"", "link2=\" \"")),
            "arm.srdf:10: error: <disable_collisions>: link2 is empty\n");
  EXPECT_EQ(Errors(Edited("<robot name=\"arm\">", "<robot>")), "arm.srdf:2: error: <robot>: missing attribute 'name'\n");
}

TEST(SrdfLoaderTest, LinksTheUrdfDoesNotHaveAreErrorsWithTheNearestName) {
  EXPECT_EQ(Errors(Edited("link2=\"forearm\"", "link2=\"forarm\"")),
            "arm.srdf:10: error: <disable_collisions>: link2: link 'forarm' is not in the URDF's robot 'arm' "
            "(did you mean 'forearm'?)\n");
  EXPECT_EQ(Errors(Edited("link1=\"base\"", "link1=\"gripper\"")),
            "arm.srdf:10: error: <disable_collisions>: link1: link 'gripper' is not in the URDF's robot 'arm'\n");
  EXPECT_EQ(Errors(Edited("link2=\"forearm\"", "link2=\"base\"")),
            "arm.srdf:10: error: <disable_collisions>: link1 and link2 are both 'base' (a pair of two links is "
            "disabled, not a link with itself)\n");
}

TEST(SrdfLoaderTest, APairGivenTwiceInEitherOrderIsAnError) {
  EXPECT_EQ(Errors(Edited("link1=\"base\" link2=\"forearm\"", "link1=\"finger\" link2=\"palm\"")),
            "arm.srdf:10: error: <disable_collisions>: the pair 'finger', 'palm' is already disabled on line 9\n");
}

TEST(SrdfLoaderTest, TheRobotMustBeTheUrdfsAndTheFileOneRobotElement) {
  EXPECT_EQ(Errors(Edited("<robot name=\"arm\">", "<robot name=\"wam\">")),
            "arm.srdf:2: error: <robot>: name 'wam' is not the URDF's robot 'arm' (an SRDF describes one URDF)\n");
  EXPECT_EQ(Errors("<?xml version=\"1.0\"?>\n<robt name=\"arm\"/>\n"),
            "arm.srdf:2: error: the top-level element is <robt>, expected <robot>\n");
  EXPECT_EQ(Errors("<robot name=\"arm\"/>\n<robot name=\"arm\"/>\n"),
            "arm.srdf:2: error: a second top-level element <robot> (an SRDF is one <robot>)\n");
  EXPECT_EQ(Errors("<?xml version=\"1.0\"?>\n"), "arm.srdf: error: no <robot> element\n");
  EXPECT_EQ(Errors("<robot name=\"arm\">\n  <group>\n</robot>\n"),
            "arm.srdf:2: error: malformed XML: mismatched element (XMLElement name=group)\n");
  EXPECT_EQ(Errors(std::string("<robot name=\"arm\">\n\0</robot>", 27)),
            "arm.srdf:2: error: the file holds a NUL byte (an SRDF is text)\n");
}

TEST(SrdfLoaderTest, EveryProblemIsReportedInTheOrderOfTheFile) {
  const std::string text = Edited("link2=\"forearm\"", "link2=\"forarm\"");
  EXPECT_EQ(Errors(testing::EditedOnce(text, "link1=\"palm\"", "link1=\"plam\"", "SRDF")),
            "arm.srdf:9: error: <disable_collisions>: link1: link 'plam' is not in the URDF's robot 'arm' (did you "
            "mean 'palm'?)\n"
            "arm.srdf:10: error: <disable_collisions>: link2: link 'forarm' is not in the URDF's robot 'arm' (did you "
            "mean 'forearm'?)\n");
}

TEST(SrdfLoaderTest, ManyProblemsAreCutAtOneHundred) {
  std::string text = "<robot name=\"arm\">\n";
  for (int i = 0; i < 150; ++i) text += "<x/>\n";
  text += "</robot>\n";
  const std::vector<Diagnostic> diagnostics = testing::DiagnosticsOf([&] { ParseSrdf(text, "arm.srdf", Model()); });
  ASSERT_EQ(diagnostics.size(), 101u);
  EXPECT_EQ(diagnostics.back().ToString(), "arm.srdf: error: 50 more problems not listed");
}

TEST(SrdfLoaderTest, LoadSrdfReadsOnlyRegularFiles) {
  const fs::path folder = fs::path(::testing::TempDir()) / "srdf_loader_test";
  fs::create_directories(folder);
  const fs::path fifo = folder / "pipe.srdf";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(testing::Joined(testing::DiagnosticsOf([&] { LoadSrdf(fifo, Model()); })),
            fifo.string() + ": error: cannot read the SRDF file: it is a FIFO\n");
  fs::remove(fifo);
  EXPECT_EQ(testing::Joined(testing::DiagnosticsOf([&] { LoadSrdf(folder / "absent.srdf", Model()); })),
            (folder / "absent.srdf").string() + ": error: cannot open the SRDF file: No such file or directory\n");
  const fs::path file = folder / "arm.srdf";
  std::ofstream(file) << kSrdf;
  EXPECT_EQ(LoadSrdf(file, Model()).disabled_collisions.size(), 2u);
}

TEST(SrdfLoaderTest, TheShippedWamSrdfLoads) {
  const SrdfModel srdf = LoadSrdf(testing::WamFolder() / "wam7.srdf", testing::LoadWam());
  EXPECT_EQ(srdf.name, "wam7");
}

}  // namespace
}  // namespace pushgrasp::robot
