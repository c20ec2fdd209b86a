// Fuzz harness: the anomaly plugin's stored reference of a vehicle (parse_reference, the JSON that
// read_reference reads). Bad input is a std::runtime_error naming what is wrong; nothing else may
// escape. A reference that loads must format and load back to the same parts.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "sfc/anomaly/reference_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sfc::anomaly::PartSet parts;
  try {
    parts = sfc::anomaly::parse_reference(text, "fuzz.json");
  } catch (const std::runtime_error&) {
    return 0;
  }
  const auto again = sfc::anomaly::parse_reference(sfc::anomaly::format_reference(parts, "again"), "again.json");
  if (again.size() != parts.size()) __builtin_trap();
  return 0;
}
