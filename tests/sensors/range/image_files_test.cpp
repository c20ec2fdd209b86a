#include "test_support.hpp"

#include <sfc/range/image_files.hpp>
#include <sfc/range/input_error.hpp>
#include <sfc/range/organized_points.hpp>

#include <gtest/gtest.h>

namespace sfc::range {
namespace {

RangeImage pattern(std::uint16_t no_measurement) {
  RangeImage image(7, 5, no_measurement);
  for (std::size_t i = 0; i < image.codes().size(); ++i) image.codes()[i] = static_cast<std::uint16_t>(i * 977 % 65536);
  image.at(2, 2) = no_measurement;
  return image;
}

TEST(ImageFiles, Pgm16RoundTrips) {
  const auto dir = testing::scratch_dir("pgm");
  const RangeImage image = pattern(0);
  write_pgm16(dir / "a.pgm", image);
  EXPECT_EQ(read_pgm16(dir / "a.pgm", 0), image);
  EXPECT_EQ(read_range_image(dir / "a.pgm", 0), image);
}

TEST(ImageFiles, Png16RoundTrips) {
  const auto dir = testing::scratch_dir("png");
  const RangeImage image = pattern(0xFFFF);
  write_png16(dir / "a.png", image);
  EXPECT_EQ(read_png16(dir / "a.png"), image);
  write_png16(dir / "b.PNG", image);
  EXPECT_EQ(read_range_image(dir / "b.PNG"), image) << "extension is case-insensitive";
}

TEST(ImageFiles, PgmSamplesAreBigEndian) {
  const auto dir = testing::scratch_dir("endian");
  testing::write_text(dir / "b.pgm", std::string("P5\n# comment\n2 1\n65535\n\x01\x02\x03\x04", 27));
  const RangeImage image = read_pgm16(dir / "b.pgm");
  EXPECT_EQ(image.at(0, 0), 0x0102);
  EXPECT_EQ(image.at(1, 0), 0x0304);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ImageFiles, BadImagesNameTheFileAndTheProblem) {
  const auto dir = testing::scratch_dir("bad");
  testing::write_text(dir / "eight.pgm", std::string("P5 2 1 255 ab"));
  EXPECT_NE(error_of([&] { read_pgm16(dir / "eight.pgm"); }).find("eight.pgm: PGM maxval = 255. Violated constraint: 256 <= maxval"),
            std::string::npos);
  testing::write_text(dir / "short.pgm", std::string("P5 4 4 65535 abc"));
  EXPECT_NE(error_of([&] { read_pgm16(dir / "short.pgm"); }).find("short.pgm: truncated"), std::string::npos);
  testing::write_text(dir / "ascii.pgm", std::string("P2 1 1 65535 7"));
  EXPECT_NE(error_of([&] { read_pgm16(dir / "ascii.pgm"); }).find("not a binary PGM"), std::string::npos);
  testing::write_text(dir / "fake.png", std::string("not a png at all"));
  EXPECT_NE(error_of([&] { read_png16(dir / "fake.png"); }).find("fake.png: not a PNG file"), std::string::npos);

  write_png16(dir / "cut.png", pattern(0));
  std::filesystem::resize_file(dir / "cut.png", std::filesystem::file_size(dir / "cut.png") - 30);
  EXPECT_NE(error_of([&] { read_png16(dir / "cut.png"); }).find("cut.png: corrupt or truncated PNG"), std::string::npos);
  EXPECT_NE(error_of([&] { read_range_image(dir / "x.tiff"); }).find("Valid: .pgm, .png"), std::string::npos);
}

TEST(ImageFiles, CalibratedImageUsesTheFilesNoMeasurementAndMotion) {
  const auto dir = testing::scratch_dir("calibrated");
  RangeImage image(8, 3, 0);
  image.at(4, 2) = 10;
  write_png16(dir / "scan.png", image);
  save_calibration_file(dir / "cal.yaml", CalibrationFile{testing::fan_calibration(8, 11), 0, ConstantMotion{1.0, 100}});
  const CalibratedImage scan = read_calibrated_image(dir / "scan.png", dir / "cal.yaml");
  EXPECT_EQ(scan.image.measured_count(), 1u);
  const OrganizedPoints grid = to_points(scan.image, scan.calibration.calibration, scan.poses);
  EXPECT_NEAR(grid.origin(4, 2).y(), 0.02f, 1e-7f);  // 2 profiles at 1 m/s and 100 Hz
  EXPECT_NEAR((grid.point(4, 2) - grid.origin(4, 2)).norm(), 0.6f, 1e-6f);

  save_calibration_file(dir / "narrow.yaml", CalibrationFile{testing::fan_calibration(6, 11), 0, std::nullopt});
  EXPECT_NE(error_of([&] { read_calibrated_image(dir / "scan.png", dir / "narrow.yaml"); })
                .find("scan.png: image is 8 columns wide; the calibration"),
            std::string::npos);
}

}  // namespace
}  // namespace sfc::range
