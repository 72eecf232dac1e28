#include "model/robot_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <tuple>

#include "common/check.h"
#include "common/pose.h"
#include "common/rng.h"
#include "model/home_pose.h"
#include "model/mujoco_load.h"
#include "model/self_contact.h"
#include "model/spec_tools.h"

namespace jist {
namespace {

namespace fs = std::filesystem;

// Servo bandwidth of the executor's actuators: stiff enough to hold a grasped object against
// contact forces, well inside the 2 ms step's stability limit.
constexpr double kServoOmega = 2 * M_PI * 10;  // rad/s
// Inertia allowed for the end effector and the load on every joint when choosing gains,
// since the arm is imported alone.
constexpr double kPayloadInertia = 0.05;  // kg m^2 (kg for a slide)

// Number of hinge and slide joints from the world to a body.
int JointDepth(const mjModel* m, int body) {
  int depth = 0;
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) ++depth;
    }
  }
  return depth;
}

struct Flange {
  std::string arm;
  int body = -1;                 // in the model compiled from the file
  Vec3 pos = Vec3::Zero();       // in the body
  double quat[4] = {1, 0, 0, 0};
  std::string from;              // how it was found, for the notes
};

std::vector<Flange> FindFlanges(const mjModel* m, const RobotImportOptions& options,
                                const std::string& origin) {
  std::vector<Flange> flanges;
  auto at_site = [&](int s, const std::string& arm) {
    Flange f;
    f.arm = arm;
    f.body = m->site_bodyid[s];
    f.pos = Vec3(m->site_pos[3 * s], m->site_pos[3 * s + 1], m->site_pos[3 * s + 2]);
    std::copy(m->site_quat + 4 * s, m->site_quat + 4 * s + 4, f.quat);
    f.from = StrCat("site '", ModelName(m, mjOBJ_SITE, s), "'");
    return f;
  };
  auto at_body = [&](int b, const std::string& why, const std::string& arm = "arm") {
    Flange f;
    f.arm = arm;
    f.body = b;
    f.from = StrCat(why, "body '", ModelName(m, mjOBJ_BODY, b), "'");
    return f;
  };
  if (!options.flange.empty()) {
    if (const int s = mj_name2id(m, mjOBJ_SITE, options.flange.c_str()); s >= 0) {
      return {at_site(s, "arm")};
    }
    if (const int b = mj_name2id(m, mjOBJ_BODY, options.flange.c_str()); b > 0) {
      return {at_body(b, "")};
    }
    std::vector<std::string> sites;
    for (int s = 0; s < m->nsite; ++s) sites.push_back(ModelName(m, mjOBJ_SITE, s));
    throw InputError(StrCat(origin, ": flange '", options.flange, "' is neither a site nor a "
                            "body of the model; its sites: ", JoinNames(sites)));
  }
  const std::string tag = "attachment_site";
  for (int s = 0; s < m->nsite; ++s) {
    const std::string n = ModelName(m, mjOBJ_SITE, s);
    if (n.size() < tag.size() || n.compare(n.size() - tag.size(), tag.size(), tag) != 0) continue;
    std::string arm = n.substr(0, n.size() - tag.size());
    while (!arm.empty() && (arm.back() == '/' || arm.back() == '_' || arm.back() == '-')) {
      arm.pop_back();
    }
    flanges.push_back(at_site(s, arm.empty() ? "arm" : arm));
  }
  if (!flanges.empty()) return flanges;
  // The chain's last link: the body of the deepest joint, when every deepest body hangs from it.
  int deepest = 0;
  for (int b = 1; b < m->nbody; ++b) deepest = std::max(deepest, JointDepth(m, b));
  if (deepest == 0) throw InputError(StrCat(origin, " has no hinge or slide joints to plan"));
  std::set<int> links;
  for (int b = 1; b < m->nbody; ++b) {
    if (JointDepth(m, b) != deepest) continue;
    int a = b;
    while (m->body_jntnum[a] == 0) a = m->body_parentid[a];
    links.insert(a);
  }
  // Several chains as deep (a dual-arm robot): an arm per chain when their names tell left
  // from right.
  std::vector<std::string> arms;
  if (links.size() > 1) {
    std::vector<std::string> names;
    for (int b : links) {
      names.push_back(ModelName(m, mjOBJ_BODY, b));
      std::string lower = names.back();
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      const bool left = lower.find("left") != std::string::npos;
      const bool right = lower.find("right") != std::string::npos;
      arms.push_back(left == right ? "" : left ? "left" : "right");
    }
    const bool sided = links.size() == 2 && !arms[0].empty() && !arms[1].empty() && arms[0] != arms[1];
    if (!sided) {
      throw InputError(StrCat(origin, " has no site named attachment_site and its chain ends in ",
                              links.size(), " links (", JoinNames(names),
                              "), which are not one left and one right arm; name the flange's "
                              "site or body with --flange"));
    }
  } else {
    arms.push_back("arm");
  }
  std::vector<Flange> out;
  size_t i = 0;
  for (const int last : links) {
    const std::string& arm = arms[i++];
    // A mounting frame on the last link: its one rigidly attached leaf body without collision
    // geoms (robosuite's `right_hand`, a tool frame kept as a body). The last link's own frame
    // may face back into the arm.
    std::vector<int> mounts;
    for (int b = last + 1; b < m->nbody; ++b) {
      int a = b;
      while (a != last && a > 0 && m->body_jntnum[a] == 0) a = m->body_parentid[a];
      if (a != last) continue;
      bool leaf = true, collides = false;
      for (int c = b + 1; c < m->nbody; ++c) leaf &= m->body_parentid[c] != b;
      for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
        collides |= m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
      }
      if (leaf && !collides) mounts.push_back(b);
    }
    if (mounts.size() == 1) {
      out.push_back(at_body(mounts.front(), StrCat("the mounting frame on the chain's last link '",
                                                   ModelName(m, mjOBJ_BODY, last), "', "), arm));
    } else {
      out.push_back(at_body(last, "the chain's last link, ", arm));
    }
  }
  return out;
}

// Hinge and slide joints from the world to `body`, world first, without joints an equality makes
// follow another (the planning joints, as RobotModel finds them).
std::vector<int> ChainJoints(const mjModel* m, int body) {
  std::vector<bool> follows(m->njnt, false);
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] == mjEQ_JOINT && m->eq_obj2id[e] >= 0) follows[m->eq_obj1id[e]] = true;
  }
  std::vector<int> path;
  for (int b = body; b > 0; b = m->body_parentid[b]) path.push_back(b);
  std::vector<int> joints;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    for (int j = m->body_jntadr[*it]; j >= 0 && j < m->body_jntadr[*it] + m->body_jntnum[*it]; ++j) {
      if ((m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) && !follows[j]) {
        joints.push_back(j);
      }
    }
  }
  return joints;
}

// A joint servo: ctrl in [lo, hi], force gain (ctrl - state), the state being the joint's
// position (bias_index 1) or velocity (bias_index 2); force-limited to +-force (0: unlimited).
void AddServo(mjSpec* spec, const std::string& name, const std::string& joint, int bias_index,
              double gain, double lo, double hi, double force) {
  mjsActuator* a = mjs_addActuator(spec, nullptr);
  mjs_setName(a->element, name.c_str());
  mjs_setString(a->target, joint.c_str());
  a->trntype = mjTRN_JOINT;
  a->gaintype = mjGAIN_FIXED;
  a->biastype = mjBIAS_AFFINE;
  std::fill(a->gainprm, a->gainprm + mjNGAIN, 0.0);
  std::fill(a->biasprm, a->biasprm + mjNBIAS, 0.0);
  a->gainprm[0] = gain;
  a->biasprm[bias_index] = -gain;
  a->ctrllimited = mjLIMITED_TRUE;
  a->ctrlrange[0] = lo;
  a->ctrlrange[1] = hi;
  a->forcelimited = force > 0 ? mjLIMITED_TRUE : mjLIMITED_FALSE;
  a->forcerange[0] = -force;
  a->forcerange[1] = force;
}

// The largest force the file's own actuators apply to joint j, 0 when unlimited.
double ForceLimit(const mjModel* m, int j) {
  double limit = 0;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) continue;
    if (!m->actuator_forcelimited[a]) return 0;
    const double gear = std::abs(m->actuator_gear[6 * a]);
    limit = std::max(limit, gear * std::max(std::abs(m->actuator_forcerange[2 * a]),
                                            std::abs(m->actuator_forcerange[2 * a + 1])));
  }
  if (limit == 0 && m->jnt_actfrclimited[j]) {
    limit = std::max(std::abs(m->jnt_actfrcrange[2 * j]), std::abs(m->jnt_actfrcrange[2 * j + 1]));
  }
  return limit;
}


ImportedRobot Import(const fs::path& file, const RobotImportOptions& options) {
  const std::string origin = StrCat("robot file '", file.string(), "'");
  ImportWarnings warnings;
  SpecPtr child = ParseSpecFile(file, origin);
  MakeAssetPathsAbsolute(child.get(), file);
  const MjModelPtr m0 = CompileSpec(child.get(), origin);
  const mjModel* m = m0.get();
  ImportedRobot out;
  out.model_name = SpecString(child->modelname);

  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) {
      throw InputError(StrCat(origin, ": body '", ModelName(m, mjOBJ_BODY, m->jnt_bodyid[j]),
                              "' has a free joint (a mobile or floating base); jist plans arms "
                              "on a fixed base: remove the free joint or mount the model on a "
                              "fixed body"));
    }
  }

  // Flanges and planning joints.
  const std::vector<Flange> flanges = FindFlanges(m, options, origin);
  std::set<int> planning;
  for (const Flange& f : flanges) {
    const std::vector<int> chain = ChainJoints(m, f.body);
    if (chain.empty()) {
      throw InputError(StrCat(origin, ": no hinge or slide joint moves the flange (", f.from, ")"));
    }
    for (int j : chain) {
      if (m->jnt_type[j] == mjJNT_BALL) continue;
      planning.insert(j);
    }
    out.notes.push_back(StrCat(origin, ": arm '", f.arm, "' ends at ", f.from, " (",
                               chain.size(), " joints)"));
  }

  // The start pose: the file's home, else its first keyframe, else qpos0.
  std::vector<double> home(m->qpos0, m->qpos0 + m->nq);
  std::string home_from = "qpos0 (the file has no keyframe)";
  if (m->nkey > 0) {
    int k = mj_name2id(m, mjOBJ_KEY, "home");
    home_from = "keyframe 'home'";
    if (k < 0) {
      k = 0;
      home_from = StrCat("keyframe '", ModelName(m, mjOBJ_KEY, 0), "' (the file has no 'home')");
    }
    home.assign(m->key_qpos + k * m->nq, m->key_qpos + (k + 1) * m->nq);
  }

  // Joint limits and user data.
  MjDataPtr d0(mj_makeData(m));
  std::copy(home.begin(), home.end(), d0->qpos);
  mj_forward(m, d0.get());
  std::vector<mjtNum> M(static_cast<size_t>(m->nv) * m->nv);
  mj_fullM(m, d0.get(), M.data());
  std::vector<std::string> unlimited, defaulted;
  child->nuser_jnt = std::max(child->nuser_jnt, 2);
  struct Servo {
    std::string joint;
    double lo, hi, vmax, kp, kv, force;
  };
  std::vector<Servo> servos;
  for (int j : planning) {
    const std::string name = ModelName(m, mjOBJ_JOINT, j);
    if (name.empty()) throw InputError(StrCat(origin, ": a joint of the arm has no name; name it"));
    mjsJoint* js = mjs_asJoint(mjs_findElement(child.get(), mjOBJ_JOINT, name.c_str()));
    JIST_DEMAND(js != nullptr, "joint ", name, " is in the model but not in its spec");
    const bool hinge = m->jnt_type[j] == mjJNT_HINGE;
    double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    if (!m->jnt_limited[j]) {
      if (!hinge) {
        throw InputError(StrCat(origin, ": slide joint '", name, "' of the arm has no range; "
                                "give it range=\"lo hi\""));
      }
      lo = -2 * M_PI;
      hi = 2 * M_PI;
      // The spec holds the file's units.
      const double turn = child->compiler.degree ? 360.0 : 2 * M_PI;
      js->limited = mjLIMITED_TRUE;
      js->range[0] = -turn;
      js->range[1] = turn;
      unlimited.push_back(name);
    }
    double vmax = m->nuser_jnt >= 2 ? m->jnt_user[j * m->nuser_jnt] : 0;
    double amax = m->nuser_jnt >= 2 ? m->jnt_user[j * m->nuser_jnt + 1] : 0;
    if (!(vmax > 0) || !(amax > 0)) {
      vmax = hinge ? kDefaultHingeVelocity : kDefaultSlideVelocity;
      amax = hinge ? kDefaultHingeAcceleration : kDefaultSlideAcceleration;
      defaulted.push_back(name);
    }
    std::vector<double> user(static_cast<size_t>(child->nuser_jnt), 0.0);
    int old_size = 0;
    const double* old = mjs_getDouble(js->userdata, &old_size);
    for (int i = 0; i < old_size && i < child->nuser_jnt; ++i) user[i] = old[i];
    user[0] = vmax;
    user[1] = amax;
    mjs_setDouble(js->userdata, user.data(), static_cast<int>(user.size()));
    const int dof = m->jnt_dofadr[j];
    const double inertia = M[static_cast<size_t>(dof) * m->nv + dof] + kPayloadInertia;
    servos.push_back({name, lo, hi, vmax, kServoOmega * kServoOmega * inertia,
                      2 * kServoOmega * inertia, ForceLimit(m, j)});
  }
  if (!unlimited.empty()) {
    out.notes.push_back(StrCat(origin, ": joints without a range get [-2 pi, 2 pi]: ",
                               JoinNames(unlimited)));
  }
  if (!defaulted.empty()) {
    out.notes.push_back(StrCat(origin, ": the file gives no velocity or acceleration limits (joint "
                               "user=\"vmax amax\") for ", JoinNames(defaulted), "; using ",
                               kDefaultHingeVelocity, " rad/s and ", kDefaultHingeAcceleration,
                               " rad/s^2 (slides ", kDefaultSlideVelocity, " m/s and ",
                               kDefaultSlideAcceleration, " m/s^2)"));
  }

  // What the composer and the executor bring themselves.
  const int dropped_actuators = m->nu;
  for (mjtObj type : {mjOBJ_ACTUATOR, mjOBJ_SENSOR, mjOBJ_KEY, mjOBJ_LIGHT}) {
    DeleteAll(child.get(), type);
  }
  {
    std::vector<mjsElement*> planes;
    mjsBody* world = mjs_findBody(child.get(), "world");
    for (mjsElement* e = mjs_firstChild(world, mjOBJ_GEOM, 0); e; e = mjs_nextChild(world, e, 0)) {
      if (mjs_asGeom(e)->type == mjGEOM_PLANE) planes.push_back(e);
    }
    for (mjsElement* e : planes) mjs_delete(child.get(), e);
  }
  for (const Servo& s : servos) {
    // A position servo: gain kp, bias -kp q; a velocity servo: gain kv, bias -kv qdot.
    AddServo(child.get(), s.joint + "_pos", s.joint, 1, s.kp, s.lo, s.hi, s.force);
    AddServo(child.get(), s.joint + "_vel", s.joint, 2, s.kv, -s.vmax, s.vmax, s.force);
  }
  if (dropped_actuators > 0) {
    out.notes.push_back(StrCat(origin, ": its ", dropped_actuators, " actuators are replaced by "
                               "the executor's position and velocity servos on the arm's joints"));
  }
  for (const Flange& f : flanges) {
    mjsBody* body = mjs_findBody(child.get(), ModelName(m, mjOBJ_BODY, f.body).c_str());
    if (body == nullptr) {
      throw InputError(StrCat(origin, ": the flange's body has no name; name it"));
    }
    mjsSite* site = mjs_addSite(body, nullptr);
    mjs_setName(site->element, (f.arm + "_flange").c_str());
    std::copy(f.pos.data(), f.pos.data() + 3, site->pos);
    std::copy(f.quat, f.quat + 4, site->quat);
    site->alt.type = mjORIENTATION_QUAT;
    site->size[0] = 0.005;
    site->group = 4;
  }

  // Into a fresh model in radians: attaching resolves the file's angles, Euler sequences and
  // defaults, so the text written below needs no compiler settings of its own.
  SpecPtr parent = MakeRadianSpec(out.model_name, child->nuser_jnt);
  mjsFrame* frame = mjs_addFrame(mjs_findBody(parent.get(), "world"), nullptr);
  if (mjs_attach(frame->element, child->element, "", "") == nullptr) {
    throw InputError(StrCat("MuJoCo cannot import ", origin, ": ", mjs_getError(parent.get())));
  }
  MjModelPtr m1 = CompileSpec(parent.get(), origin);

  // The home pose, free of self-collision.
  {
    std::vector<int> arm_joints(planning.begin(), planning.end());
    const HomePoseSearch search =
        MakeHomeCollisionFree(m1.get(), arm_joints, &home, origin, home_from);
    if (search.changed) {
      std::vector<double> q;
      for (int j : arm_joints) q.push_back(home[m1->jnt_qposadr[j]]);
      out.notes.push_back(StrCat(origin, ": its ", home_from, " puts ", search.collision,
                                 "; starting from a collision-free pose within ", search.radius,
                                 " rad of it instead: ", FormatJointValues(q)));
    } else {
      out.notes.push_back(StrCat(origin, ": home pose from its ", home_from));
    }
  }
  mjsKey* key = mjs_addKey(parent.get());
  mjs_setName(key->element, "home");
  mjs_setDouble(key->qpos, home.data(), static_cast<int>(home.size()));
  m1 = CompileSpec(parent.get(), origin);

  out.xml = SpecToXml(parent.get(), origin);
  CheckRoundTrip(m1.get(), out.xml, origin);
  if (const std::vector<std::string> w = warnings.Relevant(); !w.empty()) {
    throw InputError(StrCat("MuJoCo warned while importing ", origin, ": ", JoinNames(w, "; ")));
  }
  return out;
}

}  // namespace

bool FollowsRobotConventions(const std::string& xml) {
  for (const auto& [tag, name] : NamedElements(xml)) {
    if (tag == "site" && name.size() > 7 && name.compare(name.size() - 7, 7, "_flange") == 0) {
      return true;
    }
  }
  return false;
}

ImportedRobot ImportRobot(const fs::path& file, const RobotImportOptions& options) {
  return CachedPerFile<ImportedRobot>(file, options.flange,
                                      [&](const fs::path& path) { return Import(path, options); });
}

}  // namespace jist
