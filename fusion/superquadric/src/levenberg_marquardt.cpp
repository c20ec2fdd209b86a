#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "solver.hpp"

namespace sfc::superquadric::detail {
namespace {

double ellipsoid_area(const Eigen::Vector3d& a) {
  // Knud Thomsen's approximation: a normalising constant for the surface density, 1 % is plenty.
  const double p = 1.6075;
  const double ab = std::pow(a[0] * a[1], p), ac = std::pow(a[0] * a[2], p), bc = std::pow(a[1] * a[2], p);
  return 4 * M_PI * std::pow((ab + ac + bc) / 3, 1 / p);
}

double rms_radial(const Problem& problem, const std::vector<double>& d) {
  double sum = 0, wsum = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    sum += problem.weights[i] * d[i] * d[i];
    wsum += problem.weights[i];
  }
  return wsum > 0 ? std::sqrt(sum / wsum) : 0;
}

// Whether local coordinate c (a size or a shape exponent) sits on its bound with a step `step`
// that would leave the box.
bool at_bound_outwards(const Problem& problem, const Parameters& p, int c, double step) {
  auto pinned = [&](double v, double lo, double hi) { return (v <= lo && step < 0) || (v >= hi && step > 0); };
  switch (c) {
    case kLocalA1: case kLocalA2: case kLocalA3:
      return pinned(p.size[c - kLocalA1], problem.bounds.min_size, problem.bounds.max_size);
    case kLocalE1: return pinned(p.epsilon1, kMinEpsilon, kMaxEpsilon);
    case kLocalE2: return pinned(p.epsilon2, kMinEpsilon, kMaxEpsilon);
    // Not the tapers: held at +-1, plate-like parts (a floor pan) settled into a different
    // fully tapered box from scan to scan, and the anomaly check compares those fits.
    default: return false;
  }
}

}  // namespace

double model_area(const Parameters& params) { return ellipsoid_area(params.size); }

double inlier_probability(const OutlierModel& m, const Parameters& params, double radial) {
  return inlier_probability(m, ellipsoid_area(params.size), radial);
}

double inlier_probability(const OutlierModel& m, double area, double radial) {
  const double inlier = (1 - m.outlier_prior) * std::exp(-0.5 * radial * radial / (m.sigma * m.sigma)) /
                        (std::sqrt(2 * M_PI) * m.sigma * area);
  const double outlier = m.outlier_prior / m.volume;
  return inlier / (inlier + outlier + 1e-300);
}

void update_weights(Problem& problem, const Parameters& params, OutlierModel& m) {
  if (!m.enabled) return;
  std::vector<double> d;
  radial_residuals(problem, params, d);
  update_weights(problem, params, d, m);
}

void update_weights(Problem& problem, const Parameters& params, const std::vector<double>& d, OutlierModel& m) {
  if (!m.enabled) return;
  if (m.sigma <= 0) {
    // First E-step: a robust scale (median absolute residual) instead of the previous weights.
    std::vector<double> a(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) a[i] = std::abs(d[i]);
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    m.sigma = std::max(1.4826 * a[a.size() / 2], m.min_sigma);
  }
  double wsum = 0, d2 = 0;
  const double area = ellipsoid_area(params.size);
  for (std::size_t i = 0; i < d.size(); ++i) {
    problem.weights[i] = inlier_probability(m, area, d[i]);
    wsum += problem.weights[i];
    d2 += problem.weights[i] * d[i] * d[i];
  }
  if (wsum > 0) m.sigma = std::max(std::sqrt(d2 / wsum), m.min_sigma);
  m.outlier_prior = std::clamp(1 - wsum / d.size(), 0.01, 0.9);
}

SolveOutcome levenberg_marquardt(Problem& problem, const Parameters& start, OutlierModel& outliers,
                                 const SolveControl& control) {
  SolveOutcome out{start, 0, 0, "iteration limit"};
  Parameters& p = out.parameters;
  clamp_to_bounds(problem, p);
  const auto active = problem.active();
  const int n = static_cast<int>(active.size());
  // One linearization per trial step: if the step is taken, the next iteration's E-step and
  // normal equations reuse it (with the radial cost the E-step takes the residuals the cost is
  // made of; with Solina's it needs the radial ones separately).
  const bool reuse = problem.cost == Cost::kRadial;
  const int point_count = static_cast<int>(problem.points.size());
  Linearization at_p, at_trial;
  linearize(problem, p, at_p);
  std::vector<double> radial;
  auto radial_at_p = [&]() -> const std::vector<double>& {
    if (reuse) radial.assign(at_p.residuals.data(), at_p.residuals.data() + point_count);
    else radial_residuals(problem, p, radial);
    return radial;
  };
  NormalMatrix h, a;
  NormalVector g, delta;
  double lambda = 1e-3;
  int small_steps = 0;
  for (int it = 0; it < control.max_iterations; ++it) {
    if (outliers.enabled) update_weights(problem, p, radial_at_p(), outliers);
    const double cost = normal_equations(problem, at_p, h, g);
    const double diag_floor = 1e-9 * std::max(1e-300, h.diagonal().maxCoeff());
    bool accepted = false;
    double step_norm = 0;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      a = h;
      for (int k = 0; k < n; ++k) a(k, k) += lambda * std::max(h(k, k), diag_floor);
      delta = a.ldlt().solve(-g);
      // Active bounds: a coordinate at its bound whose step points outwards is held fixed and
      // the step solved again without it. Clamping such a step instead makes it a poor one that
      // LM rejects, so every iteration would cost a failed trial and a larger lambda (a shape at
      // e = 0.1 or 1.9 then crawls to convergence).
      bool held = false;
      NormalVector rhs = -g;
      for (int k = 0; k < n; ++k) {
        if (!at_bound_outwards(problem, p, active[k], delta[k])) continue;
        a.row(k).setZero();
        a.col(k).setZero();
        a(k, k) = 1;
        rhs[k] = 0;
        held = true;
      }
      if (held) delta = a.ldlt().solve(rhs);
      LocalVector full = LocalVector::Zero();
      for (int k = 0; k < n; ++k) full[active[k]] = delta[k];
      if (!full.allFinite()) {
        lambda *= 10;
        continue;
      }
      Parameters trial = retract(p, full);
      clamp_to_bounds(problem, trial);
      linearize(problem, trial, at_trial);
      const double trial_cost = weighted_cost(problem, at_trial);
      if (trial_cost < cost) {
        step_norm = full.norm();
        p = trial;
        out.cost = trial_cost;
        std::swap(at_p, at_trial);
        lambda = std::max(lambda / 3, 1e-9);
        accepted = true;
      } else {
        lambda *= 4;
      }
    }
    ++out.iterations;
    if (control.iteration_counter) ++*control.iteration_counter;
    if (control.on_iteration && *control.on_iteration) {
      IterationReport report{control.iteration_counter ? *control.iteration_counter : it + 1, control.start,
                             accepted ? out.cost : cost, &p};
      if (!(*control.on_iteration)(report)) {
        out.stop_reason = "stopped by callback";
        break;
      }
    }
    if (!accepted) {
      out.cost = cost;
      out.stop_reason = "converged";
      break;
    }
    if (control.error_threshold > 0 && rms_radial(problem, radial_at_p()) < control.error_threshold) {
      out.stop_reason = "error threshold";
      break;
    }
    // Converged when steps no longer move the surface or the cost stalls (relative to the cost
    // itself, so clean and noisy data stop alike).
    const bool stalled = out.cost > cost * (1 - control.relative_tolerance);
    small_steps = (stalled || step_norm < 1e-7 * (1 + p.size.maxCoeff())) ? small_steps + 1 : 0;
    if (small_steps >= 2) {
      out.stop_reason = "converged";
      break;
    }
  }
  if (out.iterations == 0) out.cost = weighted_cost(problem, at_p);
  return out;
}

}  // namespace sfc::superquadric::detail
