// Simulated inspections with ground truth, and how a vehicle model is scored against it: shared by
// the vehicle tests and tests/bench/vehicle.
//
// An inspection is every pass of a scene, cut into 512-profile images as the sim-scanner plugin
// cuts them and calibrated as range-mesh calibrates them. The truth of a measured pixel is the
// exact surface point its laser ray hits (cast again through the scene, without noise or
// quantization) and the part it belongs to. A model is scored on that seen surface:
//  (a) per true part, the median distance from its seen surface to the model fitted to it (the
//      fitted part most of its model vertices belong to);
//  (b) Hoover's measures (T = 0.8) of the model's segmentation, each model vertex taking the part
//      of the nearest true seen point within `truth_radius`;
//  (c) the share of the seen surface within 5 mm of some fitted part.
//
//   auto inspection = sfc::vehicle::testing::simulate_inspection(scene, 7);
//   sfc::vehicle::InspectionModel model;
//   for (const auto& im : inspection.images) model.add_image(im.grid, im.pass);
//   auto vehicle = sfc::vehicle::build_vehicle_model(model.extract(), model.travel_direction());
//   auto score = sfc::vehicle::testing::score(vehicle, inspection);
#pragma once

#include <sfc/geometry/organized_grid.hpp>
#include <sfc/geometry/point_kd_tree.hpp>
#include <sfc/geometry/segmentation_scores.hpp>
#include <sfc/range/organized_points.hpp>
#include <sfc/sim/simulator.hpp>
#include <sfc/superquadric/model.hpp>
#include <sfc/vehicle/inspection_model.hpp>
#include <sfc/vehicle/vehicle_model.hpp>

#include <algorithm>
#include <ctime>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace sfc::vehicle::testing {

struct Image {
  std::uint32_t pass = 0;
  geometry::OrganizedGrid grid;
};

struct SimulatedInspection {
  sim::Scene scene;
  std::vector<Image> images;
  std::vector<Eigen::Vector3d> truth_points;  // exact seen surface points, world frame
  std::vector<int> truth_parts;               // their part ids
};

// Every pass of `scene` (or the first `passes`), seeded noise; `nominal`: the images carry the
// planned poses (odometry without bumps) instead of the true ones.
inline SimulatedInspection simulate_inspection(const sim::Scene& scene, std::uint64_t seed, bool nominal = false,
                                               std::size_t passes = SIZE_MAX, std::size_t profiles_per_image = 512) {
  const sim::Simulator simulator(scene, seed);
  const range::Calibration calibration = simulator.geometry().calibration();
  SimulatedInspection out;
  out.scene = scene;
  for (std::size_t pass = 0; pass < std::min(passes, simulator.pass_count()); ++pass) {
    const range::ScanPass scan = simulator.simulate_pass(pass);
    const std::size_t width = scan.range.width(), profiles = scan.range.profiles();
    for (std::size_t first = 0; first < profiles; first += profiles_per_image) {
      const std::size_t count = std::min(profiles_per_image, profiles - first);
      range::RangeImage image(width, count, scan.range.no_measurement());
      std::copy(scan.range.codes().begin() + static_cast<std::ptrdiff_t>(first * width),
                scan.range.codes().begin() + static_cast<std::ptrdiff_t>((first + count) * width), image.codes().begin());
      const auto& all_poses = nominal ? scan.nominal_poses : scan.poses;
      std::vector<Eigen::Isometry3d> poses(all_poses.begin() + static_cast<std::ptrdiff_t>(first),
                                           all_poses.begin() + static_cast<std::ptrdiff_t>(first + count));
      const std::vector<Eigen::Isometry3d> true_poses(scan.poses.begin() + static_cast<std::ptrdiff_t>(first),
                                                      scan.poses.begin() + static_cast<std::ptrdiff_t>(first + count));
      auto points = range::to_points(image, calibration, range::ProfilePoses::per_profile(std::move(poses)));
      // The truth comes through the true poses, whatever the images carry.
      const auto true_points = range::to_points(image, calibration, range::ProfilePoses::per_profile(true_poses));
      Image im;
      im.pass = static_cast<std::uint32_t>(pass);
      im.grid = geometry::OrganizedGrid(static_cast<int>(width), static_cast<int>(count));
      im.grid.points = std::move(points.points);
      im.grid.valid = std::move(points.valid);
      im.grid.sensor_origins = std::move(points.origins);
      for (std::size_t i = 0; i < width * count; ++i) {
        const std::size_t k = first * width + i;
        if (!true_points.valid[i] || scan.pixel_status[k] != static_cast<std::uint8_t>(range::PixelStatus::measured))
          continue;
        const Eigen::Vector3d o = true_points.origins[i].cast<double>();
        const Eigen::Vector3d d = (true_points.points[i].cast<double>() - o).normalized();
        const auto hit = simulator.caster().first_hit(o, d, 0.0, 5.0);
        if (!hit || hit->part_id != scan.part_ids[k]) continue;
        out.truth_points.push_back(o + hit->t * d);
        out.truth_parts.push_back(hit->part_id);
      }
      out.images.push_back(std::move(im));
    }
  }
  return out;
}

// The brick's path over a simulated inspection: every image registered and fused, then the model.
struct BuiltModel {
  VehicleModel model;
  std::size_t passes = 0, images = 0, images_registered = 0;
  double registration_rms = 0;
  double fuse_cpu_ms = 0;   // registration and integration, all images
  double model_cpu_ms = 0;  // extraction, vehicle frame, segmentation, fitting
};

inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

inline BuiltModel build_model(const SimulatedInspection& inspection, const InspectionOptions& inspection_options = {},
                              const VehicleModelOptions& model_options = {}) {
  BuiltModel b;
  InspectionModel fused(inspection_options);
  const double t0 = thread_cpu_ms();
  for (const auto& im : inspection.images) fused.add_image(im.grid, im.pass);
  const double t1 = thread_cpu_ms();
  b.model = build_vehicle_model(fused.extract(), fused.travel_direction(), model_options);
  b.model_cpu_ms = thread_cpu_ms() - t1;
  b.fuse_cpu_ms = t1 - t0;
  b.passes = fused.passes();
  b.images = fused.images();
  b.images_registered = fused.images_registered();
  b.registration_rms = fused.registration_rms();
  return b;
}

struct PartScore {
  int id = 0;
  std::string name;
  std::size_t seen_points = 0;
  int fitted_label = -1;               // -1: no fitted part took it
  double median_distance = std::numeric_limits<double>::infinity();  // m, (a)
  Primitive primitive = Primitive::kSuperquadric;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the fitted part's, world frame
  Eigen::Vector3d sorted_size = Eigen::Vector3d::Zero();
  bool correctly_detected = false;     // Hoover
};

struct InspectionScore {
  std::vector<PartScore> parts;        // true parts with >= min_share of the seen points
  geometry::HooverScores hoover;       // (b), over those parts
  double explained_share = 0;          // (c)
};

inline InspectionScore score(const VehicleModel& model, const SimulatedInspection& truth, double min_share = 0.01,
                             double truth_radius = 0.006, double explained_tolerance = 0.005) {
  InspectionScore s;
  const Eigen::Isometry3d to_vehicle = model.frame.world_to_vehicle();
  std::vector<Eigen::Vector3f> truth_vehicle;
  truth_vehicle.reserve(truth.truth_points.size());
  for (const auto& p : truth.truth_points) truth_vehicle.push_back((to_vehicle * p).cast<float>());
  std::map<int, std::size_t> seen;
  for (int id : truth.truth_parts) ++seen[id];
  const double total = static_cast<double>(truth.truth_parts.size());
  std::map<int, bool> scored;
  for (const auto& [id, n] : seen) scored[id] = static_cast<double>(n) >= min_share * total;

  // Truth per model vertex, and which fitted label each true part's vertices mostly carry.
  const geometry::PointKdTree truth_tree(truth_vehicle);
  std::vector<int> vertex_truth(model.mesh.vertex_count(), -1);
  std::map<int, std::map<int, std::size_t>> votes;
  for (std::size_t v = 0; v < model.mesh.vertex_count(); ++v) {
    std::uint32_t i;
    float d2;
    if (!truth_tree.nearest(model.mesh.vertices[v], i, d2) || std::sqrt(d2) > truth_radius) continue;
    const int id = truth.truth_parts[i];
    if (!scored[id]) continue;
    vertex_truth[v] = id;
    if (model.mesh.vertex_labels[v] >= 0) ++votes[id][model.mesh.vertex_labels[v]];
  }
  s.hoover = geometry::hoover_measures(vertex_truth, model.mesh.vertex_labels, 0.8);

  std::map<int, const VehiclePart*> by_label;
  for (const auto& p : model.parts) by_label[p.label] = &p;
  std::map<int, std::vector<double>> distances;
  std::size_t explained = 0;
  for (std::size_t i = 0; i < truth_vehicle.size(); ++i) {
    const Eigen::Vector3d p = truth_vehicle[i].cast<double>();
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& part : model.parts) nearest = std::min(nearest, surface_distance(part, p));
    if (nearest <= explained_tolerance) ++explained;
    const int id = truth.truth_parts[i];
    if (!scored[id]) continue;
    const auto& v = votes[id];
    if (v.empty()) continue;
    const int label = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    if (auto it = by_label.find(label); it != by_label.end())
      distances[id].push_back(surface_distance(*it->second, p));
  }
  s.explained_share = total > 0 ? static_cast<double>(explained) / total : 0.0;

  for (const auto& [id, n] : seen) {
    if (!scored[id]) continue;
    PartScore ps;
    ps.id = id;
    for (const auto& part : truth.scene.parts)
      if (part.id == id) ps.name = part.name;
    ps.seen_points = n;
    ps.correctly_detected = s.hoover.is_correctly_detected(id);
    auto& d = distances[id];
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
      ps.median_distance = d[d.size() / 2];
      const auto& v = votes[id];
      ps.fitted_label = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
      const VehiclePart& fitted = *by_label[ps.fitted_label];
      ps.primitive = fitted.primitive;
      ps.centre = model.frame.vehicle_to_world * fitted.parameters.translation;
      ps.sorted_size = fitted.parameters.size;
      std::sort(ps.sorted_size.data(), ps.sorted_size.data() + 3);
    }
    s.parts.push_back(ps);
  }
  return s;
}

}  // namespace sfc::vehicle::testing
