// Collision queries for planning: configurations, motions, the free-flying end effector, and
// clearance. Free functions over (CollisionModel, CollisionWorkspace, input), like MuJoCo's
// mj_* functions; each leaves the kinematics of the last configuration it checked in ws.kin.
#pragma once

#include <utility>
#include <vector>

#include "collision/collision_model.h"

namespace jist {

/// True when the arm at q (n planning-joint values) touches nothing: not the world, not the
/// objects, not the rest of the robot, not itself; with the attached body, if any.
bool ConfigurationFree(const CollisionModel& model, CollisionWorkspace& ws,
                       const Eigen::Ref<const VecX>& q);

/// True when the straight joint-space motion from a to b is free: b and every intermediate
/// configuration, spaced at most `resolution` apart in the largest joint change, are checked
/// (in bisection order, so a collision is found early); a is checked too when `check_start`.
bool MotionFree(const CollisionModel& model, CollisionWorkspace& ws,
                const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b, double resolution,
                bool check_start = false);

/// True when the configurations strictly between a and b that MotionFree checks are free (a
/// and b themselves are not checked): the part of a motion left once its ends are known free.
bool MotionInteriorFree(const CollisionModel& model, CollisionWorkspace& ws,
                        const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b,
                        double resolution);

/// True when the motion from waypoint(-1) through waypoint(0), ..., waypoint(count - 1) is
/// free at `resolution`: the configurations MotionFree checks segment by segment from the start
/// (waypoint(-1) itself not), so the same verdict, in another order. The last waypoint first,
/// then the others by bisection, then the segments' interiors from the end back: a motion that
/// collides mostly runs into an obstacle and stays in it to its end (its target lies behind
/// it), so one check often decides what takes dozens from the start. waypoint(i) returns
/// something an Eigen::Ref<const VecX> binds to.
template <class Waypoint>
bool WaypointsFreeEndFirst(const CollisionModel& model, CollisionWorkspace& ws, int count,
                           Waypoint&& waypoint, double resolution) {
  if (count <= 0) return true;
  if (!ConfigurationFree(model, ws, waypoint(count - 1))) return false;
  int stride = 1;
  while (stride < count) stride *= 2;
  for (; stride >= 1; stride /= 2) {
    // Waypoints count - 1 - i for i = stride, 3 stride, ...: each level halves the gaps.
    for (int i = stride; i < count; i += 2 * stride) {
      if (!ConfigurationFree(model, ws, waypoint(count - 1 - i))) return false;
    }
  }
  for (int i = count - 1; i >= 0; --i) {
    if (!MotionInteriorFree(model, ws, waypoint(i - 1), waypoint(i), resolution)) return false;
  }
  return true;
}

/// True when the end effector alone, open, with the attached body, at TCP pose X_WT touches
/// nothing in the world: the free-flying check of the end-effector roadmap search.
bool GripperPoseFree(const CollisionModel& model, CollisionWorkspace& ws, const Transform& X_WT);

/// How many of the TCP poses X_WT[0, count) are not GripperPoseFree (the same verdict for
/// each), with one broad-phase query for them all: the poses along an edge of the end-effector
/// roadmap lie close together, and most edges are in the open, where no static geom is near
/// any of them. Allocates nothing once ws.near_statics has grown.
int GripperPosesColliding(const CollisionModel& model, CollisionWorkspace& ws,
                          const Transform* X_WT, int count);

/// Distance from the arm, the end effector and the attached body at q to the nearest static
/// obstacle (the world, the objects, the rest of the robot); 0 when in collision.
double Clearance(const CollisionModel& model, CollisionWorkspace& ws, const VecX& q);

/// The MuJoCo geom pairs that the geoms of static body `body` (an object of the scene) touch
/// when moved rigidly by X_delta (world frame) from where the scene holds them, each pair as
/// (the body's geom, a static geom of the world or another object); pairs MuJoCo filters are
/// not tested, nor the arm. The carried target's check on a pick's lift (see follow_up.h).
std::vector<std::pair<int, int>> MovedBodyContacts(const CollisionModel& model,
                                                   CollisionWorkspace& ws, int body,
                                                   const Transform& X_delta);

/// Every colliding MuJoCo geom pair at q (for diagnostics and tests), in no particular order.
std::vector<std::pair<int, int>> CollidingGeomPairs(const CollisionModel& model,
                                                    CollisionWorkspace& ws, const VecX& q);

}  // namespace jist
