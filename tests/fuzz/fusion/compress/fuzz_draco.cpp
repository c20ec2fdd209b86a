// Fuzz harness: Draco blobs as a GeometryBlob carries them over DDS (decode_points, decode_mesh), the
// bytes a listener decodes from any publisher. Bad input is a DracoError; nothing else may escape.
// A decoded mesh's faces must index its vertices.
#include <cstdint>
#include <span>

#include "sfc/compress/draco_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> blob(data, size);
  try {
    (void)sfc::compress::decode_points(blob);
  } catch (const sfc::compress::DracoError&) {
  }
  try {
    const auto mesh = sfc::compress::decode_mesh(blob);
    for (const auto& face : mesh.faces)
      for (auto v : face)
        if (v >= mesh.vertices.size()) __builtin_trap();
  } catch (const sfc::compress::DracoError&) {
  }
  return 0;
}
