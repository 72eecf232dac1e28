// For tests/replay_test.sh: runs a pick and writes, besides its replay page and its key-frame
// PNGs, the robot's pixels in the grasp key frame as MuJoCo renders them off-screen (OSMesa,
// the key frames' camera and size): the renderer's segmentation gives each pixel the geom it
// shows; pixels of robot geoms are white, the rest black.
//
//   replay_robot_mask OUT_DIR CACHE_DIR
//
// writes OUT_DIR/run.html, OUT_DIR/frames/NN_*.png, OUT_DIR/grasp_robot_mask.png and prints
// the run's summary. The run is `jist run --robot iiwa14 --gripper reflex --scene shelf
// --seed 3 --iterations 3000 --roadmap-vertices 4000`.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "common/check.h"
#include "render/image.h"
#include "render/renderer.h"
#include "testbed/replay.h"
#include "testbed/trial.h"

namespace jist {
namespace {

class GraspMask : public ExecutionObserver {
 public:
  GraspMask(const ManipulationProblem& problem, const TrialRequest& request, std::string path)
      : problem_(problem),
        path_(std::move(path)),
        renderer_(problem.robot->mj(), request.width, request.height) {
    renderer_.SetCamera(request.camera ? *request.camera : SceneCameraSpec(problem));
  }

  void OnKeyFrame(const char* name, const mjModel* m, mjData* d) override {
    if (std::string(name) != "grasp") return;
    SegmentationImage geoms;
    renderer_.RenderSegmentation(d, geoms);
    Image mask(geoms.width, geoms.height);
    for (size_t p = 0; p < geoms.geom.size(); ++p) {
      const int g = geoms.geom[p];
      if (g >= 0 && ReplayBodyRole(problem_, m->geom_bodyid[g]) == "robot") {
        mask.rgb[3 * p] = mask.rgb[3 * p + 1] = mask.rgb[3 * p + 2] = 255;
      }
    }
    WritePng(mask, path_);
    written_ = true;
  }
  bool written() const { return written_; }

 private:
  const ManipulationProblem& problem_;
  std::string path_;
  Renderer renderer_;
  bool written_ = false;
};

int Main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: replay_robot_mask OUT_DIR CACHE_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  TrialResult result;
  TrialRequest& r = result.request;
  r.robot = "iiwa14";
  r.gripper = "reflex";
  r.scene = "shelf";
  r.seed = 3;
  r.iterations = 3000;
  r.roadmap_vertices = 4000;
  r.cache_dir = argv[2];
  r.frames_dir = (out / "frames").string();
  r.replay = (out / "run.html").string();
  r.image_check = true;  // as `jist run` checks by default: its verdict is on the page
  result.problem = PrepareTrial(r);
  Rng rng(r.seed);
  result.plan = PlanTrial(result.problem, r, rng, &result.timings, &result.validation);
  GraspMask mask(result.problem, r, (out / "grasp_robot_mask.png").string());
  r.observer = &mask;
  ExecuteTrial(result);
  std::printf("%s\n", result.summary.c_str());
  if (!mask.written()) {
    std::fprintf(stderr, "replay_robot_mask: the run has no grasp key frame\n");
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace jist

int main(int argc, char** argv) {
  try {
    return jist::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "replay_robot_mask: %s\n", e.what());
    return 2;
  }
}
