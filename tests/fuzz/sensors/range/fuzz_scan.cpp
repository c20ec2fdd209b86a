// Fuzz harness: a scan directory (read_scan): scan.yaml, its calibration and every pass's arrays, all
// carried in one input ("==> calibration.yaml <==", "==> pass-0/range.sfcb <==", ...). Bad input is
// an InputError; nothing else may escape.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/range/input_error.hpp"
#include "sfc/range/scan_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& dir = sfc::fuzz::scratch();
  dir.replace(sfc::fuzz::split_files(data, size, "scan.yaml"));
  try {
    const sfc::range::Scan scan = sfc::range::read_scan(dir.path());
    for (const auto& pass : scan.passes)
      if (pass.poses.size() != pass.range.profiles() ||
          pass.range.codes().size() != pass.range.width() * pass.range.profiles())
        __builtin_trap();  // read_scan promises one pose per profile and a full image
  } catch (const sfc::range::InputError&) {
  }
  return 0;
}
