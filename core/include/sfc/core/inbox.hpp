// A module's bounded input queues, one per connected input port, behind one lock.
//
// Producers push from their own threads; the module's thread pops. A `block` input makes a
// producer wait while it is full (back-pressure); a `drop_oldest` input discards its oldest frame
// and counts it. When every producer connected to the inbox is done and the queues are empty, pop
// reports `drained`: this is how a stop ripples from the sensors down the graph with every queued
// frame processed. shut() is the hard stop: it releases what is queued (counted as drops) and
// turns every later push away.
//
//   Inbox inbox;  inbox.add_input(QueuePolicy::block, 64);  inbox.add_producer();
//   producer:  inbox.push(0, frame);   ...   inbox.producer_done();
//   consumer:  while (inbox.pop(input, frame) == Inbox::Pop::frame) { ...; frames::release(frame); }
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "sfc/frames.h"
#include "sfc/manifest/manifest.hpp"

namespace sfc::core {

class Inbox {
 public:
  enum class Pop { frame, drained };

  Inbox() = default;
  ~Inbox();
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  // Wiring, before any thread runs.
  size_t add_input(manifest::QueuePolicy policy, size_t capacity);
  void add_producer();

  // Takes the caller's reference. False when the inbox is shut: the caller still owns the frame.
  bool push(size_t input, const sfc_frame* frame);
  void producer_done();
  // Waits for a frame (taking inputs in turn so no input starves) or for the drained state.
  Pop pop(size_t& input, const sfc_frame*& frame);
  void shut();

  uint64_t drops() const;
  size_t depth() const;
  size_t capacity() const;

 private:
  struct Queue {
    manifest::QueuePolicy policy;
    std::vector<const sfc_frame*> ring;
    size_t head = 0, count = 0;
    uint64_t drops = 0;
    bool full() const { return count == ring.size(); }
  };
  mutable std::mutex mutex_;
  std::condition_variable frame_ready_, space_ready_;
  std::vector<Queue> queues_;
  size_t producers_ = 0;
  size_t next_ = 0;  // round-robin start
  size_t waiting_consumers_ = 0, waiting_producers_ = 0;
  bool shut_ = false;
};

}  // namespace sfc::core
