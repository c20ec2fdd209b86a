// sfc-mesh INPUT -o MESH.ply: triangulate an organized range scan (a scan directory's pass, an
// organized PLY or PCD, a calibrated 16-bit image; cli_support's load_grids) with depth-jump and
// grazing-angle rejection, with vertex normals.
#include "cli_support.hpp"

#include "sfc/geometry/organized_meshing.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Triangulate an organized range scan into a mesh (sfc mesh)"};
  app.set_version_flag("--version", "sfc-mesh " SFC_VERSION);
  std::string input, output;
  int pass = 0;
  bool ascii = false;
  sfc::mesh_cli::LoadOptions load;
  sfc::geometry::OrganizedMeshOptions o;
  app.add_option("INPUT", input, "range scan: scan directory, organized PLY (range_grid) or PCD, 16-bit PGM/PNG")->required();
  app.add_option("-o,--output", output, "output mesh (.ply or .obj)")->required();
  app.add_option("--pass", pass, "pass index of a multi-pass scan")->check(CLI::NonNegativeNumber);
  app.add_option("--calibration", load.calibration, "calibration YAML of a 16-bit PGM/PNG range image");
  app.add_option("--max-edge", o.max_edge_length, "longest edge kept, in scan units (0: no limit)");
  app.add_option("--edge-ray-angle", o.min_edge_ray_angle_deg, "edges closer than this to the ray are depth jumps (deg)");
  app.add_option("--max-view-angle", o.max_view_angle_deg, "triangles seen more obliquely are dropped (deg)");
  app.add_flag("--ascii", ascii, "ascii PLY");
  CLI11_PARSE(app, argc, argv);

  const auto grids = sfc::mesh_cli::load_grids(input, load);
  if (pass >= static_cast<int>(grids.size()))
    throw std::runtime_error("--pass " + std::to_string(pass) + ": the input has " + std::to_string(grids.size()) +
                             " passes; valid: 0.." + std::to_string(grids.size() - 1));
  const auto& g = grids[pass];
  const auto mesh = sfc::geometry::mesh_organized_grid(g.grid, o);
  sfc::mesh_cli::save_mesh(output, mesh, ascii);
  std::cout << g.name << " (" << g.source << "): " << g.grid.width << "x" << g.grid.height << " grid, " << g.grid.valid_count()
            << " valid pixels -> " << mesh.vertex_count() << " vertices, " << mesh.triangle_count() << " triangles -> "
            << output << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sfc::mesh_cli::run_tool("sfc-mesh", run, argc, argv); }
