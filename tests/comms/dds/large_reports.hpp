// A report large enough to travel in many RTPS fragments, the same in the peer publisher and in
// the tests that check what it received.
#pragma once

#include "sample_reports.hpp"

namespace sfc::test {

inline idl::SuperquadricReport sample_large_report(std::uint64_t sequence, std::size_t draco_bytes) {
  idl::SuperquadricReport r = sample_report(sequence, 40);
  r.unexplained_points_draco.resize(draco_bytes);
  for (std::size_t i = 0; i < draco_bytes; ++i)
    r.unexplained_points_draco[i] = static_cast<std::uint8_t>(i * 13 + sequence);
  return r;
}

}  // namespace sfc::test
