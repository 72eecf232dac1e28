#include "render/camera.h"

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>

#include "common/check.h"

namespace jist {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kMargin = 1.15;  // the model spans at most 1/kMargin of the image

// Half-widths of the world-aligned box around geom `i`, from its type and world rotation.
Vec3 GeomHalfExtents(const mjModel* m, const mjData* d, int i) {
  const double* s = m->geom_size + 3 * i;
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * i);
  Vec3 half;
  for (int r = 0; r < 3; ++r) {
    switch (m->geom_type[i]) {
      case mjGEOM_SPHERE:
        half[r] = s[0];
        break;
      case mjGEOM_CAPSULE:
        half[r] = std::abs(R(r, 2)) * s[1] + s[0];
        break;
      case mjGEOM_CYLINDER:
        half[r] = std::abs(R(r, 2)) * s[1] +
                  s[0] * std::sqrt(std::max(0.0, 1.0 - R(r, 2) * R(r, 2)));
        break;
      case mjGEOM_BOX:
        half[r] = std::abs(R(r, 0)) * s[0] + std::abs(R(r, 1)) * s[1] + std::abs(R(r, 2)) * s[2];
        break;
      case mjGEOM_ELLIPSOID:
        half[r] = std::sqrt(R(r, 0) * R(r, 0) * s[0] * s[0] + R(r, 1) * R(r, 1) * s[1] * s[1] +
                            R(r, 2) * R(r, 2) * s[2] * s[2]);
        break;
      default:  // meshes, height fields: the bounding sphere
        half[r] = m->geom_rbound[i];
        break;
    }
  }
  return half;
}

bool Visible(const mjModel* m, const mjvOption& option, int i) {
  if (m->geom_type[i] == mjGEOM_PLANE) return false;
  const int group = m->geom_group[i];
  if (group >= 0 && group < mjNGROUP && !option.geomgroup[group]) return false;
  const int mat = m->geom_matid[i];
  const float alpha = mat >= 0 ? m->mat_rgba[4 * mat + 3] : m->geom_rgba[4 * i + 3];
  return alpha > 0;
}

// MuJoCo's free-camera axes (mjv_updateCamera): forward, up and right in the world.
void CameraAxes(double azimuth, double elevation, Vec3& forward, Vec3& up, Vec3& right) {
  const double ca = std::cos(azimuth * kDegree), sa = std::sin(azimuth * kDegree);
  const double ce = std::cos(elevation * kDegree), se = std::sin(elevation * kDegree);
  forward = Vec3(ce * ca, ce * sa, se);
  up = Vec3(-se * ca, -se * sa, ce);
  right = forward.cross(up);
}

}  // namespace

bool VisibleGeomBounds(const mjModel* m, const mjData* d, Vec3& lower, Vec3& upper) {
  mjvOption option;
  mjv_defaultOption(&option);
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  bool any = false;
  for (int i = 0; i < m->ngeom; ++i) {
    if (!Visible(m, option, i)) continue;
    const Vec3 p(d->geom_xpos[3 * i], d->geom_xpos[3 * i + 1], d->geom_xpos[3 * i + 2]);
    const Vec3 half = GeomHalfExtents(m, d, i);
    lo = lo.cwiseMin(p - half);
    hi = hi.cwiseMax(p + half);
    any = true;
  }
  if (!any) return false;
  lower = lo;
  upper = hi;
  return true;
}

CameraSpec FrameModel(const mjModel* m, const mjData* d, double aspect, double azimuth,
                      double elevation) {
  JIST_DEMAND(aspect > 0, "aspect ratio ", aspect);
  CameraSpec camera;
  camera.azimuth = azimuth;
  camera.elevation = elevation;
  // The corners of every visible geom's world box: tighter than the corners of their union
  // (an arm reaching out leaves most of that box empty).
  mjvOption option;
  mjv_defaultOption(&option);
  std::vector<Vec3> points;
  Vec3 lower = Vec3::Constant(INFINITY), upper = Vec3::Constant(-INFINITY);
  for (int i = 0; i < m->ngeom; ++i) {
    if (!Visible(m, option, i)) continue;
    const Vec3 p(d->geom_xpos[3 * i], d->geom_xpos[3 * i + 1], d->geom_xpos[3 * i + 2]);
    const Vec3 half = GeomHalfExtents(m, d, i);
    for (int k = 0; k < 8; ++k) {
      points.push_back(p + Vec3(k & 1 ? half.x() : -half.x(), k & 2 ? half.y() : -half.y(),
                                k & 4 ? half.z() : -half.z()));
    }
    lower = lower.cwiseMin(p - half);
    upper = upper.cwiseMax(p + half);
  }
  if (points.empty()) {
    // Nothing to frame: MuJoCo's own view of the model's extent.
    camera.lookat = Vec3(m->stat.center[0], m->stat.center[1], m->stat.center[2]);
    camera.distance = 1.5 * m->stat.extent;
    return camera;
  }
  Vec3 forward, up, right;
  CameraAxes(azimuth, elevation, forward, up, right);
  const double tan_y = std::tan(0.5 * m->vis.global.fovy * kDegree) / kMargin;
  const double tan_x = tan_y * aspect;

  // Alternate: the smallest distance that fits every point, then recentre their projection
  // in the image (the projection of a box is not centred on the projection of its centre).
  Vec3 lookat = 0.5 * (lower + upper);
  double distance = 0;
  for (int iteration = 0; iteration < 6; ++iteration) {
    distance = 0;
    for (const Vec3& p : points) {
      const Vec3 rel = p - lookat;
      const double depth = rel.dot(forward);
      distance = std::max({distance, std::abs(rel.dot(right)) / tan_x - depth,
                           std::abs(rel.dot(up)) / tan_y - depth});
    }
    if (iteration == 5) break;
    double u_lo = INFINITY, u_hi = -INFINITY, v_lo = INFINITY, v_hi = -INFINITY;
    for (const Vec3& p : points) {
      const Vec3 rel = p - lookat;
      const double depth = distance + rel.dot(forward);
      u_lo = std::min(u_lo, rel.dot(right) / depth);
      u_hi = std::max(u_hi, rel.dot(right) / depth);
      v_lo = std::min(v_lo, rel.dot(up) / depth);
      v_hi = std::max(v_hi, rel.dot(up) / depth);
    }
    lookat += distance * (0.5 * (u_lo + u_hi) * right + 0.5 * (v_lo + v_hi) * up);
  }
  camera.lookat = lookat;
  camera.distance = std::max(distance, 1e-3);
  return camera;
}

}  // namespace jist
