#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "sfc/superquadric/mesh.hpp"

namespace sfc::superquadric {
namespace {

std::ofstream open_for_writing(const std::string& path, std::ios::openmode mode) {
  std::ofstream out(path, mode);
  if (!out) throw std::runtime_error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw std::runtime_error("writing '" + path + "' failed (disk full or file removed?)");
}

}  // namespace

void write_ply(const SurfaceMesh& mesh, const std::string& path, bool binary) {
  auto out = open_for_writing(path, std::ios::out | std::ios::binary | std::ios::trunc);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment superquadric surface written by sfc_superquadric\n"
      << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (binary) {
    static_assert(sizeof(float) == 4 && sizeof(std::int32_t) == 4);
    for (const auto& v : mesh.vertices) {
      const float xyz[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
      out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);  // x86/ARM little-endian hosts
    }
    for (const auto& t : mesh.triangles) {
      const std::uint8_t three = 3;
      const std::int32_t idx[3] = {t[0], t[1], t[2]};
      out.write(reinterpret_cast<const char*>(&three), 1);
      out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
  } else {
    out.precision(9);
    for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  finish(out, path);
}

void write_obj(const SurfaceMesh& mesh, const std::string& path) {
  auto out = open_for_writing(path, std::ios::out | std::ios::trunc);
  out.precision(9);
  out << "# superquadric surface written by sfc_superquadric\n";
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  finish(out, path);
}

}  // namespace sfc::superquadric
