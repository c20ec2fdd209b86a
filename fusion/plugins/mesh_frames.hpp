// Conversions between mesh frames and sfc::geometry::TriangleMesh, shared by the fusion plugins.
// Both are whole-array copies: a frame's arrays and the mesh's vectors have the same layout
// (3 floats per vertex and normal, 3 indices per triangle, one int per label).
//
//   sfc::geometry::TriangleMesh mesh;                 // keep it between frames: no reallocation
//   sfc::fusion::to_mesh(frame.mesh(), mesh);
//   host().emit(0, sfc::fusion::make_mesh_frame(host(), mesh), frame);
#pragma once

#include <sfc/geometry/triangle_mesh.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sfc/plugin.hpp"

namespace sfc::fusion {

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "vertices are copied as float triples");
static_assert(sizeof(geometry::Triangle) == 3 * sizeof(uint32_t), "triangles are copied as index triples");

namespace detail {
template <class T, class S>
void copy_array(std::vector<T>& to, std::span<const S> from, size_t count) {
  to.resize(count);
  if (count) std::memcpy(static_cast<void*>(to.data()), from.data(), count * sizeof(T));
}
}  // namespace detail

// Fills `mesh` (its vectors keep their capacity). Throws std::invalid_argument naming the first
// triangle that indexes past the vertices.
inline void to_mesh(const MeshView& view, geometry::TriangleMesh& mesh) {
  const size_t n = view.vertex_count(), m = view.triangle_count();
  auto idx = view.indices();
  const uint32_t largest = idx.empty() ? 0 : *std::max_element(idx.begin(), idx.end());
  if (!idx.empty() && largest >= n) {
    const size_t k = static_cast<size_t>(std::find_if(idx.begin(), idx.end(), [&](uint32_t v) { return v >= n; }) - idx.begin());
    throw std::invalid_argument("mesh frame triangle " + std::to_string(k / 3) + " names vertex " + std::to_string(idx[k]) +
                                " of " + std::to_string(n));
  }
  detail::copy_array(mesh.vertices, view.positions(), n);
  if (view.flags() & SFC_HAS_NORMALS) detail::copy_array(mesh.normals, view.normals(), n);
  else mesh.normals.clear();
  detail::copy_array(mesh.triangles, idx, m);
  if (view.flags() & SFC_HAS_VERTEX_LABELS) mesh.vertex_labels.assign(view.vertex_labels().begin(), view.vertex_labels().end());
  else mesh.vertex_labels.clear();
  if (view.flags() & SFC_HAS_FACE_LABELS) mesh.face_labels.assign(view.face_labels().begin(), view.face_labels().end());
  else mesh.face_labels.clear();
}

// The frame's arrays in place, for reading without a copy (the layouts agree: see the asserts above).
// Indices are not checked here: segment_parts checks its input, naming the first bad triangle.
inline geometry::MeshArrays mesh_arrays(const MeshView& view) {
  const size_t n = view.vertex_count(), m = view.triangle_count();
  geometry::MeshArrays a;
  a.vertices = {reinterpret_cast<const Eigen::Vector3f*>(view.positions().data()), n};
  a.triangles = {reinterpret_cast<const geometry::Triangle*>(view.indices().data()), m};
  if (view.flags() & SFC_HAS_NORMALS) a.normals = {reinterpret_cast<const Eigen::Vector3f*>(view.normals().data()), n};
  return a;
}

inline geometry::TriangleMesh to_mesh(const MeshView& view) {
  geometry::TriangleMesh mesh;
  to_mesh(view, mesh);
  return mesh;
}

// A labeled mesh frame: the input frame's vertices, normals and triangles with these labels.
inline MeshOut make_labeled_mesh_frame(Host& host, const MeshView& mesh, const std::vector<int>& vertex_labels,
                                       const std::vector<int>& face_labels) {
  const uint32_t flags = (mesh.flags() & SFC_HAS_NORMALS) | SFC_HAS_VERTEX_LABELS | SFC_HAS_FACE_LABELS;
  auto out = host.make_mesh(mesh.vertex_count(), mesh.triangle_count(), flags);
  const auto copy = [](auto to, auto from) {
    const size_t bytes = std::min(to.size_bytes(), from.size_bytes());
    if (bytes) std::memcpy(to.data(), from.data(), bytes);
  };
  copy(out.positions(), mesh.positions());
  copy(out.normals(), mesh.normals());
  copy(out.indices(), mesh.indices());
  copy(out.vertex_labels(), std::span<const int>(vertex_labels));
  copy(out.face_labels(), std::span<const int>(face_labels));
  return out;
}

inline MeshOut make_mesh_frame(Host& host, const geometry::TriangleMesh& mesh) {
  uint32_t flags = (mesh.has_normals() ? uint32_t{SFC_HAS_NORMALS} : 0u) |
                   (mesh.has_vertex_labels() ? uint32_t{SFC_HAS_VERTEX_LABELS} : 0u) |
                   (mesh.has_face_labels() ? uint32_t{SFC_HAS_FACE_LABELS} : 0u);
  auto out = host.make_mesh(mesh.vertex_count(), mesh.triangle_count(), flags);
  const auto copy = [](auto to, const auto& from) {
    const size_t bytes = std::min(to.size_bytes(), from.size() * sizeof(from[0]));
    if (bytes) std::memcpy(to.data(), from.data(), bytes);
  };
  copy(out.positions(), mesh.vertices);
  copy(out.normals(), mesh.normals);
  copy(out.indices(), mesh.triangles);
  copy(out.vertex_labels(), mesh.vertex_labels);
  copy(out.face_labels(), mesh.face_labels);
  return out;
}

}  // namespace sfc::fusion
