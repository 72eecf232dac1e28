#include "baselines/signed_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <mujoco/mujoco.h>

namespace jist {
namespace {

double Sign(double x) { return x < 0 ? -1.0 : 1.0; }

Mat3 Rotation(const fcl::Transform3d& X) { return X.linear(); }
Vec3 Translation(const fcl::Transform3d& X) { return X.translation(); }

}  // namespace

bool PrimitiveSignedDistance(int mj_type, const Vec3& size, const Vec3& p, double* distance,
                             Vec3* grad) {
  switch (mj_type) {
    case mjGEOM_SPHERE: {
      const double r = p.norm();
      *distance = r - size[0];
      *grad = r > 1e-12 ? Vec3(p / r) : Vec3::UnitZ();
      return true;
    }
    case mjGEOM_CAPSULE: {
      // Distance to the axis segment, minus the radius.
      const Vec3 v = p - Vec3(0, 0, std::clamp(p.z(), -size[1], size[1]));
      const double r = v.norm();
      *distance = r - size[0];
      *grad = r > 1e-12 ? Vec3(v / r) : Vec3::UnitX();
      return true;
    }
    case mjGEOM_BOX: {
      const Vec3 q = p.cwiseAbs() - size;
      if ((q.array() > 0).any()) {
        const Vec3 o = q.cwiseMax(0.0);
        *distance = o.norm();
        for (int i = 0; i < 3; ++i) (*grad)[i] = Sign(p[i]) * o[i] / *distance;
      } else {
        int axis = 0;
        *distance = q.maxCoeff(&axis);
        *grad = Vec3::Zero();
        (*grad)[axis] = Sign(p[axis]);
      }
      return true;
    }
    case mjGEOM_CYLINDER: {
      const double rho = std::hypot(p.x(), p.y());
      const Vec3 u = rho > 1e-12 ? Vec3(p.x() / rho, p.y() / rho, 0) : Vec3::UnitX();
      const Vec3 w(0, 0, Sign(p.z()));
      const double dr = rho - size[0];
      const double dz = std::abs(p.z()) - size[1];
      if (dr > 0 && dz > 0) {
        *distance = std::hypot(dr, dz);
        *grad = (dr * u + dz * w) / *distance;
      } else if (dr > 0) {
        *distance = dr;
        *grad = u;
      } else if (dz > 0) {
        *distance = dz;
        *grad = w;
      } else {
        *distance = std::max(dr, dz);
        *grad = dr > dz ? u : w;
      }
      return true;
    }
    case mjGEOM_PLANE:
      // MuJoCo's plane is one-sided: everything below z = 0 is inside.
      *distance = p.z();
      *grad = Vec3::UnitZ();
      return true;
    default:
      return false;
  }
}

SceneSdf::SceneSdf(const CollisionModel& model) {
  const mjModel* m = model.robot().mj();
  for (size_t j = 0; j < model.statics().size(); ++j) {
    const CollisionModel::Geom& g = model.statics()[j];
    Geom s;
    s.type = m->geom_type[g.mj_geom];
    s.size = Vec3(m->geom_size[3 * g.mj_geom], m->geom_size[3 * g.mj_geom + 1],
                  m->geom_size[3 * g.mj_geom + 2]);
    s.X_WG = model.static_poses()[j];
    s.R_WG = Rotation(s.X_WG);
    s.p_WG = Translation(s.X_WG);
    double d;
    Vec3 grad;
    s.analytic = PrimitiveSignedDistance(s.type, s.size, Vec3::Zero(), &d, &grad);
    s.fcl = &g;
    geoms_.push_back(s);
  }
  lower_ = model.static_box_lower();
  upper_ = model.static_box_upper();
}

double SceneSdf::LowerBound(int j, const Vec3& p_W, double radius) const {
  // Outside the geom's world box the geom is at least as far as the box; inside, the point may
  // be deep in the geom.
  const Vec3 nearest = p_W.cwiseMax(lower_[j]).cwiseMin(upper_[j]);
  const double outside = (p_W - nearest).norm();
  return outside > 0 ? outside - radius : -std::numeric_limits<double>::infinity();
}

double SceneSdf::Distance(int j, const Vec3& p_W, double radius, Vec3* grad_W) const {
  const Geom& g = geoms_[j];
  if (g.analytic) {
    const Vec3 p_G = g.R_WG.transpose() * (p_W - g.p_WG);
    double d;
    Vec3 grad_G;
    PrimitiveSignedDistance(g.type, g.size, p_G, &d, &grad_G);
    *grad_W = g.R_WG * grad_G;
    return d - radius;
  }
  // FCL: the sphere against the shape; the gradient by central differences.
  const fcl::Sphered sphere(std::max(radius, 1e-4));
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  auto query = [&](const Vec3& c) {
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.translation() = c;
    fcl::DistanceResultd result;
    return fcl::distance(&sphere, X, g.fcl->shape.get(), g.X_WG, request, result);
  };
  const double h = 1e-4;
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = h;
    (*grad_W)[i] = (query(p_W + e) - query(p_W - e)) / (2 * h);
  }
  return query(p_W) - (std::max(radius, 1e-4) - radius);
}

std::vector<BodySphere> MakeBodySpheres(const CollisionModel& model) {
  const mjModel* m = model.robot().mj();
  std::vector<BodySphere> out;
  // Spheres of one geom, in its frame.
  auto cover = [&](int mj_geom, int index, bool attached, int body,
                   const std::vector<int>& statics) {
    const int type = m->geom_type[mj_geom];
    const Vec3 size(m->geom_size[3 * mj_geom], m->geom_size[3 * mj_geom + 1],
                    m->geom_size[3 * mj_geom + 2]);
    auto add = [&](const Vec3& c, double r) {
      out.push_back({c, r, index, attached, body, statics});
    };
    switch (type) {
      case mjGEOM_SPHERE:
        add(Vec3::Zero(), size[0]);
        break;
      case mjGEOM_CAPSULE: {
        // Centres at most a radius apart; each sphere reaches the capsule's surface midway
        // between two centres.
        const double r = size[0], L = size[1];
        const int count = std::max(1, static_cast<int>(std::ceil(2 * L / r))) + 1;
        const double spacing = 2 * L / (count - 1);
        for (int i = 0; i < count; ++i) {
          add(Vec3(0, 0, -L + spacing * i), std::hypot(r, 0.5 * spacing));
        }
        break;
      }
      case mjGEOM_CYLINDER: {
        const double r = size[0], H = size[1];
        const int cells = std::max(1, static_cast<int>(std::lround(H / r)));
        const double e = H / cells;
        for (int i = 0; i < cells; ++i) add(Vec3(0, 0, -H + e * (2 * i + 1)), std::hypot(r, e));
        break;
      }
      case mjGEOM_BOX: {
        const double smallest = size.minCoeff();
        int cells[3];
        Vec3 e;
        for (int a = 0; a < 3; ++a) {
          cells[a] = std::max(1, static_cast<int>(std::lround(size[a] / smallest)));
          e[a] = size[a] / cells[a];
        }
        for (int i = 0; i < cells[0]; ++i) {
          for (int j = 0; j < cells[1]; ++j) {
            for (int k = 0; k < cells[2]; ++k) {
              add(Vec3(-size[0] + e[0] * (2 * i + 1), -size[1] + e[1] * (2 * j + 1),
                       -size[2] + e[2] * (2 * k + 1)),
                  e.norm());
            }
          }
        }
        break;
      }
      default:
        add(Vec3::Zero(), m->geom_rbound[mj_geom]);
        break;
    }
  };
  std::vector<std::vector<int>> statics(model.moving().size());
  for (const auto& [i, j] : model.moving_static_pairs()) statics[i].push_back(j);
  for (size_t i = 0; i < model.moving().size(); ++i) {
    const int g = model.moving()[i].mj_geom;
    cover(g, static_cast<int>(i), false, m->geom_bodyid[g], statics[i]);
  }
  std::vector<std::vector<int>> attached_statics(model.attached().size());
  for (const auto& [a, j] : model.attached_static_pairs()) attached_statics[a].push_back(j);
  const int tcp_body = m->site_bodyid[model.robot().tcp_site()];
  for (size_t a = 0; a < model.attached().size(); ++a) {
    cover(model.attached()[a].mj_geom, static_cast<int>(a), true, tcp_body, attached_statics[a]);
  }
  return out;
}

}  // namespace jist
