// The latency exchange of bench_comms_dds on Cyclone's C API alone, for any generated type: --raw
// runs it with our report type, --raw-flat with a ddsperf-like flat type (bench_flat.idl), so the
// two differ only in the type. Both sides do what ddsperf.c's ping/pong threads do: wait on a
// waitset, dds_take into the same loaned buffers every time (ddsperf never returns them between
// takes, so Cyclone deserializes into the strings and sequences it already has), and the echo
// writes the loaned sample back. Entities come from sfc::dds's own helpers, so the QoS is the layer's.
//
// Also the per-hop cost of a type's serialized form in Cyclone, without any networking: what a
// writer does to a sample (serialize, key), what the receiving side does to the bytes (copy,
// normalize = validate, extract the key) and what dds_take does (deserialize into a reused sample).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "sfc/dds/endpoint.hpp"

namespace sfc::bench {

// One side of a ping/pong exchange on one topic: writes into `write_to`, reads `read_from`.
struct CApiSide {
  dds_entity_t writer = 0, reader = 0, waitset = 0;
  static constexpr std::uint32_t kMax = 16;
  void* buffers[kMax] = {};   // the reader's loan after the first take, reused (as ddsperf.c)
  dds_sample_info_t infos[kMax];

  CApiSide(dds_entity_t participant, const dds_topic_descriptor_t* descriptor, const char* topic_name,
           const char* write_to, const char* read_from, const dds::QosOptions& qos) {
    const dds_entity_t topic = dds::detail::create_topic(participant, descriptor, topic_name);
    writer = dds::detail::create_writer(participant, topic, topic_name, {write_to}, qos);
    reader = dds::detail::create_reader(participant, topic, topic_name, {read_from}, qos);
    waitset = dds::detail::create_data_waitset(participant, reader, topic_name);
  }
  CApiSide(const CApiSide&) = delete;
  CApiSide& operator=(const CApiSide&) = delete;
  ~CApiSide() {
    if (buffers[0] != nullptr) dds_return_loan(reader, buffers, kMax);
  }   // the entities go with the participant

  bool wait(dds_duration_t timeout) { return dds_waitset_wait(waitset, nullptr, 0, timeout) > 0; }
  // Takes what is there; `each` sees every valid sample. Returns the number taken.
  template <class Wire, class F>
  dds_return_t take(F&& each) {
    const dds_return_t n = dds_take(reader, buffers, infos, kMax, kMax);
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data) each(*static_cast<const Wire*>(buffers[i]));
    return n;
  }
  bool matched(std::chrono::milliseconds timeout) const {
    return dds::detail::wait_until(timeout, &dds::detail::matched_subscriptions, writer, 1) &&
           dds::detail::wait_until(timeout, &dds::detail::matched_publications, reader, 1);
  }
};

// The echo peer's loop: every ping goes back as a pong, as it was received, until `is_quit`.
template <class Wire, class IsQuit>
int echo_c_api(CApiSide& side, IsQuit&& is_quit) {
  for (;;) {
    side.wait(DDS_SECS(1));
    bool quit = false;
    side.take<Wire>([&](const Wire& w) {
      if (is_quit(w)) quit = true;
      else dds_write(side.writer, &w);
    });
    if (quit) return 0;
  }
}

// One round trip from the pinging side: write, wait for the pong with this sequence number.
// False when no pong came within a second.
template <class Wire, class SeqOf>
bool c_api_round_trip(CApiSide& side, const Wire& ping, std::uint64_t seq, SeqOf&& seq_of) {
  dds_write(side.writer, &ping);
  bool back = false;
  while (!back) {
    if (!side.wait(DDS_SECS(1))) return false;
    side.take<Wire>([&](const Wire& w) { back |= seq_of(w) == seq; });
  }
  return true;
}

struct TypeCost {
  std::uint32_t serialized_bytes = 0;   // without the 4-byte encapsulation header
  double serialize_ns = 0;              // writer: sample -> serdata (serialize, key)
  double from_bytes_ns = 0;             // receiver: bytes -> serdata (copy, normalize, key)
  double to_sample_ns = 0;              // take: serdata -> reused sample
  double per_hop_ns() const { return serialize_ns + from_bytes_ns + to_sample_ns; }
};

// Times, in a tight loop, the three conversions every hop of an exchange does on sertype `type`:
// `sample` to a serdata, its bytes to a serdata, and a serdata into `into` (a sample reused).
inline TypeCost conversion_cost(const ddsi_sertype* type, const void* sample, void* into, int rounds) {
  TypeCost cost;
  ddsi_serdata* sd = ddsi_serdata_from_sample(type, SDK_DATA, sample);
  if (sd == nullptr) return cost;
  const std::uint32_t size = ddsi_serdata_size(sd);
  cost.serialized_bytes = size - 4;
  std::vector<unsigned char> bytes(size);
  ddsi_serdata_to_ser(sd, 0, size, bytes.data());
  using Clock = std::chrono::steady_clock;
  const auto ns_per = [rounds](Clock::time_point t0) {
    return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / rounds;
  };
  auto t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) ddsi_serdata_unref(ddsi_serdata_from_sample(type, SDK_DATA, sample));
  cost.serialize_ns = ns_per(t0);
  ddsrt_iovec_t iov;
  iov.iov_base = bytes.data();
  iov.iov_len = size;
  t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) ddsi_serdata_unref(ddsi_serdata_from_ser_iov(type, SDK_DATA, 1, &iov, size));
  cost.from_bytes_ns = ns_per(t0);
  t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) ddsi_serdata_to_sample(sd, into, nullptr, nullptr);
  cost.to_sample_ns = ns_per(t0);
  ddsi_serdata_unref(sd);
  return cost;
}

// The conversion costs of an idlc type: writes `sample` to a reader in the same participant to
// get Cyclone's sertype for it (there is no public call that returns a topic's sertype).
template <class Wire>
TypeCost type_cost(dds_entity_t participant, const dds_topic_descriptor_t* descriptor, const char* topic_name,
                   const Wire& sample, int rounds) {
  const dds::QosOptions qos{.transient_local = false, .history_depth = 1};
  CApiSide side(participant, descriptor, topic_name, "local-cost", "local-cost", qos);
  dds_write(side.writer, &sample);
  ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  for (int tries = 0; tries < 100 && sd == nullptr; ++tries) {
    side.wait(DDS_MSECS(100));
    if (dds_takecdr(side.reader, &sd, 1, &info, 0) != 1) sd = nullptr;
  }
  if (sd == nullptr) return {};
  void* into = dds_alloc(descriptor->m_size);
  std::memset(into, 0, descriptor->m_size);
  const TypeCost cost = conversion_cost(sd->type, &sample, into, rounds);
  dds_sample_free(into, descriptor, DDS_FREE_ALL);
  ddsi_serdata_unref(sd);
  return cost;
}

}  // namespace sfc::bench
