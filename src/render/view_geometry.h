// Where a rendered image's pixels are in the world: the camera's pose and projection as MuJoCo
// drew them, and back-projection of a pixel with its depth to a world point (an RGB-D camera's
// point cloud).
//
//   renderer.RenderDepthAndSegmentation(d, depth, segmentation);
//   const jist::ViewGeometry view = renderer.view();
//   const jist::Vec3 p_W = view.BackProject(x, y, depth.at(x, y));
#pragma once

#include "common/pose.h"

namespace jist {

/// A pinhole (or orthographic) camera: image x to the right, y down, top-left pixel (0, 0).
struct ViewGeometry {
  int width = 0, height = 0;
  Vec3 position = Vec3::Zero();     ///< the eye, in the world
  Vec3 forward = -Vec3::UnitZ();    ///< unit view axis (depth is measured along it)
  Vec3 up = Vec3::UnitY();          ///< unit, perpendicular to forward: image up
  Vec3 right = Vec3::UnitX();       ///< forward x up: image right
  /// The image plane at distance `near` spans [left, right_edge] x [bottom, top] in camera
  /// coordinates (right, up); for an orthographic camera these are the extents at any depth.
  double left = -1, right_edge = 1, bottom = -1, top = 1, near = 1;
  bool orthographic = false;

  /// The world point seen at the centre of pixel (x, y) at planar depth `depth` (m).
  Vec3 BackProject(int x, int y, double depth) const;
  /// The pixel a world point falls in (x, y may be outside the image) and its planar depth;
  /// false when the point is not in front of the camera.
  bool Project(const Vec3& p_W, double& x, double& y, double& depth) const;
};

}  // namespace jist
