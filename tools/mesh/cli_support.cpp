#include "cli_support.hpp"

#include "sfc/geometry/mesh_io.hpp"
#include "sfc/geometry/organized_io.hpp"
#include "sfc/geometry/point_io.hpp"

#ifdef SFC_MESH_HAVE_RANGE
#include "sfc/range/organized_points.hpp"
#include "sfc/range/scan_format.hpp"
#endif

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace sfc::mesh_cli {

namespace fs = std::filesystem;

std::vector<NamedGrid> load_grids(const fs::path& input) {
  if (fs::is_directory(input)) {
#ifdef SFC_MESH_HAVE_RANGE
    const range::Scan scan = range::read_scan(input);
    std::vector<NamedGrid> out;
    for (const auto& pass : scan.passes) {
      const range::OrganizedPoints pts =
          range::to_points(pass.range, scan.calibration.calibration, range::ProfilePoses::per_profile(pass.poses));
      NamedGrid g{pass.name, geometry::OrganizedGrid(static_cast<int>(pts.width), static_cast<int>(pts.height)), {}};
      g.grid.points = pts.points;
      g.grid.valid = pts.valid;
      g.grid.sensor_origins = pts.origins;
      for (std::size_t i = 0; i < g.grid.size(); ++i)
        if (!g.grid.valid[i]) g.grid.points[i] = Eigen::Vector3f::Zero();
      if (pass.part_ids.size() == g.grid.size()) g.truth_labels.assign(pass.part_ids.begin(), pass.part_ids.end());
      out.push_back(std::move(g));
    }
    if (out.empty()) throw std::runtime_error(input.string() + ": the scan has no passes");
    return out;
#else
    throw std::runtime_error(input.string() + ": scan directories need sfc::range, which this build lacks; "
                             "give an organized PCD file instead");
#endif
  }
  if (!fs::exists(input)) throw std::runtime_error(input.string() + ": no such file or directory");
  return {NamedGrid{input.stem().string(), geometry::read_organized_grid(input), {}}};
}

geometry::TriangleMesh load_mesh_or_points(const fs::path& input) {
  std::ifstream in(input, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 3);
  if (std::string(magic, 3) == "ply") return geometry::read_mesh(input);
  geometry::TriangleMesh m;
  const geometry::PointCloud c = geometry::read_points(input);
  m.vertices = c.positions;
  m.normals = c.normals;
  m.vertex_labels = c.labels;
  return m;
}

void save_mesh(const fs::path& output, const geometry::TriangleMesh& mesh, bool ascii) {
  std::string ext = output.extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".obj") geometry::write_obj(output, mesh);
  else geometry::write_ply(output, mesh, !ascii);
}

std::map<std::string, Eigen::Matrix4d> read_conf_poses(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the pose file");
  std::map<std::string, Eigen::Matrix4d> poses;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    std::istringstream ls(line);
    std::string key, name;
    ls >> key;
    if (key != "bmesh") continue;
    double tx, ty, tz, qx, qy, qz, qw;
    if (!(ls >> name >> tx >> ty >> tz >> qx >> qy >> qz >> qw))
      throw std::runtime_error(file.string() + ": line " + std::to_string(line_no) +
                               ": expected 'bmesh SCAN tx ty tz qx qy qz qw'");
    const Eigen::Quaterniond q(qw, qx, qy, qz);
    if (std::abs(q.norm() - 1.0) > 1e-3)
      throw std::runtime_error(file.string() + ": line " + std::to_string(line_no) + ": quaternion norm " +
                               std::to_string(q.norm()) + ". Violated constraint: |q| = 1 (within 1e-3)");
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix().transpose();
    m.topRightCorner<3, 1>() = Eigen::Vector3d(tx, ty, tz);
    poses[name] = m;
  }
  return poses;
}

Progress::Progress(std::string what) : what_(std::move(what)), tty_(::isatty(STDERR_FILENO) == 1) {}
Progress::~Progress() {
  if (tty_ && dirty_) std::fprintf(stderr, "\n");
}
void Progress::update(std::size_t done, std::size_t total) {
  if (!tty_) return;
  std::fprintf(stderr, "\r%s [%zu/%zu]", what_.c_str(), done, total);
  std::fflush(stderr);
  dirty_ = true;
}
void Progress::step(const std::string& stage) {
  if (!tty_) return;
  std::fprintf(stderr, "\r%s: %-40s", what_.c_str(), stage.c_str());
  std::fflush(stderr);
  dirty_ = true;
}

int run_tool(const char* tool, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
    return 1;
  }
}

}  // namespace sfc::mesh_cli
