#include "model/robot_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/check.h"
#include "model/catalog.h"

namespace jist {
namespace {

std::string CustomText(const mjModel* m, const char* name, const std::string& origin) {
  const int id = mj_name2id(m, mjOBJ_TEXT, name);
  if (id < 0) {
    throw InputError(StrCat(origin, " is not a jist composition: it has no <custom><text name=\"",
                            name, "\">; write it with `jist model` or `jist scene`"));
  }
  return std::string(m->text_data + m->text_adr[id]);
}

std::vector<double> RequiredNumeric(const mjModel* m, const char* name, const std::string& origin) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0) {
    throw InputError(StrCat(origin, " is not a jist composition: it has no <custom><numeric name=\"",
                            name, "\">"));
  }
  const double* data = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(data, data + m->numeric_size[id]);
}

std::vector<std::string> SplitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Bodies from `body` up to (excluding) the world.
std::vector<int> PathToWorld(const mjModel* m, int body) {
  std::vector<int> path;
  for (int b = body; b > 0; b = m->body_parentid[b]) path.push_back(b);
  return path;
}

}  // namespace

std::shared_ptr<const RobotModel> RobotModel::FromXml(const std::string& xml,
                                                      const std::string& origin) {
  std::shared_ptr<RobotModel> robot(new RobotModel());
  robot->model_ = LoadModelFromXml(xml, origin);
  robot->xml_ = xml;
  const mjModel* m = robot->model_.get();
  robot->robot_id_ = CustomText(m, "jist_robot", origin);
  robot->gripper_id_ = CustomText(m, "jist_gripper", origin);
  robot->arm_ = CustomText(m, "jist_arm", origin);

  // Gripper commands from the metadata.
  // An end effector without actuators (a probe, a fixed tool) has no command fields.
  const bool has_commands = mj_name2id(m, mjOBJ_TEXT, "jist_gripper_actuators") >= 0;
  const std::vector<std::string> actuators =
      has_commands ? SplitWords(CustomText(m, "jist_gripper_actuators", origin))
                   : std::vector<std::string>{};
  if (has_commands) {
    robot->gripper_.open_ctrl = RequiredNumeric(m, "jist_gripper_open", origin);
    robot->gripper_.closed_ctrl = RequiredNumeric(m, "jist_gripper_closed", origin);
  }
  if (robot->gripper_.open_ctrl.size() != actuators.size() ||
      robot->gripper_.closed_ctrl.size() != actuators.size()) {
    throw InputError(StrCat(origin, ": jist_gripper_open/closed must have one value per actuator "
                            "in jist_gripper_actuators (", actuators.size(), ")"));
  }
  for (const std::string& name : actuators) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (a < 0) throw InputError(StrCat(origin, ": gripper actuator '", name, "' does not exist"));
    robot->gripper_.actuators.push_back(a);
    if (name.find("preshape") != std::string::npos) robot->gripper_.preshape_actuator = a;
    if (m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_trntype[a] == mjTRN_BODY) {
      robot->gripper_.suction_actuator = a;
    }
  }
  robot->Initialize();
  return robot;
}

std::shared_ptr<const RobotModel> RobotModel::FromFile(const std::string& path) {
  return FromXml(ReadTextFile(path), StrCat("'", path, "'"));
}

std::shared_ptr<const RobotModel> RobotModel::FromComposition(const ComposedModel& composed) {
  return FromXml(composed.xml, StrCat("the composed model of ", composed.robot_id, " + ",
                                      composed.gripper_id));
}

void RobotModel::Initialize() {
  const mjModel* m = model_.get();
  kinematics_model_.reset(mj_copyModel(nullptr, m));
  kinematics_model_->narena = std::min<mjtSize>(kinematics_model_->narena, 1 << 20);
  flange_site_ = mj_name2id(m, mjOBJ_SITE, "flange");
  tcp_site_ = mj_name2id(m, mjOBJ_SITE, "tcp");
  gripper_mount_body_ = mj_name2id(m, mjOBJ_BODY, "gripper_mount");
  if (flange_site_ < 0 || tcp_site_ < 0 || gripper_mount_body_ < 0) {
    throw InputError("composed model lacks the site 'flange', the site 'tcp' or the body "
                     "'gripper_mount'");
  }

  // Planning joints: hinge and slide joints between the world and the flange that no other
  // arm's flange also depends on (a shared torso stays put).
  const std::vector<int> flange_path = PathToWorld(m, m->site_bodyid[flange_site_]);
  std::vector<bool> shared(m->nbody, false);
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (s == flange_site_ || name == nullptr) continue;
    const std::string n = name;
    if (n.size() > 7 && n.compare(n.size() - 7, 7, "_flange") == 0) {
      for (int b : PathToWorld(m, m->site_bodyid[s])) shared[b] = true;
    }
  }
  // A joint that an equality makes follow another (a URDF mimic joint) is not planned.
  std::vector<bool> follows(m->njnt, false);
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] == mjEQ_JOINT && m->eq_obj2id[e] >= 0) follows[m->eq_obj1id[e]] = true;
  }
  for (auto it = flange_path.rbegin(); it != flange_path.rend(); ++it) {
    const int b = *it;
    if (shared[b]) continue;
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
      if (follows[j]) continue;
      joint_ids_.push_back(j);
    }
  }
  if (joint_ids_.empty()) throw InputError("the planning arm has no hinge or slide joints");

  const int n = num_joints();
  lower_.resize(n);
  upper_.resize(n);
  max_velocity_.resize(n);
  max_acceleration_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int j = joint_ids_[i];
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    joint_names_.push_back(name ? name : StrCat("joint", j));
    qpos_adr_.push_back(m->jnt_qposadr[j]);
    dof_adr_.push_back(m->jnt_dofadr[j]);
    if (!m->jnt_limited[j]) {
      throw InputError(StrCat("planning joint '", joint_names_.back(),
                              "' has no range; give it range=\"lo hi\""));
    }
    lower_[i] = m->jnt_range[2 * j];
    upper_[i] = m->jnt_range[2 * j + 1];
    const double vmax = m->nuser_jnt >= 1 ? m->jnt_user[j * m->nuser_jnt] : 0.0;
    const double amax = m->nuser_jnt >= 2 ? m->jnt_user[j * m->nuser_jnt + 1] : 0.0;
    if (!(vmax > 0) || !(amax > 0)) {
      throw InputError(StrCat("planning joint '", joint_names_.back(), "' has user=\"", vmax, " ",
                              amax, "\"; joints carry user=\"max_velocity max_acceleration\", "
                              "both positive (and <size nuser_jnt=\"2\"/>)"));
    }
    max_velocity_[i] = vmax;
    max_acceleration_[i] = amax;
  }

  is_arm_qpos_.assign(m->nq, false);
  for (int adr : qpos_adr_) is_arm_qpos_[adr] = true;
  for (int adr = 0; adr < m->nq; ++adr) {
    if (!is_arm_qpos_[adr]) other_qpos_.push_back(adr);
  }
  for (int adr : other_qpos_) {
    if (!other_qpos_runs_.empty() && other_qpos_runs_.back().second == adr) {
      ++other_qpos_runs_.back().second;
    } else {
      other_qpos_runs_.emplace_back(adr, adr + 1);
    }
  }

  // Bodies moved by the arm: the subtree of the first planning joint's body.
  moves_with_arm_.assign(m->nbody, false);
  is_gripper_.assign(m->nbody, false);
  const int first_moving = m->jnt_bodyid[joint_ids_.front()];
  for (int b = 1; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a]) {
      if (a == first_moving) moves_with_arm_[b] = true;
      if (a == gripper_mount_body_) is_gripper_[b] = true;
    }
  }

  // The moving subtree as a contiguous body range (MuJoCo numbers bodies depth first).
  moving_body_begin_ = first_moving;
  moving_body_end_ = first_moving;
  while (moving_body_end_ < m->nbody && moves_with_arm_[moving_body_end_]) ++moving_body_end_;
  bool simple = true;
  for (int b = 1; b < m->nbody; ++b) {
    const bool inside = b >= moving_body_begin_ && b < moving_body_end_;
    if (moves_with_arm_[b] != inside) simple = false;
    for (int j = m->body_jntadr[b]; inside && j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) simple = false;
    }
  }
  if (simple) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (!moves_with_arm_[m->geom_bodyid[g]]) continue;
      moving_geoms_.push_back(g);
      if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) {
        moving_collision_geoms_.push_back(g);
      }
    }
    for (int s = 0; s < m->nsite; ++s) {
      if (moves_with_arm_[m->site_bodyid[s]]) moving_sites_.push_back(s);
    }
    for (int b = m->site_bodyid[tcp_site_]; b >= moving_body_begin_; b = m->body_parentid[b]) {
      tcp_chain_bodies_.push_back(b);
    }
    std::reverse(tcp_chain_bodies_.begin(), tcp_chain_bodies_.end());
  } else {
    moving_body_end_ = moving_body_begin_;
  }

  // Hull points: sites hull_<i>, expressed in the TCP frame at the home keyframe (they sit on
  // the end effector's base body, so the configuration does not change them).
  MjDataPtr d(mj_makeData(kinematics_model_.get()));
  const int home = mj_name2id(m, mjOBJ_KEY, "home");
  if (home < 0) throw InputError("composed model has no keyframe 'home'");
  mj_resetDataKeyframe(kinematics_model_.get(), d.get(), home);
  mj_kinematics(kinematics_model_.get(), d.get());
  const Transform X_WT = TransformFromPosMat(d->site_xpos + 3 * tcp_site_,
                                             d->site_xmat + 9 * tcp_site_);
  std::vector<Vec3> hull;
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (name == nullptr || std::string(name).rfind("hull_", 0) != 0) continue;
    hull.push_back(X_WT.inverse() * Vec3(d->site_xpos[3 * s], d->site_xpos[3 * s + 1],
                                         d->site_xpos[3 * s + 2]));
  }
  if (hull.size() < 4) throw InputError("composed model has fewer than 4 hull_<i> sites");
  hull_points_tcp_.resize(3, static_cast<int>(hull.size()));
  for (size_t i = 0; i < hull.size(); ++i) hull_points_tcp_.col(static_cast<int>(i)) = hull[i];
}

std::vector<double> RobotModel::CustomNumeric(const char* name) const {
  const mjModel* m = model_.get();
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0) return {};
  const double* data = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(data, data + m->numeric_size[id]);
}

VecX RobotModel::KeyframeQpos(const std::string& key) const {
  const mjModel* m = model_.get();
  const int k = mj_name2id(m, mjOBJ_KEY, key.c_str());
  if (k < 0) {
    std::vector<std::string> keys;
    for (int i = 0; i < m->nkey; ++i) keys.push_back(mj_id2name(m, mjOBJ_KEY, i));
    throw InputError(StrCat("no keyframe '", key, "'; the model has: ", JoinNames(keys)));
  }
  return Eigen::Map<const VecX>(m->key_qpos + k * m->nq, m->nq);
}

VecX RobotModel::KeyframeCtrl(const std::string& key) const {
  const mjModel* m = model_.get();
  KeyframeQpos(key);  // validates the name
  const int k = mj_name2id(m, mjOBJ_KEY, key.c_str());
  return Eigen::Map<const VecX>(m->key_ctrl + k * m->nu, m->nu);
}

VecX RobotModel::ArmConfiguration(const VecX& qpos) const {
  VecX q(num_joints());
  for (int i = 0; i < num_joints(); ++i) q[i] = qpos[qpos_adr_[i]];
  return q;
}

void RobotModel::SetArmConfiguration(const Eigen::Ref<const VecX>& q, double* qpos) const {
  for (int i = 0; i < num_joints(); ++i) qpos[qpos_adr_[i]] = q[i];
}

bool RobotModel::WithinLimits(const Eigen::Ref<const VecX>& q, double tolerance) const {
  if (q.size() != num_joints()) return false;
  for (int i = 0; i < num_joints(); ++i) {
    if (!std::isfinite(q[i]) || q[i] < lower_[i] - tolerance || q[i] > upper_[i] + tolerance) {
      return false;
    }
  }
  return true;
}

Workspace::Workspace(const RobotModel& model)
    : data(mj_makeData(model.kinematics_mj())), jacp(3, model.mj()->nv), jacr(3, model.mj()->nv) {
  const mjModel* m = model.kinematics_mj();
  mj_resetDataKeyframe(m, data.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_kinematics(m, data.get());
  qpos_at_full = Eigen::Map<const VecX>(data->qpos, m->nq);
  static_frames_valid = true;
}

}  // namespace jist
