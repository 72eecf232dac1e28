// A mesh object (OBJ or STL with a scale): the convex hull it collides as, its centre of mass
// and the pose it rests in. MuJoCo collides a mesh geom as its convex hull and the planner's
// collision model does the same, so grasps, resting poses and footprints are all computed on
// the hull; a non-convex object behaves as its hull.
//
// The object frame of a mesh is the frame it stands in: z up with its resting face down, the
// origin at the centre of the hull's bounding box, so half_size is that box's half extents
// like a box's, and an object of half height c stands on a surface at height z + c.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/pose.h"

namespace jist {

/// A face of the hull: coplanar hull triangles merged.
struct HullFacet {
  Vec3 normal = Vec3::UnitZ();  ///< outward, unit
  double offset = 0;            ///< normal . x = offset on the face
  std::vector<Vec3> polygon;    ///< the face's corners, counter-clockwise about the normal
  double area = 0;
};

/// A convex polyhedron: the intersection of its triangles' half-spaces.
struct ConvexHull {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  std::vector<Vec3> normals;                  ///< per triangle, outward
  std::vector<double> offsets;                ///< per triangle: normal . x = offset
  std::vector<HullFacet> facets;

  /// The ray origin + t * direction from a point inside or on the hull leaves it at t (>= 0),
  /// through the face with the returned outward normal. False when origin is outside.
  bool RayExit(const Vec3& origin, const Vec3& direction, double* t, Vec3* normal) const;
  /// The ray origin + t * direction from a point outside enters the hull at t (>= 0), through
  /// the face with the returned outward normal. False when it misses.
  bool RayEnter(const Vec3& origin, const Vec3& direction, double* t, Vec3* normal) const;
  /// Signed distance of a point to the hull's boundary planes: <= 0 inside (a lower bound of
  /// the distance outside).
  double PlaneDistance(const Vec3& p) const;
};

struct MeshShape {
  std::filesystem::path file;   ///< absolute
  double scale = 1;             ///< applied to the file's coordinates (e.g. 0.001 for mm)
  /// The file's frame in the object frame: p_O = X_OF * (scale * p_file).
  Transform X_OF = Transform::Identity();
  ConvexHull hull;              ///< in the object frame
  Vec3 com = Vec3::Zero();      ///< the hull's centre of mass (uniform density), object frame
  Vec3 half_size = Vec3::Zero();  ///< half extents of the hull's bounding box
  int file_vertices = 0;        ///< vertices of the file's mesh
  /// How the object rests: "as in the file" (its -z face down), or the face it was turned
  /// onto because the file's pose does not stand.
  std::string resting;
  /// Its other stable resting poses, the steadiest first: each the rotation R_OS (applied
  /// in the object frame, about its origin) that turns another hull face down, one whose
  /// centre of mass tips over only past kSteadyTipAngle (a long cylinder's side facets do
  /// not count: it rolls). A place may set the object down in any of them.
  std::vector<Mat3> other_rests;
};

/// A resting face counts as steady when the object tips over it only once turned this far
/// (rad): the angle at the centre of mass between the face's normal and its nearest edge.
inline constexpr double kSteadyTipAngle = 10 * M_PI / 180;

/// Loads a mesh file (whatever MuJoCo's mesh loader reads: OBJ, STL, MSH) at a scale and finds
/// its resting pose: the face the file stands on (the hull face with outward normal -z), when
/// the centre of mass lies above it at least 2 mm inside its edges; else the face, of those
/// that hold it so, that keeps the centre of mass lowest. Cached per file, scale and contents.
/// Throws InputError naming `field` and the file when the file is missing or unreadable, the
/// mesh is flat, smaller than 5 mm or larger than 2 m, or no face holds it.
std::shared_ptr<const MeshShape> LoadMeshShape(const std::filesystem::path& file, double scale,
                                               const std::string& field);

}  // namespace jist
