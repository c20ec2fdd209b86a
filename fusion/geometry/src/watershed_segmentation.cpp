#include "sfc/geometry/watershed_segmentation.hpp"

#include "watershed_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <numeric>
#include <stdexcept>

namespace sfc::geometry {

std::string WatershedOptions::check() const {
  if (levels < 2) return "levels = " + std::to_string(levels) + ". Violated constraint: levels >= 2";
  if (!(robust_fraction >= 0.f && robust_fraction < 0.5f))
    return "robust_fraction = " + std::to_string(robust_fraction) + ". Violated constraint: 0 <= robust_fraction < 0.5";
  if (!(min_span_fraction >= 0.f))
    return "min_span_fraction = " + std::to_string(min_span_fraction) + ". Violated constraint: min_span_fraction >= 0";
  if (!(noise_span >= 0.f))
    return "noise_span = " + std::to_string(noise_span) + ". Violated constraint: noise_span >= 0 (0 = quantile range)";
  if (!(noise_below >= 0.f))
    return "noise_below = " + std::to_string(noise_below) + ". Violated constraint: noise_below >= 0 (0 = noise_span)";
  if (!(noise_floor >= 0.f))
    return "noise_floor = " + std::to_string(noise_floor) + ". Violated constraint: noise_floor >= 0";
  if (merge_depth < 0) return "merge_depth = " + std::to_string(merge_depth) + ". Violated constraint: merge_depth >= 0";
  if (!(min_region_fraction >= 0.f && min_region_fraction < 1.f))
    return "min_region_fraction = " + std::to_string(min_region_fraction) +
           ". Violated constraint: 0 <= min_region_fraction < 1";
  if (min_region_vertices < 0)
    return "min_region_vertices = " + std::to_string(min_region_vertices) + ". Violated constraint: min_region_vertices >= 0";
  return {};
}

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

}  // namespace

Segmentation segment_watersheds(const TriangleMesh& mesh, const Curvature& curvature, const WatershedOptions& options) {
  return segment_watersheds(mesh, curvature, VertexAdjacency(mesh), options);
}

namespace detail {

int min_region_size(const WatershedOptions& options, std::size_t vertex_count) {
  return std::max(options.min_region_vertices,
                  static_cast<int>(std::ceil(options.min_region_fraction * static_cast<float>(vertex_count))));
}

FloodResult flood_watersheds(const TriangleMesh& mesh, const Curvature& curvature, const VertexAdjacency& adj,
                             const WatershedOptions& options) {
  const int n = static_cast<int>(mesh.vertices.size());
  // 1. Directional heights per directed edge, in adjacency order.
  std::vector<int> offsets(n + 1, 0);
  for (int v = 0; v < n; ++v) offsets[v + 1] = offsets[v] + static_cast<int>(adj.neighbours(v).size());
  std::vector<float> directional(offsets[n]);
  const bool have_normals = mesh.normals.size() == mesh.vertices.size();
  for (int u = 0; u < n; ++u) {
    const auto nb = adj.neighbours(u);
    for (std::size_t k = 0; k < nb.size(); ++k) {
      Eigen::Vector3f t = mesh.vertices[nb[k]] - mesh.vertices[u];
      if (have_normals) t -= t.dot(mesh.normals[u]) * mesh.normals[u];
      directional[offsets[u] + k] = -curvature.normal_curvature(u, t);
    }
  }
  // Symmetric edge height: the higher of the two directions.
  std::vector<float> edge_height(directional.size());
  for (int u = 0; u < n; ++u) {
    const auto nb = adj.neighbours(u);
    for (std::size_t k = 0; k < nb.size(); ++k) {
      const int v = nb[k];
      const auto nv = adj.neighbours(v);
      const auto it = std::lower_bound(nv.begin(), nv.end(), u);
      const float back = (it != nv.end() && *it == u) ? directional[offsets[v] + (it - nv.begin())] : directional[offsets[u] + k];
      edge_height[offsets[u] + k] = std::max(directional[offsets[u] + k], back);
    }
  }

  FloodResult out;
  if (n == 0) return out;

  // 2. Quantization, eq. (2).
  float hmin = 0, hmax = 0;
  if (!edge_height.empty()) {
    std::vector<float> sorted = edge_height;
    const std::size_t m = sorted.size();
    const std::size_t lo = static_cast<std::size_t>(options.robust_fraction * static_cast<float>(m - 1));
    const std::size_t hi = m - 1 - lo;
    std::nth_element(sorted.begin(), sorted.begin() + lo, sorted.end());
    hmin = sorted[lo];
    std::nth_element(sorted.begin(), sorted.begin() + hi, sorted.end());
    hmax = sorted[hi];
  }
  if (options.noise_span > 0.f && !edge_height.empty()) {
    std::vector<float> sorted = edge_height;
    const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
    std::nth_element(sorted.begin(), mid, sorted.end());
    const float median = *mid;
    for (float& h : sorted) h = std::abs(h - median);
    std::nth_element(sorted.begin(), mid, sorted.end());
    const float sigma = std::max(1.4826f * *mid, options.noise_floor);
    hmin = median - (options.noise_below > 0.f ? options.noise_below : options.noise_span) * sigma;
    hmax = median + options.noise_span * sigma;
  }
  const float min_span = options.min_span_fraction * std::max(std::abs(hmin), std::abs(hmax));
  if (hmax - hmin < min_span) {
    const float centre = 0.5f * (hmin + hmax);
    hmin = centre - 0.5f * min_span;
    hmax = centre + 0.5f * min_span;
  }
  out.height_min = hmin, out.height_max = hmax;
  const int L = options.levels;
  const float scale = hmax > hmin ? static_cast<float>(L) / (hmax - hmin) : 0.f;
  std::vector<std::uint8_t> edge_level(edge_height.size());
  for (std::size_t e = 0; e < edge_height.size(); ++e) {
    const float q = std::floor((edge_height[e] - hmin) * scale);
    edge_level[e] = static_cast<std::uint8_t>(std::clamp(q, 0.f, static_cast<float>(L - 1)));
  }
  std::vector<int> vertex_level(n, 0);
  for (int v = 0; v < n; ++v)
    for (int e = offsets[v]; e < offsets[v + 1]; ++e) vertex_level[v] = std::max<int>(vertex_level[v], edge_level[e]);

  // 3. Regional minima: plateaus without a lower neighbour.
  UnionFind plateaus(n);
  for (int u = 0; u < n; ++u)
    for (int v : adj.neighbours(u))
      if (vertex_level[u] == vertex_level[v]) plateaus.parent[plateaus.find(u)] = plateaus.find(v);
  std::vector<std::uint8_t> not_minimum(n, 0);
  for (int u = 0; u < n; ++u)
    for (int v : adj.neighbours(u))
      if (vertex_level[v] < vertex_level[u]) not_minimum[plateaus.find(u)] = 1;

  // 4. Flooding with a bucket queue.
  std::vector<int> label(n, -1), key(n, 0);
  std::vector<int> region_min;
  std::vector<std::vector<int>> buckets(L);
  std::vector<std::size_t> bucket_head(L, 0);
  {
    std::vector<int> plateau_label(n, -1);
    for (int v = 0; v < n; ++v) {
      const int root = plateaus.find(v);
      if (not_minimum[root]) continue;
      if (plateau_label[root] < 0) {
        plateau_label[root] = static_cast<int>(region_min.size());
        region_min.push_back(vertex_level[v]);
      }
      label[v] = plateau_label[root];
      key[v] = vertex_level[v];
      buckets[key[v]].push_back(v);
    }
  }
  out.minima = static_cast<int>(region_min.size());
  std::unordered_map<std::uint64_t, int> passes;
  for (int level = 0; level < L; ++level) {
    auto& bucket = buckets[level];
    for (std::size_t i = bucket_head[level]; i < bucket.size(); ++i) {
      const int u = bucket[i];
      const auto nb = adj.neighbours(u);
      for (std::size_t k = 0; k < nb.size(); ++k) {
        const int v = nb[k];
        const int cost = std::max<int>(key[u], edge_level[offsets[u] + k]);
        if (label[v] < 0) {
          label[v] = label[u];
          key[v] = cost;
          buckets[cost].push_back(v);  // cost >= level: never behind the sweep
        } else if (label[v] != label[u]) {
          const int pass = std::max(cost, key[v]);
          const auto pair = std::minmax(label[u], label[v]);
          const std::uint64_t key_ab = (static_cast<std::uint64_t>(pair.first) << 32) | static_cast<std::uint32_t>(pair.second);
          auto [it, inserted] = passes.emplace(key_ab, pass);
          if (!inserted) it->second = std::min(it->second, pass);
        }
      }
    }
    bucket.clear();
    bucket.shrink_to_fit();
  }

  // 5. Merge shallow basins, lowest passes first.
  const int regions = static_cast<int>(region_min.size());
  UnionFind merged(regions);
  std::vector<int> merged_min = region_min;
  if (options.merge_depth > 0) {
    std::vector<std::tuple<int, int, int>> order;
    order.reserve(passes.size());
    for (const auto& [ab, pass] : passes) order.emplace_back(pass, static_cast<int>(ab >> 32), static_cast<int>(ab & 0xffffffffu));
    std::sort(order.begin(), order.end());
    for (const auto& [pass, a, b] : order) {
      const int ra = merged.find(a), rb = merged.find(b);
      if (ra == rb) continue;
      const int shallow_depth = pass - std::max(merged_min[ra], merged_min[rb]);
      if (shallow_depth < options.merge_depth) {
        merged.parent[ra] = rb;
        merged_min[rb] = std::min(merged_min[ra], merged_min[rb]);
      }
    }
  }

  out.region.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (label[v] >= 0) out.region[v] = merged.find(label[v]);
  for (int r = 0; r < regions; ++r) out.merged_regions += merged.find(r) == r;
  out.level = std::move(key);
  return out;
}

namespace {

// finish_segmentation with the per-vertex values read through `at` (the vertex itself, or its cell).
template <class Index>
void finish_segmentation_at(const MeshArrays& mesh, const std::vector<int>& region, const std::vector<int>& key,
                            const std::vector<float>& k1v, const std::vector<float>& k2v, int min_size,
                            Segmentation& seg, Index at, const CellMap& cells, bool statistics) {
  const int n = static_cast<int>(mesh.vertices.size());
  int regions = 0;
  for (int r : region) regions = std::max(regions, r + 1);
  std::vector<int> size(regions, 0);
  if (cells.members) {  // the same counts, summed over the cells
    for (std::size_t c = 0; c < region.size(); ++c)
      if (const int r = region[c]; r >= 0) size[r] += (*cells.members)[c];
  } else {
    for (int v = 0; v < n; ++v)
      if (const int r = region[at(v)]; r >= 0) ++size[r];
  }
  std::vector<int> roots;
  for (int r = 0; r < regions; ++r)
    if (size[r] > 0) roots.push_back(r);
  std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) { return size[a] > size[b]; });
  seg.face_labels.resize(mesh.triangles.size());
  std::vector<int> final_label(regions, -1);
  int next = 0;
  for (int r : roots)
    if (size[r] >= min_size) final_label[r] = next++;
  // A label per entry of `region` (vertex or cell), then one per vertex.
  std::vector<int> label_of(region.size());
  for (std::size_t i = 0; i < region.size(); ++i) label_of[i] = region[i] >= 0 ? final_label[region[i]] : -1;
  seg.vertex_labels.resize(n);
  for (int v = 0; v < n; ++v) seg.vertex_labels[v] = label_of[at(v)];

  const int* vl = seg.vertex_labels.data();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const int a = vl[t[0]], b = vl[t[1]], c = vl[t[2]];
    seg.face_labels[f] = (a == b || a == c) ? a : (b == c ? b : a);
  }

  seg.regions.assign(next, RegionStats{});
  for (int r = 0; r < next; ++r) {
    seg.regions[r].label = r;
    seg.regions[r].box_min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    seg.regions[r].box_max = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
    seg.regions[r].minimum_level = std::numeric_limits<int>::max();
  }
  if (!statistics) {  // sizes only
    for (int r = 0; r < regions; ++r)
      if (final_label[r] >= 0) seg.regions[final_label[r]].vertex_count = size[r];
    for (int r : seg.face_labels)
      if (r >= 0) ++seg.regions[r].face_count;
    return;
  }

  // Per-region statistics.
  std::vector<Eigen::Vector3d> centroid(next, Eigen::Vector3d::Zero());
  std::vector<double> k1(next, 0), k2(next, 0);
  for (int v = 0; v < n; ++v) {
    const int r = seg.vertex_labels[v];
    if (r < 0) continue;
    const int i = at(v);
    RegionStats& s = seg.regions[r];
    ++s.vertex_count;
    centroid[r] += mesh.vertices[v].cast<double>();
    s.box_min = s.box_min.cwiseMin(mesh.vertices[v]);
    s.box_max = s.box_max.cwiseMax(mesh.vertices[v]);
    k1[r] += k1v[i], k2[r] += k2v[i];
    s.minimum_level = std::min(s.minimum_level, key[i]);
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const int r = seg.face_labels[f];
    if (r < 0) continue;
    const auto& t = mesh.triangles[f];
    ++seg.regions[r].face_count;
    seg.regions[r].area +=
        0.5 * static_cast<double>((mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm());
  }
  for (int r = 0; r < next; ++r) {
    RegionStats& s = seg.regions[r];
    const double count = std::max(1, s.vertex_count);
    s.centroid = (centroid[r] / count).cast<float>();
    s.mean_k1 = static_cast<float>(k1[r] / count);
    s.mean_k2 = static_cast<float>(k2[r] / count);
  }
}

}  // namespace

void finish_segmentation(const MeshArrays& mesh, const std::vector<int>& region, const std::vector<int>& key,
                         const std::vector<float>& k1, const std::vector<float>& k2, int min_size, Segmentation& seg,
                         const CellMap& cells, bool statistics) {
  if (cells.cell_of)
    finish_segmentation_at(mesh, region, key, k1, k2, min_size, seg, [c = cells.cell_of->data()](int v) { return c[v]; },
                           cells, statistics);
  else
    finish_segmentation_at(mesh, region, key, k1, k2, min_size, seg, [](int v) { return v; }, cells, statistics);
}

}  // namespace detail

Segmentation segment_watersheds(const TriangleMesh& mesh, const Curvature& curvature, const VertexAdjacency& adj,
                                const WatershedOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("segment_watersheds: " + e);
  const std::size_t n = mesh.vertices.size();
  if (curvature.k1.size() != n)
    throw std::invalid_argument("segment_watersheds: curvature has " + std::to_string(curvature.k1.size()) +
                                " vertices, the mesh " + std::to_string(n) + "; compute it on this mesh");
  if (adj.vertex_count() != static_cast<int>(n)) throw std::invalid_argument("segment_watersheds: adjacency of another mesh");
  const detail::FloodResult flood = detail::flood_watersheds(mesh, curvature, adj, options);
  Segmentation seg;
  seg.minima = flood.minima;
  seg.merged_regions = flood.merged_regions;
  seg.height_min = flood.height_min, seg.height_max = flood.height_max;
  if (n == 0) return seg;
  detail::finish_segmentation(mesh, flood.region, flood.level, curvature.k1, curvature.k2,
                              detail::min_region_size(options, n), seg);
  return seg;
}

}  // namespace sfc::geometry
