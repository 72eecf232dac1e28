#include "model/gripper_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <mutex>

#include <Eigen/Eigenvalues>

#include "common/check.h"
#include "common/pose.h"
#include "model/spec_tools.h"

namespace jist {
namespace {

namespace fs = std::filesystem;

// Simulated time for the fingers to come to rest at one end of the control range.
constexpr double kSettleTime = 2.0;  // s
// A geom is a jaw candidate when it moves along the closing axis at least this share of the
// geom that moves most.
constexpr double kJawShare = 0.5;
// Up to this many actuators, every pairing of their control-range ends is tried for the stroke.
constexpr int kMaxPairedActuators = 4;
constexpr const char* kTcpSiteNames[] = {"tcp", "pinch", "grip_site", "grasp_site"};

struct State {
  std::vector<double> qpos, ctrl;
};

// Sets every actuator to one end of its control range, the high end where `high_mask` has its
// bit, and lets the fingers come to rest without gravity. Geoms that already overlap at qpos0
// (robosuite's Panda gripper: its fingers) collide with nothing meanwhile, as their contacts
// would hold the fingers there; the others keep theirs, so that fingers closing onto each other
// stop there instead of passing through.
State Settle(const mjModel* m_in, unsigned high_mask, const std::string& origin) {
  MjModelPtr m(mj_copyModel(nullptr, m_in));
  mju_zero3(m->opt.gravity);
  {
    MjDataPtr d0(mj_makeData(m.get()));
    mj_forward(m.get(), d0.get());
    for (int c = 0; c < d0->ncon; ++c) {
      if (d0->contact[c].dist >= 0) continue;
      for (const int g : {d0->contact[c].geom1, d0->contact[c].geom2}) {
        m->geom_contype[g] = 0;
        m->geom_conaffinity[g] = 0;
      }
    }
  }
  MjDataPtr d(mj_makeData(m.get()));
  State s;
  for (int a = 0; a < m->nu; ++a) {
    if (!m->actuator_ctrllimited[a]) {
      throw InputError(StrCat(origin, ": actuator '", ModelName(m.get(), mjOBJ_ACTUATOR, a),
                              "' has no ctrlrange, so its open and closed ends are unknown"));
    }
    d->ctrl[a] = m->actuator_ctrlrange[2 * a + ((high_mask >> a) & 1u)];
    s.ctrl.push_back(d->ctrl[a]);
  }
  const int steps = static_cast<int>(std::ceil(kSettleTime / m->opt.timestep));
  for (int i = 0; i < steps; ++i) mj_step(m.get(), d.get());
  mj_kinematics(m.get(), d.get());
  s.qpos.assign(d->qpos, d->qpos + m->nq);
  return s;
}

// World (= mounting) frames of every geom at a state.
struct Frames {
  std::vector<Vec3> p;
  std::vector<Mat3> R;
};

Frames Pose(const mjModel* m, const State& s) {
  MjDataPtr d(mj_makeData(m));
  std::copy(s.qpos.begin(), s.qpos.end(), d->qpos);
  mj_kinematics(m, d.get());
  Frames f;
  for (int g = 0; g < m->ngeom; ++g) {
    f.p.emplace_back(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    Mat3 R;
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->geom_xmat[9 * g + i];
    f.R.push_back(R);
  }
  return f;
}

// The corners of a geom's bounding box (MuJoCo's geom_aabb: centre and half sizes in the geom
// frame) in the world.
std::array<Vec3, 8> Corners(const mjModel* m, const Frames& f, int g) {
  const mjtNum* aabb = m->geom_aabb + 6 * g;
  std::array<Vec3, 8> out;
  for (int k = 0; k < 8; ++k) {
    const Vec3 local(aabb[0] + ((k & 1) ? aabb[3] : -aabb[3]),
                     aabb[1] + ((k & 2) ? aabb[4] : -aabb[4]),
                     aabb[2] + ((k & 4) ? aabb[5] : -aabb[5]));
    out[k] = f.p[g] + f.R[g] * local;
  }
  return out;
}

// The gap between the jaws along the closing axis: from the inner face of jaw 1's box (on the
// negative side) to that of jaw 0's (on the positive side).
double JawGap(const mjModel* m, const Frames& f, int g0, int g1, const Vec3& axis) {
  double inner0 = 1e9, inner1 = -1e9;
  for (const Vec3& c : Corners(m, f, g0)) inner0 = std::min(inner0, c.dot(axis));
  for (const Vec3& c : Corners(m, f, g1)) inner1 = std::max(inner1, c.dot(axis));
  return std::max(0.0, inner0 - inner1);
}

// How hard the closed command squeezes: the jaws held midway through the stroke, the force
// along the gap is the actuator force's virtual work per metre of gap (the states' difference
// gives the joints' motion per metre). Two jaws hold a load up to 2 mu F / g.
struct Grip {
  double gap = 0, force = 0, friction = 0, holds_kg = 0;
};

Grip SqueezeAtMidStroke(const mjModel* m, const State& open, const State& closed,
                        double open_gap, double closed_gap, int jaw_geom) {
  Grip grip;
  grip.gap = 0.5 * (open_gap + closed_gap);
  grip.friction = m->geom_friction[3 * jaw_geom];
  if (m->nq != m->nv) return grip;  // ball or free joints: no linear interpolation of qpos
  MjDataPtr d(mj_makeData(m));
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = 0.5 * (open.qpos[i] + closed.qpos[i]);
  for (int a = 0; a < m->nu; ++a) d->ctrl[a] = closed.ctrl[a];
  mj_forward(m, d.get());
  double work = 0;
  for (int i = 0; i < m->nv; ++i) {
    work += d->qfrc_actuator[i] * (open.qpos[i] - closed.qpos[i]) / (open_gap - closed_gap);
  }
  grip.force = std::max(0.0, -work);
  grip.holds_kg = 2 * grip.friction * grip.force / 9.81;
  return grip;
}

// A state's control: "255", or "[0.04, -0.04]" for several actuators.
std::string Ctrl(const State& s) {
  if (s.ctrl.size() == 1) return StrCat(s.ctrl.front());
  std::string out = "[";
  for (size_t a = 0; a < s.ctrl.size(); ++a) out += StrCat(a ? ", " : "", s.ctrl[a]);
  return out + "]";
}

std::string Mm(double metres) { return StrCat(std::round(metres * 10000) / 10, " mm"); }

// The two states of a pairing of control-range ends, and the jaws found between them.
struct Stroke {
  State open, closed;
  std::vector<int> moving;  // collision geoms that a joint moves
  Vec3 axis = Vec3::Zero();  // the closing axis, across the approach
  int jaw[2] = {-1, -1};     // one jaw per side of the axis
  double open_gap = 0, closed_gap = 0;
};

// Settles state A (actuator a at its high end where `pattern` has bit a) and state B (every
// actuator at the other end), finds the moving geoms, the closing axis and the jaws, and orders
// the states by the gap between the jaws. Throws InputError when no two jaws close.
Stroke FindStroke(const mjModel* m, int mount_id, unsigned pattern, const std::string& origin) {
  const unsigned all = (1u << m->nu) - 1u;
  const State low = Settle(m, pattern, origin), high = Settle(m, all & ~pattern, origin);
  const Frames f_low = Pose(m, low), f_high = Pose(m, high);
  Stroke out;
  std::vector<int>& moving = out.moving;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    bool moves = false;
    for (int b = m->geom_bodyid[g]; b != mount_id && b > 0; b = m->body_parentid[b]) {
      moves |= m->body_jntnum[b] > 0;
    }
    if (moves) moving.push_back(g);
  }
  Mat3 scatter = Mat3::Zero();
  for (int g : moving) {
    const Vec3 d = f_high.p[g] - f_low.p[g];
    scatter += d * d.transpose();
  }
  if (moving.size() < 2 || scatter.trace() < 1e-8) {
    throw InputError(StrCat(origin, ": no fingers move between the ends of the actuators' control "
                            "ranges; only end effectors with two jaws are imported"));
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter);
  Vec3 axis = eig.eigenvectors().col(2);
  axis -= axis.z() * Vec3::UnitZ();  // across the approach (z of the mounting frame)
  if (axis.norm() < 1e-6) {
    throw InputError(StrCat(origin, ": the fingers move along the approach axis (z), not across "
                            "it; only end effectors with two jaws are imported"));
  }
  axis.normalize();
  double largest = 0;
  for (int g : moving) largest = std::max(largest, std::abs((f_high.p[g] - f_low.p[g]).dot(axis)));
  // A jaw per side: of the geoms that move along the axis, the one farthest along z.
  int* jaw = out.jaw;
  for (int g : moving) {
    const double along = (f_high.p[g] - f_low.p[g]).dot(axis);
    if (std::abs(along) < kJawShare * largest) continue;
    // The side is where the geom is, not where it moves.
    const int side = f_low.p[g].dot(axis) > 0 ? 0 : 1;
    if (jaw[side] < 0 || f_low.p[g].z() > f_low.p[jaw[side]].z()) jaw[side] = g;
  }
  if (jaw[0] < 0 || jaw[1] < 0) {
    throw InputError(StrCat(origin, ": the moving fingers are all on one side of the closing "
                            "axis; only end effectors with two jaws are imported"));
  }
  const double gap_low = JawGap(m, f_low, jaw[0], jaw[1], axis);
  const double gap_high = JawGap(m, f_high, jaw[0], jaw[1], axis);
  const bool open_is_high = gap_high > gap_low;
  out.open = open_is_high ? high : low;
  out.closed = open_is_high ? low : high;
  out.axis = axis;
  out.open_gap = std::max(gap_low, gap_high);
  out.closed_gap = std::min(gap_low, gap_high);
  return out;
}

ImportedGripper Import(const fs::path& file) {
  const std::string origin = StrCat("end effector file '", file.string(), "'");
  ImportWarnings warnings;
  SpecPtr child = ParseSpecFile(file, origin);
  MakeAssetPathsAbsolute(child.get(), file);
  const MjModelPtr m0 = CompileSpec(child.get(), origin);
  ImportedGripper out;
  out.model_name = SpecString(child->modelname);
  if (out.model_name.empty() || out.model_name == "MuJoCo Model") {
    out.model_name = file.stem().string();
  }
  // The name prefixes every element, and the composed model's metadata lists names separated
  // by spaces (Menagerie's Franka hand is "panda hand").
  std::replace_if(out.model_name.begin(), out.model_name.end(),
                  [](unsigned char c) { return std::isspace(c) != 0; }, '_');
  std::vector<int> roots;
  for (int b = 1; b < m0->nbody; ++b) {
    if (m0->body_parentid[b] == 0) roots.push_back(b);
  }
  if (roots.size() != 1) {
    throw InputError(StrCat(origin, " must have exactly one body in <worldbody> (the end "
                            "effector's base), it has ", roots.size()));
  }
  for (int j = 0; j < m0->njnt; ++j) {
    if (m0->jnt_type[j] == mjJNT_FREE) {
      throw InputError(StrCat(origin, ": body '", ModelName(m0.get(), mjOBJ_BODY, m0->jnt_bodyid[j]),
                              "' has a free joint; an end effector is mounted on the flange"));
    }
  }
  if (m0->nu == 0) {
    throw InputError(StrCat(origin, " has no actuators, so it has no open and closed states"));
  }
  for (int a = 0; a < m0->nu; ++a) {
    if (m0->actuator_trntype[a] == mjTRN_BODY) {
      throw InputError(StrCat(origin, ": actuator '", ModelName(m0.get(), mjOBJ_ACTUATOR, a),
                              "' is an adhesion (suction) actuator; suction cups written for "
                              "plain MuJoCo are not imported: give the file the conventions of "
                              "models/README.md (a site 'tcp', sites hull_<i>, keyframes 'open' "
                              "and 'closed')"));
    }
  }
  DeleteAll(child.get(), mjOBJ_KEY);
  DeleteAll(child.get(), mjOBJ_LIGHT);

  // Under a mounting body at the file's world frame, every name prefixed.
  const std::string prefix = out.model_name + "/";
  SpecPtr parent = MakeRadianSpec(out.model_name, child->nuser_jnt);
  mjsBody* mount = mjs_addBody(mjs_findBody(parent.get(), "world"), nullptr);
  mjs_setName(mount->element, (prefix + "mount").c_str());
  mjsFrame* frame = mjs_addFrame(mount, nullptr);
  if (mjs_attach(frame->element, child->element, prefix.c_str(), "") == nullptr) {
    throw InputError(StrCat("MuJoCo cannot import ", origin, ": ", mjs_getError(parent.get())));
  }
  mjs_setString(mount->childclass, (prefix + "main").c_str());
  MjModelPtr m1 = CompileSpec(parent.get(), origin);
  const mjModel* m = m1.get();
  const int mount_id = mj_name2id(m, mjOBJ_BODY, (prefix + "mount").c_str());

  // Open and closed: every actuator at one end of its control range, then at the other. Which
  // end opens may differ per actuator (one servo per finger, both fingers sliding along +y), so
  // with a few actuators every pairing of ends is tried and the widest stroke wins.
  const int patterns = m->nu <= kMaxPairedActuators ? 1 << (m->nu - 1) : 1;
  Stroke stroke;
  std::string first_error;
  for (int pattern = 0; pattern < patterns; ++pattern) {
    try {
      Stroke s = FindStroke(m, mount_id, pattern, origin);
      if (s.open_gap - s.closed_gap > stroke.open_gap - stroke.closed_gap + 1e-4) stroke = std::move(s);
    } catch (const InputError& e) {
      if (pattern == 0) first_error = e.what();
    }
  }
  if (stroke.jaw[0] < 0) throw InputError(first_error);
  if (stroke.open_gap - stroke.closed_gap < 0.005) {
    throw InputError(StrCat(origin, ": the jaws open only ", Mm(stroke.open_gap - stroke.closed_gap),
                            " between the ends of the control range"));
  }
  const State& open = stroke.open;
  const State& closed = stroke.closed;
  const Frames f_open = Pose(m, open);
  const int* jaw = stroke.jaw;
  const Vec3 axis = stroke.axis;
  const double open_gap = stroke.open_gap, closed_gap = stroke.closed_gap;
  const std::vector<int>& moving = stroke.moving;

  // The tool centre point.
  Vec3 tcp = 0.5 * (f_open.p[jaw[0]] + f_open.p[jaw[1]]);
  std::string tcp_from = "midway between the jaws";
  {
    MjDataPtr d(mj_makeData(m));
    std::copy(open.qpos.begin(), open.qpos.end(), d->qpos);
    mj_kinematics(m, d.get());
    for (const char* name : kTcpSiteNames) {
      const int s = mj_name2id(m, mjOBJ_SITE, (prefix + name).c_str());
      if (s < 0) continue;
      tcp = Vec3(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
      tcp_from = StrCat("at the site '", name, "'");
      break;
    }
  }
  Mat3 R_tcp;
  R_tcp.col(1) = axis;
  R_tcp.col(2) = Vec3::UnitZ();
  R_tcp.col(0) = axis.cross(Vec3::UnitZ());
  double quat[4], mat[9];
  for (int i = 0; i < 9; ++i) mat[i] = R_tcp(i / 3, i % 3);
  mju_mat2Quat(quat, mat);
  mjsSite* tcp_site = mjs_addSite(mount, nullptr);
  mjs_setName(tcp_site->element, "tcp");
  std::copy(tcp.data(), tcp.data() + 3, tcp_site->pos);
  std::copy(quat, quat + 4, tcp_site->quat);
  tcp_site->size[0] = 0.004;
  tcp_site->group = 4;

  // Hull: the box around every geom, open; the palm (fixed collision geoms) behind the tcp.
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  double palm_front = -1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    const bool is_moving = std::find(moving.begin(), moving.end(), g) != moving.end();
    const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    for (const Vec3& c : Corners(m, f_open, g)) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
      if (collides && !is_moving) palm_front = std::max(palm_front, c.z());
    }
  }
  for (int k = 0; k < 8; ++k) {
    mjsSite* s = mjs_addSite(mount, nullptr);
    mjs_setName(s->element, StrCat("hull_", k).c_str());
    s->pos[0] = (k & 1) ? hi.x() : lo.x();
    s->pos[1] = (k & 2) ? hi.y() : lo.y();
    s->pos[2] = (k & 4) ? hi.z() : lo.z();
    s->size[0] = 0.003;
    s->group = 5;
  }
  double jaw_half_length = 1e9;
  for (int side = 0; side < 2; ++side) {
    double zmin = 1e9, zmax = -1e9;
    for (const Vec3& c : Corners(m, f_open, jaw[side])) {
      zmin = std::min(zmin, c.z());
      zmax = std::max(zmax, c.z());
    }
    jaw_half_length = std::min(jaw_half_length, 0.5 * (zmax - zmin));
  }
  const double behind = palm_front > -1e8 ? std::max(0.0, tcp.z() - palm_front) : 0.0;

  // Keyframes and the grasp geometry.
  for (const auto& [name, state] : {std::pair<const char*, const State*>{"open", &open},
                                    std::pair<const char*, const State*>{"closed", &closed}}) {
    mjsKey* key = mjs_addKey(parent.get());
    mjs_setName(key->element, name);
    mjs_setDouble(key->qpos, state->qpos.data(), static_cast<int>(state->qpos.size()));
    mjs_setDouble(key->ctrl, state->ctrl.data(), static_cast<int>(state->ctrl.size()));
  }
  mjsNumeric* geometry = mjs_addNumeric(parent.get());
  mjs_setName(geometry->element, "jist_parallel_geometry");
  const double values[4] = {open_gap, closed_gap, behind, jaw_half_length};
  mjs_setDouble(geometry->data, values, 4);
  geometry->size = 4;

  const Grip grip = SqueezeAtMidStroke(m, open, closed, open_gap, closed_gap, jaw[0]);

  m1 = CompileSpec(parent.get(), origin);
  out.xml = SpecToXml(parent.get(), origin);
  CheckRoundTrip(m1.get(), out.xml, origin);
  if (const std::vector<std::string> w = warnings.Relevant(); !w.empty()) {
    throw InputError(StrCat("MuJoCo warned while importing ", origin, ": ", JoinNames(w, "; ")));
  }
  auto geom_name = [&](int g) {
    const std::string n = ModelName(m1.get(), mjOBJ_GEOM, g);
    return n.empty() ? StrCat("a geom of body '", ModelName(m1.get(), mjOBJ_BODY, m1->geom_bodyid[g]), "'")
                     : StrCat("'", n, "'");
  };
  out.notes.push_back(StrCat(
      origin, ": jaws ", geom_name(jaw[0]), " and ", geom_name(jaw[1]), " close along (",
      axis.x(), ", ", axis.y(), ", ", axis.z(), "); open ", Mm(open_gap), " apart at ctrl ",
      Ctrl(open), ", closed ", Mm(closed_gap), " at ctrl ", Ctrl(closed),
      "; tcp ", tcp_from, ", ", Mm(tcp.z()), " from the flange; palm ", Mm(behind),
      " behind it; closing, the actuators squeeze the jaws with ", std::round(grip.force * 10) / 10,
      " N at a ", Mm(grip.gap), " gap, which with the jaws' friction ", grip.friction,
      " holds up to ", std::round(grip.holds_kg * 100) / 100, " kg"));
  return out;
}

}  // namespace

bool FollowsGripperConventions(const std::string& xml) {
  bool tcp = false, open = false, closed = false;
  for (const auto& [tag, name] : NamedElements(xml)) {
    tcp |= tag == "site" && name == "tcp";
    open |= tag == "key" && name == "open";
    closed |= tag == "key" && name == "closed";
  }
  return tcp && open && closed;
}

ImportedGripper ImportGripper(const fs::path& file) {
  return CachedPerFile<ImportedGripper>(file, "", [](const fs::path& path) { return Import(path); });
}

}  // namespace jist
