// NLopt's L-BFGS (bound-constrained) on the same weighted cost as LM. Variables are local
// coordinates around the start; the rotation's gradient is carried through the right Jacobian of
// SO(3) so the gradient is exact away from the start as well.
#include <cmath>

#include <Eigen/Geometry>
#include <nlopt.hpp>

#include "solver.hpp"

namespace sfc::superquadric::detail {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t < 1e-8) return Eigen::Matrix3d::Identity() - 0.5 * skew(w);
  const Eigen::Matrix3d s = skew(w);
  return Eigen::Matrix3d::Identity() - (1 - std::cos(t)) / (t * t) * s + (t - std::sin(t)) / (t * t * t) * s * s;
}

struct Context {
  Problem* problem;
  Parameters origin;
  std::vector<int> active;
  int evaluations = 0;
};

Parameters at(const Context& c, const std::vector<double>& x) {
  LocalVector full = LocalVector::Zero();
  for (std::size_t k = 0; k < c.active.size(); ++k) full[c.active[k]] = x[k];
  return retract(c.origin, full);
}

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  ++c.evaluations;
  const Parameters p = at(c, x);
  if (grad.empty()) return evaluate_cost(*c.problem, p);
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  evaluate_jacobian(*c.problem, p, r, j);
  Eigen::VectorXd g = 2 * j.transpose() * r;
  // Rotation entries are local coordinates at p; chain to the origin's coordinates.
  const Eigen::Vector3d w(x[kLocalRotX], x[kLocalRotY], x[kLocalRotZ]);
  g.segment<3>(kLocalRotX) = right_jacobian(w).transpose() * g.segment<3>(kLocalRotX).eval();
  for (std::size_t k = 0; k < grad.size(); ++k) grad[k] = g[k];
  return r.squaredNorm();
}

}  // namespace

SolveOutcome nlopt_lbfgs(Problem& problem, const Parameters& start, OutlierModel& outliers,
                         const SolveControl& control) {
  SolveOutcome out{start, 0, 0, "iteration limit"};
  clamp_to_bounds(problem, out.parameters);
  const auto active = problem.active();
  // EM rounds, each a short bounded L-BFGS run from the current estimate.
  const int rounds = std::max(1, control.max_iterations / 10);
  for (int round = 0; round < rounds; ++round) {
    update_weights(problem, out.parameters, outliers);
    Context c{&problem, out.parameters, active};
    const int n = static_cast<int>(active.size());
    nlopt::opt opt(nlopt::LD_LBFGS, n);
    std::vector<double> lo(n, -HUGE_VAL), hi(n, HUGE_VAL);
    const Parameters& o = out.parameters;
    const Eigen::Vector2d b = o.bend_curvature * Eigen::Vector2d(std::cos(o.bend_angle), std::sin(o.bend_angle));
    for (int k = 0; k < n; ++k) {
      const int a = active[k];
      if (a <= kLocalA3) { lo[k] = problem.bounds.min_size - o.size[a]; hi[k] = problem.bounds.max_size - o.size[a]; }
      if (a == kLocalE1) { lo[k] = kMinEpsilon - o.epsilon1; hi[k] = kMaxEpsilon - o.epsilon1; }
      if (a == kLocalE2) { lo[k] = kMinEpsilon - o.epsilon2; hi[k] = kMaxEpsilon - o.epsilon2; }
      if (a == kLocalTaperX) { lo[k] = -1 - o.taper_x; hi[k] = 1 - o.taper_x; }
      if (a == kLocalTaperY) { lo[k] = -1 - o.taper_y; hi[k] = 1 - o.taper_y; }
      if (a == kLocalBendX || a == kLocalBendY) {  // the curvature limit itself is applied after the run
        const double kmax = 1 / std::max(o.size[0], o.size[1]);
        lo[k] = -kmax - b[a - kLocalBendX];
        hi[k] = kmax - b[a - kLocalBendX];
      }
    }
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(objective, &c);
    opt.set_maxeval(12);
    opt.set_ftol_rel(1e-9);
    std::vector<double> x(n, 0.0);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // NLopt throws on roundoff-limited stops; x holds the best point found so far.
    }
    Parameters next = at(c, x);
    clamp_to_bounds(problem, next);
    const double cost = evaluate_cost(problem, next);
    out.iterations += c.evaluations;
    if (control.iteration_counter) *control.iteration_counter += 1;
    if (control.on_iteration && *control.on_iteration) {
      IterationReport report{control.iteration_counter ? *control.iteration_counter : round + 1, control.start, cost, &next};
      if (!(*control.on_iteration)(report)) {
        out.parameters = next;
        out.cost = cost;
        out.stop_reason = "stopped by callback";
        return out;
      }
    }
    const bool improved = cost < evaluate_cost(problem, out.parameters) * (1 - 1e-9);
    if (improved) {
      out.parameters = next;
    }
    out.cost = evaluate_cost(problem, out.parameters);
    if (!improved) {
      out.stop_reason = "converged";
      break;
    }
  }
  return out;
}

}  // namespace sfc::superquadric::detail
