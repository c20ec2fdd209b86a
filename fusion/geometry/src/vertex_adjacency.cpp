#include "sfc/geometry/vertex_adjacency.hpp"

#include <algorithm>

namespace sfc::geometry {

VertexAdjacency::VertexAdjacency(const TriangleMesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  std::vector<int> degree(n + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) degree[t[k]] += 2;
  offsets_.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) offsets_[v + 1] = offsets_[v] + degree[v];
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  neighbours_.resize(offsets_[n]);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      neighbours_[fill[a]++] = b;
      neighbours_[fill[a]++] = c;
    }
  sort_and_deduplicate();
}

VertexAdjacency::VertexAdjacency(int vertex_count, const std::vector<std::array<int, 2>>& edges) {
  const std::size_t n = static_cast<std::size_t>(vertex_count);
  std::vector<int> degree(n + 1, 0);
  for (const auto& e : edges) ++degree[e[0]], ++degree[e[1]];
  offsets_.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) offsets_[v + 1] = offsets_[v] + degree[v];
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  neighbours_.resize(offsets_[n]);
  for (const auto& e : edges) {
    neighbours_[fill[e[0]]++] = e[1];
    neighbours_[fill[e[1]]++] = e[0];
  }
  sort_and_deduplicate();
}

void VertexAdjacency::sort_and_deduplicate() {
  const std::size_t n = offsets_.size() - 1;
  // Deduplicate each row in place (a stamp per neighbour: rows hold each neighbour several times,
  // once per triangle or per fine edge), sort what is left, and compact the rows.
  std::vector<int> seen_in_row(n, -1);
  int write = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const int begin = offsets_[v], end = offsets_[v + 1];
    const int row_start = write;
    for (int i = begin; i < end; ++i) {
      const int u = neighbours_[i];
      if (seen_in_row[u] == static_cast<int>(v)) continue;
      seen_in_row[u] = static_cast<int>(v);
      neighbours_[write++] = u;
    }
    std::sort(neighbours_.begin() + row_start, neighbours_.begin() + write);
    offsets_[v] = row_start;
  }
  offsets_[n] = write;
  neighbours_.resize(write);
}

}  // namespace sfc::geometry
