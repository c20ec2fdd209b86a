#include "fuzz_support.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace sfc::fuzz {
namespace {

constexpr std::string_view open_mark = "==> ";
constexpr std::string_view close_mark = " <==";

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > 64 || name.front() == '/' || name.back() == '/') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '/' || c == '-')) return false;
  return name.find("..") == std::string_view::npos && name.find("//") == std::string_view::npos;
}

// The name of the marker line starting at `at`, or empty if the line is no marker.
std::string_view marker_at(std::string_view text, std::size_t at, std::size_t& line_end) {
  line_end = text.find('\n', at);
  if (line_end == std::string_view::npos) line_end = text.size();
  std::string_view line = text.substr(at, line_end - at);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (!line.starts_with(open_mark) || !line.ends_with(close_mark) ||
      line.size() < open_mark.size() + close_mark.size())
    return {};
  std::string_view name = line.substr(open_mark.size(), line.size() - open_mark.size() - close_mark.size());
  return valid_name(name) ? name : std::string_view{};
}

void put(std::vector<File>& files, std::string_view name, std::string_view bytes) {
  for (auto& f : files)
    if (f.name == name) {
      f.bytes = std::string(bytes);
      return;
    }
  files.push_back({std::string(name), std::string(bytes)});
}

}  // namespace

std::vector<File> split_files(const std::uint8_t* data, std::size_t size, std::string_view first_name) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<File> files;
  std::string_view name = first_name;
  std::size_t content_start = 0;
  std::size_t line_start = 0;
  while (line_start <= text.size()) {
    std::size_t line_end = 0;
    const std::string_view marker = line_start < text.size() ? marker_at(text, line_start, line_end) : std::string_view{};
    if (!marker.empty()) {
      // The newline before the marker belongs to neither file.
      const std::size_t content_end = line_start > content_start ? line_start - 1 : content_start;
      if (line_start > 0 || content_end > content_start)
        put(files, name, text.substr(content_start, content_end - content_start));
      name = marker;
      content_start = std::min(line_end + 1, text.size());
    }
    const std::size_t next = text.find('\n', line_start);
    if (next == std::string_view::npos) break;
    line_start = next + 1;
  }
  put(files, name, text.substr(std::min(content_start, text.size())));
  return files;
}

ScratchDir::ScratchDir() {
  std::filesystem::path base = std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                                         : std::filesystem::temp_directory_path();
  std::string pattern = (base / "sfc-fuzz-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a scratch directory in " + base.string());
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void ScratchDir::clear() {
  for (const auto& entry : std::filesystem::directory_iterator(path_)) std::filesystem::remove_all(entry.path());
}

void ScratchDir::replace(const std::vector<File>& files) {
  clear();
  for (const auto& f : files) {
    const std::filesystem::path p = path_ / f.name;
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (std::filesystem::is_directory(p)) continue;  // "a" and "a/b" both named: the directory wins
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
  }
}

std::filesystem::path ScratchDir::write(std::string_view name, const std::uint8_t* data, std::size_t size) {
  clear();
  const std::filesystem::path p = path_ / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

ScratchDir& scratch() {
  static ScratchDir dir;
  return dir;
}

}  // namespace sfc::fuzz
