#include "sfc/geometry/organized_meshing.hpp"

#include "sfc/geometry/normals.hpp"

#include <algorithm>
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
  // The same test with the ray from a's origin to a and its squared length given (a pixel's right
  // and down edges share them).
  bool ok_from(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& ray, float ray_sq) const {
    const Eigen::Vector3f e = b - a;
    const float len_sq = e.squaredNorm();
    if (len_sq > max_length_sq) return false;
    if (sin_min_ray_angle > 0.f) {
      const float cross = ray.cross(e).squaredNorm();
      const float norms = ray_sq * len_sq;
      if (cross < sin_min_ray_angle * sin_min_ray_angle * norms) return false;
    }
    return true;
  }
};

}  // namespace

OrganizedMesher::OrganizedMesher(const OrganizedMeshOptions& options) : options_(options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("mesh_organized_grid: " + e);
}

OrganizedMesher::Counts OrganizedMesher::triangulate(const OrganizedGrid& grid) {
  if (const std::string e = grid.check(); !e.empty()) throw std::invalid_argument("mesh_organized_grid: " + e);
  const OrganizedMeshOptions& options = options_;
  const EdgeTest test{options.max_edge_length > 0.f ? options.max_edge_length * options.max_edge_length
                                                     : std::numeric_limits<float>::infinity(),
                      options.min_edge_ray_angle_deg > 0.f ? std::sin(options.min_edge_ray_angle_deg * kDegToRad) : 0.f,
                      options.max_view_angle_deg < 90.f ? std::cos(options.max_view_angle_deg * kDegToRad) : -1.f};
  grid_ = &grid;
  const int w = grid.width, h = grid.height;
  const std::size_t size = grid.size();
  const Eigen::Vector3f* points = grid.points.data();
  const std::uint8_t* valid = grid.valid.data();

  // Edge flags between horizontal (right) and vertical (down) neighbours, tested once per edge and
  // shared by the two cells on either side.
  right_ok_.assign(size, 0), down_ok_.assign(size, 0);
  std::size_t valid_count = 0;
  const auto edge_ok = [&](std::size_t a, std::size_t b, int col, int row) {
    return valid[a] && valid[b] && test.ok(points[a], points[b], grid.origin(col, row));
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i = grid.index(c, r);
      if (!valid[i]) continue;
      ++valid_count;
      const Eigen::Vector3f ray = points[i] - grid.origin(c, r);
      const float ray_sq = ray.squaredNorm();
      if (c + 1 < w) right_ok_[i] = valid[i + 1] && test.ok_from(points[i], points[i + 1], ray, ray_sq);
      if (r + 1 < h) down_ok_[i] = valid[i + w] && test.ok_from(points[i], points[i + w], ray, ray_sq);
    }

  // Triangles as pixel indices (vertex indices once the vertices are known, in write()). Each
  // triangle adds its normal (b - a) x (c - a), as compute_vertex_normals does, to its pixels, and
  // marks them used (vmap_ 0).
  triangles_.clear();
  triangles_.reserve(2 * valid_count);
  pixel_normals_.assign(size, Eigen::Vector3f::Zero());
  vmap_.assign(size, -1);
  const float cos_sq_margin = test.cos_max_view_angle > 0.f
                                  ? test.cos_max_view_angle * test.cos_max_view_angle * (1.f + 1e-5f)
                                  : -std::numeric_limits<float>::infinity();  // never rejects: always the exact form
  const auto emit = [&](std::size_t a, std::size_t b, std::size_t c, int col, int row) {
    const Eigen::Vector3f& pa = points[a];
    const Eigen::Vector3f& pb = points[b];
    const Eigen::Vector3f& pc = points[c];
    const Eigen::Vector3f n = (pb - pa).cross(pc - pa);
    const float n_sq = n.squaredNorm();
    if (n_sq <= 0.f) return;  // sqrt(n_sq) <= 0
    const Eigen::Vector3f to_sensor = grid.origin(col, row) - (pa + pb + pc) / 3.f;
    const float d = n.dot(to_sensor);
    const float to_sensor_sq = to_sensor.squaredNorm();
    // Grazing test |d| / (|n| |to_sensor|) < cos: decided without roots or division when d^2 clears
    // cos^2 |n|^2 |to_sensor|^2 by far more than the rounding of either form (a relative 1e-5
    // against a few 1e-7), so the outcome is the exact form's; the others take the exact form.
    if (!(d * d > cos_sq_margin * n_sq * to_sensor_sq)) {
      const float cos_view = std::abs(d) / (std::sqrt(n_sq) * std::sqrt(to_sensor_sq));
      if (cos_view < test.cos_max_view_angle) return;
    }
    const Eigen::Vector3f oriented = d >= 0.f ? n : Eigen::Vector3f((pc - pa).cross(pb - pa));
    if (d >= 0.f) triangles_.push_back({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
    else triangles_.push_back({static_cast<int>(a), static_cast<int>(c), static_cast<int>(b)});
    for (std::size_t p : {a, b, c}) {
      pixel_normals_[p] += oriented;
      vmap_[p] = 0;
    }
  };

  for (int r = 0; r + 1 < h; ++r) {
    for (int c = 0; c + 1 < w; ++c) {
      const std::size_t i00 = grid.index(c, r), i10 = i00 + 1, i01 = i00 + w, i11 = i01 + 1;
      const bool v00 = valid[i00], v10 = valid[i10], v01 = valid[i01], v11 = valid[i11];
      const int nvalid = v00 + v10 + v01 + v11;
      if (nvalid < 3) continue;
      const bool top = right_ok_[i00], bottom = right_ok_[i01], left = down_ok_[i00], right = down_ok_[i10];
      if (nvalid == 4) {
        // Prefer the shorter diagonal; fall back to the other when only it passes, so a cell
        // that has one bad corner still yields the good triangle. The other diagonal is tested
        // only when the preferred one fails.
        const float d_main = (points[i00] - points[i11]).squaredNorm();
        const float d_anti = (points[i10] - points[i01]).squaredNorm();
        bool use_main = d_main <= d_anti;
        bool diagonal_ok = edge_ok(use_main ? i00 : i10, use_main ? i11 : i01, use_main ? c : c + 1, r);
        if (!diagonal_ok && edge_ok(use_main ? i10 : i00, use_main ? i01 : i11, use_main ? c + 1 : c, r))
          use_main = !use_main, diagonal_ok = true;
        if (!diagonal_ok) continue;
        if (use_main) {
          if (top && right) emit(i00, i10, i11, c, r);
          if (left && bottom) emit(i00, i11, i01, c, r);
        } else {
          if (top && left) emit(i00, i10, i01, c, r);
          if (right && bottom) emit(i10, i11, i01, c, r);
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

  // Vertices in pixel order: every valid pixel, or only those a triangle uses.
  if (options.keep_isolated_vertices)
    for (std::size_t i = 0; i < size; ++i)
      if (valid[i]) vmap_[i] = 0;
  int next = 0;
  for (auto& v : vmap_)
    if (v == 0) v = next++;
  return {static_cast<std::size_t>(next), triangles_.size()};
}

template <class Index>
void OrganizedMesher::write_arrays(float* xyz, float* normals, Index* indices, std::vector<int>* vertex_of_pixel) const {
  const OrganizedGrid& grid = *grid_;
  const int w = grid.width, h = grid.height;
  // Vertex normals: the summed triangle normals normalized, or towards the sensor where a vertex
  // has none (an isolated one): the best guess of the surface orientation.
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i = grid.index(c, r);
      const int v = vmap_[i];
      if (v < 0) continue;
      const Eigen::Vector3f& p = grid.points[i];
      Eigen::Vector3f n = pixel_normals_[i];
      const float len = n.norm();
      if (len > 0.f) n /= len;
      if (n == Eigen::Vector3f::Zero()) {
        const Eigen::Vector3f to_sensor = grid.origin(c, r) - p;
        n = to_sensor.norm() > 0.f ? Eigen::Vector3f(to_sensor.normalized()) : Eigen::Vector3f::UnitZ();
      }
      float* x = xyz + 3 * static_cast<std::size_t>(v);
      float* nv = normals + 3 * static_cast<std::size_t>(v);
      x[0] = p.x(), x[1] = p.y(), x[2] = p.z();
      nv[0] = n.x(), nv[1] = n.y(), nv[2] = n.z();
    }
  Index* out = indices;
  for (const auto& t : triangles_)
    for (int p : t) *out++ = static_cast<Index>(vmap_[p]);
  if (vertex_of_pixel) *vertex_of_pixel = vmap_;
}

void OrganizedMesher::write(std::span<float> xyz, std::span<float> normals, std::span<std::uint32_t> indices,
                            std::vector<int>* vertex_of_pixel) const {
  const std::size_t vertices = static_cast<std::size_t>(std::count_if(vmap_.begin(), vmap_.end(), [](int v) { return v >= 0; }));
  if (!grid_ || xyz.size() != 3 * vertices || normals.size() != 3 * vertices || indices.size() != 3 * triangles_.size())
    throw std::invalid_argument("OrganizedMesher::write: arrays of " + std::to_string(xyz.size()) + ", " +
                                std::to_string(normals.size()) + " and " + std::to_string(indices.size()) +
                                " elements; valid: 3 x the counts triangulate() returned (" + std::to_string(vertices) +
                                " vertices, " + std::to_string(triangles_.size()) + " triangles)");
  write_arrays(xyz.data(), normals.data(), indices.data(), vertex_of_pixel);
}

const TriangleMesh& OrganizedMesher::mesh(const OrganizedGrid& grid, std::vector<int>* vertex_of_pixel) {
  const Counts counts = triangulate(grid);
  mesh_.vertex_labels.clear(), mesh_.face_labels.clear();
  mesh_.vertices.resize(counts.vertices);
  mesh_.normals.resize(counts.vertices);
  mesh_.triangles.resize(counts.triangles);
  write_arrays(mesh_.vertices.data()->data(), mesh_.normals.data()->data(), mesh_.triangles.data()->data(),
               vertex_of_pixel);
  return mesh_;
}

TriangleMesh OrganizedMesher::take() { return std::move(mesh_); }

TriangleMesh mesh_organized_grid(const OrganizedGrid& grid, const OrganizedMeshOptions& options,
                                 std::vector<int>* vertex_of_pixel) {
  OrganizedMesher mesher(options);
  mesher.mesh(grid, vertex_of_pixel);
  return mesher.take();
}

}  // namespace sfc::geometry
