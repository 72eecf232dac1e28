#include "collision/shapes.h"

#include <unordered_map>
#include <vector>

#include "common/check.h"

namespace jist {
namespace {

// MuJoCo keeps each mesh's convex hull as a graph: [numvert, numface, vert_edgeadr(numvert),
// vert_globalid(numvert), edge_localid(numvert + 3 numface), face_globalid(3 numface)]. The
// convex shape gets the hull's vertices only: FCL refuses a convex with vertices on no face,
// which the interior vertices of a non-convex mesh would be.
std::shared_ptr<fcl::CollisionGeometryd> ConvexHullOfMesh(const mjModel* m, int mesh) {
  const int graph_adr = m->mesh_graphadr[mesh];
  if (graph_adr < 0) {
    throw InputError(StrCat("mesh '", mj_id2name(m, mjOBJ_MESH, mesh),
                            "' has no convex hull in the compiled model"));
  }
  const int* graph = m->mesh_graph + graph_adr;
  const int numvert = graph[0];
  const int numface = graph[1];
  const int* vert_globalid = graph + 2 + numvert;
  const int* face_globalid = graph + 2 + 3 * numvert + 3 * numface;
  const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
  std::unordered_map<int, int> local;
  local.reserve(numvert);
  std::vector<Vec3> vertices;
  vertices.reserve(numvert);
  for (int v = 0; v < numvert; ++v) {
    const int g = vert_globalid[v];
    local[g] = v;
    vertices.emplace_back(vert[3 * g], vert[3 * g + 1], vert[3 * g + 2]);
  }
  std::vector<std::array<int, 3>> triangles(numface);
  for (int f = 0; f < numface; ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto it = local.find(face_globalid[3 * f + k]);
      if (it == local.end()) {
        throw InputError(StrCat("mesh '", mj_id2name(m, mjOBJ_MESH, mesh), "': its convex hull "
                                "names a vertex that is not on the hull"));
      }
      triangles[f][k] = it->second;
    }
  }
  return std::const_pointer_cast<fcl::CollisionGeometryd>(MakeFclConvex(vertices, triangles));
}

std::shared_ptr<fcl::CollisionGeometryd> MakeShape(const mjModel* m, int geom) {
  const double* size = m->geom_size + 3 * geom;
  switch (m->geom_type[geom]) {
    case mjGEOM_SPHERE:
      return std::make_shared<fcl::Sphered>(size[0]);
    case mjGEOM_CAPSULE:
      return std::make_shared<fcl::Capsuled>(size[0], 2 * size[1]);
    case mjGEOM_CYLINDER:
      return std::make_shared<fcl::Cylinderd>(size[0], 2 * size[1]);
    case mjGEOM_BOX:
      return std::make_shared<fcl::Boxd>(2 * size[0], 2 * size[1], 2 * size[2]);
    case mjGEOM_ELLIPSOID:
      return std::make_shared<fcl::Ellipsoidd>(size[0], size[1], size[2]);
    case mjGEOM_PLANE:
      return std::make_shared<fcl::Halfspaced>(fcl::Vector3d::UnitZ(), 0.0);
    case mjGEOM_MESH:
      return ConvexHullOfMesh(m, m->geom_dataid[geom]);
    default: {
      const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
      throw InputError(StrCat("geom '", name ? name : StrCat("#", geom),
                              "' has a type the collision checker does not support (hfield); "
                              "use sphere, capsule, cylinder, box, ellipsoid, plane or mesh"));
    }
  }
}

}  // namespace

FclShape MakeFclConvex(const std::vector<Vec3>& vertices,
                       const std::vector<std::array<int, 3>>& triangles) {
  auto points = std::make_shared<std::vector<fcl::Vector3d>>(vertices.begin(), vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * triangles.size());
  for (const auto& t : triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  auto shape = std::make_shared<fcl::Convexd>(points, static_cast<int>(triangles.size()), faces,
                                              true);
  shape->computeLocalAABB();
  return shape;
}

FclShape MakeFclShape(const mjModel* m, int geom) {
  std::shared_ptr<fcl::CollisionGeometryd> shape = MakeShape(m, geom);
  shape->computeLocalAABB();
  return shape;
}

}  // namespace jist
