#include "scene/scene_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

#include "common/check.h"
#include "common/data_dir.h"
#include "common/json_read.h"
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

  // Every key of `obj` is one of `allowed`: a misspelt field fails instead of leaving its
  // default in place.
  void OnlyFields(const json& obj, const std::string& field,
                  const std::vector<std::string>& allowed) const {
    if (!obj.is_object()) return;  // the field's reader says what it must be
    for (const auto& [key, value] : obj.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string shown = key.size() > 64 ? key.substr(0, 64) + "..." : key;
      Fail(Join(field, shown), StrCat("is not a field of ", field.empty() ? "a scene" : field,
                                      DidYouMean(key, allowed), "; its fields: ",
                                      JoinNames(allowed)));
    }
  }

  // A number in [lo, hi], `unit` naming what it measures in the message.
  double NumberIn(const json& obj, const std::string& key, const std::string& field, double lo,
                  double hi, const std::string& unit) const {
    const double v = Number(obj, key, field);
    if (!(v >= lo && v <= hi)) {
      Fail(Join(field, key), StrCat("is ", v, "; it must be in ", lo, " .. ", hi, " ", unit));
    }
    return v;
  }

  double NumberInOr(const json& obj, const std::string& key, const std::string& field, double lo,
                    double hi, const std::string& unit, double fallback) const {
    return obj.is_object() && obj.contains(key) ? NumberIn(obj, key, field, lo, hi, unit)
                                                : fallback;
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
      Fail(Join(field, key), StrCat("must be a finite number, got ", JsonExcerpt(v)));
    }
    return v.get<double>();
  }

  double NumberOr(const json& obj, const std::string& key, const std::string& field,
                  double fallback) const {
    return obj.is_object() && obj.contains(key) ? Number(obj, key, field) : fallback;
  }

  std::string String(const json& obj, const std::string& key, const std::string& field) const {
    const json& v = Get(obj, key, field);
    if (!v.is_string()) Fail(Join(field, key), StrCat("must be a string, got ", JsonExcerpt(v)));
    return v.get<std::string>();
  }

  std::string StringOr(const json& obj, const std::string& key, const std::string& field,
                       const std::string& fallback) const {
    return obj.is_object() && obj.contains(key) ? String(obj, key, field) : fallback;
  }

  // `size` numbers, each within +-kMaxSceneCoordinate (every vector of a scene is a position,
  // an extent or a direction in metres).
  Eigen::VectorXd Vector(const json& obj, const std::string& key, const std::string& field,
                         int size) const {
    const json& v = Get(obj, key, field);
    if (!v.is_array() || static_cast<int>(v.size()) != size) {
      Fail(Join(field, key), StrCat("must be an array of ", size, " numbers, got ",
                                    JsonExcerpt(v)));
    }
    Eigen::VectorXd out(size);
    for (int i = 0; i < size; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
        Fail(Join(field, key), StrCat("must be an array of ", size, " numbers, got ",
                                      JsonExcerpt(v)));
      }
      out[i] = v[i].get<double>();
      if (std::abs(out[i]) > kMaxSceneCoordinate) {
        Fail(Join(field, key), StrCat("has ", out[i], "; scene coordinates and extents are within "
                                      "+-", kMaxSceneCoordinate, " m"));
      }
    }
    return out;
  }

  static std::string Join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

 private:
  std::string file_;
};

// The fields of a region; target and clutter add their own.
const std::vector<std::string> kRegionFields = {"surface", "centre", "half_size"};

SurfaceRegion ReadRegion(const Reader& r, const json& obj, const std::string& field,
                         const std::map<std::string, Surface>& surfaces,
                         std::vector<std::string> extra_fields = {}) {
  std::vector<std::string> fields = kRegionFields;
  fields.insert(fields.end(), extra_fields.begin(), extra_fields.end());
  r.OnlyFields(obj, field, fields);
  SurfaceRegion region;
  region.surface = r.String(obj, "surface", field);
  if (!surfaces.empty() && surfaces.count(region.surface) == 0) {
    std::vector<std::string> names;
    for (const auto& [name, s] : surfaces) names.push_back(name);
    r.Fail(field + ".surface", StrCat("names surface '", region.surface,
                                      "', which is not defined", DidYouMean(region.surface, names),
                                      "; surfaces: ", JoinNames(names)));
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
    if (!(scale > 0 && scale <= 1e4)) {
      r.Fail(field + ".scale", StrCat("is ", scale, "; it must be in (0, 10000]"));
    }
    return MeshObjectShape(LoadMeshShape(std::filesystem::absolute(file).lexically_normal(), scale,
                                         field + ".file"));
  }
  if (o.contains("file")) r.Fail(field + ".file", "is for type \"mesh\"");
  const Eigen::VectorXd size = r.Vector(o, "size", field, 3);
  if ((size.array() <= 0).any()) r.Fail(field + ".size", "must be positive (full extents, m)");
  if (size.maxCoeff() < kMinObjectExtent || size.maxCoeff() > kMaxObjectExtent) {
    r.Fail(field + ".size", StrCat("is [", size[0], ", ", size[1], ", ", size[2], "]; objects "
                                   "measure ", kMinObjectExtent * 1000, " mm to ",
                                   kMaxObjectExtent, " m along their largest extent"));
  }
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
    r.OnlyFields(list[i], f, {"type", "size", "file", "scale", "label", "mass"});
    ObjectPrototype proto;
    proto.shape = ReadObjectShape(r, list[i], f, scene_dir);
    proto.label = r.StringOr(list[i], "label", f, proto.shape.kind == ShapeKind::kMesh
                                             ? proto.shape.mesh->file.stem().string()
                                             : ShapeKindName(proto.shape.kind));
    proto.mass = r.NumberOr(list[i], "mass", f, 0.3);
    if (!(proto.mass > 0 && proto.mass <= kMaxObjectMass)) {
      r.Fail(f + ".mass", StrCat("is ", proto.mass, "; it must be in (0, ", kMaxObjectMass,
                                 "] kg"));
    }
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

const std::vector<std::string> kViewFields = {"name", "lookat", "distance", "azimuth",
                                                "elevation"};

// A view's lookat, distance (m), azimuth and elevation (degrees).
SceneCamera ReadCamera(const Reader& r, const json& c, const std::string& field) {
  SceneCamera camera;
  camera.lookat = r.Vector(c, "lookat", field, 3);
  camera.distance = r.Number(c, "distance", field);
  if (!(camera.distance > 0 && camera.distance <= kMaxSceneCoordinate)) {
    r.Fail(Reader::Join(field, "distance"), StrCat("is ", camera.distance, "; it must be in (0, ",
                                                   kMaxSceneCoordinate, "] m"));
  }
  camera.azimuth = r.NumberIn(c, "azimuth", field, -360, 360, "degrees");
  camera.elevation = r.Number(c, "elevation", field);
  if (std::abs(camera.elevation) >= 90) {
    r.Fail(Reader::Join(field, "elevation"), StrCat("is ", camera.elevation,
                                                    "; it must be within (-90, 90) degrees"));
  }
  return camera;
}

// The "views" array: {"name", "lookat", "distance", "azimuth", "elevation"} each.
std::vector<SceneView> ReadViews(const Reader& r, const json& doc) {
  std::vector<SceneView> views;
  if (!doc.contains("views")) return views;
  const json& list = doc["views"];
  if (!list.is_array() || list.empty()) r.Fail("views", "must be a non-empty array of views");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string field = StrCat("views[", i, "]");
    r.OnlyFields(list[i], field, kViewFields);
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
    view.camera = ReadCamera(r, list[i], field);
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
  const json doc = ReadJsonFile(file, StrCat("scene '", file.string(), "'"));
  if (!doc.is_object()) {
    throw InputError(StrCat("scene '", file.string(), "' must be a JSON object"));
  }
  const Reader r(file.string());
  r.OnlyFields(doc, "", {"format", "title", "mjcf", "surfaces", "target", "clutter", "place",
                         "robots", "objects", "camera", "views"});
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
    r.OnlyFields(s, field, {"z", "centre", "half_size", "max_height"});
    Surface surface;
    surface.name = name;
    surface.z = r.NumberIn(s, "z", field, -kMaxSceneCoordinate, kMaxSceneCoordinate, "m");
    surface.extent.surface = name;
    surface.extent.centre = r.Vector(s, "centre", field, 2);
    surface.extent.half_size = r.Vector(s, "half_size", field, 2);
    if ((surface.extent.half_size.array() <= 0).any()) r.Fail(field + ".half_size", "must be positive");
    surface.max_height = r.NumberOr(s, "max_height", field, 1.0);
    if (!(surface.max_height > 0 && surface.max_height <= kMaxSceneCoordinate)) {
      r.Fail(field + ".max_height", StrCat("is ", surface.max_height, "; it must be in (0, ",
                                           kMaxSceneCoordinate, "] m"));
    }
    spec.surfaces[name] = surface;
  }

  spec.target = ReadRegion(r, r.Get(doc, "target", ""), "target", spec.surfaces,
                           {"yaw", "shapes"});
  spec.target_yaw = r.NumberOr(doc["target"], "yaw", "target", M_PI / 4);
  if (spec.target_yaw < 0 || spec.target_yaw > M_PI) r.Fail("target.yaw", "must be in [0, pi]");
  if (doc["target"].contains("shapes")) {
    spec.target_shapes = ReadPrototypes(r, doc["target"]["shapes"], "target.shapes",
                                        spec.surfaces.at(spec.target.surface), file.parent_path());
  }
  const json& clutter = r.Get(doc, "clutter", "");
  spec.clutter = ReadRegion(r, clutter, "clutter", spec.surfaces,
                            {"count", "clearance", "front", "corridor_half_width",
                             "corridor_beyond", "corridor_clearance", "yaw", "shapes"});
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
  spec.corridor_half_width =
      r.NumberInOr(clutter, "corridor_half_width", "clutter", 0, kMaxSceneCoordinate, "m", 0.0);
  spec.corridor_beyond =
      r.NumberInOr(clutter, "corridor_beyond", "clutter", 0, kMaxSceneCoordinate, "m", 0.08);
  spec.corridor_clearance =
      r.NumberInOr(clutter, "corridor_clearance", "clutter", 0, kMaxSceneCoordinate, "m", 0.01);
  spec.clutter_yaw = r.NumberOr(clutter, "yaw", "clutter", -1.0);
  if (spec.clutter_yaw > M_PI) {
    r.Fail("clutter.yaw", StrCat("is ", spec.clutter_yaw, "; it must be negative (any yaw) or "
                                 "a jitter in [0, pi]"));
  }
  spec.place = ReadRegion(r, r.Get(doc, "place", ""), "place", spec.surfaces);


  const json robots = doc.contains("robots") ? doc["robots"] : json::object();
  if (!robots.is_object()) r.Fail("robots", "must be an object of robot id: placement");
  for (const auto& [name, p] : robots.items()) {
    const std::string field = "robots." + name;
    r.OnlyFields(p, field, {"base", "yaw", "pedestal_height", "pedestal_half_size", "start"});
    RobotPlacement placement;
    placement.base = r.Vector(p, "base", field, 3);
    placement.yaw = r.NumberInOr(p, "yaw", field, -2 * M_PI, 2 * M_PI, "rad", 0.0);
    placement.pedestal_height =
        r.NumberInOr(p, "pedestal_height", field, 0, kMaxSceneCoordinate, "m", 0.0);
    if (p.is_object() && p.contains("pedestal_half_size")) {
      placement.pedestal_half_size = r.Vector(p, "pedestal_half_size", field, 2);
      if ((placement.pedestal_half_size.array() <= 0).any()) {
        r.Fail(field + ".pedestal_half_size", "must be positive");
      }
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
      r.OnlyFields(o, field, {"name", "label", "type", "size", "file", "scale", "surface",
                              "position", "yaw", "mass"});
      SceneObject object;
      object.name = r.StringOr(o, "name", field, StrCat("object_", i));
      object.label = r.StringOr(o, "label", field, object.name);
      object.shape = ReadObjectShape(r, o, field, file.parent_path());
      const std::string surface = r.String(o, "surface", field);
      if (spec.surfaces.count(surface) == 0) {
        std::vector<std::string> names;
        for (const auto& [n, s] : spec.surfaces) names.push_back(n);
        r.Fail(field + ".surface", StrCat("names unknown surface '", surface, "'",
                                          DidYouMean(surface, names), "; surfaces: ",
                                          JoinNames(names)));
      }
      const Eigen::VectorXd xy = r.Vector(o, "position", field, 2);
      object.X_WO = MakeTransform(
          Vec3(xy[0], xy[1], spec.surfaces[surface].z + object.shape.half_size.z()),
          Quat(Eigen::AngleAxisd(r.NumberOr(o, "yaw", field, 0.0), Vec3::UnitZ())));
      object.mass = r.NumberOr(o, "mass", field, 0.3);
      if (!(object.mass > 0 && object.mass <= kMaxObjectMass)) {
        r.Fail(field + ".mass", StrCat("is ", object.mass, "; it must be in (0, ", kMaxObjectMass,
                                       "] kg"));
      }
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
    r.OnlyFields(c, "camera", {"lookat", "distance", "azimuth", "elevation"});
    spec.camera = ReadCamera(r, c, "camera");
  }
  spec.views = ReadViews(r, doc);
  return spec;
}

}  // namespace jist
