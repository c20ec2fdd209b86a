#include "test_support.hpp"

#include <sfc/range/binary_file.hpp>
#include <sfc/range/input_error.hpp>
#include <sfc/range/scan_format.hpp>

#include <gtest/gtest.h>

namespace sfc::range {
namespace {

Scan small_scan() {
  Scan scan;
  scan.scene = "unit";
  scan.seed = 12345678901234ull;
  scan.profile_rate = 500;
  scan.calibration = CalibrationFile{testing::fan_calibration(6, 9), 0xFFFF, ConstantMotion{0.5, 500}};
  for (int k = 0; k < 2; ++k) {
    ScanPass pass;
    pass.name = "pass-0" + std::to_string(k);
    pass.lateral_offset = 0.1 * k;
    pass.heading_deg = 2.0 * k;
    pass.range = RangeImage(6, 3);
    for (std::size_t i = 0; i < pass.range.codes().size(); ++i)
      pass.range.codes()[i] = i % 4 == 0 ? 0xFFFF : static_cast<std::uint16_t>(i % 9);
    for (int p = 0; p < 3; ++p) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(0.1 * p + k, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      pose.translation() = Eigen::Vector3d(p, k, 0.1);
      pass.poses.push_back(pose);
    }
    pass.nominal_poses = pass.poses;
    pass.part_ids.assign(18, static_cast<std::uint16_t>(k + 1));
    pass.pixel_status.assign(18, 2);
    scan.passes.push_back(pass);
  }
  return scan;
}

TEST(ScanFormat, RoundTripsEveryField) {
  const auto dir = testing::scratch_dir("scan");
  const Scan scan = small_scan();
  write_scan(dir, scan, "scene: truth\nparts: []\n");
  const Scan back = read_scan(dir);
  EXPECT_EQ(back.scene, "unit");
  EXPECT_EQ(back.seed, scan.seed);
  EXPECT_EQ(back.calibration, scan.calibration);
  ASSERT_TRUE(back.ground_truth.has_value());
  EXPECT_TRUE(std::filesystem::exists(*back.ground_truth));
  ASSERT_EQ(back.passes.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const ScanPass& a = scan.passes[k];
    const ScanPass& b = back.passes[k];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.range, a.range);
    EXPECT_EQ(b.part_ids, a.part_ids);
    EXPECT_EQ(b.pixel_status, a.pixel_status);
    EXPECT_DOUBLE_EQ(b.heading_deg, a.heading_deg);
    ASSERT_EQ(b.poses.size(), a.poses.size());
    for (std::size_t i = 0; i < a.poses.size(); ++i) {
      EXPECT_TRUE(b.poses[i].isApprox(a.poses[i], 1e-14));
      EXPECT_TRUE(b.nominal_poses[i].isApprox(a.nominal_poses[i], 1e-14));
    }
  }
}

std::string error_of(const std::filesystem::path& dir) {
  try {
    read_scan(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

void flip_byte(const std::filesystem::path& file, std::streamoff at) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(at);
  const char c = static_cast<char>(f.get());
  f.seekp(at);
  f.put(static_cast<char>(c ^ 0x40));
}

TEST(ScanFormat, CorruptFilesNameTheFileAndTheProblem) {
  const auto dir = testing::scratch_dir("corrupt");
  const Scan scan = small_scan();
  const auto range = dir / "pass-00" / "range.sfcb";

  write_scan(dir, scan);
  std::filesystem::resize_file(range, std::filesystem::file_size(range) - 5);
  std::string e = error_of(dir);
  EXPECT_NE(e.find("pass-00/range.sfcb: truncated"), std::string::npos) << e;

  write_scan(dir, scan);
  std::filesystem::resize_file(range, 20);
  e = error_of(dir);
  EXPECT_NE(e.find("range.sfcb: truncated header: 20 of 48 bytes"), std::string::npos) << e;

  write_scan(dir, scan);
  flip_byte(range, 60);
  e = error_of(dir);
  EXPECT_NE(e.find("range.sfcb: corrupt payload: its CRC-32 is"), std::string::npos) << e;

  write_scan(dir, scan);
  flip_byte(range, 17);
  e = error_of(dir);
  EXPECT_NE(e.find("range.sfcb: corrupt header"), std::string::npos) << e;

  write_scan(dir, scan);
  flip_byte(range, 1);
  e = error_of(dir);
  EXPECT_NE(e.find("range.sfcb: not an SFC binary array"), std::string::npos) << e;

  write_scan(dir, scan);
  std::filesystem::copy_file(dir / "pass-00" / "poses.sfcb", range, std::filesystem::copy_options::overwrite_existing);
  e = error_of(dir);
  EXPECT_NE(e.find("range.sfcb: holds poses, expected range image"), std::string::npos) << e;

  write_scan(dir, scan);
  std::filesystem::remove(dir / "pass-01" / "poses.sfcb");
  e = error_of(dir);
  EXPECT_NE(e.find("pass-01/poses.sfcb: cannot open"), std::string::npos) << e;

  write_scan(dir, scan);
  testing::write_text(dir / "scan.yaml", "sfc_scan: 1\ncalibration: calibration.yaml\npases: []\n");
  e = error_of(dir);
  EXPECT_NE(e.find("scan.yaml:3:1: unknown key 'pases'. Did you mean 'passes'?"), std::string::npos) << e;

  EXPECT_NE(error_of(dir / "nowhere").find("no such directory"), std::string::npos);
}

TEST(BinaryArray, RejectsAFutureVersionNamingBoth) {
  const auto dir = testing::scratch_dir("version");
  BinaryArray a{ArrayKind::part_ids, ElementType::u16, {2, 1, 1}, 0, {1, 0, 2, 0}};
  write_binary_array(dir / "a.sfcb", a);
  {
    std::fstream f(dir / "a.sfcb", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    f.put('\x02');
  }
  try {
    read_binary_array(dir / "a.sfcb", ArrayKind::part_ids);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("format version 2 is not supported; this reader understands version 1"),
              std::string::npos) << e.what();
  }
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>("123456789"), 9), 0xCBF43926u);  // the CRC-32 check value
}

}  // namespace
}  // namespace sfc::range
