#include "scene/scene_builder.h"

#include <algorithm>
#include <sstream>

#include "collision/shapes.h"
#include "common/check.h"
#include "model/catalog.h"
#include "model/mujoco_load.h"
#include "scene/robot_placement.h"

namespace jist {
namespace {

std::string PedestalMjcf(const RobotPlacement& p, const Transform& X_WB) {
  std::ostringstream out;
  out.precision(10);
  const double h = p.pedestal_height;
  const Vec3 c = X_WB.translation();
  out << "<mujoco model=\"pedestal\"><worldbody><body name=\"robot_pedestal\" pos=\"" << c.x()
      << " " << c.y() << " " << c.z() - h / 2 << "\"><geom name=\"robot_pedestal\" type=\"box\" "
      << "size=\"" << p.pedestal_half_size.x() << " " << p.pedestal_half_size.y() << " " << h / 2
      << "\" rgba=\"0.3 0.31 0.33 1\" group=\"2\"/></body></worldbody></mujoco>";
  return out.str();
}

std::string BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name ? name : (body == 0 ? "world" : StrCat("body #", body));
}

std::string GeomLabel(const mjModel* m, int g) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  return name ? StrCat("geom '", name, "'") : StrCat("a geom of body '", BodyName(m, m->geom_bodyid[g]), "'");
}

// The robot's bodies: the subtree of "robot_base".
std::vector<bool> RobotBodies(const mjModel* m) {
  const int base = mj_name2id(m, mjOBJ_BODY, "robot_base");
  std::vector<bool> robot(m->nbody, false);
  for (int b = 1; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a]) {
      if (a == base) robot[b] = true;
    }
  }
  return robot;
}

// The start state must be free of contact: MuJoCo's contacts for everything that can move,
// and FCL between the robot's fixed parts and the environment (MuJoCo never collides two
// bodies welded to the world, so it would not notice a robot base inside a table).
void CheckStart(const std::string& xml, const std::string& origin) {
  const MjModelPtr model = LoadModelFromXml(xml, origin);
  const mjModel* m = model.get();
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "start"));
  mj_forward(m, d.get());
  const std::vector<bool> robot = RobotBodies(m);
  const int pedestal = mj_name2id(m, mjOBJ_BODY, "robot_pedestal");
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    const int b1 = m->geom_bodyid[g1];
    if (!robot[b1] || m->body_weldid[b1] != 0 || m->geom_contype[g1] == 0) continue;
    const FclShape s1 = MakeFclShape(m, g1);
    const fcl::Transform3d X1 = FclTransform(d->geom_xpos + 3 * g1, d->geom_xmat + 9 * g1);
    for (int g2 = 0; g2 < m->ngeom; ++g2) {
      const int b2 = m->geom_bodyid[g2];
      if (robot[b2] || b2 == pedestal || m->geom_contype[g2] == 0) continue;
      if (m->geom_type[g2] == mjGEOM_PLANE) continue;  // robots stand on floors
      const FclShape s2 = MakeFclShape(m, g2);
      const fcl::Transform3d X2 = FclTransform(d->geom_xpos + 3 * g2, d->geom_xmat + 9 * g2);
      result.clear();
      if (fcl::collide(s1.get(), X1, s2.get(), X2, request, result) > 0) {
        throw InputError(StrCat(origin, ": the robot is placed inside the environment: its body '",
                                BodyName(m, b1), "' overlaps ", GeomLabel(m, g2),
                                "; move the robot's base in the scene file"));
      }
    }
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist > -1e-4) continue;
    throw InputError(StrCat(origin, ": the start state is in collision: body '",
                            BodyName(m, m->geom_bodyid[con.geom1]), "' penetrates body '",
                            BodyName(m, m->geom_bodyid[con.geom2]), "' by ",
                            -con.dist * 1000, " mm"));
  }
}

// The scene's views as fixed world cameras. A view looks as MuJoCo's free camera with the same
// lookat, distance, azimuth and elevation does: along (cos el cos az, cos el sin az, sin el),
// its image's x axis level.
std::string ViewsMjcf(const SceneSpec& spec) {
  std::string xml = "<mujoco><worldbody>\n";
  for (const SceneView& view : SceneViews(spec)) {
    const SceneCamera& c = view.camera;
    const double az = c.azimuth * M_PI / 180, el = c.elevation * M_PI / 180;
    const Vec3 forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Vec3 eye = c.lookat - c.distance * forward;
    const Vec3 x = forward.cross(Vec3::UnitZ()).normalized();
    const Vec3 y = (-forward).cross(x);
    xml += StrCat("  <camera name=\"", view.name, "\" pos=\"", eye.x(), " ", eye.y(), " ",
                  eye.z(), "\" xyaxes=\"", x.x(), " ", x.y(), " ", x.z(), " ", y.x(), " ",
                  y.y(), " ", y.z(), "\"/>\n");
  }
  return xml + "</worldbody></mujoco>\n";
}

Scene Compose(Scene scene) {
  const SceneRequest& request = scene.request;
  const SceneSpec& spec = scene.spec;
  const std::string robot_id = ResolveRobot(request.robot, request.flange).id;
  const RobotPlacement* found = spec.FindPlacement(robot_id);
  JIST_DEMAND(found != nullptr, "BuildScene places every robot before composing");
  const RobotPlacement& placement = *found;
  scene.X_WB = MakeTransform(placement.base,
                             Quat(Eigen::AngleAxisd(placement.yaw, Vec3::UnitZ())));

  CompositionRequest c;
  c.robot = request.robot;
  c.gripper = request.gripper;
  c.arm = request.arm;
  c.flange = request.flange;
  c.X_WB = scene.X_WB;
  c.add_floor = false;
  c.parts.push_back({spec.mjcf.string(), SceneMjcfText(spec)});
  if (placement.pedestal_height > 0) {
    c.parts.push_back({"the robot's pedestal", PedestalMjcf(placement, scene.X_WB)});
  }
  c.parts.push_back({"the scene's objects", ObjectsMjcf(scene.objects)});
  c.parts.push_back({"the scene's views", ViewsMjcf(spec)});
  KeyframeSpec start;
  start.name = "start";
  for (const auto& [joint, value] : placement.start_joints) start.joint_qpos[joint] = {value};
  if (!placement.start_joints.empty() && request.start_qpos.empty()) {
    start.origin = StrCat("scene '", spec.file.string(), "': robots.",
                          spec.robots.count(robot_id) ? robot_id : "default", ".start");
  }
  for (const auto& [joint, values] : request.start_qpos) start.joint_qpos[joint] = values;
  c.keyframes.push_back(start);
  c.model_name = StrCat(robot_id, "_", ResolveGripper(request.gripper).id, "_", spec.id, "_seed",
                        request.seed, request.redraw > 0 ? StrCat("_draw", request.redraw) : "");
  scene.composed = jist::Compose(c);
  for (const std::string& note : scene.composed.notes) {
    if (std::find(scene.notes.begin(), scene.notes.end(), note) == scene.notes.end()) {
      scene.notes.push_back(note);
    }
  }
  CheckStart(scene.composed.xml, StrCat("scene '", spec.id, "' with ", robot_id));
  return scene;
}

// The robot's collision geoms posed at its start state, to keep generated objects off it.
class RobotAtStart {
 public:
  explicit RobotAtStart(const std::string& xml) : model_(LoadModelFromXml(xml, "the scene")) {
    const mjModel* m = model_.get();
    MjDataPtr d(mj_makeData(m));
    mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "start"));
    mj_kinematics(m, d.get());
    const std::vector<bool> robot = RobotBodies(m);
    for (int g = 0; g < m->ngeom; ++g) {
      if (!robot[m->geom_bodyid[g]] || m->geom_contype[g] == 0) continue;
      shapes_.push_back(MakeFclShape(m, g));
      poses_.push_back(FclTransform(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g));
    }
  }

  // True when the object stays `margin` away from every robot geom.
  bool Clear(const SceneObject& o, double margin) const {
    FclShape shape;
    switch (o.shape.kind) {
      case ShapeKind::kBox:
        shape = std::make_shared<fcl::Boxd>(2 * o.shape.half_size);
        break;
      case ShapeKind::kCylinder:
        shape = std::make_shared<fcl::Cylinderd>(o.shape.half_size.x(), 2 * o.shape.half_size.z());
        break;
      case ShapeKind::kMesh:
        shape = MakeFclConvex(o.shape.mesh->hull.vertices, o.shape.mesh->hull.triangles);
        break;
    }
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.linear() = o.X_WO.linear();
    X.translation() = o.X_WO.translation();
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    for (size_t i = 0; i < shapes_.size(); ++i) {
      result.clear();
      if (fcl::distance(shape.get(), X, shapes_[i].get(), poses_[i], request, result) < margin) {
        return false;
      }
    }
    return true;
  }

 private:
  MjModelPtr model_;
  std::vector<FclShape> shapes_;
  std::vector<fcl::Transform3d> poses_;
};

}  // namespace

void CheckSceneRequest(const SceneRequest& request) {
  if (request.objects != -1 && !(request.objects >= 0 && request.objects <= kMaxClutterObjects)) {
    throw InputError(StrCat("objects ", request.objects, ": expected 0 .. ", kMaxClutterObjects,
                            " clutter objects, or -1 for the scene's own count"));
  }
  if (request.clearance != -1 &&
      !(request.clearance >= 0 && request.clearance <= kMaxClearance)) {
    throw InputError(StrCat("clearance ", request.clearance, ": expected 0 .. ", kMaxClearance,
                            " m around the target, or -1 for the scene's own"));
  }
}

Scene BuildScene(const SceneRequest& request) {
  CheckSceneRequest(request);
  Scene scene;
  scene.request = request;
  scene.spec = LoadSceneSpec(request.scene, request.seed);
  const std::string robot_id = ResolveRobot(request.robot, request.flange).id;
  if (scene.spec.FindPlacement(robot_id) == nullptr) {
    scene.spec.robots[robot_id] = PlaceRobot(
        scene.spec, {request.robot, request.gripper, request.arm, request.flange}, &scene.notes);
  }
  ClutterSettings settings;
  settings.count = request.objects >= 0 ? request.objects : scene.spec.clutter_count;
  settings.clearance = request.clearance >= 0 ? request.clearance : scene.spec.clearance;
  // The world without objects: objects keep 2 cm off the robot at its start.
  const Scene empty = Compose(scene);
  const RobotAtStart robot(empty.composed.xml);
  settings.accept = [&robot](const SceneObject& o) { return robot.Clear(o, 0.02); };
  Rng rng = request.redraw == 0 ? Rng(request.seed) : Rng(request.seed).Stream(request.redraw);
  ClutterResult clutter = GenerateClutter(scene.spec, settings, rng);
  scene.objects = std::move(clutter.objects);
  scene.clutter_requested = clutter.requested;
  scene.clutter_placed = clutter.placed;
  if (clutter.placed < clutter.requested) {
    scene.notes.push_back(StrCat("placed ", clutter.placed, " of ", clutter.requested,
                                 " clutter objects: the clutter region holds no more at a ",
                                 settings.clearance, " m clearance around the target"));
  }
  // Mesh objects that do not stand as their file has them, once per file.
  std::vector<std::string> turned;
  for (const SceneObject& o : scene.objects) {
    if (o.shape.kind != ShapeKind::kMesh || o.shape.mesh->resting == "as in the file") continue;
    const std::string note =
        StrCat("mesh '", o.shape.mesh->file.string(), "' stands ", o.shape.mesh->resting);
    if (std::find(turned.begin(), turned.end(), note) == turned.end()) turned.push_back(note);
  }
  scene.notes.insert(scene.notes.end(), turned.begin(), turned.end());
  return Compose(std::move(scene));
}

Scene RebuildWithStart(const Scene& scene,
                       const std::map<std::string, std::vector<double>>& start_qpos) {
  Scene out = scene;
  out.request.start_qpos = start_qpos;
  return Compose(std::move(out));
}

}  // namespace jist
