// Simulator: sheet-of-light scans of a Scene with noise and complete ground truth.
//
// For every column of every profile it casts the laser fan ray (first hit: the laser does not
// reach what a nearer part shadows), checks the camera can see the lit point (any hit on the
// segment to the camera), rejects grazing incidence, draws dropouts, Gaussian range noise and
// specular inter-reflections (a bounce the camera triangulates to a wrong range), and quantizes
// the range into the scanner's bins. Randomness comes from a counter-based generator keyed by
// (seed, pass, profile, column), so a profile does not depend on which profiles were simulated
// before it: profile-at-a-time and whole-image output are identical, and the same seed always
// gives byte-identical scans.
//
//   sfc::sim::Simulator sim(sfc::sim::load_scene("configs/scenes/sedan_exhaust.yaml"), 42);
//   sfc::sim::ProfileStream stream(sim);                 // for a live sensor
//   sfc::sim::SimulatedProfile profile;
//   while (stream.next(profile)) publish(profile);
//   sfc::range::Scan scan = sim.simulate(sim.pass_count());    // or whole range images
//   sfc::range::write_scan("out", scan, sfc::sim::to_yaml(sim.scene()));
#pragma once

#include "sfc/sim/ray_caster.hpp"
#include "sfc/sim/scanner_geometry.hpp"
#include "sfc/sim/scene.hpp"
#include "sfc/sim/trajectory_poses.hpp"

#include <sfc/range/scan_format.hpp>

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sfc::sim {

struct SimulatedProfile {
  std::size_t pass = 0;
  std::size_t index = 0;     // profile index within the pass
  double timestamp = 0;      // s since the start of the pass
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();          // true sensor -> world
  Eigen::Isometry3d nominal_pose = Eigen::Isometry3d::Identity();  // planned, without bumps
  std::vector<std::uint16_t> codes;     // range codes, no-measurement = 0xFFFF
  std::vector<std::uint16_t> part_ids;  // part the laser hit, 0 = none
  std::vector<std::uint8_t> status;     // sfc::range::PixelStatus
};

class Simulator {
 public:
  Simulator(Scene scene, std::uint64_t seed);

  const Scene& scene() const noexcept { return scene_; }
  std::uint64_t seed() const noexcept { return seed_; }
  const ScannerGeometry& geometry() const noexcept { return geometry_; }
  const RayCaster& caster() const noexcept { return caster_; }
  std::size_t pass_count() const noexcept { return poses_.pass_count(); }
  // Profiles of pass k; passes differ only when the scene gives a pass its own speed.
  std::size_t profiles_in_pass(std::size_t pass) const { return poses_.profiles_in_pass(pass); }
  // The largest profiles_in_pass.
  std::size_t profiles_per_pass() const noexcept { return poses_.profiles_per_pass(); }
  static constexpr std::uint16_t kNoMeasurement = 0xFFFF;

  // Fills `out` (its buffers are reused); thread-safe.
  void simulate_profile(std::size_t pass, std::size_t index, SimulatedProfile& out) const;
  range::ScanPass simulate_pass(std::size_t pass) const;
  // The first `passes` passes (at most pass_count()) with calibration and metadata.
  range::Scan simulate(std::size_t passes) const;

 private:
  Scene scene_;
  std::uint64_t seed_;
  ScannerGeometry geometry_;
  TrajectoryPoses poses_;
  RayCaster caster_;
};

// Emits the profiles of all passes in order, one at a time, as fast as the caller pulls them
// (pacing to the scanner's rate is the caller's business: profile.timestamp says when).
class ProfileStream {
 public:
  explicit ProfileStream(const Simulator& simulator, std::size_t passes = SIZE_MAX);
  bool next(SimulatedProfile& out);

 private:
  const Simulator& simulator_;
  std::size_t passes_;
  std::size_t pass_ = 0;
  std::size_t index_ = 0;
};

}  // namespace sfc::sim
