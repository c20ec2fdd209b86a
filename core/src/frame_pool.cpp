#include "sfc/core/frame_pool.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>

namespace sfc::core::frames {
namespace {

struct alignas(16) Block {
  std::atomic<uint32_t> refs;
  sfc_frame frame;
};
constexpr size_t kHeaderBytes = (sizeof(Block) + 15) & ~size_t{15};

std::atomic<int64_t> g_live{0};

Block* block_of(const sfc_frame* f) {
  return reinterpret_cast<Block*>(reinterpret_cast<char*>(const_cast<sfc_frame*>(f)) - offsetof(Block, frame));
}

}  // namespace

sfc_frame* create(uint32_t type, uint64_t payload_size) {
  if (payload_size > (uint64_t{1} << 40)) return nullptr;
  void* memory = std::aligned_alloc(16, (kHeaderBytes + payload_size + 15) & ~uint64_t{15});
  if (!memory) return nullptr;
  auto* b = new (memory) Block{};
  b->refs.store(1, std::memory_order_relaxed);
  b->frame.struct_size = sizeof(sfc_frame);
  b->frame.type = type;
  b->frame.pose.orientation[0] = 1.0;  // identity rotation unless the plugin sets one
  b->frame.payload_size = payload_size;
  b->frame.payload = static_cast<char*>(memory) + kHeaderBytes;
  g_live.fetch_add(1, std::memory_order_relaxed);
  return &b->frame;
}

void retain(const sfc_frame* f) { block_of(f)->refs.fetch_add(1, std::memory_order_relaxed); }

void release(const sfc_frame* f) {
  Block* b = block_of(f);
  if (b->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    b->~Block();
    std::free(b);
    g_live.fetch_sub(1, std::memory_order_relaxed);
  }
}

uint32_t use_count(const sfc_frame* f) { return block_of(f)->refs.load(std::memory_order_acquire); }

int64_t live_count() { return g_live.load(std::memory_order_relaxed); }

}  // namespace sfc::core::frames
