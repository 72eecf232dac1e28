// Collision checking for planning, with FCL, on the geometry of a composed MuJoCo model.
//
// CollisionModel is built once per problem and is immutable: FCL shapes of every collision
// geom, which geoms the arm moves, the fixed poses of everything else (taken from a reference
// state, the scene's start), and the geom pairs to test, filtered exactly as MuJoCo filters
// contacts (contype/conaffinity, bodies welded together, parent and child, <exclude>), so FCL
// and mj_collision judge the same pairs. Share it between threads; each thread owns a
// CollisionWorkspace (MuJoCo data for kinematics, FCL poses, counters).
//
// The joints the planner does not move stay at the reference state, so a pair of moving geoms
// with no planning joint between them (a ReFlex finger against the palm, the two jaws) has one
// relative pose for every configuration: it is tested once here, and only a pair that collides
// there is kept (every configuration then collides, as in MuJoCo); a free one is dropped.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "collision/box_separation.h"
#include "collision/box_tree.h"
#include "collision/segment_separation.h"
#include "collision/shapes.h"
#include "common/pose.h"
#include "model/robot_model.h"

namespace jist {

struct CollisionSetup {
  /// Full qpos (nq) that poses everything the planner does not move (the scene's start).
  /// Empty: the model's "home" keyframe.
  VecX reference_qpos;
  /// A body held by the end effector (place tasks), or -1. It moves rigidly with the tool
  /// centre point at X_TO and is not checked against the end effector holding it.
  int attached_body = -1;
  Transform X_TO = Transform::Identity();  ///< attached body's pose in the TCP frame
};

class CollisionModel {
 public:
  CollisionModel(RobotModelPtr robot, const CollisionSetup& setup);

  const RobotModel& robot() const { return *robot_; }
  const RobotModelPtr& robot_ptr() const { return robot_; }
  const CollisionSetup& setup() const { return setup_; }

  /// A collision geom of the model, as the checker sees it.
  struct Geom {
    int mj_geom = -1;       ///< MuJoCo geom id
    FclShape shape;         ///< in the geom frame
    double rbound = 0;      ///< bounding-sphere radius (infinite for planes)
    LocalBox box;           ///< bounding box in the geom frame (unbounded for planes)
    fcl::NODE_TYPE type = fcl::BV_UNKNOWN;  ///< the shape's FCL type (picks the narrow phase)
    LocalSegment segment;   ///< capsules and cylinders: the axis and radius (see segment_separation.h)
  };
  /// A geom pair to test, as indices into moving() and statics() (or moving() twice).
  struct Pair {
    int a = 0;
    int b = 0;
  };

  const std::vector<Geom>& moving() const { return moving_; }
  const std::vector<Geom>& statics() const { return statics_; }
  const std::vector<fcl::Transform3d>& static_poses() const { return static_poses_; }
  const std::vector<Vec3>& static_centres() const { return static_centres_; }
  /// World-aligned bounding boxes of the static geoms (infinite for planes): the broad phase
  /// tests a moving geom's bounding sphere against them.
  const std::vector<Vec3>& static_box_lower() const { return static_lower_; }
  const std::vector<Vec3>& static_box_upper() const { return static_upper_; }
  /// Per static geom, the half-space n.x <= d it fills, as (n, d): a plane's (MuJoCo planes
  /// are infinite); (0, +inf) for the others. The broad phase passes a bounding sphere whose
  /// centre c has n.c - d < r: the floor, whose box is everything, is not a narrow-phase query
  /// for every arm link in every configuration.
  const std::vector<Eigen::Vector4d>& static_halfspaces() const { return static_halfspaces_; }
  const std::vector<Pair>& moving_static_pairs() const { return moving_static_; }
  /// moving_static_pairs() as a table: whether moving geom i is tested against static geom j.
  bool IsMovingStaticPair(int i, int j) const {
    return moving_static_table_[static_cast<size_t>(i) * statics_.size() + j] != 0;
  }
  /// Per moving geom, its index among robot().moving_collision_geoms(), the folded chain's
  /// geoms (ArmChain::GeomFrame); empty when some moving geom is not among them.
  const std::vector<int>& chain_geom_index() const { return chain_geom_index_; }
  /// The static geoms with bounded boxes in a tree over those boxes, and the others (planes).
  const BoxTree& static_tree() const { return static_tree_; }
  const std::vector<int>& unbounded_statics() const { return unbounded_statics_; }

  /// The arm's broad phase: the moving geoms grouped by the body of the nearest planning joint
  /// above them. The joints in between stay at the reference state, so a group is rigid in
  /// that body's frame, and one sphere around its geoms' spheres is tested against the static
  /// geoms first: a static geom it misses is clear of all of them.
  struct MovingGroup {
    int body = -1;               ///< MuJoCo body whose frame carries the group
    Vec3 centre = Vec3::Zero();  ///< in that body's frame
    double radius = 0;           ///< infinite when one of its geoms is unbounded
    int begin = 0, end = 0;      ///< its geoms: group_geoms()[begin .. end), indices into moving()
  };
  const std::vector<MovingGroup>& moving_groups() const { return moving_groups_; }
  const std::vector<int>& group_geoms() const { return group_geoms_; }
  /// self_pairs() bucketed by the groups of their geoms: group a's sphere against group b's
  /// first, then pairs()[begin .. end) of geoms between them.
  struct GroupPair {
    int a = 0, b = 0;
    int begin = 0, end = 0;
  };
  const std::vector<GroupPair>& self_group_pairs() const { return self_group_pairs_; }
  const std::vector<Pair>& self_pairs_by_group() const { return self_by_group_; }
  /// attached_static_pairs() as a table: whether attached geom a is tested against static j.
  bool IsAttachedStaticPair(int a, int j) const {
    return attached_static_table_[static_cast<size_t>(a) * statics_.size() + j] != 0;
  }

  /// Moving geom pairs to test: MuJoCo's filter, less the free rigid pairs (see the top).
  const std::vector<Pair>& self_pairs() const { return self_; }
  /// How many moving pairs were resolved at construction as rigid and free.
  int rigid_free_pairs() const { return rigid_free_pairs_; }

  /// The end effector flying alone: its geoms (indices into moving()) with their poses in the
  /// TCP frame (open, as at the reference state), and the static geoms each is tested against.
  const std::vector<int>& gripper_geoms() const { return gripper_geoms_; }
  const std::vector<fcl::Transform3d>& X_TG() const { return X_TG_; }
  const std::vector<Pair>& gripper_static_pairs() const { return gripper_static_; }
  /// A sphere (centre in the TCP frame, radius) holding the bounding spheres of the end
  /// effector's geoms and the attached body's: a static geom it does not touch is clear of
  /// every one of them, one broad-phase test instead of one per geom. Radius infinite when a
  /// geom is unbounded.
  const Vec3& flying_centre_tcp() const { return flying_centre_; }
  double flying_radius() const { return flying_radius_; }
  /// gripper_static_pairs() and attached_static_pairs() grouped by static geom: static j's
  /// flying geoms are flying_pairs()[flying_begin(j) .. flying_begin(j + 1)), each an index
  /// into gripper_geoms() (k < gripper_geoms().size()) or, past them, into attached().
  int flying_begin(int j) const { return flying_offsets_[j]; }
  const std::vector<int>& flying_pairs() const { return flying_pairs_; }

  /// The attached body's geoms with their poses in the TCP frame; empty without one.
  const std::vector<Geom>& attached() const { return attached_; }
  const std::vector<fcl::Transform3d>& X_TA() const { return X_TA_; }
  const std::vector<Pair>& attached_static_pairs() const { return attached_static_; }
  const std::vector<Pair>& attached_moving_pairs() const { return attached_moving_; }

  /// MuJoCo's contact filter for a geom pair (true = MuJoCo never reports contacts for it).
  static bool MujocoFilters(const mjModel* m, int geom1, int geom2);

 private:
  RobotModelPtr robot_;
  CollisionSetup setup_;
  std::vector<Geom> moving_, statics_, attached_;
  std::vector<fcl::Transform3d> static_poses_, X_TG_, X_TA_;
  std::vector<Vec3> static_centres_, static_lower_, static_upper_;
  std::vector<Eigen::Vector4d> static_halfspaces_;
  int rigid_free_pairs_ = 0;
  std::vector<int> flying_offsets_, flying_pairs_;
  Vec3 flying_centre_ = Vec3::Zero();
  double flying_radius_ = 0;
  std::vector<Pair> moving_static_, self_, gripper_static_, attached_static_, attached_moving_;
  std::vector<int> gripper_geoms_;
  std::vector<int> chain_geom_index_;
  std::vector<uint8_t> moving_static_table_;
  BoxTree static_tree_;
  std::vector<int> unbounded_statics_;
  std::vector<MovingGroup> moving_groups_;
  std::vector<int> group_geoms_;
  std::vector<GroupPair> self_group_pairs_;
  std::vector<Pair> self_by_group_;
  std::vector<uint8_t> attached_static_table_;
};

using CollisionModelPtr = std::shared_ptr<const CollisionModel>;

/// How much checking a workspace has done (the planners report these).
struct CollisionCounters {
  uint64_t configurations = 0;  ///< arm configurations checked
  uint64_t gripper_poses = 0;   ///< free-flying end-effector poses checked
  uint64_t motions = 0;         ///< motions (edges) checked
  uint64_t narrowphase = 0;     ///< FCL shape-pair queries
};

/// Per-thread state of a CollisionModel.
class CollisionWorkspace {
 public:
  explicit CollisionWorkspace(const CollisionModel& model);

  Workspace kin;                             ///< MuJoCo data used for the arm's kinematics
  std::vector<fcl::Transform3d> moving_pose; ///< per moving geom, world frame
  std::vector<Vec3> moving_centre;
  /// Per moving geom: moving_pose and moving_centre are current. A configuration check poses
  /// the geoms on first use, when the folded chain gives them (see checks.cc).
  std::vector<uint8_t> moving_posed;
  std::vector<fcl::Transform3d> attached_pose;
  std::vector<Vec3> attached_centre;
  std::vector<uint8_t> flying_posed;         ///< per flying geom: posed for this query
  std::vector<int> near_statics;             ///< scratch of GripperPosesColliding
  std::vector<Vec3> group_centre;            ///< per moving group, world frame
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  VecX q_scratch;                            ///< (n) for motion checks
  CollisionCounters counters;
};

}  // namespace jist
