#include "scene/scene_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

#include "common/check.h"
#include "common/data_dir.h"
#include "model/catalog.h"
#include "scene/families.h"

namespace jist {
namespace {

using nlohmann::json;

// Typed access to JSON fields with messages that name the file and the field.
class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(StrCat("scene '", file_, "': ", field, " ", what));
  }

  const json& Get(const json& obj, const std::string& key, const std::string& field) const {
    if (!obj.is_object()) Fail(field, "must be an object");
    auto it = obj.find(key);
    if (it == obj.end()) Fail(Join(field, key), "is missing");
    return *it;
  }

  double Number(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = Get(obj, key, field);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      Fail(Join(field, key), StrCat("must be a finite number, got ", v.dump()));
    }
    return v.get<double>();
  }

  double NumberOr(const json& obj, const std::string& key, const std::string& field,
                  double fallback) const {
    return obj.contains(key) ? Number(obj, key, field) : fallback;
  }

  std::string String(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = Get(obj, key, field);
    if (!v.is_string()) Fail(Join(field, key), StrCat("must be a string, got ", v.dump()));
    return v.get<std::string>();
  }

  std::string StringOr(const json& obj, const std::string& key, const std::string& field,
                       const std::string& fallback) const {
    return obj.is_object() && obj.contains(key) ? String(obj, key, field) : fallback;
  }

  Eigen::VectorXd Vector(const json& obj, const std::string& key, const std::string& field,
                         int size) const {
    const json& v = Get(obj, key, field);
    if (!v.is_array() || static_cast<int>(v.size()) != size) {
      Fail(Join(field, key), StrCat("must be an array of ", size, " numbers, got ", v.dump()));
    }
    Eigen::VectorXd out(size);
    for (int i = 0; i < size; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
        Fail(Join(field, key), StrCat("must be an array of ", size, " numbers, got ", v.dump()));
      }
      out[i] = v[i].get<double>();
    }
    return out;
  }

  static std::string Join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

 private:
  std::string file_;
};

SurfaceRegion ReadRegion(const Reader& r, const json& obj, const std::string& field,
                         const std::map<std::string, Surface>& surfaces) {
  SurfaceRegion region;
  region.surface = r.String(obj, "surface", field);
  if (!surfaces.empty() && surfaces.count(region.surface) == 0) {
    std::vector<std::string> names;
    for (const auto& [name, s] : surfaces) names.push_back(name);
    r.Fail(field + ".surface", StrCat("names surface '", region.surface,
                                      "', which is not defined; surfaces: ", JoinNames(names)));
  }
  region.centre = r.Vector(obj, "centre", field, 2);
  region.half_size = r.Vector(obj, "half_size", field, 2);
  if ((region.half_size.array() <= 0).any()) {
    r.Fail(field + ".half_size", "must be positive");
  }
  return region;
}

// An object's shape: {"type": "box", "size": [x, y, z]}, {"type": "cylinder", "size":
// [diameter, diameter, height]} or {"type": "mesh", "file": F, "scale": s} (F relative to the
// scene file).
ObjectShape ReadObjectShape(const Reader& r, const json& o, const std::string& field,
                            const std::filesystem::path& scene_dir) {
  ObjectShape shape;
  shape.kind = ParseShapeKind(r.String(o, "type", field), field + ".type");
  if (shape.kind == ShapeKind::kMesh) {
    if (o.contains("size")) {
      r.Fail(field + ".size", "is for boxes and cylinders; a mesh's size is its file's times "
                              "\"scale\"");
    }
    std::filesystem::path file = r.String(o, "file", field);
    if (file.is_relative()) file = scene_dir / file;
    const double scale = r.NumberOr(o, "scale", field, 1.0);
    if (scale <= 0) r.Fail(field + ".scale", StrCat("is ", scale, "; it must be positive"));
    return MeshObjectShape(LoadMeshShape(std::filesystem::absolute(file).lexically_normal(), scale,
                                         field + ".file"));
  }
  if (o.contains("file")) r.Fail(field + ".file", "is for type \"mesh\"");
  const Eigen::VectorXd size = r.Vector(o, "size", field, 3);
  if ((size.array() <= 0).any()) r.Fail(field + ".size", "must be positive (full extents, m)");
  if (shape.kind == ShapeKind::kCylinder && std::abs(size[0] - size[1]) > 1e-9) {
    r.Fail(field + ".size", StrCat("is [", size[0], ", ", size[1], ", ", size[2], "]; a cylinder's "
                                   "size is [diameter, diameter, height]"));
  }
  shape.half_size = size / 2;
  return shape;
}

// A list of object kinds for the generator, each fitting under the surface's height.
std::vector<ObjectPrototype> ReadPrototypes(const Reader& r, const json& list,
                                            const std::string& field, const Surface& surface,
                                            const std::filesystem::path& scene_dir) {
  if (!list.is_array() || list.empty()) {
    r.Fail(field, "must be a non-empty array of objects {\"type\", \"size\" or \"file\", ...}");
  }
  std::vector<ObjectPrototype> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = StrCat(field, "[", i, "]");
    ObjectPrototype proto;
    proto.shape = ReadObjectShape(r, list[i], f, scene_dir);
    proto.label = r.StringOr(list[i], "label", f, proto.shape.kind == ShapeKind::kMesh
                                             ? proto.shape.mesh->file.stem().string()
                                             : ShapeKindName(proto.shape.kind));
    proto.mass = r.NumberOr(list[i], "mass", f, 0.3);
    if (proto.mass <= 0) r.Fail(f + ".mass", "must be positive (kg)");
    if (proto.shape.height() > surface.max_height) {
      r.Fail(f, StrCat("is a ", proto.shape.Describe(), ", taller than the ", surface.max_height,
                       " m that surface '", surface.name, "' holds"));
    }
    out.push_back(std::move(proto));
  }
  return out;
}

}  // namespace

const RobotPlacement* SceneSpec::FindPlacement(const std::string& robot_id) const {
  if (auto it = robots.find(robot_id); it != robots.end()) return &it->second;
  if (auto it = robots.find("default"); it != robots.end()) return &it->second;
  return nullptr;
}

std::vector<std::string> SceneIds() {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& item : std::filesystem::directory_iterator(DataDir() / "scenes", ec)) {
    if (item.path().extension() == ".json") ids.push_back(item.path().stem().string());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string SceneMjcfText(const SceneSpec& spec) {
  return spec.mjcf_text.empty() ? ReadTextFile(spec.mjcf) : spec.mjcf_text;
}


namespace {

// The "views" array: {"name", "lookat", "distance", "azimuth", "elevation"} each.
std::vector<SceneView> ReadViews(const Reader& r, const json& doc) {
  std::vector<SceneView> views;
  if (!doc.contains("views")) return views;
  const json& list = doc["views"];
  if (!list.is_array() || list.empty()) r.Fail("views", "must be a non-empty array of views");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string field = StrCat("views[", i, "]");
    SceneView view;
    view.name = r.String(list[i], "name", field);
    const bool valid_name = !view.name.empty() &&
        std::all_of(view.name.begin(), view.name.end(),
                    [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; });
    if (!valid_name || view.name == "wrist") {
      r.Fail(Reader::Join(field, "name"), StrCat("'", view.name, "' must be letters, digits and _ "
                                         "(and not 'wrist', the end effector's camera)"));
    }
    for (const SceneView& other : views) {
      if (other.name == view.name) r.Fail(Reader::Join(field, "name"), StrCat("'", view.name, "' is taken"));
    }
    view.camera.lookat = r.Vector(list[i], "lookat", field, 3);
    view.camera.distance = r.Number(list[i], "distance", field);
    if (!(view.camera.distance > 0)) {
      r.Fail(Reader::Join(field, "distance"), StrCat(view.camera.distance, " must be > 0 (m)"));
    }
    view.camera.azimuth = r.Number(list[i], "azimuth", field);
    view.camera.elevation = r.Number(list[i], "elevation", field);
    if (std::abs(view.camera.elevation) >= 90) {
      r.Fail(Reader::Join(field, "elevation"), StrCat(view.camera.elevation,
                                              " must be within (-90, 90) degrees"));
    }
    views.push_back(view);
  }
  return views;
}

}  // namespace

std::vector<SceneView> SceneViews(const SceneSpec& spec) {
  if (!spec.views.empty()) return spec.views;
  SceneCamera side = spec.camera;
  side.azimuth = spec.camera.azimuth + 60;
  side.elevation = std::max(-80.0, spec.camera.elevation - 20);
  return {{"view_main", spec.camera}, {"view_side", side}};
}

SceneSpec LoadSceneSpec(const std::string& id_or_path, uint64_t seed) {
  if (IsFamilyScene(id_or_path)) return FamilySceneSpec(id_or_path, seed);
  std::filesystem::path file;
  if (id_or_path.find('/') != std::string::npos ||
      std::filesystem::path(id_or_path).extension() == ".json") {
    file = id_or_path;
  } else {
    file = DataDir() / "scenes" / (id_or_path + ".json");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      std::vector<std::string> families;
      for (const std::string& f : SceneFamilyNames()) families.push_back(kFamilyPrefix + f);
      throw InputError(StrCat("unknown scene '", id_or_path, "'; valid scenes: ",
                              JoinNames(SceneIds()), ", the families ", JoinNames(families),
                              " (or a path to a scene .json file)"));
    }
  }
  const std::string text = ReadTextFile(file);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // out_of_range too, for a number such as 1e3000
    throw InputError(StrCat("scene '", file.string(), "' is not valid JSON: ", e.what()));
  }
  const Reader r(file.string());
  SceneSpec spec;
  spec.id = file.stem().string();
  spec.file = file;
  const std::string format = r.String(doc, "format", "");
  if (format != "jist-scene/1") {
    r.Fail("format", StrCat("is '", format, "'; this version reads \"jist-scene/1\""));
  }
  spec.title = r.StringOr(doc, "title", "", spec.id);
  spec.mjcf = file.parent_path() / r.String(doc, "mjcf", "");
  {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(spec.mjcf, ec)) {
      r.Fail("mjcf", StrCat("names '", spec.mjcf.string(), "', which does not exist"));
    }
  }

  // Surfaces first: the regions refer to them.
  const json& surfaces = r.Get(doc, "surfaces", "");
  if (!surfaces.is_object() || surfaces.empty()) r.Fail("surfaces", "must be a non-empty object");
  for (const auto& [name, s] : surfaces.items()) {
    const std::string field = "surfaces." + name;
    Surface surface;
    surface.name = name;
    surface.z = r.Number(s, "z", field);
    surface.extent.surface = name;
    surface.extent.centre = r.Vector(s, "centre", field, 2);
    surface.extent.half_size = r.Vector(s, "half_size", field, 2);
    if ((surface.extent.half_size.array() <= 0).any()) r.Fail(field + ".half_size", "must be positive");
    surface.max_height = r.NumberOr(s, "max_height", field, 1.0);
    if (surface.max_height <= 0) r.Fail(field + ".max_height", "must be positive");
    spec.surfaces[name] = surface;
  }

  spec.target = ReadRegion(r, r.Get(doc, "target", ""), "target", spec.surfaces);
  spec.target_yaw = r.NumberOr(doc["target"], "yaw", "target", M_PI / 4);
  if (spec.target_yaw < 0 || spec.target_yaw > M_PI) r.Fail("target.yaw", "must be in [0, pi]");
  if (doc["target"].contains("shapes")) {
    spec.target_shapes = ReadPrototypes(r, doc["target"]["shapes"], "target.shapes",
                                        spec.surfaces.at(spec.target.surface), file.parent_path());
  }
  const json& clutter = r.Get(doc, "clutter", "");
  spec.clutter = ReadRegion(r, clutter, "clutter", spec.surfaces);
  if (clutter.contains("shapes")) {
    spec.clutter_shapes = ReadPrototypes(r, clutter["shapes"], "clutter.shapes",
                                         spec.surfaces.at(spec.clutter.surface), file.parent_path());
  }
  const double count = r.Number(clutter, "count", "clutter");
  if (!(count >= 0 && count <= kMaxClutterObjects) || count != std::floor(count)) {
    r.Fail("clutter.count", StrCat(count, ": must be a whole number in 0 .. ", kMaxClutterObjects));
  }
  spec.clutter_count = static_cast<int>(count);
  spec.clearance = r.Number(clutter, "clearance", "clutter");
  if (!(spec.clearance >= 0 && spec.clearance <= kMaxClearance)) {
    r.Fail("clutter.clearance", StrCat(spec.clearance, ": must be in 0 .. ", kMaxClearance, " m"));
  }
  if (clutter.contains("front")) {
    spec.front = r.Vector(clutter, "front", "clutter", 2);
    if (spec.front.norm() < 1e-9) r.Fail("clutter.front", "must be a non-zero direction");
    spec.front.normalize();
  }
  spec.corridor_half_width = r.NumberOr(clutter, "corridor_half_width", "clutter", 0.0);
  if (spec.corridor_half_width < 0) r.Fail("clutter.corridor_half_width", "must be >= 0");
  spec.corridor_beyond = r.NumberOr(clutter, "corridor_beyond", "clutter", 0.08);
  spec.corridor_clearance = r.NumberOr(clutter, "corridor_clearance", "clutter", 0.01);
  if (spec.corridor_clearance < 0) r.Fail("clutter.corridor_clearance", "must be >= 0");
  spec.clutter_yaw = r.NumberOr(clutter, "yaw", "clutter", -1.0);
  if (spec.corridor_beyond < 0) r.Fail("clutter.corridor_beyond", "must be >= 0");
  spec.place = ReadRegion(r, r.Get(doc, "place", ""), "place", spec.surfaces);

  const json robots = doc.contains("robots") ? doc["robots"] : json::object();
  if (!robots.is_object()) r.Fail("robots", "must be an object of robot id: placement");
  for (const auto& [name, p] : robots.items()) {
    const std::string field = "robots." + name;
    RobotPlacement placement;
    placement.base = r.Vector(p, "base", field, 3);
    placement.yaw = r.NumberOr(p, "yaw", field, 0.0);
    placement.pedestal_height = r.NumberOr(p, "pedestal_height", field, 0.0);
    if (placement.pedestal_height < 0) r.Fail(field + ".pedestal_height", "must be >= 0");
    if (p.contains("pedestal_half_size")) {
      placement.pedestal_half_size = r.Vector(p, "pedestal_half_size", field, 2);
    }
    if (p.contains("start")) {
      const json& start = p["start"];
      if (!start.is_object()) r.Fail(field + ".start", "must be an object of joint: value");
      for (const auto& [joint, value] : start.items()) {
        placement.start_joints[joint] = r.Number(start, joint, field + ".start");
      }
    }
    spec.robots[name] = placement;
  }

  if (doc.contains("objects")) {
    const json& objects = doc["objects"];
    if (!objects.is_array()) r.Fail("objects", "must be an array");
    for (size_t i = 0; i < objects.size(); ++i) {
      const std::string field = StrCat("objects[", i, "]");
      const json& o = objects[i];
      SceneObject object;
      object.name = r.StringOr(o, "name", field, StrCat("object_", i));
      object.label = r.StringOr(o, "label", field, object.name);
      object.shape = ReadObjectShape(r, o, field, file.parent_path());
      const std::string surface = r.String(o, "surface", field);
      if (spec.surfaces.count(surface) == 0) {
        r.Fail(field + ".surface", StrCat("names unknown surface '", surface, "'"));
      }
      const Eigen::VectorXd xy = r.Vector(o, "position", field, 2);
      object.X_WO = MakeTransform(
          Vec3(xy[0], xy[1], spec.surfaces[surface].z + object.shape.half_size.z()),
          Quat(Eigen::AngleAxisd(r.NumberOr(o, "yaw", field, 0.0), Vec3::UnitZ())));
      object.mass = r.NumberOr(o, "mass", field, 0.3);
      if (object.mass <= 0) r.Fail(field + ".mass", "must be positive");
      for (const SceneObject& other : spec.fixed_objects) {
        if (FootprintGap(object, other) < 0 && std::abs(object.X_WO.translation().z() -
                                                        other.X_WO.translation().z()) <
                                                   object.shape.half_size.z() +
                                                       other.shape.half_size.z()) {
          r.Fail(field, StrCat("('", object.name, "') is placed inside object '", other.name, "'"));
        }
      }
      spec.fixed_objects.push_back(object);
    }
  }

  if (doc.contains("camera")) {
    const json& c = doc["camera"];
    spec.camera.lookat = r.Vector(c, "lookat", "camera", 3);
    spec.camera.distance = r.Number(c, "distance", "camera");
    spec.camera.azimuth = r.Number(c, "azimuth", "camera");
    spec.camera.elevation = r.Number(c, "elevation", "camera");
  }
  spec.views = ReadViews(r, doc);
  return spec;
}

}  // namespace jist
