// What the fuzz harnesses share: a scratch directory for parsers that read files, and a way to
// carry several files in one fuzz input.
//
// A harness (LLVMFuzzerTestOneInput) feeds one input to one parser and lets through only the
// error the parser documents for bad input (InputError, GeometryIoError, ManifestError, ...);
// anything else that escapes, and every sanitizer report, is a crash. Parsers that take a path get
// their bytes through ScratchDir; parsers that read several files (a scan directory, a calibration
// with its lookup table) get them from one input split by split_files():
//
//   ==> scan.yaml <==            the first file's name may be left out: it is then `first_name`
//   sfc_scan: 1
//   ==> pass-0/range.sfcb <==
//   ...bytes...
//
//   auto files = sfc::fuzz::split_files(data, size, "scan.yaml");
//   sfc::fuzz::ScratchDir& dir = sfc::fuzz::scratch();
//   dir.replace(files);                 // exactly these files, nothing left from the last input
//   sfc::range::read_scan(dir.path());
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sfc::fuzz {

struct File {
  std::string name;  // relative, may name a subdirectory ("pass-0/range.sfcb")
  std::string bytes;
};

// Splits an input at lines "==> NAME <==" (NAME: 1 to 64 of [A-Za-z0-9._/-], not absolute, no "..");
// a line that is not such a marker is content. The bytes before the first marker are `first_name`.
// The newline before a marker ends the file before it and is not part of it. A name given twice
// keeps its last content.
std::vector<File> split_files(const std::uint8_t* data, std::size_t size, std::string_view first_name);

// A directory of the process's own, in /dev/shm when it exists (no disk writes at 10^4 inputs/s),
// removed at exit.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Empties the directory and writes `files` into it.
  void replace(const std::vector<File>& files);
  // Empties the directory and writes one file; returns its path.
  std::filesystem::path write(std::string_view name, const std::uint8_t* data, std::size_t size);

 private:
  void clear();
  std::filesystem::path path_;
};

ScratchDir& scratch();

}  // namespace sfc::fuzz
