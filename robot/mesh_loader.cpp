#include "robot/mesh_loader.hpp"

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <map>
#include <sstream>
#include <stdexcept>

#include "geometry/errors/input_file.hpp"
#include "geometry/physical_limits.hpp"

namespace pushgrasp::robot {

namespace {

using geometry::TriangleMesh;
using geometry::Vec3;

std::string FormatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string FormatPoint(const Vec3& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ", " + FormatNumber(p.z()) + ")";
}

/// A file system without files: assimp's readers find nothing beside the bytes they are given
/// (no material library, texture or external reference is opened, so none can block or leak).
class NoFiles : public Assimp::IOSystem {
 public:
  bool Exists(const char*) const override { return false; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char*, const char*) override { return nullptr; }
  void Close(Assimp::IOStream* stream) override { delete stream; }
};

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

/// Every triangle of the scene's node tree with its node transforms, walked without recursion
/// (a file may nest nodes deeply); indices are checked, not trusted.
TriangleMesh SceneTriangles(const aiScene& scene, const std::string& name) {
  TriangleMesh out;
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack = {{scene.mRootNode, Eigen::Matrix4d::Identity()}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const Eigen::Matrix4d here = parent * ToEigen(node->mTransformation);
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= scene.mNumMeshes || scene.mMeshes[node->mMeshes[k]] == nullptr) {
        throw std::invalid_argument("mesh '" + name + "' refers to a mesh it does not hold");
      }
      const aiMesh& mesh = *scene.mMeshes[node->mMeshes[k]];
      if (mesh.mNumVertices > 0 && mesh.mVertices == nullptr) continue;
      const std::size_t base = out.vertices.size();
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& p = mesh.mVertices[v];
        const Vec3 file(p.x, p.y, p.z);
        // Checked as written (a transform would spread a NaN to every coordinate).
        if (!file.allFinite()) throw std::invalid_argument("mesh '" + name + "' has a vertex that is not finite: " + FormatPoint(file));
        out.vertices.push_back((here * file.homogeneous()).head<3>());
      }
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3 || face.mIndices == nullptr) continue;  // points and lines left by the triangulation
        std::array<int, 3> t{};
        for (int i = 0; i < 3; ++i) {
          if (face.mIndices[i] >= mesh.mNumVertices) {
            throw std::invalid_argument("mesh '" + name + "' has a face with a vertex index out of range");
          }
          t[static_cast<std::size_t>(i)] = static_cast<int>(base + face.mIndices[i]);
        }
        out.triangles.push_back(t);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      if (node->mChildren[c] != nullptr) stack.emplace_back(node->mChildren[c], here);
    }
  }
  return out;
}

/// Merges vertices at exactly the same position, drops triangles that collapse and vertices no
/// triangle uses: assimp keeps STL's per-face normals as vertex attributes, so its own joining
/// leaves every facet separate.
TriangleMesh Welded(const TriangleMesh& mesh) {
  TriangleMesh out;
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> remap(mesh.vertices.size(), -1);
  const auto index = [&](int i) {
    int& mapped = remap[static_cast<std::size_t>(i)];
    if (mapped < 0) {
      const Vec3& v = mesh.vertices[static_cast<std::size_t>(i)];
      const auto [it, added] = index_of.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(out.vertices.size()));
      if (added) out.vertices.push_back(v);
      mapped = it->second;
    }
    return mapped;
  };
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> u = {index(t[0]), index(t[1]), index(t[2])};
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) out.triangles.push_back(u);
  }
  // Vertices of collapsed triangles only: keep the mesh to what its triangles use.
  std::vector<int> used(out.vertices.size(), -1);
  TriangleMesh compact;
  for (const auto& t : out.triangles) {
    std::array<int, 3> u{};
    for (std::size_t i = 0; i < 3; ++i) {
      int& mapped = used[static_cast<std::size_t>(t[i])];
      if (mapped < 0) {
        mapped = static_cast<int>(compact.vertices.size());
        compact.vertices.push_back(out.vertices[static_cast<std::size_t>(t[i])]);
      }
      u[i] = mapped;
    }
    compact.triangles.push_back(u);
  }
  return compact;
}

/// Refuses a mesh that encloses no volume: a = any vertex, b = the farthest from a, c = the
/// farthest from line ab, d = the farthest from plane abc. Every vertex is within |ab| of a,
/// within dist(c, ab) of that line and within dist(d, abc) of that plane, so a mesh refused
/// here is within kMinRobotSize of a point, a line or a plane; one accepted has a tetrahedron
/// of that height, whose projections along any direction have an area well above rounding.
void CheckNotFlat(const TriangleMesh& mesh, const std::string& name) {
  const std::vector<Vec3>& v = mesh.vertices;
  const auto farthest = [&](auto distance) {
    std::size_t best = 0;
    double best_distance = -1;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double d = distance(v[i]);
      if (d > best_distance) {
        best = i;
        best_distance = d;
      }
    }
    return std::pair{best, best_distance};
  };
  const double min = limits::kMinRobotSize;
  const std::string why = " (a collision mesh must enclose a volume at least " + FormatNumber(min) + " m thick)";
  const Vec3 a = v[0];
  const auto [ib, span] = farthest([&](const Vec3& p) { return (p - a).norm(); });
  if (span < min) {
    throw std::invalid_argument("mesh '" + name + "' is a point: all its vertices lie within " + FormatNumber(span) +
                                " m of " + FormatPoint(a) + why);
  }
  const Vec3 u = (v[ib] - a) / span;
  const auto [ic, width] = farthest([&](const Vec3& p) { return (p - a - (p - a).dot(u) * u).norm(); });
  if (width < min) {
    throw std::invalid_argument("mesh '" + name + "' is collinear: all its vertices lie within " +
                                FormatNumber(width) + " m of one line" + why);
  }
  const Vec3 n = u.cross(v[ic] - a).normalized();
  const auto [id, thickness] = farthest([&](const Vec3& p) { return std::abs((p - a).dot(n)); });
  if (thickness < min) {
    throw std::invalid_argument("mesh '" + name + "' is flat: all its vertices lie within " + FormatNumber(thickness) +
                                " m of one plane" + why);
  }
}

/// The formats read: the ones URDFs use. assimp has dozens more importers, each more surface
/// for a hostile file to find a hang or a crash in.
const std::vector<std::string>& Formats() {
  static const std::vector<std::string> formats = {"stl", "obj", "dae", "ply"};
  return formats;
}

/// assimp 5.2's COLLADA reader, given an index list (<p>, <vcount>, <v>, <h>) that holds a
/// character other than a digit or a space, stops advancing and appends zeros until memory runs
/// out (one wrong byte: 7 GB in 20 s). Such a list is refused before assimp sees it.
void CheckColladaIndexLists(const std::string& bytes, const std::string& name) {
  for (const std::string tag : {"p", "vcount", "v", "h"}) {
    const std::string open = "<" + tag;
    for (std::size_t at = bytes.find(open); at != std::string::npos; at = bytes.find(open, at + 1)) {
      const std::size_t after = at + open.size();
      if (after >= bytes.size() || std::string_view(" \t\r\n>").find(bytes[after]) == std::string_view::npos) continue;
      const std::size_t end = bytes.find('>', after);
      if (end == std::string::npos) return;  // assimp's XML parser refuses the file
      if (bytes[end - 1] == '/') continue;
      for (std::size_t i = end + 1; i < bytes.size() && bytes[i] != '<'; ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (std::isdigit(c) || c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
        const int line = 1 + static_cast<int>(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(i), '\n'));
        char shown[16];
        std::snprintf(shown, sizeof shown, std::isprint(c) ? "'%c'" : "byte 0x%02x", c);
        throw std::invalid_argument("mesh '" + name + "': the COLLADA <" + tag + "> on line " + std::to_string(line) +
                                    " holds " + shown + ", not only indices");
      }
    }
  }
}

TriangleMesh Parse(const std::string& bytes, const std::string& name, const Vec3& scale) {
  if (!scale.allFinite() || (scale.array() == 0).any()) {
    throw std::invalid_argument("mesh scale for '" + name + "' must be finite and non-zero, got " + FormatPoint(scale));
  }
  std::string extension = std::filesystem::path(name).extension().string();
  if (extension.size() < 2) {
    throw std::invalid_argument("mesh '" + name + "' has no file extension (the format is read from it: .stl, .obj, .dae, ...)");
  }
  extension = extension.substr(1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (std::find(Formats().begin(), Formats().end(), extension) == Formats().end()) {
    throw std::invalid_argument("mesh '" + name + "': the format '." + extension +
                                "' is not read (STL, OBJ, COLLADA .dae or PLY)");
  }
  if (bytes.empty()) throw std::invalid_argument("mesh '" + name + "' is empty");
  if (extension == "dae") CheckColladaIndexLists(bytes, name);
  Assimp::Importer importer;
  importer.SetIOHandler(new NoFiles);  // the importer owns it
  // COLLADA files often say Y is up; keep the file's own axes, as URDF tools do.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType,
      extension.c_str());
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::invalid_argument("assimp cannot read mesh '" + name + "': " + importer.GetErrorString());
  }
  TriangleMesh mesh = SceneTriangles(*scene, name);
  if (mesh.triangles.empty()) throw std::invalid_argument("mesh '" + name + "' has no triangles");
  for (Vec3& p : mesh.vertices) p = p.cwiseProduct(scale);
  if (scale.prod() < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  for (const auto& t : mesh.triangles) {
    for (const int i : t) {
      const Vec3& p = mesh.vertices[static_cast<std::size_t>(i)];
      if (!p.allFinite()) throw std::invalid_argument("mesh '" + name + "' has a vertex that is not finite: " + FormatPoint(p));
      if (p.cwiseAbs().maxCoeff() > limits::kMaxRobotLength) {
        throw std::invalid_argument("mesh '" + name + "' has a vertex at " + FormatPoint(p) +
                                    ": coordinates must be within [-" + FormatNumber(limits::kMaxRobotLength) + ", " +
                                    FormatNumber(limits::kMaxRobotLength) +
                                    "] m (a mesh in millimetres needs scale=\"0.001 0.001 0.001\")");
      }
    }
  }
  mesh = Welded(mesh);
  if (mesh.triangles.empty()) throw std::invalid_argument("mesh '" + name + "' has no triangles of three distinct vertices");
  CheckNotFlat(mesh, name);
  mesh.CheckInvariants();
  return mesh;
}

}  // namespace

geometry::TriangleMesh ParseMesh(const std::string& bytes, const std::string& file_name, const geometry::Vec3& scale) {
  try {
    return Parse(bytes, file_name, scale);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    // Memory exhaustion or a reader's own exception: still this file's problem.
    throw std::invalid_argument("cannot read mesh '" + file_name + "': " + e.what());
  }
}

geometry::TriangleMesh LoadMeshFile(const std::filesystem::path& path, const geometry::Vec3& scale) {
  return ParseMesh(ReadInputFile(path.string(), "mesh file '" + path.string() + "'", kMaxMeshFileBytes), path.string(),
                   scale);
}

}  // namespace pushgrasp::robot
