#include "model/self_contact.h"

#include <cmath>
#include <map>
#include <set>

#include "model/mujoco_load.h"

namespace jist {

MjModelPtr WithTouchMargin(const mjModel* m) {
  MjModelPtr copy(mj_copyModel(nullptr, m));
  for (int g = 0; g < copy->ngeom; ++g) {
    copy->geom_margin[g] = kTouchDistance;
    copy->geom_gap[g] = 0;
  }
  return copy;
}

std::vector<std::pair<int, int>> AlwaysTouchingBodies(const mjModel* m_in, int samples,
                                                      double fraction, Rng& rng) {
  const MjModelPtr touch = WithTouchMargin(m_in);
  const mjModel* m = touch.get();
  MjDataPtr d(mj_makeData(m));
  std::map<std::pair<int, int>, int> counts;
  for (int s = 0; s < samples; ++s) {
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
      double lo = -M_PI, hi = M_PI;
      if (m->jnt_limited[j]) {
        lo = m->jnt_range[2 * j];
        hi = m->jnt_range[2 * j + 1];
      }
      d->qpos[m->jnt_qposadr[j]] = rng.Uniform(lo, hi);
    }
    mj_kinematics(m, d.get());
    mj_collision(m, d.get());
    std::set<std::pair<int, int>> seen;
    for (int c = 0; c < d->ncon; ++c) {
      int b1 = m->geom_bodyid[d->contact[c].geom1];
      int b2 = m->geom_bodyid[d->contact[c].geom2];
      if (b1 > b2) std::swap(b1, b2);
      if (d->contact[c].dist < kTouchDistance && seen.insert({b1, b2}).second) ++counts[{b1, b2}];
    }
  }
  std::vector<std::pair<int, int>> out;
  for (const auto& [pair, count] : counts) {
    if (count >= fraction * samples) out.push_back(pair);
  }
  return out;
}

}  // namespace jist
