#include "sfc/geometry/point_io.hpp"

#include "test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace sfc::geometry {
namespace {

using testing::ScratchDir;
using testing::read_bytes;
using testing::write_bytes;

const std::filesystem::path kRealClouds = SFC_REAL_CLOUDS_DIR;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const GeometryIoError& e) {
    return e.what();
  }
  return "no GeometryIoError";
}

PointCloud sample_cloud() {
  PointCloud c;
  for (int i = 0; i < 50; ++i) {
    const float a = 0.1f * static_cast<float>(i);
    c.positions.push_back({std::cos(a), std::sin(a), 0.01f * static_cast<float>(i) - 0.2f});
    c.normals.push_back(Eigen::Vector3f(std::cos(a), std::sin(a), 0.f));
    c.labels.push_back(i % 7 - 2);
  }
  return c;
}

void expect_same(const PointCloud& a, const PointCloud& b, float tol) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.has_normals(), b.has_normals());
  ASSERT_EQ(a.has_labels(), b.has_labels());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LE((a.positions[i] - b.positions[i]).norm(), tol) << i;
    if (a.has_normals()) {
      EXPECT_LE((a.normals[i] - b.normals[i]).norm(), tol) << i;
    }
    if (a.has_labels()) {
      EXPECT_EQ(a.labels[i], b.labels[i]) << i;
    }
  }
}

TEST(PointIo, ReadsEveryRealPcdCloudWithItsAnnouncedCount) {
  if (!std::filesystem::exists(kRealClouds)) GTEST_SKIP() << kRealClouds << " not present";
  struct File {
    const char* name;
    std::size_t count;
    float min_diagonal, max_diagonal;
  };
  // The objects are in millimetres (diagonals 849, 79, 199 mm), the fused scene in metres (1.34 m).
  const File files[] = {{"ball.pcd", 12721, 800.f, 900.f},
                        {"cup.pcd", 11682, 70.f, 90.f},
                        {"vase.pcd", 6836, 180.f, 220.f},
                        {"cloud_kinfu_3.pcd", 337532, 1.2f, 1.5f}};
  for (const auto& [name, count, min_diagonal, max_diagonal] : files) {
    const PointCloud c = read_points(kRealClouds / name);
    EXPECT_EQ(c.size(), count) << name;
    EXPECT_FALSE(c.has_normals());
    Eigen::Vector3f lo = c.positions[0], hi = c.positions[0];
    for (const auto& p : c.positions) {
      ASSERT_TRUE(p.allFinite());
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    EXPECT_GT((hi - lo).norm(), min_diagonal) << name;
    EXPECT_LT((hi - lo).norm(), max_diagonal) << name;
  }
}

TEST(PointIo, RealCloudSurvivesPlyAsciiAndBinaryRoundTrip) {
  if (!std::filesystem::exists(kRealClouds)) GTEST_SKIP() << kRealClouds << " not present";
  ScratchDir dir;
  const PointCloud c = read_points(kRealClouds / "vase.pcd");
  write_ply(dir / "b.ply", c, true);
  write_ply(dir / "a.ply", c, false);
  expect_same(c, read_points(dir / "b.ply"), 0.f);
  expect_same(c, read_points(dir / "a.ply"), 0.f);  // %.9g round-trips floats exactly
}

TEST(PointIo, TruncatedRealPcdNamesFileByteAndExpectedSize) {
  if (!std::filesystem::exists(kRealClouds)) GTEST_SKIP() << kRealClouds << " not present";
  ScratchDir dir;
  std::string bytes = read_bytes(kRealClouds / "cup.pcd");
  // PCL pads binary files to a 4096-byte page, so cut into the points themselves.
  bytes.resize(bytes.size() - 4096 - 100);
  write_bytes(dir / "cut.pcd", bytes);
  const std::string msg = error_of([&] { read_points(dir / "cut.pcd"); });
  EXPECT_NE(msg.find("cut.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("byte "), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 11682 points x 12 bytes"), std::string::npos) << msg;
}

TEST(PointIo, PlyRoundTripKeepsNormalsAndLabels) {
  ScratchDir dir;
  const PointCloud c = sample_cloud();
  write_ply(dir / "c.ply", c);
  expect_same(c, read_points(dir / "c.ply"), 0.f);
  write_ply(dir / "c_ascii.ply", c, false);
  expect_same(c, read_points(dir / "c_ascii.ply"), 0.f);
}

TEST(PointIo, ReadsBigEndianPlyWithDoubleCoordinatesAndUcharLabel) {
  ScratchDir dir;
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
      "property double z\nproperty uchar label\nelement range_grid 4\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  const auto put_be_double = [&](double v) {
    unsigned char b[8];
    std::memcpy(b, &v, 8);
    for (int i = 7; i >= 0; --i) bytes += static_cast<char>(b[i]);
  };
  put_be_double(1.5), put_be_double(-2.25), put_be_double(3.0), bytes += static_cast<char>(7);
  put_be_double(0.0), put_be_double(1e-3), put_be_double(-4.0), bytes += static_cast<char>(255);
  // range_grid: two cells with one index, two empty cells (Cyberware organized scans).
  bytes += std::string("\x01\x00\x00\x00\x00", 5) + std::string("\x00", 1) + std::string("\x01\x00\x00\x00\x01", 5) +
           std::string("\x00", 1);
  write_bytes(dir / "be.ply", bytes);
  const PointCloud c = read_points(dir / "be.ply");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.positions[0], Eigen::Vector3f(1.5f, -2.25f, 3.f));
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(0.f, 1e-3f, -4.f));
  ASSERT_TRUE(c.has_labels());
  EXPECT_EQ(c.labels[0], 7);
  EXPECT_EQ(c.labels[1], 255);
}

TEST(PointIo, ReadsAsciiAndBinaryPcdWithExtraFieldsAndDropsNan) {
  ScratchDir dir;
  write_bytes(dir / "a.pcd",
              "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb label\nSIZE 4 4 4 4 4\nTYPE F F F F U\nCOUNT 1 1 1 1 1\n"
              "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
              "1 2 3 4.2e6 5\nnan nan nan 0 0\n-1 -2 -3.5 0 9\n");
  const PointCloud a = read_points(dir / "a.pcd");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.positions[1], Eigen::Vector3f(-1.f, -2.f, -3.5f));
  ASSERT_TRUE(a.has_labels());
  EXPECT_EQ(a.labels[0], 5);
  EXPECT_EQ(a.labels[1], 9);

  std::string bin =
      "VERSION 0.7\nFIELDS intensity x y z normal_x normal_y normal_z\nSIZE 1 4 4 8 4 4 4\nTYPE U F F F F F F\n"
      "COUNT 1 1 1 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n";
  const auto put = [&](const auto v) { bin.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(static_cast<unsigned char>(9)), put(0.5f), put(-0.25f), put(2.0), put(0.f), put(0.f), put(1.f);
  write_bytes(dir / "b.pcd", bin);
  const PointCloud b = read_points(dir / "b.pcd");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.positions[0], Eigen::Vector3f(0.5f, -0.25f, 2.f));
  ASSERT_TRUE(b.has_normals());
  EXPECT_EQ(b.normals[0], Eigen::Vector3f(0.f, 0.f, 1.f));
}

TEST(PointIo, ReadsBinaryCompressedPcd) {
  ScratchDir dir;
  // Two points, fields x y z (structure of arrays), stored as LZF literal runs.
  const float x[2] = {1.f, 4.f}, y[2] = {2.f, 5.f}, z[2] = {3.f, 6.f};
  std::string raw;
  for (const float* f : {x, y, z}) raw.append(reinterpret_cast<const char*>(f), 8);
  std::string lzf;
  lzf += static_cast<char>(23), lzf += raw.substr(0, 24);  // one literal run of 24 bytes
  std::string file = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary_compressed\n";
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(lzf.size()), 24};
  file.append(reinterpret_cast<const char*>(sizes), 8);
  file += lzf;
  write_bytes(dir / "c.pcd", file);
  const PointCloud c = read_points(dir / "c.pcd");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.positions[0], Eigen::Vector3f(1.f, 2.f, 3.f));
  EXPECT_EQ(c.positions[1], Eigen::Vector3f(4.f, 5.f, 6.f));
}

TEST(PointIo, ReadsTextWithCommentsExtraColumnsAndCommas) {
  ScratchDir dir;
  write_bytes(dir / "p.xyz", "# scan\n1 2 3 0.5 0.5\n\n4,5,6\r\n  -7\t8e-1 9\n");
  const PointCloud c = read_points(dir / "p.xyz");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.positions[2], Eigen::Vector3f(-7.f, 0.8f, 9.f));
  write_xyz(dir / "q.txt", c);
  expect_same(c, read_points(dir / "q.txt"), 0.f);
}

TEST(PointIo, ErrorsNameFilePlaceAndWhatIsValid) {
  ScratchDir dir;
  struct Case {
    const char* name;
    std::string bytes;
    std::vector<std::string> expected;
  };
  const std::string ply_head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const std::vector<Case> cases = {
      {"t.txt", "1 2 3\n4 5\n", {"t.txt: line 2", "only 2 columns"}},
      {"u.txt", "1 2 3\n4 five 6\n", {"u.txt: line 2", "column 2 'five' is not a number"}},
      {"a.ply", ply_head + std::string(20, '\0'), {"a.ply: line 3", "element 'vertex' has 3 rows, but the 20 bytes after the header hold at most 1"}},
      {"b.ply", "ply\nformat binary_middle_endian 1.0\n", {"b.ply: line 2", "valid: ascii, binary_little_endian"}},
      {"c.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n",
       {"c.ply: line 4", "valid types: char uchar"}},
      {"d.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n", {"d.ply", "end_header"}},
      {"e.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n4 5 x\n",
       {"e.ply: line 9", "'x' is not a number (property 'z' of vertex 1 of 2)"}},
      {"f.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float z\nend_header\n1 2\n",
       {"f.ply: line 3", "no scalar property 'y'"}},
      {"g.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       {"g.pcd: header", "SIZE has 2 entries but FIELDS has 3"}},
      {"h.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n",
       {"h.pcd: line 9", "POINTS = 2, but the 6 bytes after the header hold at most 1 points"}},
      {"i.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n",
       {"i.pcd: header", "but POINTS = 3; they must agree"}},
      {"j.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA lzma\n",
       {"j.pcd: line 7", "valid: ascii, binary, binary_compressed"}},
      {"k.pcd", "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       {"k.pcd: line 2", "FIELDS lacks x, y or z"}},
  };
  for (const auto& c : cases) {
    write_bytes(dir / c.name, c.bytes);
    const std::string msg = error_of([&] { read_points(dir / c.name); });
    for (const auto& e : c.expected) EXPECT_NE(msg.find(e), std::string::npos) << c.name << ": " << msg;
  }
  const std::string missing = error_of([&] { read_points(dir / "nope.ply"); });
  EXPECT_NE(missing.find("nope.ply: cannot open"), std::string::npos) << missing;
  const std::string unwritable = error_of([&] { write_ply(dir / "no_dir" / "x.ply", sample_cloud()); });
  EXPECT_NE(unwritable.find("cannot open the file for writing"), std::string::npos) << unwritable;
}

TEST(PointIo, EveryTruncationOfABinaryPlyIsAnErrorNotACrash) {
  ScratchDir dir;
  write_ply(dir / "full.ply", sample_cloud());
  const std::string full = read_bytes(dir / "full.ply");
  for (std::size_t n = 0; n < full.size(); n += 7) {
    write_bytes(dir / "cut.ply", full.substr(0, n));
    EXPECT_THROW(read_points(dir / "cut.ply"), GeometryIoError) << n;
  }
}

}  // namespace
}  // namespace sfc::geometry

#include "sfc/geometry/organized_io.hpp"

namespace sfc::geometry {
namespace {

TEST(OrganizedIo, OrganizedPcdKeepsTheGridHolesAndViewpoint) {
  testing::ScratchDir dir;
  testing::write_bytes(dir / "o.pcd",
                       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 2\n"
                       "VIEWPOINT 0 0 -1 1 0 0 0\nPOINTS 6\nDATA ascii\n0 0 1\n1 0 1\nnan nan nan\n0 1 1\n1 1 1\n2 1 1\n");
  const OrganizedGrid g = read_organized_grid(dir / "o.pcd");
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.valid_count(), 5u);
  EXPECT_FALSE(g.is_valid(2, 0));
  EXPECT_EQ(g.at(2, 1), Eigen::Vector3f(2, 1, 1));
  EXPECT_EQ(g.origin(0, 0), Eigen::Vector3f(0, 0, -1));
  testing::write_bytes(dir / "u.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  try {
    read_organized_grid(dir / "u.pcd");
    FAIL();
  } catch (const GeometryIoError& e) {
    EXPECT_NE(std::string(e.what()).find("Violated constraint: HEIGHT > 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sfc::geometry
