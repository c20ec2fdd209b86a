// PLY, OBJ and text writers. PLY binary output is little endian whatever the host, as most tools
// (MeshLab, CloudCompare, PCL) expect.
#include "file_bytes.hpp"
#include "sfc/geometry/mesh_io.hpp"
#include "sfc/geometry/point_io.hpp"

#include <cassert>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sfc::geometry {
namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw GeometryIoError(path, "", "cannot open the file for writing (does the directory exist and is it writable?)");
  return out;
}

void finish(std::ofstream& out, const std::filesystem::path& path) {
  out.flush();
  if (!out) throw GeometryIoError(path, "", "write failed (disk full?)");
}

template <class T>
void put_le(std::string& buf, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  constexpr std::uint16_t probe = 1;
  if (*reinterpret_cast<const unsigned char*>(&probe) == 0)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  buf.append(bytes, sizeof(T));
}

void put_float_text(std::string& buf, float v) {
  char tmp[32];
  const int n = std::snprintf(tmp, sizeof tmp, "%.9g", static_cast<double>(v));
  buf.append(tmp, static_cast<std::size_t>(n));
}

void write_ply_impl(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& vertices,
                    const std::vector<Eigen::Vector3f>& normals, const std::vector<int>& vertex_labels,
                    const std::vector<Triangle>* triangles, const std::vector<int>* face_labels, bool binary) {
  std::string buf;
  buf += "ply\nformat ";
  buf += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  buf += "comment written by sfc_geometry\n";
  buf += "element vertex " + std::to_string(vertices.size()) + "\n";
  buf += "property float x\nproperty float y\nproperty float z\n";
  if (!normals.empty()) buf += "property float nx\nproperty float ny\nproperty float nz\n";
  if (!vertex_labels.empty()) buf += "property int label\n";
  const bool has_faces = triangles != nullptr && !triangles->empty();
  const bool has_face_labels = has_faces && face_labels != nullptr && !face_labels->empty();
  if (has_faces) {
    buf += "element face " + std::to_string(triangles->size()) + "\n";
    buf += "property list uchar int vertex_indices\n";
    if (has_face_labels) buf += "property int label\n";
  }
  buf += "end_header\n";
  buf.reserve(buf.size() + vertices.size() * (binary ? 28 : 60) + (has_faces ? triangles->size() * (binary ? 17 : 40) : 0));
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (binary) {
      for (int k = 0; k < 3; ++k) put_le(buf, vertices[i][k]);
      if (!normals.empty())
        for (int k = 0; k < 3; ++k) put_le(buf, normals[i][k]);
      if (!vertex_labels.empty()) put_le<std::int32_t>(buf, vertex_labels[i]);
    } else {
      for (int k = 0; k < 3; ++k) {
        if (k > 0) buf += ' ';
        put_float_text(buf, vertices[i][k]);
      }
      if (!normals.empty())
        for (int k = 0; k < 3; ++k) buf += ' ', put_float_text(buf, normals[i][k]);
      if (!vertex_labels.empty()) buf += ' ' + std::to_string(vertex_labels[i]);
      buf += '\n';
    }
  }
  if (has_faces) {
    for (std::size_t f = 0; f < triangles->size(); ++f) {
      const Triangle& t = (*triangles)[f];
      if (binary) {
        buf += static_cast<char>(3);
        for (int v : t) put_le<std::int32_t>(buf, v);
        if (has_face_labels) put_le<std::int32_t>(buf, (*face_labels)[f]);
      } else {
        buf += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]);
        if (has_face_labels) buf += ' ' + std::to_string((*face_labels)[f]);
        buf += '\n';
      }
    }
  }
  auto out = open_for_writing(path);
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  finish(out, path);
}

void write_obj_impl(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& vertices,
                    const std::vector<Eigen::Vector3f>& normals, const std::vector<Triangle>* triangles) {
  std::string buf = "# written by sfc_geometry\n";
  for (const auto& v : vertices) {
    buf += "v ";
    for (int k = 0; k < 3; ++k) put_float_text(buf, v[k]), buf += ' ';
    buf.back() = '\n';
  }
  for (const auto& n : normals) {
    buf += "vn ";
    for (int k = 0; k < 3; ++k) put_float_text(buf, n[k]), buf += ' ';
    buf.back() = '\n';
  }
  if (triangles) {
    const bool with_normals = !normals.empty();
    for (const auto& t : *triangles) {
      buf += 'f';
      for (int v : t) {
        buf += ' ' + std::to_string(v + 1);  // OBJ indices start at 1
        if (with_normals) buf += "//" + std::to_string(v + 1);
      }
      buf += '\n';
    }
  }
  auto out = open_for_writing(path);
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  finish(out, path);
}

}  // namespace

void write_ply(const std::filesystem::path& path, const PointCloud& cloud, bool binary) {
  assert(cloud.is_consistent());
  write_ply_impl(path, cloud.positions, cloud.normals, cloud.labels, nullptr, nullptr, binary);
}

void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh, bool binary) {
  assert(mesh.is_consistent());
  write_ply_impl(path, mesh.vertices, mesh.normals, mesh.vertex_labels, &mesh.triangles, &mesh.face_labels, binary);
}

void write_obj(const std::filesystem::path& path, const PointCloud& cloud) {
  write_obj_impl(path, cloud.positions, cloud.normals, nullptr);
}

void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh) {
  assert(mesh.is_consistent());
  write_obj_impl(path, mesh.vertices, mesh.normals, &mesh.triangles);
}

void write_xyz(const std::filesystem::path& path, const PointCloud& cloud) {
  assert(cloud.is_consistent());
  std::string buf;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) put_float_text(buf, cloud.positions[i][k]), buf += ' ';
    if (cloud.has_normals())
      for (int k = 0; k < 3; ++k) put_float_text(buf, cloud.normals[i][k]), buf += ' ';
    if (cloud.has_labels()) buf += std::to_string(cloud.labels[i]) + ' ';
    buf.back() = '\n';
  }
  auto out = open_for_writing(path);
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  finish(out, path);
}

}  // namespace sfc::geometry
