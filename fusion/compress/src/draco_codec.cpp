#include "sfc/compress/draco_codec.hpp"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <draco/point_cloud/point_cloud_builder.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace sfc::compress {

void DracoOptions::validate() const {
  if (position_bits < 1 || position_bits > 30) {
    throw std::invalid_argument("DracoOptions: position_bits = " + std::to_string(position_bits) +
                                ". Violated constraint: 1 <= position_bits <= 30");
  }
  if (compression_level < 0 || compression_level > 10) {
    throw std::invalid_argument("DracoOptions: compression_level = " + std::to_string(compression_level) +
                                ". Violated constraint: 0 <= compression_level <= 10");
  }
}

namespace {

void check_finite(std::span<const Point> points, const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (float c : points[i]) {
      if (!std::isfinite(c)) {
        throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "] has a coordinate " +
                                    std::to_string(c) + ". Violated constraint: finite coordinates");
      }
    }
  }
}

std::vector<std::uint8_t> encode(const draco::PointCloud* cloud, const draco::Mesh* mesh, const DracoOptions& options) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, options.position_bits);
  const int speed = 10 - options.compression_level;
  encoder.SetSpeedOptions(speed, speed);
  draco::EncoderBuffer buffer;
  const draco::Status status =
      mesh != nullptr ? encoder.EncodeMeshToBuffer(*mesh, &buffer) : encoder.EncodePointCloudToBuffer(*cloud, &buffer);
  if (!status.ok()) throw DracoError("Draco encoding failed: " + status.error_msg_string());
  return {buffer.data(), buffer.data() + buffer.size()};
}

std::vector<Point> positions_of(const draco::PointCloud& cloud) {
  const draco::PointAttribute* att = cloud.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (att == nullptr) throw DracoError("Draco blob has no POSITION attribute");
  std::vector<Point> points(cloud.num_points());
  for (draco::PointIndex i(0); i < cloud.num_points(); ++i) {
    if (!att->ConvertValue<float, 3>(att->mapped_index(i), points[i.value()].data())) {
      throw DracoError("Draco blob: POSITION of point " + std::to_string(i.value()) + " is not 3 numbers");
    }
  }
  return points;
}

draco::EncodedGeometryType geometry_type(draco::DecoderBuffer* buffer) {
  auto type = draco::Decoder::GetEncodedGeometryType(buffer);
  if (!type.ok()) throw DracoError("not a Draco blob: " + type.status().error_msg_string());
  return type.value();
}

}  // namespace

std::vector<std::uint8_t> encode_points(std::span<const Point> points, const DracoOptions& options) {
  options.validate();
  if (points.empty()) throw std::invalid_argument("encode_points: no points. Violated constraint: at least one point");
  check_finite(points, "points");
  draco::PointCloudBuilder builder;
  builder.Start(static_cast<draco::PointIndex::ValueType>(points.size()));
  const int att = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  builder.SetAttributeValuesForAllPoints(att, points.data(), sizeof(Point));
  const std::unique_ptr<draco::PointCloud> cloud = builder.Finalize(false);
  return encode(cloud.get(), nullptr, options);
}

std::vector<Point> decode_points(std::span<const std::uint8_t> blob) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(blob.data()), blob.size());
  geometry_type(&buffer);
  draco::Decoder decoder;
  auto cloud = decoder.DecodePointCloudFromBuffer(&buffer);
  if (!cloud.ok()) throw DracoError("Draco decoding failed: " + cloud.status().error_msg_string());
  return positions_of(*cloud.value());
}

std::vector<std::uint8_t> encode_mesh(const TriangleMesh& mesh, const DracoOptions& options) {
  options.validate();
  if (mesh.vertices.empty() || mesh.faces.empty()) {
    throw std::invalid_argument("encode_mesh: " + std::to_string(mesh.vertices.size()) + " vertices, " +
                                std::to_string(mesh.faces.size()) +
                                " faces. Violated constraint: at least one vertex and one face");
  }
  check_finite(mesh.vertices, "vertices");
  const auto n = static_cast<std::uint32_t>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for (std::uint32_t v : mesh.faces[f]) {
      if (v >= n) {
        throw std::invalid_argument("encode_mesh: faces[" + std::to_string(f) + "] uses vertex " + std::to_string(v) +
                                    ". Violated constraint: vertex index < " + std::to_string(n));
      }
    }
  }
  draco::Mesh dmesh;
  dmesh.set_num_points(n);
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(Point), 0);
  const int att_id = dmesh.AddAttribute(position, true, n);
  draco::PointAttribute* att = dmesh.attribute(att_id);
  for (std::uint32_t i = 0; i < n; ++i) att->SetAttributeValue(draco::AttributeValueIndex(i), mesh.vertices[i].data());
  dmesh.SetNumFaces(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    dmesh.SetFace(draco::FaceIndex(static_cast<std::uint32_t>(f)),
                  {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  return encode(nullptr, &dmesh, options);
}

TriangleMesh decode_mesh(std::span<const std::uint8_t> blob) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(blob.data()), blob.size());
  if (geometry_type(&buffer) != draco::TRIANGULAR_MESH) {
    throw DracoError("Draco blob holds a point cloud, not a triangle mesh (use decode_points)");
  }
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) throw DracoError("Draco decoding failed: " + decoded.status().error_msg_string());
  const draco::Mesh& dmesh = *decoded.value();
  TriangleMesh mesh;
  mesh.vertices = positions_of(dmesh);
  mesh.faces.resize(dmesh.num_faces());
  for (draco::FaceIndex f(0); f < dmesh.num_faces(); ++f) {
    const auto& face = dmesh.face(f);
    mesh.faces[f.value()] = {face[0].value(), face[1].value(), face[2].value()};
  }
  return mesh;
}

double position_error_bound(double extent, int position_bits) {
  return 0.5 * extent / (std::ldexp(1.0, position_bits) - 1.0);
}

double bounding_extent(std::span<const Point> points) {
  if (points.empty()) return 0.0;
  Point lo = points[0], hi = points[0];
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  return std::max({double(hi[0]) - lo[0], double(hi[1]) - lo[1], double(hi[2]) - lo[2]});
}

}  // namespace sfc::compress
