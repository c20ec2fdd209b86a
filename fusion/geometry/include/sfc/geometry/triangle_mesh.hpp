// TriangleMesh: an indexed triangle mesh with optional vertex normals and per-vertex / per-face
// integer labels (a segmented mesh carries the part id of each vertex and face).
//
// Triangles index `vertices` and are wound counter-clockwise seen from outside, so the right-hand
// normal (b - a) x (c - a) points outwards (towards the sensor for a single scan).
//
//   sfc::geometry::TriangleMesh mesh;
//   mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
//   mesh.triangles = {{0, 1, 2}};
//   sfc::geometry::write_ply("tri.ply", mesh);   // from mesh_io.hpp
#pragma once

#include "sfc/geometry/point_cloud.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace sfc::geometry {

using Triangle = std::array<int, 3>;

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Triangle> triangles;
  std::vector<Eigen::Vector3f> normals;  // empty, or one unit normal per vertex
  std::vector<int> vertex_labels;        // empty, or one label per vertex
  std::vector<int> face_labels;          // empty, or one label per triangle

  std::size_t vertex_count() const noexcept { return vertices.size(); }
  std::size_t triangle_count() const noexcept { return triangles.size(); }
  bool has_normals() const noexcept { return !normals.empty(); }
  bool has_vertex_labels() const noexcept { return !vertex_labels.empty(); }
  bool has_face_labels() const noexcept { return !face_labels.empty(); }
  bool is_consistent() const noexcept;

  // The vertices (with normals and vertex labels) as a cloud, e.g. to register two meshes.
  PointCloud to_point_cloud() const;
};

// The arrays of a mesh, read in place: a TriangleMesh's, or buffers laid out the same way (a mesh
// frame's: 3 floats per vertex and normal, 3 indices per triangle), so a consumer need not copy them.
struct MeshArrays {
  std::span<const Eigen::Vector3f> vertices;
  std::span<const Triangle> triangles;
  std::span<const Eigen::Vector3f> normals;  // empty, or one per vertex

  MeshArrays() = default;
  MeshArrays(const TriangleMesh& m) : vertices(m.vertices), triangles(m.triangles), normals(m.normals) {}  // NOLINT: implicit on purpose
  std::size_t vertex_count() const noexcept { return vertices.size(); }
  std::size_t triangle_count() const noexcept { return triangles.size(); }
  bool has_normals() const noexcept { return !normals.empty(); }
  // Normals absent or one per vertex, and every index names a vertex.
  bool is_consistent() const noexcept;
};

}  // namespace sfc::geometry
