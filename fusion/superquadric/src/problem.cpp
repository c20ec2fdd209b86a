#include "problem.hpp"

#include <algorithm>
#include <cmath>

#include "dual.hpp"
#include "residual_kernel.hpp"

namespace sfc::superquadric::detail {
namespace {

bool frees_taper(Deformation d) { return d == Deformation::kTaper || d == Deformation::kAll; }
bool frees_bend(Deformation d) { return d == Deformation::kBend || d == Deformation::kAll; }

template <class T>
LocalModel<T> constant_model(const Parameters& p) {
  const Eigen::Vector2d b = bend_vector(p);
  return {p.size[0], p.size[1], p.size[2], p.epsilon1, p.epsilon2, 0.0, 0.0, 0.0,
          p.translation[0], p.translation[1], p.translation[2], p.taper_x, p.taper_y, b.x(), b.y()};
}

template <class T>
void set_flags(LocalModel<T>& m, const Problem& problem, const Parameters& p) {
  m.tapered = frees_taper(problem.deformation) || p.taper_x != 0 || p.taper_y != 0;
  m.bent = frees_bend(problem.deformation) || p.bend_curvature != 0;
}

template <class T>
T free_space_residual(const LocalModel<T>& m, const Vec3<T>& c, Cost cost) {
  const T r = residual_of(m, c, cost);
  return value(r) < 0 ? r : T(0.0);  // only a sample inside the model costs anything
}

template <int N>
void jacobian_n(const Problem& problem, const Parameters& p, const std::vector<int>& active, Eigen::VectorXd& r,
                Eigen::MatrixXd& j) {
  using D = Dual<N>;
  LocalModel<D> m = constant_model<D>(p);
  set_flags(m, problem, p);
  D* slots[kLocalCount] = {&m.a1, &m.a2, &m.a3, &m.e1, &m.e2, &m.wx, &m.wy, &m.wz,
                           &m.tx, &m.ty, &m.tz, &m.kx, &m.ky, &m.bx, &m.by};
  for (int k = 0; k < N; ++k) slots[active[k]]->g[k] = 1;
  const Eigen::Matrix3d r0 = p.rotation_matrix();
  const int n = static_cast<int>(problem.points.size());
  r.resize(problem.residual_count());
  j.resize(problem.residual_count(), N);
  for (int i = 0; i < n; ++i) {
    const D res = residual_of(m, local_to_canonical(m, r0, problem.points[i]), problem.cost);
    const double s = std::sqrt(problem.weights[i]);
    r[i] = s * res.v;
    j.row(i) = s * res.g.transpose();
  }
  const double s = std::sqrt(problem.free_space_weight);
  for (std::size_t i = 0; i < problem.free_space.size(); ++i) {
    const D res = free_space_residual(m, local_to_canonical(m, r0, problem.free_space[i]), problem.cost);
    r[n + i] = s * res.v;
    j.row(n + i) = s * res.g.transpose();
  }
}

// Undeformed model, hand-derived: the hot path of every undeformed fit (several times faster than
// Dual<11>; tests compare the two). Writes the residual and its 11 partials.
double analytic_row(const Parameters& p, const Eigen::Matrix3d& r0, const Eigen::Vector3d& point, Cost cost,
                    double* g) {
  const Eigen::Vector3d c = r0.transpose() * (point - p.translation);
  const double a[3] = {p.size[0], p.size[1], p.size[2]};
  const double e1 = p.epsilon1, e2 = p.epsilon2;
  double l[3], dl_dc[3], dl_da[3];
  for (int i = 0; i < 3; ++i) {
    const double u = std::abs(c[i]) / a[i];
    if (u < kTinyRatio) {
      l[i] = std::log(kTinyRatio);
      dl_dc[i] = dl_da[i] = 0;
    } else {
      l[i] = std::log(u);
      dl_dc[i] = 1 / c[i];
      dl_da[i] = -1 / a[i];
    }
  }
  const double p2 = 2 / e2, p1 = 2 / e1;
  double sx = 0, sa = 0;
  const double A = log_sum_exp(p2 * l[0], p2 * l[1], sx);
  const double sy = 1 - sx;
  const double B = (e2 / e1) * A, C = p1 * l[2];
  const double L = log_sum_exp(B, C, sa);
  const double sz = 1 - sa;
  // dL / d l_i
  const double dl[3] = {sa * p1 * sx, sa * p1 * sy, sz * p1};
  const double dA_de2 = -(2 / (e2 * e2)) * (sx * l[0] + sy * l[1]);
  const double dL_de2 = sa * (A / e1 + (e2 / e1) * dA_de2);
  const double dL_de1 = sa * (-e2 * A / (e1 * e1)) + sz * (-2 * l[2] / (e1 * e1));
  double dr_dc[3], dr_da[3], dr_de1, dr_de2, r;
  if (cost == Cost::kRadial) {
    const double radius = std::sqrt(c.squaredNorm() + 1e-300);
    const double e = std::exp(-0.5 * e1 * L);
    r = radius * (1 - e);
    const double dr_dL = radius * 0.5 * e1 * e;
    for (int i = 0; i < 3; ++i) {
      dr_dc[i] = c[i] / radius * (1 - e) + dr_dL * dl[i] * dl_dc[i];
      dr_da[i] = dr_dL * dl[i] * dl_da[i];
    }
    dr_de1 = radius * 0.5 * L * e + dr_dL * dL_de1;
    dr_de2 = dr_dL * dL_de2;
  } else {
    const double v = std::sqrt(a[0] * a[1] * a[2]);
    const double e = std::exp(e1 * L);
    r = v * (e - 1);
    const double dr_dL = v * e1 * e;
    for (int i = 0; i < 3; ++i) {
      dr_dc[i] = dr_dL * dl[i] * dl_dc[i];
      dr_da[i] = dr_dL * dl[i] * dl_da[i] + 0.5 * r / a[i];
    }
    dr_de1 = v * L * e + dr_dL * dL_de1;
    dr_de2 = dr_dL * dL_de2;
  }
  const Eigen::Vector3d drc(dr_dc[0], dr_dc[1], dr_dc[2]);
  g[kLocalA1] = dr_da[0];
  g[kLocalA2] = dr_da[1];
  g[kLocalA3] = dr_da[2];
  g[kLocalE1] = dr_de1;
  g[kLocalE2] = dr_de2;
  // c(w) = c + c x w  =>  dr/dw = drc^T [c]x = drc x c ;  dc/dt = -R0^T
  const Eigen::Vector3d rot = drc.cross(c);
  g[kLocalRotX] = rot[0];
  g[kLocalRotY] = rot[1];
  g[kLocalRotZ] = rot[2];
  const Eigen::Vector3d dt = -(r0 * drc);
  g[kLocalTx] = dt[0];
  g[kLocalTy] = dt[1];
  g[kLocalTz] = dt[2];
  return r;
}

bool undeformed(const Problem& problem, const Parameters& p) {
  return problem.deformation == Deformation::kNone && p.taper_x == 0 && p.taper_y == 0 && p.bend_curvature == 0;
}

}  // namespace

std::vector<int> Problem::active() const {
  std::vector<int> a;
  for (int i = 0; i <= kLocalTz; ++i) a.push_back(i);
  if (frees_taper(deformation)) a.insert(a.end(), {kLocalTaperX, kLocalTaperY});
  if (frees_bend(deformation)) a.insert(a.end(), {kLocalBendX, kLocalBendY});
  return a;
}

double evaluate_cost(const Problem& problem, const Parameters& p) {
  LocalModel<double> m = constant_model<double>(p);
  set_flags(m, problem, p);
  const Eigen::Matrix3d r0 = p.rotation_matrix();
  double cost = 0;
  for (std::size_t i = 0; i < problem.points.size(); ++i) {
    const double r = residual_of(m, local_to_canonical(m, r0, problem.points[i]), problem.cost);
    cost += problem.weights[i] * r * r;
  }
  double free = 0;
  for (const auto& q : problem.free_space) {
    const double r = free_space_residual(m, local_to_canonical(m, r0, q), problem.cost);
    free += r * r;
  }
  return cost + problem.free_space_weight * free;
}

void evaluate_jacobian(const Problem& problem, const Parameters& p, Eigen::VectorXd& r, Eigen::MatrixXd& j) {
  const auto active = problem.active();
  if (undeformed(problem, p)) {
    const Eigen::Matrix3d r0 = p.rotation_matrix();
    const int n = static_cast<int>(problem.points.size());
    r.resize(problem.residual_count());
    j.resize(problem.residual_count(), 11);
    double g[kLocalCount];
    for (int i = 0; i < n; ++i) {
      const double s = std::sqrt(problem.weights[i]);
      r[i] = s * analytic_row(p, r0, problem.points[i], problem.cost, g);
      for (int k = 0; k < 11; ++k) j(i, k) = s * g[k];
    }
    const double s = std::sqrt(problem.free_space_weight);
    for (std::size_t i = 0; i < problem.free_space.size(); ++i) {
      const double v = analytic_row(p, r0, problem.free_space[i], problem.cost, g);
      r[n + i] = v < 0 ? s * v : 0;
      for (int k = 0; k < 11; ++k) j(n + i, k) = v < 0 ? s * g[k] : 0;
    }
    return;
  }
  switch (active.size()) {
    case 11: return jacobian_n<11>(problem, p, active, r, j);
    case 13: return jacobian_n<13>(problem, p, active, r, j);
    case 15: return jacobian_n<15>(problem, p, active, r, j);
  }
  assert(false && "unexpected number of free parameters");
}

void radial_residuals(const Problem& problem, const Parameters& p, std::vector<double>& out) {
  LocalModel<double> m = constant_model<double>(p);
  set_flags(m, problem, p);
  const Eigen::Matrix3d r0 = p.rotation_matrix();
  out.resize(problem.points.size());
  for (std::size_t i = 0; i < problem.points.size(); ++i)
    out[i] = residual_of(m, local_to_canonical(m, r0, problem.points[i]), Cost::kRadial);
}

void clamp_to_bounds(const Problem& problem, Parameters& p) {
  for (int i = 0; i < 3; ++i) p.size[i] = std::clamp(p.size[i], problem.bounds.min_size, problem.bounds.max_size);
  p.epsilon1 = std::clamp(p.epsilon1, kMinEpsilon, kMaxEpsilon);
  p.epsilon2 = std::clamp(p.epsilon2, kMinEpsilon, kMaxEpsilon);
  p.taper_x = std::clamp(p.taper_x, -1.0, 1.0);
  p.taper_y = std::clamp(p.taper_y, -1.0, 1.0);
  // A bend tighter than this folds the model over itself (centre of bending inside the part) or
  // turns it through more than a half circle.
  const double max_k = std::min(0.9 / std::max(p.size[0], p.size[1]), M_PI / (2 * p.size[2]));
  p.bend_curvature = std::clamp(p.bend_curvature, 0.0, max_k);
}

}  // namespace sfc::superquadric::detail

namespace sfc::superquadric::detail {
double undeformed_residual(const Parameters& params, const Eigen::Vector3d& point, Cost cost, LocalVector& gradient) {
  gradient.setZero();
  return analytic_row(params, params.rotation_matrix(), point, cost, gradient.data());
}
}  // namespace sfc::superquadric::detail
