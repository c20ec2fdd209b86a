// One waitset over several readers: a thread that serves several topics sleeps once and wakes
// once per arrival on any of them, instead of waiting on one reader with a timeout and then
// polling the others (which paces the others by the timeout).
//
//   sfc::dds::WaitSet waitset(participant);
//   waitset.attach(reports);
//   waitset.attach(blobs);
//   while (waitset.wait(std::chrono::seconds(1))) { reports.take(r); blobs.take(b); }
//
// wait() returns true while any attached reader holds samples, so take everything (or call
// take() until it returns nothing) before waiting again. Readers must outlive the WaitSet.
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

 private:
  void attach(dds_entity_t reader, const std::string& subject);

  dds_entity_t waitset_;
  std::vector<dds_entity_t> conditions_;   // one read condition per attached reader
};

}  // namespace sfc::dds
