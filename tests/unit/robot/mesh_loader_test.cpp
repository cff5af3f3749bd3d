// Mesh files as collision geometry (issue 10, items 3 and 10): every vertex finite (not only the
// first), no flat, collinear or point meshes (they ended in "internal error: ConvexHullOf: the
// points are collinear" when the arm was drawn or its thinnest body measured), coordinates in
// range; bytes parsed from memory only (assimp opens no file itself, not even an OBJ's material
// library); and whatever the bytes, nothing but std::invalid_argument comes out.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "geometry/errors/diagnostics.hpp"
#include "robot/mesh_loader.hpp"

namespace pushgrasp::robot {
namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = fs::path(PUSHGRASP_TEST_DATA_DIR) / "robots";

/// The message ParseMesh throws, or "" if it loads.
std::string ErrorOf(const std::string& bytes, const std::string& name, const geometry::Vec3& scale = {1, 1, 1}) {
  try {
    ParseMesh(bytes, name, scale);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// A tetrahedron as an OBJ, with `fourth` as its last vertex.
std::string Tetrahedron(const std::string& fourth) {
  return "v 0 0 0\nv 1 0 0\nv 0 1 0\nv " + fourth + "\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
}

std::string AsciiStlFacet(const std::string& a, const std::string& b, const std::string& c) {
  return "facet normal 0 0 1\n outer loop\n  vertex " + a + "\n  vertex " + b + "\n  vertex " + c +
         "\n endloop\nendfacet\n";
}

TEST(MeshLoaderTest, ATetrahedronLoads) {
  const geometry::TriangleMesh mesh = ParseMesh(Tetrahedron("0 0 1"), "t.obj", {0.1, 0.1, 0.1});
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_TRUE(mesh.IsClosed());
  EXPECT_NEAR(mesh.SignedVolume(), 1e-3 / 6, 1e-15);
}

TEST(MeshLoaderTest, ANonFiniteLaterVertexIsRefused) {
  EXPECT_EQ(ErrorOf(Tetrahedron("0 nan 1"), "t.obj"), "mesh 't.obj' has a vertex that is not finite: (0, nan, 1)");
  const std::string stl = "solid s\n" + AsciiStlFacet("0 0 0", "1 0 0", "0 1 0") +
                          AsciiStlFacet("0 0 0", "0 1 0", "0 0 inf") + "endsolid s\n";
  EXPECT_EQ(ErrorOf(stl, "s.stl"), "mesh 's.stl' has a vertex that is not finite: (0, 0, inf)");
}

TEST(MeshLoaderTest, MeshesWithoutVolumeAreRefused) {
  EXPECT_EQ(ErrorOf(Tetrahedron("1 1 0"), "flat.obj"),
            "mesh 'flat.obj' is flat: all its vertices lie within 0 m of one plane (a collision mesh must enclose a "
            "volume at least 0.0001 m thick)");
  EXPECT_EQ(ErrorOf(Tetrahedron("0 0 1"), "thin.obj", {1, 1, 5e-5}),
            "mesh 'thin.obj' is flat: all its vertices lie within 5e-05 m of one plane (a collision mesh must enclose "
            "a volume at least 0.0001 m thick)");
  EXPECT_EQ(ErrorOf("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 1 3 4\n", "line.obj"),
            "mesh 'line.obj' is collinear: all its vertices lie within 0 m of one line (a collision mesh must enclose "
            "a volume at least 0.0001 m thick)");
  // The bound is for thickness, not size: a small solid loads.
  EXPECT_EQ(ErrorOf(Tetrahedron("0 0 1"), "small.obj", {1e-3, 1e-3, 1e-3}), "");
}

TEST(MeshLoaderTest, CoordinatesBeyondTheRobotLimitAreRefused) {
  EXPECT_EQ(ErrorOf(Tetrahedron("0 0 1"), "mm.obj", {1000, 1000, 1000}),
            "mesh 'mm.obj' has a vertex at (0, 1000, 0): coordinates must be within [-10, 10] m (a mesh in millimetres "
            "needs scale=\"0.001 0.001 0.001\")");
}

TEST(MeshLoaderTest, BadNamesScalesAndEmptyFilesAreRefused) {
  EXPECT_EQ(ErrorOf(Tetrahedron("0 0 1"), "noextension"),
            "mesh 'noextension' has no file extension (the format is read from it: .stl, .obj, .dae, ...)");
  EXPECT_EQ(ErrorOf("", "e.stl"), "mesh 'e.stl' is empty");
  EXPECT_EQ(ErrorOf(Tetrahedron("0 0 1"), "t.obj", {1, 0, 1}),
            "mesh scale for 't.obj' must be finite and non-zero, got (1, 0, 1)");
  EXPECT_EQ(ErrorOf("v 0 0 0\n", "p.obj").rfind("assimp cannot read mesh 'p.obj'", 0), 0u) << ErrorOf("v 0 0 0\n", "p.obj");
}

// One wrong byte in a COLLADA index list made assimp append zeros until memory ran out (found
// by the garbage test below: 18 GB and 75 s, then std::bad_alloc).
TEST(MeshLoaderTest, ACorruptColladaIndexListIsRefusedBeforeAssimpReadsIt) {
  std::ifstream in(kFixtures / "cube.dae", std::ios::binary);
  std::string dae((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = dae.find("0 1 5 0 5 4");
  ASSERT_NE(at, std::string::npos);
  dae[at + 4] = 'x';
  EXPECT_EQ(ErrorOf(dae, "cube.dae"), "mesh 'cube.dae': the COLLADA <p> on line 20 holds 'x', not only indices");
  dae[at + 4] = static_cast<char>(0xf8);
  EXPECT_EQ(ErrorOf(dae, "cube.dae"), "mesh 'cube.dae': the COLLADA <p> on line 20 holds byte 0xf8, not only indices");
}

TEST(MeshLoaderTest, TheFormatComesFromTheExtensionInAnyCase) {
  EXPECT_EQ(ErrorOf(Tetrahedron("0 0 1"), "t.3ds"), "mesh 't.3ds': the format '.3ds' is not read (STL, OBJ, COLLADA .dae or PLY)");
  std::ifstream in(kFixtures / "cube_binary.stl", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const geometry::TriangleMesh upper = ParseMesh(bytes, "CUBE.STL", {1, 1, 1});
  EXPECT_TRUE(upper.IsClosed());
  EXPECT_EQ(upper.vertices.size(), 8u);
}

// assimp reading from memory still opened other files through the default file system: an
// OBJ naming a FIFO as its material library hung. The test would hang without the fix.
TEST(MeshLoaderTest, AMaterialLibraryIsNotOpened) {
  const fs::path dir = fs::temp_directory_path() / ("pushgrasp_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "materials.mtl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string obj = "mtllib " + fifo.string() + "\nusemtl m\n" + Tetrahedron("0 0 1");
  EXPECT_EQ(ParseMesh(obj, (dir / "t.obj").string(), {1, 1, 1}).triangles.size(), 4u);
  std::ofstream(dir / "t.obj") << obj;
  EXPECT_EQ(LoadMeshFile(dir / "t.obj").triangles.size(), 4u);
  try {
    LoadMeshFile(fifo);
    ADD_FAILURE() << "a FIFO was read as a mesh";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), fifo.string() + ": error: cannot read the mesh file '" + fifo.string() +
                                         "': it is a FIFO");
  }
  fs::remove_all(dir);
}

// Whatever the bytes: a mesh or std::invalid_argument, never another exception or a crash.
TEST(MeshLoaderTest, GarbageGivesOnlyInvalidArgument) {
  std::vector<std::string> seeds = {Tetrahedron("0 0 1"),
                                    "solid s\n" + AsciiStlFacet("0 0 0", "1 0 0", "0 1 0") + "endsolid s\n"};
  for (const char* fixture : {"cube_binary.stl", "cube.dae", "cube_mm.obj"}) {
    std::ifstream in(kFixtures / fixture, std::ios::binary);
    seeds.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  std::mt19937_64 random(20261212);
  int loaded = 0, refused = 0;
  for (const std::string& seed : seeds) {
    for (int k = 0; k < 40; ++k) {
      std::string bytes = seed;
      if (k % 4 == 0) bytes.resize(random() % (bytes.size() + 1));  // truncated
      const int flips = 1 + static_cast<int>(random() % 8);
      for (int f = 0; f < flips && !bytes.empty(); ++f) bytes[random() % bytes.size()] = static_cast<char>(random());
      for (const char* name : {"m.stl", "m.obj", "m.dae", "m.ply"}) {
        try {
          ParseMesh(bytes, name, {1e-3, 1e-3, 1e-3});
          ++loaded;
        } catch (const std::invalid_argument&) {
          ++refused;
        }
      }
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace pushgrasp::robot
