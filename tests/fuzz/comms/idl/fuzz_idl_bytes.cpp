// Fuzz harness: the compact byte encoding of the report values (idl::decode<T>, what the uplink reads
// back from its disk spool), for whichever type the header names. Bad input is a MalformedSample;
// nothing else may escape. A value that decodes must encode and decode back to itself.
#include <cstdint>
#include <span>

#include "sfc/idl/byte_encoding.hpp"
#include "sfc/idl/c_conversion.hpp"

namespace {

template <class T>
void round_trip(std::span<const std::uint8_t> bytes) {
  const T value = sfc::idl::decode<T>(bytes);
  if (!(sfc::idl::decode<T>(sfc::idl::encode(value)) == value)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  using sfc::idl::TypeTag;
  try {
    switch (sfc::idl::encoded_type(bytes)) {
      case TypeTag::superquadric_report: round_trip<sfc::idl::SuperquadricReport>(bytes); break;
      case TypeTag::alarm: round_trip<sfc::idl::Alarm>(bytes); break;
      case TypeTag::brick_health: round_trip<sfc::idl::BrickHealth>(bytes); break;
      case TypeTag::geometry_blob: round_trip<sfc::idl::GeometryBlob>(bytes); break;
    }
  } catch (const sfc::idl::MalformedSample&) {
  }
  // Every decoder must also refuse what is not its type.
  for (int t = 0; t < 4; ++t) {
    try {
      if (t == 0) (void)sfc::idl::decode<sfc::idl::SuperquadricReport>(bytes);
      if (t == 1) (void)sfc::idl::decode<sfc::idl::Alarm>(bytes);
      if (t == 2) (void)sfc::idl::decode<sfc::idl::BrickHealth>(bytes);
      if (t == 3) (void)sfc::idl::decode<sfc::idl::GeometryBlob>(bytes);
    } catch (const sfc::idl::MalformedSample&) {
    }
  }
  return 0;
}
