// One model per inspection: the vehicle frame, registration of passes, and the whole chain on a
// simulated three-pass inspection scored against the simulator's ground truth.
#include "vehicle_truth.hpp"

#include <sfc/vehicle/inspection_model.hpp>
#include <sfc/vehicle/vehicle_frame.hpp>
#include <sfc/vehicle/vehicle_model.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

namespace {

using sfc::geometry::TriangleMesh;
using sfc::vehicle::testing::simulate_inspection;

const std::filesystem::path kScenes = SFC_SCENES_DIR;

// A floor (3 x 1.2 m, facing down) with a pipe-like strip under it, in a frame turned by `yaw`
// and moved by `shift`: a vehicle parked somewhere.
TriangleMesh parked_underbody(double yaw, const Eigen::Vector3d& shift) {
  TriangleMesh mesh;
  const Eigen::Isometry3d park = Eigen::Translation3d(shift) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  auto grid = [&](double x0, double x1, double y0, double y1, double z, double step) {
    const int nx = static_cast<int>((x1 - x0) / step) + 1, ny = static_cast<int>((y1 - y0) / step) + 1;
    const int base = static_cast<int>(mesh.vertices.size());
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        mesh.vertices.push_back((park * Eigen::Vector3d(x0 + i * step, y0 + j * step, z)).cast<float>());
        mesh.normals.push_back(Eigen::Vector3f(0, 0, -1));
      }
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        const int a = base + j * nx + i;
        mesh.triangles.push_back({a, a + nx, a + 1});
        mesh.triangles.push_back({a + 1, a + nx, a + nx + 1});
      }
  };
  grid(-1.5, 1.5, -0.6, 0.6, 0.45, 0.02);  // floor
  grid(-1.0, 1.0, 0.2, 0.26, 0.38, 0.01);  // a strip lower down (not the floor: less area)
  return mesh;
}

TEST(VehicleFrame, FollowsTheFloorAndTheLongAxisWhereverTheVehicleParks) {
  const Eigen::Vector3d travel = Eigen::Vector3d::UnitX();
  for (double yaw_deg : {-10.0, 0.0, 7.0}) {
    const Eigen::Vector3d shift(0.3, -0.2, 0);
    const double yaw = yaw_deg * std::numbers::pi / 180;
    const auto frame = sfc::vehicle::estimate_vehicle_frame(parked_underbody(yaw, shift), travel);
    ASSERT_TRUE(frame.floor_found);
    const Eigen::Matrix3d r = frame.vehicle_to_world.linear();
    EXPECT_NEAR(r.col(2).z(), 1.0, 1e-6) << "z is up, normal to the floor";
    EXPECT_NEAR(std::atan2(r.col(0).y(), r.col(0).x()), yaw, 1e-3) << "x along the vehicle's long axis";
    // The same vehicle point lands on the same vehicle coordinates.
    const Eigen::Isometry3d park = Eigen::Translation3d(shift) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d corner = frame.world_to_vehicle() * (park * Eigen::Vector3d(1.5, 0.6, 0.45));
    EXPECT_NEAR(corner.x(), 1.5, 0.02);
    EXPECT_NEAR(corner.y(), 0.6, 0.02);
    EXPECT_NEAR(corner.z(), 0.0, 1e-4) << "the origin lies on the floor plane";
  }
}

TEST(VehicleFrame, WithoutAFloorFallsBackToUpAndTravel) {
  TriangleMesh mesh = parked_underbody(0.0, Eigen::Vector3d::Zero());
  for (auto& n : mesh.normals) n = Eigen::Vector3f(1, 0, 0);  // nothing faces down
  const auto frame = sfc::vehicle::estimate_vehicle_frame(mesh, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(frame.floor_found);
  EXPECT_NEAR(frame.vehicle_to_world.linear().col(2).z(), 1.0, 1e-9);
}

TEST(InspectionModel, RefusesBadOptionsByName) {
  sfc::vehicle::InspectionOptions o;
  o.registration_stride = 0;
  try {
    sfc::vehicle::InspectionModel model(o);
    FAIL() << "accepted registration_stride = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("registration_stride >= 1"), std::string::npos) << e.what();
  }
}

// Moves every image of pass `pass` by `offset` (a wrong odometry for that pass).
void shift_pass(sfc::vehicle::testing::SimulatedInspection& inspection, std::uint32_t pass, const Eigen::Vector3f& offset) {
  for (auto& im : inspection.images) {
    if (im.pass != pass) continue;
    for (auto& p : im.grid.points) p += offset;
    for (auto& o : im.grid.sensor_origins) o += offset;
  }
}

TEST(InspectionModel, RegistrationRemovesAPassesOdometryError) {
  auto inspection = simulate_inspection(sfc::sim::load_scene(kScenes / "sedan_exhaust.yaml"), 3, false, 2);
  shift_pass(inspection, 1, Eigen::Vector3f(0.0f, 0.012f, 0.008f));
  auto fused_error = [&](bool register_passes) {
    sfc::vehicle::InspectionOptions o;
    o.register_passes = register_passes;
    sfc::vehicle::InspectionModel model(o);
    for (const auto& im : inspection.images) model.add_image(im.grid, im.pass);
    const auto mesh = model.extract();
    // Median distance from the truth's seen surface to the fused surface.
    const sfc::geometry::PointKdTree tree(mesh.vertices);
    std::vector<double> d;
    for (std::size_t i = 0; i < inspection.truth_points.size(); i += 7) {
      std::uint32_t k;
      float d2;
      if (tree.nearest(inspection.truth_points[i].cast<float>(), k, d2)) d.push_back(std::sqrt(d2));
    }
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return std::pair{d[d.size() / 2], model.images_registered()};
  };
  const auto [unregistered, none] = fused_error(false);
  const auto [registered, count] = fused_error(true);
  EXPECT_EQ(none, 0u);
  EXPECT_GT(count, 0u) << "images of the second pass are registered";
  EXPECT_LT(registered, 0.6 * unregistered) << "registered " << registered << " m, unregistered " << unregistered << " m";
}

}  // namespace

namespace {

// The sedan's three passes, one inspection, through the brick's path (true poses, default
// options), scored on the exact seen surface: the targets per part and for the model.
TEST(VehicleModel, AThreePassSedanInspectionMatchesTheGroundTruth) {
  const auto truth = simulate_inspection(sfc::sim::load_scene(kScenes / "sedan_exhaust.yaml"), 11);
  sfc::vehicle::InspectionModel inspection;
  for (const auto& im : truth.images) inspection.add_image(im.grid, im.pass);
  ASSERT_EQ(inspection.passes(), 3u);
  const auto model = sfc::vehicle::build_vehicle_model(inspection.extract(), inspection.travel_direction());
  const auto score = sfc::vehicle::testing::score(model, truth);
  ASSERT_GE(score.parts.size(), 6u) << "every part with 1 % of the seen surface is scored";
  int detected = 0;
  for (const auto& p : score.parts) {
    EXPECT_LE(p.median_distance, 0.002) << p.name << ": median distance of its seen surface to its model";
    detected += p.correctly_detected;
  }
  EXPECT_GE(detected, static_cast<int>(score.parts.size()) - 1) << score.hoover.summary();
  EXPECT_GE(score.explained_share, 0.97) << "seen surface within 5 mm of a part";
  EXPECT_TRUE(model.frame.floor_found);
  // The sheets are planar patches, and the report is a tiny fraction of the surface it describes.
  const auto floor = std::find_if(score.parts.begin(), score.parts.end(), [](const auto& p) { return p.name == "floor_pan"; });
  ASSERT_NE(floor, score.parts.end());
  EXPECT_EQ(floor->primitive, sfc::vehicle::Primitive::kPlanarPatch);
  // The seed's data reduction (its §3): 4 parts x 15 parameters = 60 numbers for a 125 K-vertex
  // mesh's 375 K vertex floats, 6250 to 1. The same count here, before quantization.
  const double reduction = 3.0 * static_cast<double>(model.mesh.vertex_count()) / (15.0 * static_cast<double>(model.parts.size()));
  EXPECT_GT(reduction, 375000.0 / 60.0) << model.mesh.vertex_count() << " vertices, " << model.parts.size() << " parts";
  for (const auto& part : model.parts) {
    EXPECT_LE(part.residual.mean, 0.005) << "part " << part.label;
    EXPECT_LT(std::abs(part.parameters.taper_x), 0.95) << "no taper at its bound";
    EXPECT_LT(std::abs(part.parameters.taper_y), 0.95) << "no taper at its bound";
  }
}

}  // namespace
