// bench_vehicle: one model per inspection against the simulator's ground truth.
//
// For each scene, N inspections (every pass of the scene, each inspection with its own noise
// seed) are registered, fused, segmented and fitted as the vehicle-model plugin does, and scored on
// the exact seen surface (tests/fusion/vehicle/vehicle_truth.hpp). Prints per scene and part:
// (a) the median distance from the part's seen surface to its fitted model (median and worst over
// the inspections), (b) how often Hoover (T = 0.8) counts it correctly detected, the primitive
// chosen, (d) the spread (1 sigma) of its fitted centre and sorted sizes across inspections; per
// scene: (c) the share of the seen surface within 5 mm of the report's parts, and (e) CPU per pass
// (registration and integration) and from the last image to the model (extraction, segmentation,
// fitting), thread CPU time.
//
//   bench_vehicle [--inspections 10] [--seed 1000] [--nominal] [--out DIR] [--verbose] [SCENE.yaml ...]
// (default: the shipped scenes). --out writes each model (vehicle frame, part labels) as PLY;
// --verbose lists each model's parts.
#include "../../fusion/vehicle/vehicle_truth.hpp"

#include <sfc/geometry/mesh_io.hpp>
#include <sfc/sim/scene.hpp>
#include <sfc/vehicle/inspection_model.hpp>

#include <ctime>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

double spread(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

struct PartRows {
  std::string name;
  std::vector<double> median_mm;
  int detected = 0, seen = 0, planar = 0;
  std::vector<double> cx, cy, cz, s0, s1, s2;
};

}  // namespace

int main(int argc, char** argv) {
  int inspections = 10;
  std::uint64_t first_seed = 1000;
  bool nominal = false, verbose = false;
  sfc::vehicle::InspectionOptions inspection_options;
  sfc::vehicle::VehicleModelOptions model_options;
  std::filesystem::path out_dir;
  std::vector<std::filesystem::path> scenes;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--inspections") && i + 1 < argc) inspections = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--nominal")) nominal = true;
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) first_seed = std::stoull(argv[++i]);
    else if (!std::strcmp(argv[i], "--verbose")) verbose = true;
    else if (!std::strcmp(argv[i], "--no-register")) inspection_options.register_passes = false;
    else if (!std::strcmp(argv[i], "--voxel") && i + 1 < argc) inspection_options.integration.voxel_size = std::stof(argv[++i]);
    else if (!std::strcmp(argv[i], "--join-pieces")) model_options.segmentation.join_surface_pieces = !model_options.segmentation.join_surface_pieces;
    else if (!std::strcmp(argv[i], "--cell-factor") && i + 1 < argc) model_options.segmentation.cell_factor = std::stof(argv[++i]);
    else if (!std::strcmp(argv[i], "--merge-depth") && i + 1 < argc) model_options.segmentation.watershed.merge_depth = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--help")) {
      std::puts("bench_vehicle [--inspections N] [--seed S] [--nominal] [--out DIR] [--verbose] [SCENE.yaml ...]");
      return 0;
    } else scenes.emplace_back(argv[i]);
  }
  if (scenes.empty())
    for (const char* s : {"sedan_exhaust.yaml", "axle_fuel_tank.yaml", "foreign_object.yaml"})
      scenes.push_back(std::filesystem::path(SFC_SCENES_DIR) / s);

  std::printf("vehicle model against ground truth: %d inspections per scene, %s poses\n", inspections,
              nominal ? "nominal (odometry)" : "true");
  for (const auto& scene_file : scenes) {
    const auto scene = sfc::sim::load_scene(scene_file);
    std::map<int, PartRows> rows;
    std::vector<double> explained, per_pass_ms, final_ms, hoover_share, rms_mm;
    std::size_t images = 0, registered = 0;
    int passes = 0;
    for (int k = 0; k < inspections; ++k) {
      const auto truth = sfc::vehicle::testing::simulate_inspection(scene, first_seed + static_cast<std::uint64_t>(k), nominal);
      const auto built = sfc::vehicle::testing::build_model(truth, inspection_options, model_options);
      const auto& vehicle = built.model;
      passes = static_cast<int>(built.passes);
      per_pass_ms.push_back(built.fuse_cpu_ms / std::max(passes, 1));
      final_ms.push_back(built.model_cpu_ms);
      rms_mm.push_back(built.registration_rms * 1e3);
      images += built.images, registered += built.images_registered;
      const auto s = sfc::vehicle::testing::score(vehicle, truth);
      if (!out_dir.empty()) {
        std::filesystem::create_directories(out_dir);
        sfc::geometry::write_ply(out_dir / (scene.name + "-" + std::to_string(k) + ".ply"), vehicle.mesh);
      }
      if (verbose) {
        for (const auto& p : vehicle.parts)
          std::printf("  label %3d %s %6zu pts size %.3f %.3f %.3f at %.3f %.3f %.3f e %.2f %.2f taper %.2f %.2f bend %.2f "
                      "mean %.2f mm inl %.2f seen %.2f (undeformed %.2f, deformed %.2f mm)\n",
                      p.label, p.primitive == sfc::vehicle::Primitive::kPlanarPatch ? "patch" : "sq   ", p.point_count,
                      p.parameters.size.x(), p.parameters.size.y(), p.parameters.size.z(), p.parameters.translation.x(),
                      p.parameters.translation.y(), p.parameters.translation.z(), p.parameters.epsilon1,
                      p.parameters.epsilon2, p.parameters.taper_x, p.parameters.taper_y, p.parameters.bend_curvature,
                      p.residual.mean * 1e3, p.inlier_fraction, p.seen_fraction, p.undeformed_mean * 1e3,
                      p.deformed_mean * 1e3);
        for (const auto& p : s.parts)
          std::printf("  truth %-20s -> label %3d, %.2f mm\n", p.name.c_str(), p.fitted_label, p.median_distance * 1e3);
        std::printf("  %zu vertices, frame floor %d (%zu vertices, rms %.2f mm), %s\n", vehicle.mesh.vertex_count(),
                    vehicle.frame.floor_found, vehicle.frame.floor_vertices, vehicle.frame.floor_rms * 1e3,
                    s.hoover.summary().c_str());
      }
      explained.push_back(s.explained_share);
      hoover_share.push_back(s.hoover.truth_regions ? static_cast<double>(s.hoover.correct) / s.hoover.truth_regions : 0);
      for (const auto& p : s.parts) {
        auto& r = rows[p.id];
        r.name = p.name;
        ++r.seen;
        r.median_mm.push_back(p.median_distance * 1e3);
        r.detected += p.correctly_detected;
        r.planar += p.primitive == sfc::vehicle::Primitive::kPlanarPatch;
        if (p.fitted_label >= 0) {
          r.cx.push_back(p.centre.x()), r.cy.push_back(p.centre.y()), r.cz.push_back(p.centre.z());
          r.s0.push_back(p.sorted_size.x()), r.s1.push_back(p.sorted_size.y()), r.s2.push_back(p.sorted_size.z());
        }
      }
      std::fprintf(stderr, "\r%s: inspection %d of %d", scene.name.c_str(), k + 1, inspections);
    }
    std::fprintf(stderr, "\n");
    std::printf("\n%s (%d passes)\n", scene.name.c_str(), passes);
    std::printf("  %-22s %6s %9s %9s %9s %7s %12s %12s\n", "part", "seen", "(a) p50mm", "(a) max", "(b) det", "planar",
                "(d) centre", "(d) size");
    for (const auto& [id, r] : rows) {
      const double centre_mm = 1e3 * std::sqrt(std::pow(spread(r.cx), 2) + std::pow(spread(r.cy), 2) + std::pow(spread(r.cz), 2));
      const double size_mm = 1e3 * std::max({spread(r.s0), spread(r.s1), spread(r.s2)});
      std::printf("  %-22s %6d %9.2f %9.2f %8d/%d %7d %10.1fmm %10.1fmm\n", r.name.c_str(), r.seen,
                  quantile(r.median_mm, 0.5), quantile(r.median_mm, 1.0), r.detected, r.seen, r.planar, centre_mm, size_mm);
    }
    std::printf("  (b) correct detections %.0f %% (median share per inspection)\n", 100 * quantile(hoover_share, 0.5));
    std::printf("  (c) seen surface within 5 mm of a part: median %.1f %%, worst %.1f %%\n", 100 * quantile(explained, 0.5),
                100 * quantile(explained, 0.0));
    std::printf("  (e) CPU per pass %.0f ms (median); last image to model %.0f ms (median), %.0f ms (worst)\n",
                quantile(per_pass_ms, 0.5), quantile(final_ms, 0.5), quantile(final_ms, 1.0));
    std::printf("  registration: %zu of %zu images refined by ICP, rms %.2f mm (median)\n", registered, images,
                quantile(rms_mm, 0.5));
  }
  return 0;
}
