// The scene generator against its promises: deterministic per seed, within its stated ranges,
// parts moved rigidly, passes still under the whole parked vehicle, foreign objects that touch
// no part, hang free below and are measured by the laser, and clear errors.
#include <sfc/sim/part_geometry.hpp>
#include <sfc/sim/scene_generator.hpp>
#include <sfc/sim/simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>

namespace sfc::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const std::vector<std::string> kVehicles = {"sedan", "suv", "pickup", "van", "small_truck"};

const Scene& vehicle(const std::string& name) {
  static std::map<std::string, Scene> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, load_scene(std::filesystem::path(SFC_SCENES_DIR) / (name + ".yaml"))).first;
  return it->second;
}

GeneratorOptions with_object(ObjectRequest request = {}) {
  GeneratorOptions o;
  o.object = request;
  return o;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneGenerator, TheSameSeedGivesTheSameSceneAndAnotherSeedAnother) {
  const Scene& sedan = vehicle("sedan");
  const std::string a = to_yaml(random_scene(sedan, "sedan", 42, with_object()));
  EXPECT_EQ(a, to_yaml(random_scene(sedan, "sedan", 42, with_object())));
  EXPECT_NE(a, to_yaml(random_scene(sedan, "sedan", 43, with_object())));
  // The output is a valid scene file that loads back to the same scene.
  EXPECT_EQ(to_yaml(parse_scene(a, "generated.yaml")), a);
}

TEST(SceneGenerator, PassesAndParkingStayWithinTheirRangesAndSpanThem) {
  const GeneratorOptions ranges;
  double max_offset = 0, max_heading = 0, min_speed = 1e9, max_speed = 0, max_park = 0, max_yaw = 0;
  for (const std::string& name : kVehicles) {
    const Scene& nominal = vehicle(name);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scene s = random_scene(nominal, name, seed);
      ASSERT_TRUE(s.generated);
      const GeneratedRecord& g = *s.generated;
      EXPECT_EQ(g.vehicle, name);
      EXPECT_EQ(g.seed, seed);
      ASSERT_EQ(s.trajectory.passes.size(), nominal.trajectory.passes.size());
      for (std::size_t k = 0; k < s.trajectory.passes.size(); ++k) {
        const PassPlan& p = s.trajectory.passes[k];
        const PassPlan& n = nominal.trajectory.passes[k];
        const double d_offset = p.lateral_offset - n.lateral_offset, d_heading = p.heading_deg - n.heading_deg;
        ASSERT_TRUE(p.speed);
        EXPECT_LE(std::abs(d_offset), ranges.lateral_offset);
        EXPECT_LE(std::abs(d_heading), ranges.heading_deg);
        EXPECT_GE(*p.speed, ranges.speed_min);
        EXPECT_LE(*p.speed, ranges.speed_max);
        max_offset = std::max(max_offset, std::abs(d_offset));
        max_heading = std::max(max_heading, std::abs(d_heading));
        min_speed = std::min(min_speed, *p.speed);
        max_speed = std::max(max_speed, *p.speed);
      }
      EXPECT_LE(g.parking_offset.cwiseAbs().maxCoeff(), ranges.parking_offset);
      EXPECT_LE(std::abs(g.parking_yaw_deg), ranges.parking_yaw_deg);
      max_park = std::max(max_park, g.parking_offset.cwiseAbs().maxCoeff());
      max_yaw = std::max(max_yaw, std::abs(g.parking_yaw_deg));
      // Every part moved by exactly the recorded parking.
      const Eigen::Isometry3d parked = parking_transform(g);
      ASSERT_EQ(s.parts.size(), nominal.parts.size());
      for (std::size_t i = 0; i < s.parts.size(); ++i) {
        Part expected = nominal.parts[i];
        transform_part(expected, parked);
        const Part& got = s.parts[i];
        if (got.kind == Part::Kind::plane) {
          EXPECT_LT((got.plane.center - expected.plane.center).norm(), 1e-12);
          EXPECT_LT((got.plane.normal - expected.plane.normal).norm(), 1e-12);
        } else {
          EXPECT_LT((got.superquadric.translation - expected.superquadric.translation).norm(), 1e-12);
          EXPECT_LT((got.superquadric.rotation_matrix() - expected.superquadric.rotation_matrix()).norm(), 1e-9);
        }
      }
    }
  }
  // Drawn across the whole range, not stuck near its middle (100 draws; 5 x 100 for passes).
  EXPECT_GT(max_offset, 0.9 * ranges.lateral_offset);
  EXPECT_GT(max_heading, 0.9 * ranges.heading_deg);
  EXPECT_LT(min_speed, ranges.speed_min + 0.04);
  EXPECT_GT(max_speed, ranges.speed_max - 0.04);
  EXPECT_GT(max_park, 0.9 * ranges.parking_offset);
  EXPECT_GT(max_yaw, 0.9 * ranges.parking_yaw_deg);
}

// Every pass starts before and ends after every parked part, along its own direction.
TEST(SceneGenerator, PassesRunUnderTheWholeParkedVehicle) {
  for (const std::string& name : kVehicles)
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const Scene s = random_scene(vehicle(name), name, seed, with_object());
      const Trajectory& t = s.trajectory;
      const Eigen::Vector2d left(-std::sin(t.heading_deg * kDeg), std::cos(t.heading_deg * kDeg));
      const std::vector<Box> boxes = part_bounds(s.parts);
      for (const PassPlan& p : t.passes) {
        const Eigen::Vector2d start = t.start + p.lateral_offset * left;
        const double h = (t.heading_deg + p.heading_deg) * kDeg;
        const Eigen::Vector2d forward(std::cos(h), std::sin(h));
        for (const Box& b : boxes)
          for (double x : {b.lo.x(), b.hi.x()})
            for (double y : {b.lo.y(), b.hi.y()}) {
              const double along = (Eigen::Vector2d(x, y) - start).dot(forward);
              EXPECT_GT(along, 0.05) << name << " seed " << seed;
              EXPECT_LT(along, t.length - 0.05) << name << " seed " << seed;
            }
      }
      // The bumps stay where they were on the road: moved along with the start.
      const double shift = (vehicle(name).trajectory.start - t.start).norm();
      for (std::size_t i = 0; i < t.bumps.size(); ++i)
        EXPECT_NEAR(t.bumps[i].at, vehicle(name).trajectory.bumps[i].at + shift, 1e-9);
    }
}

TEST(SceneGenerator, AnObjectOrARemovedPartLeavesTheParkingAndPassesOfASeedAlone) {
  const Scene& suv = vehicle("suv");
  GeneratorOptions tampered = with_object();
  tampered.remove = {"muffler"};
  const Scene clean = random_scene(suv, "suv", 9), other = random_scene(suv, "suv", 9, tampered);
  EXPECT_EQ(clean.generated->parking_offset, other.generated->parking_offset);
  EXPECT_EQ(clean.generated->parking_yaw_deg, other.generated->parking_yaw_deg);
  for (std::size_t k = 0; k < clean.trajectory.passes.size(); ++k) {
    EXPECT_EQ(clean.trajectory.passes[k].lateral_offset, other.trajectory.passes[k].lateral_offset);
    EXPECT_EQ(clean.trajectory.passes[k].speed, other.trajectory.passes[k].speed);
  }
  EXPECT_EQ(other.parts.size(), clean.parts.size());  // one part out, one object in
  for (const Part& p : other.parts) EXPECT_NE(p.name, "muffler");
  EXPECT_EQ(other.generated->removed, std::vector<std::string>{"muffler"});
}

TEST(SceneGenerator, ObjectsHaveTheirClassVolumeIdAndRecord) {
  for (const std::string& name : kVehicles)
    for (const ObjectShape shape : {ObjectShape::box, ObjectShape::pipe, ObjectShape::flat_package, ObjectShape::ball,
                                    ObjectShape::brick})
      for (const ObjectSize size : {ObjectSize::xs, ObjectSize::s, ObjectSize::m}) {
        const Scene s = random_scene(vehicle(name), name, 5, with_object({shape, size, {}}));
        const Part& object = s.parts.back();
        ASSERT_TRUE(s.generated->foreign_object);
        const auto& record = *s.generated->foreign_object;
        EXPECT_EQ(object.part_class, PartClass::foreign_object);
        EXPECT_EQ(object.id, record.id);
        EXPECT_EQ(object.id, vehicle(name).parts.back().id + 1) << name;
        EXPECT_EQ(record.shape, to_string(shape));
        EXPECT_EQ(record.size_class, to_string(size));
        EXPECT_NEAR(superquadric_volume(object.superquadric) * 1e3, volume_litres(size), 1e-9);
        EXPECT_EQ(record.volume_l, volume_litres(size));
      }
}

// Objects checked by other means than the generator's own (sampled inside-outside tests): rays
// cast from the object's centre through the vehicle must not meet a part before they leave the
// object, and a ray straight up from the road to its centre must meet nothing on the way.
TEST(SceneGenerator, ObjectsTouchNoPartAndHangFreeBelow) {
  for (const std::string& name : kVehicles) {
    const Scene& nominal = vehicle(name);
    const RayCaster caster(nominal.parts);
    std::map<std::string, int> zones;
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
      const Scene s = random_scene(nominal, name, seed, with_object());
      ++zones[s.generated->foreign_object->zone];
      Part object = s.parts.back();
      transform_part(object, parking_transform(*s.generated).inverse());  // back into the nominal vehicle
      const superquadric::Parameters& q = object.superquadric;
      const Eigen::Matrix3d r = q.rotation_matrix();
      for (const Part& p : nominal.parts) {
        if (p.kind == Part::Kind::superquadric) {
          EXPECT_GT(superquadric::inside_outside(p.superquadric, q.translation), 1) << name << " seed " << seed;
        }
      }
      for (int i = 0; i < 24; ++i)
        for (int j = 0; j < 48; ++j) {
          const double polar = std::numbers::pi * (i + 0.5) / 24, azimuth = 2 * std::numbers::pi * j / 48;
          const Eigen::Vector3d c(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
          const Eigen::Vector3d surface = r * superquadric::radial_surface_point(q, c) + q.translation;
          const double reach = (surface - q.translation).norm();
          const Eigen::Vector3d direction = (surface - q.translation) / reach;
          const auto hit = caster.first_hit(q.translation, direction, 0, reach + 0.001);
          EXPECT_FALSE(hit) << name << " seed " << seed << ": " << object.name << " meets part "
                            << (hit ? hit->part_id : 0) << " at " << (hit ? hit->t : 0) << " < " << reach;
        }
      const double bottom = part_bounds(object).lo.z();
      const Eigen::Vector3d below(q.translation.x(), q.translation.y(), nominal.trajectory.sensor_height);
      EXPECT_FALSE(caster.first_hit(below, Eigen::Vector3d::UnitZ(), 0, bottom - below.z() - 0.001))
          << name << " seed " << seed << ": something between the road and the object";
    }
    // The zones are used: all three of the sedan's and the truck's, three or four of the others.
    EXPECT_GE(zones.size(), 3u) << name;
  }
}

// The parked vehicle is still covered by its passes and the object is measured by the laser.
class GeneratedInspection : public ::testing::TestWithParam<std::string> {};

TEST_P(GeneratedInspection, PassesSeeTheVehicleAndTheObject) {
  const std::string name = GetParam();
  const Scene s = random_scene(vehicle(name), name, 11, with_object({{}, ObjectSize::s, {}}));
  const Simulator sim(s, 11);
  const std::uint16_t object = s.generated->foreign_object->id;
  const Box box = part_bounds(s.parts.back());
  std::map<std::uint16_t, int> measured;
  SimulatedProfile profile;
  for (std::size_t pass = 0; pass < sim.pass_count(); ++pass)
    for (std::size_t i = 0; i < sim.profiles_in_pass(pass); ++i) {
      // Every 16th profile, and every 2nd where the object is.
      if (i % 2 != 0) continue;
      const double x = sim.scene().trajectory.start.x() + double(i) * *s.trajectory.passes[pass].speed / 500;
      if (i % 16 != 0 && (x < box.lo.x() - 0.1 || x > box.hi.x() + 0.1)) continue;
      sim.simulate_profile(pass, i, profile);
      for (std::size_t u = 0; u < profile.codes.size(); ++u)
        if (profile.status[u] == static_cast<std::uint8_t>(range::PixelStatus::measured)) ++measured[profile.part_ids[u]];
    }
  int reachable = 0, seen = 0;
  for (const Part& p : s.parts) {
    if (part_bounds(p).lo.z() - s.trajectory.sensor_height > s.scanner.range_far) continue;
    ++reachable;
    if (measured[p.id] >= 5) ++seen;
  }
  EXPECT_GE(double(seen) / reachable, 0.9) << name << ": " << seen << " of " << reachable << " parts seen";
  EXPECT_GE(measured[object], 20) << name << ": " << s.generated->foreign_object->shape << " in "
                                  << s.generated->foreign_object->zone;
}

INSTANTIATE_TEST_SUITE_P(Vehicles, GeneratedInspection, ::testing::ValuesIn(kVehicles),
                         [](const auto& info) { return info.param; });

TEST(SceneGenerator, BadRequestsAreNamedWithWhatIsValid) {
  const Scene& sedan = vehicle("sedan");
  GeneratorOptions o;
  o.remove = {"mufler"};
  EXPECT_NE(message_of([&] { random_scene(sedan, "sedan", 1, o); })
                .find("remove = 'mufler': scene 'sedan' has no part of that name. Did you mean 'muffler'? Parts: floor_pan, "),
            std::string::npos);
  o = {};
  o.speed_min = 0.8;
  EXPECT_EQ(message_of([&] { random_scene(sedan, "sedan", 1, o); }),
            "speed_max = 0.7. Violated constraint: speed_min <= speed_max <= 100");
  o = {};
  o.parking_yaw_deg = -1;
  EXPECT_EQ(message_of([&] { random_scene(sedan, "sedan", 1, o); }),
            "parking_yaw_deg = -1. Violated constraint: 0 <= parking_yaw_deg <= 180");
  EXPECT_EQ(message_of([&] { random_scene(vehicle("small_truck"), "small_truck", 1, with_object({{}, {}, ObjectZone::floor})); }),
            "zone = floor: scene 'small-truck' offers no such place. Zones it has: exhaust, rail, wheel_arch");
  const Scene generated = random_scene(sedan, "sedan", 1);
  EXPECT_NE(message_of([&] { random_scene(generated, "sedan", 2); }).find("was itself generated"), std::string::npos);
  // An object that fits nowhere says why every try failed.
  EXPECT_NE(message_of([&] {
              random_scene(vehicle("pickup"), "pickup", 1,
                           with_object({ObjectShape::ball, ObjectSize::xl, ObjectZone::wheel_arch}));
            }).find("of 600 tries 600 touched a part"),
            std::string::npos);
  for (const std::string& n : object_shape_names()) EXPECT_EQ(to_string(*object_shape_from_string(n)), n);
  for (const std::string& n : object_size_names()) EXPECT_EQ(to_string(*object_size_from_string(n)), n);
  for (const std::string& n : object_zone_names()) EXPECT_EQ(to_string(*object_zone_from_string(n)), n);
}

}  // namespace
}  // namespace sfc::sim
