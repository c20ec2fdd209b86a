// bench_threat: the threat check over randomized inspections of each vehicle scene.
//
// Per vehicle: a reference from one generated clean inspection (its own parking and passes), then
// N inspections, each with its own parking, passes and noise (sfc::sim::random_scene): half clean,
// half with one foreign object of a random shape, size class and zone; optionally a few with a
// part taken away (--remove NAME). Each goes through the brick's path (vehicle model, underside,
// threat check) and is scored: an object is detected when an ALARM's added finding lies within
// 5 cm of its true centre; a clean inspection with an ALARM is a false alarm. Prints per vehicle
// and size class the detection rate and localisation error, the false-alarm rate, and the ROC as
// the decision volume (the largest added finding's) varies.
//
//   bench_threat [--inspections 20] [--seed 1] [--remove heat_shield] [--verbose] [VEHICLE.yaml ...]
#include "../../fusion/vehicle/vehicle_truth.hpp"

#include <sfc/sim/scene_generator.hpp>
#include <sfc/threat/check.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

struct Outcome {
  bool object = false, removed = false;
  std::string size_class;
  double volume_l = 0;
  bool alarm = false, located = false, missing_found = false, registered = false;
  double error_m = -1;             // nearest added finding to the object
  double largest_added_l = 0;      // the decision score
};

Eigen::Vector3d part_centre(const sfc::sim::Scene& scene, std::uint16_t id) {
  for (const auto& p : scene.parts)
    if (p.id == id) return p.kind == sfc::sim::Part::Kind::plane ? p.plane.center : p.superquadric.translation;
  return Eigen::Vector3d::Zero();
}

}  // namespace

int main(int argc, char** argv) {
  int inspections = 20;
  std::uint64_t first_seed = 1;
  std::vector<std::string> remove;
  bool verbose = false;
  std::vector<std::filesystem::path> vehicles;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--inspections") && i + 1 < argc) inspections = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) first_seed = std::stoull(argv[++i]);
    else if (!std::strcmp(argv[i], "--remove") && i + 1 < argc) remove.emplace_back(argv[++i]);
    else if (!std::strcmp(argv[i], "--verbose")) verbose = true;
    else if (!std::strcmp(argv[i], "--help")) {
      std::puts("bench_threat [--inspections N] [--seed S] [--remove PART] [--verbose] [VEHICLE.yaml ...]");
      return 0;
    } else vehicles.emplace_back(argv[i]);
  }
  if (vehicles.empty())
    for (const char* v : {"sedan", "suv", "pickup", "van", "small_truck"})
      vehicles.push_back(std::filesystem::path(SFC_SCENES_DIR) / (std::string(v) + ".yaml"));

  std::printf("threat check: %d randomized inspections per vehicle (half with an object), seeds from %llu\n",
              inspections, static_cast<unsigned long long>(first_seed));
  for (const auto& file : vehicles) {
    const auto vehicle = sfc::sim::load_scene(file);
    const std::string kind = file.stem().string();
    // The reference: a clean inspection of its own.
    const auto ref_scene = sfc::sim::random_scene(vehicle, kind, first_seed + 100000);
    const auto ref_model = sfc::vehicle::testing::build_model(sfc::vehicle::testing::simulate_inspection(ref_scene, first_seed + 100000));
    const auto reference = sfc::threat::sample_underside(ref_model.model.mesh);
    sfc::threat::CheckOptions permissive;  // scores every added finding, for the ROC
    permissive.min_volume_m3 = 0;
    permissive.min_area_m2 = 0;
    std::vector<Outcome> outcomes;
    for (int k = 0; k < inspections; ++k) {
      const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(k);
      sfc::sim::GeneratorOptions g;
      Outcome o;
      o.object = k % 2 == 1;
      o.removed = !remove.empty() && k % 4 == 2;
      if (o.object) g.object = sfc::sim::ObjectRequest{};
      if (o.removed) g.remove = remove;
      sfc::sim::Scene scene;
      try {
        scene = sfc::sim::random_scene(vehicle, kind, seed, g);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "\n%s seed %llu: %s (skipped)\n", kind.c_str(), static_cast<unsigned long long>(seed), e.what());
        continue;
      }
      const auto built = sfc::vehicle::testing::build_model(sfc::vehicle::testing::simulate_inspection(scene, seed));
      const auto surface = sfc::threat::sample_underside(built.model.mesh);
      const auto result = sfc::threat::check_underside(reference, surface);
      const auto scored = sfc::threat::check_underside(reference, surface, permissive);
      o.registered = result.registered;
      o.alarm = result.level == sfc::threat::Level::kAlarm;
      for (const auto& f : scored.findings)
        if (f.kind == sfc::threat::Finding::Kind::kAdded) o.largest_added_l = std::max(o.largest_added_l, f.volume_m3 * 1e3);
      o.missing_found = std::any_of(result.findings.begin(), result.findings.end(),
                                    [](const auto& f) { return f.kind == sfc::threat::Finding::Kind::kMissing; });
      if (o.object && scene.generated && scene.generated->foreign_object) {
        o.size_class = scene.generated->foreign_object->size_class;
        o.volume_l = scene.generated->foreign_object->volume_l;
        const Eigen::Vector3d truth = part_centre(scene, scene.generated->foreign_object->id);
        const Eigen::Matrix4d back = result.registration.inverse();
        for (const auto& f : result.findings) {
          if (f.kind != sfc::threat::Finding::Kind::kAdded) continue;
          const Eigen::Vector3d in_inspection = back.topLeftCorner<3, 4>() * f.centre.homogeneous();
          const Eigen::Vector3d world = built.model.frame.vehicle_to_world * in_inspection;
          const double e = (world - truth).norm();
          if (o.error_m < 0 || e < o.error_m) o.error_m = e;
        }
        o.located = o.alarm && o.error_m >= 0 && o.error_m <= 0.05;
      }
      if (verbose) {
        auto frame_text = [](const sfc::vehicle::VehicleFrame& f) {
          const Eigen::Matrix3d r = f.vehicle_to_world.linear();
          char b[160];
          std::snprintf(b, sizeof b, "origin (%.3f, %.3f, %.3f) yaw %.2f deg", f.vehicle_to_world.translation().x(),
                        f.vehicle_to_world.translation().y(), f.vehicle_to_world.translation().z(),
                        std::atan2(r(1, 0), r(0, 0)) * 180 / 3.14159265);
          return std::string(b);
        };
        const auto park = sfc::sim::parking_transform(*scene.generated);
        std::fprintf(stderr, "\n  reference frame %s; inspection frame %s; parking (%.3f, %.3f) yaw %.2f deg\n",
                     frame_text(ref_model.model.frame).c_str(), frame_text(built.model.frame).c_str(),
                     park.translation().x(), park.translation().y(),
                     std::atan2(park.linear()(1, 0), park.linear()(0, 0)) * 180 / 3.14159265);
      }
      if (verbose)
        std::fprintf(stderr, "\n  seed %llu%s: %s (rms %.2f mm, overlap %.2f)\n", static_cast<unsigned long long>(seed),
                     o.object ? (" object " + o.size_class).c_str() : "", result.summary().c_str(),
                     result.registration_rms * 1e3, result.registration_overlap);
      outcomes.push_back(o);
      std::fprintf(stderr, "\r%s: inspection %d of %d", kind.c_str(), k + 1, inspections);
    }
    std::fprintf(stderr, "\n");

    std::printf("\n%s\n", kind.c_str());
    int clean = 0, false_alarms = 0, unregistered = 0;
    std::map<std::string, std::pair<int, int>> by_size;  // located, total
    std::map<std::string, std::vector<double>> errors;
    for (const auto& o : outcomes) {
      unregistered += !o.registered;
      if (!o.object && !o.removed) clean++, false_alarms += o.alarm;
      if (o.object) {
        auto& s = by_size[o.size_class];
        s.first += o.located, s.second += 1;
        if (o.error_m >= 0) errors[o.size_class].push_back(o.error_m);
      }
    }
    std::printf("  false alarms: %d of %d clean inspections; registration failed in %d of %zu\n", false_alarms, clean,
                unregistered, outcomes.size());
    for (const auto& [size, s] : by_size) {
      auto& e = errors[size];
      std::sort(e.begin(), e.end());
      std::printf("  objects %-3s (%4.2f L): located %d of %d, localisation error median %.1f cm\n", size.c_str(),
                  sfc::sim::volume_litres(*sfc::sim::object_size_from_string(size)), s.first, s.second,
                  e.empty() ? -1.0 : 100 * e[e.size() / 2]);
    }
    if (!remove.empty()) {
      int removed = 0, found = 0;
      for (const auto& o : outcomes) removed += o.removed, found += o.removed && o.missing_found;
      std::printf("  removed parts found missing: %d of %d\n", found, removed);
    }
    std::printf("  ROC (decision: largest added finding >= V litres): V, detection, false alarms\n");
    for (double v : {0.0, 0.01, 0.02, 0.05, 0.1, 0.2}) {
      int det = 0, objects = 0, fa = 0, cleans = 0;
      for (const auto& o : outcomes) {
        if (o.object) objects++, det += o.largest_added_l > v && o.error_m >= 0 && o.error_m <= 0.05;
        else if (!o.removed) cleans++, fa += o.largest_added_l > v;
      }
      std::printf("    %.2f L: %d/%d, %d/%d\n", v, det, objects, fa, cleans);
    }
  }
  return 0;
}
