// The XCDR byte layout of sfc::report::SuperquadricReport, written and read straight from and to
// the C++ value (sfc::idl::SuperquadricReport), without Cyclone's generic serializer and without
// the idlc C struct in between. Used by the report topic's own Cyclone sertype (report_sertype.cpp).
//
// A serialized sample is what travels in an RTPS DATA submessage: a 4-byte encapsulation header
// (identifier, big-endian u16; options, big-endian u16 whose 2 low bits count the padding added
// at the end to reach a multiple of 4) followed by the body. We write what Cyclone's idlc path
// writes for this @final type, byte for byte: CDR_LE, XCDR1 (8-byte types aligned to 8 relative to
// the body's start), zero padding. We read CDR_LE/CDR_BE (XCDR1) and CDR2_LE/CDR2_BE (plain XCDR2:
// 8-byte types aligned to 4, a DHEADER before the sequence of parts), checking every length
// against what is left, so a truncated or forged sample is a MalformedSample naming the field,
// its offset and the constraint, never a read past the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sfc/idl/c_conversion.hpp"
#include "sfc/idl/types.hpp"

namespace sfc::dds::detail {

// RTPS encapsulation identifiers (the first two bytes of a serialized sample).
inline constexpr std::uint16_t kCdrBe = 0x0000, kCdrLe = 0x0001, kCdr2Be = 0x0006, kCdr2Le = 0x0007;
inline constexpr std::size_t kEncapsulationSize = 4;

// Bytes encode_report() writes for `report` (header and final padding included; a multiple of 4).
std::size_t encoded_report_size(const idl::SuperquadricReport& report);
// Writes the serialized sample into out[0, encoded_report_size(report)). `part_count` is the value
// of the part_count field, which the C++ value does not carry (it is parts.size() for a proper
// report; write_wire forwards whatever a C struct says).
void encode_report(const idl::SuperquadricReport& report, std::uint32_t part_count, unsigned char* out);

// The same for a key-only sample (dispose / unregister): the header and brick_id.
std::size_t encoded_report_key_size(std::string_view brick_id);
void encode_report_key(std::string_view brick_id, unsigned char* out);

// Where the key of a serialized sample (data or key-only: brick_id comes first in both) is.
struct KeyLocation {
  bool valid = false;           // false: no readable key (the sample is reported on take)
  std::uint32_t offset = 0;     // of brick_id's characters (after its length), from the sample's start
  std::uint32_t length = 0;     // brick_id's serialized length, its terminating NUL included
};
// Cheap: reads the header and brick_id's length only.
KeyLocation find_report_key(const unsigned char* sample, std::size_t size);

// Decodes a serialized data sample into `into`, reusing its strings' and vectors' storage, and
// checks part_count == length(parts) as idl::from_wire does (the other report-format rules are
// idl::validate's). Throws idl::MalformedSample; `into` is then partly overwritten.
void decode_report(const unsigned char* sample, std::size_t size, idl::SuperquadricReport& into);
// Only brick_id, from a data or key-only sample; false when it cannot be read.
bool decode_report_key(const unsigned char* sample, std::size_t size, std::string& brick_id);

// The DDSI key hash of a report instance as Cyclone 0.10 computes it for the idlc type: the
// big-endian XCDR serialization of brick_id (u32 length incl. NUL, the characters, NUL), as is
// and zero-padded when it fits in 16 bytes and `force_md5` is false, otherwise its MD5 (the
// XTypes rule for a key that can exceed 16 bytes, as brick_id can, is "always MD5": Cyclone asks
// for that with force_md5). `key` holds the serialized characters, NUL included (KeyLocation's length).
void report_keyhash(const unsigned char* key, std::uint32_t length, bool force_md5, unsigned char out[16]);

}  // namespace sfc::dds::detail
