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
  // Per free-space sample, the point whose line of sight it lies on (its EM weight scales the
  // sample: the ray to an outlier says nothing), or -1 (weight 1); empty: all -1.
  std::vector<int> free_space_source;
  double free_space_weight = 1;
  Cost cost = Cost::kRadial;
  Deformation deformation = Deformation::kNone;
  bool normal_scaled = false;  // radial residual times the ray-normal cosine
  Bounds bounds;

  std::vector<int> active() const;  // free local coordinates, ascending
  /// The weight of free-space sample i: free_space_weight times its source point's weight.
  double free_space_scale(std::size_t i) const {
    const int source = i < free_space_source.size() ? free_space_source[i] : -1;
    return source >= 0 && static_cast<std::size_t>(source) < weights.size() ? free_space_weight * weights[source]
                                                                             : free_space_weight;
  }
  int residual_count() const { return static_cast<int>(points.size() + free_space.size()); }
};

/// Weighted sum of squared residuals (the cost alone, without rows: NLopt's line search).
double evaluate_cost(const Problem& problem, const Parameters& params);

/// The residuals at one parameter set and their derivatives, unweighted: points first, then the
/// free-space samples (zero, with a zero row, where a sample is outside the model). A solver
/// linearizes each trial step once: its cost under any weights, and if the step is taken, the
/// next normal equations after the E-step, come from the same evaluation.
struct Linearization {
  Eigen::VectorXd residuals;
  Eigen::MatrixXd rows;  // one per residual, in the active local coordinates (11 when undeformed)
};
void linearize(const Problem& problem, const Parameters& params, Linearization& out);
/// Sum of the squared residuals under the problem's current weights.
double weighted_cost(const Problem& problem, const Linearization& lin);

// Normal equations of at most 15 unknowns.
using NormalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kLocalCount, kLocalCount>;
using NormalVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kLocalCount, 1>;
/// J^T W J and J^T W r under the problem's current weights; returns the weighted cost.
double normal_equations(const Problem& problem, const Linearization& lin, NormalMatrix& jtj, NormalVector& jtr);
/// Weighted residuals r (sqrt(w) r_i) and Jacobian in the active local coordinates.
void evaluate_jacobian(const Problem& problem, const Parameters& params, Eigen::VectorXd& r, Eigen::MatrixXd& j);
/// Signed radial residuals of the problem's points (EM statistics).
void radial_residuals(const Problem& problem, const Parameters& params, std::vector<double>& out);
/// Residuals of the free-space samples: their (negative) depth inside the model, 0 outside.
void free_space_residuals(const Problem& problem, const Parameters& params, std::vector<double>& out);

/// Mean, median, p95, rms and max of |d| (residual_statistics from residuals already computed).
ResidualStatistics statistics_of_residuals(std::vector<double> d);

/// Keeps every parameter within the model's and the problem's bounds.
void clamp_to_bounds(const Problem& problem, Parameters& params);

}  // namespace sfc::superquadric::detail
