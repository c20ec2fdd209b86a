// Conversions between mesh frames and sfc::geometry::TriangleMesh, shared by the fusion plugins.
//
//   sfc::geometry::TriangleMesh mesh = sfc::fusion::to_mesh(frame.mesh());
//   host().emit(0, sfc::fusion::make_mesh_frame(host(), mesh), frame);
#pragma once

#include <sfc/geometry/triangle_mesh.hpp>

#include "sfc/plugin.hpp"

namespace sfc::fusion {

inline geometry::TriangleMesh to_mesh(const MeshView& view) {
  geometry::TriangleMesh mesh;
  auto xyz = view.positions();
  mesh.vertices.resize(view.vertex_count());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) mesh.vertices[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  if (view.flags() & SFC_HAS_NORMALS) {
    auto n = view.normals();
    mesh.normals.resize(mesh.vertices.size());
    for (size_t i = 0; i < mesh.normals.size(); ++i) mesh.normals[i] = {n[3 * i], n[3 * i + 1], n[3 * i + 2]};
  }
  auto idx = view.indices();
  mesh.triangles.resize(view.triangle_count());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      uint32_t v = idx[3 * t + k];
      if (v >= mesh.vertices.size())
        throw std::invalid_argument("mesh frame triangle " + std::to_string(t) + " names vertex " + std::to_string(v) +
                                    " of " + std::to_string(mesh.vertices.size()));
      mesh.triangles[t][k] = static_cast<int>(v);
    }
  }
  if (view.flags() & SFC_HAS_VERTEX_LABELS) mesh.vertex_labels.assign(view.vertex_labels().begin(), view.vertex_labels().end());
  if (view.flags() & SFC_HAS_FACE_LABELS) mesh.face_labels.assign(view.face_labels().begin(), view.face_labels().end());
  return mesh;
}

inline MeshOut make_mesh_frame(Host& host, const geometry::TriangleMesh& mesh) {
  uint32_t flags = (mesh.has_normals() ? uint32_t{SFC_HAS_NORMALS} : 0u) |
                   (mesh.has_vertex_labels() ? uint32_t{SFC_HAS_VERTEX_LABELS} : 0u) |
                   (mesh.has_face_labels() ? uint32_t{SFC_HAS_FACE_LABELS} : 0u);
  auto out = host.make_mesh(mesh.vertex_count(), mesh.triangle_count(), flags);
  auto xyz = out.positions();
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) xyz[3 * i + k] = mesh.vertices[i][k];
  auto n = out.normals();
  for (size_t i = 0; i < mesh.normals.size(); ++i)
    for (int k = 0; k < 3; ++k) n[3 * i + k] = mesh.normals[i][k];
  auto idx = out.indices();
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) idx[3 * t + k] = static_cast<uint32_t>(mesh.triangles[t][k]);
  std::copy(mesh.vertex_labels.begin(), mesh.vertex_labels.end(), out.vertex_labels().begin());
  std::copy(mesh.face_labels.begin(), mesh.face_labels.end(), out.face_labels().begin());
  return out;
}

}  // namespace sfc::fusion
