// Time of the brick's superquadric-fit stage on recorded part sets: the labeled points one range
// image's segmentation hands to the fitter, fitted with the plugin's defaults (15 parameters,
// statistics on 20,000 points, parts under 50 points dropped) on ONE thread, so the figure is the
// stage's single-core CPU cost whatever else the machine runs.
//
//   sfc-bench-superquadric-parts [--repeat 3] [--deform none|taper|bend|all] [--threads 1] FILE...
//
// FILE: a PLY with a `label` vertex property (what `sfc segment` writes), or whitespace text, one
// point per line: x y z label (label < 0: unassigned, skipped). Prints per file the parts, their
// points and fit times, and the image's total; then the mean. A part set from the simulator:
//   sfc scan configs/scenes/sedan_exhaust.yaml --passes 1 -o scan && sfc mesh scan -o mesh.ply &&
//   sfc segment mesh.ply -o parts.ply && sfc bench-superquadric-parts parts.ply
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sfc/geometry/point_io.hpp"
#include "sfc/superquadric/multi_part.hpp"

namespace sq = sfc::superquadric;

namespace {

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// A labeled PLY through the geometry library's reader (the one `sfc fit` uses).
std::string read_labeled_ply(const std::string& file, std::vector<Eigen::Vector3d>& points, std::vector<int>& labels) {
  sfc::geometry::PointCloud cloud;
  try {
    cloud = sfc::geometry::read_points(file);
  } catch (const std::exception& e) {
    return e.what();
  }
  if (!cloud.has_labels()) return file + ": no 'label' vertex property (sfc segment writes one)";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.labels[i] < 0) continue;
    points.push_back(cloud.positions[i].cast<double>());
    labels.push_back(cloud.labels[i]);
  }
  return {};
}

// Empty on success, else what is wrong and where.
std::string read_parts(const std::string& file, std::vector<Eigen::Vector3d>& points, std::vector<int>& labels) {
  if (file.size() > 4 && file.compare(file.size() - 4, 4, ".ply") == 0) return read_labeled_ply(file, points, labels);
  std::ifstream in(file);
  if (!in) return file + ": cannot open";
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    double x, y, z;
    int label;
    if (!(s >> x >> y >> z >> label))
      return file + ":" + std::to_string(number) + ": '" + line + "'. Expected: x y z label (three numbers, an integer)";
    if (label < 0) continue;
    points.emplace_back(x, y, z);
    labels.push_back(label);
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  sq::MultiPartOptions options;
  options.fit.deformation = sq::Deformation::kAll;  // the plugin's defaults
  options.fit.statistics_points = 20000;
  options.min_points = 50;
  options.threads = 1;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--repeat") repeat = std::max(1, std::stoi(next()));
    else if (a == "--threads") options.threads = std::stoi(next());
    else if (a == "--deform") {
      const std::string d = next();
      options.fit.deformation = d == "none" ? sq::Deformation::kNone : d == "taper" ? sq::Deformation::kTaper
                                : d == "bend" ? sq::Deformation::kBend : sq::Deformation::kAll;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "unknown argument '%s'; valid: --repeat N --threads N --deform none|taper|bend|all FILE...\n", a.c_str());
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: sfc-bench-superquadric-parts [--repeat N] [--threads N] [--deform D] FILE...\n");
    return 2;
  }
  double total = 0;
  for (const auto& file : files) {
    std::vector<Eigen::Vector3d> points;
    std::vector<int> labels;
    if (const auto error = read_parts(file, points, labels); !error.empty()) {
      std::fprintf(stderr, "sfc-bench-superquadric-parts: %s\n", error.c_str());
      return 1;
    }
    double best = 1e300;
    sq::MultiPartResult result;
    for (int r = 0; r < repeat; ++r) {
      const double c0 = process_cpu_ms();
      result = sq::fit_parts(points, labels, options);
      best = std::min(best, process_cpu_ms() - c0);
    }
    total += best;
    std::printf("%s: %zu points, %zu parts, %.1f ms CPU (best of %d)\n", file.c_str(), points.size(), result.fitted.size(),
                best, repeat);
    for (const auto& part : result.fitted) {
      const auto& f = part.fit;
      std::printf("  part %d: %7zu points %4d iterations %7.2f ms  median residual %.5f  p95 %.5f  inliers %.2f  "
                  "k %.3f taper %.2f %.2f\n",
                  part.label, f.point_count, f.iterations, f.milliseconds, f.residual.median, f.residual.p95,
                  f.inlier_fraction, f.parameters.bend_curvature, f.parameters.taper_x, f.parameters.taper_y);
    }
  }
  std::printf("mean per image: %.1f ms CPU over %zu images\n", total / files.size(), files.size());
  return 0;
}
