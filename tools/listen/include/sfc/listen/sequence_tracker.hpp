// Tells, per stream (a brick's reports, a brick's alarms), whether a sequence number is the next
// one, skips some (a gap: reports lost, or still in a spool), repeats one (a duplicate: a brick
// replaying its spool after a restart) or fills an earlier gap (late).
//
//   sfc::listen::SequenceTracker tracker;
//   auto event = tracker.observe("ranger3d-01/report", 7);
//   if (event.kind == sfc::listen::SequenceEvent::Kind::gap) warn(event.missing_from, event.missing_to);
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace sfc::listen {

struct SequenceEvent {
  enum class Kind { first, next, gap, duplicate, late };
  Kind kind = Kind::first;
  std::uint64_t missing_from = 0;   // for gap: the first and last sequence numbers not seen
  std::uint64_t missing_to = 0;
};

const char* to_string(SequenceEvent::Kind kind);

class SequenceTracker {
 public:
  SequenceEvent observe(const std::string& stream, std::uint64_t sequence);
  // Sequence numbers skipped and not (yet) arrived late, over all streams.
  std::uint64_t missing() const;
  std::uint64_t duplicates() const { return duplicates_; }

 private:
  struct Stream {
    std::uint64_t highest = 0;
    std::set<std::uint64_t> missing;   // bounded: very old holes are forgotten
  };
  std::map<std::string, Stream> streams_;
  std::uint64_t duplicates_ = 0;
};

}  // namespace sfc::listen
