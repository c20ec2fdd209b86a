// Benchmark for sfc_superquadric, two protocols:
//  - EMS (Liu et al., CVPR 2022): success rate (Chamfer < 0.1), median Chamfer and median /
//    95th-percentile fit time per setting, plus the 15-parameter (tapered, bent) variant;
//  - the scanner's view (scanner_view.hpp): undercarriage parts at real sizes seen from below
//    through the sheet of light, judged by the EMS criterion scaled to the part and by the median
//    distance between the fitted and the true surface; centre and sorted-size errors, time.
//
//   sfc-bench-superquadric [--trials 50] [--seed 2026] [--protocol ems|view|all] [--only SUBSTRING] [--row "11p half"]
//                          [--solver lm|nlopt] [--cost radial|solina]
//                          [--no-robust] [--plain-radial] [--start-points N] [--max-points N]
//                          [--per-trial] [--from-truth] [--repeat N] [--by-kind] [--no-origins]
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
#include "scanner_view.hpp"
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


// The scanner-view rows: which parts, which disturbances. Each row is fitted as the brick fits
// (15 parameters, "15p") and, for the undeformed parts, with no deformation ("11p").
void run_view_protocol(int trials, unsigned seed, const std::string& only, const std::string& row, const sq::FitOptions& base,
                       bool per_trial, bool from_truth, int repeat, bool by_kind, bool origins) {
  using bench::PartKind;
  const std::vector<PartKind> undeformed = {PartKind::kPipe, PartKind::kBox, PartKind::kCan, PartKind::kTank, PartKind::kSheet};
  const bench::ViewSetting settings[] = {
      {"below", undeformed},
      {"below+noise2mm+out20%", undeformed, 0.002, 0.2},
      {"below+occluder", undeformed, 0.0005, 0, true},
      {"below tapered", {PartKind::kMuffler}},
      {"below bent", {PartKind::kBentPipe}},
      {"below deformed+noise2mm+out20%", {PartKind::kMuffler, PartKind::kBentPipe}, 0.002, 0.2},
      {"below, beyond the field", undeformed, 0.0005, 0, false, false},
  };
  std::printf("\n# scanner-view protocol: %d trials/row, seed %u, %s; success: ems = Chamfer < 0.1 x (mean semi-axis / 1.5),\n"
              "# med = max(median fit->true, true->fit surface distance) < mean semi-axis / 30, both = ems and med.\n"
              "# errors: centre and sorted semi-axes (smallest, middle, largest), median over trials, mm\n",
              trials, seed, origins ? "sensor origins given" : "no sensor origins");
  std::printf("%-5s %-32s %6s %6s %6s %8s %8s %6s %6s %6s %7s %7s %8s %7s %6s %5s\n", "model", "setting", "both", "ems", "med",
              "centre", "cen_p95", "a_min", "a_mid", "a_max", "medd_mm", "cpu_ms", "cpu_p95", "points", "inl", "out");
  struct Tally {
    int n = 0, both = 0, ems = 0, med = 0;
    std::vector<double> centre, s0, s1, s2, medd, cpu, inliers;
    double points = 0, outliers = 0;
    void add(const bench::ViewScore& sc, double cpu_ms, double inlier_fraction, std::size_t pts, std::size_t outl) {
      ++n;
      both += sc.ems_success && sc.median_success;
      ems += sc.ems_success;
      med += sc.median_success;
      centre.push_back(sc.centre_error * 1e3);
      s0.push_back(sc.size_error[0] * 1e3);
      s1.push_back(sc.size_error[1] * 1e3);
      s2.push_back(sc.size_error[2] * 1e3);
      medd.push_back(sc.median_distance * 1e3);
      cpu.push_back(cpu_ms);
      inliers.push_back(inlier_fraction);
      points += static_cast<double>(pts);
      outliers += static_cast<double>(outl);
    }
    void print(const char* model, const std::string& name) const {
      if (n == 0) return;
      double inl = 0;
      for (double v : inliers) inl += v;
      std::printf("%-5s %-32s %5.0f%% %5.0f%% %5.0f%% %8.1f %8.1f %6.1f %6.1f %6.1f %7.2f %7.2f %8.2f %7.0f %6.3f %5.3f\n", model,
                  name.c_str(), 100.0 * both / n, 100.0 * ems / n, 100.0 * med / n, quantile(centre, 0.5), quantile(centre, 0.95),
                  quantile(s0, 0.5), quantile(s1, 0.5), quantile(s2, 0.5), quantile(medd, 0.5), quantile(cpu, 0.5),
                  quantile(cpu, 0.95), points / n, inl / n, outliers / std::max(1.0, points));
      std::fflush(stdout);
    }
  };
  for (const char* model : {"11p", "15p"}) {
    for (const auto& s : settings) {
      const bool any_deformed = std::any_of(s.kinds.begin(), s.kinds.end(), bench::deformed);
      if (std::string(model) == "11p" && any_deformed) continue;
      const std::string label = std::string(model) + " view " + s.name;
      if (!only.empty() && label.find(only) == std::string::npos) continue;
      if (!row.empty() && label != row) continue;
      std::mt19937 rng(seed);
      sq::FitOptions options = base;
      options.deformation = std::string(model) == "15p" ? sq::Deformation::kAll : sq::Deformation::kNone;
      Tally all;
      std::vector<Tally> kinds(7);
      for (int t = 0; t < trials; ++t) {
        const auto view = bench::make_view(rng, s);
        if (from_truth) options.initial = view.truth;
        if (origins) options.sensor_origins = view.origins;
        double fastest = HUGE_VAL;
        sq::FitResult fit;
        for (int r = 0; r < repeat; ++r) {
          const double c0 = thread_cpu_ms();
          fit = sq::fit_superquadric(view.points, options);
          fastest = std::min(fastest, thread_cpu_ms() - c0);
        }
        const auto sc = bench::score_view(view.truth, fit.parameters);
        all.add(sc, fastest, fit.inlier_fraction, view.points.size(), view.outliers);
        kinds[static_cast<int>(view.kind)].add(sc, fastest, fit.inlier_fraction, view.points.size(), view.outliers);
        if (per_trial) {
          const auto& p = view.truth;
          const auto& q = fit.parameters;
          std::printf("  trial %3d %-9s %s%s CD %.1f mm med %.1f mm | truth a %.3f %.3f %.3f e %.2f %.2f k %.2f %.2f b %.2f | "
                      "fit a %.3f %.3f %.3f e %.2f %.2f k %.2f %.2f b %.2f | centre %.1f mm inl %.2f n %zu %.1f ms\n",
                      t, bench::to_string(view.kind), sc.ems_success ? "ok" : "--", sc.median_success ? "ok" : "--",
                      sc.chamfer * 1e3, sc.median_distance * 1e3, p.size[0], p.size[1], p.size[2], p.epsilon1, p.epsilon2,
                      p.taper_x, p.taper_y, p.bend_curvature, q.size[0], q.size[1], q.size[2], q.epsilon1, q.epsilon2,
                      q.taper_x, q.taper_y, q.bend_curvature, sc.centre_error * 1e3, fit.inlier_fraction,
                      view.points.size(), fastest);
        }
      }
      all.print(model, std::string("view ") + s.name);
      if (by_kind)
        for (int k = 0; k < 7; ++k)
          kinds[k].print(model, std::string("  ") + bench::to_string(static_cast<PartKind>(k)));
    }
  }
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
  std::string protocol = "all";
  bool by_kind = false;  // view rows: one line per part kind as well
  bool origins = true;   // view rows: give the fitter each point's sensor origin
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
    else if (a == "--protocol") protocol = next();
    else if (a == "--by-kind") by_kind = true;
    else if (a == "--no-origins") origins = false;
    else {
      std::fprintf(stderr, "unknown argument '%s'; valid: --trials N --seed S --only SUBSTRING --row \"11p patch60\" --solver lm|nlopt --cost radial|solina --no-robust --plain-radial --start-points N --max-points N --per-trial --from-truth --repeat N --protocol ems|view|all --by-kind --no-origins\n", a.c_str());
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
  if (protocol != "ems" && protocol != "view" && protocol != "all") {
    std::fprintf(stderr, "--protocol %s: valid are ems, view, all\n", protocol.c_str());
    return 2;
  }
  for (const bool deformed : {false, true}) {
    if (protocol == "view") break;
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
  if (protocol != "view" && (row.empty() || row == "6000") && (only.empty() || std::string("6000").find(only) != std::string::npos || only == "6000")) {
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
  if (protocol != "ems") run_view_protocol(trials, seed, only, row, base, per_trial, from_truth, repeat, by_kind, origins);
  return 0;
}
