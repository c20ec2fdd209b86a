#include "sfc/listen/sequence_tracker.hpp"

namespace sfc::listen {

namespace {
constexpr std::size_t kMaxRememberedHoles = 100000;
}

const char* to_string(SequenceEvent::Kind kind) {
  switch (kind) {
    case SequenceEvent::Kind::first: return "first";
    case SequenceEvent::Kind::next: return "next";
    case SequenceEvent::Kind::gap: return "gap";
    case SequenceEvent::Kind::duplicate: return "duplicate";
    case SequenceEvent::Kind::late: return "late";
  }
  return "unknown";
}

SequenceEvent SequenceTracker::observe(const std::string& stream, std::uint64_t sequence) {
  auto [it, inserted] = streams_.try_emplace(stream);
  Stream& s = it->second;
  SequenceEvent event;
  if (inserted) {
    // A late joiner starts wherever the history starts: that is not a gap.
    s.highest = sequence;
    event.kind = SequenceEvent::Kind::first;
    return event;
  }
  if (sequence == s.highest + 1) {
    s.highest = sequence;
    event.kind = SequenceEvent::Kind::next;
  } else if (sequence > s.highest + 1) {
    event.kind = SequenceEvent::Kind::gap;
    event.missing_from = s.highest + 1;
    event.missing_to = sequence - 1;
    for (std::uint64_t m = event.missing_from; m <= event.missing_to && s.missing.size() < kMaxRememberedHoles; ++m) {
      s.missing.insert(m);
    }
    s.highest = sequence;
  } else if (s.missing.erase(sequence) > 0) {
    event.kind = SequenceEvent::Kind::late;
  } else {
    event.kind = SequenceEvent::Kind::duplicate;
    ++duplicates_;
  }
  return event;
}

std::uint64_t SequenceTracker::missing() const {
  std::uint64_t n = 0;
  for (const auto& [name, s] : streams_) n += s.missing.size();
  return n;
}

}  // namespace sfc::listen
