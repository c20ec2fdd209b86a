#include "cli_support.hpp"

#include "sfc/geometry/mesh_io.hpp"
#include "sfc/geometry/organized_io.hpp"
#include "sfc/geometry/point_io.hpp"

#ifdef SFC_MESH_HAVE_RANGE
#include "sfc/range/image_files.hpp"
#include "sfc/range/organized_points.hpp"
#include "sfc/range/ply_range_grid.hpp"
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

const char* to_string(RangeFormat format) {
  switch (format) {
    case RangeFormat::scan_directory: return "scan directory";
    case RangeFormat::ply_range_grid: return "organized PLY (range_grid)";
    case RangeFormat::organized_pcd: return "organized PCD";
    case RangeFormat::range_image: return "16-bit range image";
  }
  return "?";
}

const char* const kAcceptedRangeFormats =
    "accepted: a scan directory (with scan.yaml) or its scan.yaml; an organized PLY (an 'element range_grid', as "
    "the Stanford repository's scans and PCL write them); an organized PCD (HEIGHT > 1); a 16-bit PGM (P5) or PNG "
    "range image with --calibration FILE.yaml";

namespace {

std::string file_head(const fs::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(bytes));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return head;
}

bool is_scan_index(const std::string& head) {
  std::istringstream lines(head);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("sfc_scan:", 0) == 0) return true;
  return false;
}

// What a file that is not a range scan looks like, for the refusal.
std::string what_it_is(const fs::path& input) {
  if (fs::is_directory(input)) return "a directory without scan.yaml";
  const std::string head = file_head(input, 4096);
  if (head.rfind("ply", 0) == 0)
    return "a PLY without an 'element range_grid' (a mesh or a point cloud: no grid to triangulate)";
  if (geometry::is_pcd_file(input)) return "an unorganized PCD (HEIGHT 1: no grid to triangulate)";
  if (head.empty()) return "an empty file";
  return "not a format the range readers know";
}

[[noreturn]] void refuse(const fs::path& input, const std::string& what) {
  throw std::runtime_error(input.string() + ": " + what + "; " + kAcceptedRangeFormats);
}

// Invalid pixels carry NaN from the range readers; the grid's convention is "meaningless", and
// zero keeps bounding boxes and sums of careless consumers finite.
void zero_invalid(geometry::OrganizedGrid& grid) {
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (!grid.valid[i]) grid.points[i] = Eigen::Vector3f::Zero();
}

#ifdef SFC_MESH_HAVE_RANGE
// A calibrated image or a pass: points with one laser origin per profile (the grid's per-row origins).
geometry::OrganizedGrid grid_from_image(const range::RangeImage& image, const range::Calibration& calibration,
                                        const range::ProfilePoses& poses) {
  geometry::OrganizedGrid g(static_cast<int>(image.width()), static_cast<int>(image.profiles()));
  range::to_points(image, calibration, poses, g.points, g.valid, g.sensor_origins);
  zero_invalid(g);
  return g;
}

NamedGrid grid_from_ply(const fs::path& input) {
  range::RangeGridScan scan = range::read_ply_range_grid(input);
  range::OrganizedPoints& pts = scan.points;
  NamedGrid g{input.stem().string(), std::string(to_string(RangeFormat::ply_range_grid)) + ", " + range::describe(scan),
              geometry::OrganizedGrid(static_cast<int>(pts.width), static_cast<int>(pts.height)), {}};
  g.grid.points = std::move(pts.points);
  g.grid.valid = std::move(pts.valid);
  g.grid.sensor_origins = {scan.sensor_origin};  // the reader gives every pixel this one
  zero_invalid(g.grid);
  return g;
}
#endif

}  // namespace

std::optional<RangeFormat> detect_range_format(const fs::path& input) {
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    if (fs::is_regular_file(input / "scan.yaml", ec)) return RangeFormat::scan_directory;
    return std::nullopt;
  }
  if (!fs::is_regular_file(input, ec)) return std::nullopt;
  const std::string head = file_head(input, 4096);
#ifdef SFC_MESH_HAVE_RANGE
  if (head.rfind("ply", 0) == 0) return range::is_ply_range_grid(input) ? std::optional(RangeFormat::ply_range_grid) : std::nullopt;
#endif
  if (geometry::is_organized_pcd_file(input)) return RangeFormat::organized_pcd;
  if (head.rfind("P5", 0) == 0 || head.rfind("\x89PNG\r\n\x1a\n", 0) == 0) return RangeFormat::range_image;
  if (is_scan_index(head)) return RangeFormat::scan_directory;
  return std::nullopt;
}

std::vector<NamedGrid> load_grids(const fs::path& input, const LoadOptions& options) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw std::runtime_error(input.string() + ": no such file or directory");
  const auto format = detect_range_format(input);
  if (!format) refuse(input, what_it_is(input));
  if (*format == RangeFormat::organized_pcd) {
    const std::string source = std::string(to_string(*format)) + ", its VIEWPOINT as the sensor origin";
    return {NamedGrid{input.stem().string(), source, geometry::read_organized_grid(input), {}}};
  }
#ifdef SFC_MESH_HAVE_RANGE
  switch (*format) {
    case RangeFormat::scan_directory: {
      fs::path dir = input;
      if (!fs::is_directory(input)) {
        if (input.filename() != "scan.yaml")
          refuse(input, "a scan index, but a scan directory's index must be named scan.yaml");
        dir = input.parent_path().empty() ? fs::path(".") : input.parent_path();
      }
      const range::Scan scan = range::read_scan(dir);
      std::vector<NamedGrid> out;
      for (const auto& pass : scan.passes) {
        NamedGrid g{pass.name, "scan directory pass, laser origin per profile",
                    grid_from_image(pass.range, scan.calibration.calibration, range::ProfilePoses::per_profile(pass.poses)),
                    {}};
        if (pass.part_ids.size() == g.grid.size()) g.truth_labels.assign(pass.part_ids.begin(), pass.part_ids.end());
        out.push_back(std::move(g));
      }
      if (out.empty()) throw std::runtime_error(dir.string() + ": the scan has no passes");
      return out;
    }
    case RangeFormat::ply_range_grid: return {grid_from_ply(input)};
    case RangeFormat::range_image: {
      if (options.calibration.empty())
        throw std::runtime_error(input.string() + ": a 16-bit range image holds range codes, which need the "
                                 "scanner's calibration to become points: give --calibration FILE.yaml");
      const range::CalibratedImage image = range::read_calibrated_image(input, options.calibration);
      const std::string source = std::string(to_string(*format)) + ", calibrated by " + options.calibration.string() +
                                 (image.calibration.motion ? ", constant motion" : ", standing still");
      return {NamedGrid{input.stem().string(), source,
                        grid_from_image(image.image, image.calibration.calibration, image.poses), {}}};
    }
    case RangeFormat::organized_pcd: break;
  }
  refuse(input, "unexpected format");
#else
  refuse(input, std::string("a ") + to_string(*format) + ", which needs sfc::range, and this build lacks it (it reads "
                                                         "organized PCD only)");
#endif
}

geometry::TriangleMesh load_surface(const fs::path& input, const LoadOptions& options,
                                    const geometry::OrganizedMeshOptions& meshing) {
  if (!detect_range_format(input)) return load_mesh_or_points(input);
  geometry::TriangleMesh all;
  geometry::OrganizedMesher mesher(meshing);
  for (const auto& g : load_grids(input, options)) {
    const geometry::TriangleMesh& m = mesher.mesh(g.grid);
    const int base = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
    all.normals.insert(all.normals.end(), m.normals.begin(), m.normals.end());
    for (auto t : m.triangles) {
      for (auto& v : t) v += base;
      all.triangles.push_back(t);
    }
  }
  return all;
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
