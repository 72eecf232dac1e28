#include "model/home_pose.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "common/check.h"
#include "common/rng.h"
#include "model/mujoco_load.h"
#include "model/self_contact.h"
#include "model/spec_tools.h"

namespace jist {
namespace {

// The search: fixed seed (the same file gives the same pose), candidates per radius.
constexpr uint64_t kHomeSearchSeed = 20180521;
constexpr int kHomeSearchRadii = 40;
constexpr int kHomeSearchSamples = 50;

// The first touching contact (closer than kTouchDistance) at qpos that is not between
// always-touching bodies, or (-1, -1, 0) when there is none. `m` is a WithTouchMargin copy.
std::tuple<int, int, double> FirstCollision(const mjModel* m, mjData* d,
                                            const std::set<std::pair<int, int>>& ignored) {
  mj_kinematics(m, d);
  mj_collision(m, d);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist >= kTouchDistance) continue;
    int b1 = m->geom_bodyid[con.geom1], b2 = m->geom_bodyid[con.geom2];
    if (b1 > b2) std::swap(b1, b2);
    if (ignored.count({b1, b2})) continue;
    return {b1, b2, -con.dist};
  }
  return {-1, -1, 0.0};
}

}  // namespace

HomePoseSearch MakeHomeCollisionFree(const mjModel* m_in, const std::vector<int>& joints,
                                     std::vector<double>* qpos, const std::string& origin,
                                     const std::string& pose) {
  const MjModelPtr touch = WithTouchMargin(m_in);
  const mjModel* m = touch.get();
  JIST_DEMAND(static_cast<int>(qpos->size()) == m->nq, "qpos has ", qpos->size(), " values");
  std::vector<double>& home = *qpos;
  Rng touching_rng(kHomeSearchSeed);
  std::set<std::pair<int, int>> ignored;
  for (const auto& pair : AlwaysTouchingBodies(m, 400, 0.95, touching_rng)) ignored.insert(pair);
  MjDataPtr d(mj_makeData(m));
  std::copy(home.begin(), home.end(), d->qpos);
  const auto [b1, b2, depth] = FirstCollision(m, d.get(), ignored);
  HomePoseSearch out;
  if (b1 < 0) return out;
  out.collision = depth > 0 ? StrCat("body '", ModelName(m, mjOBJ_BODY, b1), "' into body '",
                                     ModelName(m, mjOBJ_BODY, b2), "' (", depth * 1000, " mm)")
                            : StrCat("body '", ModelName(m, mjOBJ_BODY, b1), "' against body '",
                                     ModelName(m, mjOBJ_BODY, b2), "' (", -depth * 1000,
                                     " mm apart)");
  Rng rng(kHomeSearchSeed);
  for (int r = 1; r <= kHomeSearchRadii; ++r) {
    const double radius = M_PI * r / kHomeSearchRadii;
    for (int s = 0; s < kHomeSearchSamples; ++s) {
      std::copy(home.begin(), home.end(), d->qpos);
      for (int j : joints) {
        const int adr = m->jnt_qposadr[j];
        d->qpos[adr] = std::clamp(home[adr] + rng.Uniform(-radius, radius),
                                  m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      }
      if (std::get<0>(FirstCollision(m, d.get(), ignored)) < 0) {
        home.assign(d->qpos, d->qpos + m->nq);
        out.changed = true;
        out.radius = radius;
        return out;
      }
    }
  }
  throw InputError(StrCat(origin, ": its ", pose, " puts ", out.collision, ", and no "
                          "collision-free pose lies within pi of it; give the model a keyframe "
                          "'home' free of self-collision"));
}

std::string FormatJointValues(const std::vector<double>& q) {
  std::ostringstream out;
  out.precision(4);
  out << "[";
  for (size_t i = 0; i < q.size(); ++i) out << (i ? ", " : "") << q[i];
  out << "]";
  return out.str();
}

}  // namespace jist
