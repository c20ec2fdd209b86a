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
  m.normal_scaled = problem.normal_scaled;
}

template <class T>
T free_space_residual(const LocalModel<T>& m, const Vec3<T>& c, Cost cost) {
  const T r = residual_of(m, c, cost);
  return value(r) < 0 ? r : T(0.0);  // only a sample inside the model costs anything
}

template <int N>
// Unweighted residuals and rows through Dual<N>: the automatic reference for the hand-derived rows.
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
    r[i] = res.v;
    j.row(i) = res.g.transpose();
  }
  for (std::size_t i = 0; i < problem.free_space.size(); ++i) {
    const D res = free_space_residual(m, local_to_canonical(m, r0, problem.free_space[i]), problem.cost);
    r[n + i] = res.v;
    j.row(n + i) = res.g.transpose();
  }
}

// Undeformed model, hand-derived: the hot path of every undeformed fit (several times faster than
// Dual<11>; tests compare the two). Writes the residual and its 11 partials.
// The rotation and translation entries of a row, from the residual's gradient drc with respect to
// the canonical point c = R0^T (x - t): c(w) = c + c x w  =>  dr/dw = drc x c ;  dc/dt = -R0^T.
void pose_gradient(const Eigen::Matrix3d& r0, const Eigen::Vector3d& c, const Eigen::Vector3d& drc, double* g) {
  const Eigen::Vector3d rot = drc.cross(c);
  g[kLocalRotX] = rot[0];
  g[kLocalRotY] = rot[1];
  g[kLocalRotZ] = rot[2];
  const Eigen::Vector3d dt = -(r0 * drc);
  g[kLocalTx] = dt[0];
  g[kLocalTy] = dt[1];
  g[kLocalTz] = dt[2];
}

// The residual at a canonical point c of the undeformed model: fills the size and shape entries of
// g and the gradient with respect to c (drc); shared by the undeformed and the deformed rows.
double canonical_row(const Parameters& p, const Eigen::Vector3d& c, Cost cost, double* g, Eigen::Vector3d& drc_out) {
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
  drc_out = Eigen::Vector3d(dr_dc[0], dr_dc[1], dr_dc[2]);
  g[kLocalA1] = dr_da[0];
  g[kLocalA2] = dr_da[1];
  g[kLocalA3] = dr_da[2];
  g[kLocalE1] = dr_de1;
  g[kLocalE2] = dr_de2;
  return r;
}

double analytic_row(const Parameters& p, const Eigen::Matrix3d& r0, const Eigen::Vector3d& point, Cost cost,
                    double* g) {
  const Eigen::Vector3d c = r0.transpose() * (point - p.translation);
  Eigen::Vector3d drc;
  const double r = canonical_row(p, c, cost, g, drc);
  pose_gradient(r0, c, drc, g);
  return r;
}

// A deformed model's row (plain radial or Solina residual), hand-chained: the pose gives
// q = R0^T (x - t); unbending u(q, b) is differentiated with a 5-partial dual (its three inputs
// and the bending vector: a few dozen operations); untapering c(u, a3, kx, ky) by hand; the
// residual at c by canonical_row. Several times cheaper than carrying 15 partials through every
// operation of the model (Dual<15>); tests compare the two.
struct DeformedModel {
  bool tapered = false, bent = false;
  double bx = 0, by = 0;
};

double deformed_row(const Parameters& p, const Eigen::Matrix3d& r0, const DeformedModel& m, const Eigen::Vector3d& point,
                    Cost cost, double* g) {
  const Eigen::Vector3d q0 = r0.transpose() * (point - p.translation);
  Eigen::Vector3d u = q0;
  Eigen::Matrix<double, 3, 5> du;  // d u / d (q0, bx, by)
  if (m.bent) {
    using D5 = Dual<5>;
    const Vec3<D5> q{D5::variable(q0.x(), 0), D5::variable(q0.y(), 1), D5::variable(q0.z(), 2)};
    const Vec3<D5> v = unbend(q, D5::variable(m.bx, 3), D5::variable(m.by, 4));
    u = {v.x.v, v.y.v, v.z.v};
    du.row(0) = v.x.g.transpose();
    du.row(1) = v.y.g.transpose();
    du.row(2) = v.z.g.transpose();
  } else {
    du.setZero();
    du.leftCols<3>().setIdentity();
  }
  Eigen::Vector3d c = u;
  Eigen::Matrix3d dc_du = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dc_da3 = Eigen::Vector3d::Zero();
  double dcx_dkx = 0, dcy_dky = 0;
  if (m.tapered) {
    // c = (u_x / fx, u_y / fy, u_z),  f = k u_z / a3 + 1 (clamped at 1e-3 as untaper does).
    const double a3 = p.size[2];
    const double k[2] = {p.taper_x, p.taper_y};
    for (int i = 0; i < 2; ++i) {
      const double f = k[i] * u.z() / a3 + 1;
      if (f < 1e-3) {
        c[i] = u[i] / 1e-3;
        dc_du(i, i) = 1 / 1e-3;
        continue;
      }
      c[i] = u[i] / f;
      dc_du(i, i) = 1 / f;
      const double df = -u[i] / (f * f);  // d c_i / d f
      dc_du(i, 2) = df * k[i] / a3;
      dc_da3[i] = df * (-k[i] * u.z() / (a3 * a3));
      (i == 0 ? dcx_dkx : dcy_dky) = df * u.z() / a3;
    }
  }
  Eigen::Vector3d drc;
  const double r = canonical_row(p, c, cost, g, drc);
  g[kLocalA3] += drc.dot(dc_da3);
  g[kLocalTaperX] = drc[0] * dcx_dkx;
  g[kLocalTaperY] = drc[1] * dcy_dky;
  const Eigen::Vector3d dru = dc_du.transpose() * drc;
  const Eigen::Matrix<double, 5, 1> drqb = du.transpose() * dru;
  g[kLocalBendX] = drqb[3];
  g[kLocalBendY] = drqb[4];
  pose_gradient(r0, q0, drqb.head<3>(), g);
  return r;
}

// Distance from the canonical point c to the model's box and, with g, its row (sizes and pose).
double box_row(const Parameters& p, const Eigen::Matrix3d& r0, const Eigen::Vector3d& c, double* g) {
  Eigen::Vector3d e;
  for (int i = 0; i < 3; ++i) e[i] = std::max(std::abs(c[i]) - p.size[i], 0.0);
  const double d = e.norm();
  if (!g || d <= 0) return d;
  Eigen::Vector3d drc;
  for (int i = 0; i < 3; ++i) {
    drc[i] = (c[i] < 0 ? -e[i] : e[i]) / d;
    g[kLocalA1 + i] = -e[i] / d;
  }
  g[kLocalE1] = g[kLocalE2] = 0;
  pose_gradient(r0, c, drc, g);
  return d;
}

// The normal-scaled radial residual d = N / G of model_math.hpp (N = 1 - F^(-e1/2),
// G = |(S_i / c_i)|), hand-derived for an undeformed model: derivatives are first taken along
// the five primitive inputs (the three log ratios l_i, e1, e2), then chained to c, a, w, t.
double analytic_row_normal(const Parameters& p, const Eigen::Matrix3d& r0, const Eigen::Vector3d& point, double* g) {
  const Eigen::Vector3d c = r0.transpose() * (point - p.translation);
  const double a[3] = {p.size[0], p.size[1], p.size[2]};
  const double e1 = p.epsilon1, e2 = p.epsilon2;
  double l[3];
  bool live[3];
  for (int i = 0; i < 3; ++i) {
    const double u = std::abs(c[i]) / a[i];
    live[i] = u >= kTinyRatio;
    l[i] = std::log(live[i] ? u : kTinyRatio);
  }
  const double p2 = 2 / e2, p1 = 2 / e1, ratio = e2 / e1;
  double sx = 0, sa = 0;
  const double A = log_sum_exp(p2 * l[0], p2 * l[1], sx);
  const double sy = 1 - sx;
  const double B = ratio * A, C = p1 * l[2];
  const double L = log_sum_exp(B, C, sa);
  const double sz = 1 - sa;
  const double S[3] = {sa * sx, sa * sy, sz};
  double gi[3], G2 = 1e-300;
  for (int i = 0; i < 3; ++i) {
    gi[i] = live[i] ? S[i] / c[i] : 0;
    G2 += gi[i] * gi[i];
  }
  const double G = std::sqrt(G2);
  const double E = std::exp(-0.5 * e1 * L);
  const double N = 1 - E;
  // Outside, the box distance where it is the larger bound (model_math.hpp).
  const double box = N > 0 ? box_row(p, r0, c, nullptr) : 0;
  if (std::sqrt(c.squaredNorm() + 1e-300) * G * kMinNormalCosine > 1) {
    // Cosine floor (model_math.hpp): the plain radial row, scaled.
    const double r = kMinNormalCosine * analytic_row(p, r0, point, Cost::kRadial, g);
    if (N > 0 && box > r) return box_row(p, r0, c, g);
    for (int k = 0; k <= kLocalTz; ++k) g[k] *= kMinNormalCosine;
    return r;
  }
  if (N > 0 && box > N / G) return box_row(p, r0, c, g);
  const double d = N / G;
  // dd along each primitive input k = l0, l1, l2, e1, e2: first the differentials of B, C and
  // sx (each direction touches only a few), then the common chain through L, sa, G and N.
  const double c_inv[3] = {live[0] ? 1 / c[0] : 0, live[1] ? 1 / c[1] : 0, live[2] ? 1 / c[2] : 0};
  const double inv_g = 1 / G;
  const double sxy = sx * sy, dp2 = -p2 / e2;
  const double dB[5] = {ratio * p2 * sx, ratio * p2 * sy, 0, -A * ratio / e1,
                        ratio * (sx * l[0] + sy * l[1]) * dp2 + A / e1};
  const double dC[5] = {0, 0, p1, -l[2] * p1 / e1, 0};
  const double dsx[5] = {sxy * p2, -sxy * p2, 0, 0, sxy * (l[0] - l[1]) * dp2};
  const double de1[5] = {0, 0, 0, 1, 0};
  double dd[5];
  for (int k = 0; k < 5; ++k) {
    const double dL = sa * dB[k] + sz * dC[k];
    const double dsa = sa * sz * (dB[k] - dC[k]);
    const double dG = (gi[0] * (dsa * sx + sa * dsx[k]) * c_inv[0] + gi[1] * (dsa * sy - sa * dsx[k]) * c_inv[1] -
                       gi[2] * dsa * c_inv[2]) * inv_g;
    const double dN = 0.5 * E * (L * de1[k] + e1 * dL);
    dd[k] = (dN - d * dG) * inv_g;
  }
  double drc[3];
  for (int i = 0; i < 3; ++i) {
    // Through l_i and through c_i's own appearance in g_i = S_i / c_i.
    drc[i] = (dd[i] + d * gi[i] * gi[i] / G2) * c_inv[i];
    g[kLocalA1 + i] = live[i] ? -dd[i] / a[i] : 0;
  }
  g[kLocalE1] = dd[3];
  g[kLocalE2] = dd[4];
  pose_gradient(r0, c, Eigen::Vector3d(drc[0], drc[1], drc[2]), g);
  return d;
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
  for (std::size_t i = 0; i < problem.free_space.size(); ++i) {
    const double r = free_space_residual(m, local_to_canonical(m, r0, problem.free_space[i]), problem.cost);
    free += problem.free_space_scale(i) * r * r;
  }
  return cost + free;
}

void linearize(const Problem& problem, const Parameters& p, Linearization& out) {
  const int n = static_cast<int>(problem.points.size());
  const int m = problem.residual_count();
  const bool plain = undeformed(problem, p);
  const bool normal = problem.normal_scaled && problem.cost == Cost::kRadial;
  const auto active = problem.active();
  if (!plain && normal) {
    // The normal-scaled residual of a deformed model has no hand-derived row: automatic.
    switch (active.size()) {
      case 11: jacobian_n<11>(problem, p, active, out.residuals, out.rows); break;
      case 13: jacobian_n<13>(problem, p, active, out.residuals, out.rows); break;
      case 15: jacobian_n<15>(problem, p, active, out.residuals, out.rows); break;
      default: assert(false && "unexpected number of free parameters");
    }
    return;
  }
  const Eigen::Matrix3d r0 = p.rotation_matrix();
  DeformedModel dm;
  if (!plain) {
    LocalModel<double> flags = constant_model<double>(p);
    set_flags(flags, problem, p);
    dm.tapered = flags.tapered;
    dm.bent = flags.bent;
    const Eigen::Vector2d b = bend_vector(p);
    dm.bx = b.x();
    dm.by = b.y();
  }
  // An undeformed row has the 11 leading local coordinates; a deformed one picks the active ones.
  const int k_count = plain ? 11 : static_cast<int>(active.size());
  out.residuals.resize(m);
  out.rows.resize(m, k_count);
  double g[kLocalCount];
  auto row = [&](const Eigen::Vector3d& x) {
    if (!plain) return deformed_row(p, r0, dm, x, problem.cost, g);
    return normal ? analytic_row_normal(p, r0, x, g) : analytic_row(p, r0, x, problem.cost, g);
  };
  auto store = [&](int i, double r) {
    out.residuals[i] = r;
    if (plain) {
      for (int k = 0; k < 11; ++k) out.rows(i, k) = g[k];
    } else {
      for (int k = 0; k < k_count; ++k) out.rows(i, k) = g[active[k]];
    }
  };
  for (int i = 0; i < n; ++i) store(i, row(problem.points[i]));
  for (std::size_t i = 0; i < problem.free_space.size(); ++i) {
    // Only a sample inside the model costs anything.
    const double r = row(problem.free_space[i]);
    if (r < 0) {
      store(n + static_cast<int>(i), r);
    } else {
      out.residuals[n + i] = 0;
      out.rows.row(n + i).setZero();
    }
  }
}

namespace {

// sqrt of each residual's weight: EM responsibilities for points, the free-space weight after.
void residual_scales(const Problem& problem, Eigen::VectorXd& s) {
  const int n = static_cast<int>(problem.points.size());
  s.resize(problem.residual_count());
  for (int i = 0; i < n; ++i) s[i] = std::sqrt(problem.weights[i]);
  for (std::size_t i = 0; i < problem.free_space.size(); ++i) s[n + static_cast<int>(i)] = std::sqrt(problem.free_space_scale(i));
}

}  // namespace

double weighted_cost(const Problem& problem, const Linearization& lin) {
  const int n = static_cast<int>(problem.points.size());
  double cost = 0;
  for (int i = 0; i < n; ++i) cost += problem.weights[i] * lin.residuals[i] * lin.residuals[i];
  for (std::size_t i = 0; i < problem.free_space.size(); ++i) {
    const double r = lin.residuals[n + static_cast<int>(i)];
    cost += problem.free_space_scale(i) * r * r;
  }
  return cost;
}

double normal_equations(const Problem& problem, const Linearization& lin, NormalMatrix& jtj, NormalVector& jtr) {
  thread_local Eigen::VectorXd scale, values;
  thread_local Eigen::MatrixXd scaled;
  residual_scales(problem, scale);
  values = scale.cwiseProduct(lin.residuals);
  scaled = lin.rows.array().colwise() * scale.array();
  const int k = static_cast<int>(lin.rows.cols());
  jtj.resize(k, k);
  if (k == 11) {
    // Fixed width for undeformed models (the common case): Eigen's cheaper product.
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 11>> j(scaled.data(), scaled.rows(), 11);
    jtj.noalias() = j.transpose() * j;
    jtr.noalias() = j.transpose() * values;
  } else {
    jtj.noalias() = scaled.transpose() * scaled;
    jtr.noalias() = scaled.transpose() * values;
  }
  return values.squaredNorm();
}

void evaluate_jacobian(const Problem& problem, const Parameters& p, Eigen::VectorXd& r, Eigen::MatrixXd& j) {
  Linearization lin;
  linearize(problem, p, lin);
  Eigen::VectorXd scale;
  residual_scales(problem, scale);
  r = scale.cwiseProduct(lin.residuals);
  j = lin.rows.array().colwise() * scale.array();
}

void radial_residuals(const Problem& problem, const Parameters& p, std::vector<double>& out) {
  LocalModel<double> m = constant_model<double>(p);
  set_flags(m, problem, p);
  const Eigen::Matrix3d r0 = p.rotation_matrix();
  out.resize(problem.points.size());
  for (std::size_t i = 0; i < problem.points.size(); ++i)
    out[i] = residual_of(m, local_to_canonical(m, r0, problem.points[i]), Cost::kRadial);
}

void free_space_residuals(const Problem& problem, const Parameters& p, std::vector<double>& out) {
  LocalModel<double> m = constant_model<double>(p);
  set_flags(m, problem, p);
  const Eigen::Matrix3d r0 = p.rotation_matrix();
  out.resize(problem.free_space.size());
  for (std::size_t i = 0; i < problem.free_space.size(); ++i)
    out[i] = free_space_residual(m, local_to_canonical(m, r0, problem.free_space[i]), problem.cost);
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
double deformed_residual(const Parameters& params, const Eigen::Vector3d& point, Cost cost, LocalVector& gradient) {
  gradient.setZero();
  DeformedModel m;
  m.tapered = m.bent = true;
  const Eigen::Vector2d b = bend_vector(params);
  m.bx = b.x();
  m.by = b.y();
  return deformed_row(params, params.rotation_matrix(), m, point, cost, gradient.data());
}
double undeformed_normal_scaled_residual(const Parameters& params, const Eigen::Vector3d& point, LocalVector& gradient) {
  gradient.setZero();
  return analytic_row_normal(params, params.rotation_matrix(), point, gradient.data());
}
}  // namespace sfc::superquadric::detail
