#include "model/convex_decomposition.h"

#include <dlfcn.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>

#include "common/check.h"

namespace jist {
namespace {

// The C entry point of lib_coacd.so, CoACD 1.0.14 (coacd/__init__.py declares the same).
struct CoacdMesh {
  double* vertices;
  uint64_t vertices_count;
  int* triangles;
  uint64_t triangles_count;
};
struct CoacdMeshArray {
  CoacdMesh* meshes;
  uint64_t meshes_count;
};
using RunFn = CoacdMeshArray (*)(CoacdMesh* input, double threshold, int max_convex_hull,
                                 int preprocess_mode, int preprocess_resolution,
                                 int sample_resolution, int mcts_nodes, int mcts_iterations,
                                 int mcts_max_depth, bool pca, bool merge, bool decimate,
                                 int max_ch_vertex, bool extrude, double extrude_margin,
                                 int approximation_mode, unsigned seed, bool real_metric);
using FreeFn = void (*)(CoacdMeshArray);
using LogLevelFn = void (*)(const char*);

struct Coacd {
  RunFn run = nullptr;
  FreeFn free = nullptr;
  std::string library;
  std::string problem;  // why it could not be loaded
};

const Coacd& Library() {
  static const Coacd coacd = [] {
    Coacd c;
    const char* env = std::getenv("JIST_COACD_LIBRARY");
    c.library = env != nullptr && *env ? env : JIST_COACD_LIBRARY;
    if (c.library.empty()) {
      c.problem = "no CoACD library was found when jist was configured";
      return c;
    }
    void* handle = dlopen(c.library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      c.problem = StrCat("cannot load '", c.library, "': ", dlerror());
      return c;
    }
    c.run = reinterpret_cast<RunFn>(dlsym(handle, "CoACD_run"));
    c.free = reinterpret_cast<FreeFn>(dlsym(handle, "CoACD_freeMeshArray"));
    auto log_level = reinterpret_cast<LogLevelFn>(dlsym(handle, "CoACD_setLogLevel"));
    if (c.run == nullptr || c.free == nullptr || log_level == nullptr) {
      c.run = nullptr;
      c.problem = StrCat("'", c.library, "' lacks CoACD's C entry points");
      return c;
    }
    log_level("off");
    return c;
  }();
  return coacd;
}

}  // namespace

bool ConvexDecompositionAvailable() { return Library().run != nullptr; }

std::vector<TriangleMesh> DecomposeConvex(const TriangleMesh& mesh,
                                          const DecompositionSettings& settings,
                                          const std::string& what) {
  const Coacd& coacd = Library();
  if (coacd.run == nullptr) {
    throw InputError(StrCat(
        what, " is not convex and needs a convex decomposition, which uses CoACD: ",
        coacd.problem, ". Install coacd==1.0.14 from PyPI (requirements.txt) and configure jist "
        "again, or set JIST_COACD_LIBRARY to its lib_coacd.so"));
  }
  if (mesh.vertices.size() < 4 || mesh.triangles.size() < 4) {
    throw InputError(StrCat(what, " has ", mesh.vertices.size(), " vertices and ",
                            mesh.triangles.size(), " triangles: too few to decompose"));
  }
  std::vector<double> vertices;
  vertices.reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
  std::vector<int> triangles;
  triangles.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.insert(triangles.end(), {t[0], t[1], t[2]});
  CoacdMesh input{vertices.data(), mesh.vertices.size(), triangles.data(), mesh.triangles.size()};
  CoacdMeshArray parts;
  {
    // CoACD keeps global state (its logger, OpenMP teams): one decomposition at a time.
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    parts = coacd.run(&input, settings.threshold, settings.max_parts, /*preprocess auto*/ 0,
                      /*preprocess_resolution*/ 50, /*sample_resolution*/ 2000,
                      /*mcts_nodes*/ 20, /*mcts_iterations*/ 150, /*mcts_max_depth*/ 3,
                      /*pca*/ false, /*merge*/ true, /*decimate*/ false, /*max_ch_vertex*/ 256,
                      /*extrude*/ false, /*extrude_margin*/ 0.01, /*convex hulls*/ 0,
                      settings.seed, /*real_metric*/ false);
  }
  std::vector<TriangleMesh> out;
  for (uint64_t i = 0; i < parts.meshes_count; ++i) {
    const CoacdMesh& p = parts.meshes[i];
    TriangleMesh part;
    for (uint64_t v = 0; v < p.vertices_count; ++v) {
      part.vertices.emplace_back(p.vertices[3 * v], p.vertices[3 * v + 1], p.vertices[3 * v + 2]);
    }
    for (uint64_t t = 0; t < p.triangles_count; ++t) {
      part.triangles.push_back({p.triangles[3 * t], p.triangles[3 * t + 1], p.triangles[3 * t + 2]});
    }
    if (part.vertices.size() >= 4 && !part.triangles.empty()) out.push_back(std::move(part));
  }
  coacd.free(parts);
  if (out.empty()) throw InputError(StrCat(what, ": CoACD returned no convex part"));
  return out;
}

}  // namespace jist
