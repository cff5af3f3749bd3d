#pragma once
/// Mesh files (STL binary and ASCII, OBJ, COLLADA and whatever else assimp reads) as one
/// triangle mesh, in the file's frame with node transforms applied.

#include <filesystem>

#include "geometry/mesh.hpp"

namespace pushgrasp::robot {

/// Loads every mesh of the file, triangulated, identical vertices merged, node transforms
/// applied, then scaled componentwise by `scale` (URDF <mesh scale>; a reflection is rewound).
/// Throws std::invalid_argument naming the path and assimp's reason if the file is missing,
/// unreadable, or holds no triangles.
geometry::TriangleMesh LoadMeshFile(const std::filesystem::path& path,
                                    const geometry::Vec3& scale = geometry::Vec3::Ones());

}  // namespace pushgrasp::robot
