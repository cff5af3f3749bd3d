// The URDF loader refuses what it would otherwise get wrong without a word (issue 10, items 1,
// 2, 10 and 11): a typo outside <collision> that made urdfdom drop a link's collision geometry,
// misspelt names (with the nearest allowed one suggested), numbers of the wrong arity, non-finite
// or out of range, a broken tree, and files that are not regular files or are too large. Exact
// messages for each example of the issue are in the bad-input corpus (tests/data/bad/urdf/);
// these tests cover what the corpus cannot hold (FIFOs, sizes) and the rules behind the messages.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "robot/internal/urdf_xml_check.hpp"
#include "robot/mesh_loader.hpp"
#include "robot/urdf_loader.hpp"
#include "support/diagnostics.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int LineOf(const std::string& text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// A robot of primitives only, so that ParseUrdf needs no files.
const std::string kTwoLinks = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base">
    <inertial>
      <mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";

std::string Edited(const std::string& from, const std::string& to) {
  return testing::EditedOnce(kTwoLinks, from, to, "URDF");
}

std::string Errors(const std::string& text) {
  return testing::Joined(testing::DiagnosticsOf([&] { ParseUrdf(text, "two.urdf", "."); }));
}

TEST(UrdfStrictnessTest, TheBaseRobotLoads) {
  const LoadedRobot robot = ParseUrdf(kTwoLinks, "two.urdf", ".");
  EXPECT_EQ(robot.model.links.size(), 2u);
  EXPECT_TRUE(robot.warnings.empty());
}

// Item 1: `ixy=` misspelt `ix=` in the fingers' <inertia> made urdfdom drop the inertial and,
// with it, the whole rest of each finger link (its collision geometry), and loading succeeded.
TEST(UrdfStrictnessTest, AnInertiaTypoInTheWamFingersIsRefusedWithItsLines) {
  std::string text = ReadText(testing::WamFolder() / "wam7.urdf");
  std::string expected;
  for (const char* finger : {"bhand_finger1", "bhand_finger2", "bhand_finger3"}) {
    const std::size_t link = text.find(std::string("<link name=\"") + finger + "\">");
    ASSERT_NE(link, std::string::npos) << finger;
    const std::size_t ixy = text.find("ixy=", link);
    text.replace(ixy, 4, "ix=");
    expected += "wam7.urdf:" + std::to_string(LineOf(text, ixy)) + ": error: link '" + finger +
                "' <inertial> <inertia>: unknown attribute 'ix' (did you mean 'ixy'?)\n";
  }
  const PackagePaths packages{{{"wam_description", testing::WamFolder()}}, {}};
  EXPECT_EQ(testing::Joined(testing::DiagnosticsOf([&] { ParseUrdf(text, "wam7.urdf", testing::WamFolder(), packages); })),
            expected);
}

TEST(UrdfStrictnessTest, EveryProblemIsReportedInTheOrderOfTheFile) {
  std::string text = Edited("<mass value=\"1\"/>", "<mass value=\"heavy\"/>");
  text = testing::EditedOnce(text, "velocity=\"1\"", "velocity=\"-2\"", "URDF");
  text = testing::EditedOnce(text, "radius=\"0.02\"", "radius=\"nan\"", "URDF");
  EXPECT_EQ(Errors(text),
            "two.urdf:5: error: link 'base' <inertial> <mass>: value: 'heavy' is not a number\n"
            "two.urdf:11: error: link 'arm' <collision> <geometry> <cylinder>: radius: 'nan' is not a finite number\n"
            "two.urdf:16: error: joint 'j' <limit>: velocity must be in [0, 1000], got -2\n");
}

TEST(UrdfStrictnessTest, AFileWithThousandsOfProblemsListsTheFirstHundred) {
  std::string attributes;
  for (int i = 0; i < 5000; ++i) attributes += " bad" + std::to_string(i) + "=\"1\"";
  const std::vector<Diagnostic> d =
      testing::DiagnosticsOf([&] { ParseUrdf(Edited("<link name=\"arm\">", "<link name=\"arm\"" + attributes + ">"), "two.urdf", "."); });
  ASSERT_EQ(d.size(), 101u);
  EXPECT_EQ(d[0].ToString(), "two.urdf:10: error: link 'arm': unknown attribute 'bad0'");
  EXPECT_EQ(d[100].ToString(), "two.urdf: error: and 4900 more problems (the first 100 found are listed)");
  // Names and values are cut in messages.
  EXPECT_EQ(Errors(Edited("radius=\"0.02\"", "radius=\"" + std::string(100000, '7') + "x\"")),
            "two.urdf:11: error: link 'arm' <collision> <geometry> <cylinder>: radius: '" + std::string(57, '7') +
                "...' is not a number\n");
}

TEST(UrdfStrictnessTest, NumbersAreReadWholeOrRefused) {
  // Accepted spellings of numbers.
  for (const char* size : {"+0.1 .1 1e-1", "0.1   0.1 0.1", " 0.1 0.1 0.1 "}) {
    EXPECT_EQ(Errors(Edited("size=\"0.1 0.1 0.1\"", std::string("size=\"") + size + "\"")), "") << size;
  }
  const std::string box = "two.urdf:8: error: link 'base' <collision> <geometry> <box>: ";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"0x1 0.1 0.1", "size: '0x1' is not a number"},
      {"0,1 0.1 0.1", "size: '0,1' is not a number"},
      {"0.1 0.1 0.1m", "size: '0.1m' is not a number"},
      {"+-0.1 0.1 0.1", "size: '+-0.1' is not a number"},
      {"1e400 0.1 0.1", "size: '1e400' is out of the range of double precision"},
      {"inf 0.1 0.1", "size: 'inf' is not a finite number"},
      {"0.1 0.1", "size: expected 3 numbers, got 2 ('0.1 0.1')"},
      {"", "size: expected 3 numbers, got 0 ('')"},
      {"0.1 0.1 20", "size values must be in [0.0001, 10] m, got 20"},
      {"0.1 -0.1 0.1", "size values must be in [0.0001, 10] m, got -0.1"},
      {"0.1\t0.1 0.1", "size: separate the numbers with spaces (tabs and line breaks are not read)"},
  };
  EXPECT_EQ(Errors(Edited("radius=\"0.02\"", "radius=\"0.02 \"")),
            "two.urdf:11: error: link 'arm' <collision> <geometry> <cylinder>: radius: '0.02 ' must be one number, "
            "without spaces\n");
  for (const auto& [size, message] : refused) {
    EXPECT_EQ(Errors(Edited("size=\"0.1 0.1 0.1\"", "size=\"" + size + "\"")), box + message + "\n") << size;
  }
}

TEST(UrdfStrictnessTest, MisspeltNamesGetTheNearestAllowedOne) {
  using internal::NearestName;
  EXPECT_EQ(NearestName("lowe", {"effort", "velocity", "lower", "upper"}), "lower");
  EXPECT_EQ(NearestName("Origin", {"origin", "geometry"}), "origin");
  // Equally near: the one the element lacks.
  EXPECT_EQ(NearestName("ix", {"ixx", "ixy", "ixz"}, {"ixz"}), "ixz");
  EXPECT_EQ(NearestName("ix", {"ixx", "ixy", "ixz"}), "ixx");
  EXPECT_EQ(NearestName("colour", {"color", "texture"}), "color");
  EXPECT_EQ(NearestName("radiusss", {"radius"}), "radius");
  EXPECT_EQ(NearestName("diameter", {"radius", "length"}), "");
  // The element a misspelling was pointed at is not reported missing as well.
  EXPECT_EQ(Errors(Edited("<child link=\"arm\"/>", "<chlid link=\"arm\"/>")),
            "two.urdf:14: error: joint 'j': unknown element <chlid> (did you mean <child>?)\n");
  EXPECT_EQ(Errors(Edited("<axis xyz=", "<axis xzy=")),
            "two.urdf:15: error: joint 'j' <axis>: unknown attribute 'xzy' (did you mean 'xyz'?)\n");
}

TEST(UrdfStrictnessTest, ExtensionsForOtherToolsPassThroughUnread) {
  const std::string extensions = R"(
  <transmission name="t"><type>transmission_interface/SimpleTransmission</type><joint name="j"/></transmission>
  <gazebo reference="arm"><material>Gazebo/Grey</material><mu1 value="0.2"/></gazebo>
  <ros2_control name="r" type="system"><hardware><plugin>mock</plugin></hardware></ros2_control>
</robot>)";
  EXPECT_EQ(Errors(Edited("\n</robot>", extensions)), "");
  // Their names must still be ones urdfdom's XML parser reads (it fails on them without a line).
  EXPECT_EQ(Errors(Edited("\n</robot>", "\n  <gazebo><mu1 :value=\"1\"/></gazebo>\n</robot>")),
            "two.urdf:18: error: <mu1>: attribute name ':value' is not a valid XML name (names start with a letter or "
            "'_')\n");
  EXPECT_EQ(Errors(Edited("\n</robot>", "\n  <sensor name=\"s\"/>\n</robot>")),
            "two.urdf:18: error: <robot>: unknown element <sensor>\n");
}

TEST(UrdfStrictnessTest, TheJointsMustMakeOneTree) {
  EXPECT_EQ(Errors(Edited("<parent link=\"base\"/><child link=\"arm\"/>", "<parent link=\"arm\"/><child link=\"arm\"/>")),
            "two.urdf:14: error: joint 'j' <child>: link 'arm' is in a cycle of joints (a robot is a tree)\n");
  const std::string loop = R"(  <link name="x"/><link name="y"/>
  <joint name="xy" type="fixed"><parent link="x"/><child link="y"/></joint>
  <joint name="yx" type="fixed"><parent link="y"/><child link="x"/></joint>
</robot>)";
  EXPECT_EQ(Errors(Edited("</robot>", loop)),
            "two.urdf:19: error: joint 'xy' <child>: link 'y' is in a cycle of joints (a robot is a tree)\n"
            "two.urdf:20: error: joint 'yx' <child>: link 'x' is in a cycle of joints (a robot is a tree)\n");
  const std::string unconnected = R"(  <link name="loose"/>
</robot>)";
  EXPECT_EQ(Errors(Edited("</robot>", unconnected)),
            "two.urdf:18: error: link 'loose': no joint connects it to the rest of the robot (link 'base' is the "
            "root; a robot is one tree)\n");
  const std::string second = R"(  <joint name="k" type="fixed"><parent link="base"/><child link="arm"/></joint>
</robot>)";
  EXPECT_EQ(Errors(Edited("</robot>", second)),
            "two.urdf:18: error: joint 'k' <child>: link 'arm' is already the child of joint 'j' (line 14): a link "
            "has one parent\n");
  EXPECT_EQ(Errors(Edited("<link name=\"arm\">", "<link name=\"base\">")),
            "two.urdf:10: error: link 'base': defined twice (first on line 3)\n"
            "two.urdf:14: error: joint 'j' <child>: link 'arm' does not exist\n");
}

/// A scratch folder per test, removed afterwards.
class UrdfFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pushgrasp_urdf_files_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Errors(const fs::path& urdf) {
    return testing::Joined(testing::DiagnosticsOf([&] { LoadUrdf(urdf); }));
  }
  fs::path dir_;
};

// Item 10: a FIFO as the URDF hung forever; now it is refused at once (the test would hang).
TEST_F(UrdfFileTest, AFifoAsTheUrdfIsRefusedAtOnce) {
  const fs::path fifo = dir_ / "robot.urdf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(Errors(fifo), fifo.string() + ": error: cannot read the URDF file: it is a FIFO\n");
  EXPECT_EQ(Errors(dir_), dir_.string() + ": error: cannot read the URDF file: it is a directory\n");
}

TEST_F(UrdfFileTest, AFifoAsACollisionMeshIsRefusedAtOnce) {
  ASSERT_EQ(::mkfifo((dir_ / "arm.stl").c_str(), 0600), 0);
  std::ofstream(dir_ / "robot.urdf") << testing::EditedOnce(
      kTwoLinks, "<cylinder radius=\"0.02\" length=\"0.2\"/>", "<mesh filename=\"arm.stl\"/>", "URDF");
  EXPECT_EQ(Errors(dir_ / "robot.urdf"), (dir_ / "robot.urdf").string() +
                                             ":11: error: link 'arm' collision: cannot read the mesh file '" +
                                             (dir_ / "arm.stl").string() + "': it is a FIFO\n");
}

TEST_F(UrdfFileTest, FilesAboveTheLimitsAreRefusedUnread) {
  const fs::path urdf = dir_ / "huge.urdf";
  std::ofstream(urdf) << kTwoLinks;
  fs::resize_file(urdf, kMaxUrdfFileBytes + 1);  // sparse: no disk used
  EXPECT_EQ(Errors(urdf), urdf.string() + ": error: the URDF file is larger than 16 MiB\n");
  std::ofstream(dir_ / "arm.stl") << "solid x\nendsolid x\n";
  fs::resize_file(dir_ / "arm.stl", kMaxMeshFileBytes + 1);
  std::ofstream(dir_ / "robot.urdf") << testing::EditedOnce(
      kTwoLinks, "<cylinder radius=\"0.02\" length=\"0.2\"/>", "<mesh filename=\"arm.stl\"/>", "URDF");
  EXPECT_EQ(Errors(dir_ / "robot.urdf"), (dir_ / "robot.urdf").string() +
                                             ":11: error: link 'arm' collision: the mesh file '" +
                                             (dir_ / "arm.stl").string() + "' is larger than 64 MiB\n");
}

}  // namespace
}  // namespace pushgrasp::robot
