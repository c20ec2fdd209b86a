#include "sfc/range/binary_file.hpp"

#include "sfc/range/input_error.hpp"

#include <zlib.h>

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace sfc::range {
namespace {

constexpr std::uint8_t kMagic[8] = {'S', 'F', 'C', 'B', 0x0D, 0x0A, 0x1A, 0x0A};

void put16(std::uint8_t* p, std::uint16_t v) { p[0] = v & 0xFF; p[1] = v >> 8; }
void put32(std::uint8_t* p, std::uint32_t v) { for (int i = 0; i < 4; ++i) p[i] = (v >> (8 * i)) & 0xFF; }
void put64(std::uint8_t* p, std::uint64_t v) { for (int i = 0; i < 8; ++i) p[i] = (v >> (8 * i)) & 0xFF; }
std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
std::uint64_t get64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::string hex(std::uint32_t v) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%08x", v);
  return buffer;
}

bool valid_type(std::uint16_t t) { return t >= 1 && t <= 4; }
bool valid_kind(std::uint32_t k) { return k >= 1 && k <= 5; }

}  // namespace

std::size_t element_size(ElementType type) {
  switch (type) {
    case ElementType::u8: return 1;
    case ElementType::u16: return 2;
    case ElementType::f32: return 4;
    case ElementType::f64: return 8;
  }
  return 0;
}

std::string to_string(ArrayKind kind) {
  switch (kind) {
    case ArrayKind::range_image: return "range image";
    case ArrayKind::poses: return "poses";
    case ArrayKind::part_ids: return "part ids";
    case ArrayKind::pixel_status: return "pixel status";
    case ArrayKind::calibration_table: return "calibration table";
  }
  return "unknown kind " + std::to_string(static_cast<std::uint32_t>(kind));
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  // zlib takes uInt lengths; feed large payloads in pieces.
  uLong c = crc;
  while (size > 0) {
    const uInt n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    c = ::crc32(c, data, n);
    data += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(c);
}

void write_binary_array(const std::filesystem::path& file, const BinaryArray& a) {
  assert(a.payload.size() == std::size_t{a.dims[0]} * a.dims[1] * a.dims[2] * element_size(a.type));
  std::uint8_t h[kBinaryHeaderSize] = {};
  std::memcpy(h, kMagic, 8);
  put16(h + 8, kBinaryFormatVersion);
  put16(h + 10, static_cast<std::uint16_t>(a.type));
  put32(h + 12, static_cast<std::uint32_t>(a.kind));
  put32(h + 16, a.dims[0]);
  put32(h + 20, a.dims[1]);
  put32(h + 24, a.dims[2]);
  put32(h + 28, a.aux);
  put64(h + 32, a.payload.size());
  put32(h + 40, crc32(a.payload.data(), a.payload.size()));
  put32(h + 44, crc32(h, 44));
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(h), sizeof h);
  out.write(reinterpret_cast<const char*>(a.payload.data()), static_cast<std::streamsize>(a.payload.size()));
  if (!out) throw std::runtime_error(file.string() + ": cannot write the file");
}

BinaryArray read_binary_array(const std::filesystem::path& file, ArrayKind expected) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, 0, "cannot open the file for reading");
  std::uint8_t h[kBinaryHeaderSize];
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got < 8 || std::memcmp(h, kMagic, 8) != 0)
    throw InputError(file, 0, 0, "not an SFC binary array: the first 8 bytes are not the magic "
                                 "'SFCB\\r\\n\\x1a\\n' (is this the right file, or was it transferred in text mode?)");
  if (got < kBinaryHeaderSize)
    throw InputError(file, 0, 0, "truncated header: " + std::to_string(got) + " of " +
                                     std::to_string(kBinaryHeaderSize) + " bytes");
  const std::uint16_t version = get16(h + 8);
  if (version != kBinaryFormatVersion)
    throw InputError(file, 0, 0, "format version " + std::to_string(version) +
                                     " is not supported; this reader understands version " +
                                     std::to_string(kBinaryFormatVersion));
  if (crc32(h, 44) != get32(h + 44))
    throw InputError(file, 0, 0, "corrupt header: its CRC-32 is " + hex(crc32(h, 44)) +
                                     ", the header says " + hex(get32(h + 44)));
  BinaryArray a;
  const std::uint16_t type = get16(h + 10);
  const std::uint32_t kind = get32(h + 12);
  if (!valid_type(type)) throw InputError(file, 0, 0, "unknown element type " + std::to_string(type) + " (valid: 1 to 4)");
  if (!valid_kind(kind)) throw InputError(file, 0, 0, "unknown content kind " + std::to_string(kind) + " (valid: 1 to 5)");
  a.type = static_cast<ElementType>(type);
  a.kind = static_cast<ArrayKind>(kind);
  if (a.kind != expected)
    throw InputError(file, 0, 0, "holds " + to_string(a.kind) + ", expected " + to_string(expected));
  a.dims = {get32(h + 16), get32(h + 20), get32(h + 24)};
  a.aux = get32(h + 28);
  const std::uint64_t size = get64(h + 32);
  const std::uint64_t expected_size =
      std::uint64_t{a.dims[0]} * a.dims[1] * a.dims[2] * element_size(a.type);
  if (size != expected_size)
    throw InputError(file, 0, 0, "payload size " + std::to_string(size) + " does not match dimensions " +
                                     std::to_string(a.dims[0]) + " x " + std::to_string(a.dims[1]) + " x " +
                                     std::to_string(a.dims[2]) + " (" + std::to_string(expected_size) + " bytes)");
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(file, ec);
  if (!ec && file_size < kBinaryHeaderSize + size)
    throw InputError(file, 0, 0, "truncated: the header promises " + std::to_string(size) +
                                     " payload bytes, the file has " + std::to_string(file_size - kBinaryHeaderSize));
  if (!ec && file_size > kBinaryHeaderSize + size)
    throw InputError(file, 0, 0, std::to_string(file_size - kBinaryHeaderSize - size) +
                                     " unexpected bytes after the payload");
  a.payload.resize(size);
  in.read(reinterpret_cast<char*>(a.payload.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uint64_t>(in.gcount()) != size)
    throw InputError(file, 0, 0, "truncated: read " + std::to_string(in.gcount()) + " of " +
                                     std::to_string(size) + " payload bytes");
  const std::uint32_t crc = crc32(a.payload.data(), a.payload.size());
  if (crc != get32(h + 40))
    throw InputError(file, 0, 0, "corrupt payload: its CRC-32 is " + hex(crc) + ", the header says " +
                                     hex(get32(h + 40)));
  return a;
}

}  // namespace sfc::range
