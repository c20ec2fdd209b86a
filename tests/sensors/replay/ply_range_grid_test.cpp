// The organized PLY (range_grid) reader on small files written here in every encoding, its
// viewpoint rules, its errors and the replay of such a file. Real Stanford repository scans are
// bench_range_scans' (tests/bench/geometry): CI cannot fetch them.
#include "replay_support.hpp"

#include <sfc/range/input_error.hpp>
#include <sfc/range/ply_range_grid.hpp>
#include <sfc/replay/recording.hpp>

#include <bit>
#include <cmath>
#include <numbers>
#include <cstring>

namespace sfc::range {
namespace {

using replay::testing::error_of;

// A 3 x 2 grid: cells 0, 2, 3, 5 hold vertices 0..3; cells 1 and 4 are empty. Vertices carry
// an extra property (confidence) and a face element follows, which the reader must step over.
const float kVertices[4][3] = {{0.5f, -1.25f, 2.0f}, {1.5f, 0.0f, 3.0f}, {-2.0f, 4.0f, 0.125f}, {7.0f, 8.0f, 9.5f}};
const int kGrid[6] = {0, -1, 1, 2, -1, 3};

std::string header(const std::string& format, int cols = 3, int rows = 2, int grid_count = 6) {
  return "ply\nformat " + format + " 1.0\ncomment synthetic\nobj_info is_cyberware_data 1\nobj_info num_cols " +
         std::to_string(cols) + "\nobj_info num_rows " + std::to_string(rows) +
         "\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float confidence\n"
         "element range_grid " + std::to_string(grid_count) +
         "\nproperty list uchar int vertex_indices\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string ascii_ply() {
  std::string s = header("ascii");
  for (const auto& v : kVertices) s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " 0.9\n";
  for (int g : kGrid) s += g < 0 ? "0\n" : "1 " + std::to_string(g) + "\n";
  return s + "3 0 1 2\n";
}

template <class T>
void put(std::string& s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

std::string binary_ply(bool big) {
  std::string s = header(big ? "binary_big_endian" : "binary_little_endian");
  for (const auto& v : kVertices) {
    for (float c : v) put(s, c, big);
    put(s, 0.9f, big);
  }
  for (int g : kGrid) {
    put<std::uint8_t>(s, g < 0 ? 0 : 1, big);
    if (g >= 0) put<std::int32_t>(s, g, big);
  }
  put<std::uint8_t>(s, 3, big);
  for (int i = 0; i < 3; ++i) put<std::int32_t>(s, i, big);
  return s;
}

void expect_grid(const RangeGridScan& scan) {
  EXPECT_EQ(scan.points.width, 3u);
  EXPECT_EQ(scan.points.height, 2u);
  EXPECT_EQ(scan.vertex_count, 4u);
  EXPECT_EQ(scan.points.valid_count(), 4u);
  for (int i = 0; i < 6; ++i) {
    const std::size_t col = i % 3, row = i / 3;
    ASSERT_EQ(scan.points.is_valid(col, row), kGrid[i] >= 0) << "cell " << i;
    if (kGrid[i] < 0) {
      EXPECT_TRUE(std::isnan(scan.points.point(col, row).x()));
      continue;
    }
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(scan.points.point(col, row)[c], kVertices[kGrid[i]][c]) << "cell " << i;
  }
}

// Cyberware data: the rays are parallel to +z, from one origin far above the scan's centre.
void expect_line_of_sight_z(const RangeGridScan& scan) {
  EXPECT_EQ(scan.viewpoint, RangeGridViewpoint::line_of_sight_z);
  const Eigen::Vector3f lo(-2.0f, -1.25f, 0.125f), hi(7.0f, 8.0f, 9.5f);
  const Eigen::Vector3f expected = 0.5f * (lo + hi) + Eigen::Vector3f(0.f, 0.f, 100.f * (hi - lo).norm());
  EXPECT_TRUE(scan.sensor_origin.isApprox(expected, 1e-6f)) << scan.sensor_origin.transpose();
  for (const auto& o : scan.points.origins) EXPECT_EQ(o, scan.sensor_origin);
  for (std::size_t i = 0; i < scan.points.points.size(); ++i) {
    if (!scan.points.valid[i]) continue;
    const Eigen::Vector3f ray = (scan.points.origins[i] - scan.points.points[i]).normalized();
    EXPECT_GT(ray.z(), std::cos(0.3f * std::numbers::pi_v<float> / 180)) << "cell " << i;
  }
}

TEST(PlyRangeGrid, ReadsAsciiLittleAndBigEndian) {
  const auto dir = replay::testing::scratch_dir("encodings");
  replay::testing::write_text(dir / "a.ply", ascii_ply());
  replay::testing::write_text(dir / "le.ply", binary_ply(false));
  replay::testing::write_text(dir / "be.ply", binary_ply(true));
  for (const char* name : {"a.ply", "le.ply", "be.ply"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(is_ply_range_grid(dir / name));
    const RangeGridScan scan = read_ply_range_grid(dir / name);
    expect_grid(scan);
    EXPECT_EQ(scan.obj_info.at("is_cyberware_data"), "1");
    expect_line_of_sight_z(scan);
  }
}

// Where the rays start, from what the file says: Cyberware data, PCL's echo_rgb_offset lines, a
// PCL camera element, or nothing.
TEST(PlyRangeGrid, ViewpointComesFromTheFile) {
  const auto dir = replay::testing::scratch_dir("viewpoint");
  const std::string cyberware = ascii_ply();
  auto with = [&](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const std::string offsets =
      "obj_info is_cyberware_data 0\nobj_info echo_rgb_offset_x 0.5\nobj_info echo_rgb_offset_y -1\nobj_info echo_rgb_offset_z 4\n";
  replay::testing::write_text(dir / "pcl.ply", with(cyberware, "obj_info is_cyberware_data 1\n", offsets));
  replay::testing::write_text(dir / "none.ply", with(cyberware, "obj_info is_cyberware_data 1\n", ""));
  // PCL's writer puts a camera element (view point first) between the vertices and the grid.
  std::string camera = with(cyberware, "element range_grid", "element camera 1\nproperty float view_px\nproperty float view_py\n"
                                                           "property float view_pz\nproperty float x_axisx\nelement range_grid");
  camera = with(camera, "7.000000 8.000000 9.500000 0.9\n", "7.000000 8.000000 9.500000 0.9\n1.5 2.5 -3 1\n");
  replay::testing::write_text(dir / "camera.ply", camera);

  const RangeGridScan pcl = read_ply_range_grid(dir / "pcl.ply");
  expect_grid(pcl);
  EXPECT_EQ(pcl.viewpoint, RangeGridViewpoint::sensor_origin);
  EXPECT_EQ(pcl.sensor_origin, Eigen::Vector3f(0.5f, -1.f, 4.f));
  for (const auto& o : pcl.points.origins) EXPECT_EQ(o, Eigen::Vector3f(0.5f, -1.f, 4.f));
  EXPECT_EQ(describe(pcl), "sensor origin (0.500000, -1.000000, 4.000000)");

  const RangeGridScan cam = read_ply_range_grid(dir / "camera.ply");
  expect_grid(cam);
  EXPECT_EQ(cam.viewpoint, RangeGridViewpoint::sensor_origin);
  EXPECT_EQ(cam.sensor_origin, Eigen::Vector3f(1.5f, 2.5f, -3.f));

  const RangeGridScan none = read_ply_range_grid(dir / "none.ply");
  expect_grid(none);
  EXPECT_EQ(none.viewpoint, RangeGridViewpoint::unknown);
  for (const auto& o : none.points.origins) EXPECT_EQ(o, Eigen::Vector3f::Zero());
  EXPECT_EQ(describe(none), "no viewpoint in the file: origin (0.000000, 0.000000, 0.000000)");

  replay::testing::write_text(dir / "bad.ply", with(cyberware, "obj_info is_cyberware_data 1\n",
                                                    "obj_info echo_rgb_offset_x 0.5\nobj_info echo_rgb_offset_y north\n"
                                                    "obj_info echo_rgb_offset_z 4\n"));
  const std::string e = error_of([&] { read_ply_range_grid(dir / "bad.ply"); });
  EXPECT_NE(e.find((dir / "bad.ply").string() + ": obj_info echo_rgb_offset_y is 'north', expected a number"), std::string::npos)
      << "got: " << e;
}

TEST(PlyRangeGrid, ErrorsNameTheFileAndTheProblem) {
  const auto dir = replay::testing::scratch_dir("errors");
  auto expect_error = [&](const std::string& name, const std::string& text, const std::string& message) {
    replay::testing::write_text(dir / name, text);
    const std::string e = error_of([&] { read_ply_range_grid(dir / name); });
    EXPECT_NE(e.find((dir / name).string() + message), std::string::npos) << "got: " << e;
  };
  const std::string le = binary_ply(false);
  expect_error("cut.ply", le.substr(0, le.size() - 30),
               ": truncated: element 'range_grid' entry 1 of 6 needs bytes at offset");
  expect_error("long.ply", le + "xx", ": the file is longer than its header says: 2 bytes follow the last element");
  const std::string a = ascii_ply();
  expect_error("cut-ascii.ply", a.substr(0, a.find("1 2\n")), ": truncated: the file ends before element 'range_grid' entry 3 of 6");
  std::string bad_index = a;
  bad_index.replace(bad_index.find("1 3\n"), 4, "1 9\n");
  expect_error("index.ply", bad_index, ": element 'range_grid' entry 5 of 6 (line 26) refers to vertex 9; valid: 0 to 3");
  std::string two = a;
  two.replace(two.find("1 3\n"), 4, "2 3 1\n");
  expect_error("two.ply", two, ": element 'range_grid' entry 5 of 6 (line 26) lists 2 vertices; a range_grid cell holds 0 or 1");
  expect_error("size.ply", header("ascii", 4, 2, 6), ":12:1: element range_grid has 6 entries; obj_info says num_cols 4 x num_rows 2 = 8");
  std::string no_cols = a;
  no_cols.erase(no_cols.find("obj_info num_cols 3\n"), 20);
  expect_error("nocols.ply", no_cols, ": organized PLY without 'obj_info num_cols N' in its header");
  expect_error("mesh.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nend_header\n",
               ": no 'element range_grid' in the header: not an organized scan");
  expect_error("fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
               ":2:8: unknown PLY format 'binary_middle_endian' (valid: ascii, binary_little_endian, binary_big_endian)");
  expect_error("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n",
               ":4:10: unknown property type 'flaot'");
  expect_error("header.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", ": truncated header: no 'end_header' line");
  expect_error("notply.ply", "PLY\n", ":1:1: not a PLY file: the first line is not 'ply'");
  EXPECT_FALSE(is_ply_range_grid(dir / "mesh.ply"));
}

TEST(PlyRangeGrid, ReplaysAsOnePointGridPerFile) {
  const auto dir = replay::testing::scratch_dir("replay");
  replay::testing::write_text(dir / "a.ply", ascii_ply());
  const auto loaded = replay::load_recordings(dir / "a.ply", {});
  ASSERT_EQ(loaded.recordings.size(), 1u);
  EXPECT_EQ(loaded.recordings[0].kind, replay::Recording::Kind::points);
  EXPECT_EQ(loaded.recordings[0].units(), 1u);
  EXPECT_EQ(loaded.recordings[0].points.valid_count(), 4u);
}

}  // namespace
}  // namespace sfc::range
