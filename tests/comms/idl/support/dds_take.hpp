// Reading helpers for the DDS tests: wait for a number of samples or for a quiet period.
#pragma once

#include <chrono>
#include <vector>

#include "sfc/dds/endpoint.hpp"

namespace sfc::test {

// Takes samples until `count` have arrived or `timeout` passed; returns what arrived.
template <class T>
std::vector<dds::TakenSample<T>> take_at_least(dds::Reader<T>& reader, std::size_t count,
                                               std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  std::vector<dds::TakenSample<T>> got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait(std::chrono::milliseconds(50))) continue;
    for (auto& s : reader.take()) got.push_back(std::move(s));
  }
  return got;
}

}  // namespace sfc::test
