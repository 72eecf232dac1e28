#include "render/view_geometry.h"

namespace jist {

Vec3 ViewGeometry::BackProject(int x, int y, double depth) const {
  const double u = left + (x + 0.5) / width * (right_edge - left);
  const double v = top - (y + 0.5) / height * (top - bottom);
  const double scale = orthographic ? 1.0 : depth / near;
  return position + forward * depth + right * (u * scale) + up * (v * scale);
}

bool ViewGeometry::Project(const Vec3& p_W, double& x, double& y, double& depth) const {
  const Vec3 r = p_W - position;
  depth = r.dot(forward);
  if (!orthographic && depth <= 0) return false;
  const double scale = orthographic ? 1.0 : near / depth;
  const double u = r.dot(right) * scale, v = r.dot(up) * scale;
  x = (u - left) / (right_edge - left) * width;
  y = (top - v) / (top - bottom) * height;
  return true;
}

}  // namespace jist
