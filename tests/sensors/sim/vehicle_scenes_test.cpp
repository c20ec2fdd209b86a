// The five vehicle scenes of configs/scenes: what each must contain, and that the scanner sees
// every part it can reach.
#include <sfc/sim/part_geometry.hpp>
#include <sfc/sim/simulator.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <ostream>
#include <set>
#include <string>

namespace sfc::sim {
namespace {

using range::PixelStatus;

Scene vehicle(const std::string& name) { return load_scene(std::filesystem::path(SFC_SCENES_DIR) / (name + ".yaml")); }

struct Expectation {
  std::string name;
  double clearance_min, clearance_max;  // m: the lowest point, as such vehicles have
  bool ladder_frame;
  bool floor_in_reach;  // the truck's bed floor is 0.75 m above the sensor: beyond the 0.6 m window
};

void PrintTo(const Expectation& e, std::ostream* out) { *out << e.name; }

class VehicleScene : public ::testing::TestWithParam<Expectation> {};

TEST_P(VehicleScene, HasTheUndercarriageOfItsKind) {
  const Expectation& e = GetParam();
  const Scene scene = vehicle(e.name);
  std::map<PartClass, int> count;
  for (const Part& p : scene.parts) ++count[p.part_class];
  // The exhaust chain, a tank, the wheels, rails or a subframe, and sheets (floor, shields, walls).
  for (PartClass c : {PartClass::bent_pipe, PartClass::pipe, PartClass::muffler, PartClass::tank, PartClass::rail,
                      PartClass::suspension, PartClass::box})
    EXPECT_GE(count[c], 1) << e.name << " has no " << to_string(c);
  EXPECT_GE(count[PartClass::can], 1) << e.name << ": no catalytic converter or filter";
  EXPECT_GE(count[PartClass::wheel], 4) << e.name;
  EXPECT_GE(count[PartClass::sheet], 3) << e.name;
  if (e.ladder_frame) {
    EXPECT_GE(count[PartClass::rail], 6) << e.name << ": two rails and cross members";
  }
  // A floor (pan, cab or load floor), and a heat shield within the scanner's reach.
  bool floor = false, shield = false;
  for (const Part& p : scene.parts) {
    if (p.kind != Part::Kind::plane || std::abs(p.plane.normal.z()) < 0.9) continue;
    const bool reachable = p.plane.center.z() - scene.trajectory.sensor_height <= scene.scanner.range_far;
    if (p.name.find("floor") != std::string::npos && reachable) floor = true;
    if (p.name.find("shield") != std::string::npos && reachable) shield = true;
  }
  EXPECT_EQ(floor, e.floor_in_reach) << e.name;
  EXPECT_TRUE(shield) << e.name;
  // Ground clearance: the lowest part but the wheels.
  double lowest = 1e9;
  for (const Part& p : scene.parts)
    if (p.part_class != PartClass::wheel) lowest = std::min(lowest, part_bounds(p).lo.z());
  EXPECT_GE(lowest, e.clearance_min) << e.name;
  EXPECT_LE(lowest, e.clearance_max) << e.name;
  // Several passes at different offsets and headings, a bump and a hole.
  std::set<double> offsets;
  bool turned = false, bump = false, hole = false;
  for (const PassPlan& p : scene.trajectory.passes) {
    offsets.insert(p.lateral_offset);
    turned = turned || p.heading_deg != 0;
  }
  for (const Bump& b : scene.trajectory.bumps) (b.height > 0 ? bump : hole) = true;
  EXPECT_GE(offsets.size(), 5u) << e.name;
  EXPECT_TRUE(turned && bump && hole) << e.name;
}

// Every part within the scanner's reach is measured by some pixels in the scene's own passes
// (every 8th profile simulated: parts are centimetres long, profiles a millimetre apart).
TEST_P(VehicleScene, EveryReachablePartIsSeen) {
  const Expectation& e = GetParam();
  const Simulator sim(vehicle(e.name), 3);
  const Scene& scene = sim.scene();
  std::map<std::uint16_t, int> measured;
  SimulatedProfile profile;
  for (std::size_t pass = 0; pass < sim.pass_count(); ++pass)
    for (std::size_t i = 0; i < sim.profiles_in_pass(pass); i += 8) {
      sim.simulate_profile(pass, i, profile);
      for (std::size_t u = 0; u < profile.codes.size(); ++u)
        if (profile.status[u] == static_cast<std::uint8_t>(PixelStatus::measured)) ++measured[profile.part_ids[u]];
    }
  int unreachable = 0;
  for (const Part& p : scene.parts) {
    if (part_bounds(p).lo.z() - scene.trajectory.sensor_height > scene.scanner.range_far) {
      ++unreachable;
      EXPECT_EQ(measured[p.id], 0) << e.name << ": " << p.name << " is out of reach, yet measured";
      continue;
    }
    EXPECT_GE(measured[p.id], 30) << e.name << ": " << p.name << " (id " << p.id << ")";
  }
  EXPECT_LE(unreachable, 1) << e.name;  // the truck's bed floor
}

INSTANTIATE_TEST_SUITE_P(Shipped, VehicleScene,
                         ::testing::Values(Expectation{"sedan", 0.14, 0.18, false, true},
                                           Expectation{"suv", 0.2, 0.26, false, true},
                                           Expectation{"pickup", 0.22, 0.28, true, true},
                                           Expectation{"van", 0.18, 0.25, false, true},
                                           Expectation{"small_truck", 0.19, 0.25, true, false}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace sfc::sim
