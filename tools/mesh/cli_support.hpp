// Shared pieces of the geometry tools: loading organized grids from whatever range scan the user
// points at, terminal progress, pose files and error reporting, so each tool's main stays a page.
//
// Range scans are recognized by their content, not their name (see RangeFormat), so sfc mesh,
// sfc register and sfc integrate take the same inputs:
//
//   auto grids = sfc::mesh_cli::load_grids("bun000.ply", {});        // one grid, line of sight +z
//   auto scan = sfc::mesh_cli::load_grids("out/sedan", {});          // every pass, world frame
//   auto image = sfc::mesh_cli::load_grids("pass.png", {.calibration = "calibration.yaml"});
#pragma once

#include "sfc/geometry/organized_grid.hpp"
#include "sfc/geometry/organized_meshing.hpp"
#include "sfc/geometry/triangle_mesh.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sfc::mesh_cli {

// The range scans the tools read. The readers behind them: sfc::range (scan directories, organized
// PLY, 16-bit images) and sfc::geometry (organized PCD).
enum class RangeFormat {
  scan_directory,  // a directory with scan.yaml (sfc scan, scan-recorder), or that scan.yaml
  ply_range_grid,  // PLY with an `element range_grid` (Stanford/Cyberware scans, PCL organized PLY)
  organized_pcd,   // PCD with HEIGHT > 1
  range_image,     // 16-bit PGM (P5) or PNG range codes; needs a calibration file
};
const char* to_string(RangeFormat format);

// The list every refusal names: what the tools accept, in words.
extern const char* const kAcceptedRangeFormats;

// From the content: a directory's scan.yaml, a file's first bytes (the `ply` line and its header's
// elements, a PCD header and its HEIGHT, the PGM/PNG magic, a scan index's `sfc_scan:` key).
// nullopt when it is none of them (or does not exist).
std::optional<RangeFormat> detect_range_format(const std::filesystem::path& input);

struct LoadOptions {
  std::filesystem::path calibration;  // calibration YAML for 16-bit PGM/PNG range images
};

struct NamedGrid {
  std::string name;     // "pass-00" of a scan directory, or the file stem
  std::string source;   // format and viewpoint, for the tools' summaries
  geometry::OrganizedGrid grid;
  std::vector<int> truth_labels;  // per pixel, from simulated scans; empty otherwise
};

// Every grid of a range scan: a scan directory's passes (in the world frame, from their poses), or
// the one grid of a file. Throws std::runtime_error (or the readers' InputError/GeometryIoError)
// naming the path, what was found and kAcceptedRangeFormats.
std::vector<NamedGrid> load_grids(const std::filesystem::path& input, const LoadOptions& options = {});

// A mesh (PLY) or a point file as a mesh without triangles.
geometry::TriangleMesh load_mesh_or_points(const std::filesystem::path& input);

// What registration reads: a range scan (any RangeFormat) becomes its organized mesh, every grid
// meshed with `meshing` and concatenated, so ICP gets normals that face the sensor; anything
// else is read by load_mesh_or_points (a mesh, or points whose normals ICP estimates).
geometry::TriangleMesh load_surface(const std::filesystem::path& input, const LoadOptions& options,
                                    const geometry::OrganizedMeshOptions& meshing = {});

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
