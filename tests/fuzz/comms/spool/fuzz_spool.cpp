// Fuzz harness: the uplink's disk spool as a crash or a bad disk leaves it: record files, temporary
// files and the high-water mark, carried in one input ("==> 00000000000000000007.rec <==", ...; the
// first file is record 1). Opening recovers (corrupt records are removed and counted), every kept
// record reads back, its payload is decoded as the uplink decodes it, and a new record gets a
// sequence number past every one seen. SpoolError and MalformedSample are the documented refusals;
// nothing else may escape.
#include <cstdint>

#include "fuzz_support.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "sfc/idl/c_conversion.hpp"
#include "sfc/spool/spool.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& dir = sfc::fuzz::scratch();
  dir.replace(sfc::fuzz::split_files(data, size, "00000000000000000001.rec"));
  try {
    sfc::spool::Spool spool({.directory = dir.path(), .max_records = 64, .max_bytes = 1 << 20, .durable = false});
    const auto pending = spool.pending();
    for (std::uint64_t sequence : pending) {
      const auto payload = spool.read(sequence);
      try {
        switch (sfc::idl::encoded_type(payload)) {
          case sfc::idl::TypeTag::superquadric_report: (void)sfc::idl::decode<sfc::idl::SuperquadricReport>(payload); break;
          case sfc::idl::TypeTag::alarm: (void)sfc::idl::decode<sfc::idl::Alarm>(payload); break;
          case sfc::idl::TypeTag::brick_health: (void)sfc::idl::decode<sfc::idl::BrickHealth>(payload); break;
          case sfc::idl::TypeTag::geometry_blob: (void)sfc::idl::decode<sfc::idl::GeometryBlob>(payload); break;
        }
      } catch (const sfc::idl::MalformedSample&) {
      }
    }
    const std::uint8_t payload[] = {1, 2, 3};
    const std::uint64_t next = spool.append(payload);
    if (!pending.empty() && next <= pending.back()) __builtin_trap();  // a sequence number reused
    if (spool.read(next).size() != sizeof payload) __builtin_trap();
  } catch (const sfc::spool::SpoolError&) {
  }
  return 0;
}
