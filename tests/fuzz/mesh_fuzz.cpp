// Collision meshes (robot/mesh_loader.hpp), one target per format (PUSHGRASP_FUZZ_MESH_FILE names
// the file, and so the format): refused (std::invalid_argument or InputError), or accepted as a
// mesh with triangles, finite vertices and a volume (not flat), which is what the collision
// queries need.

#include <Eigen/Eigenvalues>

#include <stdexcept>
#include <string>

#include "robot/mesh_loader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

/// True if the vertices span three dimensions: the smallest principal extent is not negligible.
bool SpansVolume(const pushgrasp::geometry::TriangleMesh& mesh) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) mean += v;
  mean /= static_cast<double>(mesh.vertices.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& v : mesh.vertices) scatter += (v - mean) * (v - mean).transpose();
  const Eigen::Vector3d extents = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  return extents(0) > 1e-18 * extents(2);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pushgrasp;
  const auto loaded = fuzz::Loaded<std::invalid_argument>(
      [&] { return robot::ParseMesh(fuzz::Text(data, size), PUSHGRASP_FUZZ_MESH_FILE, {1, 1, 1}); });
  if (!loaded) return 0;
  const geometry::TriangleMesh& mesh = *loaded;
  fuzz::Check(!mesh.triangles.empty(), "no triangles");
  for (const geometry::Vec3& v : mesh.vertices) fuzz::Check(v.allFinite(), "a vertex is not finite");
  fuzz::Check(SpansVolume(mesh), "the mesh is flat");
  return 0;
}
