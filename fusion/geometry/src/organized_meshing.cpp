#include "sfc/geometry/organized_meshing.hpp"

#include "sfc/geometry/normals.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sfc::geometry {

std::string OrganizedMeshOptions::check() const {
  if (!(max_edge_length >= 0.f))
    return "max_edge_length = " + std::to_string(max_edge_length) + ". Violated constraint: max_edge_length >= 0";
  if (!(min_edge_ray_angle_deg >= 0.f && min_edge_ray_angle_deg < 90.f))
    return "min_edge_ray_angle_deg = " + std::to_string(min_edge_ray_angle_deg) +
           ". Violated constraint: 0 <= min_edge_ray_angle_deg < 90";
  if (!(max_view_angle_deg > 0.f && max_view_angle_deg <= 90.f))
    return "max_view_angle_deg = " + std::to_string(max_view_angle_deg) + ". Violated constraint: 0 < max_view_angle_deg <= 90";
  return {};
}

namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.f;

struct EdgeTest {
  float max_length_sq;       // +inf when off
  float sin_min_ray_angle;   // 0 when off
  float cos_max_view_angle;  // -1 when off

  // An edge whose direction is nearly parallel to the ray is a depth jump between two surfaces.
  bool ok(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& origin_a) const {
    const Eigen::Vector3f e = b - a;
    const float len_sq = e.squaredNorm();
    if (len_sq > max_length_sq) return false;
    if (sin_min_ray_angle > 0.f) {
      const Eigen::Vector3f ray = a - origin_a;
      const float cross = ray.cross(e).squaredNorm();
      const float norms = ray.squaredNorm() * len_sq;
      if (cross < sin_min_ray_angle * sin_min_ray_angle * norms) return false;
    }
    return true;
  }
};

}  // namespace

TriangleMesh mesh_organized_grid(const OrganizedGrid& grid, const OrganizedMeshOptions& options,
                                 std::vector<int>* vertex_of_pixel) {
  if (const std::string e = grid.check(); !e.empty()) throw std::invalid_argument("mesh_organized_grid: " + e);
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("mesh_organized_grid: " + e);

  EdgeTest test{options.max_edge_length > 0.f ? options.max_edge_length * options.max_edge_length
                                               : std::numeric_limits<float>::infinity(),
                options.min_edge_ray_angle_deg > 0.f ? std::sin(options.min_edge_ray_angle_deg * kDegToRad) : 0.f,
                options.max_view_angle_deg < 90.f ? std::cos(options.max_view_angle_deg * kDegToRad) : -1.f};

  TriangleMesh mesh;
  std::vector<int> vmap(grid.size(), -1);
  mesh.vertices.reserve(grid.valid_count());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!grid.valid[i]) continue;
    vmap[i] = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(grid.points[i]);
  }

  const int w = grid.width, h = grid.height;
  // Edge flags between horizontal (right), vertical (down) and both diagonal neighbours, tested
  // once per edge and shared by the two cells on either side.
  std::vector<std::uint8_t> right_ok(grid.size(), 0), down_ok(grid.size(), 0);
  const auto edge_ok = [&](std::size_t a, std::size_t b, int col, int row) {
    return grid.valid[a] && grid.valid[b] && test.ok(grid.points[a], grid.points[b], grid.origin(col, row));
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i = grid.index(c, r);
      if (c + 1 < w) right_ok[i] = edge_ok(i, i + 1, c, r);
      if (r + 1 < h) down_ok[i] = edge_ok(i, i + w, c, r);
    }

  mesh.triangles.reserve(2 * grid.valid_count());
  const auto emit = [&](std::size_t a, std::size_t b, std::size_t c, int col, int row) {
    const Eigen::Vector3f& pa = grid.points[a];
    const Eigen::Vector3f& pb = grid.points[b];
    const Eigen::Vector3f& pc = grid.points[c];
    const Eigen::Vector3f n = (pb - pa).cross(pc - pa);
    const float n_len = n.norm();
    if (n_len <= 0.f) return;
    const Eigen::Vector3f to_sensor = grid.origin(col, row) - (pa + pb + pc) / 3.f;
    const float d = n.dot(to_sensor);
    const float cos_view = std::abs(d) / (n_len * to_sensor.norm());
    if (cos_view < test.cos_max_view_angle) return;
    if (d >= 0.f) mesh.triangles.push_back({vmap[a], vmap[b], vmap[c]});
    else mesh.triangles.push_back({vmap[a], vmap[c], vmap[b]});
  };

  for (int r = 0; r + 1 < h; ++r) {
    for (int c = 0; c + 1 < w; ++c) {
      const std::size_t i00 = grid.index(c, r), i10 = i00 + 1, i01 = i00 + w, i11 = i01 + 1;
      const bool v00 = grid.valid[i00], v10 = grid.valid[i10], v01 = grid.valid[i01], v11 = grid.valid[i11];
      const int nvalid = v00 + v10 + v01 + v11;
      if (nvalid < 3) continue;
      const bool top = right_ok[i00], bottom = right_ok[i01], left = down_ok[i00], right = down_ok[i10];
      if (nvalid == 4) {
        const float d_main = (grid.points[i00] - grid.points[i11]).squaredNorm();
        const float d_anti = (grid.points[i10] - grid.points[i01]).squaredNorm();
        const bool main_ok = edge_ok(i00, i11, c, r);
        const bool anti_ok = edge_ok(i10, i01, c + 1, r);
        // Prefer the shorter diagonal; fall back to the other when only it passes, so a cell
        // that has one bad corner still yields the good triangle.
        bool use_main = d_main <= d_anti;
        if (use_main && !main_ok && anti_ok) use_main = false;
        if (!use_main && !anti_ok && main_ok) use_main = true;
        if (use_main) {
          if (main_ok && top && right) emit(i00, i10, i11, c, r);
          if (main_ok && left && bottom) emit(i00, i11, i01, c, r);
        } else {
          if (anti_ok && top && left) emit(i00, i10, i01, c, r);
          if (anti_ok && right && bottom) emit(i10, i11, i01, c, r);
        }
      } else if (!v00) {
        if (right && bottom && edge_ok(i10, i01, c + 1, r)) emit(i10, i11, i01, c, r);
      } else if (!v10) {
        if (left && bottom && edge_ok(i00, i11, c, r)) emit(i00, i11, i01, c, r);
      } else if (!v01) {
        if (top && right && edge_ok(i00, i11, c, r)) emit(i00, i10, i11, c, r);
      } else {
        if (top && left && edge_ok(i10, i01, c + 1, r)) emit(i00, i10, i01, c, r);
      }
    }
  }

  compute_vertex_normals(mesh);
  // Isolated vertices: the best guess of the surface orientation is facing the sensor.
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const int v = vmap[grid.index(c, r)];
      if (v < 0 || mesh.normals[v] != Eigen::Vector3f::Zero()) continue;
      const Eigen::Vector3f to_sensor = grid.origin(c, r) - mesh.vertices[v];
      mesh.normals[v] = to_sensor.norm() > 0.f ? Eigen::Vector3f(to_sensor.normalized()) : Eigen::Vector3f::UnitZ();
    }

  if (!options.keep_isolated_vertices) {
    std::vector<std::uint8_t> used(mesh.vertices.size(), 0);
    for (const auto& t : mesh.triangles)
      for (int v : t) used[v] = 1;
    std::vector<int> remap(mesh.vertices.size(), -1);
    int next = 0;
    for (std::size_t v = 0; v < used.size(); ++v)
      if (used[v]) {
        remap[v] = next;
        mesh.vertices[next] = mesh.vertices[v];
        mesh.normals[next] = mesh.normals[v];
        ++next;
      }
    mesh.vertices.resize(next);
    mesh.normals.resize(next);
    for (auto& t : mesh.triangles)
      for (int& v : t) v = remap[v];
    for (auto& v : vmap)
      if (v >= 0) v = remap[v];
  }
  if (vertex_of_pixel) *vertex_of_pixel = std::move(vmap);
  return mesh;
}

}  // namespace sfc::geometry
