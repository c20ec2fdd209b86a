#include "sfc/spool/spool.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>

#include "sfc/spool/crc32.hpp"

namespace sfc::spool {
namespace {

constexpr std::array<std::uint8_t, 4> kMagic = {'S', 'F', 'C', 'S'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderSize = 4 + 4 + 8 + 4 + 4;
constexpr const char* kRecordSuffix = ".rec";
constexpr const char* kTempSuffix = ".tmp";
constexpr const char* kHighWaterMark = "high-water-mark";

std::string errno_text() { return std::strerror(errno); }

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
std::uint64_t get_le(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

void fsync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw SpoolError("spool: cannot open directory '" + dir.string() + "' to fsync it: " + errno_text());
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw SpoolError("spool: fsync of directory '" + dir.string() + "' failed: " + errno_text());
}

// Writes `bytes` to `path` through a temporary file so that `path` is either old or new, never torn.
void write_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes, bool durable) {
  const std::filesystem::path temp = path.string() + kTempSuffix;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw SpoolError("spool: cannot create '" + temp.string() + "': " + errno_text());
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = errno_text();
      ::close(fd);
      ::unlink(temp.c_str());
      throw SpoolError("spool: writing '" + temp.string() + "' failed: " + why + " (disk full?)");
    }
    done += static_cast<std::size_t>(n);
  }
  if (durable && ::fsync(fd) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    ::unlink(temp.c_str());
    throw SpoolError("spool: fsync of '" + temp.string() + "' failed: " + why);
  }
  ::close(fd);
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(temp.c_str());
    throw SpoolError("spool: renaming '" + temp.string() + "' into place failed: " + why);
  }
  if (durable) fsync_directory(path.parent_path());
}

std::vector<std::uint8_t> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Checks a record file's bytes; returns an empty string when it is intact, else what is wrong.
std::string verify(const std::vector<std::uint8_t>& bytes, std::uint64_t expected_sequence) {
  if (bytes.size() < kHeaderSize) return "header truncated (" + std::to_string(bytes.size()) + " bytes)";
  if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) return "bad magic";
  if (get_le(bytes.data() + 4, 4) != kVersion) return "unknown format version " + std::to_string(get_le(bytes.data() + 4, 4));
  const std::uint64_t sequence = get_le(bytes.data() + 8, 8);
  if (sequence != expected_sequence) return "holds sequence " + std::to_string(sequence);
  const std::uint64_t length = get_le(bytes.data() + 16, 4);
  if (bytes.size() - kHeaderSize != length) {
    return "payload is " + std::to_string(bytes.size() - kHeaderSize) + " bytes, header says " + std::to_string(length);
  }
  const auto crc = static_cast<std::uint32_t>(get_le(bytes.data() + 20, 4));
  if (crc32(std::span(bytes).subspan(kHeaderSize)) != crc) return "checksum mismatch";
  return {};
}

bool parse_sequence(const std::string& stem, std::uint64_t& sequence) {
  if (stem.size() != 20 || stem.find_first_not_of("0123456789") != std::string::npos) return false;
  // Twenty digits can exceed 2^64 - 1: such a name is no record of ours (stoull would throw).
  const auto [end, ec] = std::from_chars(stem.data(), stem.data() + stem.size(), sequence);
  return ec == std::errc() && end == stem.data() + stem.size();
}

}  // namespace

void SpoolOptions::validate() const {
  if (directory.empty()) throw SpoolError("SpoolOptions: directory is empty. Violated constraint: a directory path");
  if (max_records == 0) throw SpoolError("SpoolOptions: max_records = 0. Violated constraint: max_records >= 1");
  if (max_bytes < kHeaderSize) {
    throw SpoolError("SpoolOptions: max_bytes = " + std::to_string(max_bytes) +
                     ". Violated constraint: max_bytes >= " + std::to_string(kHeaderSize));
  }
}

Spool::Spool(SpoolOptions options) : options_(std::move(options)) {
  options_.validate();
  std::error_code ec;
  std::filesystem::create_directories(options_.directory, ec);
  if (ec || !std::filesystem::is_directory(options_.directory)) {
    throw SpoolError("spool: cannot create directory '" + options_.directory.string() + "': " + ec.message());
  }
  const auto lock_path = options_.directory / "lock";
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw SpoolError("spool: cannot open '" + lock_path.string() + "': " + errno_text());
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    throw SpoolError("spool: directory '" + options_.directory.string() +
                     "' is in use by another spool (another brick process?). Violated constraint: one spool per directory");
  }
  recover();
}

Spool::~Spool() {
  if (lock_fd_ >= 0) ::close(lock_fd_);   // releases the flock
}

std::filesystem::path Spool::record_path(std::uint64_t sequence) const {
  char name[32];
  std::snprintf(name, sizeof name, "%020llu%s", static_cast<unsigned long long>(sequence), kRecordSuffix);
  return options_.directory / name;
}

void Spool::recover() {
  std::uint64_t high_water = 0;
  const auto hwm = read_file(options_.directory / kHighWaterMark);
  if (hwm.size() == 12 && crc32(std::span(hwm).first(8)) == get_le(hwm.data() + 8, 4)) high_water = get_le(hwm.data(), 8);

  for (const auto& entry : std::filesystem::directory_iterator(options_.directory)) {
    const auto& path = entry.path();
    const std::string name = path.filename().string();
    if (name.ends_with(kTempSuffix)) {
      std::filesystem::remove(path);
      ++recovery_.temporary_files_removed;
      recovery_.messages.push_back("removed interrupted write '" + name + "'");
      continue;
    }
    std::uint64_t sequence = 0;
    if (path.extension() != kRecordSuffix || !parse_sequence(path.stem().string(), sequence)) continue;
    const auto bytes = read_file(path);
    const std::string problem = verify(bytes, sequence);
    if (!problem.empty()) {
      std::filesystem::remove(path);
      ++recovery_.corrupt_records_removed;
      recovery_.messages.push_back("removed corrupt record '" + name + "': " + problem);
      high_water = std::max(high_water, sequence);   // its number was used: never reuse it
      continue;
    }
    records_[sequence] = bytes.size();
    bytes_ += bytes.size();
  }
  recovery_.records_kept = records_.size();
  const std::uint64_t newest = records_.empty() ? 0 : records_.rbegin()->first;
  next_sequence_ = std::max(high_water, newest) + 1;
  if (recovery_.temporary_files_removed + recovery_.corrupt_records_removed > 0 && options_.durable) {
    if (high_water > newest) write_high_water_mark(high_water);
    fsync_directory(options_.directory);
  }
}

std::uint64_t Spool::append(std::span<const std::uint8_t> payload) {
  const std::uint64_t sequence = next_sequence_;
  append(sequence, payload);
  return sequence;
}

void Spool::append(std::uint64_t sequence, std::span<const std::uint8_t> payload) {
  if (sequence < next_sequence_) {
    throw SpoolError("spool '" + options_.directory.string() + "': append sequence = " + std::to_string(sequence) +
                     ". Violated constraint: sequence >= next_sequence() = " + std::to_string(next_sequence_));
  }
  if (payload.size() > 0xFFFFFFFFULL || kHeaderSize + payload.size() > options_.max_bytes) {
    throw SpoolError("spool '" + options_.directory.string() + "': record of " + std::to_string(payload.size()) +
                     " bytes. Violated constraint: header + payload <= max_bytes = " + std::to_string(options_.max_bytes));
  }
  std::vector<std::uint8_t> bytes;
  bytes.reserve(kHeaderSize + payload.size());
  bytes.insert(bytes.end(), kMagic.begin(), kMagic.end());
  put_u32(bytes, kVersion);
  put_u64(bytes, sequence);
  put_u32(bytes, static_cast<std::uint32_t>(payload.size()));
  put_u32(bytes, crc32(payload));
  bytes.insert(bytes.end(), payload.begin(), payload.end());

  // Make room first: a full disk must not stop the newest report from being kept.
  while (!records_.empty() && (records_.size() + 1 > options_.max_records || bytes_ + bytes.size() > options_.max_bytes)) {
    remove_record(records_.begin()->first);
    ++evicted_;
  }
  write_atomically(record_path(sequence), bytes, options_.durable);
  records_[sequence] = bytes.size();
  bytes_ += bytes.size();
  next_sequence_ = sequence + 1;
}

bool Spool::acknowledge(std::uint64_t sequence) {
  if (records_.count(sequence) == 0) return false;
  remove_record(sequence);
  return true;
}

void Spool::remove_record(std::uint64_t sequence) {
  // Removing the newest record would lose the sequence high-water mark; persist it first.
  if (sequence == records_.rbegin()->first) write_high_water_mark(sequence);
  const auto path = record_path(sequence);
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
    throw SpoolError("spool: cannot remove '" + path.string() + "': " + errno_text());
  }
  bytes_ -= records_[sequence];
  records_.erase(sequence);
}

void Spool::write_high_water_mark(std::uint64_t sequence) {
  std::vector<std::uint8_t> bytes;
  put_u64(bytes, sequence);
  put_u32(bytes, crc32(bytes));
  write_atomically(options_.directory / kHighWaterMark, bytes, options_.durable);
}

std::vector<std::uint64_t> Spool::pending() const {
  std::vector<std::uint64_t> out;
  out.reserve(records_.size());
  for (const auto& [sequence, size] : records_) out.push_back(sequence);
  return out;
}

std::vector<std::uint8_t> Spool::read(std::uint64_t sequence) const {
  if (records_.count(sequence) == 0) {
    throw SpoolError("spool '" + options_.directory.string() + "': no record " + std::to_string(sequence) +
                     " (acknowledged, evicted or never written)");
  }
  auto bytes = read_file(record_path(sequence));
  const std::string problem = verify(bytes, sequence);
  if (!problem.empty()) {
    throw SpoolError("spool: record '" + record_path(sequence).string() + "' is corrupt: " + problem);
  }
  bytes.erase(bytes.begin(), bytes.begin() + kHeaderSize);
  return bytes;
}

}  // namespace sfc::spool
