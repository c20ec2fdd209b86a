// Typed DDS topics, writers and readers for the report types of sfc_idl.
//
// A Writer publishes one topic into a set of partitions (a partition is a collection point:
// "operator", "archive", "nuclear-experts"); each Writer has its own publisher because partitions
// are a publisher QoS. A Reader subscribes to a set of partitions, which may use DDS wildcards
// ("*" = every partition). Values are validated before they are written and after they are
// received, so a malformed sample from a foreign publisher arrives as a TakenSample with an error
// message instead of as a value.
//
//   sfc::dds::Participant participant({.domain_id = 7, .config_file = "configs/dds/loopback.xml"});
//   sfc::dds::Topic<sfc::idl::SuperquadricReport> topic(participant);
//   sfc::dds::Writer<sfc::idl::SuperquadricReport> writer(participant, topic, {"operator"});
//   writer.write(report);
//   sfc::dds::Reader<sfc::idl::SuperquadricReport> reader(participant, topic, {"*"});
//   if (reader.wait(std::chrono::seconds(1)))
//     for (auto& s : reader.take()) if (s.value) print(*s.value); else log(s.error);
//
// In steady state our side of write() and take(out) allocates nothing per sample (Cyclone's own
// serialized samples aside). The superquadric report topic has a Cyclone sertype of our own
// (src/report_sertype.cpp): write() hands Cyclone the value itself, which our serdata writes
// straight to the XCDR bytes the idlc type produces, and take() gets the received serialized
// samples (dds_takecdr, no copy) and decodes each straight into the caller's value, checking every
// length. The other topics use the idlc type: write() lays the value out as the C struct borrowing
// its strings and buffers (a per-thread WireSample keeps the parts' array); take() deserializes
// each sample into one C struct the Reader keeps (Cyclone reuses its strings and sequences) and
// copies that into the caller's values. take(out) reuses out's values and their storage.
// Environment SFC_DDS_REPORT_SERTYPE=idlc puts the report topic on the idlc path as well (same
// bytes on the wire; for comparisons). The caller's thread does the wait and the take:
// no thread of ours sits between Cyclone's receive thread and the caller. Or, with on_data(), no
// waiting thread at all: Cyclone's receive thread calls the caller's function as samples arrive.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "sfc/dds/dds_error.hpp"
#include "sfc/dds/participant.hpp"
#include "sfc/dds/qos.hpp"
#include "sfc/idl/c_conversion.hpp"
#include "sfc/idl/validation.hpp"

namespace sfc::dds {

namespace detail {
dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor, const char* name);
// Creates a publisher (subscriber) with `partitions` and a writer (reader) on it; returns the endpoint.
dds_entity_t create_writer(dds_entity_t participant, dds_entity_t topic, const char* topic_name,
                           const std::vector<std::string>& partitions, const QosOptions& qos);
dds_entity_t create_reader(dds_entity_t participant, dds_entity_t topic, const char* topic_name,
                           const std::vector<std::string>& partitions, const QosOptions& qos);
std::uint32_t matched_subscriptions(dds_entity_t writer);
std::uint32_t matched_publications(dds_entity_t reader);
bool wait_until(const std::chrono::milliseconds timeout, std::uint32_t (*count)(dds_entity_t), dds_entity_t entity,
                std::uint32_t wanted);
bool wait_for_acks(dds_entity_t writer, std::chrono::milliseconds timeout, const std::string& subject);
void write(dds_entity_t writer, const void* sample, const std::string& subject);
bool wait_for_data(dds_entity_t waitset, std::chrono::milliseconds timeout, const std::string& subject);
dds_entity_t create_data_waitset(dds_entity_t participant, dds_entity_t reader, const std::string& subject);
// Installs (fn != nullptr) or removes a DATA_AVAILABLE listener; removing waits for a running call.
void set_data_listener(dds_entity_t reader, void (*fn)(dds_entity_t, void*), void* arg, const std::string& subject);
std::string describe(const char* topic_name, const std::vector<std::string>& partitions);

// The report topic's own sertype (src/report_sertype.cpp).
template <class T>
inline constexpr bool kHasOwnSertype = std::is_same_v<T, idl::SuperquadricReport>;
bool report_sertype_enabled();   // false when SFC_DDS_REPORT_SERTYPE is 0, off or idlc
// Creates the topic on our sertype; *used is the sertype the topic has (one per domain).
dds_entity_t create_report_topic(dds_entity_t participant, const char* name, const ddsi_sertype** used);
bool is_report_serdata(const ddsi_serdata& serdata);
// Decodes a received sample into `into` (reusing its storage) and validates it; throws MalformedSample.
void read_report(const ddsi_serdata& serdata, idl::SuperquadricReport& into);
// Writes the bytes idlc would make of `wire` (part_count as the struct has it), unvalidated.
void write_report_wire(dds_entity_t writer, const ddsi_sertype* sertype, const sfc_report_SuperquadricReport& wire,
                       const std::string& subject);
}  // namespace detail

template <class T>
class Topic {
 public:
  using Traits = idl::TopicTraits<T>;
  explicit Topic(const Participant& participant) : handle_(create(participant.handle(), sertype_)) {}
  Topic(const Topic&) = delete;
  Topic& operator=(const Topic&) = delete;
  ~Topic() { dds_delete(handle_); }
  dds_entity_t handle() const { return handle_; }
  static const char* name() { return Traits::topic_name; }
  // Our own sertype when the topic has one (the report topic), else nullptr (the idlc type's).
  const ddsi_sertype* own_sertype() const { return sertype_; }

 private:
  static dds_entity_t create(dds_entity_t participant, const ddsi_sertype*& sertype) {
    if constexpr (detail::kHasOwnSertype<T>) {
      if (detail::report_sertype_enabled()) return detail::create_report_topic(participant, Traits::topic_name, &sertype);
    }
    return detail::create_topic(participant, Traits::descriptor(), Traits::topic_name);
  }

  const ddsi_sertype* sertype_ = nullptr;   // before handle_: create() sets it
  dds_entity_t handle_;
};

template <class T>
class Writer {
 public:
  using Traits = idl::TopicTraits<T>;
  Writer(const Participant& participant, const Topic<T>& topic, std::vector<std::string> partitions,
         const QosOptions& qos = {})
      : subject_(detail::describe(Traits::topic_name, partitions)),
        handle_(detail::create_writer(participant.handle(), topic.handle(), Traits::topic_name, partitions, qos)),
        sertype_(topic.own_sertype()) {}
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() { dds_delete(dds_get_parent(handle_)); }

  // Validates and writes; throws idl::MalformedSample or DdsError (e.g. a reliable write that
  // timed out on a full history).
  void write(const T& value) {
    idl::validate(value);
    if constexpr (detail::kHasOwnSertype<T>) {
      if (sertype_ != nullptr) {   // our sertype serializes the value itself
        detail::write(handle_, &value, subject_);
        return;
      }
    }
    // One per thread and type, reused: its borrowed pointers are only read during this write.
    thread_local idl::WireSample<T> wire;
    detail::write(handle_, wire.assign(value), subject_);
  }
  // Writes a wire struct as is, without validation: for tests and for forwarding foreign samples.
  // On our sertype: the bytes idlc makes of it, forged counts and all.
  void write_wire(const typename Traits::wire_type& wire) {
    if constexpr (detail::kHasOwnSertype<T>) {
      if (sertype_ != nullptr) {
        detail::write_report_wire(handle_, sertype_, wire, subject_);
        return;
      }
    }
    detail::write(handle_, &wire, subject_);
  }

  std::uint32_t matched_readers() const { return detail::matched_subscriptions(handle_); }
  bool wait_for_readers(std::uint32_t count, std::chrono::milliseconds timeout) const {
    return detail::wait_until(timeout, &detail::matched_subscriptions, handle_, count);
  }
  // True when every matched reliable reader has acknowledged everything written so far.
  bool wait_for_acks(std::chrono::milliseconds timeout) const {
    return detail::wait_for_acks(handle_, timeout, subject_);
  }
  dds_entity_t handle() const { return handle_; }
  const std::string& description() const { return subject_; }

 private:
  std::string subject_;
  dds_entity_t handle_;
  const ddsi_sertype* sertype_;   // the topic's own sertype, or nullptr
};

// One taken sample: a value, or the reason it was rejected.
template <class T>
struct TakenSample {
  std::optional<T> value;
  std::string error;                  // set when value is empty
  std::int64_t source_time_ns = 0;    // the writer's timestamp
  std::int64_t receive_time_ns = 0;   // this process's clock when take() returned it
};

template <class T>
class Reader {
 public:
  using Traits = idl::TopicTraits<T>;
  Reader(const Participant& participant, const Topic<T>& topic, std::vector<std::string> partitions = {"*"},
         const QosOptions& qos = {})
      : subject_(detail::describe(Traits::topic_name, partitions)),
        handle_(detail::create_reader(participant.handle(), topic.handle(), Traits::topic_name, partitions, qos)),
        waitset_(detail::create_data_waitset(participant.handle(), handle_, subject_)) {}
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() {
    if (notify_) dds_set_listener(handle_, nullptr);   // waits for a running call; must not throw here
    dds_delete(waitset_);
    dds_delete(dds_get_parent(handle_));
  }

  // True when data is available within `timeout`.
  bool wait(std::chrono::milliseconds timeout) { return detail::wait_for_data(waitset_, timeout, subject_); }

  std::vector<TakenSample<T>> take(std::size_t max_samples = 64) {
    std::vector<TakenSample<T>> out;
    take(out, max_samples);
    return out;
  }

  // Takes up to `max_samples` into `out` (resized to the number taken, which is returned), reusing
  // the values already in `out` and their storage: a loop that keeps `out` allocates nothing.
  std::size_t take(std::vector<TakenSample<T>>& out, std::size_t max_samples = 64) {
    const std::lock_guard lock(mutex_);
    if (serdata_.size() < max_samples) {
      serdata_.resize(max_samples);
      infos_.resize(max_samples);
    }
    std::fill_n(serdata_.begin(), max_samples, nullptr);
    const dds_return_t n = check(dds_takecdr(handle_, serdata_.data(), static_cast<uint32_t>(max_samples),
                                             infos_.data(), 0),
                                 "dds_takecdr", subject_);
    const Unref unref{serdata_.data(), static_cast<std::size_t>(n)};
    const std::int64_t now = dds_time();
    std::size_t taken = 0;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos_[i].valid_data) continue;   // disposal / unregistration notices carry no report
      if (taken == out.size()) out.emplace_back();
      TakenSample<T>& sample = out[taken++];
      sample.source_time_ns = infos_[i].source_timestamp;
      sample.receive_time_ns = now;
      convert(*serdata_[i], sample);
    }
    out.resize(taken);
    return taken;
  }

  // Calls `notify` each time samples arrive, from the thread that delivers them (Cyclone's
  // receive thread; for a writer in this process, the writing thread), instead of a thread waiting
  // in wait(): one thread hand-off less per sample (on loopback ddsperf's listener mode takes
  // 4.5-7 us a hop where its waitset mode takes 8.2 us). `notify` should take() what it needs and
  // return soon: while it runs, that thread delivers nothing else. It may write (an echo does);
  // it must not destroy this Reader. An exception it throws is caught (Cyclone's thread must not
  // unwind) and counted in notify_failures(). Samples held before on_data() are not announced:
  // take() them after it returns. Replaces an earlier function; the Reader removes it before it goes.
  void on_data(std::function<void()> notify) {
    stop_notifications();
    notify_ = std::make_unique<std::function<void()>>(std::move(notify));
    detail::set_data_listener(handle_, &Reader::data_available, this, subject_);
  }
  // Removes the on_data() function; returns after a call in progress has finished.
  void stop_notifications() {
    if (!notify_) return;
    detail::set_data_listener(handle_, nullptr, nullptr, subject_);
    notify_.reset();
  }
  std::uint64_t notify_failures() const { return notify_failures_.load(); }

  std::uint32_t matched_writers() const { return detail::matched_publications(handle_); }
  bool wait_for_writers(std::uint32_t count, std::chrono::milliseconds timeout) const {
    return detail::wait_until(timeout, &detail::matched_publications, handle_, count);
  }
  dds_entity_t handle() const { return handle_; }
  const std::string& description() const { return subject_; }

 private:
  using Wire = typename Traits::wire_type;
  struct WireDeleter {
    void operator()(Wire* wire) const { dds_sample_free(wire, Traits::descriptor(), DDS_FREE_ALL); }
  };
  // Drops the references dds_takecdr handed out, also when a conversion throws.
  struct Unref {
    ddsi_serdata** serdata;
    std::size_t n;
    ~Unref() {
      for (std::size_t i = 0; i < n; ++i)
        if (serdata[i] != nullptr) ddsi_serdata_unref(serdata[i]);
    }
  };

  static void data_available(dds_entity_t, void* self) {
    auto* reader = static_cast<Reader*>(self);
    try {
      (*reader->notify_)();
    } catch (...) {
      ++reader->notify_failures_;
    }
  }

  void convert(const ddsi_serdata& serdata, TakenSample<T>& sample) {
    if constexpr (detail::kHasOwnSertype<T>) {
      if (detail::is_report_serdata(serdata)) {   // straight from the bytes into the value
        try {
          if (!sample.value) sample.value.emplace();
          detail::read_report(serdata, *sample.value);
          sample.error.clear();
        } catch (const idl::MalformedSample& e) {
          sample.value.reset();
          sample.error = e.what();
        }
        return;
      }
    }
    if (!wire_) {
      wire_.reset(static_cast<Wire*>(dds_alloc(sizeof(Wire))));
      std::memset(static_cast<void*>(wire_.get()), 0, sizeof(Wire));
    }
    if (!ddsi_serdata_to_sample(&serdata, wire_.get(), nullptr, nullptr)) {
      sample.value.reset();
      sample.error = subject_ + ": a received sample could not be deserialized";
      return;
    }
    try {
      if (!sample.value) sample.value.emplace();
      idl::from_wire(*wire_, *sample.value);
      sample.error.clear();
    } catch (const idl::MalformedSample& e) {
      sample.value.reset();
      sample.error = e.what();
    }
  }

  std::string subject_;
  dds_entity_t handle_;
  dds_entity_t waitset_;
  std::mutex mutex_;                        // take() may be called from several threads
  std::vector<ddsi_serdata*> serdata_;      // kept across takes
  std::vector<dds_sample_info_t> infos_;
  std::unique_ptr<Wire, WireDeleter> wire_;   // the C struct samples are deserialized into, reused
  std::unique_ptr<std::function<void()>> notify_;   // on_data()'s function, called by Cyclone
  std::atomic<std::uint64_t> notify_failures_{0};
};

}  // namespace sfc::dds
