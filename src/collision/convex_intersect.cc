#include "collision/convex_intersect.h"

#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/minkowski_diff.h>

namespace jist {
namespace {

// The primitives GJK takes (FCL's support functions cover them).
bool Convex(fcl::NODE_TYPE t) {
  switch (t) {
    case fcl::GEOM_BOX:
    case fcl::GEOM_SPHERE:
    case fcl::GEOM_ELLIPSOID:
    case fcl::GEOM_CAPSULE:
    case fcl::GEOM_CONE:
    case fcl::GEOM_CYLINDER:
    case fcl::GEOM_CONVEX:
      return true;
    default:
      return false;
  }
}

// The pairs gjk_solver_indep-inl.h registers closed-form tests for (either order), among the
// convex primitives: sphere-sphere, box-box, sphere-capsule, sphere-box, sphere-cylinder.
bool ClosedForm(fcl::NODE_TYPE a, fcl::NODE_TYPE b) {
  if (a == fcl::GEOM_BOX && b == fcl::GEOM_BOX) return true;
  if (b == fcl::GEOM_SPHERE) std::swap(a, b);
  if (a != fcl::GEOM_SPHERE) return false;
  return b == fcl::GEOM_SPHERE || b == fcl::GEOM_CAPSULE || b == fcl::GEOM_BOX ||
         b == fcl::GEOM_CYLINDER;
}

}  // namespace

bool DecidedByGjk(fcl::NODE_TYPE a, fcl::NODE_TYPE b) {
  return Convex(a) && Convex(b) && !ClosedForm(a, b);
}

bool ConvexIntersect(const fcl::ShapeBased& a, const fcl::Transform3d& X_a,
                     const fcl::ShapeBased& b, const fcl::Transform3d& X_b, double tolerance) {
  // As ShapeIntersectIndepImpl<S, S1, S2>::run, up to the EPA: the shapes in the order given,
  // the guess (1, 0, 0) (a fresh solver's cached guess), 128 iterations.
  constexpr unsigned kMaxIterations = 128;
  const fcl::Vector3d guess(1, 0, 0);
  fcl::detail::MinkowskiDiff<double> shape;
  shape.shapes[0] = &a;
  shape.shapes[1] = &b;
  shape.toshape1.noalias() = X_b.linear().transpose() * X_a.linear();
  shape.toshape0 = X_a.inverse(Eigen::Isometry) * X_b;
  fcl::detail::GJK<double> gjk(kMaxIterations, tolerance);
  return gjk.evaluate(shape, -guess) == fcl::detail::GJK<double>::Inside;
}

}  // namespace jist
