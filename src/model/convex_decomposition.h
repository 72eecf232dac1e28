// Approximate convex decomposition of a collision mesh with CoACD (Wei et al., SIGGRAPH 2022;
// the `coacd` distribution on PyPI). MuJoCo, and the planner's collision model after it,
// collide every mesh as its convex hull: a non-convex collision mesh (a link with a recess, a
// bracket, a hollow part) is replaced by convex parts that follow its shape.
#pragma once

#include <string>
#include <vector>

#include "model/mesh_io.h"

namespace jist {

struct DecompositionSettings {
  /// CoACD's concavity threshold: the largest distance, relative to the mesh's bounding-box
  /// diagonal, by which a part's hull may stand off the mesh. Lower: more, tighter parts.
  double threshold = 0.05;
  int max_parts = 32;  ///< at most this many parts (CoACD merges beyond it); -1: no limit
  unsigned seed = 0;   ///< CoACD's random seed: the same mesh and seed give the same parts
};

/// True when CoACD can be loaded: $JIST_COACD_LIBRARY, else the lib_coacd.so found when the
/// library was configured.
bool ConvexDecompositionAvailable();

/// The convex parts of `mesh` (their hulls' vertices and triangles). `what` names the mesh in
/// messages. Throws InputError when CoACD cannot be loaded (saying how to get it) or returns
/// no part.
std::vector<TriangleMesh> DecomposeConvex(const TriangleMesh& mesh,
                                          const DecompositionSettings& settings,
                                          const std::string& what);

}  // namespace jist
