#include "testbed/image_check.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "model/mujoco_load.h"
#include "render/image.h"
#include "scene/scene_spec.h"
#include "testbed/json_number.h"
#include "testbed/replay.h"

namespace jist {

// One camera image: what the check measures on, and what a contact sheet shows.
struct ImageChecker::Capture {
  std::string camera;
  std::string moment;
  std::vector<double> qpos;  // the state, to render its RGB for a contact sheet
  std::vector<double> mocap_pos, mocap_quat;
  DepthImage depth;
  SegmentationImage segmentation;
  ViewGeometry view;
};

namespace {

enum Role { kStatic = 0, kTarget, kGripper, kRobot, kClutter };

using json = nlohmann::json;
using Capture = ImageChecker::Capture;

// A contact sheet's images are shrunk by this factor: a run has a dozen of them.
constexpr int kSheetScale = 2;

std::string Cm(double m) { return StrCat(Fixed(100 * m, 1), " cm"); }
std::string Mm(double m) { return StrCat(Fixed(1000 * m, 1), " mm"); }
std::string Deg(double rad) { return StrCat(Fixed(rad * 180 / M_PI, 1), " deg"); }

// The world points of the pixels showing geoms of `role` (clutter: of object `object`).
struct Cloud {
  std::vector<Vec3> points;
  std::vector<int> pixels;  // index y * width + x, as points
  int size() const { return static_cast<int>(points.size()); }
  Vec3 Centroid() const {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& p : points) sum += p;
    return points.empty() ? Vec3::Constant(kNotMeasured) : Vec3(sum / points.size());
  }
  double Top() const {
    double top = kNotMeasured;
    for (const Vec3& p : points) top = std::isnan(top) ? p.z() : std::max(top, p.z());
    return top;
  }
};

Cloud CloudOf(const Capture& c, const std::vector<int>& role, int wanted) {
  Cloud cloud;
  const int w = c.segmentation.width;
  for (int y = 0; y < c.segmentation.height; ++y) {
    for (int x = 0; x < w; ++x) {
      const int g = c.segmentation.at(x, y);
      if (g < 0 || role[g] != wanted) continue;
      const float z = c.depth.at(x, y);
      if (!std::isfinite(z)) continue;
      cloud.points.push_back(c.view.BackProject(x, y, z));
      cloud.pixels.push_back(y * w + x);
    }
  }
  return cloud;
}

double NearestDistance(const std::vector<Vec3>& a, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& q : a) best = std::min(best, (q - p).squaredNorm());
  return std::sqrt(best);
}

// Nearest distance between two clouds, on a stride of each (pixels of one surface lie a
// fraction of a millimetre apart; the stride keeps this a few milliseconds).
double NearestDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const size_t stride_a = std::max<size_t>(1, a.size() / 400);
  const size_t stride_b = std::max<size_t>(1, b.size() / 400);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.size(); i += stride_a) {
    for (size_t j = 0; j < b.size(); j += stride_b) {
      best = std::min(best, (a[i] - b[j]).squaredNorm());
    }
  }
  return std::sqrt(best);
}

// The target's lowest and highest visible heights in one image (2nd and 98th percentiles,
// against stray silhouette pixels), and whether each is the object's own edge: where the
// pixels at that height border, below them (above, for the top), something nearer, the edge
// seen may be the edge of whatever hides the rest of it (clutter in front at the start, the
// fingers over it in the hand). Below is the image direction of the world's -z; a finger
// beside the bottom hides nothing of it.
struct Extremes {
  double low = kNotMeasured, high = kNotMeasured;
  bool low_free = false, high_free = false;
};

Extremes ExtremesOf(const Capture& c, const Cloud& cloud, const std::vector<int>& role) {
  constexpr double kBand = 0.01;         // m: the points at an extreme height
  constexpr double kNearer = 0.01;       // m: a neighbour this much nearer hides the object
  constexpr double kHiddenShare = 0.15;  // of an extreme's edge pixels, at most
  constexpr int kReach = 2;              // pixels
  Extremes e;
  if (cloud.size() == 0) return e;
  std::vector<double> z;
  z.reserve(cloud.size());
  for (const Vec3& p : cloud.points) z.push_back(p.z());
  const auto quantile = [&](double q) {
    std::vector<double> v = z;
    const size_t k = static_cast<size_t>(q * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
  };
  e.low = quantile(0.02);
  e.high = quantile(0.98);
  const int w = c.segmentation.width, h = c.segmentation.height;
  // World down in the image (x right, y down); any direction for a camera looking straight
  // down, where neither extreme is an image edge.
  Vec3 down(-c.view.right.z(), c.view.up.z(), 0);
  const bool level = down.norm() > 0.2;
  down.normalize();
  const auto is_target = [&](int x, int y) {
    const int g = c.segmentation.at(x, y);
    return g >= 0 && role[g] == kTarget;
  };
  int edge[2] = {0, 0}, hidden[2] = {0, 0};
  for (int i = 0; i < cloud.size(); ++i) {
    const double pz = cloud.points[i].z();
    const int side = pz <= e.low + kBand ? 0 : pz >= e.high - kBand ? 1 : -1;
    if (side < 0) continue;
    const int x = cloud.pixels[i] % w, y = cloud.pixels[i] / w;
    const float depth = c.depth.at(x, y);
    bool on_edge = false, nearer = false;
    for (int dy = -kReach; dy <= kReach; ++dy) {
      for (int dx = -kReach; dx <= kReach; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) {
          on_edge = nearer = true;  // cut by the image border
          continue;
        }
        if (is_target(nx, ny)) continue;
        const double toward = (side == 0 ? 1 : -1) * (dx * down.x() + dy * down.y());
        if (level && toward < 0.5 * std::hypot(dx, dy)) continue;
        on_edge = true;
        if (c.depth.at(nx, ny) < depth - kNearer) nearer = true;
      }
    }
    if (on_edge) ++edge[side], hidden[side] += nearer;
  }
  e.low_free = edge[0] > 0 && hidden[0] <= kHiddenShare * edge[0];
  e.high_free = edge[1] > 0 && hidden[1] <= kHiddenShare * edge[1];
  return e;
}

const Capture* Find(const std::vector<Capture>& captures, const std::string& camera,
                    const std::string& moment) {
  for (const Capture& c : captures) {
    if (c.camera == camera && c.moment == moment) return &c;
  }
  return nullptr;
}

// The horizontal offset of the observed points from the expected ones within a band of
// heights, when both have enough points there.
bool BandOffset(const Cloud& observed, const Cloud& expected, double z_low, double z_high,
                int min_points, Vec3& offset, double& z_mean) {
  Vec3 so = Vec3::Zero(), se = Vec3::Zero();
  int no = 0, ne = 0;
  for (const Vec3& p : observed.points) {
    if (p.z() >= z_low && p.z() < z_high) so += p, ++no;
  }
  for (const Vec3& p : expected.points) {
    if (p.z() >= z_low && p.z() < z_high) se += p, ++ne;
  }
  if (no < min_points || ne < min_points) return false;
  offset = so / no - se / ne;
  z_mean = se.z() / ne;
  return true;
}

void Keep(const mjModel* m, const mjData* d, Capture& c) {
  c.qpos.assign(d->qpos, d->qpos + m->nq);
  c.mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  c.mocap_quat.assign(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
}

std::string Names(const std::vector<std::string>& names) {
  return names.empty() ? "none" : JoinNames(names);
}

}  // namespace

ImageCheckSettings ImageCheckSettingsFor(const ExecutionSettings& execution) {
  ImageCheckSettings s;
  s.min_lift_fraction = execution.min_lift_fraction;
  s.max_slip = execution.max_slip;
  s.place_position_tolerance = execution.place_position_tolerance;
  s.place_rotation_tolerance = execution.place_rotation_tolerance;
  return s;
}

const char* ImageVerdictName(ImageVerdict verdict) {
  switch (verdict) {
    case ImageVerdict::kSuccess: return "success";
    case ImageVerdict::kFailure: return "failure";
    case ImageVerdict::kNotVisible: return "not_visible";
  }
  return "?";
}

std::string ImageCheck::Summary() const {
  if (!checked) return "not checked";
  return StrCat(ImageVerdictName(verdict), " (", agrees ? "agrees" : "disagrees",
                " with the physics verdict): ", reason);
}

json ImageCheckJson(const ImageCheck& c) {
  json cameras = json::array();
  for (const CameraEvidence& e : c.cameras) {
    const Vec3& p = e.centroid;
    const json centroid = e.target_pixels > 0
                              ? json{JsonNumber(p.x()), JsonNumber(p.y()), JsonNumber(p.z())}
                              : json(nullptr);
    cameras.push_back({{"camera", e.camera},
                       {"moment", e.moment},
                       {"target_pixels", e.target_pixels},
                       {"centroid", centroid},
                       {"top", JsonNumber(e.top)}});
  }
  json clutter = json::array();
  for (const ClutterSeen& s : c.clutter) {
    clutter.push_back({{"name", s.name},
                       {"visible", s.visible},
                       {"iou", JsonNumber(s.iou)},
                       {"moved", s.moved}});
  }
  json doc = {{"checked", c.checked},
              {"verdict", ImageVerdictName(c.verdict)},
              {"success", c.verdict == ImageVerdict::kSuccess},
              {"physics_success", c.physics_success},
              {"agrees", c.agrees},
              {"reason", c.reason},
              {"summary", c.Summary()}};
  if (c.task == Task::kPick) {
    doc["wrist_pixels"] = c.wrist_pixels;
    doc["hand_distance"] = JsonNumber(c.hand_distance);
    doc["hand_shift"] = JsonNumber(c.hand_shift);
    doc["rise"] = JsonNumber(c.rise);
    doc["rise_wrist"] = JsonNumber(c.rise_wrist);
    doc["rise_scene"] = JsonNumber(c.rise_scene);
    doc["rise_views"] = c.rise_views;
  } else {
    doc["position_error"] = JsonNumber(c.position_error);
    doc["tilt"] = JsonNumber(c.tilt);
    doc["gripper_distance"] = JsonNumber(c.gripper_distance);
    doc["overlap"] = JsonNumber(c.overlap);
    doc["place_views"] = c.place_views;
  }
  doc["cameras"] = cameras;
  doc["clutter"] = clutter;
  return doc;
}

ImageChecker::ImageChecker(const ManipulationProblem& problem, int goal_index,
                           ImageCheckSettings settings)
    : problem_(problem), settings_(settings) {
  if (goal_index < 0 || goal_index >= static_cast<int>(problem.goals.size())) {
    throw InputError(StrCat("image check: goal index ", goal_index,
                            " out of range (the problem has ", problem.goals.size(), " goals)"));
  }
  if (settings.width < 16 || settings.width > Renderer::kMaxSize || settings.height < 16 ||
      settings.height > Renderer::kMaxSize) {
    throw InputError(StrCat("image check: image size ", settings.width, "x", settings.height,
                            ": width and height must be in 16..", Renderer::kMaxSize));
  }
  X_WO_goal_ = problem.goals[goal_index].X_WO_final;
  check_.task = problem.task;
  const mjModel* m = problem.robot->mj();
  for (const SceneView& view : SceneViews(problem.scene.spec)) {
    if (mj_name2id(m, mjOBJ_CAMERA, view.name.c_str()) >= 0) views_.push_back(view.name);
  }
  role_.assign(m->ngeom, kStatic);
  clutter_of_.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const std::string role = ReplayBodyRole(problem, body);
    if (role == "robot") {
      role_[g] = problem.robot->BodyIsGripper(body) ? kGripper : kRobot;
    } else if (role == "target") {
      role_[g] = kTarget;
    } else if (role == "object") {
      role_[g] = kClutter;
      const char* name = mj_id2name(m, mjOBJ_BODY, body);
      for (size_t i = 1; i < problem.scene.objects.size(); ++i) {
        if (problem.scene.objects[i].name == name) clutter_of_[g] = static_cast<int>(i);
      }
    }
  }
}

ImageChecker::~ImageChecker() = default;

void ImageChecker::CaptureAll(const mjModel* m, mjData* d, const char* moment, bool views,
                              bool wrist) {
  // The problem's model, not the execution's copy: a contact sheet is drawn after the
  // execution (and its copy) ended. The two have the same bodies, geoms and cameras.
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(problem_.robot->mj(), settings_.width,
                                           settings_.height);
  }
  std::vector<std::string> cameras;
  if (views) cameras = views_;
  if (wrist && mj_name2id(m, mjOBJ_CAMERA, "wrist") >= 0) cameras.push_back("wrist");
  for (const std::string& camera : cameras) {
    Take(m, d, camera, moment);
  }
}

void ImageChecker::Take(const mjModel* m, mjData* d, const std::string& camera,
                        const std::string& moment) {
  Capture c;
  c.camera = camera;
  c.moment = moment;
  renderer_->SetCamera(CameraSpec{.model_camera = camera});
  renderer_->RenderDepthAndSegmentation(d, c.depth, c.segmentation);
  c.view = renderer_->view();
  Keep(m, d, c);
  captures_.push_back(std::move(c));
}

void ImageChecker::OnKeyFrame(const char* name, const mjModel* m, mjData* d) {
  const std::string key = name;
  if (key == "start") CaptureAll(m, d, "start", true, false);
  if (key == "grasp" || key == "lift") CaptureAll(m, d, name, false, true);
}

void ImageChecker::OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) {
  check_.physics_success = report.success;
  min_rise_ = settings_.min_lift_fraction * report.lift_height;
  mj_forward(m, d);
  CaptureAll(m, d, "end", true, true);
  if (problem_.task == Task::kPick) {
    JudgePick(d);
  } else {
    JudgePlace(m, d);
  }
  JudgeClutter();
  for (const Capture& c : captures_) {
    const Cloud target = CloudOf(c, role_, kTarget);
    check_.cameras.push_back(
        {c.camera, c.moment, target.size(), target.Centroid(), target.Top()});
  }
  check_.checked = true;
  check_.agrees = check_.verdict != ImageVerdict::kNotVisible &&
                  (check_.verdict == ImageVerdict::kSuccess) == check_.physics_success;
}

void ImageChecker::JudgePick(mjData* d) {
  const ImageCheckSettings& s = settings_;
  ImageCheck& c = check_;
  // In the hand: the wrist camera sees the target near the TCP after the hold.
  const Capture* wrist = Find(captures_, "wrist", "end");
  const Capture* wrist_grasp = Find(captures_, "wrist", "grasp");
  const Capture* wrist_lift = Find(captures_, "wrist", "lift");
  const int tcp = problem_.robot->tcp_site();
  const Vec3 p_tcp(d->site_xpos[3 * tcp], d->site_xpos[3 * tcp + 1], d->site_xpos[3 * tcp + 2]);
  bool in_hand = false;
  Cloud held, grasped;
  if (wrist != nullptr) held = CloudOf(*wrist, role_, kTarget);
  if (wrist_grasp != nullptr) grasped = CloudOf(*wrist_grasp, role_, kTarget);
  c.wrist_pixels = held.size();
  if (held.size() >= s.min_pixels) {
    c.hand_distance = NearestDistance(held.points, p_tcp);
    in_hand = c.hand_distance <= s.hand_distance;
  }
  // The rise seen by the wrist camera, from the grasp to the end of the hold: a held object
  // shows it the same side both times, so the centroids of its points compare like with like.
  if (held.size() >= s.min_pixels && grasped.size() >= s.min_pixels) {
    c.rise_wrist = held.Centroid().z() - grasped.Centroid().z();
  }
  // Stays in the hand: during the hold, the target's centroid in the wrist camera's frame
  // (which moves with the hand) stays put.
  const Cloud lifted = wrist_lift != nullptr ? CloudOf(*wrist_lift, role_, kTarget) : Cloud{};
  if (held.size() >= s.min_pixels && lifted.size() >= s.min_pixels) {
    const auto in_camera = [](const ViewGeometry& v, const Vec3& p) {
      const Vec3 r = p - v.position;
      return Vec3(r.dot(v.right), r.dot(v.up), r.dot(v.forward));
    };
    c.hand_shift = (in_camera(wrist->view, held.Centroid()) -
                    in_camera(wrist_lift->view, lifted.Centroid()))
                       .norm();
  }
  const bool stayed = !(c.hand_shift > s.max_slip);  // not measured: nothing seen against it
  // The rise seen by the scene views, from before the arm moved to the end of the hold: of
  // the target's lowest and highest visible points, each where both images show the object's
  // own edge there (a centroid would sink as the fingers cover the top of a held object).
  double weighted = 0, weights = 0;
  std::vector<std::string> seen_end;
  for (const std::string& view : views_) {
    const Capture* before = Find(captures_, view, "start");
    const Capture* after = Find(captures_, view, "end");
    if (before == nullptr || after == nullptr) continue;
    const Cloud a = CloudOf(*before, role_, kTarget), b = CloudOf(*after, role_, kTarget);
    if (b.size() >= s.min_pixels) seen_end.push_back(view);
    if (a.size() < s.min_pixels || b.size() < s.min_pixels) continue;
    const Extremes ea = ExtremesOf(*before, a, role_), eb = ExtremesOf(*after, b, role_);
    double sum = 0;
    int pairs = 0;
    if (ea.low_free && eb.low_free) sum += eb.low - ea.low, ++pairs;
    if (ea.high_free && eb.high_free) sum += eb.high - ea.high, ++pairs;
    if (pairs == 0) continue;
    const double w = std::min(a.size(), b.size());
    weighted += w * sum / pairs;
    weights += w;
    ++c.rise_views;
  }
  if (weights > 0) c.rise_scene = weighted / weights;
  const bool from_wrist = std::isfinite(c.rise_wrist);
  c.rise = from_wrist ? c.rise_wrist : c.rise_scene;
  const std::string by =
      from_wrist ? "the wrist camera sees" : StrCat(c.rise_views, " scene views see");
  if (std::isfinite(c.rise)) {
    if (in_hand && c.rise >= min_rise_ && stayed) {
      c.verdict = ImageVerdict::kSuccess;
      c.reason = StrCat("the wrist camera sees the target ", Cm(c.hand_distance),
                        " from the TCP, and ", by, " it rise ", Cm(c.rise),
                        std::isfinite(c.hand_shift)
                            ? StrCat("; it moved ", Mm(c.hand_shift), " in the hand while held")
                            : std::string());
    } else if (in_hand && c.rise >= min_rise_) {
      c.verdict = ImageVerdict::kFailure;
      c.reason = StrCat("the wrist camera sees the target move ", Mm(c.hand_shift),
                        " in the hand while held (at most ", Mm(s.max_slip), ")");
    } else {
      c.verdict = ImageVerdict::kFailure;
      c.reason = in_hand ? StrCat("the target is in the hand but ", by, " it rise only ",
                                  Cm(c.rise), " (needs ", Cm(min_rise_), ")")
                 : c.wrist_pixels >= s.min_pixels
                     ? StrCat("the wrist camera sees the target ", Cm(c.hand_distance),
                              " from the TCP: not in the hand (", by, " it rise ",
                              Cm(c.rise), ")")
                     : StrCat("the wrist camera does not see the target: not in the hand (",
                              by, " it rise ", Cm(c.rise), ")");
    }
  } else if (!in_hand && c.wrist_pixels >= s.min_pixels) {
    c.verdict = ImageVerdict::kFailure;
    c.reason = StrCat("the wrist camera sees the target ", Cm(c.hand_distance),
                      " from the TCP: not in the hand");
  } else if (!in_hand && !seen_end.empty()) {
    c.verdict = ImageVerdict::kFailure;
    c.reason = StrCat("the wrist camera does not see the target; ", Names(seen_end),
                      " see it elsewhere");
  } else {
    c.verdict = ImageVerdict::kNotVisible;
    c.reason = in_hand ? StrCat("the target is in the hand, but neither the wrist camera at the "
                                "grasp nor a scene view before the arm moved shows where it "
                                "stood (scene views: ", Names(views_), ")")
                       : "no camera sees the target after the hold";
  }
}

void ImageChecker::JudgePlace(const mjModel* m, mjData* d) {
  const ImageCheckSettings& s = settings_;
  ImageCheck& c = check_;
  // The expected images: the target alone at the placement, from each camera.
  const int body = mj_name2id(m, mjOBJ_BODY, "target");
  JIST_DEMAND(body >= 0 && m->body_jntnum[body] == 1 &&
                  m->jnt_type[m->body_jntadr[body]] == mjJNT_FREE,
              "the target is a free body");
  MjDataPtr expected(mj_makeData(m));
  mju_copy(expected->qpos, d->qpos, m->nq);
  double* q = expected->qpos + m->jnt_qposadr[m->body_jntadr[body]];
  const Vec3& p = X_WO_goal_.translation();
  const Quat quat(X_WO_goal_.linear());
  const double pose[7] = {p.x(), p.y(), p.z(), quat.w(), quat.x(), quat.y(), quat.z()};
  mju_copy(q, pose, 7);
  mj_kinematics(m, expected.get());
  mj_comPos(m, expected.get());
  mj_camlight(m, expected.get());
  renderer_->SetBodyFilter({body});
  std::vector<std::string> cameras = views_;
  cameras.push_back("wrist");
  const size_t first_expected = captures_.size();
  for (const std::string& camera : cameras) {
    if (Find(captures_, camera, "end") == nullptr) continue;
    Take(m, expected.get(), camera, "expected");
  }
  renderer_->SetBodyFilter({});
  // Compare, per camera: the observed target against the expected one where nothing the real
  // image shows is in front of it.
  Vec3 offset_sum = Vec3::Zero(), low_sum = Vec3::Zero(), high_sum = Vec3::Zero();
  double weights = 0, band_weights = 0, band_height = 0, iou_sum = 0;
  std::vector<Vec3> target_points, gripper_points;
  std::vector<std::string> hidden, missing;
  for (size_t k = first_expected; k < captures_.size(); ++k) {
    Capture& e = captures_[k];
    const Capture& o = *Find(captures_, e.camera, "end");
    const Cloud observed = CloudOf(o, role_, kTarget);
    const Cloud gripper = CloudOf(o, role_, kGripper);
    target_points.insert(target_points.end(), observed.points.begin(), observed.points.end());
    gripper_points.insert(gripper_points.end(), gripper.points.begin(), gripper.points.end());
    // Hide the expected pixels the real image covers with something nearer.
    for (size_t i = 0; i < e.segmentation.geom.size(); ++i) {
      if (e.segmentation.geom[i] < 0) continue;
      if (o.depth.metres[i] < e.depth.metres[i] - s.occlusion_tolerance &&
          !(o.segmentation.geom[i] >= 0 && role_[o.segmentation.geom[i]] == kTarget)) {
        e.segmentation.geom[i] = -1;
        e.depth.metres[i] = std::numeric_limits<float>::infinity();
      }
    }
    const Cloud wanted = CloudOf(e, role_, kTarget);
    if (wanted.size() < s.min_pixels) {
      if (observed.size() < s.min_pixels) hidden.push_back(e.camera);
      continue;
    }
    if (observed.size() < s.min_pixels) {
      missing.push_back(e.camera);
      continue;
    }
    // Pixel overlap of the two masks.
    std::vector<uint8_t> mask(e.segmentation.geom.size(), 0);
    for (int i : observed.pixels) mask[i] |= 1;
    for (int i : wanted.pixels) mask[i] |= 2;
    int both = 0, any = 0;
    for (uint8_t v : mask) both += v == 3, any += v != 0;
    const double w = std::min(observed.size(), wanted.size());
    offset_sum += w * (observed.Centroid() - wanted.Centroid());
    iou_sum += w * both / std::max(1, any);
    weights += w;
    ++c.place_views;
    // Tilt: the upper half's horizontal offset against the lower half's.
    double z0 = std::numeric_limits<double>::infinity(), z1 = -z0;
    for (const Vec3& q : wanted.points) z0 = std::min(z0, q.z()), z1 = std::max(z1, q.z());
    const double mid = 0.5 * (z0 + z1);
    Vec3 low, high;
    double z_low, z_high;
    if (BandOffset(observed, wanted, -1e9, mid, s.min_pixels, low, z_low) &&
        BandOffset(observed, wanted, mid, 1e9, s.min_pixels, high, z_high)) {
      low_sum += w * low;
      high_sum += w * high;
      band_height += w * (z_high - z_low);
      band_weights += w;
    }
  }
  if (!target_points.empty() && !gripper_points.empty()) {
    c.gripper_distance = NearestDistance(target_points, gripper_points);
  }
  const bool apart = target_points.empty() || gripper_points.empty() ||
                     c.gripper_distance >= s.gripper_clearance;
  if (weights > 0) {
    c.position_error = (offset_sum / weights).norm();
    c.overlap = iou_sum / weights;
  }
  if (band_weights > 0) {
    Vec3 lean = (high_sum - low_sum) / band_weights;
    lean.z() = 0;
    c.tilt = std::atan2(lean.norm(), band_height / band_weights);
  }
  if (c.place_views == 0) {
    if (!missing.empty()) {
      c.verdict = ImageVerdict::kFailure;
      c.reason = StrCat("the target is not where it should be: ", Names(missing),
                        " would see it at the placement and do not");
    } else {
      c.verdict = ImageVerdict::kNotVisible;
      c.reason = StrCat("no camera sees the placement (hidden from ", Names(hidden), ")");
    }
    return;
  }
  std::vector<std::string> wrong;
  if (c.position_error > s.place_position_tolerance) {
    wrong.push_back(StrCat(Cm(c.position_error), " from the placement"));
  }
  if (std::isfinite(c.tilt) && c.tilt > s.place_rotation_tolerance) {
    wrong.push_back(StrCat("tilted ", Deg(c.tilt)));
  }
  if (!apart) wrong.push_back(StrCat(Mm(c.gripper_distance), " from the gripper"));
  const std::string measured =
      StrCat(Mm(c.position_error), " from the placement, tilt ",
             std::isfinite(c.tilt) ? Deg(c.tilt) : std::string("not measured"), ", ",
             std::isfinite(c.gripper_distance) ? Cm(c.gripper_distance) : std::string("far"),
             " from the gripper (", c.place_views, " cameras)");
  if (wrong.empty()) {
    c.verdict = ImageVerdict::kSuccess;
    c.reason = StrCat("the target is seen at the placement: ", measured);
  } else {
    c.verdict = ImageVerdict::kFailure;
    c.reason = StrCat("the target is seen ", Names(wrong), ": ", measured);
  }
}

void ImageChecker::JudgeClutter() {
  const ImageCheckSettings& s = settings_;
  const auto& objects = problem_.scene.objects;
  for (size_t i = 1; i < objects.size(); ++i) {
    ClutterSeen seen;
    seen.name = objects[i].name;
    for (const std::string& view : views_) {
      const Capture* before = Find(captures_, view, "start");
      const Capture* after = Find(captures_, view, "end");
      if (before == nullptr || after == nullptr) continue;
      // Only pixels where neither image shows the robot or the target: those cover and
      // uncover the clutter as they move.
      int a = 0, b = 0, both = 0, any = 0;
      for (size_t k = 0; k < before->segmentation.geom.size(); ++k) {
        const int ga = before->segmentation.geom[k], gb = after->segmentation.geom[k];
        const auto mover = [&](int g) {
          return g >= 0 && (role_[g] == kTarget || role_[g] == kGripper || role_[g] == kRobot);
        };
        if (mover(ga) || mover(gb)) continue;
        const bool in_a = ga >= 0 && clutter_of_[ga] == static_cast<int>(i);
        const bool in_b = gb >= 0 && clutter_of_[gb] == static_cast<int>(i);
        a += in_a, b += in_b, both += in_a && in_b, any += in_a || in_b;
      }
      if (std::max(a, b) < s.min_pixels) continue;
      seen.visible = true;
      const double iou = static_cast<double>(both) / any;
      seen.iou = std::isnan(seen.iou) ? iou : std::min(seen.iou, iou);
    }
    seen.moved = seen.visible && seen.iou < s.moved_iou;
    check_.clutter.push_back(seen);
  }
}

void ImageChecker::WriteContactSheet(const std::string& path) const {
  if (captures_.empty()) {
    throw InputError(StrCat("contact sheet ", path, ": the image check rendered nothing"));
  }
  const mjModel* m = renderer_->model();
  MjDataPtr d(mj_makeData(m));
  std::vector<Image> tiles;
  for (const Capture& c : captures_) {
    mju_copy(d->qpos, c.qpos.data(), m->nq);
    if (m->nmocap > 0) {
      mju_copy(d->mocap_pos, c.mocap_pos.data(), 3 * m->nmocap);
      mju_copy(d->mocap_quat, c.mocap_quat.data(), 4 * m->nmocap);
    }
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_camlight(m, d.get());
    renderer_->SetCamera(CameraSpec{.model_camera = c.camera});
    renderer_->SetOverlay({{c.camera, c.moment}});
    const int target = mj_name2id(m, mjOBJ_BODY, "target");
    if (c.moment == "expected") renderer_->SetBodyFilter({target});
    tiles.push_back(Downscale(renderer_->Render(d.get()), kSheetScale));
    renderer_->SetBodyFilter({});
    renderer_->SetOverlay({});
    // Depth: near bright, far dark, nothing black, scaled to the depths of the robot and the
    // objects (the floor runs to the horizon and would flatten them).
    float lo = std::numeric_limits<float>::infinity(), hi = 0;
    for (int pass = 0; pass < 2 && !(hi > lo); ++pass) {
      for (size_t i = 0; i < c.depth.metres.size(); ++i) {
        const float z = c.depth.metres[i];
        const int g = c.segmentation.geom[i];
        if (std::isfinite(z) && (pass == 1 || (g >= 0 && role_[g] != kStatic))) {
          lo = std::min(lo, z), hi = std::max(hi, z);
        }
      }
    }
    Image depth(c.depth.width, c.depth.height);
    Image mask(c.depth.width, c.depth.height);
    for (int y = 0; y < c.depth.height; ++y) {
      for (int x = 0; x < c.depth.width; ++x) {
        const float z = c.depth.at(x, y);
        const uint8_t v =
            !std::isfinite(z) ? 0
            : hi > lo ? static_cast<uint8_t>(40 + 215 * std::clamp((hi - z) / (hi - lo), 0.f, 1.f))
                      : 255;
        uint8_t* px = depth.pixel(x, y);
        px[0] = px[1] = px[2] = v;
        static constexpr uint8_t kColours[5][3] = {
            {45, 45, 50}, {230, 40, 40}, {60, 110, 240}, {150, 150, 150}, {235, 200, 40}};
        const int g = c.segmentation.at(x, y);
        uint8_t* mx = mask.pixel(x, y);
        if (g < 0) {
          mx[0] = mx[1] = mx[2] = 0;
        } else {
          const uint8_t* colour = kColours[role_[g]];
          mx[0] = colour[0], mx[1] = colour[1], mx[2] = colour[2];
        }
      }
    }
    tiles.push_back(Downscale(depth, kSheetScale));
    tiles.push_back(Downscale(mask, kSheetScale));
  }
  WritePng(Tile(tiles, 3), path);
}

}  // namespace jist
