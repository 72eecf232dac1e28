// Reading triangle meshes of any common format (STL, OBJ, DAE, PLY, glTF, ... through assimp)
// and writing them as OBJ files MuJoCo loads. Robot descriptions name meshes MuJoCo cannot
// read (ROS packages use COLLADA for visuals), and collision meshes that are not convex.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/pose.h"

namespace jist {

/// One triangle mesh in the file's frame, in metres where the format says its unit (COLLADA's
/// <unit meter>), else in the file's own numbers.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  /// The material's diffuse colour and opacity, when the file gives one.
  std::optional<std::array<double, 4>> rgba;
};

/// How ReadMeshFile groups the file's meshes.
enum class MeshGrouping {
  kMerged,      ///< one mesh of everything (a collision shape)
  kByMaterial,  ///< one mesh per material, with its colour (visuals)
};

/// Reads every triangle of the file, with the transforms of its scene graph applied. Up-axis
/// declarations are ignored: a robot description's mesh is in its link's frame as written,
/// as ROS tools read it. Points and lines are dropped. Throws InputError naming the file when
/// it cannot be read or holds no triangle.
std::vector<TriangleMesh> ReadMeshFile(const std::filesystem::path& file, MeshGrouping grouping);

/// The volume a closed mesh encloses (divergence theorem); meaningful only when IsClosed.
double EnclosedVolume(const TriangleMesh& mesh);

/// True when every edge is shared by exactly two triangles, once in each direction: a
/// watertight, consistently oriented surface.
bool IsClosed(const TriangleMesh& mesh);

/// The OBJ text of the mesh (vertices and faces only).
std::string ObjText(const TriangleMesh& mesh);

}  // namespace jist
