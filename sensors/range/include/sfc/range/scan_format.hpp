// Scan directory: the project's own file format for one or more passes of a range scanner.
//
// A directory with a YAML index (scan.yaml), a calibration file, and per pass a range image,
// the per-profile sensor poses and, when the scan is simulated, ground truth: the part id the
// laser hit at every pixel, what happened to every pixel (PixelStatus) and the scene's parts
// with their true parameters (ground_truth.yaml, a scene file sfc::sim::load_scene reads). The
// large arrays are BinaryArrayFile containers. The full layout is docs/scan-format.md.
//
//   sfc::range::Scan scan = sfc::range::read_scan("out/sedan");
//   for (const auto& pass : scan.passes) {
//     auto grid = sfc::range::to_points(pass.range, scan.calibration.calibration,
//                                       sfc::range::ProfilePoses::per_profile(pass.poses));
//   }
#pragma once

#include "sfc/range/calibration.hpp"
#include "sfc/range/range_image.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sfc::range {

inline constexpr int kScanFormatVersion = 1;

// What happened to a pixel; the simulator records it, a real scanner cannot.
enum class PixelStatus : std::uint8_t {
  measured = 0,          // true range, plus noise
  no_surface = 1,        // the laser ray hit nothing inside the range window
  camera_occluded = 2,   // the laser lit a surface the camera could not see
  dropout = 3,           // a random dropout (too dark, speckle)
  grazing = 4,           // lit at too grazing an angle to be seen
  inter_reflection = 5,  // measured, but the camera saw a specular inter-reflection: wrong range
};
const char* to_string(PixelStatus status);

struct ScanPass {
  std::string name;
  RangeImage range;
  std::vector<Eigen::Isometry3d> poses;          // true sensor pose per profile
  std::vector<Eigen::Isometry3d> nominal_poses;  // planned path without bumps (an odometry guess), may be empty
  std::vector<std::uint16_t> part_ids;           // ground truth, width * profiles, may be empty
  std::vector<std::uint8_t> pixel_status;        // ground truth, width * profiles, may be empty
  double lateral_offset = 0;                     // informational: the pass's planned offset (m)
  double heading_deg = 0;                        // informational: the pass's planned heading
};

struct Scan {
  std::string scene;
  std::uint64_t seed = 0;
  double profile_rate = 500;
  CalibrationFile calibration;
  std::vector<ScanPass> passes;
  std::optional<std::filesystem::path> ground_truth;  // on read: absolute path of ground_truth.yaml
};

// Writes the directory (created if needed). `ground_truth_yaml`, if not empty, is written as
// ground_truth.yaml. Throws std::runtime_error if a file cannot be written.
void write_scan(const std::filesystem::path& directory, const Scan& scan,
                const std::string& ground_truth_yaml = {});
// Throws InputError naming the file and what is wrong.
Scan read_scan(const std::filesystem::path& directory);

}  // namespace sfc::range
