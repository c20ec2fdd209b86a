// A compact, versioned byte encoding of the report values, for storing them outside DDS (the disk
// spool keeps unacknowledged reports in it across restarts).
//
// Layout: the 4-byte magic "SFCR", a u16 format version (1), a u16 type tag, then the fields in
// IDL order, little-endian; strings and byte payloads are a u32 length followed by the bytes,
// sequences a u32 count followed by the elements. decode() checks every length against the bytes
// left and validates the result, so a truncated or foreign buffer fails with MalformedSample
// rather than yielding a half-read value.
//
//   std::vector<std::uint8_t> bytes = sfc::idl::encode(report);
//   auto again = sfc::idl::decode<sfc::idl::SuperquadricReport>(bytes);
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sfc/idl/types.hpp"

namespace sfc::idl {

enum class TypeTag : std::uint16_t { superquadric_report = 1, alarm = 2, brick_health = 3, geometry_blob = 4 };

std::vector<std::uint8_t> encode(const SuperquadricReport& value);
std::vector<std::uint8_t> encode(const Alarm& value);
std::vector<std::uint8_t> encode(const BrickHealth& value);
std::vector<std::uint8_t> encode(const GeometryBlob& value);

// The type tag of an encoded buffer; throws MalformedSample when the header is not ours.
TypeTag encoded_type(std::span<const std::uint8_t> bytes);

template <class T>
T decode(std::span<const std::uint8_t> bytes);

template <> SuperquadricReport decode<SuperquadricReport>(std::span<const std::uint8_t> bytes);
template <> Alarm decode<Alarm>(std::span<const std::uint8_t> bytes);
template <> BrickHealth decode<BrickHealth>(std::span<const std::uint8_t> bytes);
template <> GeometryBlob decode<GeometryBlob>(std::span<const std::uint8_t> bytes);

}  // namespace sfc::idl
