// Where the renderer looks from: an orbit camera around a point, or a camera of the model,
// and automatic framing of a whole model.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "common/pose.h"

namespace jist {

/// An orbit camera (MuJoCo's free camera): it looks at `lookat` from `distance` metres, from
/// the direction given by azimuth (degrees about world z, 0 = looking along +x) and elevation
/// (degrees, negative = looking down). When `model_camera` is not empty, the camera of that
/// name in the model is used instead and the other fields are ignored.
struct CameraSpec {
  Vec3 lookat = Vec3(0, 0, 0.5);
  double distance = 2.5;
  double azimuth = 145;
  double elevation = -20;
  std::string model_camera;
};

/// Default viewing direction of FrameModel: from the front right of a robot facing +x,
/// slightly from above.
inline constexpr double kDefaultAzimuth = 145;
inline constexpr double kDefaultElevation = -20;

/// An orbit camera from the given direction that frames every visible geom of the model at
/// the state `d` (requires mj_kinematics or mj_forward on d): the distance is the smallest
/// that keeps the corners of every geom's world box inside an image of aspect ratio `aspect`
/// (width / height) with a margin of about 7% per side, and the look-at point centres their
/// projection. Visible means in a group shown by default (0, 1, 2; collision geoms are
/// group 3), with alpha > 0; planes (the floor) are ignored since they are unbounded. Uses the
/// model's field of view (<visual><global fovy>).
CameraSpec FrameModel(const mjModel* m, const mjData* d, double aspect,
                      double azimuth = kDefaultAzimuth, double elevation = kDefaultElevation);

/// World bounding box [lower, upper] of the geoms FrameModel frames. Returns false (and leaves
/// the outputs unchanged) when there is no such geom.
bool VisibleGeomBounds(const mjModel* m, const mjData* d, Vec3& lower, Vec3& upper);

}  // namespace jist
