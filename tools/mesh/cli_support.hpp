// Shared pieces of the geometry tools: loading organized grids from whatever the user points at,
// terminal progress, pose files and error reporting, so each tool's main stays a page.
#pragma once

#include "sfc/geometry/organized_grid.hpp"
#include "sfc/geometry/triangle_mesh.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sfc::mesh_cli {

struct NamedGrid {
  std::string name;  // "scan/pass_0" or the file stem
  geometry::OrganizedGrid grid;
  std::vector<int> truth_labels;  // per pixel, from simulated scans; empty otherwise
};

// A scan directory (every pass, in the world frame) or an organized PCD file. Throws
// std::runtime_error naming the path and what is accepted.
std::vector<NamedGrid> load_grids(const std::filesystem::path& input);

// A mesh (PLY) or a point file as a mesh without triangles.
geometry::TriangleMesh load_mesh_or_points(const std::filesystem::path& input);

// Writes PLY (binary unless ascii) or OBJ, by extension.
void save_mesh(const std::filesystem::path& output, const geometry::TriangleMesh& mesh, bool ascii);

// Stanford 3D Scanning Repository .conf: lines "bmesh SCAN tx ty tz qx qy qz qw" map a point p of
// SCAN to R(q)^T p + t. Other lines (camera, mesh) are ignored. Keys are SCAN as written.
std::map<std::string, Eigen::Matrix4d> read_conf_poses(const std::filesystem::path& file);

// Progress on stderr when it is a terminal: "\r<what> [3/11]"; silent in pipes and logs.
class Progress {
 public:
  explicit Progress(std::string what);
  ~Progress();
  void update(std::size_t done, std::size_t total);
  void step(const std::string& stage);

 private:
  std::string what_;
  bool tty_;
  bool dirty_ = false;
};

// Runs body and turns exceptions into "sfc-TOOL: error: MESSAGE" with exit code 1.
int run_tool(const char* tool, int (*body)(int, char**), int argc, char** argv);

}  // namespace sfc::mesh_cli
