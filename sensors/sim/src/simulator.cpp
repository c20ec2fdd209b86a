#include "sfc/sim/simulator.hpp"

#include "counter_random.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace sfc::sim {
namespace {

using range::PixelStatus;

// Offsets that keep secondary rays off the surface they start on (mesh is float, ~1e-7 m).
constexpr double kSurfaceEpsilon = 2e-5;

}  // namespace

Simulator::Simulator(Scene scene, std::uint64_t seed)
    : scene_(std::move(scene)), seed_(seed), geometry_(scene_.scanner),
      poses_(scene_.trajectory, scene_.scanner.profile_rate), caster_(scene_.parts) {}

void Simulator::simulate_profile(std::size_t pass, std::size_t index, SimulatedProfile& out) const {
  const ScannerModel& model = scene_.scanner;
  const NoiseModel& noise = scene_.noise;
  const auto columns = static_cast<std::size_t>(model.columns);
  out.pass = pass;
  out.index = index;
  out.timestamp = static_cast<double>(index) / model.profile_rate;
  out.pose = poses_.pose(pass, index);
  out.nominal_pose = poses_.nominal_pose(pass, index);
  out.codes.assign(columns, kNoMeasurement);
  out.part_ids.assign(columns, 0);
  out.status.assign(columns, static_cast<std::uint8_t>(PixelStatus::no_surface));

  const Eigen::Vector3d laser = out.pose.translation();
  const Eigen::Matrix3d rotation = out.pose.linear();
  const Eigen::Vector3d camera = out.pose * geometry_.camera();
  const Eigen::Vector3d plane_normal = rotation.col(1);  // the laser plane is the sensor's y = 0
  const double cos_grazing = std::cos(noise.grazing_limit_deg * std::numbers::pi / 180.0);

  // The camera sees `point` (on a surface with normal `normal` facing the light) if it is on
  // the lit side and nothing lies on the segment between them.
  // Neighbouring columns see neighbouring points: the last camera occluder is tried first (any
  // blocker gives the same answer, so this changes the cost of a query, never its result).
  std::uint32_t camera_blocker = kNoTriangle;
  const std::uint64_t random_prefix = detail::CounterRandom::prefix(seed_, pass, index);
  auto camera_sees = [&](const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double& cos_view) {
    const Eigen::Vector3d to_camera = camera - point;
    const double distance = to_camera.norm();
    const Eigen::Vector3d direction = to_camera / distance;
    cos_view = normal.dot(direction);
    if (cos_view <= 0) return false;
    return !caster_.any_hit(point, direction, kSurfaceEpsilon, distance - kSurfaceEpsilon, &camera_blocker);
  };

  auto range_noise = [&](detail::CounterRandom& random) {
    return noise.range_sigma > 0 ? random.gaussian() * noise.range_sigma : 0.0;
  };

  for (std::size_t u = 0; u < columns; ++u) {
    const Eigen::Vector3d direction = rotation * geometry_.ray(static_cast<int>(u));
    const auto hit = caster_.first_hit(laser, direction, 0.0, model.range_far * 1.02 + 0.01);
    if (!hit || hit->t < model.range_near || hit->t > model.range_far) continue;
    out.part_ids[u] = hit->part_id;

    const Eigen::Vector3d point = laser + hit->t * direction;
    const double cos_incidence = -direction.dot(hit->normal);
    double cos_view = 0;
    if (!camera_sees(point, hit->normal, cos_view)) {
      out.status[u] = static_cast<std::uint8_t>(PixelStatus::camera_occluded);
      continue;
    }
    if (cos_incidence < cos_grazing || cos_view < cos_grazing) {
      out.status[u] = static_cast<std::uint8_t>(PixelStatus::grazing);
      continue;
    }
    // Each pixel's generator is keyed by the pixel, so drawing only on the branches that need a
    // number (the Gaussian is the expensive one), and seeding it only for a pixel the camera
    // sees, keeps the output independent of evaluation order.
    detail::CounterRandom random(random_prefix, u);
    if (noise.dropout > 0 && random.uniform() < noise.dropout) {
      out.status[u] = static_cast<std::uint8_t>(PixelStatus::dropout);
      continue;
    }
    const double specular = scene_.parts[hit->part_index].specular;
    if (noise.inter_reflections && specular > 0 && random.uniform() < specular) {
      // The mirror bounce lights a second point the camera triangulates as if it were on the
      // laser plane: where the camera ray through it crosses that plane.
      const Eigen::Vector3d bounce = direction - 2 * direction.dot(hit->normal) * hit->normal;
      if (const auto second = caster_.first_hit(point, bounce, kSurfaceEpsilon, 2 * model.range_far)) {
        const Eigen::Vector3d lit = point + second->t * bounce;
        double cos_view_second = 0;
        const double denominator = (lit - camera).dot(plane_normal);
        if (camera_sees(lit, second->normal, cos_view_second) && std::abs(denominator) > 1e-12) {
          const double s = (laser - camera).dot(plane_normal) / denominator;
          const Eigen::Vector3d apparent = camera + s * (lit - camera);
          if (s > 0) {
            if (const auto code = geometry_.code_of_range((apparent - laser).norm() + range_noise(random))) {
              out.codes[u] = *code;
              out.status[u] = static_cast<std::uint8_t>(PixelStatus::inter_reflection);
              continue;
            }
          }
        }
      }
    }
    if (const auto code = geometry_.code_of_range(hit->t + range_noise(random))) {
      out.codes[u] = *code;
      out.status[u] = static_cast<std::uint8_t>(PixelStatus::measured);
    }
  }
}

range::ScanPass Simulator::simulate_pass(std::size_t pass) const {
  range::ScanPass out;
  char name[32];
  std::snprintf(name, sizeof name, "pass-%02zu", pass);
  out.name = name;
  out.lateral_offset = scene_.trajectory.passes[pass].lateral_offset;
  out.heading_deg = scene_.trajectory.heading_deg + scene_.trajectory.passes[pass].heading_deg;
  const std::size_t profiles = profiles_in_pass(pass);
  const auto columns = static_cast<std::size_t>(scene_.scanner.columns);
  out.range = range::RangeImage(columns, profiles, kNoMeasurement);
  out.part_ids.resize(columns * profiles);
  out.pixel_status.resize(columns * profiles);
  out.poses.reserve(profiles);
  out.nominal_poses.reserve(profiles);
  SimulatedProfile profile;
  for (std::size_t i = 0; i < profiles; ++i) {
    simulate_profile(pass, i, profile);
    std::copy(profile.codes.begin(), profile.codes.end(), out.range.profile(i).begin());
    std::copy(profile.part_ids.begin(), profile.part_ids.end(), out.part_ids.begin() + static_cast<std::ptrdiff_t>(i * columns));
    std::copy(profile.status.begin(), profile.status.end(), out.pixel_status.begin() + static_cast<std::ptrdiff_t>(i * columns));
    out.poses.push_back(profile.pose);
    out.nominal_poses.push_back(profile.nominal_pose);
  }
  return out;
}

range::Scan Simulator::simulate(std::size_t passes) const {
  range::Scan scan;
  scan.scene = scene_.name;
  scan.seed = seed_;
  scan.profile_rate = scene_.scanner.profile_rate;
  scan.calibration.calibration = geometry_.calibration();
  scan.calibration.no_measurement = kNoMeasurement;
  scan.calibration.motion = range::ConstantMotion{scene_.trajectory.speed, scene_.scanner.profile_rate};
  for (std::size_t k = 0; k < std::min(passes, pass_count()); ++k) scan.passes.push_back(simulate_pass(k));
  return scan;
}

ProfileStream::ProfileStream(const Simulator& simulator, std::size_t passes)
    : simulator_(simulator), passes_(std::min(passes, simulator.pass_count())) {}

bool ProfileStream::next(SimulatedProfile& out) {
  if (pass_ >= passes_) return false;
  simulator_.simulate_profile(pass_, index_, out);
  if (++index_ == simulator_.profiles_in_pass(pass_)) {
    index_ = 0;
    ++pass_;
  }
  return true;
}

}  // namespace sfc::sim
