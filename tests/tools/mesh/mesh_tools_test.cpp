// The geometry tools as a user runs them: synthetic multi-view range scans of a bumpy ellipsoid written
// as real files (range_grid PLY in both encodings, an organized PCD, a Stanford .conf), fed to the
// sfc-mesh, sfc-integrate and sfc-register executables, and their output files checked against the
// shape and the known poses. Also what the tools say about inputs that are not range scans.
//
//   test_mesh_tools [gtest flags]
//   test_mesh_tools --write-views DIR     (writes the views and views.conf, for bench_range_scans)
#include "range_views.hpp"
#include "test_files.hpp"
#include "test_support.hpp"  // tests/sensors/range: the fan calibration

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sfc/geometry/icp.hpp>
#include <sfc/geometry/mesh_io.hpp>
#include <sfc/range/calibration.hpp>
#include <sfc/range/image_files.hpp>
#include <sfc/range/profile_poses.hpp>
#include <sfc/range/scan_format.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace sfc::mesh_cli::testing {
namespace {

namespace fs = std::filesystem;
using geometry::testing::read_bytes;
using geometry::testing::ScratchDir;
using geometry::testing::write_bytes;

constexpr double kPixel = 0.001;   // 1 mm pixels over a 10 x 7 x 5 cm ellipsoid with 1.2 to 1.8 cm bumps
constexpr double kSigma = 5e-5;    // 0.05 mm range noise

struct ToolRun {
  int status = -1;
  std::string out, err;
};

// Runs tool (sfc-NAME beside this build's tools) with the arguments, capturing both streams.
ToolRun run_tool(const std::string& name, const std::string& args, const ScratchDir& dir) {
  const std::string out = (dir / (name + ".out")).string(), err = (dir / (name + ".err")).string();
  const std::string command = std::string(SFC_MESH_TOOLS_DIR) + "/sfc-" + name + " " + args + " > " + out + " 2> " + err;
  const int raw = std::system(command.c_str());
  ToolRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_bytes(out), r.err = read_bytes(err);
  std::printf("$ sfc %s %s\n%s%s", name.c_str(), args.c_str(), r.out.c_str(), r.err.c_str());
  return r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

class MeshTools : public ::testing::Test {
 protected:
  void SetUp() override { write_views(dir_ / "views", ellipsoid_, views_, kPixel, kSigma); }
  std::string view(int k) const { return (dir_ / "views" / ("view" + std::to_string(k) + ".ply")).string(); }

  ScratchDir dir_;
  Ellipsoid ellipsoid_;
  std::vector<View> views_ = ring_of_views();
};

TEST_F(MeshTools, MeshTriangulatesARangeGridPlyInTheScanFrame) {
  for (int k : {0, 1}) {  // view 0 is ascii, view 1 binary
    const std::string out = (dir_ / ("mesh" + std::to_string(k) + ".ply")).string();
    const ToolRun r = run_tool("mesh", view(k) + " -o " + out, dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("organized PLY (range_grid), line of sight +z (Cyberware data)"), std::string::npos) << r.out;
    const Grid g = scan(ellipsoid_, views_[k], kPixel, kSigma, 7 + k);
    const auto valid = static_cast<std::size_t>(std::count_if(g.cells.begin(), g.cells.end(), [](const auto& c) { return c.has_value(); }));
    const geometry::TriangleMesh m = geometry::read_mesh(out);
    EXPECT_EQ(m.vertex_count(), valid);  // every measured pixel is a vertex
    EXPECT_GT(m.triangle_count(), 19 * valid / 10);
    std::vector<double> d;
    for (const auto& v : m.vertices) d.push_back(ellipsoid_.distance(views_[k].pose * v.cast<double>()));
    EXPECT_LT(quantile(d, 1.0), 5 * kSigma);
    // Triangles face the scanner (+z) and vertex normals too.
    int facing = 0;
    for (const auto& t : m.triangles)
      facing += (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).z() > 0;
    EXPECT_EQ(facing, static_cast<int>(m.triangle_count()));
    ASSERT_TRUE(m.has_normals());
    for (const auto& n : m.normals) ASSERT_GT(n.z(), 0.f);
  }
}

TEST_F(MeshTools, IntegrateFusesTheViewsOntoTheEllipsoid) {
  std::string inputs;
  for (int k = 0; k < 6; ++k) inputs += view(k) + " ";
  const std::string out = (dir_ / "fused.ply").string();
  const double voxel = kPixel;
  const ToolRun r = run_tool("integrate", inputs + "--poses " + (dir_ / "views" / "views.conf").string() + " --voxel " +
                                          std::to_string(voxel) + " -o " + out,
                         dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("6 passes"), std::string::npos) << r.out;
  const geometry::TriangleMesh m = geometry::read_mesh(out);
  ASSERT_GT(m.vertex_count(), 1000u);
  std::vector<double> d;
  for (const auto& v : m.vertices) d.push_back(ellipsoid_.distance(v.cast<double>()));
  const double median = quantile(d, 0.5), p99 = quantile(d, 0.99), worst = quantile(d, 1.0);
  // Every surface cell's vertex near the truth: the views agree, so no doubled layers or phantoms.
  std::vector<Eigen::Vector3f> truth;
  for (const auto& p : ellipsoid_.samples(4000)) truth.push_back(p.cast<float>());
  int covered = 0;
  for (const auto& p : truth) {
    float best = 1e9f;
    for (const auto& v : m.vertices) best = std::min(best, (v - p).squaredNorm());
    covered += std::sqrt(best) <= 1.5 * voxel;
  }
  const double coverage = static_cast<double>(covered) / static_cast<double>(truth.size());
  std::printf("integrated: %zu vertices; vertex -> ellipsoid median %.3g mm, p99 %.3g mm, max %.3g mm; %.1f %% of the "
              "ellipsoid within 1.5 voxels of a vertex\n",
              m.vertex_count(), 1e3 * median, 1e3 * p99, 1e3 * worst, 100 * coverage);
  // The worst vertices sit in the concave creases around the bumps, which the iso-surface rounds.
  EXPECT_LT(median, 0.15 * voxel);
  EXPECT_LT(p99, 0.75 * voxel);
  EXPECT_LT(worst, 1.5 * voxel);
  EXPECT_GT(coverage, 0.99);
}

TEST_F(MeshTools, IntegrateWithTheWrongPosesDoesNotLandOnTheEllipsoid) {
  // The same views without their poses overlap wrongly: the check above can fail.
  std::string inputs;
  for (int k = 0; k < 6; ++k) inputs += view(k) + " ";
  const std::string out = (dir_ / "unposed.ply").string();
  ASSERT_EQ(run_tool("integrate", inputs + "--voxel 0.001 -o " + out, dir_).status, 0);
  const geometry::TriangleMesh m = geometry::read_mesh(out);
  std::vector<double> d;
  for (const auto& v : m.vertices) d.push_back(ellipsoid_.distance(v.cast<double>()));
  EXPECT_GT(quantile(d, 0.5), 3 * kPixel);
}

// sfc register's output: its JSON's transform and flags.
struct Registration {
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  bool converged = false;
  double overlap = 0;
};
Registration register_views(const std::string& source, const std::string& target, const Eigen::Matrix4d& init, double gate,
                            const ScratchDir& dir) {
  const Eigen::Quaterniond q(Eigen::Matrix3d(init.topLeftCorner<3, 3>()));
  char args[1024];
  std::snprintf(args, sizeof args, "%s %s --json --max-distance %.6g --init %.10g %.10g %.10g %.12g %.12g %.12g %.12g",
                source.c_str(), target.c_str(), gate, init(0, 3), init(1, 3), init(2, 3), q.x(), q.y(), q.z(), q.w());
  const ToolRun r = run_tool("register", args, dir);
  Registration out;
  EXPECT_TRUE(r.status == 0 || r.status == 3) << r.err;  // 3: printed, but not converged
  if (r.status != 0 && r.status != 3) return out;
  const auto j = nlohmann::json::parse(r.out);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) out.transform(row, col) = j["transform"][row][col].get<double>();
  out.converged = j["converged"].get<bool>();
  out.overlap = j["overlap"].get<double>();
  return out;
}

TEST_F(MeshTools, RegisterRecoversTheRelativePoseOfTwoRangeGrids) {
  const Eigen::Matrix4d truth = (views_[0].pose.inverse() * views_[1].pose).matrix();  // view 1 -> view 0
  // Start 4 degrees and 2.4 mm off. As docs/geometry.md says for partial overlaps: a gate that just
  // covers the start's largest displacement, then a gate of two pixels from that result.
  Eigen::Matrix4d off = Eigen::Matrix4d::Identity();
  const double angle = 4 * std::numbers::pi / 180;
  off.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  off.topRightCorner<3, 1>() = Eigen::Vector3d(0.002, -0.001, 0.001);
  const double reach = off.topRightCorner<3, 1>().norm() + angle * ellipsoid_.radii.maxCoeff();
  const Registration coarse = register_views(view(1), view(0), off * truth, reach, dir_);
  const Registration fine = register_views(view(1), view(0), coarse.transform, 2 * kPixel, dir_);
  EXPECT_TRUE(fine.converged);  // the first call may stop at its iteration limit: it only has to get close
  const double rot = geometry::rotation_difference_deg(fine.transform, truth);
  const double trans = geometry::translation_difference(fine.transform, truth);
  std::printf("register view1 onto view0 from 4 deg / 2.4 mm off (gates %.1f mm, then %.1f mm): first call %.4f deg, "
              "%.4f mm; second %.4f deg, %.4f mm, overlap %.2f\n",
              1e3 * reach, 2e3 * kPixel, geometry::rotation_difference_deg(coarse.transform, truth),
              1e3 * geometry::translation_difference(coarse.transform, truth), rot, 1e3 * trans, fine.overlap);
  EXPECT_LT(rot, 0.05);
  EXPECT_LT(trans, 0.1 * kPixel);
}

TEST_F(MeshTools, AnOrganizedPcdOfTheSameScanMeshesTheSame) {
  // The same grid as PCD (NaN where nothing was measured): one loader, the same mesh.
  const Grid g = scan(ellipsoid_, views_[0], kPixel, kSigma, 7);
  std::ostringstream pcd;
  pcd.precision(9);
  pcd << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << g.width << "\nHEIGHT "
      << g.height << "\nVIEWPOINT 0 0 1000 1 0 0 0\nPOINTS " << g.cells.size() << "\nDATA ascii\n";
  for (const auto& c : g.cells) {
    if (c) pcd << c->x() << " " << c->y() << " " << c->z() << "\n";
    else pcd << "nan nan nan\n";
  }
  write_bytes(dir_ / "view0.pcd", pcd.str());
  const ToolRun a = run_tool("mesh", (dir_ / "view0.pcd").string() + " -o " + (dir_ / "pcd.ply").string(), dir_);
  const ToolRun b = run_tool("mesh", view(0) + " -o " + (dir_ / "ply.ply").string(), dir_);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(a.out.find("organized PCD"), std::string::npos);
  const auto from_pcd = geometry::read_mesh(dir_ / "pcd.ply"), from_ply = geometry::read_mesh(dir_ / "ply.ply");
  EXPECT_EQ(from_pcd.vertex_count(), from_ply.vertex_count());
  // A viewpoint 1 m up is nearly the PLY's parallel rays: the same triangles but for a few grazing ones.
  EXPECT_NEAR(static_cast<double>(from_pcd.triangle_count()), static_cast<double>(from_ply.triangle_count()),
              0.01 * static_cast<double>(from_ply.triangle_count()));
}

// The project's own formats through the same loader: a scan directory (and its scan.yaml) and the
// same pass as a 16-bit PGM with its calibration file give the same mesh, point for point.
TEST_F(MeshTools, AScanDirectoryAndACalibratedImageOfOnePassMeshTheSame) {
  const int columns = 64, bins = 256;
  const range::CalibrationFile calibration{range::testing::fan_calibration(columns, bins), 0xFFFF,
                                           range::ConstantMotion{0.5, 250}};
  range::RangeImage image(columns, 120);
  for (std::size_t p = 0; p < image.profiles(); ++p)  // a corrugated sheet, a dropout stripe
    for (int c = 0; c < columns; ++c)
      image.codes()[p * columns + c] = c == 20 ? std::uint16_t{0xFFFF} : static_cast<std::uint16_t>(100 + 30 * std::sin(0.1 * p + 0.2 * c));
  range::save_calibration_file(dir_ / "calibration.yaml", calibration);
  range::write_pgm16(dir_ / "pass.pgm", image);
  const auto poses = range::ProfilePoses::constant_speed(Eigen::Isometry3d::Identity(), 0.5, 250);
  range::Scan scan;
  scan.scene = "corrugated";
  scan.calibration = calibration;
  range::ScanPass pass;
  pass.name = "pass-00";
  pass.range = image;
  for (std::size_t p = 0; p < image.profiles(); ++p) pass.poses.push_back(poses.pose(p));
  scan.passes.push_back(pass);
  range::write_scan(dir_ / "scan", scan);

  const ToolRun a = run_tool("mesh", (dir_ / "scan").string() + " -o " + (dir_ / "a.ply").string(), dir_);
  const ToolRun b = run_tool("mesh", (dir_ / "scan" / "scan.yaml").string() + " -o " + (dir_ / "b.ply").string(), dir_);
  const ToolRun c = run_tool("mesh", (dir_ / "pass.pgm").string() + " --calibration " + (dir_ / "calibration.yaml").string() +
                                         " -o " + (dir_ / "c.ply").string(),
                             dir_);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("16-bit range image, calibrated by"), std::string::npos) << c.out;
  const auto ma = geometry::read_mesh(dir_ / "a.ply"), mb = geometry::read_mesh(dir_ / "b.ply"), mc = geometry::read_mesh(dir_ / "c.ply");
  EXPECT_EQ(ma.vertex_count(), static_cast<std::size_t>(columns - 1) * image.profiles());  // all but the dropouts
  EXPECT_GT(ma.triangle_count(), ma.vertex_count());
  ASSERT_EQ(mb.vertex_count(), ma.vertex_count());
  ASSERT_EQ(mc.vertex_count(), ma.vertex_count());
  EXPECT_EQ(mc.triangle_count(), ma.triangle_count());
  for (std::size_t i = 0; i < ma.vertex_count(); ++i) {
    ASSERT_EQ(mb.vertices[i], ma.vertices[i]) << i;
    ASSERT_LT((mc.vertices[i] - ma.vertices[i]).norm(), 1e-6f) << i;
  }
}

TEST_F(MeshTools, InputsThatAreNotRangeScansAreRefusedNamingWhatIsAccepted) {
  const std::string accepted = "accepted: a scan directory (with scan.yaml) or its scan.yaml; an organized PLY";
  // A mesh PLY (what sfc mesh wrote) has no grid; the extension does not decide.
  ASSERT_EQ(run_tool("mesh", view(0) + " -o " + (dir_ / "m.ply").string(), dir_).status, 0);
  ToolRun r = run_tool("mesh", (dir_ / "m.ply").string() + " -o " + (dir_ / "x.ply").string(), dir_);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find((dir_ / "m.ply").string() + ": a PLY without an 'element range_grid'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(accepted), std::string::npos) << r.err;
  // A range grid named .pcd is still read as what it is.
  fs::copy_file(view(1), dir_ / "misnamed.pcd");
  EXPECT_EQ(run_tool("mesh", (dir_ / "misnamed.pcd").string() + " -o " + (dir_ / "y.ply").string(), dir_).status, 0);
  write_bytes(dir_ / "notes.txt", "not a scan\n");
  r = run_tool("integrate", (dir_ / "notes.txt").string() + " --voxel 0.001 -o " + (dir_ / "z.ply").string(), dir_);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("notes.txt: not a format the range readers know; " + accepted), std::string::npos) << r.err;
  // A 16-bit PGM holds range codes: without a calibration it cannot become points.
  write_bytes(dir_ / "range.pgm", std::string("P5\n2 2\n65535\n") + std::string(8, '\x10'));
  r = run_tool("mesh", (dir_ / "range.pgm").string() + " -o " + (dir_ / "w.ply").string(), dir_);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("range.pgm: a 16-bit range image holds range codes, which need the scanner's calibration to "
                       "become points: give --calibration FILE.yaml"),
            std::string::npos)
      << r.err;
  // register still reads meshes and point files as they are.
  r = run_tool("register", (dir_ / "m.ply").string() + " " + view(0) + " --json --max-distance 0.005", dir_);
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace
}  // namespace sfc::mesh_cli::testing

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--write-views") {
    using namespace sfc::mesh_cli::testing;
    write_views(argv[2], Ellipsoid{}, ring_of_views(), kPixel, kSigma);
    return 0;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
