// Fuzz harness: organized PLY scans (is_ply_range_grid, read_ply_range_grid). Bad input is an
// InputError; nothing else may escape. A grid that loads must have num_rows x num_cols cells.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/range/input_error.hpp"
#include "sfc/range/ply_range_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = sfc::fuzz::scratch().write("scan.ply", data, size);
  (void)sfc::range::is_ply_range_grid(path);
  try {
    const sfc::range::RangeGridScan scan = sfc::range::read_ply_range_grid(path);
    const auto& grid = scan.points;
    for (std::size_t row = 0; row < grid.height; ++row)
      for (std::size_t column = 0; column < grid.width; ++column)
        if (grid.is_valid(column, row)) (void)grid.point(column, row);
  } catch (const sfc::range::InputError&) {
  }
  return 0;
}
