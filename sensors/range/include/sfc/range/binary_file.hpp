// BinaryArrayFile: the checked container every large array of a scan directory is stored in.
//
// A 48-byte little-endian header (magic, format version, content kind, element type, three
// dimensions, an auxiliary word, payload size, CRC-32 of the payload, CRC-32 of the header) and
// the payload. Reading checks every field, so a truncated, corrupt or mismatched file gives an
// InputError naming the file and what is wrong instead of garbage. Layout: docs/scan-format.md.
//
//   sfc::range::BinaryArray a{sfc::range::ArrayKind::range_image, sfc::range::ElementType::u16,
//                             {512, 10, 1}, 0xFFFF, bytes};
//   sfc::range::write_binary_array("range.sfcb", a);
//   auto back = sfc::range::read_binary_array("range.sfcb", sfc::range::ArrayKind::range_image);
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sfc::range {

inline constexpr std::uint16_t kBinaryFormatVersion = 1;
inline constexpr std::size_t kBinaryHeaderSize = 48;

enum class ArrayKind : std::uint32_t {
  range_image = 1,      // u16, {columns, profiles, 1}, aux = no-measurement code
  poses = 2,            // f64, {7, profiles, 1}: tx ty tz qx qy qz qw (sensor -> world)
  part_ids = 3,         // u16, {columns, profiles, 1}, 0 = no part
  pixel_status = 4,     // u8,  {columns, profiles, 1}, sfc::range::PixelStatus
  calibration_table = 5 // f32, {2, bins, columns}: (x, z) per column and bin
};
enum class ElementType : std::uint16_t { u8 = 1, u16 = 2, f32 = 3, f64 = 4 };

std::size_t element_size(ElementType type);
std::string to_string(ArrayKind kind);

struct BinaryArray {
  ArrayKind kind = ArrayKind::range_image;
  ElementType type = ElementType::u16;
  std::array<std::uint32_t, 3> dims{0, 0, 0};
  std::uint32_t aux = 0;
  std::vector<std::uint8_t> payload;  // little-endian elements
};

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

void write_binary_array(const std::filesystem::path& file, const BinaryArray& array);
// Throws InputError unless the file holds a well-formed array of `expected` kind.
BinaryArray read_binary_array(const std::filesystem::path& file, ArrayKind expected);

}  // namespace sfc::range
