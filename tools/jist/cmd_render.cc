// `jist render`: one PNG of a composed robot + end effector, or of an MJCF file (a scene from
// `jist scene`), from any of its cameras; optionally its depth and segmentation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <map>
#include <optional>
#include <sstream>

#include "commands.h"
#include "common/check.h"
#include "model/compose.h"
#include "model/mujoco_load.h"
#include "render/image.h"
#include "render/renderer.h"

namespace jist::cli {
namespace {

struct RenderOptions {
  std::string robot = "iiwa14";
  std::string gripper = "reflex";
  std::string arm;
  std::string model_file;
  std::string key;
  int width = 640;
  int height = 480;
  std::optional<double> azimuth, elevation, distance;
  std::string lookat;
  std::string camera;
  std::vector<std::string> overlay;
  std::string out;
  std::string depth;         // 16-bit PNG, millimetres
  std::string segmentation;  // 16-bit PNG, geom id + 1
};

// "x y z" or "x,y,z" into a finite 3-vector.
Vec3 ParseLookat(const std::string& text) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(spaced);
  Vec3 p;
  std::string rest;
  if (!(in >> p.x() >> p.y() >> p.z()) || (in >> rest) || !p.allFinite()) {
    throw InputError(StrCat("--lookat '", text, "': expected three finite numbers \"x y z\" (m)"));
  }
  return p;
}

std::vector<std::string> KeyframeNames(const mjModel* m) {
  std::vector<std::string> names;
  for (int i = 0; i < m->nkey; ++i) {
    const char* name = mj_id2name(m, mjOBJ_KEY, i);
    names.emplace_back(name && name[0] ? name : StrCat("#", i));
  }
  return names;
}

// The keyframe to show: the one asked for, else "start", else "home", else none (-1: qpos0).
int ChooseKeyframe(const mjModel* m, const std::string& key) {
  if (!key.empty()) {
    const int id = mj_name2id(m, mjOBJ_KEY, key.c_str());
    if (id < 0) {
      throw InputError(StrCat("--key '", key, "' is not a keyframe of the model; it has ",
                              m->nkey == 0 ? "none" : JoinNames(KeyframeNames(m))));
    }
    return id;
  }
  for (const char* name : {"start", "home"}) {
    const int id = mj_name2id(m, mjOBJ_KEY, name);
    if (id >= 0) return id;
  }
  return -1;
}

void Run(const RenderOptions& o) {
  // Stages: load or compose the model, pose it, choose the camera, render, write.
  MjModelPtr model;
  std::string what;
  if (!o.model_file.empty()) {
    model = LoadModelFromFile(o.model_file);
    what = o.model_file;
  } else {
    CompositionRequest request;
    request.robot = o.robot;
    request.gripper = o.gripper;
    request.arm = o.arm;
    request.exclude_always_touching = false;  // contacts do not matter for a picture
    const ComposedModel composed = Compose(request);
    model = LoadModelFromXml(composed.xml, StrCat("the composition of ", o.robot, " + ",
                                                  o.gripper));
    what = StrCat(composed.robot_id, " + ", composed.gripper_id, " (arm ", composed.arm, ")");
  }
  const mjModel* m = model.get();
  MjDataPtr data(mj_makeData(m));
  const int key = ChooseKeyframe(m, o.key);
  if (key >= 0) {
    mj_resetDataKeyframe(m, data.get(), key);
  } else {
    mj_resetData(m, data.get());
  }
  mj_forward(m, data.get());

  Renderer renderer(m, o.width, o.height);
  if (!o.camera.empty()) {
    CameraSpec camera;
    camera.model_camera = o.camera;
    renderer.SetCamera(camera);
  } else {
    renderer.FrameModel(data.get(), o.azimuth.value_or(kDefaultAzimuth),
                        o.elevation.value_or(kDefaultElevation));
    CameraSpec camera = renderer.camera();
    if (o.distance) camera.distance = *o.distance;
    if (!o.lookat.empty()) camera.lookat = ParseLookat(o.lookat);
    renderer.SetCamera(camera);
  }
  std::vector<OverlayLine> lines;
  for (const std::string& text : o.overlay) {
    const size_t eq = text.find('=');
    lines.push_back(eq == std::string::npos ? OverlayLine{text, ""}
                                            : OverlayLine{text.substr(0, eq), text.substr(eq + 1)});
  }
  renderer.SetOverlay(lines);

  WritePng(renderer.Render(data.get()), o.out);
  if (!o.depth.empty()) {
    DepthImage depth;
    renderer.RenderDepth(data.get(), depth);
    std::vector<uint16_t> mm(depth.metres.size());
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < mm.size(); ++i) {
      const double z = depth.metres[i];
      nearest = std::min(nearest, z);
      mm[i] = std::isfinite(z) ? static_cast<uint16_t>(std::clamp(std::lround(z * 1000), 1L, 65535L))
                               : 0;
    }
    WritePngGray16(mm, depth.width, depth.height, o.depth);
    std::printf("wrote %s (depth in mm, 16-bit; 0: nothing within the far plane; nearest %.3f m)\n",
                o.depth.c_str(), nearest);
  }
  if (!o.segmentation.empty()) {
    SegmentationImage seg;
    renderer.RenderSegmentation(data.get(), seg);
    std::vector<uint16_t> ids(seg.geom.size());
    std::map<int, int> pixels;
    for (size_t i = 0; i < ids.size(); ++i) {
      ids[i] = static_cast<uint16_t>(seg.geom[i] + 1);
      if (seg.geom[i] >= 0) ++pixels[seg.geom[i]];
    }
    WritePngGray16(ids, seg.width, seg.height, o.segmentation);
    std::printf("wrote %s (geom id + 1 per pixel, 16-bit; 0: none); %zu geoms seen:",
                o.segmentation.c_str(), pixels.size());
    int shown = 0;
    for (const auto& [geom, count] : pixels) {
      if (shown++ == 12) {
        std::printf(" ...");
        break;
      }
      const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
      std::printf(" %d%s%s%s (%d px)", geom, name ? " '" : "", name ? name : "", name ? "'" : "",
                  count);
    }
    std::printf("\n");
  }
  const CameraSpec& c = renderer.camera();
  std::printf("wrote %s (%dx%d, %.0f KB): %s, keyframe %s\n", o.out.c_str(), o.width, o.height,
              std::filesystem::file_size(o.out) / 1024.0, what.c_str(),
              key >= 0 ? KeyframeNames(m)[key].c_str() : "none (qpos0)");
  if (c.model_camera.empty()) {
    std::printf("camera: --lookat \"%.3f %.3f %.3f\" --distance %.3f --azimuth %.1f "
                "--elevation %.1f\n",
                c.lookat.x(), c.lookat.y(), c.lookat.z(), c.distance, c.azimuth, c.elevation);
  } else {
    std::printf("camera: model camera '%s'\n", c.model_camera.c_str());
  }
}

}  // namespace

void RegisterRender(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a robot + end effector (composed on the fly) or an MJCF file to a PNG, off-screen "
      "(OSMesa, no display needed)");
  cmd->footer(
      "The camera frames every visible geom automatically (collision geoms, group 3, and "
      "sites are hidden); --azimuth/--elevation change the viewing direction of that framing, "
      "--distance/--lookat override its result, --camera uses a camera of the model.\n"
      "Examples:\n"
      "  jist render --robot iiwa14 --gripper reflex --out iiwa14_reflex.png\n"
      "  jist render --robot baxter --gripper parallel --arm left --azimuth 180 --out b.png\n"
      "  jist render --model scene.xml --key start --width 1280 --height 720 --out scene.png");
  auto o = std::make_shared<RenderOptions>();
  auto* robot = cmd->add_option("--robot", o->robot, "Robot id (see `jist models`) or MJCF path")
                    ->capture_default_str();
  auto* gripper = cmd->add_option("--gripper", o->gripper, "End-effector id or MJCF path")
                      ->capture_default_str();
  auto* arm = cmd->add_option("--arm", o->arm,
                              "Arm carrying the end effector on a dual-arm robot: left|right "
                              "(default right; single-arm robots have one)");
  cmd->add_option("--model", o->model_file,
                  "Render this MJCF file (e.g. from `jist model`, or a scene) instead of "
                  "composing --robot and --gripper")
      ->check(CLI::ExistingFile)
      ->excludes(robot)
      ->excludes(gripper)
      ->excludes(arm);
  cmd->add_option("--key", o->key,
                  "Keyframe to show (default: 'start' if the model has one, else 'home', else "
                  "the model's qpos0)");
  cmd->add_option("--width", o->width, "Image width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, Renderer::kMaxSize));
  cmd->add_option("--height", o->height, "Image height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, Renderer::kMaxSize));
  auto* azimuth = cmd->add_option(
      "--azimuth", o->azimuth,
      StrCat("Viewing direction about world z in degrees (0: looking along +x; default ",
             kDefaultAzimuth, ", the front right of a robot facing +x)"));
  auto* elevation = cmd->add_option(
      "--elevation", o->elevation,
      StrCat("Viewing elevation in degrees, negative looks down (default ", kDefaultElevation,
             ")"));
  auto* distance = cmd->add_option(
      "--distance", o->distance,
      "Camera distance from the look-at point in m (default: fits the model)");
  auto* lookat = cmd->add_option("--lookat", o->lookat,
                                 "Point looked at, \"x y z\" in m (default: centre of the model)");
  cmd->add_option("--camera", o->camera, "Use this camera of the model instead")
      ->excludes(azimuth)
      ->excludes(elevation)
      ->excludes(distance)
      ->excludes(lookat);
  cmd->add_option("--overlay", o->overlay,
                  "A line of text in the top-left corner, \"label=value\" or plain text; repeat "
                  "for more lines");
  cmd->add_option("--out", o->out, "Output PNG file")->required();
  cmd->add_option("--depth", o->depth,
                  "Also write the depth image: a 16-bit greyscale PNG of millimetres along the "
                  "camera's view axis (0 where nothing is within the far plane)");
  cmd->add_option("--segmentation", o->segmentation,
                  "Also write the segmentation: a 16-bit greyscale PNG of the model geom id + 1 "
                  "seen at each pixel (0: none); the geoms seen are listed");
  cmd->callback([o] {
    if (o->distance && !(std::isfinite(*o->distance) && *o->distance > 0)) {
      throw InputError(StrCat("--distance ", *o->distance, ": must be a finite number > 0 (m)"));
    }
    Run(*o);
  });
}

}  // namespace jist::cli
