#include "sfc/superquadric/mesh.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

namespace sq = sfc::superquadric;

TEST(SuperquadricMesh, IsClosedOrientedAndOnTheSurface) {
  sq::Parameters p;
  p.size = {0.5, 1, 2};
  p.epsilon1 = 0.2;
  p.epsilon2 = 1.6;
  p.rotation = {1, 0.5, 2};
  p.translation = {1, 2, 3};
  p.taper_x = 0.5;
  p.bend_curvature = 0.3;
  const auto mesh = sq::surface_mesh(p, 12);
  EXPECT_EQ(mesh.triangles.size(), 6u * 12 * 12 * 2);
  // Euler characteristic of a sphere: V - E + F = 2, and every directed edge appears once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  const long v = mesh.vertices.size(), e = directed.size() / 2, f = mesh.triangles.size();
  EXPECT_EQ(v - e + f, 2);
  for (const auto& x : mesh.vertices) EXPECT_NEAR(sq::inside_outside(p, x), 1, 1e-6);
  // Outward orientation: the signed volume is positive.
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6;
  EXPECT_GT(volume, 0);
}

TEST(SuperquadricMesh, AreaAndVolumeOfABoxAndASphere) {
  sq::Parameters box;
  box.size = {1, 2, 3};
  box.epsilon1 = box.epsilon2 = 0.1;
  // epsilon = 0.1 rounds the edges a little (|x|^20 + |y|^20 = 1 passes 0.966 at 45 degrees): a few
  // percent under the sharp box, and converged at this resolution.
  const double coarse = sq::area(sq::surface_mesh(box, 40)), fine = sq::area(sq::surface_mesh(box, 160));
  EXPECT_NEAR(coarse, fine, 0.003 * fine);
  EXPECT_LT(fine, 88);
  EXPECT_GT(fine, 0.94 * 88);
  sq::Parameters sphere;
  EXPECT_NEAR(sq::area(sq::surface_mesh(sphere, 40)), 4 * M_PI, 0.01);
}

TEST(SuperquadricMesh, SamplesLieOnTheSurface) {
  sq::Parameters p;
  p.size = {1, 1, 2};
  const auto mesh = sq::surface_mesh(p, 30);
  const auto pts = sq::sample_surface(mesh, 500, 7);
  ASSERT_EQ(pts.size(), 500u);
  for (const auto& x : pts) EXPECT_LT(sq::radial_distance(p, x), 0.01);
}

TEST(SuperquadricMesh, WritesPlyAndObjThatReadBack) {
  sq::Parameters p;
  const auto mesh = sq::surface_mesh(p, 3);
  const std::string ply = testing::TempDir() + "sq_mesh.ply", obj = testing::TempDir() + "sq_mesh.obj";
  sq::write_ply(mesh, ply, false);
  std::ifstream in(ply);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("element vertex " + std::to_string(mesh.vertices.size())), std::string::npos);
  EXPECT_NE(text.str().find("element face " + std::to_string(mesh.triangles.size())), std::string::npos);
  sq::write_ply(mesh, ply, true);
  std::ifstream bin(ply, std::ios::binary | std::ios::ate);
  const std::string header_end = "end_header\n";
  EXPECT_GT(static_cast<long>(bin.tellg()), static_cast<long>(mesh.vertices.size() * 12 + mesh.triangles.size() * 13));
  sq::write_obj(mesh, obj);
  std::ifstream o(obj);
  int v = 0, f = 0;
  for (std::string line; std::getline(o, line);) {
    v += line.rfind("v ", 0) == 0;
    f += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(v, static_cast<int>(mesh.vertices.size()));
  EXPECT_EQ(f, static_cast<int>(mesh.triangles.size()));
  std::remove(ply.c_str());
  std::remove(obj.c_str());
  EXPECT_THROW(sq::write_ply(mesh, "/nonexistent-dir/x.ply"), std::runtime_error);
}
