#include "sfc/geometry/mesh_cleaning.hpp"

#include "sfc/geometry/point_kd_tree.hpp"
#include "sfc/geometry/vertex_adjacency.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace sfc::geometry {

void keep_vertices(TriangleMesh& mesh, const std::vector<std::uint8_t>& keep) {
  const std::size_t n = mesh.vertices.size();
  std::vector<int> remap(n, -1);
  int next = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (!keep[v]) continue;
    remap[v] = next;
    mesh.vertices[next] = mesh.vertices[v];
    if (mesh.has_normals()) mesh.normals[next] = mesh.normals[v];
    if (mesh.has_vertex_labels()) mesh.vertex_labels[next] = mesh.vertex_labels[v];
    ++next;
  }
  mesh.vertices.resize(next);
  if (mesh.has_normals()) mesh.normals.resize(next);
  if (mesh.has_vertex_labels()) mesh.vertex_labels.resize(next);
  std::size_t out = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (remap[t[0]] < 0 || remap[t[1]] < 0 || remap[t[2]] < 0) continue;
    mesh.triangles[out] = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (mesh.has_face_labels()) mesh.face_labels[out] = mesh.face_labels[f];
    ++out;
  }
  mesh.triangles.resize(out);
  if (mesh.has_face_labels()) mesh.face_labels.resize(out);
}

std::vector<int> connected_components(const TriangleMesh& mesh, int* component_count) {
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : mesh.triangles) {
    parent[find(t[0])] = find(t[1]);
    parent[find(t[1])] = find(t[2]);
  }
  std::vector<int> size(n, 0);
  for (int v = 0; v < n; ++v) ++size[find(v)];
  std::vector<int> roots;
  for (int v = 0; v < n; ++v)
    if (find(v) == v) roots.push_back(v);
  std::stable_sort(roots.begin(), roots.end(), [&](int a, int b) { return size[a] > size[b]; });
  std::vector<int> root_label(n, -1);
  for (std::size_t i = 0; i < roots.size(); ++i) root_label[roots[i]] = static_cast<int>(i);
  std::vector<int> label(n);
  for (int v = 0; v < n; ++v) label[v] = root_label[find(v)];
  if (component_count) *component_count = static_cast<int>(roots.size());
  return label;
}

std::size_t remove_small_components(TriangleMesh& mesh, int min_vertices) {
  int count = 0;
  const std::vector<int> label = connected_components(mesh, &count);
  std::vector<int> size(count, 0);
  for (int l : label) ++size[l];
  std::vector<std::uint8_t> keep(mesh.vertices.size());
  std::size_t removed = 0;
  for (std::size_t v = 0; v < keep.size(); ++v) {
    keep[v] = size[label[v]] >= min_vertices;
    removed += !keep[v];
  }
  keep_vertices(mesh, keep);
  return removed;
}

std::size_t remove_outlier_vertices(TriangleMesh& mesh, int neighbours, double sigmas) {
  if (neighbours < 1 || !(sigmas > 0))
    throw std::invalid_argument("remove_outlier_vertices: neighbours = " + std::to_string(neighbours) + ", sigmas = " +
                                std::to_string(sigmas) + ". Violated constraint: neighbours >= 1 and sigmas > 0");
  const std::size_t n = mesh.vertices.size();
  if (n <= static_cast<std::size_t>(neighbours)) return 0;
  const PointKdTree tree(mesh.vertices);
  std::vector<double> mean_dist(n);
  std::vector<std::uint32_t> idx(neighbours + 1);
  std::vector<float> d2(neighbours + 1);
  for (std::size_t v = 0; v < n; ++v) {
    const std::size_t found = tree.knn(mesh.vertices[v], neighbours + 1, idx.data(), d2.data());
    double s = 0;
    for (std::size_t k = 1; k < found; ++k) s += std::sqrt(static_cast<double>(d2[k]));  // k = 0 is v itself
    mean_dist[v] = found > 1 ? s / static_cast<double>(found - 1) : 0;
  }
  const double mean = std::accumulate(mean_dist.begin(), mean_dist.end(), 0.0) / static_cast<double>(n);
  double var = 0;
  for (double d : mean_dist) var += (d - mean) * (d - mean);
  const double limit = mean + sigmas * std::sqrt(var / static_cast<double>(n));
  std::vector<std::uint8_t> keep(n);
  std::size_t removed = 0;
  for (std::size_t v = 0; v < n; ++v) {
    keep[v] = mean_dist[v] <= limit;
    removed += !keep[v];
  }
  keep_vertices(mesh, keep);
  return removed;
}

std::string TaubinOptions::check() const {
  if (iterations < 0) return "iterations = " + std::to_string(iterations) + ". Violated constraint: iterations >= 0";
  if (!(lambda > 0.f && lambda < 1.f)) return "lambda = " + std::to_string(lambda) + ". Violated constraint: 0 < lambda < 1";
  if (!(mu < -lambda)) return "mu = " + std::to_string(mu) + ". Violated constraint: mu < -lambda (" + std::to_string(-lambda) + ")";
  return {};
}

namespace {

// Directed boundary edges a->b (edges used by exactly one triangle, in that triangle's order).
std::unordered_map<int, std::vector<int>> boundary_successors(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++count[{t[k], t[(k + 1) % 3]}];
  std::unordered_map<int, std::vector<int>> next;
  for (const auto& [e, c] : count)
    if (!count.count({e.second, e.first})) next[e.first].push_back(e.second);
  return next;
}

}  // namespace

void taubin_smooth(TriangleMesh& mesh, const TaubinOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("taubin_smooth: " + e);
  const VertexAdjacency adj(mesh);
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<std::uint8_t> fixed(n, 0);
  if (options.keep_boundary)
    for (const auto& [a, succ] : boundary_successors(mesh)) {
      fixed[a] = 1;
      for (int b : succ) fixed[b] = 1;
    }
  std::vector<Eigen::Vector3f> delta(n);
  const auto pass = [&](float factor) {
    for (int v = 0; v < n; ++v) {
      const auto nb = adj.neighbours(v);
      if (fixed[v] || nb.empty()) {
        delta[v].setZero();
        continue;
      }
      Eigen::Vector3f mean = Eigen::Vector3f::Zero();
      for (int u : nb) mean += mesh.vertices[u];
      delta[v] = factor * (mean / static_cast<float>(nb.size()) - mesh.vertices[v]);
    }
    for (int v = 0; v < n; ++v) mesh.vertices[v] += delta[v];
  };
  for (int i = 0; i < options.iterations; ++i) {
    pass(options.lambda);
    pass(options.mu);
  }
}

std::size_t fill_small_holes(TriangleMesh& mesh, int max_edges) {
  auto next = boundary_successors(mesh);
  // Trace loops; at non-manifold boundary vertices take successors in order.
  std::vector<std::vector<int>> loops;
  for (auto& [start, succ] : next) {
    while (!succ.empty()) {
      std::vector<int> loop{start};
      int cur = succ.back();
      succ.pop_back();
      bool closed = false;
      while (loop.size() <= mesh.vertices.size()) {
        if (cur == start) {
          closed = true;
          break;
        }
        loop.push_back(cur);
        auto it = next.find(cur);
        if (it == next.end() || it->second.empty()) break;
        const int nxt = it->second.back();
        it->second.pop_back();
        cur = nxt;
      }
      if (closed) loops.push_back(std::move(loop));
    }
  }
  const std::vector<int> component = connected_components(mesh);
  std::map<int, std::size_t> longest;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const int c = component[loops[i][0]];
    auto it = longest.find(c);
    if (it == longest.end() || loops[i].size() > loops[it->second].size()) longest[c] = i;
  }
  std::size_t filled = 0;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const auto& loop = loops[i];
    if (static_cast<int>(loop.size()) > max_edges || longest[component[loop[0]]] == i || loop.size() < 3) continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero(), normal = Eigen::Vector3f::Zero();
    std::map<int, int> votes;
    for (int v : loop) {
      centre += mesh.vertices[v];
      if (mesh.has_normals()) normal += mesh.normals[v];
      if (mesh.has_vertex_labels()) ++votes[mesh.vertex_labels[v]];
    }
    const int c = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(centre / static_cast<float>(loop.size()));
    if (mesh.has_normals()) mesh.normals.push_back(normal.norm() > 0 ? Eigen::Vector3f(normal.normalized()) : normal);
    int label = -1;
    if (mesh.has_vertex_labels()) {
      label = std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
      mesh.vertex_labels.push_back(label);
    }
    // Boundary edges run a->b in their triangle; the hole's triangles use b->a to match.
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      mesh.triangles.push_back({b, a, c});
      if (mesh.has_face_labels()) mesh.face_labels.push_back(label);
    }
    ++filled;
  }
  return filled;
}

}  // namespace sfc::geometry
