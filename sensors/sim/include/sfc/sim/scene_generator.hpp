// Scene generator: randomized inspections of one vehicle, for benchmarks with ground truth.
//
// Starting from a vehicle's scene (configs/scenes/sedan.yaml, suv.yaml, ...) it parks the vehicle
// somewhere else (a rigid move of every part: a shift in x and y and a yaw about a vertical axis
// through the vehicle's centre), perturbs every pass (lateral offset, heading, speed) and keeps
// the passes in the vehicle's nominal lane in the world, lengthened where needed so they still
// run under the whole parked vehicle. Optionally it takes parts out (a missing-part scenario)
// and adds one foreign object — a box, pipe, flat package, ball or brick of 0.1 to 2 litres —
// where it can be reached from below: against the floor pan, beside the exhaust, under a frame
// rail or against a wheel-house wall, touching no part, with nothing between it and the road,
// and inside some pass's view. Ranges and placement rules: docs/simulator.md.
//
// Determinism: every number comes from a counter-based generator keyed by (seed, purpose, index),
// so a seed gives the same scene on every platform, and the parking and passes of a seed do not
// depend on whether an object is added or a part removed (a clean and a tampered inspection of
// the same seed differ only by the object).
//
//   sfc::sim::GeneratorOptions options;
//   options.object = sfc::sim::ObjectRequest{sfc::sim::ObjectShape::box, sfc::sim::ObjectSize::s, {}};
//   sfc::sim::Scene scene = sfc::sim::random_scene(sfc::sim::load_scene("configs/scenes/sedan.yaml"),
//                                                  "sedan", /*seed=*/7, options);
//   scene.generated->foreign_object->id;   // the object's part id, class foreign_object
//   std::string text = sfc::sim::to_yaml(scene);
#pragma once

#include "sfc/sim/scene.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sfc::sim {

enum class ObjectShape { box, pipe, flat_package, ball, brick };
enum class ObjectSize { xs, s, m, l, xl };  // 0.1, 0.25, 0.5, 1 and 2 litres
enum class ObjectZone { floor, exhaust, rail, wheel_arch };

const char* to_string(ObjectShape shape);
const char* to_string(ObjectSize size);
const char* to_string(ObjectZone zone);
std::optional<ObjectShape> object_shape_from_string(std::string_view name);
std::optional<ObjectSize> object_size_from_string(std::string_view name);
std::optional<ObjectZone> object_zone_from_string(std::string_view name);
const std::vector<std::string>& object_shape_names();
const std::vector<std::string>& object_size_names();
const std::vector<std::string>& object_zone_names();
double volume_litres(ObjectSize size);

// What object to add; an unset field is drawn at random (a zone among those the vehicle has).
struct ObjectRequest {
  std::optional<ObjectShape> shape;
  std::optional<ObjectSize> size;
  std::optional<ObjectZone> zone;
};

struct GeneratorOptions {
  double lateral_offset = 0.15;    // m: each pass's offset moves by U(-x, x)
  double heading_deg = 3;          // each pass's heading turns by U(-x, x)
  double speed_min = 0.3;          // m/s: each pass drives at U(speed_min, speed_max)
  double speed_max = 0.7;
  double parking_offset = 0.3;     // m: the vehicle moves by U(-x, x) along world x and along y
  double parking_yaw_deg = 10;     // and turns by U(-x, x) about a vertical axis through its centre
  double coverage_margin = 0.15;   // m: passes start and end at least this far beyond the vehicle
  std::vector<std::string> remove;      // part names to take out
  std::optional<ObjectRequest> object;  // a foreign object to add
};

// The zones the vehicle offers an object (a zone needs its parts: an exhaust, a rail, a
// wheel-house wall, a floor within the scanner's reach).
std::vector<ObjectZone> object_zones(const Scene& vehicle);

// Throws std::invalid_argument for an option out of range, a part to remove that the scene does
// not have, or a requested zone the vehicle lacks (the message lists what is valid), and
// std::runtime_error when no placement for the object satisfies every rule.
Scene random_scene(const Scene& vehicle, std::string_view kind, std::uint64_t seed,
                   const GeneratorOptions& options = {});

// World <- nominal vehicle frame, the parking a generated scene records.
Eigen::Isometry3d parking_transform(const GeneratedRecord& record);

}  // namespace sfc::sim
