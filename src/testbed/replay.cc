#include "testbed/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/check.h"
#include "common/files.h"
#include "model/mujoco_load.h"

namespace jist {

// The page template with the player and three.js in it (generated from replay/ at build time).
extern const std::string_view kReplayTemplate;

namespace {

using nlohmann::json;

constexpr std::string_view kDataMarker = "@JIST_REPLAY_DATA@";

// The geometry with five significant digits (a finger pad's millimetre keeps its precision);
// the JSON writer then prints the shortest form of that value.
double Round(double v) {
  if (!std::isfinite(v) || v == 0) return 0;
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.5g", v);
  const double r = std::strtod(buffer, nullptr);
  return r == 0 ? 0 : r;  // no "-0"
}

// The motion on fixed grids, `per_unit` steps per unit: a tenth of a millimetre, 1e-5 of a unit
// quaternion, a tenth of a millisecond (finer than the physics step, so no two samples share a
// time). Dividing by the step count (not multiplying by the step) lands on the double nearest
// the decimal, which the JSON writer prints in the fewest digits.
double OnGrid(double v, double per_unit) {
  if (!std::isfinite(v)) return 0;
  const double r = std::round(v * per_unit) / per_unit;
  return r == 0 ? 0 : r;
}
constexpr double kPerMetre = 1e4, kPerQuat = 1e5, kPerSecond = 1e4;

json OnGrid(const std::vector<double>& v, double per_unit) {
  json out = json::array();
  for (const double x : v) out.push_back(OnGrid(x, per_unit));
  return out;
}

json Rounded(const double* v, int n) {
  json out = json::array();
  for (int i = 0; i < n; ++i) out.push_back(Round(v[i]));
  return out;
}
json Rounded(const float* v, int n) {
  json out = json::array();
  for (int i = 0; i < n; ++i) out.push_back(Round(v[i]));
  return out;
}

json PoseArray(const Transform& X) {
  double q[4];
  QuatWxyz(X, q);
  const Vec3 p = X.translation();
  const double pose[7] = {p.x(), p.y(), p.z(), q[0], q[1], q[2], q[3]};
  return Rounded(pose, 7);
}

const char* GeomTypeName(int type) {
  switch (type) {
    case mjGEOM_PLANE: return "plane";
    case mjGEOM_SPHERE: return "sphere";
    case mjGEOM_CAPSULE: return "capsule";
    case mjGEOM_ELLIPSOID: return "ellipsoid";
    case mjGEOM_CYLINDER: return "cylinder";
    case mjGEOM_BOX: return "box";
    case mjGEOM_MESH: return "mesh";
    default: return nullptr;  // height fields and SDFs are not drawn
  }
}

// The colour MuJoCo draws a geom with (mjv_updateScene's rule): its material's, unless the
// geom's own rgba differs from the default grey or it has no material.
void GeomColor(const mjModel* m, int g, float rgba[4]) {
  const float* own = m->geom_rgba + 4 * g;
  const int mat = m->geom_matid[g];
  const bool default_grey = own[0] == 0.5f && own[1] == 0.5f && own[2] == 0.5f && own[3] == 1.0f;
  const float* use = (mat >= 0 && default_grey) ? m->mat_rgba + 4 * mat : own;
  std::copy(use, use + 4, rgba);
}

// Shown by MuJoCo's default options (groups 0-2; collision geoms are group 3) and not
// invisible.
bool VisibleGeom(const mjModel* m, int g) {
  const int group = m->geom_group[g];
  if (group < 0 || group > 2) return false;
  if (GeomTypeName(m->geom_type[g]) == nullptr) return false;
  float rgba[4];
  GeomColor(m, g, rgba);
  return rgba[3] > 0;
}

// A plane's 2-D texture, sampled down to a few texels: a checker floor keeps its pattern, and
// the page stays small.
json PlaneTexture(const mjModel* m, int mat) {
  const int tex = m->mat_texid[mat * mjNTEXROLE + mjTEXROLE_RGB];
  if (tex < 0 || m->tex_type[tex] != mjTEXTURE_2D || m->tex_nchannel[tex] < 3) return nullptr;
  const int w = m->tex_width[tex], h = m->tex_height[tex], channels = m->tex_nchannel[tex];
  const int sw = std::min(w, 16), sh = std::min(h, 16);
  const mjtByte* data = m->tex_data + m->tex_adr[tex];
  json rgb = json::array();
  for (int y = 0; y < sh; ++y) {
    for (int x = 0; x < sw; ++x) {
      const int px = (2 * x + 1) * w / (2 * sw), py = (2 * y + 1) * h / (2 * sh);
      const mjtByte* p = data + (static_cast<size_t>(py) * w + px) * channels;
      for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<int>(p[c]));
    }
  }
  return {{"width", sw},
          {"height", sh},
          {"rgb", rgb},
          {"repeat", Rounded(m->mat_texrepeat + 2 * mat, 2)},
          {"uniform", static_cast<bool>(m->mat_texuniform[mat])}};
}

// The skybox's colour straight up and straight down, for the page's sky (black when there is
// no skybox, as MuJoCo clears to black). A skybox is a cube texture of six square faces
// stacked as OpenGL orders them (+x, -x, +y, -y, +z, -z), drawn with its +y face up: the
// mean colours of the third and fourth faces.
json SkyColors(const mjModel* m) {
  for (int t = 0; t < m->ntex; ++t) {
    if (m->tex_type[t] != mjTEXTURE_SKYBOX || m->tex_nchannel[t] < 3) continue;
    const int w = m->tex_width[t], h = m->tex_height[t], channels = m->tex_nchannel[t];
    const mjtByte* data = m->tex_data + m->tex_adr[t];
    auto face_mean = [&](int face) {
      // A skybox given as one square image (the same on every face) has h == w.
      const int first = h >= 6 * w ? face * w : 0, rows = std::min(w, h);
      double sum[3] = {0, 0, 0};
      for (int y = first; y < first + rows; ++y) {
        for (int x = 0; x < w; ++x) {
          const mjtByte* p = data + (static_cast<size_t>(y) * w + x) * channels;
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      const double n = static_cast<double>(rows) * w * 255.0;
      const double mean[3] = {sum[0] / n, sum[1] / n, sum[2] / n};
      return Rounded(mean, 3);
    };
    return json::array({face_mean(2), face_mean(3)});
  }
  return json::array({json::array({0, 0, 0}), json::array({0, 0, 0})});
}

}  // namespace

std::string ReplayBodyRole(const ManipulationProblem& problem, int body) {
  const mjModel* m = problem.robot->mj();
  const int robot_base = mj_name2id(m, mjOBJ_BODY, "robot_base");
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == robot_base) return "robot";
  }
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  if (name != nullptr) {
    const std::string n = name;
    if (n == "target") return "target";
    for (const SceneObject& object : problem.scene.objects) {
      if (object.name == n) return "object";
    }
  }
  return "scene";
}

ReplayRecorder::ReplayRecorder(const ManipulationProblem& problem, const std::vector<VecX>& path,
                               int goal_index, ReplaySettings settings)
    : settings_(std::move(settings)), goal_index_(goal_index) {
  if (!(settings_.fps > 0 && settings_.fps <= 240)) {
    throw InputError(StrCat("replay: fps ", settings_.fps, ": must be in (0, 240]"));
  }
  const RobotModel& robot = *problem.robot;
  const mjModel* m = robot.mj();
  tcp_site_ = robot.tcp_site();

  // The visible geoms and the bodies that carry them.
  std::vector<int> index_of(m->nbody, -1);
  json bodies = json::array(), geoms = json::array(), meshes = json::array();
  std::vector<int> mesh_index(m->nmesh, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!VisibleGeom(m, g)) continue;
    const int b = m->geom_bodyid[g];
    if (index_of[b] < 0) {
      index_of[b] = static_cast<int>(listed_model_.size());
      listed_model_.push_back(b);
      const char* name = mj_id2name(m, mjOBJ_BODY, b);
      bodies.push_back({{"name", name ? name : StrCat("body", b)},
                        {"role", ReplayBodyRole(problem, b)}});
      // A body welded to the world that is not a mocap body never moves: one pose will do.
      if (m->body_weldid[b] != 0 || m->body_mocapid[b] >= 0) {
        moving_.push_back(index_of[b]);
        moving_model_.push_back(b);
      }
    }
    float rgba[4];
    GeomColor(m, g, rgba);
    const int mat = m->geom_matid[g];
    json geom = {{"body", index_of[b]},
                 {"type", GeomTypeName(m->geom_type[g])},
                 {"size", Rounded(m->geom_size + 3 * g, 3)},
                 {"rgba", Rounded(rgba, 4)},
                 {"pos", Rounded(m->geom_pos + 3 * g, 3)},
                 {"quat", Rounded(m->geom_quat + 4 * g, 4)},
                 {"specular", Round(mat >= 0 ? m->mat_specular[mat] : 0.5)},
                 {"shininess", Round(mat >= 0 ? m->mat_shininess[mat] : 0.5)}};
    if (m->geom_type[g] == mjGEOM_PLANE && mat >= 0) {
      json texture = PlaneTexture(m, mat);
      if (!texture.is_null()) geom["texture"] = texture;
    }
    if (m->geom_type[g] == mjGEOM_MESH) {
      const int mesh = m->geom_dataid[g];
      if (mesh_index[mesh] < 0) {
        // Vertices in the mesh's frame (MuJoCo centred and aligned it at compile time; the
        // geom's pos and quat place that frame in the body).
        mesh_index[mesh] = static_cast<int>(meshes.size());
        const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        const int* face = m->mesh_face + 3 * m->mesh_faceadr[mesh];
        json faces = json::array();
        for (int i = 0; i < 3 * m->mesh_facenum[mesh]; ++i) faces.push_back(face[i]);
        meshes.push_back({{"vert", Rounded(vert, 3 * m->mesh_vertnum[mesh])}, {"face", faces}});
      }
      geom["mesh"] = mesh_index[mesh];
    }
    geoms.push_back(std::move(geom));
  }

  json lights = json::array();
  MjDataPtr d(mj_makeData(m));
  mju_copy(d->qpos, problem.start_qpos.data(), m->nq);
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  mj_camlight(m, d.get());  // the lights' and cameras' world poses
  for (int l = 0; l < m->nlight; ++l) {
    if (!m->light_active[l]) continue;
    lights.push_back({{"directional", m->light_type[l] == mjLIGHT_DIRECTIONAL},
                      {"castshadow", static_cast<bool>(m->light_castshadow[l])},
                      {"pos", Rounded(d->light_xpos + 3 * l, 3)},
                      {"dir", Rounded(d->light_xdir + 3 * l, 3)},
                      {"ambient", Rounded(m->light_ambient + 3 * l, 3)},
                      {"diffuse", Rounded(m->light_diffuse + 3 * l, 3)}});
  }
  // A camera of the model becomes the free camera that sees what it sees at the start: its
  // position and viewing direction (-z), turned level (the scene's views are), looking at the
  // point along its view nearest the model's centre, with its own field of view.
  double fovy = m->vis.global.fovy;
  if (!settings_.camera.model_camera.empty()) {
    const int id = mj_name2id(m, mjOBJ_CAMERA, settings_.camera.model_camera.c_str());
    if (id < 0) {
      std::vector<std::string> names;
      for (int c = 0; c < m->ncam; ++c) {
        const char* name = mj_id2name(m, mjOBJ_CAMERA, c);
        names.push_back(name ? name : StrCat("#", c));
      }
      throw InputError(StrCat("replay: camera '", settings_.camera.model_camera,
                              "' is not in the model; it has ",
                              names.empty() ? "no cameras" : JoinNames(names)));
    }
    const Vec3 eye(d->cam_xpos + 3 * id);
    const double* R = d->cam_xmat + 9 * id;  // row-major: column 2 is the camera's z
    const Vec3 forward = -Vec3(R[2], R[5], R[8]);
    const Vec3 to_center = Vec3(m->stat.center) - eye;
    const double distance = std::max(to_center.dot(forward), 0.1 * m->stat.extent);
    CameraSpec free;
    free.lookat = eye + distance * forward;
    free.distance = distance;
    free.azimuth = std::atan2(forward.y(), forward.x()) * 180 / M_PI;
    free.elevation = std::asin(std::clamp(forward.z(), -1.0, 1.0)) * 180 / M_PI;
    settings_.camera = free;
    fovy = m->cam_fovy[id];
  }
  const auto& hl = m->vis.headlight;
  geometry_ = {{"bodies", bodies},
               {"geoms", geoms},
               {"meshes", meshes},
               {"lights", lights},
               {"headlight", {{"active", hl.active != 0},  // "auto" is on, as MuJoCo draws it
                              {"ambient", Rounded(hl.ambient, 3)},
                              {"diffuse", Rounded(hl.diffuse, 3)}}},
               {"sky", SkyColors(m)},
               {"center", Rounded(m->stat.center, 3)},
               {"extent", Round(m->stat.extent)},
               {"fovy", Round(fovy)},
               {"znear", Round(m->vis.map.znear * m->stat.extent)},
               {"zfar", Round(m->vis.map.zfar * m->stat.extent)}};

  // The planned path's TCP curve: each straight joint-space segment in steps of at most
  // 0.02 rad per joint, so the drawn polyline follows the curve the arm's TCP takes.
  const auto add_tcp = [&](const VecX& q) {
    robot.SetArmConfiguration(q, d->qpos);
    mj_kinematics(m, d.get());
    for (int c = 0; c < 3; ++c) tcp_path_.push_back(d->site_xpos[3 * tcp_site_ + c]);
  };
  if (!path.empty()) add_tcp(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    const VecX step = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(step.cwiseAbs().maxCoeff() / 0.02)));
    for (int k = 1; k <= n; ++k) add_tcp(path[i - 1] + step * (static_cast<double>(k) / n));
  }
  goals_ = json::array();
  for (const GoalPose& goal : problem.goals) goals_.push_back(PoseArray(goal.X_WG));
}

void ReplayRecorder::Sample(const mjData* d) {
  const double t = OnGrid(d->time, kPerSecond);
  if (!times_.empty() && t <= times_.back()) return;  // the same moment again
  if (!static_poses_done_) {
    // The bodies that never move: their pose once, from the first sample.
    for (size_t i = 0; i < listed_model_.size(); ++i) {
      const int b = listed_model_[i];
      if (std::find(moving_model_.begin(), moving_model_.end(), b) != moving_model_.end()) continue;
      const double pose[7] = {d->xpos[3 * b],     d->xpos[3 * b + 1],  d->xpos[3 * b + 2],
                              d->xquat[4 * b],    d->xquat[4 * b + 1], d->xquat[4 * b + 2],
                              d->xquat[4 * b + 3]};
      geometry_["bodies"][i]["pose"] = Rounded(pose, 7);
    }
    static_poses_done_ = true;
  }
  times_.push_back(t);
  for (const int b : moving_model_) {
    for (int c = 0; c < 3; ++c) poses_.push_back(d->xpos[3 * b + c]);
    for (int c = 0; c < 4; ++c) poses_.push_back(d->xquat[4 * b + c]);
  }
  for (int c = 0; c < 3; ++c) tcp_.push_back(d->site_xpos[3 * tcp_site_ + c]);
}

void ReplayRecorder::OnFrame(const mjModel*, mjData* d, double, Phase) { Sample(d); }

void ReplayRecorder::OnKeyFrame(const char* name, const mjModel*, mjData* d) {
  Sample(d);
  keys_.emplace_back(name, OnGrid(d->time, kPerSecond));
}

void ReplayRecorder::OnFinish(const ExecutionReport& report, const mjModel* m, mjData* d) {
  OnKeyFrame("end", m, d);
  phases_ = report.phases;
}

json ReplayRecorder::Document(const json& trial) const {
  json doc = geometry_;
  doc["format"] = "jist-replay/1";
  doc["title"] = settings_.title;
  const CameraSpec& c = settings_.camera;
  doc["camera"] = {{"lookat", Rounded(c.lookat.data(), 3)},
                   {"distance", Round(c.distance)},
                   {"azimuth", Round(c.azimuth)},
                   {"elevation", Round(c.elevation)},
                   {"fovy", geometry_["fovy"]},
                   {"znear", geometry_["znear"]},
                   {"zfar", geometry_["zfar"]}};
  doc.erase("fovy");
  doc.erase("znear");
  doc.erase("zfar");
  json moving = json::array();
  for (const int i : moving_) moving.push_back(i);
  json times = json::array();
  for (const double t : times_) times.push_back(t);
  json poses = json::array();
  for (size_t i = 0; i < poses_.size(); ++i) {
    poses.push_back(OnGrid(poses_[i], i % 7 < 3 ? kPerMetre : kPerQuat));
  }
  doc["motion"] = {{"bodies", moving}, {"time", times}, {"pose", poses},
                   {"tcp", OnGrid(tcp_, kPerMetre)}};
  json keys = json::array();
  for (const auto& [name, time] : keys_) keys.push_back({{"name", name}, {"time", time}});
  doc["keys"] = keys;
  json phases = json::array();
  for (const PhaseSpan& s : phases_) {
    phases.push_back({{"phase", PhaseName(s.phase)},
                      {"start", OnGrid(s.start, kPerSecond)},
                      {"end", OnGrid(s.end, kPerSecond)}});
  }
  doc["phases"] = phases;
  doc["tcp_path"] = OnGrid(tcp_path_, kPerMetre);
  doc["goals"] = goals_;
  doc["goal_index"] = goal_index_;
  json verdict = {{"success", trial.value("success", false)},
                  {"summary", trial.value("summary", "")}};
  if (trial.contains("execution")) {
    const json& e = trial["execution"];
    verdict["failure"] = e.value("failure", "");
    verdict["failed_phase"] = e.value("failed_phase", "");
    verdict["reason"] = e.value("reason", "");
  }
  if (trial.contains("image_check")) verdict["image_check"] = trial["image_check"];
  doc["verdict"] = verdict;
  return doc;
}

std::string ReplayRecorder::Html(const json& trial) const {
  // Inside <script type="application/json">, "</script>" or "<!--" in a string would end or
  // confuse the element: every '<' is written as its JSON escape.
  std::string data = Document(trial).dump(-1, ' ', true);
  std::string escaped;
  escaped.reserve(data.size() + data.size() / 100);
  for (const char ch : data) {
    if (ch == '<') {
      escaped += "\\u003c";
    } else {
      escaped += ch;
    }
  }
  const size_t at = kReplayTemplate.find(kDataMarker);
  JIST_DEMAND(at != std::string_view::npos, "the replay template has no data marker");
  std::string page;
  page.reserve(kReplayTemplate.size() + escaped.size());
  page.append(kReplayTemplate.substr(0, at));
  page.append(escaped);
  page.append(kReplayTemplate.substr(at + kDataMarker.size()));
  return page;
}

size_t ReplayRecorder::Write(const std::string& path, const json& trial) const {
  const std::string page = Html(trial);
  WriteFileReplacing(path, page, "the replay");
  return page.size();
}

}  // namespace jist
