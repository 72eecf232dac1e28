// For tests/replay_test.sh: runs a pick and writes, besides its replay page and its key-frame
// PNGs, the robot's pixels in the grasp key frame as MuJoCo renders them off-screen (OSMesa,
// the key frames' camera and size): MuJoCo's segmentation rendering (mjRND_SEGMENT with
// mjRND_IDCOLOR) gives each pixel the scene geom it shows; pixels of robot geoms are white,
// the rest black.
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

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include "common/check.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "testbed/replay.h"
#include "testbed/trial.h"

namespace jist {
namespace {

class SegmentationRenderer {
 public:
  SegmentationRenderer(const mjModel* m, int width, int height)
      : m_(m), width_(width), height_(height), gl_(width, height) {
    mjv_defaultOption(&option_);
    mjv_defaultScene(&scene_);
    mjv_makeScene(m_, &scene_, 2 * m_->ngeom + 200);
    // Single-sampled, so that no pixel on an edge blends two ids into a third.
    mjModel* sized = mj_copyModel(nullptr, m_);
    sized->vis.global.offwidth = width;
    sized->vis.global.offheight = height;
    sized->vis.quality.offsamples = 0;
    mjr_defaultContext(&context_);
    mjr_makeContext(sized, &context_, mjFONTSCALE_100);
    mj_deleteModel(sized);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    scene_.flags[mjRND_SEGMENT] = 1;
    scene_.flags[mjRND_IDCOLOR] = 1;
    mjv_defaultCamera(&camera_);
  }
  ~SegmentationRenderer() {
    gl_.MakeCurrent();
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }

  // White where a geom of a body with `role` shows, black elsewhere.
  Image Mask(mjData* d, const CameraSpec& c, const ManipulationProblem& problem,
             const std::string& role) {
    gl_.MakeCurrent();
    camera_.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = c.lookat[i];
    camera_.distance = c.distance;
    camera_.azimuth = c.azimuth;
    camera_.elevation = c.elevation;
    mjv_updateScene(m_, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
    const mjrRect viewport = {0, 0, width_, height_};
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    mjr_render(viewport, &scene_, &context_);
    Image ids(width_, height_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    mjr_readPixels(ids.rgb.data(), nullptr, viewport, &context_);
    FlipRows(ids);
    // The id colour of a scene geom is its segid + 1 (0: nothing).
    std::vector<bool> wanted(scene_.ngeom + 1, false);
    for (int i = 0; i < scene_.ngeom; ++i) {
      const mjvGeom& g = scene_.geoms[i];
      if (g.objtype != mjOBJ_GEOM || g.segid < 0 || g.segid >= scene_.ngeom) continue;
      wanted[g.segid + 1] = ReplayBodyRole(problem, m_->geom_bodyid[g.objid]) == role;
    }
    Image mask(width_, height_);
    for (size_t p = 0; p < static_cast<size_t>(width_) * height_; ++p) {
      const int id = ids.rgb[3 * p] + 256 * ids.rgb[3 * p + 1] + 65536 * ids.rgb[3 * p + 2];
      if (id > 0 && id < static_cast<int>(wanted.size()) && wanted[id]) {
        mask.rgb[3 * p] = mask.rgb[3 * p + 1] = mask.rgb[3 * p + 2] = 255;
      }
    }
    return mask;
  }

 private:
  const mjModel* m_;
  int width_, height_;
  OsmesaContext gl_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
};

class GraspMask : public ExecutionObserver {
 public:
  GraspMask(const ManipulationProblem& problem, const TrialRequest& request, std::string path)
      : problem_(problem),
        camera_(request.camera ? *request.camera : SceneCameraSpec(problem)),
        path_(std::move(path)),
        renderer_(problem.robot->mj(), request.width, request.height) {}

  void OnKeyFrame(const char* name, const mjModel*, mjData* d) override {
    if (std::string(name) != "grasp") return;
    WritePng(renderer_.Mask(d, camera_, problem_, "robot"), path_);
    written_ = true;
  }
  bool written() const { return written_; }

 private:
  const ManipulationProblem& problem_;
  CameraSpec camera_;
  std::string path_;
  SegmentationRenderer renderer_;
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
