#include "model/compose.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <sstream>

#include <Eigen/SVD>
#include <tinyxml2.h>

#include "common/check.h"
#include "common/rng.h"
#include "model/catalog.h"
#include "model/home_pose.h"
#include "model/mujoco_load.h"
#include "model/self_contact.h"

namespace jist {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

// The sections of a part merged into the composition, in output order. Sections not listed
// (compiler, option, size, visual, statistic, keyframe) are written by the composer itself.
constexpr const char* kMergedSections[] = {"default", "asset",    "worldbody", "contact",
                                           "tendon",  "equality", "actuator",  "sensor",
                                           "custom"};

constexpr const char* kOrientationAttributes[] = {"quat", "euler", "axisangle", "xyaxes",
                                                  "zaxis"};

struct Part {
  std::string origin;
  std::unique_ptr<XMLDocument> doc;
  XMLElement* root = nullptr;  // <mujoco>
};

Part ParsePart(const std::string& origin, const std::string& xml) {
  Part part;
  part.origin = origin;
  part.doc = std::make_unique<XMLDocument>();
  if (part.doc->Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(StrCat("cannot parse MJCF ", origin, ": ", part.doc->ErrorStr()));
  }
  part.root = part.doc->FirstChildElement("mujoco");
  if (part.root == nullptr) {
    throw InputError(StrCat("MJCF ", origin, " has no <mujoco> root element"));
  }
  return part;
}

// Every part must agree with the composed model's compiler settings, or its numbers would be
// read differently once merged.
void CheckCompiler(const Part& part) {
  for (XMLElement* c = part.root->FirstChildElement("compiler"); c != nullptr;
       c = c->NextSiblingElement("compiler")) {
    const char* angle = c->Attribute("angle");
    if (angle == nullptr || std::string(angle) != "radian") {
      throw InputError(StrCat("MJCF ", part.origin, ": <compiler angle=\"",
                              angle ? angle : "(unset: degree)",
                              "\"> is not allowed; parts must use angle=\"radian\""));
    }
    if (const char* seq = c->Attribute("eulerseq"); seq != nullptr && std::string(seq) != "XYZ") {
      throw InputError(StrCat("MJCF ", part.origin, ": <compiler eulerseq=\"", seq,
                              "\"> is not allowed; parts must use eulerseq=\"XYZ\""));
    }
    for (const char* attr : {"meshdir", "texturedir", "assetdir"}) {
      if (c->Attribute(attr) != nullptr) {
        throw InputError(StrCat("MJCF ", part.origin, ": <compiler ", attr,
                                "> is not supported in composition; use paths relative to the "
                                "composed file or absolute paths"));
      }
    }
  }
  for (XMLElement* d = part.root->FirstChildElement("default"); d != nullptr;
       d = d->NextSiblingElement("default")) {
    for (XMLElement* child = d->FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      if (std::string(child->Name()) != "default") {
        throw InputError(StrCat("MJCF ", part.origin, ": top-level default <", child->Name(),
                                "> would apply to every part; put it in a named default class"));
      }
    }
  }
}

void ForEachElement(XMLElement* element, const std::function<void(XMLElement*)>& visit) {
  visit(element);
  for (XMLElement* child = element->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    ForEachElement(child, visit);
  }
}

XMLElement* FindByName(XMLElement* root, const char* tag, const std::string& name) {
  XMLElement* found = nullptr;
  ForEachElement(root, [&](XMLElement* e) {
    if (found == nullptr && std::string(e->Name()) == tag && e->Attribute("name") != nullptr &&
        name == e->Attribute("name")) {
      found = e;
    }
  });
  return found;
}

std::vector<std::string> ArmsOf(const Part& robot) {
  std::vector<std::string> arms;
  XMLElement* worldbody = robot.root->FirstChildElement("worldbody");
  if (worldbody == nullptr) return arms;
  const std::string suffix = "_flange";
  ForEachElement(worldbody, [&](XMLElement* e) {
    const char* name = e->Attribute("name");
    if (std::string(e->Name()) != "site" || name == nullptr) return;
    const std::string n = name;
    if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) {
      arms.push_back(n.substr(0, n.size() - suffix.size()));
    }
  });
  std::sort(arms.begin(), arms.end());
  return arms;
}

std::string ChooseArm(const std::vector<std::string>& arms, const std::string& requested,
                      const std::string& robot_id) {
  if (arms.empty()) {
    throw InputError(StrCat("robot '", robot_id,
                            "' has no site named <arm>_flange; every arm needs one"));
  }
  if (requested.empty()) {
    return std::find(arms.begin(), arms.end(), "right") != arms.end() ? "right" : arms.front();
  }
  if (std::find(arms.begin(), arms.end(), requested) == arms.end()) {
    throw InputError(StrCat("robot '", robot_id, "' has no arm '", requested,
                            "'; valid arms: ", JoinNames(arms)));
  }
  return requested;
}

std::string FormatNumbers(const double* values, int n) {
  std::ostringstream out;
  out.precision(12);
  for (int i = 0; i < n; ++i) out << (i ? " " : "") << values[i];
  return out.str();
}

// Values of a sub-model keyframe by joint and actuator name, read by compiling the part alone.
struct NamedKeyframe {
  std::map<std::string, std::vector<double>> qpos;
  std::map<std::string, double> ctrl;
};

NamedKeyframe ReadKeyframe(const mjModel* m, const std::string& key, const std::string& origin) {
  const int k = mj_name2id(m, mjOBJ_KEY, key.c_str());
  if (k < 0) throw InputError(StrCat("MJCF ", origin, " has no keyframe named '", key, "'"));
  NamedKeyframe out;
  for (int j = 0; j < m->njnt; ++j) {
    const int adr = m->jnt_qposadr[j];
    const int n = m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
    out.qpos[mj_id2name(m, mjOBJ_JOINT, j)] =
        std::vector<double>(m->key_qpos + k * m->nq + adr, m->key_qpos + k * m->nq + adr + n);
  }
  for (int a = 0; a < m->nu; ++a) {
    out.ctrl[mj_id2name(m, mjOBJ_ACTUATOR, a)] = m->key_ctrl[k * m->nu + a];
  }
  return out;
}

// The control that holds the given configuration: position servos get their joint's (or
// tendon's) current value, every other actuator zero. Requires mj_fwdPosition on d.
void HoldCtrl(const mjModel* m, const mjData* d, double* ctrl) {
  for (int a = 0; a < m->nu; ++a) {
    ctrl[a] = 0;
    const bool servo = m->actuator_gaintype[a] == mjGAIN_FIXED &&
                       m->actuator_biastype[a] == mjBIAS_AFFINE &&
                       m->actuator_biasprm[a * mjNBIAS + 1] != 0 &&
                       std::abs(m->actuator_biasprm[a * mjNBIAS + 1] +
                                m->actuator_gainprm[a * mjNGAIN]) < 1e-9;
    if (!servo) continue;
    const int target = m->actuator_trnid[2 * a];
    if (m->actuator_trntype[a] == mjTRN_JOINT) {
      ctrl[a] = d->qpos[m->jnt_qposadr[target]];
    } else if (m->actuator_trntype[a] == mjTRN_TENDON) {
      ctrl[a] = d->ten_length[target];
    }
    if (m->actuator_ctrllimited[a]) {
      ctrl[a] = std::clamp(ctrl[a], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    }
  }
}

std::string PrintDocument(const XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

// Builds the composed document; keyframes and exclusions are added by the caller.
class Composer {
 public:
  Composer(const std::string& model_name) {
    root_ = doc_.NewElement("mujoco");
    root_->SetAttribute("model", model_name.c_str());
    doc_.InsertEndChild(doc_.NewComment(
        StrCat(" ", model_name, ": composed by jist (robot + end effector + world); a standalone "
               "MJCF file that plain MuJoCo loads. ").c_str()));
    doc_.InsertEndChild(root_);
    XMLElement* compiler = Add(root_, "compiler");
    compiler->SetAttribute("angle", "radian");
    compiler->SetAttribute("eulerseq", "XYZ");
    compiler->SetAttribute("autolimits", "true");
    XMLElement* option = Add(root_, "option");
    option->SetAttribute("timestep", "0.002");
    option->SetAttribute("integrator", "implicit");
    option->SetAttribute("cone", "elliptic");
    option->SetAttribute("impratio", "10");
    size_ = Add(root_, "size");
    // One arena holds mjData's contacts, constraints and solver stack; a fixed size keeps
    // mj_makeData cheap and predictable instead of MuJoCo's size heuristic. 32 MB is several
    // times what the contacts and constraint rows of a cluttered scene with the arm sweeping
    // through it take at their peak, so no scene runs out of arena.
    size_->SetAttribute("memory", "32M");
    XMLElement* visual = Add(root_, "visual");
    XMLElement* global = Add(visual, "global");
    global->SetAttribute("offwidth", "1920");
    global->SetAttribute("offheight", "1080");
    Add(visual, "quality")->SetAttribute("shadowsize", "4096");
    XMLElement* headlight = Add(visual, "headlight");
    headlight->SetAttribute("ambient", "0.35 0.35 0.35");
    headlight->SetAttribute("diffuse", "0.5 0.5 0.5");
    headlight->SetAttribute("specular", "0.1 0.1 0.1");
    for (const char* section : kMergedSections) sections_[section] = Add(root_, section);
    XMLElement* light = Add(sections_["worldbody"], "light");
    light->SetAttribute("name", "key_light");
    light->SetAttribute("pos", "1.5 -1.0 3.5");
    light->SetAttribute("dir", "-0.35 0.25 -1");
    light->SetAttribute("directional", "true");
    light->SetAttribute("diffuse", "0.6 0.6 0.6");
    light->SetAttribute("castshadow", "true");
    keyframe_ = Add(root_, "keyframe");
  }

  XMLElement* section(const std::string& name) { return sections_.at(name); }
  XMLElement* keyframe() { return keyframe_; }
  XMLElement* size() { return size_; }
  XMLDocument& doc() { return doc_; }

  XMLElement* Add(XMLElement* parent, const char* tag) {
    XMLElement* e = doc_.NewElement(tag);
    parent->InsertEndChild(e);
    return e;
  }

  // Appends the children of every merged section of `part` to ours. The worldbody children go
  // under `worldbody_parent` when given (the robot's base body).
  void Merge(const Part& part, XMLElement* worldbody_parent = nullptr) {
    for (const char* name : kMergedSections) {
      for (XMLElement* sec = part.root->FirstChildElement(name); sec != nullptr;
           sec = sec->NextSiblingElement(name)) {
        XMLElement* target = sections_.at(name);
        if (std::string(name) == "worldbody" && worldbody_parent != nullptr) {
          target = worldbody_parent;
        }
        for (const XMLNode* child = sec->FirstChild(); child != nullptr;
             child = child->NextSibling()) {
          target->InsertEndChild(child->DeepClone(&doc_));
        }
      }
    }
    if (XMLElement* s = part.root->FirstChildElement("size")) {
      MaxIntAttribute(s, "nuser_jnt");
      MaxIntAttribute(s, "nuser_geom");
      MaxIntAttribute(s, "nuser_body");
      MaxIntAttribute(s, "nuser_site");
      MaxIntAttribute(s, "nuser_actuator");
    }
  }

  // Drops empty sections so the output reads cleanly.
  void Finish() {
    for (auto& [name, element] : sections_) {
      if (element->NoChildren()) root_->DeleteChild(element);
    }
    sections_.clear();
    if (keyframe_->NoChildren()) {
      root_->DeleteChild(keyframe_);
      keyframe_ = nullptr;
    }
  }

 private:
  void MaxIntAttribute(const XMLElement* from, const char* attr) {
    const int value = from->IntAttribute(attr, 0);
    if (value > size_->IntAttribute(attr, 0)) size_->SetAttribute(attr, value);
  }

  XMLDocument doc_;
  XMLElement* root_ = nullptr;
  XMLElement* size_ = nullptr;
  XMLElement* keyframe_ = nullptr;
  std::map<std::string, XMLElement*> sections_;
};

void AddFloor(Composer& c, double height) {
  XMLElement* asset = c.section("asset");
  XMLElement* tex = c.Add(asset, "texture");
  tex->SetAttribute("name", "floor_checker");
  tex->SetAttribute("type", "2d");
  tex->SetAttribute("builtin", "checker");
  tex->SetAttribute("rgb1", "0.32 0.34 0.36");
  tex->SetAttribute("rgb2", "0.26 0.28 0.30");
  tex->SetAttribute("width", "512");
  tex->SetAttribute("height", "512");
  XMLElement* mat = c.Add(asset, "material");
  mat->SetAttribute("name", "floor_material");
  mat->SetAttribute("texture", "floor_checker");
  mat->SetAttribute("texrepeat", "8 8");
  mat->SetAttribute("reflectance", "0.1");
  XMLElement* sky = c.Add(asset, "texture");
  sky->SetAttribute("name", "sky");
  sky->SetAttribute("type", "skybox");
  sky->SetAttribute("builtin", "gradient");
  sky->SetAttribute("rgb1", "0.55 0.65 0.75");
  sky->SetAttribute("rgb2", "0.1 0.1 0.12");
  sky->SetAttribute("width", "256");
  sky->SetAttribute("height", "256");
  XMLElement* floor = c.Add(c.section("worldbody"), "geom");
  floor->SetAttribute("name", "floor");
  floor->SetAttribute("type", "plane");
  floor->SetAttribute("size", "0 0 0.05");
  floor->SetAttribute("pos", StrCat("0 0 ", height).c_str());
  floor->SetAttribute("material", "floor_material");
  floor->SetAttribute("contype", "1");
  floor->SetAttribute("conaffinity", "1");
}

double FloorHeight(const Part& robot) {
  if (XMLElement* custom = robot.root->FirstChildElement("custom")) {
    for (XMLElement* n = custom->FirstChildElement("numeric"); n != nullptr;
         n = n->NextSiblingElement("numeric")) {
      if (n->Attribute("name") && std::string(n->Attribute("name")) == "jist_floor_height") {
        return n->DoubleAttribute("data", 0.0);
      }
    }
  }
  return 0.0;
}

XMLElement* GripperRootBody(const Part& gripper) {
  XMLElement* worldbody = gripper.root->FirstChildElement("worldbody");
  XMLElement* body = worldbody ? worldbody->FirstChildElement("body") : nullptr;
  if (body == nullptr || body->NextSiblingElement("body") != nullptr) {
    throw InputError(StrCat("end effector MJCF ", gripper.origin,
                            " must have exactly one root <body> in <worldbody>"));
  }
  if (body->Attribute("childclass") == nullptr) {
    throw InputError(StrCat("end effector MJCF ", gripper.origin, ": root body '",
                            body->Attribute("name") ? body->Attribute("name") : "",
                            "' needs a childclass, or the arm's defaults would apply to it"));
  }
  if (FindByName(body, "site", "tcp") == nullptr) {
    throw InputError(StrCat("end effector MJCF ", gripper.origin, " has no site named 'tcp'"));
  }
  int hull = 0;
  ForEachElement(body, [&](XMLElement* e) {
    const char* name = e->Attribute("name");
    if (std::string(e->Name()) == "site" && name && std::string(name).rfind("hull_", 0) == 0) {
      ++hull;
    }
  });
  if (hull < 4) {
    throw InputError(StrCat("end effector MJCF ", gripper.origin, " has ", hull,
                            " sites named hull_<i>; DISP needs at least 4 spanning its hull"));
  }
  return body;
}

// A camera named "wrist" on the end effector looking along the approach (the tcp's z), as a
// wrist camera is mounted: just outside the hull (its hull_<i> sites), off the closing axis
// (the tcp's y, kept horizontal in the image), a little behind the tcp and aimed beyond it,
// so the fingers and what they hold are in view rather than the palm.
void AddWristCamera(XMLElement* gripper_root, const mjModel* gripper, const std::string& origin) {
  const int tcp = mj_name2id(gripper, mjOBJ_SITE, "tcp");
  JIST_DEMAND(tcp >= 0, "the end effector ", origin, " has no tcp site");
  const int body = gripper->site_bodyid[tcp];
  XMLElement* element = gripper_root;
  if (body != 1) {
    const char* name = mj_id2name(gripper, mjOBJ_BODY, body);
    element = name != nullptr ? FindByName(gripper_root, "body", name) : nullptr;
    if (element == nullptr) {
      throw InputError(StrCat("end effector MJCF ", origin, ": the body of site 'tcp' needs a "
                              "name, so the wrist camera can be mounted on it"));
    }
  }
  // Poses in the tcp's body frame B.
  const Transform X_BT = TransformFromPosQuat(gripper->site_pos + 3 * tcp,
                                              gripper->site_quat + 4 * tcp);
  // Hull sites may sit on other bodies: their positions at qpos0, in the tcp frame.
  MjDataPtr d(mj_makeData(gripper));
  mj_kinematics(gripper, d.get());
  const Transform X_TW =
      (TransformFromPosMat(d->xpos + 3 * body, d->xmat + 9 * body) * X_BT).inverse();
  double side = 0.03, back = 0;
  for (int i = 0; i < gripper->nsite; ++i) {
    const char* name = mj_id2name(gripper, mjOBJ_SITE, i);
    if (name == nullptr || std::string(name).rfind("hull_", 0) != 0) continue;
    const Vec3 p_T = X_TW * Vec3(d->site_xpos[3 * i], d->site_xpos[3 * i + 1],
                                 d->site_xpos[3 * i + 2]);
    side = std::max(side, std::abs(p_T.x()));
    back = std::min(back, p_T.z());
  }
  const Vec3 eye_T(side + 0.03, 0, std::max(back, -0.08));
  const Vec3 aim_T(0, 0, 0.05);
  const Vec3 z_cam = (eye_T - aim_T).normalized();  // MuJoCo cameras look along their -z
  Vec3 x_cam = Vec3::UnitY() - Vec3::UnitY().dot(z_cam) * z_cam;
  x_cam.normalize();
  const Vec3 y_cam = z_cam.cross(x_cam);
  const Eigen::Matrix3d& R = X_BT.linear();
  const Vec3 pos = X_BT * eye_T, x = R * x_cam, y = R * y_cam;
  XMLElement* camera = element->GetDocument()->NewElement("camera");
  camera->SetAttribute("name", "wrist");
  camera->SetAttribute("pos", FormatNumbers(pos.data(), 3).c_str());
  const double axes[6] = {x.x(), x.y(), x.z(), y.x(), y.y(), y.z()};
  camera->SetAttribute("xyaxes", FormatNumbers(axes, 6).c_str());
  camera->SetAttribute("fovy", 70);
  element->InsertEndChild(camera);
}

// Numbers MuJoCo compiles but no robot, hand or scene has: near 1e300 they overflow the
// bounding volumes of the collision code, which then recurses without end.
void CheckMagnitudes(const mjModel* m, const std::string& origin) {
  constexpr double kMaxLength = 1000;   // m
  constexpr double kMaxMass = 1e6;      // kg
  const auto name = [&](mjtObj type, int id) {
    const char* n = mj_id2name(m, type, id);
    return n ? StrCat("'", n, "'") : StrCat("#", id);
  };
  const auto check = [&](const mjtNum* v, int count, double limit, const char* kind,
                         mjtObj type, int id, const char* field, const char* unit) {
    for (int i = 0; i < count; ++i) {
      if (!(std::abs(v[i]) <= limit)) {
        throw InputError(StrCat("MJCF ", origin, ": ", kind, " ", name(type, id), " has ", field,
                                " ", v[i], "; a model's values stay within +-", limit, " ",
                                unit));
      }
    }
  };
  for (int b = 0; b < m->nbody; ++b) {
    check(m->body_pos + 3 * b, 3, kMaxLength, "body", mjOBJ_BODY, b, "pos", "m");
    check(m->body_ipos + 3 * b, 3, kMaxLength, "body", mjOBJ_BODY, b, "inertial pos", "m");
    check(m->body_mass + b, 1, kMaxMass, "body", mjOBJ_BODY, b, "mass", "kg");
  }
  for (int g = 0; g < m->ngeom; ++g) {
    check(m->geom_pos + 3 * g, 3, kMaxLength, "geom", mjOBJ_GEOM, g, "pos", "m");
    check(m->geom_size + 3 * g, 3, kMaxLength, "geom", mjOBJ_GEOM, g, "size", "m");
  }
  for (int s = 0; s < m->nsite; ++s) {
    check(m->site_pos + 3 * s, 3, kMaxLength, "site", mjOBJ_SITE, s, "pos", "m");
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_limited[j]) {
      check(m->jnt_range + 2 * j, 2, kMaxLength, "joint", mjOBJ_JOINT, j, "range", "(rad or m)");
    }
  }
  for (int c = 0; c < m->ncam; ++c) {
    check(m->cam_pos + 3 * c, 3, kMaxLength, "camera", mjOBJ_CAMERA, c, "pos", "m");
  }
}

// DISP measures the end effector by the convex hull of its hull_<i> sites; sites on a line or
// in a plane give a hull without volume, and every distance to it degenerates.
void CheckHullSpansVolume(const mjModel* gripper, const std::string& origin) {
  MjDataPtr d(mj_makeData(gripper));
  mj_kinematics(gripper, d.get());
  std::vector<Vec3> points;
  for (int i = 0; i < gripper->nsite; ++i) {
    const char* name = mj_id2name(gripper, mjOBJ_SITE, i);
    if (name == nullptr || std::string(name).rfind("hull_", 0) != 0) continue;
    points.emplace_back(d->site_xpos[3 * i], d->site_xpos[3 * i + 1], d->site_xpos[3 * i + 2]);
  }
  if (points.size() < 4) return;  // GripperRootBody names the count
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixXd centred(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) centred.row(static_cast<int>(i)) = points[i] - mean;
  const Vec3 spread = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues() /
                      std::sqrt(static_cast<double>(points.size()));
  constexpr double kMinSpread = 0.001;  // m, root mean square about the centroid
  if (spread.z() < kMinSpread) {
    throw InputError(StrCat("end effector MJCF ", origin, ": its ", points.size(),
                            " hull_<i> sites lie ", spread.y() < kMinSpread ? "on a line" :
                            "in a plane", " (spread ", Fixed(spread.x() * 1000, 1), " x ",
                            Fixed(spread.y() * 1000, 1), " x ", Fixed(spread.z() * 1000, 1),
                            " mm); DISP needs hull sites spanning the end effector's volume, "
                            "at least 1 mm in every direction"));
  }
}

void AddCustomText(Composer& c, const char* name, const std::string& data) {
  XMLElement* t = c.Add(c.section("custom"), "text");
  t->SetAttribute("name", name);
  t->SetAttribute("data", data.c_str());
}

void AddCustomNumeric(Composer& c, const char* name, const std::vector<double>& data) {
  XMLElement* t = c.Add(c.section("custom"), "numeric");
  t->SetAttribute("name", name);
  t->SetAttribute("size", static_cast<int>(data.size()));
  t->SetAttribute("data", FormatNumbers(data.data(), static_cast<int>(data.size())).c_str());
}

std::string ModelJointName(const mjModel* m, int j) {
  const char* name = mj_id2name(m, mjOBJ_JOINT, j);
  return name ? name : "";
}

// Writes one <key> from the compiled model: qpos0, then the named values, then the ctrl that
// holds that configuration with gripper and explicit overrides applied.
void WriteKeyframe(Composer& c, const mjModel* m, const KeyframeSpec& spec,
                   const std::vector<const NamedKeyframe*>& layers,
                   const std::map<std::string, double>& gripper_ctrl) {
  MjDataPtr d(mj_makeData(m));
  mju_copy(d->qpos, m->qpos0, m->nq);
  const std::string origin =
      spec.origin.empty() ? StrCat("keyframe '", spec.name, "'") : spec.origin;
  auto apply = [&](const std::map<std::string, std::vector<double>>& values, bool strict) {
    for (const auto& [joint, q] : values) {
      const int j = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
      if (j < 0) {
        if (strict) {
          std::vector<std::string> joints;
          for (int i = 0; i < m->njnt; ++i) joints.push_back(ModelJointName(m, i));
          throw InputError(StrCat(origin, " names joint '", joint, "', which the composed model "
                                  "does not have", DidYouMean(joint, joints)));
        }
        continue;
      }
      const int n = m->jnt_type[j] == mjJNT_FREE ? 7 : m->jnt_type[j] == mjJNT_BALL ? 4 : 1;
      if (static_cast<int>(q.size()) != n) {
        throw InputError(StrCat(origin, ": joint '", joint, "' takes ", n, " qpos values, got ",
                                q.size()));
      }
      const bool scalar = m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE;
      if (strict && scalar && m->jnt_limited[j]) {
        // A little slack: values are written with 12 digits and read back.
        const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
        const double slack = 1e-9 * std::max(1.0, hi - lo);
        if (!(q[0] >= lo - slack && q[0] <= hi + slack)) {
          throw InputError(StrCat(origin, ": joint '", joint, "' = ", q[0],
                                  " is outside its range [", lo, ", ", hi, "]",
                                  m->jnt_type[j] == mjJNT_HINGE ? " rad" : " m"));
        }
      }
      for (int i = 0; i < n; ++i) d->qpos[m->jnt_qposadr[j] + i] = q[i];
    }
  };
  for (const NamedKeyframe* layer : layers) apply(layer->qpos, false);
  apply(spec.joint_qpos, true);
  mj_fwdPosition(m, d.get());
  std::vector<double> ctrl(m->nu, 0.0);
  HoldCtrl(m, d.get(), ctrl.data());
  auto override_ctrl = [&](const std::map<std::string, double>& values, bool strict) {
    for (const auto& [name, value] : values) {
      const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
      if (a < 0) {
        if (strict) {
          throw InputError(StrCat(origin, " names actuator '", name,
                                  "', which the composed model does not have"));
        }
        continue;
      }
      ctrl[a] = value;
    }
  };
  override_ctrl(gripper_ctrl, false);
  override_ctrl(spec.actuator_ctrl, true);
  XMLElement* key = c.Add(c.keyframe(), "key");
  key->SetAttribute("name", spec.name.c_str());
  key->SetAttribute("qpos", FormatNumbers(d->qpos, m->nq).c_str());
  if (m->nu > 0) key->SetAttribute("ctrl", FormatNumbers(ctrl.data(), m->nu).c_str());
}

// The bodies under `element` with a free joint (named), in document order.
void CollectFreeBodies(const XMLElement* element, std::vector<std::string>& names) {
  for (const XMLElement* b = element->FirstChildElement("body"); b != nullptr;
       b = b->NextSiblingElement("body")) {
    bool free = b->FirstChildElement("freejoint") != nullptr;
    for (const XMLElement* j = b->FirstChildElement("joint"); j != nullptr;
         j = j->NextSiblingElement("joint")) {
      if (const char* type = j->Attribute("type"); type != nullptr && std::string(type) == "free") {
        free = true;
      }
    }
    if (free && b->Attribute("name") != nullptr) names.push_back(b->Attribute("name"));
    CollectFreeBodies(b, names);
  }
}

// A compiled model cannot gain constraints, so every (suction cup, free body) pair gets its
// weld here, inactive; relpose is set when a seal forms.
void AddSealWelds(Composer& c, const mjModel* gripper, const std::vector<Part>& parts) {
  std::vector<std::string> cups, bodies;
  for (int a = 0; a < gripper->nu; ++a) {
    if (gripper->actuator_trntype[a] == mjTRN_BODY) {
      cups.push_back(mj_id2name(gripper, mjOBJ_BODY, gripper->actuator_trnid[2 * a]));
    }
  }
  if (cups.empty()) return;
  for (const Part& part : parts) {
    for (const XMLElement* w = part.root->FirstChildElement("worldbody"); w != nullptr;
         w = w->NextSiblingElement("worldbody")) {
      CollectFreeBodies(w, bodies);
    }
  }
  for (const std::string& cup : cups) {
    for (const std::string& body : bodies) {
      XMLElement* weld = c.Add(c.section("equality"), "weld");
      weld->SetAttribute("name", StrCat("seal_", cup, "_", body).c_str());
      weld->SetAttribute("body1", cup.c_str());
      weld->SetAttribute("body2", body.c_str());
      weld->SetAttribute("active", "false");
    }
  }
}

}  // namespace

std::vector<std::string> RobotArms(const std::string& robot_id_or_path) {
  const CatalogEntry entry = ResolveRobot(robot_id_or_path);
  return ArmsOf(ParsePart(entry.mjcf.string(), entry.xml));
}

ComposedModel Compose(const CompositionRequest& request) {
  // 1. Read and check the robot and end-effector files, alone.
  const CatalogEntry robot_entry = ResolveRobot(request.robot, request.flange);
  const CatalogEntry gripper_entry = ResolveGripper(request.gripper);
  const std::string& robot_xml = robot_entry.xml;
  const std::string& gripper_xml = gripper_entry.xml;
  Part robot = ParsePart(robot_entry.mjcf.string(), robot_xml);
  Part gripper = ParsePart(gripper_entry.mjcf.string(), gripper_xml);
  CheckCompiler(robot);
  CheckCompiler(gripper);
  const MjModelPtr robot_alone = LoadModelFromXml(robot_xml, robot_entry.mjcf.string());
  const MjModelPtr gripper_alone = LoadModelFromXml(gripper_xml, gripper_entry.mjcf.string());
  CheckMagnitudes(robot_alone.get(), robot.origin);
  CheckMagnitudes(gripper_alone.get(), gripper.origin);
  const NamedKeyframe robot_home = ReadKeyframe(robot_alone.get(), "home", robot.origin);
  const NamedKeyframe gripper_open = ReadKeyframe(gripper_alone.get(), "open", gripper.origin);
  const NamedKeyframe gripper_closed =
      ReadKeyframe(gripper_alone.get(), "closed", gripper.origin);

  ComposedModel out;
  out.robot_id = robot_entry.id;
  out.gripper_id = gripper_entry.id;
  out.notes = robot_entry.notes;
  out.notes.insert(out.notes.end(), gripper_entry.notes.begin(), gripper_entry.notes.end());
  out.arms = ArmsOf(robot);
  out.arm = ChooseArm(out.arms, request.arm, robot_entry.id);

  std::vector<Part> parts;
  for (const MjcfPart& p : request.parts) {
    parts.push_back(ParsePart(p.origin, p.xml));
    CheckCompiler(parts.back());
  }

  // 2. Mount the end effector on the planning arm's flange and rename that site "flange".
  XMLElement* flange = FindByName(robot.root->FirstChildElement("worldbody"), "site",
                                  out.arm + "_flange");
  XMLElement* flange_body = flange->Parent()->ToElement();
  XMLElement* mount = robot.doc->NewElement("body");
  mount->SetAttribute("name", "gripper_mount");
  if (const char* pos = flange->Attribute("pos")) mount->SetAttribute("pos", pos);
  for (const char* attr : kOrientationAttributes) {
    if (const char* v = flange->Attribute(attr)) mount->SetAttribute(attr, v);
  }
  XMLElement* gripper_body = GripperRootBody(gripper);
  CheckHullSpansVolume(gripper_alone.get(), gripper.origin);
  if (FindByName(gripper_body, "camera", "wrist") == nullptr) {
    AddWristCamera(gripper_body, gripper_alone.get(), gripper.origin);
  }
  mount->InsertEndChild(gripper_body->DeepClone(robot.doc.get()));
  flange_body->InsertEndChild(mount);
  flange->SetAttribute("name", "flange");

  // 3. Merge robot (under a base body placed in the world), end effector sections, parts.
  auto build = [&](const std::vector<std::pair<std::string, std::string>>& excludes,
                   bool with_parts) {
    auto c = std::make_unique<Composer>(request.model_name.empty()
                                            ? out.robot_id + "_" + out.gripper_id
                                            : request.model_name);
    if (request.add_floor) AddFloor(*c, FloorHeight(robot));
    XMLElement* base = c->Add(c->section("worldbody"), "body");
    base->SetAttribute("name", "robot_base");
    const Vec3 p = request.X_WB.translation();
    base->SetAttribute("pos", StrCat(p.x(), " ", p.y(), " ", p.z()).c_str());
    double q[4];
    QuatWxyz(request.X_WB, q);
    base->SetAttribute("quat", FormatNumbers(q, 4).c_str());
    c->Merge(robot, base);
    // The gripper's root body is already mounted; merge everything but its worldbody.
    {
      Part rest = ParsePart(gripper.origin, gripper_xml);
      rest.root->DeleteChild(rest.root->FirstChildElement("worldbody"));
      c->Merge(rest);
    }
    if (with_parts) {
      for (const Part& part : parts) c->Merge(part);
    }
    for (const auto& [b1, b2] : excludes) {
      XMLElement* e = c->Add(c->section("contact"), "exclude");
      e->SetAttribute("body1", b1.c_str());
      e->SetAttribute("body2", b2.c_str());
    }
    return c;
  };

  // 4. Body pairs touching by construction, found on robot + end effector alone.
  if (request.exclude_always_touching) {
    auto probe = build({}, false);
    probe->Finish();
    const MjModelPtr m = LoadModelFromXml(PrintDocument(probe->doc()), "the composed model");
    Rng rng(20180521);
    for (const auto& [b1, b2] : AlwaysTouchingBodies(m.get(), 400, 0.95, rng)) {
      const char* n1 = mj_id2name(m.get(), mjOBJ_BODY, b1);
      const char* n2 = mj_id2name(m.get(), mjOBJ_BODY, b2);
      if (n1 == nullptr || n2 == nullptr) {
        throw InputError(StrCat("the composed model of ", out.robot_id, " + ", out.gripper_id,
                                ": bodies #", b1, " and #", b2, " touch in every configuration, "
                                "and an unnamed body cannot be excluded; name it in its file"));
      }
      out.always_touching.emplace_back(n1, n2);
    }
  }

  // 5. An imported robot's home pose was made free of self-collision without the end
  // effector, which may fold into the arm there: the search runs again with it mounted.
  NamedKeyframe home = robot_home;
  if (robot_entry.imported) {
    auto probe = build(out.always_touching, false);
    probe->Finish();
    const std::string origin = StrCat(out.robot_id, " + ", out.gripper_id);
    const MjModelPtr m = LoadModelFromXml(PrintDocument(probe->doc()), "the composed model");
    std::vector<double> q(m->qpos0, m->qpos0 + m->nq);
    for (const NamedKeyframe* layer : {&robot_home, &gripper_open}) {
      for (const auto& [joint, values] : layer->qpos) {
        const int j = mj_name2id(m.get(), mjOBJ_JOINT, joint.c_str());
        if (j >= 0) std::copy(values.begin(), values.end(), q.begin() + m->jnt_qposadr[j]);
      }
    }
    const int site = mj_name2id(m.get(), mjOBJ_SITE, "flange");
    std::vector<int> arm_joints;
    for (int b = m->site_bodyid[site]; b > 0; b = m->body_parentid[b]) {
      for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
        if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) arm_joints.push_back(j);
      }
    }
    const HomePoseSearch search =
        MakeHomeCollisionFree(m.get(), arm_joints, &q, origin, "home pose");
    if (search.changed) {
      std::vector<double> arm_q;
      for (auto it = arm_joints.rbegin(); it != arm_joints.rend(); ++it) {
        const double v = q[m->jnt_qposadr[*it]];
        home.qpos[mj_id2name(m.get(), mjOBJ_JOINT, *it)] = {v};
        arm_q.push_back(v);
      }
      out.notes.push_back(StrCat(origin, ": with the end effector mounted, the home pose puts ",
                                 search.collision, "; starting from a collision-free pose within ",
                                 search.radius, " rad of it instead: ", FormatJointValues(arm_q)));
    }
  }

  // 6. Metadata, seal welds, then keyframes computed on the compiled model.
  auto composer = build(out.always_touching, true);
  AddSealWelds(*composer, gripper_alone.get(), parts);
  std::vector<std::string> gripper_actuators;
  std::vector<double> open_ctrl, closed_ctrl;
  for (int a = 0; a < gripper_alone->nu; ++a) {
    const char* raw = mj_id2name(gripper_alone.get(), mjOBJ_ACTUATOR, a);
    const std::string name = raw == nullptr ? "" : raw;
    if (name.empty() || name.find_first_of(" \t\n\r") != std::string::npos) {
      throw InputError(StrCat(gripper.origin, ": actuator #", a, " ('", name, "') needs a name "
                              "without spaces: the composed model lists the end effector's "
                              "actuators by name, separated by spaces"));
    }
    gripper_actuators.push_back(name);
    open_ctrl.push_back(gripper_open.ctrl.at(name));
    closed_ctrl.push_back(gripper_closed.ctrl.at(name));
  }
  AddCustomText(*composer, "jist_robot", out.robot_id);
  AddCustomText(*composer, "jist_gripper", out.gripper_id);
  AddCustomText(*composer, "jist_arm", out.arm);
  if (!gripper_actuators.empty()) {  // MuJoCo rejects empty custom fields
    AddCustomText(*composer, "jist_gripper_actuators", JoinNames(gripper_actuators, " "));
    AddCustomNumeric(*composer, "jist_gripper_open", open_ctrl);
    AddCustomNumeric(*composer, "jist_gripper_closed", closed_ctrl);
  }
  {
    // Compile once without keyframes to learn the qpos layout.
    XMLDocument copy;
    composer->doc().DeepCopy(&copy);
    tinyxml2::XMLElement* root = copy.FirstChildElement("mujoco");
    if (XMLElement* k = root->FirstChildElement("keyframe")) root->DeleteChild(k);
    for (const char* name : kMergedSections) {
      XMLElement* s = root->FirstChildElement(name);
      if (s != nullptr && s->NoChildren()) root->DeleteChild(s);
    }
    const MjModelPtr m = LoadModelFromXml(PrintDocument(copy), "the composed model");
    std::vector<KeyframeSpec> keys = {KeyframeSpec{"home", {}, {}}};
    for (const KeyframeSpec& k : request.keyframes) {
      if (k.name == "home") {
        keys.front() = k;
      } else {
        keys.push_back(k);
      }
    }
    for (const KeyframeSpec& k : keys) {
      WriteKeyframe(*composer, m.get(), k, {&home, &gripper_open}, gripper_open.ctrl);
    }
  }
  composer->Finish();
  out.xml = PrintDocument(composer->doc());
  const std::string composed = StrCat("the composed model of ", out.robot_id, " + ", out.gripper_id);
  // Fails loudly if anything is off; the scene's parts are checked here, in the whole.
  CheckMagnitudes(LoadModelFromXml(out.xml, composed).get(), composed);
  return out;
}

}  // namespace jist
