// Off-screen rendering of a MuJoCo model to RGB images: OSMesa context, MuJoCo scene and
// OpenGL context, a camera, optional overlay text and "ghost" copies of bodies (e.g. the
// gripper at candidate grasp poses).
//
//   jist::Renderer renderer(m, 640, 480);          // creates the OpenGL context
//   renderer.FrameModel(d);                        // or SetCamera(CameraSpec{...})
//   renderer.SetOverlay({{"robot", "iiwa14"}, {"cost", "1.23"}});
//   jist::Image image = renderer.Render(d);        // after mj_forward (or mj_kinematics)
//   jist::WritePng(image, "out.png");
//
// Threads: a Renderer owns one OpenGL context. Construct it, use it and destroy it on one
// thread; never share one Renderer between threads. Separate Renderers on separate threads
// work (one context each). Several Renderers on one thread are fine too: each call makes its
// own context current.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/pose.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/view_geometry.h"

namespace jist {

class OsmesaContext;

/// Depth in metres along the camera's view axis (planar depth, as RGB-D cameras report it),
/// row-major, top row first; +infinity where no surface is nearer than the far plane.
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> metres;  ///< (width * height)
  float at(int x, int y) const { return metres[static_cast<size_t>(y) * width + x]; }
};

/// The model geom seen at each pixel, row-major, top row first; -1 where none is (background,
/// or decoration such as ghosts).
struct SegmentationImage {
  int width = 0;
  int height = 0;
  std::vector<int32_t> geom;  ///< (width * height)
  int32_t at(int x, int y) const { return geom[static_cast<size_t>(y) * width + x]; }
};

/// One line of overlay text: a label in the left column and a value in the right one.
struct OverlayLine {
  std::string label;
  std::string value;
};

/// Semi-transparent copies ("ghosts") of some bodies' visible geoms, moved rigidly so that a
/// reference frame F attached to them lands at each pose X_WF. The reference frame is the
/// site `frame_site` when >= 0, else the body `frame_body`. The copies are drawn with one
/// colour (rgba, alpha < 1 for transparency), cast no shadow and are not part of the model.
struct GhostSet {
  std::vector<int> bodies;       ///< body ids whose geoms are copied
  int frame_body = -1;
  int frame_site = -1;
  std::vector<Transform> X_WF;   ///< one ghost per pose of the reference frame in the world
  std::array<float, 4> rgba = {0.25f, 0.85f, 0.35f, 0.35f};
};

class Renderer {
 public:
  /// Largest width and height accepted.
  static constexpr int kMaxSize = 4096;

  /// Creates the OSMesa and MuJoCo rendering contexts for images of width x height pixels.
  /// The model must outlive the renderer. The model's <visual><global offwidth offheight>
  /// do not limit the size: the renderer allocates its own off-screen buffer of exactly
  /// width x height (and keeps the model's multisampling and shadow settings, with the shadow
  /// map capped at 2048). Throws InputError for a size outside 1..kMaxSize, and
  /// std::runtime_error when OSMesa cannot provide a context.
  Renderer(const mjModel* m, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  const mjModel* model() const { return m_; }

  /// Uses this camera for the next renders. Throws InputError for a model camera that does
  /// not exist (listing those that do), a non-finite value or a distance <= 0.
  void SetCamera(const CameraSpec& camera);
  const CameraSpec& camera() const { return camera_; }
  /// SetCamera(jist::FrameModel(m, d, width / height, azimuth, elevation)): frames every
  /// visible geom at state d. Requires mj_kinematics or mj_forward on d.
  void FrameModel(const mjData* d, double azimuth = kDefaultAzimuth,
                  double elevation = kDefaultElevation);

  /// MuJoCo's visualisation options (geom groups shown, frames, contact points...), initially
  /// mjv_defaultOption: groups 0-2 shown (visual geoms are group 2), collision geoms (group 3)
  /// and sites hidden.
  mjvOption& option() { return option_; }

  /// Text drawn in the top-left corner of every following render (labels left, values
  /// right). An empty list removes the overlay.
  void SetOverlay(std::vector<OverlayLine> lines);

  /// Ghost copies drawn in every following render, until replaced or cleared.
  void SetGhosts(std::vector<GhostSet> ghosts);
  void ClearGhosts() { SetGhosts({}); }

  /// Renders the state d. Requires mj_forward (or mj_kinematics) on d. MuJoCo's visualiser
  /// takes a non-const mjData; the state is not changed.
  Image Render(mjData* d);
  /// The same, into an existing image (reuses its buffer, for video frames).
  void Render(mjData* d, Image& out);
  /// Depth of the state d from the current camera (no overlay). The near and far planes are
  /// the model's <visual><map znear zfar> times its extent. Translucent geoms (alpha < 1) are
  /// seen through, as in the colour image, here and in the segmentation.
  void RenderDepth(mjData* d, DepthImage& out);
  /// Which model geom each pixel shows, from the current camera: MuJoCo's segmentation
  /// rendering, without lighting or multisampling, so every pixel is one geom's id colour.
  void RenderSegmentation(mjData* d, SegmentationImage& out);
  /// Both from one drawing of the state (half the cost of the two calls).
  void RenderDepthAndSegmentation(mjData* d, DepthImage& depth, SegmentationImage& segmentation);

  /// Where the last render looked from, to back-project its pixels (the camera MuJoCo drew
  /// with: a model camera's pose at that state, or the orbit camera).
  const ViewGeometry& view() const { return view_; }

  /// Draws only the model geoms of these bodies in the following renders (a mask of what a
  /// scene would show of them with nothing in front); empty: every body.
  void SetBodyFilter(std::vector<int> bodies);

 private:
  void EnsureSceneCapacity();
  void DrawScene(mjData* d, bool segmentation);
  void ReadDepth(DepthImage& out);
  void ReadSegmentation(SegmentationImage& out);
  void FilterGeoms(bool segmentation);
  void AddGhostGeoms(const mjData* d);

  const mjModel* m_;
  int width_, height_;
  std::unique_ptr<OsmesaContext> gl_;  // declared first: destroyed last
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera mjcamera_;
  CameraSpec camera_;
  std::string overlay_left_, overlay_right_;
  std::vector<GhostSet> ghosts_;
  std::vector<bool> body_shown_;  // empty: all
  ViewGeometry view_;
};

}  // namespace jist
