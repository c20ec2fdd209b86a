// sfc-integrate INPUT... [--poses FILE] -o MESH.ply: fuse registered passes into one mesh by
// volumetric integration along the sensor rays. Inputs are range scans (cli_support's load_grids):
// scan directories contribute every pass (already in the world frame); single scans (organized
// PLY or PCD, calibrated images) are placed by --poses (Stanford .conf bmesh lines) when given.
#include "cli_support.hpp"

#include "sfc/geometry/volumetric_integration.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Integrate registered passes into one mesh (sfc integrate)"};
  app.set_version_flag("--version", "sfc-integrate " SFC_VERSION);
  std::vector<std::string> inputs;
  std::string poses_path, output;
  bool ascii = false;
  sfc::geometry::IntegrationOptions o;
  sfc::mesh_cli::LoadOptions load;
  app.add_option("INPUT", inputs, "range scans: scan directories, organized PLY (range_grid) or PCD, 16-bit PGM/PNG")->required();
  app.add_option("--calibration", load.calibration, "calibration YAML of 16-bit PGM/PNG range images");
  app.add_option("--poses", poses_path, "Stanford .conf: 'bmesh SCAN tx ty tz qx qy qz qw', p -> R(q)^T p + t");
  app.add_option("-o,--output", output, "output mesh (.ply or .obj)")->required();
  app.add_option("--voxel", o.voxel_size, "voxel size in scan units (about the pixel spacing)");
  app.add_option("--truncation", o.truncation, "signed-distance truncation (0: three voxels)");
  app.add_option("--min-weight", o.min_weight, "observations a voxel needs");
  app.add_flag("--ascii", ascii, "ascii PLY");
  CLI11_PARSE(app, argc, argv);

  std::map<std::string, Eigen::Matrix4d> conf;
  if (!poses_path.empty()) conf = sfc::mesh_cli::read_conf_poses(poses_path);
  const auto t0 = std::chrono::steady_clock::now();
  sfc::geometry::TsdfVolume volume(o);
  std::size_t passes = 0;
  {
    sfc::mesh_cli::Progress progress("integrating");
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const std::filesystem::path in(inputs[i]);
      for (const auto& g : sfc::mesh_cli::load_grids(in, load)) {
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        if (!conf.empty()) {
          auto it = conf.find(in.filename().string());
          if (it == conf.end()) it = conf.find(in.stem().string());
          if (it == conf.end())
            throw std::runtime_error(poses_path + ": no 'bmesh " + in.filename().string() + " ...' line for input " +
                                     inputs[i]);
          pose = it->second;
        }
        volume.integrate(g.grid, pose);
        ++passes;
      }
      progress.update(i + 1, inputs.size());
    }
    progress.step("extracting the surface");
  }
  const auto mesh = volume.extract_mesh();
  sfc::mesh_cli::save_mesh(output, mesh, ascii);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << passes << " passes, " << volume.rays_integrated() << " rays, " << volume.block_count() << " blocks -> "
            << mesh.vertex_count() << " vertices, " << mesh.triangle_count() << " triangles in " << seconds << " s -> "
            << output << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sfc::mesh_cli::run_tool("sfc-integrate", run, argc, argv); }
