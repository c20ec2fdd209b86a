// Fuzz harness: a calibration file (load_calibration_file) with its lookup table's binary side file.
// The input is calibration.yaml, optionally followed by "==> NAME <==" and the side file the YAML
// names. Bad input is an InputError; nothing else may escape. A loaded calibration must answer
// to_plane() for every column at the codes around its bins.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/range/calibration.hpp"
#include "sfc/range/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& dir = sfc::fuzz::scratch();
  dir.replace(sfc::fuzz::split_files(data, size, "calibration.yaml"));
  try {
    const auto file = sfc::range::load_calibration_file(dir.path() / "calibration.yaml");
    const auto& cal = file.calibration;
    const int step = cal.columns() > 64 ? cal.columns() / 64 : 1;
    for (int column = 0; column < cal.columns(); column += step)
      for (int code : {0, 1, cal.codes_per_bin() * (cal.bins() - 1), cal.codes_per_bin() * cal.bins(), 0xFFFF})
        (void)cal.to_plane(column, static_cast<std::uint16_t>(code));
  } catch (const sfc::range::InputError&) {
  }
  return 0;
}
