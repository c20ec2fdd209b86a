// Fuzz harness: 16-bit range images, PNG (read_png16, through libpng) and binary PGM (read_pgm16). An
// input that starts with PNG's signature byte is read as a .png, anything else as a .pgm. Bad input
// is an InputError; nothing else may escape.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/range/image_files.hpp"
#include "sfc/range/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool png = size > 0 && data[0] == 0x89;
  const auto path = sfc::fuzz::scratch().write(png ? "image.png" : "image.pgm", data, size);
  try {
    const sfc::range::RangeImage image = sfc::range::read_range_image(path);
    if (image.codes().size() != image.width() * image.profiles()) __builtin_trap();
  } catch (const sfc::range::InputError&) {
  }
  return 0;
}
