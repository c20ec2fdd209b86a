// GeometryIoError: the one exception every geometry reader and writer throws for input a user can
// get wrong (a truncated download, a header that lies about its counts, an unwritable path).
//
// The message always names the file, the place (header line, data line or byte offset) and what a
// valid file would have had there, so the user can fix the file without reading our code:
//
//   try { auto cloud = sfc::geometry::read_points("scan.pcd"); }
//   catch (const sfc::geometry::GeometryIoError& e) {
//     // e.what(): "scan.pcd: byte 1187: file ends inside point 96 of 100; DATA binary needs
//     //            100 points x 12 bytes = 1200 bytes after the header, the file has 1151"
//   }
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace sfc::geometry {

class GeometryIoError : public std::runtime_error {
 public:
  GeometryIoError(std::filesystem::path file, std::string where, const std::string& what)
      : std::runtime_error(file.string() + ": " + (where.empty() ? std::string() : where + ": ") + what),
        file_(std::move(file)),
        where_(std::move(where)) {}

  const std::filesystem::path& file() const noexcept { return file_; }
  // "line 7", "byte 1187" or empty when the problem concerns the whole file.
  const std::string& where() const noexcept { return where_; }

 private:
  std::filesystem::path file_;
  std::string where_;
};

}  // namespace sfc::geometry
