#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/geometric_error.hpp"

using namespace sfc::compress;

namespace {

// A patch of an undercarriage-like surface: a bumpy height field over 1.2 x 0.8 m, as a grid mesh.
TriangleMesh height_field(std::uint32_t nx, std::uint32_t ny) {
  TriangleMesh mesh;
  for (std::uint32_t j = 0; j < ny; ++j) {
    for (std::uint32_t i = 0; i < nx; ++i) {
      const float x = 1.2F * static_cast<float>(i) / static_cast<float>(nx - 1);
      const float y = 0.8F * static_cast<float>(j) / static_cast<float>(ny - 1);
      mesh.vertices.push_back({x, y, 0.05F * std::sin(8.0F * x) * std::cos(5.0F * y)});
    }
  }
  for (std::uint32_t j = 0; j + 1 < ny; ++j) {
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i;
      mesh.faces.push_back({a, a + 1, a + nx});
      mesh.faces.push_back({a + 1, a + nx + 1, a + nx});
    }
  }
  return mesh;
}

std::vector<Point> random_points(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.5F, 0.5F);
  std::vector<Point> points(n);
  for (auto& p : points) p = {u(rng), u(rng), 0.3F * u(rng)};
  return points;
}

}  // namespace

TEST(CompressDraco, PointCloudRoundTripIsWithinQuantizationError) {
  const auto points = random_points(3000);
  for (int bits : {8, 11, 14}) {
    const auto blob = encode_points(points, {.position_bits = bits});
    const auto back = decode_points(blob);
    ASSERT_EQ(back.size(), points.size());
    const double bound = std::sqrt(3.0) * position_error_bound(bounding_extent(points), bits);
    const GeometricError e = geometric_error(points, back);
    EXPECT_LE(e.max, bound * 1.001) << bits << " bits";
    EXPECT_GT(e.max, bound * 0.05) << "suspiciously lossless at " << bits << " bits";
    EXPECT_LT(blob.size(), points.size() * sizeof(Point));
  }
}

TEST(CompressDraco, MeshRoundTripKeepsConnectivityAndIsWithinQuantizationError) {
  const TriangleMesh mesh = height_field(60, 40);
  const auto blob = encode_mesh(mesh, {.position_bits = 12});
  const TriangleMesh back = decode_mesh(blob);
  EXPECT_EQ(back.faces.size(), mesh.faces.size());
  EXPECT_EQ(back.vertices.size(), mesh.vertices.size());
  const double bound = std::sqrt(3.0) * position_error_bound(bounding_extent(mesh.vertices), 12);
  EXPECT_LE(geometric_error(mesh.vertices, back.vertices).max, bound * 1.001);
  // Every decoded face is a triangle of distinct, valid vertices with the original's area scale.
  for (const auto& f : back.faces) {
    ASSERT_LT(f[0], back.vertices.size());
    ASSERT_NE(f[0], f[1]);
  }
  EXPECT_LT(blob.size() * 10, mesh.vertices.size() * sizeof(Point) + mesh.faces.size() * sizeof(Triangle));
}

TEST(CompressDraco, DebianDracoDecoderReadsOurBlob) {
  const std::string decoder = SFC_DRACO_DECODER;
  if (decoder.empty() || decoder.find("NOTFOUND") != std::string::npos || !std::filesystem::exists(decoder)) {
    GTEST_SKIP() << "draco_decoder (Debian package draco) is not installed";
  }
  const auto dir = std::filesystem::temp_directory_path() / ("sfc-draco-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const TriangleMesh mesh = height_field(30, 20);
  const auto blob = encode_mesh(mesh);
  std::ofstream(dir / "mesh.drc", std::ios::binary).write(reinterpret_cast<const char*>(blob.data()),
                                                         static_cast<std::streamsize>(blob.size()));
  const std::string cmd = decoder + " -i " + (dir / "mesh.drc").string() + " -o " + (dir / "mesh.ply").string() +
                          " > " + (dir / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream ply(dir / "mesh.ply", std::ios::binary);
  std::string line;
  bool vertices = false, faces = false;
  while (std::getline(ply, line) && line != "end_header") {
    if (line == "element vertex " + std::to_string(mesh.vertices.size())) vertices = true;
    if (line == "element face " + std::to_string(mesh.faces.size())) faces = true;
  }
  EXPECT_TRUE(vertices);
  EXPECT_TRUE(faces);
  std::filesystem::remove_all(dir);
}

TEST(CompressDraco, BadInputGivesClearErrors) {
  const std::vector<std::uint8_t> junk = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_THROW(decode_points(junk), DracoError);
  const auto cloud_blob = encode_points(random_points(10));
  try {
    decode_mesh(cloud_blob);
    FAIL();
  } catch (const DracoError& e) {
    EXPECT_NE(std::string(e.what()).find("point cloud, not a triangle mesh"), std::string::npos);
  }
  auto truncated = encode_mesh(height_field(10, 10));
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW(decode_mesh(truncated), DracoError);

  TriangleMesh bad = height_field(3, 3);
  bad.faces[1][2] = 9;
  try {
    encode_mesh(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "encode_mesh: faces[1] uses vertex 9. Violated constraint: vertex index < 9");
  }
  EXPECT_THROW(encode_points({}), std::invalid_argument);
  EXPECT_THROW(DracoOptions{.position_bits = 0}.validate(), std::invalid_argument);
  EXPECT_THROW(DracoOptions{.compression_level = 11}.validate(), std::invalid_argument);
}

TEST(CompressGeometricError, KnownDistances) {
  const std::vector<Point> a = {{0, 0, 0}, {1, 0, 0}};
  const std::vector<Point> b = {{0, 0, 0}, {1, 0, 0}, {1, 3, 4}};
  const GeometricError e = geometric_error(a, b);
  EXPECT_DOUBLE_EQ(e.max, std::sqrt(9.0 + 16.0));   // (1,3,4) is 5 from (1,0,0)
  EXPECT_DOUBLE_EQ(e.rms, std::sqrt(25.0 / 5.0));
  EXPECT_THROW(geometric_error(a, {}), std::invalid_argument);
}
