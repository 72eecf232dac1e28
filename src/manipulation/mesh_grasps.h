// Grasps of a mesh object, computed on the convex hull it collides as (scene/mesh_shape.h).
//
// Points are laid on the hull's faces on a grid. For the jaws and the ReFlex, a point's
// antipodal partner is where the line into the object along the point's normal leaves it; the
// pair is a grasp when the face there is within 15 degrees of facing straight back (the
// friction cone of the pads), the width fits the hand, neither contact lies in the 5 mm above
// the surface the object stands on, and the surface stays within 1 mm of a pad 5 mm around
// each contact (a contact on an edge would let the object pivot). Each pair is approached from
// eight directions square to its closing axis, none from below. Suction goes on a point whose
// face stays within 2 mm of the cup's plane under the whole lip, along its normal, on every
// face but the one the object stands on.
#pragma once

#include <vector>

#include "manipulation/grasps.h"
#include "scene/mesh_shape.h"

namespace jist {

/// Every grasp of the mesh for the end effector, in the object frame; deterministic, side
/// approaches first, then from above, then the rest.
std::vector<Grasp> MeshGrasps(GripperKind kind, const MeshShape& mesh, const GraspGeometry& g);

}  // namespace jist
