// Figures for docs/geometry.md: the toolbox on real multi-view range scans with their registration
// poses (a Stanford 3D Scanning Repository model: its range_grid PLY views and its .conf), run
// through the installed tools exactly as a user runs them.
//
//   bench_range_scans --conf DATA/bunny/data/bun.conf [--voxel V] [--tools DIR] [--trials 3]
//                     [--angle 5] [--shift S] [--seed 1] [--reference MESH.ply] [--work DIR]
//
// 1. Integration: `sfc integrate` of every view named in the .conf, placed by it. The result is
//    compared with the union of the input views (each point placed by the .conf): the distance from
//    every input point to the integrated surface (median, p95, fraction within 1 and 2 voxels), and
//    from every integrated vertex to the nearest input view's organized mesh (what the integration
//    added that no view saw). Wall and CPU time of the tool, vertex and triangle counts; and how
//    the views agree under the poses (the fraction of their points on another view's surface). With
//    --reference (e.g. the repository's own reconstruction), both directions against it too.
// 2. Registration: every view but the first is registered by `sfc register` onto the view it
//    overlaps most (by the .conf poses), from the .conf's relative pose perturbed by a rotation of
//    --angle degrees about a random axis through the view's centroid and a shift of --shift (2 % of
//    the object's size by default) in a random direction, --trials times: once with a gate equal
//    to the start's largest displacement (every true pair within reach, no more), then again from
//    that result with a gate of five pixel spacings (or --max-distance). The error is the difference to the .conf's relative pose (the
//    .conf poses are themselves a registration, so this measures agreement with it).
//
// Nothing is timed against a target and nothing fails on a figure: it prints them. Needs the data
// on disk (the repository cannot ship it); ctest runs the same tools on a synthetic range_grid PLY
// (tests/tools/mesh).
#include "cli_support.hpp"

#include <nlohmann/json.hpp>
#include <sfc/geometry/icp.hpp>
#include <sfc/geometry/mesh_io.hpp>
#include <sfc/superquadric/distance.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using sfc::geometry::TriangleMesh;

struct Options {
  fs::path conf, tools = SFC_BENCH_TOOLS_DIR, reference, work;
  double voxel = 0, angle_deg = 5, shift = 0, max_distance = 0;
  int trials = 3;
  bool skip_integration = false;
  unsigned seed = 1;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "bench_range_scans: %s\nusage: bench_range_scans --conf FILE.conf [--voxel V] [--tools DIR] "
                       "[--trials N] [--angle DEG] [--shift S] [--seed N] [--reference MESH] [--work DIR]\n", why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + a).c_str());
      return argv[++i];
    };
    if (a == "--conf") o.conf = value();
    else if (a == "--tools") o.tools = value();
    else if (a == "--reference") o.reference = value();
    else if (a == "--work") o.work = value();
    else if (a == "--voxel") o.voxel = std::stod(value());
    else if (a == "--angle") o.angle_deg = std::stod(value());
    else if (a == "--shift") o.shift = std::stod(value());
    else if (a == "--max-distance") o.max_distance = std::stod(value());
    else if (a == "--skip-integration") o.skip_integration = true;
    else if (a == "--trials") o.trials = std::stoi(value());
    else if (a == "--seed") o.seed = static_cast<unsigned>(std::stoul(value()));
    else usage(("unknown option " + a).c_str());
  }
  if (o.conf.empty()) usage("--conf is required");
  if (o.voxel < 0 || o.shift < 0 || o.angle_deg < 0 || o.trials < 0) usage("negative --voxel, --shift, --angle or --trials");
  return o;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct RunResult {
  int status = 0;
  double wall_s = 0, cpu_s = 0;
  std::string out;
};

double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Runs a tool with its stdout captured (stderr passes through), timing wall and CPU.
RunResult run(const std::string& command, const fs::path& out_file) {
  RunResult r;
  const double cpu0 = children_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  const int raw = std::system((command + " > " + quoted(out_file.string())).c_str());
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_s = children_cpu_s() - cpu0;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
  std::ifstream in(out_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.out = ss.str();
  return r;
}

struct Quantiles {
  double median = 0, p95 = 0, max = 0;
};
Quantiles quantiles(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
  return {at(0.5), at(0.95), v.back()};
}
double fraction_within(const std::vector<double>& v, double limit) {
  if (v.empty()) return 0;
  return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double d) { return d <= limit; })) / static_cast<double>(v.size());
}

sfc::superquadric::SurfaceMesh to_surface(const TriangleMesh& m, const Eigen::Matrix4d& pose) {
  sfc::superquadric::SurfaceMesh s;
  s.vertices.reserve(m.vertices.size());
  for (const auto& v : m.vertices) s.vertices.push_back(pose.topLeftCorner<3, 3>() * v.cast<double>() + pose.topRightCorner<3, 1>());
  s.triangles.assign(m.triangles.begin(), m.triangles.end());
  return s;
}

struct View {
  std::string name;
  fs::path file;
  Eigen::Matrix4d pose;                    // scan -> world, from the .conf
  std::vector<Eigen::Vector3d> world;      // measured points, world frame
  sfc::superquadric::SurfaceMesh surface;  // its organized mesh, world frame
  Eigen::Vector3d centroid_scan = Eigen::Vector3d::Zero();
};

// The median distance between grid neighbours (right and down) of every view: "the pixel spacing".
double median_spacing(const std::vector<sfc::mesh_cli::NamedGrid>& grids) {
  std::vector<double> d;
  for (const auto& g : grids)
    for (int r = 0; r + 1 < g.grid.height; ++r)
      for (int c = 0; c + 1 < g.grid.width; ++c) {
        if (!g.grid.is_valid(c, r)) continue;
        if (g.grid.is_valid(c + 1, r)) d.push_back((g.grid.at(c + 1, r) - g.grid.at(c, r)).norm());
        if (g.grid.is_valid(c, r + 1)) d.push_back((g.grid.at(c, r + 1) - g.grid.at(c, r)).norm());
      }
  return quantiles(d).median;
}

Eigen::Matrix4d perturbation(std::mt19937& rng, double angle_rad, double shift, const Eigen::Vector3d& about) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d axis(n(rng), n(rng), n(rng)), dir(n(rng), n(rng), n(rng));
  axis.normalize(), dir.normalize();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = R;
  m.topRightCorner<3, 1>() = about - R * about + shift * dir;
  return m;
}

std::string init_arguments(const Eigen::Matrix4d& m) {
  const Eigen::Quaterniond q(m.topLeftCorner<3, 3>());
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g %.12g %.12g %.12g %.12g", m(0, 3), m(1, 3), m(2, 3), q.x(), q.y(), q.z(), q.w());
  return buf;
}

int bench(const Options& opt) {
  const fs::path data = opt.conf.parent_path();
  const auto poses = sfc::mesh_cli::read_conf_poses(opt.conf);
  if (poses.empty()) throw std::runtime_error(opt.conf.string() + ": no 'bmesh' lines");
  // Views in the .conf's order (the map is sorted by name; the first bmesh line is the reference).
  std::vector<std::string> order;
  {
    std::ifstream in(opt.conf);
    for (std::string line; std::getline(in, line);) {
      std::istringstream ls(line);
      std::string key, name;
      if (ls >> key >> name && key == "bmesh") order.push_back(name);
    }
  }
  std::vector<View> views;
  std::vector<sfc::mesh_cli::NamedGrid> grids;
  for (const auto& name : order) {
    View v{name, data / name, poses.at(name), {}, {}, {}};
    auto g = sfc::mesh_cli::load_grids(v.file);
    for (auto& one : g) grids.push_back(one);
    const TriangleMesh mesh = sfc::mesh_cli::load_surface(v.file, {});
    v.surface = to_surface(mesh, v.pose);
    std::size_t n = 0;
    for (const auto& one : g)
      for (std::size_t i = 0; i < one.grid.size(); ++i)
        if (one.grid.valid[i]) {
          const Eigen::Vector3d p = one.grid.points[i].cast<double>();
          v.world.push_back(v.pose.topLeftCorner<3, 3>() * p + v.pose.topRightCorner<3, 1>());
          v.centroid_scan += p, ++n;
        }
    if (n) v.centroid_scan /= static_cast<double>(n);
    std::printf("view %-12s %zu points, %zu triangles (%s)\n", name.c_str(), v.world.size(), v.surface.triangles.size(),
                g.front().source.c_str());
    views.push_back(std::move(v));
  }
  const double spacing = median_spacing(grids);
  const double voxel = opt.voxel > 0 ? opt.voxel : spacing;
  Eigen::AlignedBox3d box;
  for (const auto& v : views)
    for (const auto& p : v.world) box.extend(p);
  const double radius = 0.5 * box.diagonal().norm();
  std::printf("%zu views, median pixel spacing %.4g, voxel %.4g, object radius %.4g (scan units)\n", views.size(), spacing,
              voxel, radius);

  // How the views agree under the .conf: the fraction of each view's points within 2 voxels of
  // another view's surface (misplaced views overlap nowhere), and each pair's overlap.
  std::vector<std::vector<double>> overlap(views.size(), std::vector<double>(views.size(), 0));
  std::vector<double> agreement;
  for (std::size_t i = 0; i < views.size(); ++i) {
    std::vector<double> nearest(views[i].world.size(), HUGE_VAL);
    for (std::size_t j = 0; j < views.size(); ++j) {
      if (j == i) continue;
      const auto d = sfc::superquadric::distances_to_mesh(views[i].world, views[j].surface);
      overlap[i][j] = fraction_within(d, 2 * voxel);
      for (std::size_t k = 0; k < d.size(); ++k) nearest[k] = std::min(nearest[k], d[k]);
    }
    agreement.push_back(fraction_within(nearest, 2 * voxel));
  }
  double seen_twice = 0, points = 0;
  for (std::size_t i = 0; i < views.size(); ++i)
    seen_twice += agreement[i] * static_cast<double>(views[i].world.size()), points += static_cast<double>(views[i].world.size());
  std::printf("views' agreement under the poses: %.1f %% of the points lie within 2 voxels of another view's surface "
              "(per view %.1f to %.1f %%)\n",
              100 * seen_twice / points, 100 * *std::min_element(agreement.begin(), agreement.end()),
              100 * *std::max_element(agreement.begin(), agreement.end()));

  const fs::path work = opt.work.empty() ? fs::temp_directory_path() / ("bench_range_scans." + std::to_string(::getpid())) : opt.work;
  fs::create_directories(work);
  const std::string tools = opt.tools.string();

  // 1. Integration through the tool.
  if (!opt.skip_integration) {
    std::string command = quoted(tools + "/sfc-integrate");
    for (const auto& v : views) command += " " + quoted(v.file.string());
    char voxel_text[64];
    std::snprintf(voxel_text, sizeof voxel_text, "%.9g", voxel);
    const fs::path integrated = work / "integrated.ply";
    command += " --poses " + quoted(opt.conf.string()) + " --voxel " + voxel_text + " -o " + quoted(integrated.string());
    std::printf("\n$ %s\n", command.c_str());
    const RunResult ri = run(command, work / "integrate.out");
    std::printf("%s", ri.out.c_str());
    if (ri.status != 0) throw std::runtime_error("sfc-integrate exited " + std::to_string(ri.status));
    const TriangleMesh model = sfc::geometry::read_mesh(integrated);
    const auto model_surface = to_surface(model, Eigen::Matrix4d::Identity());
    std::vector<double> to_model;
    for (const auto& v : views) {
      const auto d = sfc::superquadric::distances_to_mesh(v.world, model_surface);
      const Quantiles q = quantiles(d);
      std::printf("  %-12s input -> integrated surface: median %.3g, p95 %.3g, within 2 voxels %.1f %%\n", v.name.c_str(),
                  q.median, q.p95, 100 * fraction_within(d, 2 * voxel));
      to_model.insert(to_model.end(), d.begin(), d.end());
    }
    std::vector<Eigen::Vector3d> model_vertices(model_surface.vertices);
    std::vector<double> to_inputs(model_vertices.size(), HUGE_VAL);
    for (const auto& v : views) {
      const auto d = sfc::superquadric::distances_to_mesh(model_vertices, v.surface);
      for (std::size_t i = 0; i < d.size(); ++i) to_inputs[i] = std::min(to_inputs[i], d[i]);
    }
    const Quantiles qa = quantiles(to_model), qb = quantiles(to_inputs);
    std::printf("integration: %zu vertices, %zu triangles, sfc-integrate %.2f s wall, %.2f s CPU\n", model.vertex_count(),
                model.triangle_count(), ri.wall_s, ri.cpu_s);
    std::printf("  all %zu input points -> integrated surface: median %.3g (%.2f voxel), p95 %.3g (%.2f voxel), within 1 "
                "voxel %.1f %%, within 2 voxels %.1f %%\n",
                to_model.size(), qa.median, qa.median / voxel, qa.p95, qa.p95 / voxel, 100 * fraction_within(to_model, voxel),
                100 * fraction_within(to_model, 2 * voxel));
    std::printf("  integrated vertices -> nearest input view: median %.3g, p95 %.3g, max %.3g, farther than 2 voxels %.2f %%\n",
                qb.median, qb.p95, qb.max, 100 * (1 - fraction_within(to_inputs, 2 * voxel)));
    if (!opt.reference.empty()) {
      const auto reference = to_surface(sfc::mesh_cli::load_mesh_or_points(opt.reference), Eigen::Matrix4d::Identity());
      const Quantiles to_ref = quantiles(sfc::superquadric::distances_to_mesh(model_vertices, reference));
      const Quantiles from_ref = quantiles(sfc::superquadric::distances_to_mesh(reference.vertices, model_surface));
      std::printf("  reference %s: integrated -> reference median %.3g, p95 %.3g; reference -> integrated median %.3g, p95 %.3g\n",
                  opt.reference.filename().c_str(), to_ref.median, to_ref.p95, from_ref.median, from_ref.p95);
    }
  }

  // 2. Registration through the tool, onto the most overlapping view, in two calls: a gate wide
  // enough for the perturbed start, then from that result a gate of a few pixel spacings. One wide
  // gate pairs the part of a view beyond the other's border with that border and biases partial
  // overlaps; a narrow one cannot reach from the start.
  if (views.size() < 2 || opt.trials == 0) return 0;
  const double angle = opt.angle_deg * std::numbers::pi / 180;
  const double shift = opt.shift > 0 ? opt.shift : 0.02 * radius;
  const double fine_gate = opt.max_distance > 0 ? opt.max_distance : 5 * spacing;
  std::printf("\nregistration: %d trials per view, %.3g deg about a random axis through the view's centroid + %.3g shift; "
              "sfc register with --max-distance = the start's largest displacement, then again from its result with "
              "--max-distance %.3g (5 pixel spacings)\n",
              opt.trials, opt.angle_deg, shift, fine_gate);
  std::mt19937 rng(opt.seed);
  struct Stage {
    std::vector<double> rot, trans, seconds, cpu;
    int converged = 0;
  } stages[2];
  int runs = 0;
  auto register_once = [&](const View& s, const View& t, const Eigen::Matrix4d& init, double gate, const Eigen::Matrix4d& truth,
                           Stage& stage, Eigen::Matrix4d& result) {
    const std::string cmd = quoted(tools + "/sfc-register") + " " + quoted(s.file.string()) + " " + quoted(t.file.string()) +
                            " --json --max-distance " + std::to_string(gate) + " --init " + init_arguments(init);
    const RunResult rr = run(cmd, work / "register.out");
    if (rr.status != 0 && rr.status != 3) throw std::runtime_error("sfc-register exited " + std::to_string(rr.status) + ": " + cmd);
    const auto j = nlohmann::json::parse(rr.out);
    for (int r = 0; r < 4; ++r)
      for (int col = 0; col < 4; ++col) result(r, col) = j["transform"][r][col].get<double>();
    const double re = sfc::geometry::rotation_difference_deg(result, truth), te = sfc::geometry::translation_difference(result, truth);
    const bool ok = j["converged"].get<bool>();
    stage.converged += ok;
    stage.rot.push_back(re), stage.trans.push_back(te), stage.seconds.push_back(rr.wall_s), stage.cpu.push_back(rr.cpu_s);
    std::printf(" -> %s %.4f deg / %.3g (rms %.3g, %d it, %.2f s CPU)", ok ? "" : "NOT converged", re, te, j["rms"].get<double>(),
                j["iterations"].get<int>(), rr.cpu_s);
  };
  for (std::size_t i = 1; i < views.size(); ++i) {
    std::size_t best = 0;
    double best_overlap = -1;
    for (std::size_t j = 0; j < views.size(); ++j)
      if (j != i && overlap[i][j] > best_overlap) best_overlap = overlap[i][j], best = j;
    const View& s = views[i];
    const View& t = views[best];
    const Eigen::Matrix4d truth = t.pose.inverse() * s.pose;  // source scan -> target scan
    const Eigen::Vector3d c = truth.topLeftCorner<3, 3>() * s.centroid_scan + truth.topRightCorner<3, 1>();
    double view_radius = 0;
    for (const auto& p : s.world) view_radius = std::max(view_radius, (s.pose.inverse().topLeftCorner<3, 3>() * p +
                                                                        s.pose.inverse().topRightCorner<3, 1>() - s.centroid_scan).norm());
    const double gate = shift + angle * view_radius;
    for (int k = 0; k < opt.trials; ++k) {
      const Eigen::Matrix4d init = perturbation(rng, angle, shift, c) * truth;
      std::printf("  %-10s onto %-10s (overlap %4.1f %%) start %.2f deg / %.3g, gate %.3g", s.name.c_str(), t.name.c_str(),
                  100 * best_overlap, sfc::geometry::rotation_difference_deg(init, truth),
                  sfc::geometry::translation_difference(init, truth), gate);
      Eigen::Matrix4d coarse, fine;
      register_once(s, t, init, gate, truth, stages[0], coarse);
      register_once(s, t, coarse, fine_gate, truth, stages[1], fine);
      std::printf("\n");
      ++runs;
    }
  }
  for (int k = 0; k < 2; ++k) {
    const Stage& st = stages[k];
    const Quantiles qr = quantiles(st.rot), qt = quantiles(st.trans), qs = quantiles(st.seconds), qc = quantiles(st.cpu);
    std::printf("registration, %s: %d of %d converged; rotation error median %.4f deg, p95 %.4f, max %.4f deg; translation "
                "error median %.3g, max %.3g (%.2f voxel); sfc-register median %.2f s wall, %.2f s CPU\n",
                k == 0 ? "wide gate" : "then narrow gate", st.converged, runs, qr.median, qr.p95, qr.max, qt.median, qt.max,
                qt.max / voxel, qs.median, qc.median);
  }
  if (opt.work.empty()) fs::remove_all(work);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return bench(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_range_scans: error: %s\n", e.what());
    return 1;
  }
}
