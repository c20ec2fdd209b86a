// Fits on real depth-sensor clouds (the shared data folder beside the checkout, ../shared/data/real-clouds, see its README): no ground truth,
// so the checks are what is known about the objects and the residuals.
#include <filesystem>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sfc/superquadric/fit.hpp"

namespace sq = sfc::superquadric;

namespace {

// Minimal PCD v0.7 reader for these files (FIELDS x y z, float, DATA binary or ascii).
std::vector<Eigen::Vector3d> read_xyz_pcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line, data;
  std::size_t points = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "FIELDS" && line.find("x y z") == std::string::npos) throw std::runtime_error(path + ": FIELDS is not 'x y z'");
    if (key == "POINTS") s >> points;
    if (key == "DATA") {
      s >> data;
      break;
    }
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points; ++i) {
    float v[3];
    if (data == "binary") {
      if (!in.read(reinterpret_cast<char*>(v), sizeof v)) throw std::runtime_error(path + ": truncated");
    } else if (!(in >> v[0] >> v[1] >> v[2])) {
      throw std::runtime_error(path + ": truncated");
    }
    if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) out.emplace_back(v[0], v[1], v[2]);
  }
  return out;
}

std::string cloud(const char* name) { return std::string(SFC_REAL_CLOUDS_DIR) + "/" + name; }

}  // namespace

TEST(SuperquadricRealClouds, BallIsASphere) {
  if (!std::filesystem::exists(std::string(SFC_REAL_CLOUDS_DIR) + "/ball.pcd"))
    GTEST_SKIP() << "the shared real clouds are not beside this checkout (" SFC_REAL_CLOUDS_DIR ")";
  const auto pts = read_xyz_pcd(cloud("ball.pcd"));
  ASSERT_GT(pts.size(), 12000u);
  const auto fit = sq::fit_superquadric(pts);
  const auto& p = fit.parameters;
  EXPECT_NEAR(p.epsilon1, 1, 0.05);
  EXPECT_NEAR(p.epsilon2, 1, 0.05);
  // The cloud spans 490 units in x, y and z.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.size[i], 245, 5);
  EXPECT_LT(fit.residual.median, 0.005 * 245);
  EXPECT_GT(fit.inlier_fraction, 0.9);
}

TEST(SuperquadricRealClouds, CupAndVaseFitWithinSensorNoise) {
  if (!std::filesystem::exists(std::string(SFC_REAL_CLOUDS_DIR) + "/ball.pcd"))
    GTEST_SKIP() << "the shared real clouds are not beside this checkout (" SFC_REAL_CLOUDS_DIR ")";
  for (const char* name : {"cup.pcd", "vase.pcd"}) {
    const auto pts = read_xyz_pcd(cloud(name));
    ASSERT_GT(pts.size(), 6000u) << name;
    for (auto deformation : {sq::Deformation::kNone, sq::Deformation::kAll}) {
      sq::FitOptions options;
      options.deformation = deformation;
      const auto fit = sq::fit_superquadric(pts, options);
      const auto& p = fit.parameters;
      for (double v : p.to_array()) ASSERT_TRUE(std::isfinite(v)) << name;
      // Half the points lie within a tenth of the part's size from the surface (a cup's inner wall
      // and handle are not part of any superquadric); the rest include stray background points,
      // which the EM model rejects.
      EXPECT_LT(fit.residual.median, 0.11 * p.size.maxCoeff()) << name << " " << sq::to_string(deformation);
      EXPECT_GT(fit.inlier_fraction, 0.6) << name << " " << sq::to_string(deformation);
    }
  }
}

TEST(SuperquadricRealClouds, CupIsACylinderAndVaseIsRound) {
  if (!std::filesystem::exists(std::string(SFC_REAL_CLOUDS_DIR) + "/ball.pcd"))
    GTEST_SKIP() << "the shared real clouds are not beside this checkout (" SFC_REAL_CLOUDS_DIR ")";
  sq::FitOptions options;
  options.deformation = sq::Deformation::kAll;
  const auto cup = sq::fit_superquadric(read_xyz_pcd(cloud("cup.pcd")), options).parameters;
  EXPECT_NEAR(cup.epsilon2, 1, 0.15);  // round cross-section
  EXPECT_LT(cup.epsilon1, 0.4);        // flat bottom and rim
  const auto vase_fit = sq::fit_superquadric(read_xyz_pcd(cloud("vase.pcd")));
  EXPECT_NEAR(vase_fit.parameters.epsilon2, 1, 0.1);
  EXPECT_NEAR(vase_fit.parameters.size[0], vase_fit.parameters.size[1], 0.02 * vase_fit.parameters.size[0]);
  EXPECT_LT(vase_fit.residual.median, 0.01 * vase_fit.parameters.size.maxCoeff());
}
