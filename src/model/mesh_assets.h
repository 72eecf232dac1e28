// The mesh files a robot description names, turned into files MuJoCo loads and collides as
// the description means them:
//  - a visual mesh in a format MuJoCo does not read (COLLADA, PLY, glTF, ...) becomes one OBJ
//    per material, with the material's colour, so imported robots render;
//  - a collision mesh that is convex is used as it is (converted to OBJ when MuJoCo cannot
//    read it); one that is not, is decomposed into convex parts with CoACD, because MuJoCo and
//    the planner collide every mesh as its convex hull.
// Converted meshes and decompositions are kept in a cache keyed by the file's content and the
// settings (like the roadmaps), so each is made once.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/convex_decomposition.h"

namespace jist {

struct MeshAssetOptions {
  /// Where converted meshes and decompositions are kept. Empty: CacheDir() / "meshes".
  std::filesystem::path cache_dir;
  DecompositionSettings decomposition;
  /// A closed collision mesh whose volume is at least this fraction of its convex hull's is
  /// convex enough to be its own hull.
  double convex_volume_fraction = 0.98;
};

struct VisualMeshFile {
  std::filesystem::path file;                  ///< absolute
  std::optional<std::array<double, 4>> rgba;   ///< the file's material colour, if it gives one
};

/// The files of a visual mesh: `file` itself when MuJoCo reads its format (STL, OBJ, MSH), else
/// one OBJ per material of it. Appends what was converted to `notes` (may be null). Throws
/// InputError naming the file when it cannot be read.
std::vector<VisualMeshFile> VisualMeshFiles(const std::filesystem::path& file,
                                            const MeshAssetOptions& options,
                                            std::vector<std::string>* notes);

/// The convex pieces a collision mesh collides as: `file` itself when it is convex and MuJoCo
/// reads it, its OBJ conversion when convex in another format, else CoACD's parts. Appends
/// what was converted or decomposed to `notes` (may be null). Throws InputError naming the
/// file when it cannot be read, or when it needs a decomposition and CoACD is missing.
std::vector<std::filesystem::path> CollisionMeshFiles(const std::filesystem::path& file,
                                                      const MeshAssetOptions& options,
                                                      std::vector<std::string>* notes);

/// The volume of the convex hull of the mesh's vertices (MuJoCo's hull); 0 when flat.
double HullVolume(const TriangleMesh& mesh);

}  // namespace jist
