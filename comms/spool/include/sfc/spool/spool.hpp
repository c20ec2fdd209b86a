// The disk spool: reports a brick has produced but no subscriber has acknowledged yet.
//
// Each record is one file, <directory>/<20-digit sequence>.rec, holding a header (magic, format
// version, sequence, payload length, CRC-32 of the payload) and the payload. A record is written
// to a .tmp file, fsync'd, renamed into place and the directory fsync'd, so after a crash (power
// loss, SIGKILL mid-write) a record is either complete or absent. Opening the spool recovers:
// leftover .tmp files and records whose header or checksum fails are removed and counted in
// recovery(), every intact record is kept, and pending() lists them in sequence order for
// publishing again. Sequence numbers only grow, across restarts too (a high-water mark survives
// acknowledging the newest record), so a subscriber can spot a duplicate by its sequence number.
//
// The spool is bounded: when an append would exceed max_records or max_bytes, the oldest records
// are dropped and counted in evicted(), because a brick must keep sensing with a full disk.
// One process at a time: a second Spool on the same directory fails (flock).
//
//   sfc::spool::Spool spool({.directory = "/var/spool/sfc/reports"});
//   for (std::uint64_t seq : spool.pending()) publish(spool.read(seq));   // after a restart
//   std::uint64_t seq = spool.append(bytes);                              // new report
//   if (acknowledged) spool.acknowledge(seq);
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace sfc::spool {

class SpoolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SpoolOptions {
  std::filesystem::path directory;
  std::size_t max_records = 10000;
  std::uintmax_t max_bytes = 256ULL << 20;
  // fsync records and the directory; false only for tests and benchmarks of the logic itself.
  bool durable = true;
  void validate() const;   // throws SpoolError
};

struct RecoveryReport {
  std::size_t records_kept = 0;
  std::size_t temporary_files_removed = 0;   // writes a crash interrupted
  std::size_t corrupt_records_removed = 0;   // torn or altered records
  std::vector<std::string> messages;         // one line per removed file, for the brick's log
};

class Spool {
 public:
  explicit Spool(SpoolOptions options);
  ~Spool();
  Spool(const Spool&) = delete;
  Spool& operator=(const Spool&) = delete;

  // The sequence number the next append() assigns: one past anything ever stored here.
  std::uint64_t next_sequence() const { return next_sequence_; }

  // Stores `payload` under next_sequence() and returns that number.
  std::uint64_t append(std::span<const std::uint8_t> payload);
  // Stores under a caller's sequence number, which must be >= next_sequence().
  void append(std::uint64_t sequence, std::span<const std::uint8_t> payload);

  // Forgets a record; false when it is not (or no longer) in the spool.
  bool acknowledge(std::uint64_t sequence);

  std::vector<std::uint64_t> pending() const;
  // Reads and re-verifies a record; throws SpoolError when it is missing or corrupt.
  std::vector<std::uint8_t> read(std::uint64_t sequence) const;

  std::size_t size() const { return records_.size(); }
  std::uintmax_t bytes() const { return bytes_; }
  std::uint64_t evicted() const { return evicted_; }
  const RecoveryReport& recovery() const { return recovery_; }
  const std::filesystem::path& directory() const { return options_.directory; }

 private:
  void recover();
  void remove_record(std::uint64_t sequence);
  void write_high_water_mark(std::uint64_t sequence);
  std::filesystem::path record_path(std::uint64_t sequence) const;

  SpoolOptions options_;
  int lock_fd_ = -1;
  std::map<std::uint64_t, std::uintmax_t> records_;   // sequence -> file size
  std::uintmax_t bytes_ = 0;
  std::uint64_t next_sequence_ = 1;
  std::uint64_t evicted_ = 0;
  RecoveryReport recovery_;
};

}  // namespace sfc::spool
