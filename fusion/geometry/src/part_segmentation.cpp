#include "sfc/geometry/part_segmentation.hpp"

#include "sfc/geometry/normals.hpp"
#include "sfc/geometry/vertex_adjacency.hpp"
#include "surface_pieces.hpp"
#include "watershed_core.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <bit>
#include <utility>

namespace sfc::geometry {

std::string PartSegmentationOptions::check() const {
  if (!(cell_size >= 0.f))
    return "cell_size = " + std::to_string(cell_size) + ". Violated constraint: cell_size >= 0 (0 = automatic)";
  if (cell_size == 0.f && !(cell_factor > 0.f))
    return "cell_factor = " + std::to_string(cell_factor) + ". Violated constraint: cell_factor > 0";
  if (!(piece_distance >= 0.f))
    return "piece_distance = " + std::to_string(piece_distance) + ". Violated constraint: piece_distance >= 0 (0 = one cell)";
  if (!(piece_angle_deg >= 0.f && piece_angle_deg < 90.f))
    return "piece_angle_deg = " + std::to_string(piece_angle_deg) + ". Violated constraint: 0 <= piece_angle_deg < 90";
  if (!(flat_curvature >= 0.f))
    return "flat_curvature = " + std::to_string(flat_curvature) + ". Violated constraint: flat_curvature >= 0 (0 = automatic)";
  if (!(noise_floor_per_cell >= 0.f))
    return "noise_floor_per_cell = " + std::to_string(noise_floor_per_cell) + ". Violated constraint: noise_floor_per_cell >= 0";
  if (auto e = curvature.check(); !e.empty()) return e;
  return watershed.check();
}

namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Median edge length over a sample of triangles (the first edge of every k-th one).
float median_edge_length(const MeshArrays& mesh) {
  const std::size_t m = mesh.triangles.size();
  if (m == 0) return 0.f;
  const std::size_t step = std::max<std::size_t>(1, m / 4096);
  std::vector<float> lengths;
  lengths.reserve(m / step + 1);
  for (std::size_t f = 0; f < m; f += step) {
    const auto& t = mesh.triangles[f];
    lengths.push_back((mesh.vertices[t[1]] - mesh.vertices[t[0]]).norm());
  }
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2];
}

// What is wrong with a mesh that is not consistent (the first problem).
std::string inconsistency(const MeshArrays& mesh) {
  const std::size_t n = mesh.vertices.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    return "the mesh has " + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) +
           " vertices; valid: none or one per vertex";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int v : mesh.triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= n)
        return "triangle " + std::to_string(t) + " names vertex " + std::to_string(v) + "; valid: 0 to " +
               std::to_string(static_cast<long long>(n) - 1);
  return "the mesh is inconsistent";
}

struct CellKey {
  std::int64_t cell;
  int component;
  bool operator==(const CellKey&) const = default;
};

// Cell ids in the order the cells are first seen, by (cell, component): open addressing with
// linear probing, which a scan's ~10^4 cells fill to at most half.
class CellTable {
 public:
  explicit CellTable(std::size_t expected) { rehash(std::bit_ceil(std::max<std::size_t>(64, 2 * expected))); }

  // The id of `key`, or `next` (and `inserted`) when it is new.
  int find_or_insert(const CellKey& key, int next, bool& inserted) {
    for (std::size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.id < 0) {
        s = {key, next};
        inserted = true;
        if (2 * ++count_ > slots_.size()) rehash(2 * slots_.size());
        return next;
      }
      if (s.key == key) {
        inserted = false;
        return s.id;
      }
    }
  }

 private:
  struct Slot {
    CellKey key{0, 0};
    int id = -1;
  };
  static std::size_t hash(const CellKey& k) noexcept {
    std::uint64_t h = static_cast<std::uint64_t>(k.cell) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(k.component);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot> old = std::exchange(slots_, std::vector<Slot>(capacity));
    mask_ = capacity - 1;
    for (const Slot& s : old)
      if (s.id >= 0) {
        std::size_t i = hash(s.key) & mask_;
        while (slots_[i].id >= 0) i = (i + 1) & mask_;
        slots_[i] = s;
      }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, count_ = 0;
};

}  // namespace

PartSegmentation segment_parts(const MeshArrays& mesh, const PartSegmentationOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("segment_parts: " + e);
  if (!mesh.is_consistent()) throw std::invalid_argument("segment_parts: " + inconsistency(mesh));
  const int n = static_cast<int>(mesh.vertices.size());
  PartSegmentation out;
  if (n == 0) return out;

  std::vector<Eigen::Vector3f> computed_normals;
  if (!mesh.has_normals()) {
    TriangleMesh copy;
    copy.vertices.assign(mesh.vertices.begin(), mesh.vertices.end());
    copy.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
    compute_vertex_normals(copy);
    computed_normals = std::move(copy.normals);
  }
  const std::span<const Eigen::Vector3f> normals = mesh.has_normals() ? mesh.normals : std::span<const Eigen::Vector3f>(computed_normals);

  // Connected components, when a cell must not join two of them.
  std::vector<int> component;
  if (!options.bridge_gaps) {
    component.resize(n);
    std::iota(component.begin(), component.end(), 0);
    for (const auto& t : mesh.triangles) {
      component[find_root(component, t[0])] = find_root(component, t[1]);
      component[find_root(component, t[1])] = find_root(component, t[2]);
    }
    for (int v = 0; v < n; ++v) component[v] = find_root(component, v);
  }

  const float cell = options.cell_size > 0.f ? options.cell_size : options.cell_factor * median_edge_length(mesh);
  out.cell_size = cell;
  const float inv_cell = cell > 0.f ? 1.f / cell : 0.f;

  // 1. Vertex clustering. Scans list their vertices row by row, so consecutive vertices usually
  // share a cell: remember the last one and skip the hash lookup.
  std::vector<int> cell_of(n);
  CellTable cells(static_cast<std::size_t>(n) / 16 + 16);
  TriangleMesh coarse;
  std::vector<int> members;
  CellKey last{0, -1};
  int last_cell = -1;
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3f& p = mesh.vertices[v];
    const auto q = [&](float x) { return static_cast<std::int64_t>(std::floor(x * inv_cell)) & 0x1FFFFF; };
    const CellKey key{q(p.x()) | (q(p.y()) << 21) | (q(p.z()) << 42), options.bridge_gaps ? 0 : component[v]};
    if (!(key == last)) {
      bool inserted = false;
      last_cell = cells.find_or_insert(key, static_cast<int>(coarse.vertices.size()), inserted);
      if (inserted) {
        coarse.vertices.push_back(Eigen::Vector3f::Zero());
        coarse.normals.push_back(Eigen::Vector3f::Zero());
        members.push_back(0);
      }
      last = key;
    }
    cell_of[v] = last_cell;
    coarse.vertices[last_cell] += p;
    coarse.normals[last_cell] += normals[v];
    ++members[last_cell];
  }
  const int m = static_cast<int>(coarse.vertices.size());
  out.coarse_vertices = m;
  for (int c = 0; c < m; ++c) {
    coarse.vertices[c] /= static_cast<float>(members[c]);
    const float len = coarse.normals[c].norm();
    if (len > 0.f) coarse.normals[c] /= len;
  }
  // Cell edges: every mesh edge between two cells. Neighbouring triangles share edges, so most
  // repeats are the edge just seen; VertexAdjacency drops the others.
  std::vector<std::array<int, 2>> edges;
  edges.reserve(mesh.triangles.size() / 2);
  std::array<int, 2> recent[2] = {{-1, -1}, {-1, -1}};
  const auto add_edge = [&](int a, int b) {
    if (a == b) return;
    const std::array<int, 2> e = a < b ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a};
    if (e == recent[0] || e == recent[1]) return;
    recent[1] = recent[0], recent[0] = e;
    edges.push_back(e);
  };
  for (const auto& t : mesh.triangles) {
    const int c0 = cell_of[t[0]], c1 = cell_of[t[1]], c2 = cell_of[t[2]];
    if (c0 == c1 && c1 == c2) continue;  // most triangles lie inside one cell
    add_edge(c0, c1), add_edge(c1, c2), add_edge(c2, c0);
  }
  const VertexAdjacency adjacency(m, edges);

  // 2-3. Curvature and watersheds on the coarse graph; no size filter yet (cells differ in size).
  const Curvature curvature = compute_curvature(coarse, adjacency, options.curvature);
  WatershedOptions flood_options = options.watershed;
  if (flood_options.noise_floor == 0.f && cell > 0.f) flood_options.noise_floor = options.noise_floor_per_cell / cell;
  flood_options.min_region_fraction = 0, flood_options.min_region_vertices = 0;
  const detail::FloodResult flood = detail::flood_watersheds(coarse, curvature, adjacency, flood_options);
  out.minima = flood.minima;
  out.merged_regions = flood.merged_regions;
  out.height_min = flood.height_min, out.height_max = flood.height_max;

  const int min_size = detail::min_region_size(options.watershed, mesh.vertices.size());
  std::vector<int> coarse_region = flood.region;
  if (options.join_surface_pieces && cell > 0.f) {
    detail::SurfacePieceOptions po;
    po.distance_tolerance = options.piece_distance > 0.f ? options.piece_distance : cell;
    po.angle_tolerance_deg = options.piece_angle_deg;
    po.flat_curvature = options.flat_curvature > 0.f ? options.flat_curvature : 0.05f / cell;
    po.min_vertices = min_size;
    out.joined_pieces = detail::merge_surface_pieces(coarse, members, curvature, po, coarse_region);
  }

  // 5. Back to the fine mesh: every vertex reads its cell's region, level and curvatures.
  detail::finish_segmentation(mesh, coarse_region, flood.level, curvature.k1, curvature.k2, min_size, out,
                              {&cell_of, &members}, options.region_statistics);
  return out;
}

}  // namespace sfc::geometry
