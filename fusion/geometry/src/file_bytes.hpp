// Whole-file reading for the format readers: one read, then parsing from memory, so every error
// can point at an exact byte offset.
#pragma once

#include "sfc/geometry/geometry_io_error.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace sfc::geometry::detail {

inline std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GeometryIoError(path, "", "cannot open the file for reading (does it exist and is it readable?)");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw GeometryIoError(path, "", "read error");
  return bytes;
}

// Copies a scalar of `size` bytes stored in the given byte order into a host value.
template <class T>
T load_scalar(const char* p, bool big_endian) {
  T value;
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  constexpr std::uint16_t probe = 1;
  const bool host_big = *reinterpret_cast<const unsigned char*>(&probe) == 0;
  if (host_big != big_endian) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

// A value read from a file, narrowed without undefined behaviour: out of float's range it becomes
// +-infinity (what IEEE rounding gives), NaN stays NaN.
inline float to_float(double v) {
  constexpr double max = std::numeric_limits<float>::max();
  if (v > max) return std::numeric_limits<float>::infinity();
  if (v < -max) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}
// The int a label or an index holds, or nothing when the value is not a whole number in int's range.
inline std::optional<int> to_int(double v) {
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
    return std::nullopt;
  return static_cast<int>(v);
}

inline std::string byte_at(std::size_t offset) { return "byte " + std::to_string(offset); }
inline std::string line_at(std::size_t line) { return "line " + std::to_string(line); }

}  // namespace sfc::geometry::detail
