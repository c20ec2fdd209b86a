// The host's frame memory: one allocation per frame, header and payload together, with an
// atomic reference count in front of the public sfc_frame. Plugins reach these functions through
// sfc_host; the runtime calls them directly.
//
//   sfc_frame* f = frames::create(SFC_FRAME_SIGNAL_1D, bytes);   // refs = 1
//   frames::retain(f); frames::release(f); frames::release(f);   // freed
#pragma once

#include <cstdint>

#include "sfc/frames.h"

namespace sfc::core::frames {

// NULL when the allocation fails. The payload is 16-byte aligned and left uninitialized.
sfc_frame* create(uint32_t type, uint64_t payload_size);
void retain(const sfc_frame* frame);
void release(const sfc_frame* frame);
uint32_t use_count(const sfc_frame* frame);
// Frames alive in this process: a leak check for tests and the health log.
int64_t live_count();

}  // namespace sfc::core::frames
