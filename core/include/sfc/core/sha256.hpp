// SHA-256 of a file, as lowercase hex: the pin a manifest may set on a plugin.
//
//   if (sha256_file_hex(path) != pin) refuse(...);
#pragma once

#include <filesystem>
#include <string>

namespace sfc::core {

// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace sfc::core
