#include "sfc/core/inbox.hpp"

#include <cassert>

#include "sfc/core/frame_pool.hpp"

namespace sfc::core {

Inbox::~Inbox() { shut(); }

size_t Inbox::add_input(manifest::QueuePolicy policy, size_t capacity) {
  assert(capacity > 0);
  std::lock_guard lock(mutex_);
  Queue q{policy, {}, 0, 0, 0};
  q.ring.resize(capacity);
  queues_.push_back(std::move(q));
  return queues_.size() - 1;
}

void Inbox::add_producer() {
  std::lock_guard lock(mutex_);
  ++producers_;
}

bool Inbox::push(size_t input, const sfc_frame* frame) {
  std::unique_lock lock(mutex_);
  Queue& q = queues_[input];
  const sfc_frame* dropped = nullptr;
  if (q.full() && q.policy == manifest::QueuePolicy::block) {
    ++waiting_producers_;
    space_ready_.wait(lock, [&] { return shut_ || !q.full(); });
    --waiting_producers_;
  }
  if (shut_) return false;
  if (q.full()) {  // drop_oldest
    dropped = q.ring[q.head];
    q.head = (q.head + 1) % q.ring.size();
    --q.count;
    ++q.drops;
  }
  q.ring[(q.head + q.count) % q.ring.size()] = frame;
  ++q.count;
  if (waiting_consumers_) frame_ready_.notify_one();
  lock.unlock();
  if (dropped) frames::release(dropped);
  return true;
}

void Inbox::producer_done() {
  std::lock_guard lock(mutex_);
  assert(producers_ > 0);
  if (--producers_ == 0) frame_ready_.notify_all();
}

Inbox::Pop Inbox::pop(size_t& input, const sfc_frame*& frame) {
  std::unique_lock lock(mutex_);
  for (;;) {
    for (size_t k = 0; k < queues_.size(); ++k) {
      size_t i = (next_ + k) % queues_.size();
      Queue& q = queues_[i];
      if (q.count == 0) continue;
      frame = q.ring[q.head];
      q.head = (q.head + 1) % q.ring.size();
      --q.count;
      input = i;
      next_ = i + 1;
      if (waiting_producers_) space_ready_.notify_all();
      return Pop::frame;
    }
    if (shut_ || producers_ == 0) return Pop::drained;
    ++waiting_consumers_;
    frame_ready_.wait(lock);
    --waiting_consumers_;
  }
}

void Inbox::shut() {
  std::vector<const sfc_frame*> discarded;
  {
    std::lock_guard lock(mutex_);
    shut_ = true;
    for (Queue& q : queues_) {
      for (; q.count > 0; --q.count) {
        discarded.push_back(q.ring[q.head]);
        q.head = (q.head + 1) % q.ring.size();
        ++q.drops;
      }
    }
    frame_ready_.notify_all();
    space_ready_.notify_all();
  }
  for (auto* f : discarded) frames::release(f);
}

uint64_t Inbox::drops() const {
  std::lock_guard lock(mutex_);
  uint64_t n = 0;
  for (const Queue& q : queues_) n += q.drops;
  return n;
}

size_t Inbox::depth() const {
  std::lock_guard lock(mutex_);
  size_t n = 0;
  for (const Queue& q : queues_) n += q.count;
  return n;
}

size_t Inbox::capacity() const {
  std::lock_guard lock(mutex_);
  size_t n = 0;
  for (const Queue& q : queues_) n += q.ring.size();
  return n;
}

}  // namespace sfc::core
