// 16-bit PGM and PNG range images: the interchange formats of other scanners' tools.
//
// One image row per profile, one 16-bit grey value per column holding the range code. PGM is
// binary "P5" with maxval 65535 (big-endian samples, as Netpbm specifies); PNG is 16-bit greyscale.
// A calibration file (load_calibration_file) supplies the camera model, the no-measurement code
// and, optionally, the motion; read_calibrated_image bundles the three.
//
//   auto scan = sfc::range::read_calibrated_image("pass.png", "calibration.yaml");
//   auto grid = sfc::range::to_points(scan.image, scan.calibration.calibration, scan.poses);
#pragma once

#include "sfc/range/calibration.hpp"
#include "sfc/range/profile_poses.hpp"
#include "sfc/range/range_image.hpp"

#include <cstdint>
#include <filesystem>

namespace sfc::range {

// Readers throw InputError naming the file and what is wrong (not a 16-bit image, truncated...).
RangeImage read_pgm16(const std::filesystem::path& file,
                      std::uint16_t no_measurement = RangeImage::kDefaultNoMeasurement);
RangeImage read_png16(const std::filesystem::path& file,
                      std::uint16_t no_measurement = RangeImage::kDefaultNoMeasurement);
// Chooses by extension (.pgm or .png, any case).
RangeImage read_range_image(const std::filesystem::path& file,
                            std::uint16_t no_measurement = RangeImage::kDefaultNoMeasurement);

// Writers throw std::runtime_error if the file cannot be written.
void write_pgm16(const std::filesystem::path& file, const RangeImage& image);
void write_png16(const std::filesystem::path& file, const RangeImage& image);

struct CalibratedImage {
  RangeImage image;
  CalibrationFile calibration;
  ProfilePoses poses;  // from the calibration file's motion, or standing still at the origin
};

CalibratedImage read_calibrated_image(const std::filesystem::path& image,
                                      const std::filesystem::path& calibration_yaml);

}  // namespace sfc::range
