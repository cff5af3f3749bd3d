// URDF loading: every joint type and mimic joints, package:// URIs through a search path and
// through a package map (folder named differently from its package), mesh formats and scales,
// primitives as outer meshes, missing visual meshes as warnings, and each bad input reported
// with its file and line.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "robot/mesh_loader.hpp"
#include "robot/primitive_meshes.hpp"
#include "robot/urdf_loader.hpp"
#include "support/diagnostics.hpp"

namespace pushgrasp::robot {
namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = fs::path(PUSHGRASP_TEST_DATA_DIR) / "robots";

PackagePaths SearchPath() { return {{}, {kFixtures / "packages"}}; }

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The line of the first occurrence of `needle` in `text` (1-based).
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

class UrdfLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pushgrasp_urdf_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    base_ = ReadText(kFixtures / "small_arm.urdf");
    // Copies live elsewhere: make the fixture's relative mesh paths absolute.
    for (const std::string name : {"cube_mm.obj", "cube_binary.stl"}) {
      base_ = testing::EditedOnce(base_, "filename=\"" + name, "filename=\"" + (kFixtures / name).string(), "URDF");
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `text` as small_arm.urdf in the temporary folder and loads it.
  LoadedRobot Load(const std::string& text, const PackagePaths& packages = SearchPath()) {
    std::ofstream(Path()) << text;
    return LoadUrdf(Path(), packages);
  }
  /// The diagnostics loading `text` throws, as text.
  std::string Errors(const std::string& text) {
    return testing::Joined(testing::DiagnosticsOf([&] { Load(text); }));
  }
  std::string Path() const { return (dir_ / "small_arm.urdf").string(); }
  std::string Edited(const std::string& from, const std::string& to) const {
    return testing::EditedOnce(base_, from, to, "URDF");
  }

  fs::path dir_;
  std::string base_;
};

double Volume(const RobotModel& model, const std::string& link) {
  const Link* l = model.FindLink(link);
  EXPECT_NE(l, nullptr) << link;
  EXPECT_TRUE(l->collision.IsClosed()) << link;
  return l->collision.SignedVolume();
}

TEST_F(UrdfLoaderTest, LoadsEveryJointTypeMimicJointsAndLimits) {
  const LoadedRobot robot = LoadUrdf(kFixtures / "small_arm.urdf", SearchPath());
  const RobotModel& m = robot.model;
  EXPECT_EQ(m.name, "small_arm");
  EXPECT_EQ(m.root_link, "base");
  EXPECT_EQ(m.links.size(), 8u);
  ASSERT_EQ(m.joints.size(), 7u);
  EXPECT_EQ(m.FindJoint("j1")->type, JointType::kRevolute);
  EXPECT_EQ(m.FindJoint("j3")->type, JointType::kPrismatic);
  EXPECT_EQ(m.FindJoint("j4")->type, JointType::kContinuous);
  EXPECT_EQ(m.FindJoint("tool_joint")->type, JointType::kFixed);
  EXPECT_DOUBLE_EQ(m.FindJoint("j2")->lower, -1);
  EXPECT_DOUBLE_EQ(m.FindJoint("j2")->upper, 1.5);
  EXPECT_DOUBLE_EQ(m.FindJoint("j1")->max_velocity, 1.5);
  EXPECT_TRUE(std::isinf(m.FindJoint("j4")->lower) && std::isinf(m.FindJoint("j4")->upper));
  EXPECT_NEAR(m.FindJoint("j2")->axis.norm(), 1.0, 1e-15);  // given as (0, 0, 2)
  const Joint* mimic = m.FindJoint("finger_b_joint");
  ASSERT_TRUE(mimic->mimic.has_value());
  EXPECT_EQ(mimic->mimic->joint, "finger_a_joint");
  EXPECT_DOUBLE_EQ(mimic->mimic->multiplier, -1);
  EXPECT_FALSE(m.FindJoint("finger_a_joint")->mimic.has_value());
}

TEST_F(UrdfLoaderTest, MeshFormatsScalesAndPrimitivesGiveClosedMeshesOfTheRightSize) {
  const RobotModel m = LoadUrdf(kFixtures / "small_arm.urdf", SearchPath()).model;
  EXPECT_NEAR(Volume(m, "base"), 0.2 * 0.2 * 0.1, 1e-12);       // <box>
  EXPECT_NEAR(Volume(m, "link1"), 0.1 * 0.1 * 0.5, 1e-9);       // ASCII STL, upper-case .STL, package://
  EXPECT_NEAR(Volume(m, "link2"), 0.4 * 0.1 * 0.1, 1e-9);       // OBJ in millimetres, scale 1e-4
  EXPECT_NEAR(Volume(m, "slider"), 0.05 * 0.05 * 0.05, 1e-9);   // binary STL
  // Primitives are outer bounds: at least the true volume, and not much more.
  const double cylinder = M_PI * 0.03 * 0.03 * 0.1, sphere = 4.0 / 3 * M_PI * 1e-6;
  EXPECT_GE(Volume(m, "wrist"), cylinder);
  EXPECT_LE(Volume(m, "wrist"), 1.03 * cylinder);
  EXPECT_GE(Volume(m, "finger_a"), sphere);
  EXPECT_LE(Volume(m, "finger_a"), 1.2 * sphere);
  // The collision origin is applied: link1's box spans z in [0, 0.5].
  const Eigen::AlignedBox3d bounds = m.FindLink("link1")->collision.Bounds();
  EXPECT_NEAR(bounds.min().z(), 0.0, 1e-9);
  EXPECT_NEAR(bounds.max().z(), 0.5, 1e-9);
  EXPECT_TRUE(m.FindLink("tool")->collision.triangles.empty());
}

TEST_F(UrdfLoaderTest, PrimitiveMeshesContainTheirPrimitives) {
  const geometry::TriangleMesh cylinder = CylinderPrimitiveMesh(0.05, 0.2, 12);
  const geometry::TriangleMesh sphere = SpherePrimitiveMesh(0.05, 12);
  for (const geometry::TriangleMesh* mesh : {&cylinder, &sphere}) {
    ASSERT_TRUE(mesh->IsClosed());
    // Every face plane is at least the radius from the centre (the primitive is inside).
    for (const auto& t : mesh->triangles) {
      const geometry::Vec3 &a = mesh->vertices[t[0]], &b = mesh->vertices[t[1]], &c = mesh->vertices[t[2]];
      const geometry::Vec3 n = (b - a).cross(c - a).normalized();
      const double distance = n.dot(a);
      EXPECT_GT(distance, 0) << "faces point outwards";
      if (mesh == &sphere || std::abs(n.z()) < 0.5) {
        EXPECT_GE(distance, 0.05 - 1e-12);
      }
    }
  }
}

TEST_F(UrdfLoaderTest, PackageMapResolvesAFolderNamedDifferentlyFromItsPackage) {
  const PackagePaths map{{{"fixture_meshes", kFixtures / "packages" / "fixture_folder"}}, {}};
  const RobotModel m = Load(base_, map).model;
  EXPECT_NEAR(Volume(m, "link1"), 0.1 * 0.1 * 0.5, 1e-9);
  EXPECT_EQ(ResolveMeshUri("package://fixture_meshes/meshes/CUBE.STL", "/elsewhere", map),
            kFixtures / "packages" / "fixture_folder" / "meshes" / "CUBE.STL");
  EXPECT_EQ(ResolveMeshUri("meshes/a.stl", "/robots", map), fs::path("/robots/meshes/a.stl"));
  EXPECT_EQ(ResolveMeshUri("file:///abs/a.stl", "/robots", map), fs::path("/abs/a.stl"));
  EXPECT_THROW(ResolveMeshUri("http://example.com/a.stl", "/robots", map), std::invalid_argument);
  EXPECT_THROW(ResolveMeshUri("package://fixture_meshes", "/robots", map), std::invalid_argument);
}

TEST_F(UrdfLoaderTest, MissingVisualMeshIsAWarningWithItsLine) {
  const LoadedRobot robot = Load(base_);
  ASSERT_EQ(robot.warnings.size(), 1u);
  EXPECT_EQ(robot.warnings[0], Path() + ":" + std::to_string(LineOf(base_, "meshes/link1_fine.dae")) +
                                   ": warning: link 'link1': visual mesh 'meshes/link1_fine.dae' does not exist "
                                   "(visuals are not used)");
}

TEST_F(UrdfLoaderTest, EachBadInputIsReportedWithFileAndLine) {
  struct Case {
    std::string text;
    std::string needle;   // the line that is reported
    std::string message;  // part of the message
  };
  const std::string j1 = "<joint name=\"j1\" type=\"revolute\">";
  const std::vector<Case> cases = {
      {Edited("<link name=\"tool\"/>", "<link name=tool/>"), "<link name=tool/>", "malformed XML: "},
      {Edited(j1, "<joint name=\"j1\" type=\"revolving\">"), "<joint name=\"j1\"", "joint 'j1': unknown joint type 'revolving'"},
      {Edited(j1, "<joint name=\"j1\" type=\"floating\">"), "<joint name=\"j1\"", "type 'floating' is not supported"},
      {Edited("cube_mm.obj", "cube_gone.obj"), "cube_gone.obj", "link 'link2' collision: cannot open the mesh file"},
      {Edited("cube_binary.stl\" scale", "not_a_mesh.stl\" scale"), "not_a_mesh.stl", "assimp cannot read mesh"},
      {Edited("package://fixture_meshes/", "package://no_such_package/"), "no_such_package", "unknown package 'no_such_package'"},
      {Edited("<parent link=\"slider\"/>", "<parent link=\"nowhere\"/>"), "<parent link=\"nowhere\"/>",
       "joint 'j4' <parent>: link 'nowhere' does not exist"},
      {Edited("<mimic joint=\"finger_a_joint\"", "<mimic joint=\"finger_c_joint\""), "<joint name=\"finger_b_joint\"",
       "mimics 'finger_c_joint', which does not exist"},
      {Edited("lower=\"-1\" upper=\"1.5\"", "lower=\"1\" upper=\"-1.5\""), "lower=\"1\" upper=\"-1.5\"",
       "joint 'j2' <limit>: lower (1) is above upper (-1.5)"},
      {Edited("<box size=\"0.2 0.2 0.1\"/>", "<box size=\"0 0.2 0.1\"/>"), "<box size=\"0 0.2 0.1\"/>",
       "link 'base' <collision> <geometry> <box>: size values must be in [0.0001, 10] m, got 0"},
  };
  for (const Case& c : cases) {
    const std::string errors = Errors(c.text);
    const std::string located = Path() + ":" + std::to_string(LineOf(c.text, c.needle)) + ": error: ";
    EXPECT_NE(errors.find(located), std::string::npos) << "expected '" << located << "' in:\n" << errors;
    EXPECT_NE(errors.find(c.message), std::string::npos) << "expected '" << c.message << "' in:\n" << errors;
    // A contract of ours that the file breaks is the file's problem, told without our source line.
    EXPECT_EQ(errors.find("(requires `"), std::string::npos) << errors;
  }
  const std::string missing = testing::Joined(testing::DiagnosticsOf([&] { LoadUrdf(dir_ / "absent.urdf"); }));
  EXPECT_NE(missing.find("absent.urdf: error: cannot open the URDF file: No such file or directory"), std::string::npos)
      << missing;
}

TEST_F(UrdfLoaderTest, AllMeshProblemsAreReportedTogether) {
  std::string text = Edited("cube_mm.obj", "cube_gone.obj");
  text = testing::EditedOnce(text, "package://fixture_meshes/", "package://no_such_package/", "URDF");
  const std::vector<pushgrasp::Diagnostic> d = testing::DiagnosticsOf([&] { Load(text); });
  EXPECT_EQ(d.size(), 2u) << testing::Joined(d);
}

TEST(MeshLoaderTest, ColladaFilesLoadWithTheirNodeTransforms) {
  const geometry::TriangleMesh cube = LoadMeshFile(kFixtures / "cube.dae", {0.1, 0.2, 0.3});
  EXPECT_TRUE(cube.IsClosed());
  EXPECT_NEAR(cube.SignedVolume(), 0.1 * 0.2 * 0.3, 1e-12);
  // The node moves the unit cube up by 0.5 before the scale: z in [0, 1] * 0.3.
  EXPECT_NEAR(cube.Bounds().min().z(), 0.0, 1e-12);
  EXPECT_NEAR(cube.Bounds().max().z(), 0.3, 1e-12);
}

TEST(MeshLoaderTest, UnreadableAndMissingFilesNameThePath) {
  try {
    LoadMeshFile(kFixtures / "not_a_mesh.stl");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not_a_mesh.stl"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadMeshFile(kFixtures / "absent.obj"), InputError);
  EXPECT_THROW(LoadMeshFile(kFixtures / "cube_mm.obj", {1, 0, 1}), std::invalid_argument);
  // A reflecting scale keeps the mesh outward.
  EXPECT_GT(LoadMeshFile(kFixtures / "cube_mm.obj", {-1e-3, 1e-3, 1e-3}).SignedVolume(), 0);
}

}  // namespace
}  // namespace pushgrasp::robot
