// Grasps for upright boxes, cylinders and meshes, per end effector: parallel-jaw antipodal
// grasps over several approach directions, ReFlex power and pinch grasps with their preshape,
// and suction
// on the object's faces along their normals.
//
// A grasp is the pose of the tool centre point in the object frame, X_OG (z of G = approach
// direction, into the object), plus the finger preshape. The TCP frames of the end effectors:
//  - parallel: fingers close along y;
//  - reflex: fingers 1 and 2 on +x, the thumb on -x (power grasps close along x); in pinch
//    preshape fingers 1 and 2 face each other along y;
//  - vacuum: the cup's axis is z.
#pragma once

#include <string>
#include <vector>

#include "common/pose.h"
#include "model/robot_model.h"
#include "scene/objects.h"

namespace jist {

enum class GripperKind { kParallel, kReflex, kVacuum };

const char* GripperKindName(GripperKind kind);

/// The kind of an end effector from its commands: suction (an adhesion actuator) is vacuum,
/// a preshape actuator is a ReFlex hand, two-finger jaws otherwise.
GripperKind KindOf(const RobotModel& model);

struct Grasp {
  Transform X_OG = Transform::Identity();  ///< TCP pose in the object frame
  double preshape = 0;                     ///< ReFlex finger rotation (rad); 0 otherwise
  std::string kind;                        ///< "antipodal", "power", "pinch", "suction"
  double width = 0;                        ///< object width between the fingers (m)
};

/// Gripper geometry the generator needs (the defaults are this project's models).
struct GraspGeometry {
  // Parallel jaws: the gap between the pads when open and closed, and the distance from the
  // TCP back to the housing (it must stay clear of the object).
  double parallel_open_gap = 0.0672;
  double parallel_closed_gap = 0.0255;
  double parallel_housing_behind_tcp = 0.09;
  double parallel_pad_half_length = 0.0185;
  // ReFlex: the largest object between fingers and thumb (power) or between the fingers
  // (pinch), the palm's distance behind the TCP, the fingertips' reach beyond it, and the
  // pinch point relative to the TCP.
  double reflex_power_max_width = 0.064;
  double reflex_pinch_max_width = 0.042;
  double reflex_palm_behind_tcp = 0.07;
  double reflex_tips_beyond_tcp = 0.05;
  Vec3 reflex_pinch_point = Vec3(0.0354, 0, 0.02);
  double reflex_finger_spread = 0.026;  ///< fingers 1 and 2: this far either side along y
  // Vacuum: the cup's diameter (a face must be at least this wide) and the stand-off of the
  // grasp pose from the face (the cup seals when it is pressed on).
  double vacuum_cup_diameter = 0.034;
  double vacuum_standoff = 0.003;
  // Fingers need this much free space on each side of the object when they open around it.
  double finger_clearance = 0.004;
};

/// The geometry of the model's end effector: the defaults above, with an imported two-jaw
/// end effector's <custom><numeric name="jist_parallel_geometry" data="open_gap closed_gap
/// housing_behind_tcp pad_half_length"/> (model/gripper_import.h) in place of the parallel
/// jaws' four. Throws InputError when that field does not hold four non-negative values.
GraspGeometry GraspGeometryOf(const RobotModel& model);

/// Every grasp of the object for the end effector, in the object frame. Deterministic; the
/// order is from the most natural (straight from the front, then from above) to the others.
/// Meshes get the grasps of manipulation/mesh_grasps.h.
std::vector<Grasp> GenerateGrasps(GripperKind kind, const ObjectShape& shape,
                                  const GraspGeometry& geometry = {});

/// The grasp frame from its approach direction (z), closing direction (y, orthogonalised
/// against z) and the TCP position, all in the object frame.
Transform GraspFrame(const Vec3& approach, const Vec3& closing, const Vec3& p_OG);

/// The grasp pose moved back along its approach by `distance` (the pre-grasp, 2 cm in the paper).
Transform BackOff(const Transform& X_G, double distance);

}  // namespace jist
