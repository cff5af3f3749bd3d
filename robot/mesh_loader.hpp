#pragma once
/// Mesh files (STL binary and ASCII, OBJ, COLLADA, PLY; read by assimp) as one
/// triangle mesh, in the file's frame with node transforms applied, checked to be usable as
/// collision geometry: finite, within kMaxRobotLength of its origin, and not flat.

#include <cstddef>
#include <filesystem>
#include <string>

#include "geometry/mesh.hpp"

namespace pushgrasp::robot {

/// The largest mesh file read (64 MiB: about 1.3 million triangles of binary STL).
inline constexpr std::size_t kMaxMeshFileBytes = std::size_t{64} << 20;

/// The mesh in `bytes`, a file of the format `file_name`'s extension names (".stl", ".obj",
/// ".dae" or ".ply", in any case; the name is also used in messages). Every mesh of the file,
/// triangulated, node transforms applied, then scaled componentwise by `scale` (URDF
/// <mesh scale>; a reflection is rewound); vertices at identical positions merged, and vertices
/// no triangle uses dropped. The file is parsed from memory only: assimp opens no file, so
/// references to other files (an OBJ's material library, textures) are not followed.
/// Throws std::invalid_argument naming `file_name` and the reason if assimp cannot read the
/// bytes, the extension is missing or not one of those four, a COLLADA index list holds more
/// than digits (assimp would loop until memory runs out), there are no triangles, a vertex is
/// not finite, the scale is not finite and non-zero, a coordinate exceeds
/// limits::kMaxRobotLength, or the mesh is flat: all its vertices within limits::kMinRobotSize
/// of one plane (or line, or point), so that it encloses no volume and its projections can be
/// collinear. Never throws anything else for any bytes (as far as assimp's readers allow).
/// Cost: assimp's import, then O(n log n) in the vertices.
geometry::TriangleMesh ParseMesh(const std::string& bytes, const std::string& file_name,
                                 const geometry::Vec3& scale);

/// ParseMesh of the file at `path`, read as a regular file of at most kMaxMeshFileBytes
/// (pushgrasp::ReadInputFile). Throws InputError (naming the path) if it cannot be read, and
/// std::invalid_argument as ParseMesh does.
geometry::TriangleMesh LoadMeshFile(const std::filesystem::path& path,
                                    const geometry::Vec3& scale = geometry::Vec3::Ones());

}  // namespace pushgrasp::robot
