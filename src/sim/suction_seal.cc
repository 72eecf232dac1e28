#include "sim/suction_seal.h"

#include <algorithm>
#include <cmath>

namespace jist {

SuctionSeal::SuctionSeal(mjModel* m, int suction_actuator, const SuctionSealSettings& settings)
    : m_(m), actuator_(suction_actuator), s_(settings), weld_of_body_(m->nbody, -1) {
  if (actuator_ < 0 || m->actuator_trntype[actuator_] != mjTRN_BODY || s_.max_force <= 0) {
    return;
  }
  const int cup = m->actuator_trnid[2 * actuator_];
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] == mjEQ_WELD && m->eq_obj1id[e] == cup) {
      weld_of_body_[m->eq_obj2id[e]] = e;
      cup_body_ = cup;
    }
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == cup && (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0)) {
      lip_.push_back({g, m->geom_contype[g], m->geom_conaffinity[g]});
    }
  }
}

void SuctionSeal::SetLipColliding(bool on) {
  for (const LipGeom& g : lip_) {
    m_->geom_contype[g.geom] = on ? g.contype : 0;
    m_->geom_conaffinity[g.geom] = on ? g.conaffinity : 0;
  }
}

void SuctionSeal::Release(mjData* d) {
  if (weld_ >= 0) {
    d->eq_active[weld_] = 0;
    SetLipColliding(true);
  }
  weld_ = -1;
  body_ = -1;
}

void SuctionSeal::Apply(mjData* d) {
  if (cup_body_ < 0) return;
  if (d->ctrl[actuator_] <= 0.5) {
    Release(d);
    broken_ = false;
    return;
  }
  if (body_ >= 0 || broken_) return;
  // The free body the lip touches (the nearest contact).
  int touching = -1;
  double nearest = s_.contact_distance;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    const int other = b1 == cup_body_ ? b2 : b2 == cup_body_ ? b1 : -1;
    if (other < 0 || c.dist > nearest || weld_of_body_[other] < 0) continue;
    touching = other;
    nearest = c.dist;
  }
  if (touching < 0) return;
  // The adhesion yanks a light body onto the lip and the single contact of a flat lip jumps
  // about while it bounces; a weld formed then would hold the body tilted or sunk into the lip.
  // It forms once the body rests on the lip.
  double v_body[6], v_cup[6];
  mj_objectVelocity(m_, d, mjOBJ_BODY, touching, v_body, 0);
  mj_objectVelocity(m_, d, mjOBJ_BODY, cup_body_, v_cup, 0);
  double w2 = 0, v2 = 0;
  for (int k = 0; k < 3; ++k) {
    w2 += (v_body[k] - v_cup[k]) * (v_body[k] - v_cup[k]);
    v2 += (v_body[3 + k] - v_cup[3 + k]) * (v_body[3 + k] - v_cup[3 + k]);
  }
  if (nearest < -s_.max_depth || v2 > s_.settled_speed * s_.settled_speed ||
      w2 > s_.settled_rate * s_.settled_rate) {
    return;
  }
  // The weld holds the body where it is now: its pose in the cup frame, anchored at its origin.
  const mjtNum* p_cup = d->xpos + 3 * cup_body_;
  const mjtNum* p_body = d->xpos + 3 * touching;
  mjtNum delta[3], q_cup_inv[4];
  mju_sub3(delta, p_body, p_cup);
  mjtNum* data = m_->eq_data + mjNEQDATA * weld_of_body_[touching];
  mju_zero3(data);                                        // anchor, in the body's frame
  mju_mulMatTVec(data + 3, d->xmat + 9 * cup_body_, delta, 3, 3);  // body origin in the cup frame
  mju_negQuat(q_cup_inv, d->xquat + 4 * cup_body_);
  mju_mulQuat(data + 6, q_cup_inv, d->xquat + 4 * touching);  // body orientation in the cup frame
  data[10] = 1;                                               // torque scale
  weld_ = weld_of_body_[touching];
  body_ = touching;
  d->eq_active[weld_] = 1;
  // The lip's contact, pressed in by the adhesion, would push against the weld that now holds
  // the body there: the pair would load each other, and the weld's force would not be the
  // load the seal carries. The sealed body covers the lip.
  SetLipColliding(false);
}

void SuctionSeal::AfterStep(mjData* d) {
  if (weld_ < 0) return;
  // While the body also rests on or presses against something else, the weld shares that
  // support with the arm's servo (the weld is rigid, the cup's bellows are not): its force is
  // not a load the seal would feel. Only a body the seal carries alone can pull it off.
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0) continue;
    if (m_->geom_bodyid[c.geom1] == body_ || m_->geom_bodyid[c.geom2] == body_) return;
  }
  // The weld's rows: three of force (N) then three of moment.
  double force2 = 0, moment2 = 0;
  int row = 0;
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_type[i] != mjCNSTR_EQUALITY || d->efc_id[i] != weld_) continue;
    (row < 3 ? force2 : moment2) += d->efc_force[i] * d->efc_force[i];
    ++row;
  }
  if (row == 0) return;  // switched on this step; the solver sees it from the next
  const double force = std::sqrt(force2), moment = std::sqrt(moment2);
  peak_force_ = std::max(peak_force_, force);
  peak_moment_ = std::max(peak_moment_, moment);
  if (force > s_.max_force || moment > s_.max_moment) {
    Release(d);
    broken_ = true;
  }
}

}  // namespace jist
