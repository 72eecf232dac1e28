#include "model/urdf_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "common/check.h"
#include "common/pose.h"
#include "model/catalog.h"
#include "model/home_pose.h"
#include "model/mesh_assets.h"
#include "model/mujoco_load.h"

namespace jist {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// ---------------------------------------------------------------------------------------------
// Numbers

// The shortest text that reads back as the same double, so values copied from the URDF stay
// exact ("1.5708" stays "1.5708").
std::string Num(double v) {
  if (v == 0) return "0";  // also turns -0 into 0
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

// urdfdom keeps colours as floats: print them as floats ("0.1", not "0.10000000149011612").
std::string NumFloat(float v) {
  if (v == 0) return "0";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

// Appends a word to a space-separated list.
void AppendWord(std::string* list, const std::string& word) {
  if (!list->empty()) *list += ' ';
  *list += word;
}

std::string Nums(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) AppendWord(&out, Num(v));
  return out;
}

// Whitespace-separated finite numbers, independent of the locale. False on anything else.
bool ParseNumbers(const char* text, std::vector<double>* out) {
  out->clear();
  if (text == nullptr) return false;
  const char* p = text;
  const char* end = text + std::strlen(text);
  while (true) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == end) return true;
    if (*p == '+') ++p;
    double v = 0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || !std::isfinite(v)) return false;
    if (next < end && !std::isspace(static_cast<unsigned char>(*next))) return false;
    out->push_back(v);
    p = next;
  }
}

// ---------------------------------------------------------------------------------------------
// Pass 1: our own checks of the URDF text with tinyxml2. urdfdom only logs "failed" and returns
// null on bad input; these checks name the element instead.

// A frame offset as written in the URDF. urdfdom keeps only a quaternion; the output copies the
// rpy numbers themselves (euler = rpy exactly).
struct Origin {
  std::array<double, 3> xyz{0, 0, 0};
  std::array<double, 3> rpy{0, 0, 0};
};

struct CheckedUrdf {
  std::string text;  ///< for urdfdom: the input, with missing <limit effort/velocity> set to 0
  /// Origins by key: "joint:<joint>", "inertial:<link>", "visual:<link>:<i>",
  /// "collision:<link>:<i>" (i counts the link's <visual> / <collision> elements from 0, the
  /// order urdfdom keeps in visual_array / collision_array).
  std::map<std::string, Origin> origins;
  std::map<std::string, int> joint_index;  ///< document order, for a readable body order
  std::vector<std::string> links;          ///< document order
};

class UrdfChecker {
 public:
  // Bounds that keep hostile files from running for minutes: far beyond any real robot.
  static constexpr int kMaxLinks = 1000;
  static constexpr size_t kMaxDepth = 400;

  explicit UrdfChecker(std::string origin) : origin_(std::move(origin)) {}

  CheckedUrdf Check(const std::string& text) {
    XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
      Fail(StrCat("not XML (", doc.ErrorStr(), ")"));
    }
    XMLElement* robot = doc.RootElement();
    if (robot == nullptr || std::string(robot->Name()) != "robot") {
      Fail(StrCat("the root element is <", robot ? robot->Name() : "", ">, not <robot>"));
    }
    const char* name = robot->Attribute("name");
    if (name == nullptr || *name == '\0') Fail("<robot> has no name=\"...\"");

    CheckedUrdf out;
    for (XMLElement* m = robot->FirstChildElement("material"); m != nullptr;
         m = m->NextSiblingElement("material")) {
      const char* material = m->Attribute("name");
      if (material == nullptr) Fail("a <material> under <robot> has no name=\"...\"");
      const std::string where = StrCat("<material name=\"", material, "\">");
      if (!CheckColor(m, where) && m->FirstChildElement("texture") == nullptr) {
        Fail(StrCat(where, " has neither <color rgba=...> nor <texture>"));
      }
      materials_.insert(material);
    }
    int count = 0;
    for (XMLElement* link = robot->FirstChildElement("link"); link != nullptr;
         link = link->NextSiblingElement("link")) {
      if (++count > kMaxLinks) {
        Fail(StrCat("has more than ", kMaxLinks, " links; robots have tens (a humanoid with "
                    "hands about a hundred)"));
      }
      const char* link_name = link->Attribute("name");
      if (link_name == nullptr || *link_name == '\0') {
        Fail(StrCat("<link> number ", count, " has no name=\"...\""));
      }
      if (!links_.insert(link_name).second) {
        Fail(StrCat("two <link name=\"", link_name, "\"> elements; link names must be unique"));
      }
      out.links.push_back(link_name);
      CheckLink(link, link_name, &out);
    }
    if (out.links.empty()) Fail("<robot> has no <link>");
    count = 0;
    for (XMLElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
         joint = joint->NextSiblingElement("joint")) {
      const char* joint_name = joint->Attribute("name");
      if (joint_name == nullptr || *joint_name == '\0') {
        Fail(StrCat("<joint> number ", count + 1, " has no name=\"...\""));
      }
      if (!out.joint_index.emplace(joint_name, count++).second) {
        Fail(StrCat("two <joint name=\"", joint_name, "\"> elements; joint names must be unique"));
      }
      CheckJoint(joint, joint_name, &out);
    }
    CheckMimics();
    CheckTree(out.links);

    // The <robot> element alone: TinyXML 1 (urdfdom's parser) is stricter than tinyxml2 about
    // what may surround it (the <?xml ...?> declaration, stray text).
    tinyxml2::XMLPrinter printer;
    robot->Accept(&printer);
    out.text = printer.CStr();
    return out;
  }

 private:
  struct JointFacts {
    std::string type, parent, child, mimic;
  };

  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(StrCat("URDF ", origin_, ": ", message));
  }

  // The numbers of attribute `attr` (exactly `count` of them); empty when it is absent and not
  // required. Rewrites the attribute in a canonical form that reads back as the same doubles,
  // since urdfdom's own number parsing is stricter about spacing.
  std::vector<double> Numbers(XMLElement* e, const char* attr, size_t count,
                              const std::string& where, bool required) const {
    const char* text = e->Attribute(attr);
    if (text == nullptr) {
      if (required) {
        Fail(StrCat(where, " has no ", attr, "=\"...\" (", count,
                    count == 1 ? " number)" : " numbers)"));
      }
      return {};
    }
    std::vector<double> values;
    if (!ParseNumbers(text, &values) || values.size() != count) {
      Fail(StrCat(where, ": ", attr, "=\"", text, "\" is not ",
                  count == 1 ? std::string("a number") : StrCat(count, " numbers")));
    }
    std::string canonical;
    for (double v : values) AppendWord(&canonical, Num(v));
    e->SetAttribute(attr, canonical.c_str());
    return values;
  }

  void Positive(const std::vector<double>& values, const char* attr,
                const std::string& where) const {
    for (double v : values) {
      if (!(v > 0)) Fail(StrCat(where, ": ", attr, " must be positive, not ", Num(v)));
    }
  }

  Origin ReadOrigin(XMLElement* parent, const std::string& where) const {
    Origin o;
    XMLElement* e = parent->FirstChildElement("origin");
    if (e == nullptr) return o;
    const std::string w = where + " <origin>";
    const std::vector<double> xyz = Numbers(e, "xyz", 3, w, false);
    const std::vector<double> rpy = Numbers(e, "rpy", 3, w, false);
    if (!xyz.empty()) std::copy(xyz.begin(), xyz.end(), o.xyz.begin());
    if (!rpy.empty()) std::copy(rpy.begin(), rpy.end(), o.rpy.begin());
    return o;
  }

  // True when the material has a <color>; fails on a malformed one.
  bool CheckColor(XMLElement* material, const std::string& where) const {
    XMLElement* color = material->FirstChildElement("color");
    if (color == nullptr) return false;
    for (double c : Numbers(color, "rgba", 4, where + " <color>", true)) {
      if (c < 0 || c > 1) Fail(StrCat(where, " <color>: rgba values must lie in [0, 1]"));
    }
    return true;
  }

  void CheckGeometry(XMLElement* parent, const std::string& where) const {
    XMLElement* geometry = parent->FirstChildElement("geometry");
    if (geometry == nullptr) Fail(StrCat(where, " has no <geometry>"));
    XMLElement* shape = geometry->FirstChildElement();
    if (shape == nullptr) {
      Fail(StrCat(where, " <geometry> is empty; it needs <box>, <cylinder>, <sphere> or <mesh>"));
    }
    const std::string kind = shape->Name();
    const std::string w = StrCat(where, " <", kind, ">");
    if (kind == "box") {
      Positive(Numbers(shape, "size", 3, w, true), "size", w);
    } else if (kind == "cylinder") {
      Positive(Numbers(shape, "radius", 1, w, true), "radius", w);
      Positive(Numbers(shape, "length", 1, w, true), "length", w);
    } else if (kind == "sphere") {
      Positive(Numbers(shape, "radius", 1, w, true), "radius", w);
    } else if (kind == "mesh") {
      const char* file = shape->Attribute("filename");
      if (file == nullptr || *file == '\0') Fail(StrCat(w, " has no filename=\"...\""));
      Positive(Numbers(shape, "scale", 3, w, false), "scale", w);
    } else {
      Fail(StrCat(where, " <geometry> holds <", kind,
                  ">; URDF shapes are box, cylinder, sphere and mesh"));
    }
  }

  void CheckLink(XMLElement* link, const std::string& name, CheckedUrdf* out) {
    const std::string tag = StrCat("<link name=\"", name, "\">");
    if (XMLElement* inertial = link->FirstChildElement("inertial")) {
      const std::string w = tag + " <inertial>";
      out->origins["inertial:" + name] = ReadOrigin(inertial, w);
      XMLElement* mass = inertial->FirstChildElement("mass");
      if (mass == nullptr) Fail(w + " has no <mass value=...>");
      const double m = Numbers(mass, "value", 1, w + " <mass>", true)[0];
      if (m < 0) Fail(StrCat(w, " <mass value=\"", Num(m), "\"> is negative"));
      XMLElement* inertia = inertial->FirstChildElement("inertia");
      if (inertia == nullptr) {
        Fail(w + " has no <inertia ixx=... ixy=... ixz=... iyy=... iyz=... izz=...>");
      }
      for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
        Numbers(inertia, a, 1, w + " <inertia>", true);
      }
    }
    int i = 0;
    for (XMLElement* v = link->FirstChildElement("visual"); v != nullptr;
         v = v->NextSiblingElement("visual"), ++i) {
      const std::string w = StrCat(tag, " <visual> #", i + 1);
      out->origins[StrCat("visual:", name, ":", i)] = ReadOrigin(v, w);
      CheckGeometry(v, w);
      if (XMLElement* m = v->FirstChildElement("material")) {
        const char* material = m->Attribute("name");
        if (material == nullptr) Fail(w + " <material> has no name=\"...\"");
        const bool colored = CheckColor(m, w + " <material>");
        if (!colored && m->FirstChildElement("texture") == nullptr &&
            materials_.count(material) == 0) {
          Fail(StrCat(w, " uses <material name=\"", material,
                      "\">, which has no <color> here and is not defined under <robot> or in an "
                      "earlier link"));
        }
        // As ROS's parser: a material a link defines with its colour serves the links after it.
        if (colored) materials_.insert(material);
      }
    }
    i = 0;
    for (XMLElement* c = link->FirstChildElement("collision"); c != nullptr;
         c = c->NextSiblingElement("collision"), ++i) {
      const std::string w = StrCat(tag, " <collision> #", i + 1);
      out->origins[StrCat("collision:", name, ":", i)] = ReadOrigin(c, w);
      CheckGeometry(c, w);
    }
  }

  void CheckJoint(XMLElement* joint, const std::string& name, CheckedUrdf* out) {
    const std::string tag = StrCat("<joint name=\"", name, "\">");
    const char* type_attr = joint->Attribute("type");
    if (type_attr == nullptr) {
      Fail(tag + " has no type=\"...\" (revolute, continuous, prismatic or fixed)");
    }
    const std::string type = type_attr;
    if (type == "floating" || type == "planar") {
      Fail(StrCat(tag, " is ", type, ", which is not converted: the robot's base is fixed to the "
                  "world and arm joints are revolute, continuous, prismatic or fixed"));
    }
    if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
      Fail(StrCat(tag, " has type=\"", type,
                  "\"; valid types: revolute, continuous, prismatic, fixed"));
    }
    auto link_of = [&](const char* role) -> std::string {
      XMLElement* e = joint->FirstChildElement(role);
      const char* link = e ? e->Attribute("link") : nullptr;
      if (link == nullptr || *link == '\0') Fail(StrCat(tag, " has no <", role, " link=...>"));
      if (links_.count(link) == 0) {
        Fail(StrCat("joint '", name, "' names ", role, " link '", link,
                    "', which does not exist"));
      }
      return link;
    };
    JointFacts facts{type, link_of("parent"), link_of("child"), ""};
    if (facts.parent == facts.child) {
      Fail(StrCat(tag, " connects link '", facts.child, "' to itself"));
    }
    if (auto it = parent_joint_.find(facts.child); it != parent_joint_.end()) {
      Fail(StrCat("link '", facts.child, "' is the child of both joint '", it->second,
                  "' and joint '", name, "'; URDF links form a tree"));
    }
    parent_joint_[facts.child] = name;
    out->origins["joint:" + name] = ReadOrigin(joint, tag);

    if (XMLElement* axis = joint->FirstChildElement("axis")) {
      // urdfdom reads an <axis> without xyz as 0 0 0 (no <axis> at all means 1 0 0).
      const std::vector<double> xyz = Numbers(axis, "xyz", 3, tag + " <axis>", type != "fixed");
      if (type != "fixed" && !xyz.empty() && std::hypot(xyz[0], xyz[1], xyz[2]) < 1e-9) {
        Fail(StrCat(tag, " <axis xyz=\"", axis->Attribute("xyz"), "\"> has no direction"));
      }
    }
    const bool needs_range = type == "revolute" || type == "prismatic";
    XMLElement* limit = joint->FirstChildElement("limit");
    if (needs_range && limit == nullptr) {
      Fail(StrCat(tag, " is ", type, " but has no <limit lower=... upper=... effort=... "
                  "velocity=...>; ", type, " joints need position limits"));
    }
    if (limit != nullptr) {
      const std::string w = tag + " <limit>";
      auto value = [&](const char* attr) {
        const std::vector<double> v = Numbers(limit, attr, 1, w, false);
        return v.empty() ? 0.0 : v[0];
      };
      const double lower = value("lower"), upper = value("upper");
      for (const char* attr : {"effort", "velocity"}) {
        if (value(attr) < 0) Fail(StrCat(w, ": ", attr, " must not be negative"));
        // urdfdom refuses a <limit> without effort or velocity. Here "missing" means the same as
        // 0: an error naming the joint unless a default is given.
        if (limit->Attribute(attr) == nullptr) limit->SetAttribute(attr, "0");
      }
      if (needs_range && !(lower < upper)) {
        Fail(StrCat(w, " lower=\"", Num(lower), "\" upper=\"", Num(upper),
                    "\": lower must be below upper (both default to 0)"));
      }
    }
    if (XMLElement* dynamics = joint->FirstChildElement("dynamics")) {
      if (!dynamics->Attribute("damping") && !dynamics->Attribute("friction")) {
        Fail(tag + " <dynamics> has neither damping=\"...\" nor friction=\"...\"");
      }
      for (const char* attr : {"damping", "friction"}) {
        const std::vector<double> v = Numbers(dynamics, attr, 1, tag + " <dynamics>", false);
        if (!v.empty() && v[0] < 0) Fail(StrCat(tag, " <dynamics>: ", attr, " is negative"));
      }
    }
    if (XMLElement* mimic = joint->FirstChildElement("mimic")) {
      const char* master = mimic->Attribute("joint");
      if (master == nullptr || *master == '\0') Fail(tag + " <mimic> has no joint=\"...\"");
      Numbers(mimic, "multiplier", 1, tag + " <mimic>", false);
      Numbers(mimic, "offset", 1, tag + " <mimic>", false);
      if (type == "fixed") Fail(tag + " is fixed and cannot <mimic> another joint");
      facts.mimic = master;
    }
    joints_[name] = facts;
  }

  void CheckMimics() const {
    for (const auto& [name, facts] : joints_) {
      if (facts.mimic.empty()) continue;
      const std::string tag =
          StrCat("<joint name=\"", name, "\"> <mimic joint=\"", facts.mimic, "\">");
      auto master = joints_.find(facts.mimic);
      if (master == joints_.end()) Fail(tag + " names a joint that does not exist");
      if (master->first == name) Fail(tag + " names the joint itself");
      if (master->second.type == "fixed") Fail(tag + " names a fixed joint");
      if (!master->second.mimic.empty()) {
        Fail(tag + " names a joint that itself mimics another; chains are not supported");
      }
    }
  }

  void CheckTree(const std::vector<std::string>& links) const {
    std::vector<std::string> roots;
    for (const std::string& link : links) {
      if (parent_joint_.count(link) == 0) roots.push_back(link);
    }
    if (roots.empty()) Fail("every link is the child of a joint: the joints form a loop");
    if (roots.size() > 1) {
      Fail(StrCat("the links form ", roots.size(), " separate trees (roots: ", JoinNames(roots),
                  "); every link but one must be the child of a joint"));
    }
    // Walking up from any link must reach the root within kMaxDepth steps (and so without a
    // loop): MuJoCo's MJCF reader nests elements at most 500 deep, each link a body.
    for (const std::string& link : links) {
      std::string at = link;
      for (size_t steps = 0; parent_joint_.count(at) > 0; ++steps) {
        if (steps > links.size()) Fail(StrCat("the joints above link '", link, "' form a loop"));
        if (steps >= kMaxDepth) {
          Fail(StrCat("link '", link, "' hangs more than ", kMaxDepth, " joints below the root; "
                      "MuJoCo's MJCF nests bodies at most about 500 deep"));
        }
        at = joints_.at(parent_joint_.at(at)).parent;
      }
    }
  }

  std::string origin_;
  std::set<std::string> links_, materials_;
  std::map<std::string, std::string> parent_joint_;  // child link -> joint
  std::map<std::string, JointFacts> joints_;
};

// ---------------------------------------------------------------------------------------------
// Pass 2: urdfdom builds the model.

// urdfdom reports through console_bridge, whose output handler is process-wide (hence the
// lock). Collect its messages for our error or notes instead of printing them.
class UrdfdomMessages : public console_bridge::OutputHandler {
 public:
  UrdfdomMessages() { console_bridge::useOutputHandler(this); }
  ~UrdfdomMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;

 private:
  static std::mutex& Mutex() {
    static std::mutex mutex;
    return mutex;
  }
  std::lock_guard<std::mutex> lock_{Mutex()};  // constructed before the handler is installed
};

// ---------------------------------------------------------------------------------------------
// Mesh files

struct MeshFile {
  std::string path;     ///< absolute path when found, else the URDF's filename unchanged
  bool found = false;
  std::string problem;  ///< why it was not found
};

// Resolves a URDF mesh filename. MJCF has no package:// scheme, and composition copies the
// <mesh> asset into a file written elsewhere, so found files get absolute paths.
MeshFile ResolveMeshFile(const std::string& filename, const fs::path& base_dir) {
  std::error_code ec;
  auto found = [&](const fs::path& p) { return fs::is_regular_file(p, ec); };
  auto absolute = [&](const fs::path& p) {
    return fs::weakly_canonical(fs::absolute(p, ec), ec).string();
  };
  const std::string kPackage = "package://", kFile = "file://";
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(kPackage.size());
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    // ROS layout: the URDF lives inside its package (<package>/urdf/robot.urdf) or next to it
    // in a workspace; ROS_PACKAGE_PATH lists package roots or folders holding packages.
    std::vector<fs::path> candidates;
    for (fs::path dir = fs::weakly_canonical(fs::absolute(base_dir, ec), ec);;
         dir = dir.parent_path()) {
      if (dir.filename() == package) candidates.push_back(dir / inside);
      candidates.push_back(dir / package / inside);
      if (dir == dir.parent_path()) break;
    }
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::string paths = env;
      for (size_t start = 0; start <= paths.size();) {
        const size_t colon = std::min(paths.find(':', start), paths.size());
        const fs::path root = paths.substr(start, colon - start);
        if (!root.empty()) {
          if (root.filename() == package) candidates.push_back(root / inside);
          candidates.push_back(root / package / inside);
        }
        start = colon + 1;
      }
    }
    for (const fs::path& c : candidates) {
      if (found(c)) return {absolute(c), true, ""};
    }
    return {filename, false,
            StrCat("no package '", package, "' at or above ",
                   fs::weakly_canonical(fs::absolute(base_dir, ec), ec).string(),
                   " nor in ROS_PACKAGE_PATH")};
  }
  fs::path path = filename.rfind(kFile, 0) == 0 ? filename.substr(kFile.size()) : filename;
  if (path.is_relative()) path = base_dir / path;
  if (found(path)) return {absolute(path), true, ""};
  return {filename, false, StrCat("file ", path.string(), " does not exist")};
}

// XML comments may not contain "--" (command-line flags in notes).
std::string CommentSafe(std::string text) {
  for (size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) {
    text.replace(at, 2, "- -");
  }
  return text;
}

// ---------------------------------------------------------------------------------------------
// Pass 3: the MJCF document.

// A non-fixed joint, in tree (qpos) order.
struct JointPlan {
  const urdf::Joint* urdf = nullptr;
  std::string name;  ///< MJCF name
  double lower = 0, upper = 0, vmax = 0, effort = 0, home = 0;
  const urdf::JointMimic* mimic = nullptr;
};

class MjcfWriter {
 public:
  MjcfWriter(const urdf::ModelInterface& model, const CheckedUrdf& checked,
             const UrdfImportOptions& options, const std::string& origin,
             std::vector<std::string>* notes)
      : model_(model), checked_(checked), options_(options), origin_(origin), notes_(*notes) {
    base_dir_ = options.base_dir.empty() ? fs::path(".") : fs::path(options.base_dir);
    prefix_ = options.prefix ? *options.prefix : model.getName() + "_";
    class_ = model.getName();
    MakeNames();
  }

  std::string Write();
  bool meshes_found() const { return meshes_found_; }
  /// The MJCF names of the actuated joints, in the home keyframe's order (after Write).
  std::vector<std::string> ActuatedJoints() const {
    std::vector<std::string> names;
    for (const JointPlan& p : joints_) {
      if (p.mimic == nullptr) names.push_back(p.name);
    }
    return names;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(StrCat("URDF ", origin_, ": ", message));
  }
  void Note(const std::string& text) { notes_.push_back(text); }
  const urdf::Link& Link(const std::string& name) const { return *model_.getLink(name); }
  const Origin& OriginOf(const std::string& key) const {
    auto it = checked_.origins.find(key);
    JIST_DEMAND(it != checked_.origins.end(), "no origin recorded for ", key);
    return it->second;
  }
  XMLElement* Add(XMLElement* parent, const char* tag) {
    XMLElement* e = doc_.NewElement(tag);
    parent->InsertEndChild(e);
    return e;
  }
  static void Set(XMLElement* e, const char* attr, const std::string& value) {
    e->SetAttribute(attr, value.c_str());
  }
  static void SetOrigin(XMLElement* e, const Origin& o) {
    const std::array<double, 3> zero{0, 0, 0};
    if (o.xyz != zero) Set(e, "pos", Nums({o.xyz[0], o.xyz[1], o.xyz[2]}));
    if (o.rpy != zero) Set(e, "euler", Nums({o.rpy[0], o.rpy[1], o.rpy[2]}));
  }

  void MakeNames();
  std::vector<const urdf::Joint*> ChildJoints(const urdf::Link& link) const;
  void PlanFlanges();
  void PlanJoints();
  void PlanPlaceholderMasses();
  void WriteBody(const urdf::Link& link, const urdf::Joint* parent_joint, XMLElement* parent);
  void WriteInertial(const urdf::Link& link, XMLElement* body);
  void WriteGeom(const urdf::Geometry& geometry, const Origin& origin, const urdf::Visual* visual,
                 const std::string& link, XMLElement* body);
  std::string MeshAsset(const std::string& path, const std::string& scale,
                        const std::string& stem);
  void WriteActuatorsAndKeyframe(XMLElement* root);

  const urdf::ModelInterface& model_;
  const CheckedUrdf& checked_;
  const UrdfImportOptions& options_;
  std::string origin_;
  std::vector<std::string>& notes_;
  fs::path base_dir_;
  std::string prefix_, class_;
  std::map<std::string, std::string> body_names_, joint_names_;  // URDF name -> MJCF name
  std::map<std::string, std::string> flange_arm_;                // link -> arm
  std::vector<JointPlan> joints_;
  std::map<std::string, size_t> joint_plan_;  // URDF joint name -> index in joints_
  std::set<std::string> placeholder_mass_;    // moving links without any mass
  XMLDocument doc_;
  XMLElement* asset_ = nullptr;
  std::map<std::string, std::string> mesh_assets_;  // file + scale -> asset name
  std::set<std::string> asset_names_;
  std::map<std::string, std::vector<std::string>> missing_meshes_;  // problem -> filenames
  bool meshes_found_ = true;
};

// Prefixed names, refusing two URDF names that would become the same MJCF name.
void MjcfWriter::MakeNames() {
  auto make = [&](const std::vector<std::string>& names, const char* kind,
                  std::map<std::string, std::string>* out) {
    std::map<std::string, std::string> taken;  // MJCF name -> URDF name
    for (const std::string& n : names) {
      const std::string mj = n.rfind(prefix_, 0) == 0 ? n : prefix_ + n;
      if (auto [it, inserted] = taken.emplace(mj, n); !inserted) {
        Fail(StrCat(kind, "s '", it->second, "' and '", n, "' would both be named '", mj,
                    "' with the prefix '", prefix_, "'; choose another prefix"));
      }
      (*out)[n] = mj;
    }
  };
  make(checked_.links, "link", &body_names_);
  std::vector<std::string> joints;
  for (const auto& [name, index] : checked_.joint_index) joints.push_back(name);
  make(joints, "joint", &joint_names_);
}

// urdfdom lists a link's child joints by name; keep the document order instead.
std::vector<const urdf::Joint*> MjcfWriter::ChildJoints(const urdf::Link& link) const {
  std::vector<const urdf::Joint*> joints;
  for (const urdf::JointSharedPtr& j : link.child_joints) joints.push_back(j.get());
  std::sort(joints.begin(), joints.end(), [&](const urdf::Joint* a, const urdf::Joint* b) {
    return checked_.joint_index.at(a->name) < checked_.joint_index.at(b->name);
  });
  return joints;
}

void MjcfWriter::PlanFlanges() {
  std::vector<std::string> flanges = options_.flanges;
  if (flanges.empty()) {
    std::vector<std::string> leaves;
    for (const std::string& l : checked_.links) {
      if (Link(l).child_joints.empty()) leaves.push_back(l);
    }
    if (leaves.size() != 1) {
      Fail(StrCat("cannot choose the flange: the kinematic tree has ", leaves.size(),
                  " leaf links (", JoinNames(leaves),
                  "); name the tool link of each arm (--flange LINK[,LINK2])"));
    }
    flanges = leaves;
    Note(StrCat("flange: link '", flanges[0], "', the only leaf link of the kinematic tree"));
  }
  std::vector<std::string> arms = options_.arms;
  if (arms.empty()) {
    if (flanges.size() > 1) {
      Fail(StrCat(flanges.size(), " flange links (", JoinNames(flanges),
                  ") need as many arm names (--arms left,right)"));
    }
    arms = {"arm"};
  }
  if (arms.size() != flanges.size()) {
    Fail(StrCat(flanges.size(), " flange links (", JoinNames(flanges), ") but ", arms.size(),
                " arm names (", JoinNames(arms), "); give one arm name per flange"));
  }
  std::set<std::string> arm_set;
  for (size_t i = 0; i < flanges.size(); ++i) {
    const std::string& link = flanges[i];
    if (!model_.getLink(link)) {
      Fail(StrCat("flange link '", link, "' does not exist; links: ", JoinNames(checked_.links)));
    }
    if (arms[i].empty() || arms[i].find_first_of(" \t") != std::string::npos) {
      Fail(StrCat("arm name '", arms[i], "' must be one word"));
    }
    if (!arm_set.insert(arms[i]).second) Fail(StrCat("arm name '", arms[i], "' is given twice"));
    if (!flange_arm_.emplace(link, arms[i]).second) {
      Fail(StrCat("flange link '", link, "' is given twice"));
    }
    // The planning joints of an arm are the moving joints between the world and its flange.
    bool moves = false;
    for (const urdf::Link* l = &Link(link); l->parent_joint;
         l = &Link(l->parent_joint->parent_link_name)) {
      moves = moves || l->parent_joint->type != urdf::Joint::FIXED;
    }
    if (!moves) {
      Fail(StrCat("flange link '", link, "' has no moving joint between it and the root"));
    }
    Note(StrCat("site '", arms[i], "_flange' at the frame of link '", link,
                "': its z axis is taken as the tool axis (out of the flange)"));
  }
}

void MjcfWriter::PlanJoints() {
  std::vector<std::string> defaulted_velocity, defaulted_effort, continuous;
  // Depth first from the root, children in document order: the qpos order MuJoCo will use.
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& link) {
    for (const urdf::Joint* j : ChildJoints(link)) {
      if (j->type != urdf::Joint::FIXED) {
        JointPlan p;
        p.urdf = j;
        p.name = joint_names_.at(j->name);
        p.mimic = j->mimic.get();
        if (j->type == urdf::Joint::CONTINUOUS) {
          p.lower = -M_PI;
          p.upper = M_PI;
          continuous.push_back(j->name);
        } else {
          p.lower = j->limits->lower;  // present: checked in pass 1
          p.upper = j->limits->upper;
        }
        p.vmax = j->limits ? j->limits->velocity : 0;
        p.effort = j->limits ? j->limits->effort : 0;
        joint_plan_[j->name] = joints_.size();
        joints_.push_back(p);
      }
      visit(Link(j->child_link_name));
    }
  };
  visit(*model_.getRoot());
  if (joints_.empty()) Fail("the robot has no revolute, continuous or prismatic joint");

  // Actuated joints first: a mimic joint's velocity limit may derive from its master's.
  std::vector<JointPlan*> order;
  for (JointPlan& p : joints_) {
    if (p.mimic == nullptr) order.push_back(&p);
  }
  for (JointPlan& p : joints_) {
    if (p.mimic != nullptr) order.push_back(&p);
  }
  for (JointPlan* plan : order) {
    JointPlan& p = *plan;
    const std::string tag = StrCat("<joint name=\"", p.urdf->name, "\">");
    if (!(p.vmax > 0) && p.mimic != nullptr) {
      // A mimic joint moves |multiplier| times as fast as the joint it follows.
      p.vmax = std::abs(p.mimic->multiplier) * joints_[joint_plan_.at(p.mimic->joint_name)].vmax;
    }
    if (!(p.vmax > 0)) {
      if (!(options_.default_velocity > 0)) {
        Fail(StrCat(tag, " has no velocity limit (<limit velocity> is 0 or missing), which the "
                    "planner needs; give a default (--default-velocity V)"));
      }
      p.vmax = options_.default_velocity;
      defaulted_velocity.push_back(p.urdf->name);
    }
    if (!(p.effort > 0) && p.mimic == nullptr) {  // mimic joints get no actuators
      if (!(options_.default_effort > 0)) {
        Fail(StrCat(tag, " has no effort limit (<limit effort> is 0 or missing), which sets its "
                    "actuators' strength; give a default (--default-effort E)"));
      }
      p.effort = options_.default_effort;
      defaulted_effort.push_back(p.urdf->name);
    }
  }
  if (!continuous.empty()) {
    Note(StrCat("continuous joints (", JoinNames(continuous), "): hinge range -pi..pi written, "
                "since planning needs bounded joints"));
  }
  if (!defaulted_velocity.empty()) {
    Note(StrCat("velocity limit ", Num(options_.default_velocity), " (the default given) for ",
                JoinNames(defaulted_velocity)));
  }
  if (!defaulted_effort.empty()) {
    Note(StrCat("effort limit ", Num(options_.default_effort), " (the default given) for ",
                JoinNames(defaulted_effort)));
  }
  Note(StrCat("acceleration limits are estimates: URDF has none, so max acceleration = ",
              Num(options_.max_acceleration_scale),
              " x max velocity for every joint"));

  // The keyframe "home": given values for the actuated joints, or zeros clamped into the limits;
  // mimic joints follow.
  std::vector<JointPlan*> actuated;
  std::vector<std::string> actuated_names;
  for (JointPlan& p : joints_) {
    if (p.mimic == nullptr) {
      actuated.push_back(&p);
      actuated_names.push_back(p.urdf->name);
    }
  }
  if (!options_.home.empty()) {
    if (options_.home.size() != actuated.size()) {
      throw InputError(StrCat("home has ", options_.home.size(), " values, but the robot has ",
                              actuated.size(), " actuated joints: ", JoinNames(actuated_names)));
    }
    for (size_t i = 0; i < actuated.size(); ++i) {
      JointPlan& p = *actuated[i];
      if (!(options_.home[i] >= p.lower - 1e-9 && options_.home[i] <= p.upper + 1e-9)) {
        throw InputError(StrCat("home value ", Num(options_.home[i]), " for joint '",
                                p.urdf->name, "' is outside its range [", Num(p.lower), ", ",
                                Num(p.upper), "]"));
      }
      p.home = std::clamp(options_.home[i], p.lower, p.upper);
    }
  } else {
    for (JointPlan* p : actuated) p->home = std::clamp(0.0, p->lower, p->upper);
  }
  for (JointPlan& p : joints_) {
    if (p.mimic == nullptr) continue;
    const JointPlan& master = joints_[joint_plan_.at(p.mimic->joint_name)];
    const double follow = p.mimic->offset + p.mimic->multiplier * master.home;
    p.home = std::clamp(follow, p.lower, p.upper);
    if (p.home != follow) {
      Note(StrCat("home: mimic joint ", p.urdf->name, " clamped to its range (", Num(p.home),
                  " instead of ", Num(follow), ")"));
    }
    Note(StrCat("mimic joint ", p.urdf->name, " = ", Num(p.mimic->offset), " + ",
                Num(p.mimic->multiplier), " x ", p.mimic->joint_name,
                ": an <equality><joint> constraint, no actuators"));
  }
  Note(StrCat("actuated joints (the order of the home keyframe): ", JoinNames(actuated_names)));
  Note(options_.home.empty() ? "keyframe home: zeros clamped into the joint limits"
                             : "keyframe home: the values given");
}

// MuJoCo refuses a moving body whose welded group (the body and the bodies fixed to it) has no
// mass. URDF allows such links (often "virtual" links between two joints).
void MjcfWriter::PlanPlaceholderMasses() {
  std::function<double(const urdf::Link&)> welded_mass = [&](const urdf::Link& link) {
    double mass = link.inertial ? std::max(0.0, link.inertial->mass) : 0.0;
    for (const urdf::Joint* j : ChildJoints(link)) {
      if (j->type == urdf::Joint::FIXED) mass += welded_mass(Link(j->child_link_name));
    }
    return mass;
  };
  for (const std::string& name : checked_.links) {
    const urdf::Link& link = Link(name);
    if (link.parent_joint && link.parent_joint->type != urdf::Joint::FIXED &&
        !(welded_mass(link) > 0)) {
      placeholder_mass_.insert(name);
      Note(StrCat("link '", name, "' moves but has no mass: gave it 1 g (MuJoCo needs mass on "
                  "moving bodies)"));
    }
  }
}

void MjcfWriter::WriteBody(const urdf::Link& link, const urdf::Joint* parent_joint,
                           XMLElement* parent) {
  XMLElement* body = Add(parent, "body");
  Set(body, "name", body_names_.at(link.name));
  if (parent_joint == nullptr) {
    Set(body, "childclass", class_);  // the root link sits at the robot's base frame
  } else {
    SetOrigin(body, OriginOf("joint:" + parent_joint->name));
    if (parent_joint->type != urdf::Joint::FIXED) {
      const JointPlan& p = joints_[joint_plan_.at(parent_joint->name)];
      XMLElement* joint = Add(body, "joint");
      Set(joint, "name", p.name);
      if (parent_joint->type == urdf::Joint::PRISMATIC) Set(joint, "type", "slide");
      const urdf::Vector3& a = parent_joint->axis;  // in the joint frame = the child's frame
      Set(joint, "axis", Nums({a.x, a.y, a.z}));
      Set(joint, "range", Nums({p.lower, p.upper}));
      Set(joint, "user", Nums({p.vmax, options_.max_acceleration_scale * p.vmax}));
      if (const urdf::JointDynamics* d = parent_joint->dynamics.get()) {
        if (d->damping > 0) Set(joint, "damping", Num(d->damping));
        if (d->friction > 0) Set(joint, "frictionloss", Num(d->friction));
      }
    }
  }
  WriteInertial(link, body);
  for (size_t i = 0; i < link.collision_array.size(); ++i) {
    WriteGeom(*link.collision_array[i]->geometry,
              OriginOf(StrCat("collision:", link.name, ":", i)), nullptr, link.name, body);
  }
  for (size_t i = 0; i < link.visual_array.size(); ++i) {
    WriteGeom(*link.visual_array[i]->geometry, OriginOf(StrCat("visual:", link.name, ":", i)),
              link.visual_array[i].get(), link.name, body);
  }
  if (auto it = flange_arm_.find(link.name); it != flange_arm_.end()) {
    XMLElement* site = Add(body, "site");
    Set(site, "name", it->second + "_flange");
    Set(site, "size", "0.01");
    Set(site, "rgba", "0 0 1 1");
    Set(site, "group", "4");
  }
  for (const urdf::Joint* j : ChildJoints(link)) WriteBody(Link(j->child_link_name), j, body);
}

void MjcfWriter::WriteInertial(const urdf::Link& link, XMLElement* body) {
  const urdf::Inertial* in = link.inertial.get();
  if (in == nullptr || !(in->mass > 0)) {
    if (placeholder_mass_.count(link.name) > 0) {
      XMLElement* inertial = Add(body, "inertial");
      Set(inertial, "pos", "0 0 0");
      Set(inertial, "mass", "0.001");
      Set(inertial, "diaginertia", "1e-07 1e-07 1e-07");
    }
    return;
  }
  const Origin& o = OriginOf("inertial:" + link.name);
  // MuJoCo refuses fullinertia together with an orientation, so rotate the URDF inertia
  // (given in the frame of the inertial origin) into the link frame: I_link = R I R^T.
  Mat3 inertia;
  inertia << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
  if (o.rpy != std::array<double, 3>{0, 0, 0}) {
    const Mat3 R = RotationFromRpy(o.rpy[0], o.rpy[1], o.rpy[2]);
    inertia = R * inertia * R.transpose();
  }
  XMLElement* inertial = Add(body, "inertial");
  Set(inertial, "pos", Nums({o.xyz[0], o.xyz[1], o.xyz[2]}));
  Set(inertial, "mass", Num(in->mass));
  if (inertia.isZero(0)) {
    Set(inertial, "diaginertia", "0 0 0");  // a point mass
    return;
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Mat3>(inertia).eigenvalues();
  const std::string tag = StrCat("<link name=\"", link.name, "\"> <inertia>");
  if (!(moments[0] > mjMINVAL)) {
    Fail(StrCat(tag, " is not positive definite (principal moments ", Num(moments[0]), ", ",
                Num(moments[1]), ", ", Num(moments[2]), ")"));
  }
  if (moments[0] + moments[1] < moments[2]) {
    Fail(StrCat(tag, " violates the triangle inequality A + B >= C of a rigid body (principal "
                "moments ", Num(moments[0]), ", ", Num(moments[1]), ", ", Num(moments[2]),
                "); MuJoCo refuses it"));
  }
  Set(inertial, "fullinertia", Nums({inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1),
                                     inertia(0, 2), inertia(1, 2)}));
}

void MjcfWriter::WriteGeom(const urdf::Geometry& geometry, const Origin& origin,
                           const urdf::Visual* visual, const std::string& link,
                           XMLElement* body) {
  // One geom per shape: a mesh may become several (one per material of a visual, one per
  // convex part of a collision mesh).
  struct Shape {
    std::string type, size, mesh;
    std::optional<std::array<double, 4>> rgba;  // the mesh file's own colour
  };
  std::vector<Shape> shapes;
  if (const auto* box = dynamic_cast<const urdf::Box*>(&geometry)) {
    shapes.push_back({"box", Nums({box->dim.x / 2, box->dim.y / 2, box->dim.z / 2}), "", {}});
  } else if (const auto* cylinder = dynamic_cast<const urdf::Cylinder*>(&geometry)) {
    // Both along local z; URDF gives the full length, MuJoCo the half-length.
    shapes.push_back({"cylinder", Nums({cylinder->radius, cylinder->length / 2}), "", {}});
  } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(&geometry)) {
    shapes.push_back({"sphere", Num(sphere->radius), "", {}});
  } else if (const auto* mesh = dynamic_cast<const urdf::Mesh*>(&geometry)) {
    const MeshFile file = ResolveMeshFile(mesh->filename, base_dir_);
    const std::string scale = Nums({mesh->scale.x, mesh->scale.y, mesh->scale.z});
    const std::string stem = prefix_ + fs::path(mesh->filename).stem().string();
    if (!file.found) {
      meshes_found_ = false;
      missing_meshes_[file.problem].push_back(mesh->filename);
      shapes.push_back({"mesh", "", MeshAsset(file.path, scale, stem), {}});
    } else {
      const std::string what = StrCat("link '", link, "' ", visual ? "visual" : "collision",
                                      " mesh '", mesh->filename, "'");
      try {
        if (visual != nullptr) {
          for (const VisualMeshFile& f : VisualMeshFiles(file.path, options_.meshes, &notes_)) {
            shapes.push_back({"mesh", "", MeshAsset(f.file.string(), scale, stem), f.rgba});
          }
        } else {
          for (const fs::path& f : CollisionMeshFiles(file.path, options_.meshes, &notes_)) {
            shapes.push_back({"mesh", "", MeshAsset(f.string(), scale, stem), {}});
          }
        }
      } catch (const InputError& e) {
        Fail(StrCat(what, ": ", e.what()));
      }
    }
  }
  std::string material_rgba;
  if (visual != nullptr && visual->material) {
    const urdf::Material& m = *visual->material;
    const urdf::Color& c = m.color;
    // A material with only a texture has urdfdom's default colour, black: keep the class's grey.
    const bool texture_only = !m.texture_filename.empty() && c.r == 0 && c.g == 0 && c.b == 0;
    if (!texture_only) {
      for (float v : {c.r, c.g, c.b, c.a}) AppendWord(&material_rgba, NumFloat(v));
    }
  }
  for (const Shape& shape : shapes) {
    XMLElement* geom = doc_.NewElement("geom");
    Set(geom, "class", class_ + (visual ? "_visual" : "_collision"));
    Set(geom, "type", shape.type);
    if (!shape.size.empty()) Set(geom, "size", shape.size);
    if (!shape.mesh.empty()) Set(geom, "mesh", shape.mesh);
    SetOrigin(geom, origin);
    // The URDF's material first, as ROS tools show it; else the mesh file's own colour.
    if (!material_rgba.empty()) {
      Set(geom, "rgba", material_rgba);
    } else if (visual != nullptr && shape.rgba) {
      std::string rgba;
      for (double v : *shape.rgba) AppendWord(&rgba, NumFloat(float(v)));
      Set(geom, "rgba", rgba);
    }
    body->InsertEndChild(geom);
  }
}

// The asset name of a mesh file at a scale, adding the <mesh> asset on first use.
std::string MjcfWriter::MeshAsset(const std::string& path, const std::string& scale,
                                  const std::string& stem) {
  const std::string key = path + "|" + scale;
  if (auto it = mesh_assets_.find(key); it != mesh_assets_.end()) return it->second;
  std::string name = stem;
  for (int i = 2; !asset_names_.insert(name).second; ++i) name = StrCat(stem, "_", i);
  XMLElement* asset = Add(asset_, "mesh");
  Set(asset, "name", name);
  Set(asset, "file", path);
  if (scale != "1 1 1") Set(asset, "scale", scale);
  mesh_assets_[key] = name;
  return name;
}

void MjcfWriter::WriteActuatorsAndKeyframe(XMLElement* root) {
  // Mimic joints follow their master through an equality constraint.
  XMLElement* equality = nullptr;
  for (const JointPlan& p : joints_) {
    if (p.mimic == nullptr) continue;
    if (equality == nullptr) equality = Add(root, "equality");
    XMLElement* e = Add(equality, "joint");
    Set(e, "joint1", p.name);
    Set(e, "joint2", joint_names_.at(p.mimic->joint_name));
    Set(e, "polycoef", Nums({p.mimic->offset, p.mimic->multiplier, 0, 0, 0}));
  }

  XMLElement* actuator = Add(root, "actuator");
  std::string qpos, ctrl_pos, ctrl_vel;
  for (const JointPlan& p : joints_) {
    AppendWord(&qpos, Num(p.home));
    if (p.mimic != nullptr) continue;
    XMLElement* a = Add(actuator, "position");
    Set(a, "name", p.name + "_pos");
    Set(a, "joint", p.name);
    Set(a, "kp", Num(options_.kp_per_effort * p.effort));
    Set(a, "ctrlrange", Nums({p.lower, p.upper}));
    Set(a, "forcerange", Nums({-p.effort, p.effort}));
    AppendWord(&ctrl_pos, Num(p.home));
  }
  for (const JointPlan& p : joints_) {
    if (p.mimic != nullptr) continue;
    XMLElement* a = Add(actuator, "velocity");
    Set(a, "name", p.name + "_vel");
    Set(a, "joint", p.name);
    Set(a, "kv", Num(options_.kv_per_effort * p.effort));
    Set(a, "ctrlrange", Nums({-p.vmax, p.vmax}));
    Set(a, "forcerange", Nums({-p.effort, p.effort}));
    AppendWord(&ctrl_vel, "0");
  }
  XMLElement* key = Add(Add(root, "keyframe"), "key");
  Set(key, "name", "home");
  Set(key, "qpos", qpos);
  AppendWord(&ctrl_pos, ctrl_vel);
  Set(key, "ctrl", ctrl_pos);  // hold home: servo targets = home, velocity 0
}

std::string MjcfWriter::Write() {
  PlanFlanges();
  PlanJoints();
  PlanPlaceholderMasses();
  Note(StrCat("actuators (estimates): per actuated joint a position servo with kp = ",
              Num(options_.kp_per_effort), " x effort and a velocity servo with kv = ",
              Num(options_.kv_per_effort), " x effort, forcerange = +-effort; joint armature ",
              Num(options_.armature), " keeps the composed model stable at timestep 0.002 s"));

  XMLElement* root = doc_.NewElement("mujoco");
  Set(root, "model", model_.getName());
  XMLElement* compiler = Add(root, "compiler");
  Set(compiler, "angle", "radian");
  Set(compiler, "eulerseq", "XYZ");  // euler = URDF rpy (fixed axes X, then Y, then Z)
  Set(compiler, "autolimits", "true");
  Set(Add(root, "size"), "nuser_jnt", "2");

  // Defaults only inside named classes (composition merges them with other parts).
  XMLElement* robot_class = Add(Add(root, "default"), "default");
  Set(robot_class, "class", class_);
  Set(Add(robot_class, "joint"), "armature", Num(options_.armature));
  XMLElement* collision = Add(robot_class, "default");
  Set(collision, "class", class_ + "_collision");
  XMLElement* cgeom = Add(collision, "geom");
  Set(cgeom, "group", "3");
  Set(cgeom, "contype", "1");
  Set(cgeom, "conaffinity", "1");
  Set(cgeom, "rgba", "0.8 0.2 0.2 0.4");
  // Inertia comes from <inertial> alone, as in URDF: a link without one has no mass.
  Set(cgeom, "mass", "0");
  XMLElement* visual = Add(robot_class, "default");
  Set(visual, "class", class_ + "_visual");
  XMLElement* vgeom = Add(visual, "geom");
  Set(vgeom, "group", "2");
  Set(vgeom, "contype", "0");
  Set(vgeom, "conaffinity", "0");
  Set(vgeom, "mass", "0");
  Set(vgeom, "rgba", "0.7 0.7 0.7 1");

  asset_ = Add(root, "asset");
  WriteBody(*model_.getRoot(), nullptr, Add(root, "worldbody"));
  if (asset_->NoChildren()) root->DeleteChild(asset_);
  for (const auto& [problem, files] : missing_meshes_) {
    Note(StrCat("mesh files not found (", problem, "): ", JoinNames(files),
                "; the assets keep the URDF's filenames, so MuJoCo cannot load the model until "
                "they point at the files"));
  }
  WriteActuatorsAndKeyframe(root);

  std::string header = StrCat(
      "\n  ", model_.getName(), ": converted from URDF ", origin_, " by jist urdf2mjcf.\n"
      "  One body per URDF link at its joint origin (pos = xyz, euler = rpy, eulerseq XYZ);\n"
      "  revolute -> hinge, continuous -> hinge, prismatic -> slide, fixed -> a body without a\n"
      "  joint. Joint user data = [max velocity, max acceleration].\n  Notes:\n");
  for (const std::string& note : notes_) header += "  - " + note + "\n";
  doc_.InsertEndChild(doc_.NewComment(CommentSafe(header).c_str()));
  doc_.InsertEndChild(root);
  tinyxml2::XMLPrinter printer;
  doc_.Print(&printer);
  return printer.CStr();
}

void CheckOptions(const UrdfImportOptions& o) {
  auto demand = [](bool ok, const char* field, double value, const char* allowed) {
    if (!ok) throw InputError(StrCat(field, " = ", Num(value), ": must be ", allowed));
  };
  demand(std::isfinite(o.max_acceleration_scale) && o.max_acceleration_scale > 0,
         "max acceleration scale", o.max_acceleration_scale, "positive");
  demand(std::isfinite(o.default_velocity) && o.default_velocity >= 0, "default velocity",
         o.default_velocity, "positive (or 0: none)");
  demand(std::isfinite(o.default_effort) && o.default_effort >= 0, "default effort",
         o.default_effort, "positive (or 0: none)");
  demand(std::isfinite(o.armature) && o.armature >= 0, "armature", o.armature, ">= 0");
  demand(std::isfinite(o.kp_per_effort) && o.kp_per_effort > 0, "kp per effort",
         o.kp_per_effort, "positive");
  demand(std::isfinite(o.kv_per_effort) && o.kv_per_effort >= 0, "kv per effort",
         o.kv_per_effort, ">= 0");
}

}  // namespace

std::string UrdfToMjcf(const std::string& urdf_text, const UrdfImportOptions& options,
                       std::vector<std::string>* notes) {
  CheckOptions(options);
  const std::string origin = options.origin.empty() ? "(text)" : options.origin;
  const CheckedUrdf checked = UrdfChecker(origin).Check(urdf_text);

  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> urdfdom_messages;
  {
    UrdfdomMessages capture;
    try {
      model = urdf::parseURDF(checked.text);
    } catch (const std::exception& e) {
      capture.messages.push_back(e.what());
    }
    urdfdom_messages = capture.messages;
  }
  if (!model) {
    throw InputError(StrCat("URDF ", origin, ": urdfdom cannot parse it: ",
                            urdfdom_messages.empty() ? "(no message)"
                                                     : JoinNames(urdfdom_messages, "; ")));
  }

  std::vector<std::string> local_notes;
  for (const std::string& m : urdfdom_messages) local_notes.push_back("urdfdom: " + m);
  MjcfWriter writer(*model, checked, options, origin, &local_notes);
  std::string xml = writer.Write();
  // Compile the result (MuJoCo falls back to the disk for the absolute mesh paths), so a file
  // MuJoCo refuses is reported here, naming the problem, rather than when composing.
  if (writer.meshes_found()) {
    const std::string converted = StrCat("the MJCF converted from URDF ", origin);
    MjModelPtr m = LoadModelFromXml(xml, converted);
    // Zeros may fold the arm onto itself (a URDF has no start pose): then the nearest pose
    // free of self-collision, as for robot files without a free keyframe. A home given is kept.
    const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
    if (options.home.empty() && key >= 0) {
      const std::vector<std::string> names = writer.ActuatedJoints();
      std::vector<int> joints;
      for (const std::string& n : names) joints.push_back(mj_name2id(m.get(), mjOBJ_JOINT, n.c_str()));
      std::vector<double> qpos(m->key_qpos + key * m->nq, m->key_qpos + (key + 1) * m->nq);
      const HomePoseSearch search = MakeHomeCollisionFree(
          m.get(), joints, &qpos, converted, "home (zeros clamped into the joint limits)");
      if (search.changed) {
        UrdfImportOptions found = options;
        for (int j : joints) found.home.push_back(qpos[m->jnt_qposadr[j]]);
        local_notes.clear();
        for (const std::string& msg : urdfdom_messages) local_notes.push_back("urdfdom: " + msg);
        MjcfWriter again(*model, checked, found, origin, &local_notes);
        xml = again.Write();
        LoadModelFromXml(xml, converted);
        for (std::string& n : local_notes) {
          if (n != "keyframe home: the values given") continue;
          n = StrCat("keyframe home: zeros clamped into the joint limits put ", search.collision,
                     "; a collision-free pose within ", Num(search.radius), " rad of it instead");
        }
      }
    }
  }
  if (notes != nullptr) notes->insert(notes->end(), local_notes.begin(), local_notes.end());
  return xml;
}

std::string UrdfFileToMjcf(const std::string& path, UrdfImportOptions options,
                           std::vector<std::string>* notes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(StrCat("URDF file '", path, "' does not exist or is not a file"));
  }
  const std::string text = ReadTextFile(path);
  if (options.origin.empty()) options.origin = path;
  if (options.base_dir.empty()) {
    const fs::path dir = fs::path(path).parent_path();
    options.base_dir = dir.empty() ? "." : dir.string();
  }
  return UrdfToMjcf(text, options, notes);
}

}  // namespace jist
