#include "sfc/geometry/mesh_io.hpp"

#include "test_files.hpp"

#include <gtest/gtest.h>

namespace sfc::geometry {
namespace {

using testing::ScratchDir;
using testing::read_bytes;
using testing::write_bytes;

TriangleMesh labeled_quad_strip() {
  TriangleMesh m;
  for (int i = 0; i < 4; ++i) {
    m.vertices.push_back({static_cast<float>(i), 0.f, 0.f});
    m.vertices.push_back({static_cast<float>(i), 1.f, 0.25f * static_cast<float>(i)});
  }
  for (int i = 0; i < 3; ++i) {
    m.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 1});
    m.triangles.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
    m.face_labels.push_back(i), m.face_labels.push_back(i);
  }
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    m.normals.push_back(Eigen::Vector3f(0, 0, 1));
    m.vertex_labels.push_back(static_cast<int>(v) / 3);
  }
  return m;
}

void expect_same(const TriangleMesh& a, const TriangleMesh& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.vertex_labels, b.vertex_labels);
  EXPECT_EQ(a.face_labels, b.face_labels);
}

TEST(MeshIo, PlyRoundTripBinaryAndAsciiKeepsEverything) {
  ScratchDir dir;
  const TriangleMesh m = labeled_quad_strip();
  write_ply(dir / "m.ply", m);
  expect_same(m, read_mesh(dir / "m.ply"));
  write_ply(dir / "m_ascii.ply", m, false);
  expect_same(m, read_mesh(dir / "m_ascii.ply"));
}

TEST(MeshIo, PolygonsAreFannedIntoTriangles) {
  ScratchDir dir;
  write_bytes(dir / "quad.ply",
              "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar uint vertex_index\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  const TriangleMesh m = read_mesh(dir / "quad.ply");
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Triangle{0, 2, 3}));
}

TEST(MeshIo, BadFaceIndexAndDegenerateFaceAreNamed) {
  ScratchDir dir;
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  write_bytes(dir / "bad_index.ply", head + "3 0 1 3\n");
  try {
    read_mesh(dir / "bad_index.ply");
    FAIL();
  } catch (const GeometryIoError& e) {
    EXPECT_NE(std::string(e.what()).find("line 13: face 0 refers to vertex 3; valid indices: 0..2"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.where(), "line 13");
  }
  write_bytes(dir / "two.ply", head + "2 0 1\n");
  EXPECT_THROW(read_mesh(dir / "two.ply"), GeometryIoError);
}

TEST(MeshIo, EveryTruncationOfABinaryMeshIsAnError) {
  ScratchDir dir;
  write_ply(dir / "m.ply", labeled_quad_strip());
  const std::string full = read_bytes(dir / "m.ply");
  for (std::size_t n = 0; n < full.size(); n += 3) {
    write_bytes(dir / "cut.ply", full.substr(0, n));
    EXPECT_THROW(read_mesh(dir / "cut.ply"), GeometryIoError) << n;
  }
}

TEST(MeshIo, ObjHasOneBasedFacesAndNormals) {
  ScratchDir dir;
  write_obj(dir / "m.obj", labeled_quad_strip());
  const std::string text = read_bytes(dir / "m.obj");
  EXPECT_NE(text.find("\nv 0 0 0\n"), std::string::npos);
  EXPECT_NE(text.find("\nf 1//1 3//3 2//2\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace sfc::geometry
