#include "robot/mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <map>
#include <stdexcept>

namespace pushgrasp::robot {

namespace {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

void AppendNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent, geometry::TriangleMesh* out) {
  const Eigen::Matrix4d here = parent * ToEigen(node.mTransformation);
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const int base = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out->vertices.push_back((here * Eigen::Vector4d(p.x, p.y, p.z, 1)).head<3>());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left over by the triangulation
      out->triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) AppendNode(scene, *node.mChildren[c], here, out);
}

/// Merges vertices at exactly the same position and drops triangles that collapse: assimp keeps
/// STL's per-face normals as vertex attributes, so its own joining leaves every facet separate.
geometry::TriangleMesh Welded(const geometry::TriangleMesh& mesh) {
  geometry::TriangleMesh out;
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const geometry::Vec3& v = mesh.vertices[i];
    const auto [it, added] = index_of.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(out.vertices.size()));
    if (added) out.vertices.push_back(v);
    remap[i] = it->second;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> u = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) out.triangles.push_back(u);
  }
  return out;
}

}  // namespace

geometry::TriangleMesh LoadMeshFile(const std::filesystem::path& path, const geometry::Vec3& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::invalid_argument("mesh file '" + path.string() + "' does not exist");
  }
  if (!scale.allFinite() || (scale.array() == 0).any()) {
    throw std::invalid_argument("mesh scale for '" + path.string() + "' must be finite and non-zero");
  }
  Assimp::Importer importer;
  // COLLADA files often say Y is up; keep the file's own axes, as URDF tools do.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::invalid_argument("assimp cannot read mesh '" + path.string() + "': " + importer.GetErrorString());
  }
  geometry::TriangleMesh mesh;
  AppendNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), &mesh);
  if (mesh.triangles.empty()) throw std::invalid_argument("mesh '" + path.string() + "' has no triangles");
  for (geometry::Vec3& v : mesh.vertices) v = v.cwiseProduct(scale);
  if (scale.prod() < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  mesh = Welded(mesh);
  mesh.CheckInvariants();
  return mesh;
}

}  // namespace pushgrasp::robot
