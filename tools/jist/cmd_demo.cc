// jist demo: the README's main command. The paper's shelf pick with the KUKA iiwa 14 and the
// ReFlex hand, planned by JIST, executed in MuJoCo physics, rendered to an MP4 and key frames.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "common/check.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "model/robot_model.h"
#include "render/image.h"
#include "render/renderer.h"
#include "testbed/trial.h"

namespace jist::cli {
namespace {

struct DemoOptions {
  std::string out_dir = "renders";
  uint64_t seed = 1;
  double time = 2;
  int roadmap_vertices = 25000;
  std::string cache_dir;
  bool models = false;
};

// Every robot + end effector at its home pose: one small PNG each (240 x 180: they are
// committed, and the README shows all nine).
void RenderModels(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const size_t total = RobotCatalog().size() * GripperCatalog().size();
  size_t done = 0;
  for (const CatalogEntry& r : RobotCatalog()) {
    for (const CatalogEntry& g : GripperCatalog()) {
      CompositionRequest request;
      request.robot = r.id;
      request.gripper = g.id;
      const RobotModelPtr model = RobotModel::FromComposition(Compose(request));
      MjDataPtr d(mj_makeData(model->mj()));
      mj_resetDataKeyframe(model->mj(), d.get(), mj_name2id(model->mj(), mjOBJ_KEY, "home"));
      mj_forward(model->mj(), d.get());
      Renderer renderer(model->mj(), 240, 180);
      renderer.FrameModel(d.get());
      const std::string path = StrCat(dir, "/", r.id, "_", g.id, ".png");
      WritePng(renderer.Render(d.get()), path);
      std::printf("[%zu/%zu] wrote %s\n", ++done, total, path.c_str());
    }
  }
}

}  // namespace

void RegisterDemo(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "demo", "The main job: a shelf pick with the iiwa14 and the ReFlex hand, planned by JIST, "
              "executed in MuJoCo, rendered to renders/demo.mp4 and key frames");
  cmd->footer(
      "Builds (or loads from the cache) JIST's end-effector roadmap, draws the shelf scene of\n"
      "--seed, plans for --time seconds, executes the plan in MuJoCo physics (approach, close,\n"
      "lift 10 cm, hold 2 s) and writes, in --out-dir: demo.mp4 (H.264, 30 fps), demo/NN_*.png\n"
      "(start, pre-grasp, grasp, lift, end), demo.png (the key frames on one small sheet) and\n"
      "demo.json (every figure of the run). Exit status 0 when the target was picked.");
  auto o = std::make_shared<DemoOptions>();
  cmd->add_option("--out-dir", o->out_dir, "Where the video and the images go")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Clutter seed of the shelf scene")
      ->check(kSeedText)
      ->capture_default_str();
  cmd->add_option("--time", o->time, "Planning time in seconds (JIST is anytime)")
      ->capture_default_str();
  cmd->add_option("--roadmap-vertices", o->roadmap_vertices, "Size of JIST's roadmap R_ee")
      ->capture_default_str();
  cmd->add_option("--cache-dir", o->cache_dir,
                  "Where roadmaps are cached (default $JIST_CACHE_DIR or ~/.cache/jist)");
  cmd->add_flag("--models", o->models,
                "Also render every robot + end effector at its home pose to "
                "models/ROBOT_GRIPPER.png");
  cmd->callback([o] {
    if (!(o->time > 0)) throw InputError(StrCat("--time ", o->time, ": must be positive"));
    std::filesystem::create_directories(o->out_dir);
    TrialRequest r;
    r.robot = "iiwa14";
    r.gripper = "reflex";
    r.scene = "shelf";
    r.seed = o->seed;
    r.task = Task::kPick;
    r.planning_time = o->time;
    r.roadmap_vertices = o->roadmap_vertices;
    r.cache_dir = o->cache_dir;
    r.verbose = true;
    r.video = o->out_dir + "/demo.mp4";
    r.frames_dir = o->out_dir + "/demo";
    r.image_sheet = o->out_dir + "/demo_images.png";  // and the image check
    const TrialResult result = RunTrial(r);
    PrintTrialSummary(result);
    WriteTrialJson(result, o->out_dir + "/demo.json");
    std::printf("wrote %s/demo.json\n", o->out_dir.c_str());
    if (!result.key_frames.empty()) {
      std::vector<Image> thumbnails;
      for (const std::string& f : result.key_frames) thumbnails.push_back(Downscale(ReadPng(f), 2));
      const std::string sheet = o->out_dir + "/demo.png";
      WritePng(Tile(thumbnails, 3), sheet);
      std::printf("wrote %s\n", sheet.c_str());
    }
    if (o->models) RenderModels(o->out_dir + "/models");
    if (!result.success) throw PlanNotSolved();
  });
}

}  // namespace jist::cli
