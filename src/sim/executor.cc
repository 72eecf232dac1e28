#include "sim/executor.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <tuple>

#include "collision/follow_up.h"
#include "common/check.h"
#include "kinematics/forward.h"
#include "sim/controller.h"

namespace jist {

const char* PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kSettle: return "settle";
    case Phase::kSecure: return "secure";
    case Phase::kTransit: return "transit";
    case Phase::kPreshape: return "preshape";
    case Phase::kApproach: return "approach";
    case Phase::kClose: return "close";
    case Phase::kLift: return "lift";
    case Phase::kHold: return "hold";
    case Phase::kLower: return "lower";
    case Phase::kRelease: return "release";
    case Phase::kRetreat: return "retreat";
    case Phase::kRest: return "rest";
    case Phase::kDone: return "done";
  }
  return "?";
}

const char* FailureName(Failure failure) {
  switch (failure) {
    case Failure::kNone: return "none";
    case Failure::kTimeout: return "timeout";
    case Failure::kUnreachable: return "unreachable";
    case Failure::kFingersBlocked: return "fingers_blocked";
    case Failure::kNothingGrasped: return "nothing_grasped";
    case Failure::kDropped: return "dropped";
    case Failure::kSlipped: return "slipped";
    case Failure::kNotLifted: return "not_lifted";
    case Failure::kNotReleased: return "not_released";
    case Failure::kPlacementOff: return "placement_off";
    case Failure::kTipped: return "tipped";
    case Failure::kUnstable: return "unstable";
  }
  return "?";
}

namespace {

Transform BodyPose(const mjData* d, int body) {
  return TransformFromPosMat(d->xpos + 3 * body, d->xmat + 9 * body);
}

double Cm(double metres) { return metres * 100; }
double Mm(double metres) { return metres * 1000; }
double Deg(double radians) { return radians * 180 / M_PI; }

// Distance from p to the polyline through `points`.
double DistanceToCurve(const std::vector<Vec3>& points, const Vec3& p) {
  if (points.size() == 1) return (points[0] - p).norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec3 ab = points[i + 1] - points[i];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - points[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (points[i] + u * ab - p).norm());
  }
  return best;
}

// What the gripper and the object touch.
struct Contacts {
  bool gripper_object = false;       // the gripper touches the object
  bool object_other = false;         // the object touches something other than the robot
  std::vector<int> gripper_others;   // other bodies the gripper touches (not the object, not the robot)
};

// One execution: the physics state and its bookkeeping.
class Run {
 public:
  Run(const ManipulationProblem& problem, const ExecutionSettings& settings,
      ExecutionObserver* observer)
      : p_(problem),
        robot_(*problem.robot),
        model_(mj_copyModel(nullptr, problem.robot->mj())),
        m_(model_.get()),
        s_(settings),
        observer_(observer),
        data_(mj_makeData(m_)),
        d_(data_.get()),
        controller_(robot_),
        seal_(model_.get(), robot_.gripper().suction_actuator, settings.suction_seal),
        kin_(robot_),
        n_(robot_.num_joints()),
        q_ref_(VecX::Zero(n_)),
        qd_ref_(VecX::Zero(n_)),
        qdd_ref_(VecX::Zero(n_)),
        q_now_(VecX::Zero(n_)) {
    const int key = mj_name2id(m_, mjOBJ_KEY, "start");
    JIST_DEMAND(key >= 0, "the scene has no keyframe 'start'");
    mj_resetDataKeyframe(m_, d_, key);
    for (int i = 0; i < m_->nv; ++i) d_->qfrc_applied[i] = 0;
    controller_.SetHoldPositions(d_->qpos);
    mju_copy(kin_.data->qpos, d_->qpos, m_->nq);
    object_body_ = mj_name2id(m_, mjOBJ_BODY, "target");
    JIST_DEMAND(object_body_ >= 0, "the scene has no body 'target'");
    const int free_joint = m_->body_jntadr[object_body_];
    JIST_DEMAND(free_joint >= 0 && m_->jnt_type[free_joint] == mjJNT_FREE,
                "the target has no free joint");
    object_dof_ = m_->jnt_dofadr[free_joint];
    for (size_t i = 1; i < p_.scene.objects.size(); ++i) {
      const int b = mj_name2id(m_, mjOBJ_BODY, p_.scene.objects[i].name.c_str());
      if (b >= 0) clutter_bodies_.push_back({b, static_cast<int>(i)});
    }
    q_ref_ = robot_.ArmConfiguration(Eigen::Map<const VecX>(d_->qpos, m_->nq));
    for (int j = 0; j < m_->njnt; ++j) {
      if (robot_.BodyIsGripper(m_->jnt_bodyid[j]) &&
          (m_->jnt_type[j] == mjJNT_HINGE || m_->jnt_type[j] == mjJNT_SLIDE)) {
        gripper_dofs_.push_back(m_->jnt_dofadr[j]);
      }
    }
    report_.task = p_.task;
    next_frame_ = 0;
  }

  ExecutionReport Pick(const std::vector<VecX>& path, int goal_index);
  ExecutionReport Place(const std::vector<VecX>& path, const GoalPose& goal);

 private:
  // --- stepping ---
  void Begin(Phase phase) {
    if (!report_.phases.empty()) report_.phases.back().end = d_->time;
    report_.phases.push_back({phase, d_->time, d_->time});
    phase_ = phase;
  }
  // One physics step with the controller tracking (q_ref_, qd_ref_, qdd_ref_).
  void Step() {
    mj_step1(m_, d_);
    if (observer_ != nullptr) {
      const double interval = observer_->frame_interval();
      if (interval > 0 && d_->time >= next_frame_ - 1e-9) {
        observer_->OnFrame(m_, d_, d_->time, phase_);
        next_frame_ += interval;
      }
    }
    if (tracking_) Measure();
    controller_.Apply(d_, q_ref_, qd_ref_, qdd_ref_);
    ApplyGripper();
    if (anchored_) Anchor();
    if (observer_ != nullptr) observer_->OnControl(m_, d_, d_->time, phase_);
    const bool was_sealed = seal_.sealed_body() >= 0;
    seal_.Apply(d_);
    if (!was_sealed && seal_.sealed_body() >= 0 && phase_ == Phase::kClose) {
      // The seal fixes the grip where the cup met the face, which may be off the approach's
      // end: the lip's contact can push the hand (a box held by its side lifted it 1 cm). An
      // arm still driving the cup back to that end would drag the sealed object against its
      // support and stretch the seal, and the lift would start from there. The arm holds
      // where it is from now on, as a real arm lifts from its state at the grasp.
      ArmNow();
      q_ref_ = q_now_;
    }
    mj_step2(m_, d_);
    seal_.AfterStep(d_);
    ++report_.steps;
    if (!unstable_) {
      for (int i = 0; i < m_->nq; ++i) {
        if (!std::isfinite(d_->qpos[i])) {
          unstable_ = true;
          break;
        }
      }
    }
  }
  // Holds the arm at the current reference for `seconds`.
  void Hold(double seconds) {
    qd_ref_.setZero();
    qdd_ref_.setZero();
    const double end = d_->time + seconds;
    while (d_->time < end - 1e-9 && !unstable_) {
      Step();
    }
  }
  // Follows the trajectory, then waits for the arm to arrive at its end. False on a timeout.
  bool Follow(const JointTrajectory& traj) {
    const double t0 = d_->time;
    tracking_ = true;
    traj_ = &traj;
    traj_t0_ = t0;
    while (d_->time - t0 < traj.duration() && !unstable_) {
      traj.Sample(d_->time - t0, q_ref_, qd_ref_, qdd_ref_);
      NoteLimits();
      Step();
    }
    q_ref_ = traj.end();
    qd_ref_.setZero();
    qdd_ref_.setZero();
    const double wait_end = d_->time + s_.arrival_timeout;
    bool arrived = false;
    const Transform X_end = TcpPoseAt(robot_, kin_, q_ref_);
    while (!unstable_) {
      ArmNow();
      const Transform X_now = TcpNow();
      arrival_tcp_error_ = (X_now.translation() - X_end.translation()).norm();
      arrival_joint_error_ = (q_now_ - q_ref_).cwiseAbs().maxCoeff();
      arrived = arrival_joint_error_ <= s_.arrival_tolerance ||
                (arrival_tcp_error_ <= s_.arrival_tcp_tolerance &&
                 RotationAngle(X_now.linear(), X_end.linear()) <= s_.arrival_tcp_rotation_tolerance);
      if (arrived || d_->time >= wait_end) break;
      Step();
    }
    tracking_ = false;
    traj_ = nullptr;
    return arrived;
  }
  void NoteLimits() {
    for (int j = 0; j < n_; ++j) {
      report_.peak_velocity_ratio = std::max(report_.peak_velocity_ratio,
                                             std::abs(qd_ref_[j]) / robot_.max_velocity()[j]);
      report_.peak_acceleration_ratio = std::max(
          report_.peak_acceleration_ratio, std::abs(qdd_ref_[j]) / robot_.max_acceleration()[j]);
    }
  }
  // Tracking error of the current state (kinematics from mj_step1) against the reference.
  void Measure() {
    ArmNow();
    report_.joint_tracking_error =
        std::max(report_.joint_tracking_error, (q_now_ - q_ref_).cwiseAbs().maxCoeff());
    const Transform X_actual = TcpNow();
    const Transform X_ref = TcpPoseAt(robot_, kin_, q_ref_);
    const double error = (X_actual.translation() - X_ref.translation()).norm();
    report_.tracking_error = std::max(report_.tracking_error, error);
    if (!report_.phases.empty()) {
      report_.phases.back().tracking_error = std::max(report_.phases.back().tracking_error, error);
    }
    report_.tracking_rotation_error = std::max(
        report_.tracking_rotation_error, RotationAngle(X_actual.linear(), X_ref.linear()));
    if (phase_ == Phase::kTransit && !planned_tcp_.empty() && report_.steps % 5 == 0) {
      report_.path_deviation =
          std::max(report_.path_deviation, DistanceToCurve(planned_tcp_, X_actual.translation()));
    }
  }
  void ArmNow() {
    for (int i = 0; i < n_; ++i) q_now_[i] = d_->qpos[robot_.qpos_adr()[i]];
  }
  Transform TcpNow() const {
    const int site = robot_.tcp_site();
    return TransformFromPosMat(d_->site_xpos + 3 * site, d_->site_xmat + 9 * site);
  }
  Transform ObjectNow() const { return BodyPose(d_, object_body_); }

  // --- the gripper ---
  void ApplyGripper() {
    const GripperCommands& g = robot_.gripper();
    for (size_t i = 0; i < g.actuators.size(); ++i) {
      const int a = g.actuators[i];
      double c = closed_ ? g.closed_ctrl[i] : g.open_ctrl[i];
      if (a == g.preshape_actuator) c = preshape_;
      if (a == g.suction_actuator) c = closed_ ? 1.0 : 0.0;
      d_->ctrl[a] = c;
    }
    // A hand's finger motors are geared: they hold their joints against the fingers' weight
    // and the arm's swing. MuJoCo's finger servos are soft (the ReFlex tendons' kp 3, to grasp
    // gently), and without this feed-forward the ReFlex thumb sagged 7 degrees as the arm
    // turned the hand in transit, 1 cm at its tip, and caught a shelf board that the planned
    // path, with the thumb where the planner models it, cleared by 7.6 mm.
    for (int dof : gripper_dofs_) d_->qfrc_applied[dof] = d_->qfrc_bias[dof];
  }
  // Holds the object near its anchored pose with a critically damped spring of natural
  // frequency secure_spring_frequency, about its centre of mass, its weight carried
  // (xfrc_applied; the kinematics are mj_step1's).
  void Anchor() {
    const double w = s_.secure_spring_frequency;
    const double mass = m_->body_subtreemass[object_body_];
    const Transform X_WI =  // the body's inertial frame: its centre of mass, principal axes
        TransformFromPosMat(d_->xipos + 3 * object_body_, d_->ximat + 9 * object_body_);
    const Vec3 com = X_WI.translation();
    const Mat3 R = ObjectNow().linear();
    const Mat3 inertia = X_WI.linear() * Vec3(m_->body_inertia + 3 * object_body_).asDiagonal() *
                         X_WI.linear().transpose();
    const double* v = d_->qvel + object_dof_;  // a free joint: linear (world), angular (local)
    const Vec3 velocity(v[0], v[1], v[2]);
    const Vec3 spin = R * Vec3(v[3], v[4], v[5]);
    const Eigen::AngleAxisd turn(R * anchor_rotation_.transpose());
    const Vec3 force = -mass * Vec3(m_->opt.gravity) -
                       mass * (w * w * (com - anchor_com_) + 2 * w * velocity);
    const Vec3 torque = -inertia * (w * w * turn.angle() * turn.axis() + 2 * w * spin);
    double* xfrc = d_->xfrc_applied + 6 * object_body_;
    for (int i = 0; i < 3; ++i) {
      xfrc[i] = force[i];
      xfrc[3 + i] = torque[i];
    }
  }

  // --- observations ---
  Contacts Touching() const {
    Contacts c;
    c.gripper_object = seal_.sealed_body() == object_body_;  // the lip does not collide then
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& con = d_->contact[i];
      if (con.dist > s_.contact_distance) continue;
      const int b1 = m_->geom_bodyid[con.geom1];
      const int b2 = m_->geom_bodyid[con.geom2];
      for (const auto& [a, b] : {std::pair{b1, b2}, std::pair{b2, b1}}) {
        if (robot_.BodyIsGripper(a)) {
          if (b == object_body_) {
            c.gripper_object = true;
          } else if (!robot_.BodyMovesWithArm(b) && !robot_.BodyIsGripper(b) &&
                     std::find(c.gripper_others.begin(), c.gripper_others.end(), b) ==
                         c.gripper_others.end()) {
            c.gripper_others.push_back(b);
          }
        }
        if (a == object_body_ && !robot_.BodyMovesWithArm(b) && !robot_.BodyIsGripper(b)) {
          c.object_other = true;
        }
      }
    }
    return c;
  }
  // "clutter_2 (soda can)" or the body name.
  std::string BodyLabel(int body) const {
    const char* name = mj_id2name(m_, mjOBJ_BODY, body);
    std::string label = name != nullptr ? name : StrCat("body ", body);
    for (const SceneObject& o : p_.scene.objects) {
      if (o.name == label && !o.label.empty()) return StrCat(label, " (", o.label, ")");
    }
    return label == "world" ? "the static scene" : label;
  }
  std::string BodyList(const std::vector<int>& bodies) const {
    std::vector<std::string> names;
    for (int b : bodies) names.push_back(BodyLabel(b));
    return JoinNames(names);
  }
  // Bodies the arm or the gripper touches outside the robot (for a timeout's reason), with the
  // robot's bodies that touch them.
  std::string ArmContacts() const {
    std::vector<std::string> pairs;
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& con = d_->contact[i];
      if (con.dist > 0) continue;
      const int b1 = m_->geom_bodyid[con.geom1];
      const int b2 = m_->geom_bodyid[con.geom2];
      for (const auto& [a, b, gb] : {std::tuple{b1, b2, con.geom2}, std::tuple{b2, b1, con.geom1}}) {
        const bool a_robot = robot_.BodyMovesWithArm(a) || robot_.BodyIsGripper(a);
        const bool b_robot = robot_.BodyMovesWithArm(b) || robot_.BodyIsGripper(b);
        if (!a_robot || b_robot) continue;
        if (b == object_body_ && (p_.task == Task::kPlace || robot_.BodyIsGripper(a))) continue;
        const char* name = mj_id2name(m_, mjOBJ_BODY, a);
        const char* geom = mj_id2name(m_, mjOBJ_GEOM, gb);
        std::string pair = StrCat(name != nullptr ? name : "robot", " on ", BodyLabel(b));
        if (m_->body_weldid[b] == 0 && geom != nullptr) pair += StrCat(" (", geom, ")");
        if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
      }
    }
    return pairs.empty() ? "touching nothing" : "touching: " + JoinNames(pairs);
  }

  // --- motions ---
  // A straight TCP line from the end of the current reference, time-parameterised and followed.
  bool StraightLine(const Transform& X_target, const char* what) {
    mju_copy(kin_.data->qpos, d_->qpos, m_->nq);  // the held joints as they are
    std::vector<VecX> line;
    std::string why;
    if (!StraightLinePath(robot_, kin_, q_ref_, X_target, s_.straight_line, line, &why)) {
      Fail(Failure::kUnreachable, StrCat(what, ": ", why));
      return false;
    }
    const JointTrajectory traj = TimeParameterise(line, robot_.max_velocity(),
                                                  robot_.max_acceleration(), s_.cartesian);
    if (!Follow(traj)) {
      Fail(Failure::kTimeout, StrCat(what, ": the arm did not arrive within ", s_.arrival_timeout,
                                     " s of the motion's end (the TCP ", Mm(arrival_tcp_error_),
                                     " mm off, ", ArmContacts(), ")"));
      return false;
    }
    return true;
  }
  bool Transit(const std::vector<VecX>& path, const char* goal_name) {
    // The planned path's TCP curve, for the deviation figure.
    mju_copy(kin_.data->qpos, d_->qpos, m_->nq);
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const double change = (path[i + 1] - path[i]).cwiseAbs().maxCoeff();
      const int k = std::max(1, static_cast<int>(std::ceil(change / 0.01)));
      for (int j = 0; j < k; ++j) {
        const VecX q = path[i] + (path[i + 1] - path[i]) * (static_cast<double>(j) / k);
        planned_tcp_.push_back(TcpPoseAt(robot_, kin_, q).translation());
      }
    }
    planned_tcp_.push_back(TcpPoseAt(robot_, kin_, path.back()).translation());
    const JointTrajectory traj = TimeParameterise(path, robot_.max_velocity(),
                                                  robot_.max_acceleration(), s_.transit);
    report_.timing_deviation = traj.deviation_bound();
    report_.transit_duration = traj.duration();
    const bool arrived = Follow(traj);
    planned_tcp_.clear();
    if (!arrived) {
      ArmNow();
      Fail(Failure::kTimeout,
           StrCat("the arm did not reach the ", goal_name, " within ", s_.arrival_timeout,
                  " s of the plan's end (a joint ", Deg(arrival_joint_error_), " deg off, the TCP ",
                  Mm(arrival_tcp_error_), " mm, ", ArmContacts(), ")"));
    }
    return arrived;
  }

  // --- verdict bookkeeping ---
  void Fail(Failure failure, std::string reason) {
    if (report_.failure != Failure::kNone) return;  // the first failure is the reason
    report_.failure = failure;
    report_.reason = std::move(reason);
    report_.failed_phase = phase_;
  }
  void RecordRestPoses() {
    rest_.clear();
    for (const auto& [body, index] : clutter_bodies_) rest_.push_back(BodyPose(d_, body));
    object_rest_ = ObjectNow();
  }
  void Finish() {
    if (!report_.phases.empty()) report_.phases.back().end = d_->time;
    mj_forward(m_, d_);
    for (size_t i = 0; i < clutter_bodies_.size(); ++i) {
      const auto [body, index] = clutter_bodies_[i];
      const Transform X = BodyPose(d_, body);
      ObjectMotion motion;
      motion.name = p_.scene.objects[index].name;
      motion.displacement = (X.translation() - rest_[i].translation()).norm();
      motion.rotation = RotationAngle(X.linear(), rest_[i].linear());
      report_.max_clutter_displacement =
          std::max(report_.max_clutter_displacement, motion.displacement);
      report_.clutter.push_back(motion);
    }
    report_.sim_time = d_->time;
    report_.warnings = DataWarnings(d_);
    if (unstable_ || !report_.warnings.empty()) {
      report_.failure = Failure::kNone;  // instability overrides any other verdict
      Fail(Failure::kUnstable,
           StrCat("the simulation became unstable (",
                  report_.warnings.empty() ? "non-finite state" : JoinNames(report_.warnings),
                  ")"));
    }
    report_.success = report_.failure == Failure::kNone;
    if (observer_ != nullptr) observer_->OnFinish(report_, m_, d_);
  }
  void KeyFrame(const char* name) {
    if (observer_ == nullptr) return;
    mj_forward(m_, d_);
    observer_->OnKeyFrame(name, m_, d_);
  }

  // The pick's lift: lift_height, or as high as the goal's follow-up found free where a bin's
  // ceiling is nearer (collision/follow_up.h), as the planner accepted the goal.
  double LiftHeight(const VecX& q_goal, int goal_index) const {
    if (goal_index >= static_cast<int>(p_.follow_ups.size())) return s_.lift_height;
    CollisionWorkspace cws(*p_.collision);
    double free_lift = s_.lift_height;
    if (!FollowUpFree(*p_.collision, cws, q_goal, p_.follow_ups[goal_index],
                      p_.follow_up_ignore_body, kFollowUpLines, &free_lift)) {
      return s_.lift_height;
    }
    return std::min(s_.lift_height, free_lift);
  }
  // The place's retreat: retreat_distance, and on until the open gripper clears the object
  // where it now is in the hand (ReleaseRetreat) as far as that is free, from the reference
  // the retreat starts at, with the object left out (collision/follow_up.h).
  double RetreatDistance() {
    mj_kinematics(m_, d_);
    const double wanted =
        ReleaseRetreat(robot_, p_.scene.target().shape, TcpNow().inverse() * ObjectNow());
    if (wanted <= s_.retreat_distance) return s_.retreat_distance;
    Transform X_back = TcpPoseAt(robot_, kin_, q_ref_);
    X_back.translation() -= X_back.linear().col(2) * wanted;
    CollisionWorkspace cws(*p_.collision);
    mju_copy(cws.kin.data->qpos, d_->qpos, m_->nq);
    const FollowUp retreat{.poses = {X_back}, .last_at_least = s_.retreat_distance};
    double free_length = s_.retreat_distance;
    if (!FollowUpFree(*p_.collision, cws, q_ref_, retreat, p_.attached_body, kFollowUpLines,
                      &free_length)) {
      return s_.retreat_distance;
    }
    return std::clamp(free_length, s_.retreat_distance, wanted);
  }

  const ManipulationProblem& p_;
  const RobotModel& robot_;
  MjModelPtr model_;  // this run's copy: the suction seal switches welds on and off in it
  const mjModel* m_;
  const ExecutionSettings& s_;
  ExecutionObserver* observer_;
  MjDataPtr data_;
  mjData* d_;
  ArmController controller_;
  SuctionSeal seal_;
  Workspace kin_;  // kinematics of references and straight lines
  int n_;
  VecX q_ref_, qd_ref_, qdd_ref_, q_now_;
  const JointTrajectory* traj_ = nullptr;
  double traj_t0_ = 0;
  bool tracking_ = false, anchored_ = false, closed_ = false, unstable_ = false;
  Vec3 anchor_com_ = Vec3::Zero();
  Mat3 anchor_rotation_ = Mat3::Identity();
  double preshape_ = 0;
  double arrival_tcp_error_ = 0, arrival_joint_error_ = 0;
  double next_frame_ = 0;
  Phase phase_ = Phase::kSettle;
  int object_body_ = -1, object_dof_ = -1;
  std::vector<std::pair<int, int>> clutter_bodies_;  // body id, index into scene.objects
  std::vector<int> gripper_dofs_;
  std::vector<Transform> rest_;
  Transform object_rest_ = Transform::Identity();
  std::vector<Vec3> planned_tcp_;
  ExecutionReport report_;
};

ExecutionReport Run::Pick(const std::vector<VecX>& path, int goal_index) {
  const GoalPose& goal = p_.goals[goal_index];
  report_.lift_height = LiftHeight(path.back(), goal_index);
  // The scene settles under gravity; the arm holds its start.
  Begin(Phase::kSettle);
  Hold(s_.settle_time);
  RecordRestPoses();
  KeyFrame("start");
  // The planned path to the pre-grasp.
  Begin(Phase::kTransit);
  bool ok = Transit(path, "pre-grasp");
  KeyFrame("pregrasp");
  // The ReFlex fingers turn to the grasp's preshape.
  if (robot_.gripper().preshape_actuator >= 0) {
    Begin(Phase::kPreshape);
    preshape_ = goal.grasp.preshape;
    Hold(s_.preshape_time);
  }
  // Straight along the approach axis to the grasp.
  Begin(Phase::kApproach);
  if (ok) ok = StraightLine(goal.X_WG_final, "approach");
  // Close.
  Begin(Phase::kClose);
  closed_ = true;
  Hold(s_.close_time);
  mj_forward(m_, d_);
  const Contacts closed = Touching();
  if (!closed.gripper_object) {
    if (!closed.gripper_others.empty()) {
      Fail(Failure::kFingersBlocked, StrCat("the gripper closed on ", BodyList(closed.gripper_others),
                                            ", not on the target"));
    } else {
      Fail(Failure::kNothingGrasped,
           "the gripper closed on nothing: the target is not between the fingers");
    }
  }
  KeyFrame("grasp");
  // Lift straight up.
  Begin(Phase::kLift);
  if (ok) {
    Transform X_lift = TcpPoseAt(robot_, kin_, q_ref_);
    X_lift.translation().z() += report_.lift_height;
    ok = StraightLine(X_lift, "lift");
  }
  mj_forward(m_, d_);
  // The grasp point: the TCP's position in the object frame once lifted.
  const Transform X_OT_lifted = ObjectNow().inverse() * TcpNow();
  KeyFrame("lift");
  // Hold.
  Begin(Phase::kHold);
  Hold(s_.hold_time);
  Begin(Phase::kDone);
  mj_forward(m_, d_);
  const Contacts end = Touching();
  const Transform X_OT_held = ObjectNow().inverse() * TcpNow();
  report_.lift = ObjectNow().translation().z() - object_rest_.translation().z();
  report_.slip = (X_OT_held.translation() - X_OT_lifted.translation()).norm();
  report_.hold_rotation = RotationAngle(X_OT_held.linear(), X_OT_lifted.linear());
  report_.in_hand = end.gripper_object;
  const double min_lift = s_.min_lift_fraction * report_.lift_height;
  if (report_.lift < min_lift) {
    if (!report_.in_hand) {
      Fail(Failure::kDropped, StrCat("the target is not in the gripper: it rose ",
                                     Cm(report_.lift), " cm and fell out"));
    } else {
      Fail(Failure::kNotLifted, StrCat("the target rose only ", Cm(report_.lift), " cm (needs ",
                                       Cm(min_lift), " cm)"));
    }
  }
  if (report_.slip > s_.max_slip) {
    Fail(Failure::kSlipped, StrCat("the target slipped ", Mm(report_.slip),
                                   " mm against the gripper while held"));
  }
  if (!report_.in_hand) Fail(Failure::kDropped, "the target fell out of the gripper");
  if (report_.failure == Failure::kNone) {
    report_.reason = StrCat("picked: the target rose ", Cm(report_.lift),
                            " cm and stayed in the gripper (", Mm(report_.slip), " mm slip, ",
                            Deg(report_.hold_rotation), " deg turn while held)");
  }
  Finish();
  return report_;
}

ExecutionReport Run::Place(const std::vector<VecX>& path, const GoalPose& goal) {
  // The gripper closes on the held object, which a spring holds where it is meanwhile.
  Begin(Phase::kSecure);
  preshape_ = p_.held_grasp.preshape;
  closed_ = true;
  mj_kinematics(m_, d_);
  anchor_com_ = TransformFromPosMat(d_->xipos + 3 * object_body_, d_->ximat + 9 * object_body_)
                    .translation();
  anchor_rotation_ = ObjectNow().linear();
  anchored_ = true;
  Hold(s_.close_time);
  anchored_ = false;
  for (int i = 0; i < 6; ++i) d_->xfrc_applied[6 * object_body_ + i] = 0;
  Hold(0.3);
  RecordRestPoses();
  mj_forward(m_, d_);
  if (!Touching().gripper_object) {
    Fail(Failure::kDropped, "the gripper does not hold the object at the start");
  }
  KeyFrame("start");
  // The planned path to the pre-placement.
  Begin(Phase::kTransit);
  bool ok = Transit(path, "pre-placement");
  KeyFrame("preplace");
  if (ok) {
    mj_forward(m_, d_);
    // Lowering onto where an object that slid out now lies would aim the line anywhere.
    if (!Touching().gripper_object) {
      Fail(Failure::kDropped, "the object fell out of the gripper during the transit");
      ok = false;
    }
  }
  // Lower straight down to where the plan sets the object down (the TCP lowered by
  // lower_distance, the object at p_.X_TO in its frame). The gripper holds it elsewhere (a
  // suction cup draws it in on its bellows; fingers pull it toward the palm, turn it, let it
  // tilt), so the line is shifted by how far the object as held, measured now, would miss
  // that placement; the hand keeps its orientation. Across: the point the object will stand
  // on (below its origin on the face it is set down on) goes where the placement has it: an
  // object tilted in the hand, let go, rights itself about its lowest edge, and its footprint
  // stays about there. Down or up: its lowest point goes to the placement's, just above the
  // support, so it is not dropped (fingers opening under a falling object push it aside).
  Begin(Phase::kLower);
  if (ok) {
    const Transform X_TO_held = TcpNow().inverse() * ObjectNow();
    Transform X_low = TcpPoseAt(robot_, kin_, q_ref_);
    X_low.translation().z() -= s_.lower_distance;
    const ObjectShape& shape = p_.scene.target().shape;
    const Transform X_planned = X_low * p_.X_TO;
    const Transform X_held = X_low * X_TO_held;
    const Vec3 up_O = X_planned.linear().transpose() * Vec3::UnitZ();
    const Vec3 stand_O = -ShapeSupport(shape, -up_O) * up_O;
    Vec3 shift = X_planned * stand_O - X_held * stand_O;
    const Vec3 down_held = X_held.linear().transpose() * -Vec3::UnitZ();
    shift.z() = (X_planned.translation().z() - ShapeSupport(shape, -up_O)) -
                (X_held.translation().z() - ShapeSupport(shape, down_held));
    X_low.translation() += shift;
    ok = StraightLine(X_low, "lower");
  }
  mj_forward(m_, d_);
  if (!Touching().gripper_object) {
    Fail(Failure::kDropped, "the object fell out of the gripper before it was placed");
  }
  KeyFrame("placed");
  // Release.
  Begin(Phase::kRelease);
  closed_ = false;
  Hold(s_.release_time);
  KeyFrame("release");
  // Retreat back along the approach axis.
  Begin(Phase::kRetreat);
  if (ok) {
    Transform X_back = TcpPoseAt(robot_, kin_, q_ref_);
    X_back.translation() -= X_back.linear().col(2) * RetreatDistance();
    ok = StraightLine(X_back, "retreat");
  }
  // The object's speed is its mean over the last quarter of the rest: an instantaneous qvel
  // of a box on soft contacts jitters by centimetres per second while it does not move.
  Begin(Phase::kRest);
  const double window = 0.25 * s_.rest_time;
  Hold(s_.rest_time - window);
  double rested = s_.rest_time - window;
  for (;;) {
    mj_kinematics(m_, d_);
    const Vec3 p_before = ObjectNow().translation();
    Hold(window);
    rested += window;
    mj_kinematics(m_, d_);
    report_.object_speed =
        window > 0 ? (ObjectNow().translation() - p_before).norm() / window : 0;
    if (window <= 0 || report_.object_speed <= s_.settle_speed ||
        rested + window > s_.max_rest_time + 1e-9 || unstable_) {
      break;
    }
  }
  Begin(Phase::kDone);
  mj_forward(m_, d_);
  const Transform X_WO = ObjectNow();
  const Transform& X_goal = goal.X_WO_final;
  report_.place_position_error = (X_WO.translation() - X_goal.translation()).norm();
  // The tilt of the placement's up (the object's z, or a mesh's face set down on) from the
  // world's.
  const Vec3 up_O = X_goal.linear().transpose() * Vec3::UnitZ();
  report_.place_tilt = std::acos(std::clamp((X_WO.linear() * up_O).z(), -1.0, 1.0));
  const bool cylinder = p_.scene.target().shape.kind == ShapeKind::kCylinder;
  report_.place_rotation_error =
      cylinder ? report_.place_tilt : RotationAngle(X_WO.linear(), X_goal.linear());
  if (Touching().gripper_object) {
    Fail(Failure::kNotReleased, "the object is still in contact with the gripper after release");
  }
  if (report_.place_tilt > s_.place_rotation_tolerance) {
    Fail(Failure::kTipped, StrCat("the object does not rest as placed: tilted ",
                                  Deg(report_.place_tilt), " deg"));
  }
  if (report_.place_position_error > s_.place_position_tolerance ||
      report_.place_rotation_error > s_.place_rotation_tolerance) {
    Fail(Failure::kPlacementOff,
         StrCat("the object rests ", Mm(report_.place_position_error), " mm and ",
                Deg(report_.place_rotation_error), " deg from the placement (allowed ",
                Mm(s_.place_position_tolerance), " mm, ", Deg(s_.place_rotation_tolerance),
                " deg)"));
  }
  if (report_.failure == Failure::kNone) {
    report_.reason = StrCat("placed: the object rests ", Mm(report_.place_position_error),
                            " mm and ", Deg(report_.place_rotation_error),
                            " deg from the placement, ",
                            up_O.z() > 1 - 1e-9 ? "upright" : "on the face it was set down on");
  }
  Finish();
  return report_;
}

}  // namespace

double ReleaseRetreat(const RobotModel& robot, const ObjectShape& shape, const Transform& X_TO) {
  // The object's rearmost point along the approach (the TCP's z): its support along -z.
  const Vec3 back_O = X_TO.linear().transpose() * -Vec3::UnitZ();
  const double object_rear_z = X_TO.translation().z() - ShapeSupport(shape, back_O);
  const double hull_front_z = robot.hull_points_tcp().row(2).maxCoeff();
  return std::max(0.0, hull_front_z - object_rear_z + kReleaseClearance);
}

ExecutionReport Execute(const ManipulationProblem& problem, const std::vector<VecX>& path,
                        int goal_index, const ExecutionSettings& settings,
                        ExecutionObserver* observer) {
  if (!problem.robot) throw InputError("execute: the problem has no robot model");
  const int n = problem.robot->num_joints();
  if (path.empty()) throw InputError("execute: path: no waypoint (was the plan solved?)");
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != n || !path[i].allFinite()) {
      throw InputError(StrCat("execute: path[", i, "]: expected ", n, " finite joint values, got ",
                              path[i].size()));
    }
  }
  if ((path.front() - problem.q_start).cwiseAbs().maxCoeff() > 1e-3) {
    throw InputError("execute: path[0] is not the problem's start configuration");
  }
  if (goal_index < 0 || goal_index >= static_cast<int>(problem.goals.size())) {
    throw InputError(StrCat("execute: goal_index ", goal_index, " out of range: the problem has ",
                            problem.goals.size(), " goals"));
  }
  if (problem.task == Task::kPlace && problem.attached_body < 0) {
    throw InputError("execute: a place problem without a held object (attached_body)");
  }
  Run run(problem, settings, observer);
  const GoalPose& goal = problem.goals[goal_index];
  return problem.task == Task::kPick ? run.Pick(path, goal_index) : run.Place(path, goal);
}

}  // namespace jist
