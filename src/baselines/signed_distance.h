// Signed distances to the static scene for CHOMP's obstacle cost: analytic for MuJoCo's
// primitive geoms (sphere, capsule, cylinder, box, plane as the half-space below it), which is
// exact and cheap, with FCL's distance query as the fallback for the rest (ellipsoid, mesh);
// and the spheres that stand for the moving bodies (arm, end effector, held object).
#pragma once

#include <vector>

#include "collision/collision_model.h"
#include "common/pose.h"

namespace jist {

/// Signed distance from point p (in the geom's frame) to a primitive MuJoCo geom of type
/// `mj_type` (mjGEOM_SPHERE, CAPSULE, CYLINDER, BOX, PLANE) with MuJoCo's `size`: positive
/// outside, negative inside (minus the depth); *grad (geom frame, unit length where defined)
/// receives its gradient. Returns false for other types (nothing written).
bool PrimitiveSignedDistance(int mj_type, const Vec3& size, const Vec3& p, double* distance,
                             Vec3* grad);

/// The static scene of a collision model as a signed distance field: one query per static
/// geom. Immutable and thread-safe.
class SceneSdf {
 public:
  explicit SceneSdf(const CollisionModel& model);

  /// Signed distance from a sphere of `radius` centred at world point p_W to static geom
  /// `j` (an index into model.statics()), and its gradient with respect to p_W.
  double Distance(int j, const Vec3& p_W, double radius, Vec3* grad_W) const;

  /// A lower bound on Distance (the distance to the static geom's world box; -infinity inside
  /// the box), for a broad phase.
  double LowerBound(int j, const Vec3& p_W, double radius) const;

  int size() const { return static_cast<int>(geoms_.size()); }

 private:
  struct Geom {
    int type = 0;
    Vec3 size;
    Mat3 R_WG;
    Vec3 p_WG;
    bool analytic = true;
    const CollisionModel::Geom* fcl = nullptr;  // the fallback
    fcl::Transform3d X_WG;
  };
  std::vector<Geom> geoms_;
  std::vector<Vec3> lower_, upper_;
};

/// A sphere standing for part of a moving geom: its centre in the geom's frame.
struct BodySphere {
  Vec3 centre_G;
  double radius = 0;
  int geom = -1;          ///< index into model.moving(), or into model.attached() if attached
  bool attached = false;  ///< part of the held object (moves with the TCP)
  int mj_body = -1;       ///< the MuJoCo body whose Jacobian moves it
  std::vector<int> statics;  ///< static geoms (indices) it may collide with, as the checker pairs them
};

/// Spheres covering every moving collision geom (arm and end effector) and the attached body:
/// a sphere is itself; a capsule is spheres of its radius along its axis, at most a radius
/// apart (radius widened to reach its surface between centres); cylinders and boxes are split into near-cubic cells along their long axes, one
/// sphere through each cell's corners; other shapes get their bounding sphere. Each sphere
/// lists the static geoms the collision model tests its geom against.
std::vector<BodySphere> MakeBodySpheres(const CollisionModel& model);

}  // namespace jist
