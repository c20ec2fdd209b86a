// Fuzz harness: the checked binary container of a scan directory's arrays (read_binary_array), read
// as each content kind in turn. Bad input is an InputError; nothing else may escape.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/range/binary_file.hpp"
#include "sfc/range/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sfc::fuzz::scratch().write("array.sfcb", data, size);
  for (auto kind : {sfc::range::ArrayKind::range_image, sfc::range::ArrayKind::poses, sfc::range::ArrayKind::part_ids,
                    sfc::range::ArrayKind::pixel_status, sfc::range::ArrayKind::calibration_table}) {
    try {
      const auto array = sfc::range::read_binary_array(path, kind);
      if (array.payload.size() != std::size_t{array.dims[0]} * array.dims[1] * array.dims[2] * element_size(array.type))
        __builtin_trap();  // the reader promises a payload that matches the dimensions
    } catch (const sfc::range::InputError&) {
    }
  }
  return 0;
}
