#include "sfc/superquadric/fit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include "density_filter.hpp"
#include "initialize.hpp"
#include "normal_convergence.hpp"
#include "sfc/superquadric/canonicalize.hpp"
#include "solver.hpp"

namespace sfc::superquadric {
namespace {

std::string violated(const std::string& what, double value, const std::string& constraint) {
  std::ostringstream s;
  s << "FitOptions." << what << " = " << value << ". Violated constraint: " << constraint;
  return s.str();
}

// Refinement runs on this many of the points in use, then polishes on all of them for at most
// kPolishIterations (a quarter of the iteration limit when that is smaller).
constexpr std::size_t kCoarsePoints = 160;
constexpr int kPolishIterations = 8;
// RMS of the best residuals (the score) below this fraction of the part's size: an exact fit.
constexpr double kExactFit = 1e-3;
// The dense core: points whose mean distance to their 8 nearest neighbours is at most this many
// times the median one. On the 40 % outlier benchmark (300 trials) 1.6 kept the most fits right
// (seed 2026: 1.2 92 %, 1.4 91 %, 1.6 94 %, 2 89 %, 3 83 %; seed 7: 1.6 88 %, 2 86 %); the views
// without outliers change little from 2 down to 1.6 and lose a few % below, as patch borders thin.
constexpr double kDenseFactor = 1.6;

// The wider search (step 4 of the fit) runs when more than this share of the scored points lie
// beyond 4 robust standard deviations of the fit's residuals, and refines this many starts.
// Shares of 0.03 and 0.05 gave the same successes over 300 trials; 0.05 runs it less often on
// outlier-laden views (0.08: half views 94 %). 8 refined: half views 95 % (4: 94 %, 16: 95 %).
constexpr double kUnexplainedShare = 0.05;
constexpr std::size_t kWiderRefined = 8;

// The share of `problem`'s points whose residual under `params` exceeds 4 robust standard
// deviations (1.4826 x the median absolute residual, at least `floor`): points the fit does not
// explain, as opposed to its noise.
double unexplained_share(const detail::Problem& problem, const Parameters& params, double floor) {
  std::vector<double> r;
  detail::radial_residuals(problem, params, r);
  if (r.empty()) return 0;
  for (double& v : r) v = std::abs(v);
  std::vector<double> sorted = r;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double limit = 4 * std::max(1.4826 * sorted[sorted.size() / 2], floor);
  return static_cast<double>(std::count_if(r.begin(), r.end(), [&](double v) { return v > limit; })) /
         static_cast<double>(r.size());
}

std::size_t free_parameter_count(Deformation d) {
  return d == Deformation::kNone ? 11 : d == Deformation::kAll ? 15 : 13;
}

void check_points(std::span<const Eigen::Vector3d> points, const FitOptions& options) {
  const std::size_t needed = free_parameter_count(options.deformation);
  if (points.size() < needed) {
    throw FitError("superquadric fit: got " + std::to_string(points.size()) + " points. Violated constraint: at least " +
                   std::to_string(needed) + " points (one per free parameter with deformation '" +
                   std::string(to_string(options.deformation)) + "')");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream s;
      s << "superquadric fit: point " << i << " is (" << points[i].x() << ", " << points[i].y() << ", "
        << points[i].z() << "). Violated constraint: every coordinate finite";
      throw FitError(s.str());
    }
  }
}

// Indices of a random subset of `count` of n items, in random order (all of them, in order, when
// n <= count).
std::vector<std::size_t> subsample_indices(std::size_t n, std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  if (n > 8 * count) {
    // A large part (a floor pan has 200,000 points): draw distinct indices (Floyd's algorithm)
    // instead of shuffling the whole index range, then put them in random order.
    std::vector<std::size_t> picked;
    picked.reserve(count);
    std::vector<bool> taken(n, false);
    for (std::size_t j = n - count; j < n; ++j) {
      const std::size_t t = std::uniform_int_distribution<std::size_t>(0, j)(rng);
      const std::size_t k = taken[t] ? j : t;
      taken[k] = true;
      picked.push_back(k);
    }
    std::shuffle(picked.begin(), picked.end(), rng);
    return picked;
  }
  std::vector<std::size_t> out(n);
  std::iota(out.begin(), out.end(), std::size_t{0});
  if (n <= count) return out;
  // Partial Fisher-Yates: the first `count` entries become a uniform random subset.
  for (std::size_t i = 0; i < count; ++i) {
    std::uniform_int_distribution<std::size_t> pick(i, n - 1);
    std::swap(out[i], out[pick(rng)]);
  }
  out.resize(count);
  return out;
}

std::vector<Eigen::Vector3d> gather(std::span<const Eigen::Vector3d> points, const std::vector<std::size_t>& index) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(index.size());
  for (std::size_t k : index) out.push_back(points[k]);
  return out;
}

// Free space: the line of sight from the sensor to a measured point crosses nothing, so points
// on it in front of the point must lie outside the model. Samples at these fractions of the
// part's size in front of the point (never closer to the sensor than 5 % of the range): near the
// point they pin the seen side, further out they forbid a model that reaches towards the sensor
// around the seen surface (a wrong basin that explains a one-sided view as well as the right one).
constexpr double kFreeSpaceSteps[] = {0.02, 0.05, 0.1, 0.2, 0.4};
// Lines of sight used in the refinement and in each screening (5 samples each).
constexpr std::size_t kFreeSpaceRays = 80;
constexpr std::size_t kScreeningRays = 32;

// Free-space samples on the lines of sight of the first `rays` of `points` (a random prefix),
// each tagged with its point's index so that the ray of an outlier loses its say with the point.
void set_free_space(detail::Problem& problem, std::span<const Eigen::Vector3d> points, std::span<const Eigen::Vector3d> origins,
                    std::size_t rays, double scale) {
  problem.free_space.clear();
  problem.free_space_source.clear();
  for (std::size_t j = 0; j < std::min({rays, points.size(), origins.size()}); ++j) {
    const Eigen::Vector3d ray = points[j] - origins[j];
    const double length = ray.norm();
    if (!(length > 0)) continue;
    for (double back : kFreeSpaceSteps) {
      const double step = back * scale;
      if (step > 0.95 * length) break;
      problem.free_space.push_back(points[j] - ray / length * step);
      problem.free_space_source.push_back(static_cast<int>(j));
    }
  }
}

// Keeps the free-space samples whose source point is among the first `points` (a prefix problem).
void truncate_free_space(detail::Problem& problem, std::size_t points) {
  std::size_t keep = 0;
  while (keep < problem.free_space_source.size() && static_cast<std::size_t>(problem.free_space_source[keep]) < points) ++keep;
  problem.free_space.resize(keep);
  problem.free_space_source.resize(keep);
}

}  // namespace

std::string FitOptions::validate() const {
  if (max_iterations < 1) return violated("max_iterations", max_iterations, "max_iterations >= 1");
  if (start_iterations < 0) return violated("start_iterations", start_iterations, "start_iterations >= 0");
  if (statistics_points < 0) return violated("statistics_points", statistics_points, "statistics_points >= 0");
  if (!(error_threshold >= 0)) return violated("error_threshold", error_threshold, "error_threshold >= 0");
  if (max_points < 16) return violated("max_points", max_points, "max_points >= 16");
  if (start_points < 16) return violated("start_points", start_points, "start_points >= 16");
  if (viewpoint && !viewpoint->allFinite()) return "FitOptions.viewpoint is not finite. Violated constraint: finite x y z";
  if (initial) {
    const auto& p = *initial;
    if (!(p.size.minCoeff() > 0)) return violated("initial.size (smallest)", p.size.minCoeff(), "a1, a2, a3 > 0");
    if (!(p.epsilon1 >= kMinEpsilon && p.epsilon1 <= kMaxEpsilon))
      return violated("initial.epsilon1", p.epsilon1, "0.1 <= epsilon1 <= 1.9");
    if (!(p.epsilon2 >= kMinEpsilon && p.epsilon2 <= kMaxEpsilon))
      return violated("initial.epsilon2", p.epsilon2, "0.1 <= epsilon2 <= 1.9");
    if (!(std::abs(p.taper_x) <= 1)) return violated("initial.taper_x", p.taper_x, "-1 <= taper_x <= 1");
    if (!(std::abs(p.taper_y) <= 1)) return violated("initial.taper_y", p.taper_y, "-1 <= taper_y <= 1");
    if (!(p.bend_curvature >= 0)) return violated("initial.bend_curvature", p.bend_curvature, "bend_curvature >= 0");
  }
  return {};
}

FitResult fit_superquadric(std::span<const Eigen::Vector3d> points, const FitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto error = options.validate(); !error.empty()) throw FitError(error);
  check_points(points, options);
  if (!options.sensor_origins.empty()) {
    if (options.sensor_origins.size() != points.size()) {
      throw FitError("superquadric fit: FitOptions.sensor_origins has " + std::to_string(options.sensor_origins.size()) +
                     " entries for " + std::to_string(points.size()) + " points. Violated constraint: empty, or one per point");
    }
    for (std::size_t i = 0; i < options.sensor_origins.size(); ++i) {
      if (!options.sensor_origins[i].allFinite()) {
        throw FitError("superquadric fit: FitOptions.sensor_origins[" + std::to_string(i) +
                       "] is not finite. Violated constraint: finite x y z");
      }
    }
  }
  const bool have_origins = !options.sensor_origins.empty() || options.viewpoint.has_value();
  auto origin_of = [&](std::size_t original) {
    return options.sensor_origins.empty() ? *options.viewpoint : options.sensor_origins[original];
  };

  // With the outlier model on, fit the dense core of the cloud only, and let EM deal with what
  // remains: scattered outliers would otherwise size and orient every start, and those near
  // where an unseen side of the part would be pull it outwards (the true shape, fitted from
  // itself on all points, fell short of the 40 % outlier benchmark in 6 % of trials, on the core
  // in 3 %; the whole fit went from 77 % to 89 % of 300 trials).
  std::vector<Eigen::Vector3d> core;
  std::vector<std::size_t> core_index, init_index;  // init_points[k] is points[init_index[k]] (empty: the same)
  std::span<const Eigen::Vector3d> init_points = points;
  if (options.robust) {
    const auto density_index = subsample_indices(points.size(), 2 * static_cast<std::size_t>(options.max_points), options.seed + 7);
    const auto sample_for_density = gather(points, density_index);
    for (std::size_t i : detail::dense_points(sample_for_density, 8, kDenseFactor)) {
      core.push_back(sample_for_density[i]);
      core_index.push_back(density_index[i]);
    }
    if (core.size() >= free_parameter_count(options.deformation)) {
      init_points = core;
      init_index = core_index;
    }
  }
  // The sensor origins of a subset of init_points, by index.
  auto origins_of = [&](const std::vector<std::size_t>& index) {
    std::vector<Eigen::Vector3d> out;
    if (!have_origins) return out;
    out.reserve(index.size());
    for (std::size_t k : index) out.push_back(origin_of(init_index.empty() ? k : init_index[k]));
    return out;
  };
  const detail::PrincipalFrame frame = detail::principal_frame(init_points);
  const double spread = std::sqrt(frame.variances[2]);
  if (!(spread > 0)) throw FitError("superquadric fit: all " + std::to_string(points.size()) + " points are identical. Violated constraint: points span a surface");
  if (std::sqrt(frame.variances[1]) < 1e-9 * spread)
    throw FitError("superquadric fit: the points are collinear. Violated constraint: points span a surface (two independent directions)");
  const double scale = (frame.high - frame.low).norm();

  detail::Problem problem;
  problem.cost = options.cost;
  problem.deformation = options.deformation;
  // Only for undeformed models: with tapering or bending the canonical frame's angles are not the
  // world's, so the cosine would be of the wrong frame (and on the benchmark the 15-parameter
  // noisy patches dropped from 56 % to 36 % with it).
  problem.normal_scaled = options.normal_scaled && options.deformation == Deformation::kNone;
  problem.bounds.min_size = 1e-3 * scale;
  problem.bounds.max_size = 4 * scale;
  const auto sample_index = subsample_indices(init_points.size(), static_cast<std::size_t>(options.max_points), options.seed);
  const auto sample = gather(init_points, sample_index);

  detail::OutlierModel outliers;
  outliers.enabled = options.robust;
  outliers.min_sigma = 1e-5 * scale;
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  outliers.volume = std::max((hi - lo).cwiseMax(1e-3 * scale).prod(), 1e-300);

  int iteration = 0;
  const std::function<bool(const IterationReport&)>* callback = options.on_iteration ? &options.on_iteration : nullptr;
  auto solve = [&](detail::Problem& prob, const Parameters& start, detail::OutlierModel& om, int iterations, int start_index) {
    detail::SolveControl control{iterations, options.error_threshold, start_index, &iteration, callback};
    return options.solver == Solver::kNloptLbfgs ? detail::nlopt_lbfgs(prob, start, om, control)
                                                  : detail::levenberg_marquardt(prob, start, om, control);
  };

  problem.points = sample;
  problem.weights.assign(problem.points.size(), 1.0);
  if (have_origins) set_free_space(problem, sample, origins_of(sample_index), kFreeSpaceRays, scale);
  // Compares solutions on the same footing whatever their EM state: the mean of the smallest
  // 75 % of squared residuals, on a 256-point prefix of the (random) sample in use: enough to rank
  // candidates, and scoring is a good share of the fit's time. (Tried: a truncated quadratic with
  // a noise-derived threshold, and the smallest 50 %: no better on the benchmark.)
  // With lines of sight, a model's intrusion into the free space counts too (the squared depths of
  // the samples inside it, per scored point): a model that reaches towards the sensor around the
  // seen surface explains the points as well as the right one, and only this tells them apart.
  detail::Problem scoring = problem;
  scoring.points.resize(std::min<std::size_t>(scoring.points.size(), 256));
  truncate_free_space(scoring, scoring.points.size());
  std::vector<double> score_buffer, free_buffer;
  auto free_space_penalty = [&](const Parameters& p, std::size_t per) {
    if (scoring.free_space.empty()) return 0.0;
    detail::free_space_residuals(scoring, p, free_buffer);
    double sum = 0;
    for (double v : free_buffer) sum += v * v;
    return sum / static_cast<double>(std::max<std::size_t>(1, per));
  };
  auto score = [&](const Parameters& p) {
    detail::radial_residuals(scoring, p, score_buffer);
    for (auto& v : score_buffer) v = v * v;
    const std::size_t kept = std::max<std::size_t>(1, score_buffer.size() * 3 / 4);
    std::nth_element(score_buffer.begin(), score_buffer.begin() + (kept - 1), score_buffer.end());
    return std::accumulate(score_buffer.begin(), score_buffer.begin() + kept, 0.0) / static_cast<double>(kept) +
           free_space_penalty(p, kept);
  };

  auto untrimmed_score = [&](const Parameters& p) {
    detail::radial_residuals(scoring, p, score_buffer);
    double sum = 0;
    for (double v : score_buffer) sum += v * v;
    const std::size_t n = std::max<std::size_t>(1, score_buffer.size());
    return sum / static_cast<double>(n) + free_space_penalty(p, n);
  };

  // Screening: a few iterations on a small subsample, in two parts so that a candidate can be
  // dropped after the first three (cheap early rejection).
  const int screen_iterations = std::max(1, options.start_iterations);
  // Deformed fits converge more slowly, so three iterations do not rank their starts: they keep
  // the three ellipsoid starts with the whole screening each (what measured best for 15
  // parameters; the nine shaped starts with early rejection were no better there).
  const bool deformed = options.deformation != Deformation::kNone;
  const int first_look = deformed ? screen_iterations : std::min(3, screen_iterations);
  detail::Problem small = problem;
  {
    const auto start_index = subsample_indices(init_points.size(), static_cast<std::size_t>(options.start_points), options.seed + 3);
    small.points = gather(init_points, start_index);
    if (have_origins) set_free_space(small, small.points, origins_of(start_index), kScreeningRays, scale);
  }
  struct Screened {
    Parameters parameters;
    detail::OutlierModel outliers;
    double score = HUGE_VAL;
  };
  bool stopped = false;
  int start_index = 0;
  auto screen_first = [&](const Parameters& start, const detail::OutlierModel& om0) {
    Screened c{start, om0, HUGE_VAL};
    small.weights.assign(small.points.size(), 1.0);
    const auto o = solve(small, start, c.outliers, first_look, start_index++);
    stopped = stopped || o.stop_reason == "stopped by callback";
    c.parameters = o.parameters;
    return c;
  };
  auto screen_rest = [&](Screened& c) {
    if (screen_iterations > first_look && !stopped) {
      small.weights.assign(small.points.size(), 1.0);
      const auto o = solve(small, c.parameters, c.outliers, screen_iterations - first_look, start_index++);
      stopped = stopped || o.stop_reason == "stopped by callback";
      c.parameters = o.parameters;
    }
    c.score = score(c.parameters);
  };

  // 1. Starts: each principal axis as z, each with three shapes (ellipsoid, rounded, pinched);
  // all get a first look, the four best the rest of the screening; the best is refined.
  Parameters best;
  if (options.initial) {
    best = *options.initial;
  } else {
    std::vector<Screened> starts;
    auto guesses = detail::initial_guesses(frame);
    if (deformed) guesses.resize(3);
    // A start that already explains the points to 0.1 % of the part's size after its first look,
    // all of them (the score alone is trimmed: a wrong model can fit three quarters of a pipe),
    // ends the search: clean data only, noise and outliers keep every score above that, and
    // the remaining starts could only tie it.
    auto fits_exactly = [&](const Screened& c) {
      return !deformed && std::sqrt(c.score) < kExactFit * scale && std::sqrt(untrimmed_score(c.parameters)) < kExactFit * scale;
    };
    bool exact = false;
    for (const auto& guess : guesses) {
      if (stopped) break;
      starts.push_back(screen_first(guess, outliers));
      starts.back().score = score(starts.back().parameters);
      if (fits_exactly(starts.back())) {
        exact = true;
        break;
      }
    }
    std::sort(starts.begin(), starts.end(), [](const Screened& x, const Screened& y) { return x.score < y.score; });
    // Four, not three: on the benchmark the fourth-best first look was the right basin in 2 of
    // 50 patches and 3 of 50 half views (noise and outliers: no change), for ~3 more iterations.
    // Likewise a start that fits exactly after the whole screening ends it (patches and half
    // views: 13 % fewer iterations, the same fits).
    std::size_t keep = exact ? 0 : std::min<std::size_t>(4, starts.size());
    for (std::size_t i = 0; i < keep; ++i) {
      screen_rest(starts[i]);
      if (fits_exactly(starts[i])) {
        keep = i + 1;
        exact = true;
      }
    }
    // A second chance for views of one side (half views, patches), where the box of the points
    // sits on the seen side: when no start fits exactly, three more with the box extended
    // towards where the normals converge, screened like the others, kept if they beat the kept
    // ones. Over 300 benchmark trials: half 91 -> 93 %, patch 96 -> 97 %, half + noise + outliers
    // 91 -> 93 %; about 20 % more time on noisy views, none on exact ones.
    if (!exact && !deformed && !stopped && keep > 0) {
      double worst_kept = 0;
      for (std::size_t i = 0; i < keep; ++i) worst_kept = std::max(worst_kept, starts[i].score);
      for (const auto& guess : detail::one_sided_guesses(frame, detail::normal_convergence_centre(small.points))) {
        if (stopped) break;
        Screened c = screen_first(guess, outliers);
        c.score = score(c.parameters);
        if (c.score >= worst_kept) continue;
        screen_rest(c);
        starts.insert(starts.begin() + static_cast<std::ptrdiff_t>(keep), c);
        ++keep;
      }
    }
    best = starts.empty() ? detail::initial_guesses(frame).front()
                          : std::min_element(starts.begin(), starts.begin() + std::max<std::size_t>(keep, 1), [](const Screened& x, const Screened& y) {
                              return x.score < y.score;
                            })->parameters;
  }

  // Refinement, coarse to fine: LM's iterations on a random subset of the points in use (the
  // sample is in random order, so a prefix), then a few polishing iterations on all of them. Most
  // of a fit's iterations happen on the subset, and there 160 points rank and place a
  // model as well as all of them; the polish takes the last digits of precision from the rest.
  detail::Problem coarse = problem;
  const std::size_t coarse_points = std::max<std::size_t>(kCoarsePoints, options.start_points);
  // Only for deformed models: their iterations are dearer and they use many more of them; for
  // undeformed ones the starts dominate and the coarse stage saved nothing on the benchmark.
  const bool two_stage = deformed && problem.points.size() > coarse_points + coarse_points / 2;
  if (two_stage) {
    coarse.points.resize(coarse_points);
    truncate_free_space(coarse, coarse_points);
  }
  const int polish_iterations = two_stage ? std::min(kPolishIterations, options.max_iterations / 4) : 0;
  auto refine = [&](const Parameters& start, detail::OutlierModel& om, int index) {
    if (polish_iterations == 0) {
      problem.weights.assign(problem.points.size(), 1.0);
      return solve(problem, start, om, options.max_iterations, index);
    }
    coarse.weights.assign(coarse.points.size(), 1.0);
    const auto first = solve(coarse, start, om, options.max_iterations - polish_iterations, index);
    if (first.stop_reason == "stopped by callback" || first.stop_reason == "error threshold") return first;
    problem.weights.assign(problem.points.size(), 1.0);
    auto polished = solve(problem, first.parameters, om, polish_iterations, index);
    polished.iterations += first.iterations;
    if (polished.stop_reason == "iteration limit") polished.stop_reason = first.stop_reason;
    return polished;
  };

  // 2. Refine the best start on all points in use.
  detail::SolveOutcome outcome{best, 0, 0, "stopped by callback"};
  detail::OutlierModel refined_outliers = outliers;
  if (!stopped) outcome = refine(best, refined_outliers, -1);
  stopped = stopped || outcome.stop_reason == "stopped by callback";

  // 3. Similar shapes (as EMS does): LM ends most often in a solution whose cross-section is
  // mirrored (a box read as a diamond turned 45 degrees) or whose axes are permuted; refit from
  // those and keep whichever explains the points better, until nothing improves.
  // Skipped when the refined fit already explains the points to 0.1 % of the part's size: only
  // clean data get there, and there a wrong basin leaves residuals far above that.
  double best_score = score(outcome.parameters);
  const bool good_enough = std::sqrt(best_score) < kExactFit * scale;
  for (int round = 0; round < 2 && !stopped && !options.initial && !good_enough; ++round) {
    bool improved = false;
    const Parameters current = outcome.parameters;
    for (const Parameters& candidate : detail::similar_shapes(current)) {
      // Screen on the small subsample (dropping a clear loser after the first look); refine on
      // all points in use only a candidate that wins.
      Screened c = screen_first(candidate, refined_outliers);
      if (stopped) break;
      if (score(c.parameters) > 1.5 * best_score) continue;
      screen_rest(c);
      if (stopped) break;
      if (c.score >= best_score) continue;
      detail::OutlierModel om = c.outliers;
      auto trial = refine(c.parameters, om, start_index++);
      stopped = trial.stop_reason == "stopped by callback";
      if (const double sc = score(trial.parameters); sc < 0.98 * best_score) {
        best_score = sc;
        outcome = trial;
        refined_outliers = om;
        improved = true;
      }
      if (stopped) break;
    }
    if (!improved) break;
  }
  // 4. A wider search when the fit leaves a share of the dense points unexplained: on views of one
  // side the right basin is often one no kept start led to (the points' box sits on the seen side,
  // and the first looks rank starts poorly there). All nine starts, and the box doubled towards
  // each side of each principal axis, get a first look; the best get the rest of the screening and
  // are refined, and one that beats the fit replaces it. Over 300 trials: half views 93 -> 95 %,
  // patches 97 -> 98 %, the others unchanged; it runs on a few clean partial views and on more
  // with outliers (the 40 % row: median CPU 4.7 -> 4.8 ms, 95th percentile 6.8 -> 16 ms).
  if (!deformed && !stopped && !options.initial && std::sqrt(best_score) >= kExactFit * scale &&
      unexplained_share(scoring, outcome.parameters, kExactFit * scale) > kUnexplainedShare) {
    std::vector<Parameters> wider = detail::initial_guesses(frame);
    for (int axis = 0; axis < 3; ++axis)
      for (const double direction : {-1.0, 1.0})
        for (const Parameters& g : detail::shifted_guesses(frame, axis, direction)) wider.push_back(g);
    std::vector<Screened> looked;
    for (const Parameters& g : wider) {
      if (stopped) break;
      looked.push_back(screen_first(g, outliers));
      looked.back().score = score(looked.back().parameters);
    }
    const auto by_score = [](const Screened& x, const Screened& y) { return x.score < y.score; };
    const std::size_t screened = std::min(looked.size(), 2 * kWiderRefined);
    std::partial_sort(looked.begin(), looked.begin() + static_cast<std::ptrdiff_t>(screened), looked.end(), by_score);
    for (std::size_t i = 0; i < screened && !stopped; ++i) screen_rest(looked[i]);
    std::sort(looked.begin(), looked.begin() + static_cast<std::ptrdiff_t>(screened), by_score);
    for (std::size_t i = 0; i < std::min(screened, kWiderRefined) && !stopped; ++i) {
      detail::OutlierModel om = outliers;   // as the best start's refinement began
      auto trial = refine(looked[i].parameters, om, start_index++);
      stopped = trial.stop_reason == "stopped by callback";
      if (const double sc = score(trial.parameters); sc < 0.98 * best_score) {
        best_score = sc;
        outcome = trial;
        refined_outliers = om;
      }
    }
  }
  outliers = refined_outliers;

  FitResult result;
  result.parameters = options.canonicalize ? canonicalize(outcome.parameters) : outcome.parameters;
  result.cost = outcome.cost;
  result.iterations = iteration;
  result.stop_reason = outcome.stop_reason;
  result.point_count = points.size();
  std::vector<Eigen::Vector3d> evenly_spaced;
  std::span<const Eigen::Vector3d> measured = points;
  if (options.statistics_points > 0 && points.size() > static_cast<std::size_t>(options.statistics_points)) {
    const std::size_t n = static_cast<std::size_t>(options.statistics_points);
    evenly_spaced.reserve(n);
    for (std::size_t k = 0; k < n; ++k) evenly_spaced.push_back(points[k * points.size() / n]);
    measured = evenly_spaced;
  }
  const bool em_measured = options.robust && outliers.sigma > 0;
  std::vector<double> d;
  if (em_measured) {
    // The residual the outlier model was estimated on (normal-scaled or plain radial).
    detail::Problem all;
    all.cost = problem.cost;
    all.deformation = problem.deformation;
    all.normal_scaled = problem.normal_scaled;
    all.points.assign(measured.begin(), measured.end());
    detail::radial_residuals(all, result.parameters, d);
    const double area = detail::model_area(result.parameters);
    std::size_t inliers = 0;
    for (double v : d) inliers += detail::inlier_probability(outliers, area, v) > 0.5;
    result.inlier_fraction = static_cast<double>(inliers) / measured.size();
  }
  // Plain radial residuals are the statistics' distances already: no second pass.
  result.residual = em_measured && !problem.normal_scaled ? detail::statistics_of_residuals(std::move(d))
                                                          : residual_statistics(result.parameters, measured);
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace sfc::superquadric
