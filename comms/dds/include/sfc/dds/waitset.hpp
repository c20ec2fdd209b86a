// One waitset over several readers: a thread that serves several topics sleeps once and wakes
// once per arrival on any of them, instead of waiting on one reader with a timeout and then
// polling the others (which paces the others by the timeout).
//
//   sfc::dds::WaitSet waitset(participant);
//   waitset.attach(reports);
//   waitset.attach(blobs);
//   while (waitset.wait(std::chrono::seconds(1))) {
//     if (waitset.ready(reports)) reports.take(r);
//     if (waitset.ready(blobs)) blobs.take(b);
//   }
//
// wait() returns true while any attached reader holds samples, so take everything (or call
// take() until it returns nothing) before waiting again. ready() tells which readers held samples
// when wait() returned: a take on an empty reader still costs about 0.1 us of Cyclone's locking,
// which a loop serving a busy topic and an idle one would otherwise pay on every sample.
// Readers must outlive the WaitSet.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <dds/dds.h>

#include "sfc/dds/endpoint.hpp"
#include "sfc/dds/participant.hpp"

namespace sfc::dds {

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;
  ~WaitSet();

  template <class T>
  void attach(const Reader<T>& reader) {
    attach(reader.handle(), reader.description());
  }
  // True when an attached reader has samples within `timeout`.
  bool wait(std::chrono::milliseconds timeout);
  // Whether `reader` held samples when the last wait() returned (false before any wait and after
  // a wait that timed out).
  template <class T>
  bool ready(const Reader<T>& reader) const {
    return is_ready(reader.handle());
  }

 private:
  void attach(dds_entity_t reader, const std::string& subject);
  bool is_ready(dds_entity_t reader) const;

  dds_entity_t waitset_;
  std::vector<dds_entity_t> conditions_;   // one read condition per attached reader
  std::vector<dds_attach_t> ready_;        // the readers (attach arguments) the last wait() returned
  std::size_t ready_count_ = 0;
};

}  // namespace sfc::dds
