// sfc-register SOURCE TARGET [--init tx ty tz qx qy qz qw] [--json]: point-to-plane ICP of SOURCE
// onto TARGET. Either may be a range scan (any format load_grids reads: it is meshed first, so
// ICP gets normals facing the sensor), a mesh or a point file. The initial guess maps a source
// point p to R(q) p + t; the result is the 4x4 transform mapping SOURCE onto TARGET, with RMS and
// overlap.
#include "cli_support.hpp"

#include "sfc/geometry/icp.hpp"
#include "sfc/geometry/mesh_io.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Register SOURCE onto TARGET by point-to-plane ICP (sfc register)"};
  app.set_version_flag("--version", "sfc-register " SFC_VERSION);
  std::string source_path, target_path, aligned_path;
  std::vector<double> init;
  bool json = false;
  sfc::geometry::IcpOptions o;
  sfc::mesh_cli::LoadOptions load;
  app.add_option("SOURCE", source_path, "moving scan: a range scan (as sfc mesh reads), a PLY mesh, PLY/PCD/text points")->required();
  app.add_option("TARGET", target_path, "fixed scan")->required();
  app.add_option("--init", init, "initial guess tx ty tz qx qy qz qw: p -> R(q) p + t")->expected(7);
  app.add_option("--max-distance", o.max_correspondence_distance, "pairs farther apart are rejected (scan units)");
  app.add_option("--iterations", o.max_iterations, "iteration limit");
  app.add_option("--outlier-sigmas", o.outlier_sigmas, "robust residual cut, 0 to disable");
  app.add_option("--aligned", aligned_path, "write SOURCE transformed onto TARGET here (PLY)");
  app.add_option("--calibration", load.calibration, "calibration YAML of 16-bit PGM/PNG range images");
  app.add_flag("--json", json, "print the result as JSON");
  CLI11_PARSE(app, argc, argv);

  const auto source_mesh = sfc::mesh_cli::load_surface(source_path, load);
  const auto target_mesh = sfc::mesh_cli::load_surface(target_path, load);
  Eigen::Matrix4d initial = Eigen::Matrix4d::Identity();
  if (!init.empty()) {
    const Eigen::Quaterniond q(init[6], init[3], init[4], init[5]);
    if (std::abs(q.norm() - 1.0) > 1e-3)
      throw std::runtime_error("--init quaternion norm " + std::to_string(q.norm()) + ". Violated constraint: |q| = 1");
    initial.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
    initial.topRightCorner<3, 1>() = Eigen::Vector3d(init[0], init[1], init[2]);
  }
  const auto r = sfc::geometry::register_point_to_plane(source_mesh.to_point_cloud(), target_mesh.to_point_cloud(), initial, o);
  if (json) {
    nlohmann::json j;
    j["transform"] = nlohmann::json::array();
    for (int row = 0; row < 4; ++row)
      j["transform"].push_back({r.transform(row, 0), r.transform(row, 1), r.transform(row, 2), r.transform(row, 3)});
    j["rms"] = r.rms;
    j["overlap"] = r.overlap;
    j["iterations"] = r.iterations;
    j["converged"] = r.converged;
    j["message"] = r.message;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "transform (source -> target):\n" << r.transform << "\nrms " << r.rms << ", overlap " << r.overlap
              << ", " << r.iterations << " iterations, " << r.message << "\n";
  }
  if (!aligned_path.empty()) {
    auto aligned = source_mesh;
    const Eigen::Matrix3f R = r.transform.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = r.transform.topRightCorner<3, 1>().cast<float>();
    for (auto& p : aligned.vertices) p = R * p + t;
    for (auto& n : aligned.normals) n = R * n;
    sfc::geometry::write_ply(aligned_path, aligned);
  }
  return r.converged ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) { return sfc::mesh_cli::run_tool("sfc-register", run, argc, argv); }
