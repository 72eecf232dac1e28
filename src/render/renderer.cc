#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <GL/osmesa.h>

#include "common/check.h"
#include "render/osmesa_context.h"

namespace jist {
namespace {

// Font size of the overlay, by image height (MuJoCo offers 50..300 percent in steps of 50).
int FontScale(int height) {
  if (height <= 500) return mjFONTSCALE_100;
  if (height <= 900) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

std::vector<std::string> CameraNames(const mjModel* m) {
  std::vector<std::string> names;
  for (int i = 0; i < m->ncam; ++i) {
    const char* name = mj_id2name(m, mjOBJ_CAMERA, i);
    names.emplace_back(name ? name : StrCat("#", i));
  }
  return names;
}

// The scene's geoms of model geoms whose body is marked, per ghost pose.
int CountGhostGeoms(const mjModel* m, const std::vector<GhostSet>& ghosts) {
  int count = 0;
  for (const GhostSet& ghost : ghosts) {
    int per_pose = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (std::find(ghost.bodies.begin(), ghost.bodies.end(), m->geom_bodyid[g]) !=
          ghost.bodies.end()) {
        ++per_pose;
      }
    }
    count += per_pose * static_cast<int>(ghost.X_WF.size());
  }
  return count;
}

}  // namespace

Renderer::Renderer(const mjModel* m, int width, int height)
    : m_(m), width_(width), height_(height) {
  JIST_DEMAND(m != nullptr, "null model");
  if (width < 1 || width > kMaxSize || height < 1 || height > kMaxSize) {
    throw InputError(StrCat("image size ", width, "x", height, ": width and height must be in 1..",
                            kMaxSize));
  }
  // Stages: OpenGL context (OSMesa), then MuJoCo's scene and rendering context.
  gl_ = std::make_unique<OsmesaContext>(width, height);

  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m_, &scene_, static_cast<int>(std::max<mjtSize>(1000, 2 * m_->ngeom + 200)));

  // MuJoCo sizes its off-screen buffer from the model's <visual>; a private copy of the model
  // with this renderer's size keeps the model's own settings out of the way.
  mjModel* sized = mj_copyModel(nullptr, m_);
  JIST_DEMAND(sized != nullptr, "mj_copyModel failed");
  sized->vis.global.offwidth = width;
  sized->vis.global.offheight = height;
  sized->vis.quality.shadowsize = std::min(sized->vis.quality.shadowsize, 2048);
  mjr_defaultContext(&context_);
  mjr_makeContext(sized, &context_, FontScale(height));
  mj_deleteModel(sized);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  JIST_DEMAND(context_.currentBuffer == mjFB_OFFSCREEN, "MuJoCo has no off-screen buffer");

  mjv_defaultCamera(&mjcamera_);
  SetCamera(CameraSpec{});
}

Renderer::~Renderer() {
  try {
    gl_->MakeCurrent();
  } catch (...) {
    // Nothing better to do in a destructor; MuJoCo frees its CPU-side memory anyway.
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void Renderer::SetCamera(const CameraSpec& camera) {
  if (!camera.model_camera.empty()) {
    const int id = mj_name2id(m_, mjOBJ_CAMERA, camera.model_camera.c_str());
    if (id < 0) {
      throw InputError(StrCat("camera '", camera.model_camera, "' is not in the model; it has ",
                              m_->ncam == 0 ? "no cameras" : JoinNames(CameraNames(m_))));
    }
    mjcamera_.type = mjCAMERA_FIXED;
    mjcamera_.fixedcamid = id;
    camera_ = camera;
    return;
  }
  if (!camera.lookat.allFinite()) {
    throw InputError(StrCat("camera lookat (", camera.lookat.transpose(), ") must be finite"));
  }
  if (!std::isfinite(camera.distance) || camera.distance <= 0) {
    throw InputError(StrCat("camera distance ", camera.distance, " must be finite and > 0"));
  }
  if (!std::isfinite(camera.azimuth) || !std::isfinite(camera.elevation)) {
    throw InputError(StrCat("camera azimuth ", camera.azimuth, " and elevation ",
                            camera.elevation, " must be finite (degrees)"));
  }
  mjcamera_.type = mjCAMERA_FREE;
  mjcamera_.fixedcamid = -1;
  mjcamera_.trackbodyid = -1;
  for (int i = 0; i < 3; ++i) mjcamera_.lookat[i] = camera.lookat[i];
  mjcamera_.distance = camera.distance;
  mjcamera_.azimuth = camera.azimuth;
  mjcamera_.elevation = camera.elevation;
  camera_ = camera;
}

void Renderer::FrameModel(const mjData* d, double azimuth, double elevation) {
  SetCamera(jist::FrameModel(m_, d, static_cast<double>(width_) / height_, azimuth, elevation));
}

void Renderer::SetOverlay(std::vector<OverlayLine> lines) {
  overlay_left_.clear();
  overlay_right_.clear();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) {
      overlay_left_ += '\n';
      overlay_right_ += '\n';
    }
    overlay_left_ += lines[i].label;
    overlay_right_ += lines[i].value;
  }
}

void Renderer::SetGhosts(std::vector<GhostSet> ghosts) {
  for (const GhostSet& ghost : ghosts) {
    for (int body : ghost.bodies) {
      JIST_DEMAND(body >= 0 && body < m_->nbody, "ghost body id ", body, " of ", m_->nbody);
    }
    JIST_DEMAND(ghost.frame_site < m_->nsite && ghost.frame_body < m_->nbody &&
                    (ghost.frame_site >= 0 || ghost.frame_body >= 0),
                "ghost reference frame: site ", ghost.frame_site, ", body ", ghost.frame_body);
    for (const Transform& X : ghost.X_WF) {
      if (!X.matrix().allFinite()) throw InputError("ghost pose is not finite");
    }
  }
  ghosts_ = std::move(ghosts);
  EnsureSceneCapacity();
}

void Renderer::EnsureSceneCapacity() {
  const int needed = 2 * m_->ngeom + 200 + CountGhostGeoms(m_, ghosts_);
  if (needed <= scene_.maxgeom) return;
  mjv_freeScene(&scene_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(m_, &scene_, needed);
}

void Renderer::AddGhostGeoms(const mjData* d) {
  // Copies of the geoms MuJoCo put in the scene (so only visible ones), moved rigidly.
  const int model_geoms = scene_.ngeom;
  const float* head = scene_.camera[0].pos;
  for (const GhostSet& ghost : ghosts_) {
    std::vector<bool> marked(m_->nbody, false);
    for (int body : ghost.bodies) marked[body] = true;
    const Transform X_WF_now =
        ghost.frame_site >= 0
            ? TransformFromPosMat(d->site_xpos + 3 * ghost.frame_site,
                                  d->site_xmat + 9 * ghost.frame_site)
            : TransformFromPosMat(d->xpos + 3 * ghost.frame_body, d->xmat + 9 * ghost.frame_body);
    for (const Transform& X_WF : ghost.X_WF) {
      const Transform X_move = X_WF * X_WF_now.inverse();  // world to world
      for (int i = 0; i < model_geoms; ++i) {
        const mjvGeom& source = scene_.geoms[i];
        if (source.objtype != mjOBJ_GEOM || !marked[m_->geom_bodyid[source.objid]]) continue;
        if (scene_.ngeom >= scene_.maxgeom) return;
        mjvGeom& copy = scene_.geoms[scene_.ngeom++];
        copy = source;
        const Vec3 p = X_move * Vec3(source.pos[0], source.pos[1], source.pos[2]);
        Eigen::Matrix3d R;
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) R(r, c) = source.mat[3 * r + c];
        }
        R = X_move.linear() * R;
        for (int r = 0; r < 3; ++r) {
          copy.pos[r] = static_cast<float>(p[r]);
          for (int c = 0; c < 3; ++c) copy.mat[3 * r + c] = static_cast<float>(R(r, c));
        }
        for (int c = 0; c < 4; ++c) copy.rgba[c] = ghost.rgba[c];
        copy.objtype = mjOBJ_UNKNOWN;
        copy.objid = -1;
        copy.segid = -1;
        copy.category = mjCAT_DECOR;
        copy.texid = -1;
        copy.emission = 0.25f;
        copy.reflectance = 0;
        copy.label[0] = '\0';
        copy.transparent = ghost.rgba[3] < 1.0f;
        copy.camdist = std::sqrt((copy.pos[0] - head[0]) * (copy.pos[0] - head[0]) +
                                 (copy.pos[1] - head[1]) * (copy.pos[1] - head[1]) +
                                 (copy.pos[2] - head[2]) * (copy.pos[2] - head[2]));
      }
    }
  }
}

Image Renderer::Render(mjData* d) {
  Image image;
  Render(d, image);
  return image;
}

void Renderer::SetBodyFilter(std::vector<int> bodies) {
  body_shown_.clear();
  if (bodies.empty()) return;
  body_shown_.assign(m_->nbody, false);
  for (int b : bodies) {
    JIST_DEMAND(b >= 0 && b < m_->nbody, "body id ", b, " out of range");
    body_shown_[b] = true;
  }
}

void Renderer::FilterGeoms(bool segmentation) {
  if (body_shown_.empty() && !segmentation) return;
  int kept = 0;
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (!body_shown_.empty() &&
        !(g.objtype == mjOBJ_GEOM && body_shown_[m_->geom_bodyid[g.objid]])) {
      continue;
    }
    // MuJoCo draws translucent geoms without writing depth; segmentation would draw them
    // opaque, hiding what the colour image shows through them.
    if (segmentation && g.rgba[3] < 1) continue;
    scene_.geoms[kept++] = g;
  }
  scene_.ngeom = kept;
}

void Renderer::DrawScene(mjData* d, bool segmentation) {
  gl_->MakeCurrent();
  mjv_updateScene(m_, d, &option_, nullptr, &mjcamera_, mjCAT_ALL, &scene_);
  FilterGeoms(segmentation);
  if (!segmentation) AddGhostGeoms(d);  // translucent decoration: seen through, as above
  scene_.flags[mjRND_SEGMENT] = segmentation;
  scene_.flags[mjRND_IDCOLOR] = segmentation;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;
  // The camera as drawn: the mean of the two eyes (they coincide without stereo), the
  // horizontal extent set from the viewport's aspect as mjr_render sets it.
  mjvGLCamera c = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  view_.width = width_;
  view_.height = height_;
  view_.position = Vec3(c.pos[0], c.pos[1], c.pos[2]);
  view_.forward = Vec3(c.forward[0], c.forward[1], c.forward[2]).normalized();
  view_.up = Vec3(c.up[0], c.up[1], c.up[2]).normalized();
  view_.right = view_.forward.cross(view_.up).normalized();
  const double half_width = 0.5 * (c.frustum_top - c.frustum_bottom) * width_ / height_;
  view_.left = c.frustum_center - half_width;
  view_.right_edge = c.frustum_center + half_width;
  view_.bottom = c.frustum_bottom;
  view_.top = c.frustum_top;
  view_.near = c.frustum_near;
  view_.orthographic = c.orthographic != 0;
}

void Renderer::Render(mjData* d, Image& out) {
  // Stages: bind the context, build the abstract scene, draw it, draw the overlay, read back.
  DrawScene(d, false);
  const mjrRect viewport = {0, 0, width_, height_};
  if (!overlay_left_.empty() || !overlay_right_.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay_left_.c_str(),
                overlay_right_.c_str(), &context_);
  }
  out.width = width_;
  out.height = height_;
  out.rgb.resize(3 * static_cast<size_t>(width_) * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);  // rows of 3 * width bytes, no padding
  mjr_readPixels(out.rgb.data(), nullptr, viewport, &context_);
  FlipRows(out);
}

void Renderer::RenderDepth(mjData* d, DepthImage& out) {
  // Drawn as RenderSegmentation draws, so each pixel's depth is that of the geom segmentation
  // names there, edges included.
  DrawScene(d, true);
  ReadDepth(out);
}

void Renderer::RenderSegmentation(mjData* d, SegmentationImage& out) {
  // Multisampling would blend the id colours of neighbouring geoms at their edges.
  DrawScene(d, true);
  ReadSegmentation(out);
}

void Renderer::RenderDepthAndSegmentation(mjData* d, DepthImage& depth,
                                          SegmentationImage& segmentation) {
  DrawScene(d, true);
  ReadDepth(depth);
  ReadSegmentation(segmentation);
}

void Renderer::ReadDepth(DepthImage& out) {
  const mjrRect viewport = {0, 0, width_, height_};
  const size_t n = static_cast<size_t>(width_) * height_;
  std::vector<float> buffer(n);
  context_.readDepthMap = mjDEPTH_ZERONEAR;
  mjr_readPixels(nullptr, buffer.data(), viewport, &context_);
  // The depth buffer holds the projection's non-linear z in [0, 1] (0 at the near plane);
  // undone here for a perspective or an orthographic camera.
  const double extent = m_->stat.extent;
  const double near = m_->vis.map.znear * extent;
  const double far = m_->vis.map.zfar * extent;
  const bool orthographic = scene_.camera[0].orthographic != 0;
  out.width = width_;
  out.height = height_;
  out.metres.resize(n);
  for (int y = 0; y < height_; ++y) {
    const float* row = &buffer[static_cast<size_t>(height_ - 1 - y) * width_];  // bottom-up
    float* dst = &out.metres[static_cast<size_t>(y) * width_];
    for (int x = 0; x < width_; ++x) {
      const double z = row[x];
      if (z >= 1.0) {
        dst[x] = std::numeric_limits<float>::infinity();
      } else if (orthographic) {
        dst[x] = static_cast<float>(near + z * (far - near));
      } else {
        dst[x] = static_cast<float>(near * far / (far - z * (far - near)));
      }
    }
  }
}

void Renderer::ReadSegmentation(SegmentationImage& out) {
  const mjrRect viewport = {0, 0, width_, height_};
  const size_t n = static_cast<size_t>(width_) * height_;
  std::vector<uint8_t> rgb(3 * n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context_);
  // Colour k + 1 is the scene geom whose segid is k; 0 is the background.
  // (A body filter leaves segids above the remaining geom count.)
  int max_segid = 0;
  for (int i = 0; i < scene_.ngeom; ++i) max_segid = std::max(max_segid, scene_.geoms[i].segid);
  std::vector<int32_t> geom_of(static_cast<size_t>(max_segid) + 2, -1);
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (g.segid >= 0 && g.objtype == mjOBJ_GEOM) {
      geom_of[static_cast<size_t>(g.segid) + 1] = g.objid;
    }
  }
  out.width = width_;
  out.height = height_;
  out.geom.resize(n);
  for (int y = 0; y < height_; ++y) {
    const uint8_t* row = &rgb[3 * static_cast<size_t>(height_ - 1 - y) * width_];
    int32_t* dst = &out.geom[static_cast<size_t>(y) * width_];
    for (int x = 0; x < width_; ++x) {
      const uint32_t id = row[3 * x] | (row[3 * x + 1] << 8) | (row[3 * x + 2] << 16);
      dst[x] = id < geom_of.size() ? geom_of[id] : -1;
    }
  }
}

}  // namespace jist
