#include "scene/mesh_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <mujoco/mujoco.h>

#include "common/check.h"
#include "model/mujoco_load.h"
#include "model/spec_tools.h"

namespace jist {
namespace {

using Vec2 = Eigen::Vector2d;

// Faces whose normals differ by less than this (and planes by less than kCoplanarOffset) are
// one face of the object: a flat side tessellated into triangles.
constexpr double kCoplanarCos = 0.99995;  // 0.57 degrees
constexpr double kCoplanarOffset = 2e-4;  // m
// The centre of mass must project this far inside a face for the object to rest on it.
constexpr double kRestingMargin = 0.002;  // m

// Counter-clockwise convex hull of 2D points (Andrew's monotone chain).
std::vector<int> ConvexHull2d(const std::vector<Vec2>& p) {
  std::vector<int> order(p.size());
  for (size_t i = 0; i < p.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  auto cross = [&](int o, int a, int b) {
    return (p[a] - p[o]).x() * (p[b] - p[o]).y() - (p[a] - p[o]).y() * (p[b] - p[o]).x();
  };
  std::vector<int> hull(2 * p.size());
  size_t k = 0;
  for (int i : order) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], i) <= 1e-14) --k;
    hull[k++] = i;
  }
  for (size_t j = order.size() - 1, t = k + 1; j-- > 0;) {
    const int i = order[j];
    while (k >= t && cross(hull[k - 2], hull[k - 1], i) <= 1e-14) --k;
    hull[k++] = i;
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

// Orthonormal u, v with u x v = n.
void PlaneBasis(const Vec3& n, Vec3* u, Vec3* v) {
  *u = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  *v = n.cross(*u);
}

// Triangle normals and planes, oriented outward, and the triangles merged into faces.
ConvexHull BuildHull(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles) {
  ConvexHull h;
  h.vertices = std::move(vertices);
  Vec3 inside = Vec3::Zero();
  for (const Vec3& v : h.vertices) inside += v;
  inside /= static_cast<double>(h.vertices.size());
  for (std::array<int, 3> t : triangles) {
    const Vec3 &a = h.vertices[t[0]], &b = h.vertices[t[1]], &c = h.vertices[t[2]];
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-14) continue;  // a sliver adds no face
    n.normalize();
    if (n.dot(a - inside) < 0) {
      n = -n;
      std::swap(t[1], t[2]);
    }
    h.triangles.push_back(t);
    h.normals.push_back(n);
    h.offsets.push_back(n.dot(a));
  }
  std::vector<bool> used(h.triangles.size(), false);
  for (size_t i = 0; i < h.triangles.size(); ++i) {
    if (used[i]) continue;
    HullFacet f;
    f.normal = h.normals[i];
    f.offset = h.offsets[i];
    std::vector<Vec3> corners;
    for (size_t j = i; j < h.triangles.size(); ++j) {
      if (used[j] || h.normals[j].dot(f.normal) < kCoplanarCos ||
          std::abs(h.offsets[j] - f.offset) > kCoplanarOffset) {
        continue;
      }
      used[j] = true;
      const auto& t = h.triangles[j];
      const Vec3 &a = h.vertices[t[0]], &b = h.vertices[t[1]], &c = h.vertices[t[2]];
      f.area += 0.5 * (b - a).cross(c - a).norm();
      corners.insert(corners.end(), {a, b, c});
    }
    Vec3 u, v;
    PlaneBasis(f.normal, &u, &v);
    std::vector<Vec2> flat;
    for (const Vec3& c : corners) flat.emplace_back(c.dot(u), c.dot(v));
    for (int k : ConvexHull2d(flat)) {
      f.polygon.push_back(flat[k].x() * u + flat[k].y() * v + f.offset * f.normal);
    }
    h.facets.push_back(std::move(f));
  }
  return h;
}

// The hull's volume centroid: tetrahedra from an inner point to every triangle.
Vec3 HullCentroid(const ConvexHull& h) {
  Vec3 inside = Vec3::Zero();
  for (const Vec3& v : h.vertices) inside += v;
  inside /= static_cast<double>(h.vertices.size());
  double volume = 0;
  Vec3 moment = Vec3::Zero();
  for (const auto& t : h.triangles) {
    const Vec3 &a = h.vertices[t[0]], &b = h.vertices[t[1]], &c = h.vertices[t[2]];
    const double dv = (a - inside).dot((b - inside).cross(c - inside)) / 6;
    volume += dv;
    moment += dv * (a + b + c + inside) / 4;
  }
  return volume > 0 ? Vec3(moment / volume) : inside;
}

// How far the centre of mass, projected onto the face, lies inside its edges (negative:
// outside, the object tips over).
double RestingMargin(const HullFacet& f, const Vec3& com) {
  const Vec3 p = com - (f.normal.dot(com) - f.offset) * f.normal;
  double margin = std::numeric_limits<double>::infinity();
  const size_t n = f.polygon.size();
  if (n < 3) return -1;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 edge = f.polygon[(i + 1) % n] - f.polygon[i];
    const Vec3 inward = f.normal.cross(edge).normalized();
    margin = std::min(margin, (p - f.polygon[i]).dot(inward));
  }
  return margin;
}

// The steady faces other than the one it stands on (normal -z in the object frame), by tip
// angle, the steadiest first.
std::vector<Mat3> OtherRests(const ConvexHull& hull, const Vec3& com) {
  std::vector<std::pair<double, Mat3>> steady;
  for (const HullFacet& f : hull.facets) {
    if (f.normal.z() < -0.9994) continue;
    const double margin = RestingMargin(f, com);
    const double height = f.offset - f.normal.dot(com);
    if (margin < kRestingMargin || height <= 0) continue;
    const double tip = std::atan2(margin, height);
    if (tip < kSteadyTipAngle) continue;
    steady.emplace_back(tip, Quat::FromTwoVectors(f.normal, -Vec3::UnitZ()).toRotationMatrix());
  }
  std::stable_sort(steady.begin(), steady.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Mat3> rests;
  for (const auto& [tip, R] : steady) rests.push_back(R);
  return rests;
}

std::shared_ptr<const MeshShape> Load(const std::filesystem::path& file, double scale,
                                      const std::string& field) {
  const std::string where = StrCat(field, ": mesh '", file.string(), "'");
  SpecPtr spec = MakeRadianSpec("mesh_object", 0);
  mjsMesh* mesh = mjs_addMesh(spec.get(), nullptr);
  mjs_setName(mesh->element, "object");
  mjs_setString(mesh->file, file.string().c_str());
  for (int i = 0; i < 3; ++i) mesh->scale[i] = scale;
  mesh->inertia = mjMESH_INERTIA_CONVEX;
  mjsBody* body = mjs_addBody(mjs_findBody(spec.get(), "world"), nullptr);
  mjsGeom* geom = mjs_addGeom(body, nullptr);
  geom->type = mjGEOM_MESH;
  geom->mass = 1;
  mjs_setString(geom->meshname, "object");
  MjModelPtr m;
  {
    MujocoWarningCapture quiet;
    m = CompileSpec(spec.get(), where + " (a mesh object is an OBJ, STL or MSH file MuJoCo reads)");
  }
  if (m->nmesh != 1 || m->mesh_graphadr[0] < 0) {
    throw InputError(StrCat(where, ": MuJoCo built no convex hull of it (a flat or empty mesh?)"));
  }
  // The compiled vertices are in MuJoCo's mesh frame; the geom's pose in the body (the file's
  // frame) takes them back.
  MjDataPtr d(mj_makeData(m.get()));
  mj_kinematics(m.get(), d.get());
  const Vec3 p_FM(d->geom_xpos[0], d->geom_xpos[1], d->geom_xpos[2]);
  Mat3 R_FM;
  for (int i = 0; i < 9; ++i) R_FM(i / 3, i % 3) = d->geom_xmat[i];
  const int* graph = m->mesh_graph + m->mesh_graphadr[0];
  const int numvert = graph[0], numface = graph[1];
  const int* vert_globalid = graph + 2 + numvert;
  const int* face_globalid = graph + 2 + 3 * numvert + 3 * numface;
  const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[0];
  std::vector<int> local(m->mesh_vertnum[0], -1);
  std::vector<Vec3> vertices;
  for (int v = 0; v < numvert; ++v) {
    const int g = vert_globalid[v];
    local[g] = v;
    vertices.push_back(R_FM * Vec3(vert[3 * g], vert[3 * g + 1], vert[3 * g + 2]) + p_FM);
  }
  std::vector<std::array<int, 3>> triangles;
  for (int f = 0; f < numface; ++f) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) t[k] = local[face_globalid[3 * f + k]];
    if (t[0] < 0 || t[1] < 0 || t[2] < 0) {
      throw InputError(StrCat(where, ": its convex hull names a vertex off the hull"));
    }
    triangles.push_back(t);
  }
  const ConvexHull in_file = BuildHull(vertices, triangles);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& v : in_file.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 extent = hi - lo;
  if (in_file.triangles.size() < 4 || extent.minCoeff() < 1e-3) {
    throw InputError(StrCat(where, " at scale ", scale, " is flat (", extent.x(), " x ",
                            extent.y(), " x ", extent.z(), " m): an object needs a volume"));
  }
  if (extent.maxCoeff() < 0.005 || extent.maxCoeff() > 2.0) {
    throw InputError(StrCat(where, " at scale ", scale, " measures ", extent.x(), " x ",
                            extent.y(), " x ", extent.z(), " m; objects are 5 mm to 2 m ",
                            "(is the scale right? 0.001 turns millimetres into metres)"));
  }

  // The face it rests on: the file's bottom when that holds it, else the lowest stable one.
  const Vec3 com = HullCentroid(in_file);
  const HullFacet* resting = nullptr;
  for (const HullFacet& f : in_file.facets) {
    if (f.normal.z() < -0.9994 && RestingMargin(f, com) >= kRestingMargin) resting = &f;
  }
  auto shape = std::make_shared<MeshShape>();
  shape->resting = "as in the file";
  if (resting == nullptr) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const HullFacet& f : in_file.facets) {
      const double height = f.offset - f.normal.dot(com);
      if (RestingMargin(f, com) >= kRestingMargin && height < lowest) {
        lowest = height;
        resting = &f;
      }
    }
    if (resting == nullptr) {
      throw InputError(StrCat(where, ": no face of its convex hull holds it (its centre of mass "
                              "projects within ", kRestingMargin * 1000, " mm of every face's "
                              "edge), so it cannot stand on a surface"));
    }
    std::ostringstream turned;
    turned.precision(3);
    turned << "turned onto its face with normal (" << resting->normal.x() << ", "
           << resting->normal.y() << ", " << resting->normal.z()
           << ") in the file, since the file's pose does not stand";
    shape->resting = turned.str();
  }
  const Mat3 R = Quat::FromTwoVectors(resting->normal, -Vec3::UnitZ()).toRotationMatrix();
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const Vec3& v : in_file.vertices) {
    lo = lo.cwiseMin(R * v);
    hi = hi.cwiseMax(R * v);
  }
  shape->file = file;
  shape->scale = scale;
  shape->X_OF = Transform::Identity();
  shape->X_OF.linear() = R;
  shape->X_OF.translation() = -(lo + hi) / 2;
  std::vector<Vec3> object_vertices;
  for (const Vec3& v : in_file.vertices) object_vertices.push_back(shape->X_OF * v);
  shape->hull = BuildHull(std::move(object_vertices), in_file.triangles);
  shape->com = shape->X_OF * com;
  shape->half_size = (hi - lo) / 2;
  shape->file_vertices = m->mesh_vertnum[0];
  shape->other_rests = OtherRests(shape->hull, shape->com);
  return shape;
}

}  // namespace

bool ConvexHull::RayExit(const Vec3& origin, const Vec3& direction, double* t,
                         Vec3* normal) const {
  double best = std::numeric_limits<double>::infinity();
  int exit = -1;
  for (size_t k = 0; k < normals.size(); ++k) {
    const double num = offsets[k] - normals[k].dot(origin);
    if (num < -1e-7) return false;  // outside this face's plane
    const double den = normals[k].dot(direction);
    if (den > 1e-12 && num / den < best) {
      best = num / den;
      exit = static_cast<int>(k);
    }
  }
  if (exit < 0) return false;
  *t = std::max(0.0, best);
  *normal = normals[exit];
  return true;
}

bool ConvexHull::RayEnter(const Vec3& origin, const Vec3& direction, double* t,
                          Vec3* normal) const {
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  int face = -1;
  for (size_t k = 0; k < normals.size(); ++k) {
    const double num = offsets[k] - normals[k].dot(origin);
    const double den = normals[k].dot(direction);
    if (std::abs(den) < 1e-12) {
      if (num < 0) return false;  // parallel to the face, outside it
      continue;
    }
    const double tk = num / den;
    if (den < 0 && tk >= enter) {
      enter = tk;
      face = static_cast<int>(k);
    } else if (den > 0) {
      leave = std::min(leave, tk);
    }
  }
  if (face < 0 || enter > leave) return false;
  *t = enter;
  *normal = normals[face];
  return true;
}

double ConvexHull::PlaneDistance(const Vec3& p) const {
  double d = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < normals.size(); ++k) d = std::max(d, normals[k].dot(p) - offsets[k]);
  return d;
}

std::shared_ptr<const MeshShape> LoadMeshShape(const std::filesystem::path& file, double scale,
                                               const std::string& field) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw InputError(StrCat(field, ": scale ", scale, " must be a positive number"));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(StrCat(field, ": mesh file '", file.string(), "' does not exist"));
  }
  std::ostringstream variant;
  variant.precision(17);
  variant << scale;
  return CachedPerFile<std::shared_ptr<const MeshShape>>(
      file, variant.str(),
      [&](const std::filesystem::path& path) { return Load(path, scale, field); });
}

}  // namespace jist
