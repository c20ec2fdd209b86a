// EMS-protocol benchmark for sfc_superquadric: success rate (Chamfer < 0.1), median Chamfer and
// median / 95th-percentile fit time per setting, plus the 15-parameter (tapered, bent) variant.
//
//   sfc-bench-superquadric [--trials 50] [--seed 2026] [--only SUBSTRING] [--row "11p half"] [--solver lm|nlopt] [--cost radial|solina]
//                          [--no-robust] [--plain-radial] [--start-points N] [--max-points N]
//                          [--per-trial] [--from-truth] [--repeat N]
// --repeat N times every fit N times and keeps the fastest (the fit is deterministic): this
// machine's speed drifts by up to 1.5x within seconds, and the fastest of a few runs is what
// compares across runs.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ems_protocol.hpp"
#include "sfc/superquadric/fit.hpp"

namespace sq = sfc::superquadric;
namespace bench = sfc::superquadric::bench;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

// CPU time of this thread: on a shared, loaded machine wall time mostly measures the scheduler.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
  int trials = 50;
  unsigned seed = 2026;
  std::string only, row;  // row: exactly one setting, e.g. "11p patch60"
  sq::FitOptions base;
  bool per_trial = false;   // one line per trial: truth, fit, Chamfer (to study failures)
  bool from_truth = false;  // start at the (clamped) truth: separates local minima from cost bias
  int repeat = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--trials") trials = std::stoi(next());
    else if (a == "--seed") seed = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--only") only = next();
    else if (a == "--row") row = next();
    else if (a == "--solver") base.solver = next() == "nlopt" ? sq::Solver::kNloptLbfgs : sq::Solver::kLevenbergMarquardt;
    else if (a == "--cost") base.cost = next() == "solina" ? sq::Cost::kSolina : sq::Cost::kRadial;
    else if (a == "--no-robust") base.robust = false;
    else if (a == "--plain-radial") base.normal_scaled = false;
    else if (a == "--start-points") base.start_points = std::stoi(next());
    else if (a == "--max-points") base.max_points = std::stoi(next());
    else if (a == "--per-trial") per_trial = true;
    else if (a == "--from-truth") from_truth = true;
    else if (a == "--repeat") repeat = std::max(1, std::stoi(next()));
    else {
      std::fprintf(stderr, "unknown argument '%s'; valid: --trials N --seed S --only SUBSTRING --row \"11p patch60\" --solver lm|nlopt --cost radial|solina --no-robust --plain-radial --start-points N --max-points N --per-trial --from-truth --repeat N\n", a.c_str());
      return 2;
    }
  }
  const bench::Setting settings[] = {
      {"full", bench::View::kFull, 0, 0},
      {"patch60", bench::View::kPatch, 0, 0},
      {"patch60+noise0.1", bench::View::kPatch, 0.1, 0},
      {"patch60+noise0.1+out40%", bench::View::kPatch, 0.1, 0.4},
      {"half", bench::View::kHalf, 0, 0},
      {"half+noise0.05+out10%", bench::View::kHalf, 0.05, 0.1},
  };
  double load[3] = {0, 0, 0};
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  std::printf("# load average at start %.2f (machine has 2 cores)\n", load[0]);
  std::printf("# sfc_superquadric EMS-protocol benchmark: %d trials/setting, seed %u, cost %s, solver %s, times: fastest of %d\n",
              trials, seed, std::string(sq::to_string(base.cost)).c_str(),
              base.solver == sq::Solver::kNloptLbfgs ? "nlopt-lbfgs" : "lm", repeat);
  std::printf("%-6s %-26s %8s %9s %10s %9s %10s %9s %7s %7s\n", "model", "setting", "success", "medianCD", "median_ms",
              "p95_ms", "cpu_med_ms", "cpu_p95", "points", "iters");
  for (const bool deformed : {false, true}) {
    for (const auto& s : settings) {
      const std::string label = std::string(deformed ? "15p " : "11p ") + s.name;
      if (!only.empty() && label.find(only) == std::string::npos) continue;
      if (!row.empty() && label != row) continue;
      std::mt19937 rng(seed);
      std::vector<double> cd, ms, cpu;
      double points = 0, iterations = 0;
      int success = 0;
      sq::FitOptions options = base;
      options.deformation = deformed ? sq::Deformation::kAll : sq::Deformation::kNone;
      for (int t = 0; t < trials; ++t) {
        const auto shape = bench::make_shape(rng, s, deformed);
        if (from_truth) {
          sq::Parameters start = shape.truth;
          start.epsilon1 = std::clamp(start.epsilon1, sq::kMinEpsilon, sq::kMaxEpsilon);
          start.epsilon2 = std::clamp(start.epsilon2, sq::kMinEpsilon, sq::kMaxEpsilon);
          options.initial = start;
        }
        double fastest_cpu = HUGE_VAL, fastest_wall = HUGE_VAL;
        sq::FitResult fit;
        for (int r = 0; r < repeat; ++r) {
          const double c0 = thread_cpu_ms();
          fit = sq::fit_superquadric(shape.points, options);
          fastest_cpu = std::min(fastest_cpu, thread_cpu_ms() - c0);
          fastest_wall = std::min(fastest_wall, fit.milliseconds);
        }
        cpu.push_back(fastest_cpu);
        sq::Parameters truth = shape.truth;
        cd.push_back(bench::surface_chamfer(truth, fit.parameters));
        if (per_trial) {
          const auto& p = truth;
          const auto& q = fit.parameters;
          std::printf("  trial %2d CD %.4f %s  truth a %.2f %.2f %.2f e %.2f %.2f | fit a %.2f %.2f %.2f e %.2f %.2f | "
                      "inl %.2f it %d %.1f ms\n",
                      t, cd.back(), cd.back() < 0.1 ? "ok  " : "FAIL", p.size[0], p.size[1], p.size[2], p.epsilon1,
                      p.epsilon2, q.size[0], q.size[1], q.size[2], q.epsilon1, q.epsilon2, fit.inlier_fraction,
                      fit.iterations, cpu.back());
        }
        ms.push_back(fastest_wall);
        success += cd.back() < 0.1;
        points += shape.points.size();
        iterations += fit.iterations;
      }
      std::printf("%-6s %-26s %7.0f%% %9.4f %10.2f %9.2f %10.2f %9.2f %7.0f %7.1f\n", deformed ? "15p" : "11p", s.name,
                  100.0 * success / trials, quantile(cd, 0.5), quantile(ms, 0.5), quantile(ms, 0.95), quantile(cpu, 0.5),
                  quantile(cpu, 0.95), points / trials, iterations / trials);
      std::fflush(stdout);
    }
  }
  // The size target: one 6,000-point part (full view, clean), time only.
  if ((row.empty() || row == "6000") && (only.empty() || std::string("6000").find(only) != std::string::npos || only == "6000")) {
    std::mt19937 rng(seed + 1);
    std::vector<double> ms, cpu, cd;
    sq::FitOptions options = base;
    for (int t = 0; t < std::max(2, trials / 2); ++t) {
      const auto truth = bench::random_truth(rng, false);
      const auto points = sq::sample_surface(sq::surface_mesh(truth, 48), 6000, rng());
      double fastest_cpu = HUGE_VAL, fastest_wall = HUGE_VAL;
      sq::FitResult fit;
      for (int r = 0; r < repeat; ++r) {
        const double c0 = thread_cpu_ms();
        fit = sq::fit_superquadric(points, options);
        fastest_cpu = std::min(fastest_cpu, thread_cpu_ms() - c0);
        fastest_wall = std::min(fastest_wall, fit.milliseconds);
      }
      cpu.push_back(fastest_cpu);
      ms.push_back(fastest_wall);
      cd.push_back(bench::surface_chamfer(truth, fit.parameters));
    }
    std::printf("%-6s %-26s %8s %9.4f %10.2f %9.2f %10.2f %9.2f %7d\n", "11p", "full, 6000 points", "", quantile(cd, 0.5),
                quantile(ms, 0.5), quantile(ms, 0.95), quantile(cpu, 0.5), quantile(cpu, 0.95), 6000);
  }
  return 0;
}
