#include "collision/convex_intersect.h"

#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/minkowski_diff.h>
#include <fcl/math/detail/project.h>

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

// GJK's iterations, looking only for a plane that separates the shapes by more than
// `tolerance`: true when one is found within kIterations. FCL's GJK, run for a yes/no answer,
// goes on until its distance estimate converges, which on the cylinders and capsules of an arm
// near a shelf board takes many iterations; a separating plane usually shows within the first
// few.
//
// Exactness: w, the support point of the difference A - B in direction -v, is where v.x is
// least over A - B; v.w > tolerance |v| puts every point of A - B farther than `tolerance` from
// the origin. FCL then cannot say "inside" either: it does so only with a point of A - B's
// hull within `tolerance` of the origin (its check A) or the origin inside a tetrahedron of
// points of A - B. When no plane shows, FCL's GJK decides, as before.
bool SeparatedBeyond(const fcl::detail::MinkowskiDiff<double>& shape, fcl::Vector3d v,
                     double tolerance) {
  constexpr int kIterations = 8;
  using Project = fcl::detail::Project<double>;
  fcl::Vector3d simplex[4];
  int rank = 0;
  for (int it = 0; it < kIterations; ++it) {
    const double length = v.norm();
    if (!(length > tolerance)) return false;
    // A unit direction, as FCL's GJK passes (its capsule support scales the radius by it).
    const fcl::Vector3d w = shape.support(-v / length);
    if (v.dot(w) > tolerance * length) return true;
    simplex[rank++] = w;
    Project::ProjectResult r;
    switch (rank) {
      case 1:
        v = w;
        continue;
      case 2:
        r = Project::projectLineOrigin(simplex[0], simplex[1]);
        break;
      case 3:
        r = Project::projectTriangleOrigin(simplex[0], simplex[1], simplex[2]);
        break;
      default:
        r = Project::projectTetrahedraOrigin(simplex[0], simplex[1], simplex[2], simplex[3]);
        break;
    }
    if (!(r.sqr_distance >= 0) || r.encode == 15) return false;
    // The closest point of the simplex to the origin, and the vertices it needs.
    v.setZero();
    int kept = 0;
    for (int i = 0; i < rank; ++i) {
      if (r.encode & (1u << i)) {
        v += r.parameterization[i] * simplex[i];
        simplex[kept++] = simplex[i];
      }
    }
    rank = kept;
  }
  return false;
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
  // First direction: from B's origin to A's (in A's frame, where the difference lives).
  const fcl::Vector3d centres = -shape.toshape0.translation();
  if (SeparatedBeyond(shape, centres.squaredNorm() > 0 ? centres : guess, tolerance)) return false;
  fcl::detail::GJK<double> gjk(kMaxIterations, tolerance);
  return gjk.evaluate(shape, -guess) == fcl::detail::GJK<double>::Inside;
}

}  // namespace jist
