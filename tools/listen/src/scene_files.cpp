#include "sfc/listen/scene_files.hpp"

#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace sfc::listen {

Rgb part_colour(std::size_t index) {
  static constexpr std::array<Rgb, 8> palette = {{{66, 133, 244}, {219, 68, 55}, {15, 157, 88}, {171, 71, 188},
                                                  {255, 112, 67}, {0, 172, 193}, {124, 179, 66}, {240, 98, 146}}};
  return palette[index % palette.size()];
}

namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  return out;
}

template <class T>
void put(std::vector<std::uint8_t>& out, T value) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));   // glTF and our PLY are little-endian, as is the host
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

std::string base64(const std::vector<std::uint8_t>& data) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const std::uint32_t b0 = data[i];
    const std::uint32_t b1 = i + 1 < data.size() ? data[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += i + 1 < data.size() ? alphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < data.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

}  // namespace

void write_ply(const Reconstruction& scene, const std::filesystem::path& path) {
  std::size_t vertices = scene.unexplained_points.size(), faces = 0;
  for (const auto& part : scene.parts) {
    vertices += part.mesh.vertices.size();
    faces += part.mesh.triangles.size();
  }
  std::ofstream out = open_for_writing(path);
  out << "ply\nformat binary_little_endian 1.0\ncomment sfc-listen reconstruction: " << scene.parts.size()
      << " superquadric parts, " << scene.unexplained_points.size() << " unexplained points\n"
      << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element face " << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<std::uint8_t> body;
  body.reserve(vertices * 15 + faces * 13);
  for (std::size_t p = 0; p < scene.parts.size(); ++p) {
    const Rgb c = part_colour(p);
    for (const auto& v : scene.parts[p].mesh.vertices) {
      for (int k = 0; k < 3; ++k) put(body, static_cast<float>(v[k]));
      body.insert(body.end(), c.begin(), c.end());
    }
  }
  for (const auto& v : scene.unexplained_points) {
    for (int k = 0; k < 3; ++k) put(body, v[k]);
    body.insert(body.end(), kPointColour.begin(), kPointColour.end());
  }
  std::int32_t base = 0;
  for (const auto& part : scene.parts) {
    for (const auto& t : part.mesh.triangles) {
      body.push_back(3);
      for (int k = 0; k < 3; ++k) put(body, static_cast<std::int32_t>(base + t[k]));
    }
    base += static_cast<std::int32_t>(part.mesh.vertices.size());
  }
  out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  if (!out) throw std::runtime_error("writing '" + path.string() + "' failed");
}

void write_gltf(const Reconstruction& scene, const std::filesystem::path& path, const GltfOptions& options) {
  using nlohmann::json;
  std::vector<std::uint8_t> buffer;
  json buffer_views = json::array(), accessors = json::array(), meshes = json::array(), nodes = json::array(),
       materials = json::array(), scene_nodes = json::array();

  auto add_positions = [&](const auto& points, auto coordinate) {
    const std::size_t offset = buffer.size();
    std::array<float, 3> lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::max()};
    std::array<float, 3> hi{-lo[0], -lo[1], -lo[2]};
    for (const auto& p : points) {
      for (int k = 0; k < 3; ++k) {
        const float v = coordinate(p, k);
        put(buffer, v);
        lo[k] = std::min(lo[k], v);
        hi[k] = std::max(hi[k], v);
      }
    }
    buffer_views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", buffer.size() - offset}, {"target", 34962}});
    accessors.push_back({{"bufferView", buffer_views.size() - 1}, {"componentType", 5126}, {"count", points.size()},
                         {"type", "VEC3"}, {"min", lo}, {"max", hi}});
    return accessors.size() - 1;
  };
  auto add_material = [&](const Rgb& c, const std::string& name) {
    materials.push_back({{"name", name},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0}},
                           {"metallicFactor", 0.0},
                           {"roughnessFactor", 0.8}}}});
    return materials.size() - 1;
  };

  bool used_draco = false;
  // A part's mesh as a Draco bitstream (KHR_draco_mesh_compression) when that is smaller than the
  // raw arrays. The accessors then carry no bufferView; their counts and bounds are what a decoder
  // gets back, so the blob is decoded once here.
  auto add_draco_primitive = [&](const superquadric::SurfaceMesh& mesh, std::size_t material) -> std::optional<json> {
    compress::TriangleMesh tm;
    for (const auto& v : mesh.vertices) tm.vertices.push_back({float(v[0]), float(v[1]), float(v[2])});
    for (const auto& t : mesh.triangles)
      tm.faces.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
    const auto blob = compress::encode_mesh(tm, {.position_bits = options.position_bits});
    if (blob.size() >= 12 * (tm.vertices.size() + tm.faces.size())) return std::nullopt;
    const auto back = compress::decode_mesh(blob);
    std::array<float, 3> lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::max()};
    std::array<float, 3> hi{-lo[0], -lo[1], -lo[2]};
    for (const auto& v : back.vertices)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
    const std::size_t offset = buffer.size();
    buffer.insert(buffer.end(), blob.begin(), blob.end());
    buffer_views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", blob.size()}});
    accessors.push_back({{"componentType", 5126}, {"count", back.vertices.size()}, {"type", "VEC3"}, {"min", lo}, {"max", hi}});
    const std::size_t position = accessors.size() - 1;
    accessors.push_back({{"componentType", 5125}, {"count", back.faces.size() * 3}, {"type", "SCALAR"}});
    while (buffer.size() % 4) buffer.push_back(0);   // the next bufferView stays 4-byte aligned
    used_draco = true;
    return json{{"attributes", {{"POSITION", position}}}, {"indices", accessors.size() - 1}, {"material", material},
                {"mode", 4},
                {"extensions", {{"KHR_draco_mesh_compression",
                                 {{"bufferView", buffer_views.size() - 1}, {"attributes", {{"POSITION", 0}}}}}}}};
  };

  for (std::size_t p = 0; p < scene.parts.size(); ++p) {
    const auto& part = scene.parts[p];
    const std::string name = "part " + std::to_string(part.label) +
                             (part.primitive == idl::PartPrimitive::planar_patch ? " (planar patch)" : "");
    const auto material = add_material(part_colour(p), name);
    std::optional<json> primitive;
    if (options.draco) primitive = add_draco_primitive(part.mesh, material);
    if (!primitive) {
      const auto position = add_positions(part.mesh.vertices, [](const auto& v, int k) { return static_cast<float>(v[k]); });
      const std::size_t offset = buffer.size();
      for (const auto& t : part.mesh.triangles) {
        for (int k = 0; k < 3; ++k) put(buffer, static_cast<std::uint32_t>(t[k]));
      }
      buffer_views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", buffer.size() - offset}, {"target", 34963}});
      accessors.push_back({{"bufferView", buffer_views.size() - 1}, {"componentType", 5125},
                           {"count", part.mesh.triangles.size() * 3}, {"type", "SCALAR"}});
      primitive = json{{"attributes", {{"POSITION", position}}}, {"indices", accessors.size() - 1},
                       {"material", material}, {"mode", 4}};
    }
    meshes.push_back({{"name", name}, {"primitives", json::array({*primitive})}});
    nodes.push_back({{"name", name}, {"mesh", meshes.size() - 1}});
    scene_nodes.push_back(nodes.size() - 1);
  }
  if (!scene.unexplained_points.empty()) {
    const auto position = add_positions(scene.unexplained_points, [](const auto& v, int k) { return v[k]; });
    const auto material = add_material(kPointColour, "unexplained points");
    meshes.push_back({{"name", "unexplained points"},
                      {"primitives", {{{"attributes", {{"POSITION", position}}}, {"material", material}, {"mode", 0}}}}});
    nodes.push_back({{"name", "unexplained points"}, {"mesh", meshes.size() - 1}});
    scene_nodes.push_back(nodes.size() - 1);
  }
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "sfc-listen"}}},
              {"scene", 0},
              {"scenes", {{{"nodes", scene_nodes}}}},
              {"nodes", nodes},
              {"meshes", meshes},
              {"materials", materials},
              {"accessors", accessors},
              {"bufferViews", buffer_views},
              {"buffers", {{{"byteLength", buffer.size()},
                            {"uri", "data:application/octet-stream;base64," + base64(buffer)}}}}};
  // glTF forbids empty arrays: a report without parts or points is an empty scene.
  if (buffer.empty()) doc.erase("buffers");
  for (const char* key : {"nodes", "meshes", "materials", "accessors", "bufferViews"}) {
    if (doc[key].empty()) doc.erase(key);
  }
  if (scene_nodes.empty()) doc["scenes"] = json::array({json::object()});
  if (used_draco) {
    doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  }
  std::ofstream out = open_for_writing(path);
  out << doc.dump() << "\n";
  if (!out) throw std::runtime_error("writing '" + path.string() + "' failed");
}

}  // namespace sfc::listen
