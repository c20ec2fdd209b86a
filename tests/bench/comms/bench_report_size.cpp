// How small a superquadric report is against the mesh it replaces, and what Draco costs and saves
// when geometry has to travel too.
//   bench_comms_report_size [--vertices N]      (default 125000, the seed paper's mesh)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/geometric_error.hpp"
#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "superquadric_reports.hpp"

using namespace sfc;
using Clock = std::chrono::steady_clock;

namespace {

// An undercarriage-like height field over 2.0 x 1.5 m with ~n vertices, as a grid mesh.
compress::TriangleMesh undercarriage(std::size_t n) {
  const auto nx = static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(n) * 4.0 / 3.0)));
  const auto ny = static_cast<std::uint32_t>(std::ceil(static_cast<double>(n) / nx));
  compress::TriangleMesh mesh;
  for (std::uint32_t j = 0; j < ny; ++j) {
    for (std::uint32_t i = 0; i < nx; ++i) {
      const float x = 2.0F * static_cast<float>(i) / static_cast<float>(nx - 1);
      const float y = 1.5F * static_cast<float>(j) / static_cast<float>(ny - 1);
      const float pipe = 0.08F * std::exp(-50.0F * (y - 0.75F) * (y - 0.75F));
      mesh.vertices.push_back({x, y, 0.3F + pipe + 0.02F * std::sin(9.0F * x) * std::cos(7.0F * y)});
    }
  }
  for (std::uint32_t j = 0; j + 1 < ny; ++j) {
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i;
      mesh.faces.push_back({a, a + 1, a + nx});
      mesh.faces.push_back({a + 1, a + nx + 1, a + nx});
    }
  }
  return mesh;
}

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

}  // namespace

int main(int argc, char** argv) {
  std::size_t vertices = 125000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--vertices") == 0) vertices = std::stoul(argv[i + 1]);
  }
  const auto mesh = undercarriage(vertices);
  const double vertex_bytes = static_cast<double>(mesh.vertices.size()) * 12.0;
  const double mesh_bytes = vertex_bytes + static_cast<double>(mesh.faces.size()) * 12.0;

  const auto report = test::superquadric_report(1, 0);
  const auto encoded = idl::encode(report);
  const double parameter_bytes = 4 * 30.0 + 15 * 8.0;   // codes + the quantization table
  std::printf("superquadric report, 4 parts, no points\n");
  std::printf("  parameters: %.0f B quantized (60 floats = 240 B), whole report %zu B\n", parameter_bytes, encoded.size());
  std::printf("  raw mesh: %zu vertices (%.0f floats, %.0f B), %zu faces, %.0f B with faces\n", mesh.vertices.size(),
              vertex_bytes / 4, vertex_bytes, mesh.faces.size(), mesh_bytes);
  std::printf("  ratio vertex floats / 60 floats: %.0f x; raw mesh / whole report: %.0f x\n", vertex_bytes / 240.0,
              mesh_bytes / static_cast<double>(encoded.size()));

  const auto q = compress::quantize(test::exhaust_parts());
  std::printf("  quantization bound (step/2): size %.2g m, epsilon %.2g, angle %.2g rad, translation %.2g m\n",
              q.table.error_bound(0), q.table.error_bound(3), q.table.error_bound(6), q.table.error_bound(8));

  const double extent = compress::bounding_extent(mesh.vertices);
  for (int bits : {11, 14}) {
    auto t = Clock::now();
    const auto blob = compress::encode_mesh(mesh, {.position_bits = bits});
    const double encode_ms = ms_since(t);
    t = Clock::now();
    const auto back = compress::decode_mesh(blob);
    const double decode_ms = ms_since(t);
    const auto e = compress::geometric_error(mesh.vertices, back.vertices);
    std::printf("draco mesh %2d bits: %zu B, %.1f x smaller than raw, max error %.3g mm (bound %.3g mm), rms %.3g mm, "
                "encode %.0f ms, decode %.0f ms\n",
                bits, blob.size(), mesh_bytes / static_cast<double>(blob.size()), 1e3 * e.max,
                1e3 * std::sqrt(3.0) * compress::position_error_bound(extent, bits), 1e3 * e.rms, encode_ms, decode_ms);
  }
  for (int bits : {11, 14}) {
    auto t = Clock::now();
    const auto blob = compress::encode_points(mesh.vertices, {.position_bits = bits});
    const double encode_ms = ms_since(t);
    const auto back = compress::decode_points(blob);
    const auto e = compress::geometric_error(mesh.vertices, back);
    std::printf("draco points %2d bits: %zu B, %.1f x smaller than raw points, max error %.3g mm, encode %.0f ms\n", bits,
                blob.size(), vertex_bytes / static_cast<double>(blob.size()), 1e3 * e.max, encode_ms);
  }
  return 0;
}
