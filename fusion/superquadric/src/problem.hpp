// The least-squares problem the solvers work on: the points in use with their EM weights, the
// free-space samples from a viewpoint, which local coordinates are free, and the bounds.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "sfc/superquadric/cost.hpp"
#include "sfc/superquadric/model.hpp"
#include "sfc/superquadric/statistics.hpp"

namespace sfc::superquadric::detail {

struct Bounds {
  double min_size = 1e-3, max_size = 1e3;
};

struct Problem {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;              // per point, EM responsibilities (1 without the outlier model)
  std::vector<Eigen::Vector3d> free_space;  // must be outside the model
  double free_space_weight = 1;
  Cost cost = Cost::kRadial;
  Deformation deformation = Deformation::kNone;
  bool normal_scaled = false;  // radial residual times the ray-normal cosine
  Bounds bounds;

  std::vector<int> active() const;  // free local coordinates, ascending
  int residual_count() const { return static_cast<int>(points.size() + free_space.size()); }
};

/// Weighted sum of squared residuals; with `residuals`, also the unweighted residual of every
/// point (not the free-space samples), which the next E-step can reuse.
double evaluate_cost(const Problem& problem, const Parameters& params, std::vector<double>* residuals = nullptr);

// Normal equations of at most 15 unknowns, without heap allocation.
using NormalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kLocalCount, kLocalCount>;
using NormalVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kLocalCount, 1>;
/// J^T J and J^T r of the weighted residuals in the active local coordinates, accumulated row by
/// row (J is never stored); returns the weighted cost.
double normal_equations(const Problem& problem, const Parameters& params, NormalMatrix& jtj, NormalVector& jtr);
/// Weighted residuals r (sqrt(w) r_i) and Jacobian in the active local coordinates.
void evaluate_jacobian(const Problem& problem, const Parameters& params, Eigen::VectorXd& r, Eigen::MatrixXd& j);
/// Signed radial residuals of the problem's points (EM statistics).
void radial_residuals(const Problem& problem, const Parameters& params, std::vector<double>& out);

/// Mean, median, p95, rms and max of |d| (residual_statistics from residuals already computed).
ResidualStatistics statistics_of_residuals(std::vector<double> d);

/// Keeps every parameter within the model's and the problem's bounds.
void clamp_to_bounds(const Problem& problem, Parameters& params);

}  // namespace sfc::superquadric::detail
