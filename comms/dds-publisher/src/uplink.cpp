#include "sfc/uplink/uplink.hpp"

#include <algorithm>
#include <deque>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "sfc/dds/endpoint.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "sfc/spool/spool.hpp"

namespace sfc::uplink {
namespace {

std::string list(const std::vector<std::string>& items) {
  std::string s = "[";
  for (const auto& i : items) s += (s.size() > 1 ? ", " : "") + i;
  return s + "]";
}

void check_route(const char* name, const Route& route) {
  if (route.partitions.empty())
    throw std::invalid_argument(std::string("route '") + name + "' has no partitions; give at least one, e.g. [operator]");
  for (const auto& p : route.partitions)
    if (p.empty() || p.find_first_of("*?") != std::string::npos)
      throw std::invalid_argument(std::string("route '") + name + "' partition '" + p +
                                  "' is not a partition name: a writer needs names without wildcards (* ?)");
}

}  // namespace

struct Uplink::Dds {
  explicit Dds(const dds::ParticipantOptions& o) : participant(o) {}
  dds::Participant participant;
};

// One topic: its writer (while connected), and for reports and alarms the spool behind it.
template <class T>
class Uplink::Channel {
 public:
  Channel(const char* name, Route route, std::optional<spool::SpoolOptions> spool_options,
          std::chrono::milliseconds ack_wait, std::chrono::milliseconds ack_hold, const LogSink& log,
          UplinkStatus& status)
      : name_(name), route_(std::move(route)), ack_wait_(ack_wait), ack_hold_(ack_hold), log_(log), status_(status) {
    check_route(name, route_);
    if (spool_options) {
      spool_max_records_ = spool_options->max_records;
      spool_.emplace(std::move(*spool_options));
    }
  }

  void connect(const dds::Participant& participant) {
    topic_ = std::make_unique<dds::Topic<T>>(participant);
    writer_ = std::make_unique<dds::Writer<T>>(participant, *topic_, route_.partitions,
                                               dds::QosOptions{.history_depth = static_cast<std::int32_t>(route_.history)});
    readers_seen_ = 0;
  }
  void disconnect() {
    writer_.reset();
    topic_.reset();
    written_.clear();
    held_.clear();   // their records stay in the spool, for the next subscriber
  }

  std::uint64_t publish(T value) {
    const std::uint64_t seq = spool_ ? spool_->next_sequence() : next_unspooled_++;
    value.sequence_number = seq;
    idl::validate(value);
    if (!spool_) {
      write(value);
      return seq;
    }
    if (writer_) catch_up();   // a subscriber that came since the last look gets the stored records first
    std::optional<std::string> spool_failure;
    try {
      spool_->append(seq, idl::encode(value));
    } catch (const spool::SpoolError& e) {
      spool_failure = e.what();
    }
    // Stored records wait for a subscriber; without one, writing now would only duplicate the replay.
    if (writer_ && (spool_failure || writer_->matched_readers() > 0)) {
      write(value);
      acknowledge(ack_wait_);
    }
    if (spool_failure) throw spool::SpoolError(*spool_failure);
    warn_when_nobody_listens();
    return seq;
  }

  void service(std::chrono::milliseconds ack_wait) {
    if (!writer_) return;
    catch_up();
    acknowledge(ack_wait);
    release_held();
  }

  // At stop: lets the holds of the acknowledged records run out, so that a clean stop leaves
  // behind only what nobody acknowledged.
  void finish_holds() {
    if (held_.empty()) return;
    std::this_thread::sleep_until(held_.back().at + ack_hold_);
    release_held();
  }

  // When more subscribers are matched than at the last look, every stored record is written again.
  void catch_up() {
    const std::uint32_t readers = writer_->matched_readers();
    if (spool_ && readers > readers_seen_ && spool_->size() > 0) replay();
    readers_seen_ = readers;
  }

  void acknowledge(std::chrono::milliseconds wait) {
    if (!writer_ || !spool_ || !unacknowledged_) return;
    const std::uint32_t readers = writer_->matched_readers();
    if (readers == 0) return;
    bool acked = false;
    try {
      acked = writer_->wait_for_acks(wait);
    } catch (const dds::DdsError& e) {
      log_(LogLevel::warn, e.what());
    }
    // Cyclone waits only for the readers still matched: one that left during the wait (a station
    // shutting down) "acknowledged" what it never took. Keep the records for the next
    // subscriber then; a duplicate, flagged by its sequence number, is cheaper than a loss.
    if (!acked || writer_->matched_readers() < readers) {
      log_(LogLevel::debug, std::string(name_) + ": " + std::to_string(written_.size()) +
                                " written record(s) stay in the spool: " +
                                (acked ? "a subscriber left while they were acknowledged" : "not acknowledged in time"));
      return;
    }
    // Everything written so far has reached every matched subscriber. A record stored while
    // nobody listened and not replayed yet was not written: it stays for the next replay.
    if (!written_.empty()) {
      log_(LogLevel::debug, std::string(name_) + " " + range(written_) + " acknowledged by " +
                                std::to_string(readers) + " subscriber(s)");
      held_.push_back({{written_.begin(), written_.end()}, matched_reader_handles(), std::chrono::steady_clock::now()});
    }
    written_.clear();
    unacknowledged_ = false;
    release_held();
  }

  std::size_t pending() const { return spool_ ? spool_->size() : 0; }
  std::uint64_t evicted() const { return spool_ ? spool_->evicted() : 0; }
  const spool::Spool* spool() const { return spool_ ? &*spool_ : nullptr; }
  const Route& route() const { return route_; }
  const char* name() const { return name_; }

 private:
  void write(const T& value) {
    if (!writer_) return;
    try {
      writer_->write(value);
      ++status_.written;
      unacknowledged_ = true;
      if (spool_) written_.insert(value.sequence_number);
      log_(LogLevel::debug, std::string(name_) + " #" + std::to_string(value.sequence_number) + " written to " +
                                std::to_string(writer_->matched_readers()) + " subscriber(s)");
    } catch (const std::exception& e) {
      ++status_.write_failures;
      log_(LogLevel::warn, std::string(e.what()) + (spool_ ? "; the record stays in the spool" : ""));
    }
  }

  // A partition nobody subscribes to is not an error, but its reports pile up: say so at 10, 100,
  // 1000... records waiting, so an operator sees it without a line per report.
  void warn_when_nobody_listens() {
    const std::size_t waiting = spool_->size();
    if (waiting < 10 || (writer_ && writer_->matched_readers() > 0)) return;
    for (std::size_t t = 10; t <= waiting; t *= 10)
      if (t == waiting)
        log_(LogLevel::warn, std::to_string(waiting) + " " + name_ + " wait in " + spool_->directory().string() +
                                 ": no subscriber in " + list(route_.partitions) +
                                 (writer_ ? "" : " (DDS not joined)") + "; the spool keeps the newest " +
                                 std::to_string(spool_max_records_) + " per topic");
  }

  // Cyclone acknowledges a sample when it arrives, not when the application takes it: a station
  // that is shutting down acknowledges what it never shows. So acknowledged records leave the
  // spool only once one of the subscribers that acknowledged them is still matched ack_hold later;
  // if all of them left by then, the records stay for the next subscriber (a duplicate, flagged
  // by its sequence number, is cheaper than a loss).
  void release_held() {
    const auto now = std::chrono::steady_clock::now();
    std::optional<std::vector<dds_instance_handle_t>> matched;
    while (!held_.empty() && now - held_.front().at >= ack_hold_) {
      const Held& h = held_.front();
      if (!matched) matched = matched_reader_handles();
      const bool stayed = std::any_of(h.readers.begin(), h.readers.end(), [&](dds_instance_handle_t r) {
        return std::find(matched->begin(), matched->end(), r) != matched->end();
      });
      if (stayed) {
        for (std::uint64_t seq : h.sequences)
          if (spool_->acknowledge(seq)) ++status_.acknowledged;
      } else {
        log_(LogLevel::debug, std::string(name_) + " " + range(h.sequences) +
                                  " stay in the spool: every subscriber that acknowledged them left within " +
                                  std::to_string(ack_hold_.count()) + " ms");
      }
      held_.pop_front();
    }
  }

  bool held(std::uint64_t seq) const {
    return std::any_of(held_.begin(), held_.end(), [&](const Held& h) {
      return std::binary_search(h.sequences.begin(), h.sequences.end(), seq);
    });
  }

  std::vector<dds_instance_handle_t> matched_reader_handles() const {
    if (!writer_) return {};
    // Room for a few that match between the count and the listing; more are not needed here.
    std::vector<dds_instance_handle_t> handles(writer_->matched_readers() + 4);
    const dds_return_t n = dds_get_matched_subscriptions(writer_->handle(), handles.data(), handles.size());
    handles.resize(n > 0 ? std::min(static_cast<std::size_t>(n), handles.size()) : 0);
    return handles;
  }

  template <class Sequences>
  static std::string range(const Sequences& s) {
    return "#" + std::to_string(*s.begin()) + (s.size() > 1 ? "-" + std::to_string(*s.rbegin()) : std::string());
  }

  void replay() {
    std::size_t replayed = 0;
    for (std::uint64_t seq : spool_->pending()) {
      // Acknowledged and held: a subscriber that is still matched has it, and a new one gets it
      // from the writer's history; writing it again would only duplicate it for everyone.
      if (held(seq)) continue;
      try {
        write(idl::decode<T>(spool_->read(seq)));
        ++replayed;
      } catch (const std::exception& e) {
        // A record that no longer decodes cannot be sent; dropping it keeps the rest flowing.
        log_(LogLevel::error, std::string(name_) + " record " + std::to_string(seq) + " in " +
                                  spool_->directory().string() + " is unreadable and is dropped: " + e.what());
        spool_->acknowledge(seq);
      }
    }
    status_.replayed += replayed;
    log_(LogLevel::info, "a subscriber appeared on " + std::string(name_) + " " + list(route_.partitions) + ": " +
                             std::to_string(replayed) + " stored record(s) written again");
  }

  const char* name_;
  Route route_;
  std::chrono::milliseconds ack_wait_;
  std::chrono::milliseconds ack_hold_;   // UplinkOptions::ack_hold
  const LogSink& log_;
  UplinkStatus& status_;
  std::optional<spool::Spool> spool_;
  std::unique_ptr<dds::Topic<T>> topic_;
  std::unique_ptr<dds::Writer<T>> writer_;
  std::size_t spool_max_records_ = 0;
  std::uint64_t next_unspooled_ = 1;
  std::uint32_t readers_seen_ = 0;
  bool unacknowledged_ = false;
  std::set<std::uint64_t> written_;   // stored records written through this writer, not yet acknowledged
  // Acknowledged records waiting for their hold to run out (see release_held()).
  struct Held {
    std::vector<std::uint64_t> sequences;          // ascending
    std::vector<dds_instance_handle_t> readers;   // the subscribers matched when they were acknowledged
    std::chrono::steady_clock::time_point at;
  };
  std::deque<Held> held_;
};

Uplink::Uplink(UplinkOptions options, LogSink log) : options_(std::move(options)), log_(std::move(log)) {
  auto spool_for = [&](const char* topic) {
    return spool::SpoolOptions{.directory = options_.spool_directory / topic,
                               .max_records = options_.spool_max_records,
                               .max_bytes = options_.spool_max_bytes,
                               .durable = options_.spool_durable};
  };
  std::filesystem::create_directories(options_.spool_directory);
  const auto wait = options_.ack_timeout, hold = options_.ack_hold;
  reports_ = std::make_unique<Channel<idl::SuperquadricReport>>("reports", options_.reports, spool_for("reports"),
                                                                wait, hold, log_, counters_);
  alarms_ = std::make_unique<Channel<idl::Alarm>>("alarms", options_.alarms, spool_for("alarms"), wait, hold, log_,
                                                  counters_);
  health_ = std::make_unique<Channel<idl::BrickHealth>>("health", options_.health, std::nullopt, wait, hold, log_,
                                                        counters_);
  geometry_ = std::make_unique<Channel<idl::GeometryBlob>>("geometry", options_.geometry, std::nullopt, wait, hold,
                                                           log_, counters_);
  for (const spool::Spool* s : {reports_->spool(), alarms_->spool()}) {
    for (const auto& m : s->recovery().messages) log_(LogLevel::warn, m);
    if (s->size() > 0)
      log_(LogLevel::info, std::to_string(s->size()) + " unacknowledged record(s) in " + s->directory().string() +
                               " will be written when a subscriber is matched");
  }
  try_connect();
}

Uplink::~Uplink() { disconnect(); }

void Uplink::disconnect() {
  // Endpoints before the participant that owns them.
  reports_->disconnect();
  alarms_->disconnect();
  health_->disconnect();
  geometry_->disconnect();
  dds_.reset();
}

void Uplink::try_connect() {
  last_attempt_ = std::chrono::steady_clock::now();
  try {
    dds_ = std::make_unique<Dds>(options_.participant);
    reports_->connect(dds_->participant);
    alarms_->connect(dds_->participant);
    health_->connect(dds_->participant);
    geometry_->connect(dds_->participant);
  } catch (const std::exception& e) {
    disconnect();
    // The same failure every retry_period would flood the log: say it once, and when it changes.
    if (last_failure_ != e.what())
      log_(LogLevel::error, "cannot join DDS domain " + std::to_string(options_.participant.domain_id) + ": " +
                                e.what() + "; reports and alarms are kept in the spool (" +
                                options_.spool_directory.string() + ") and DDS is tried again every " +
                                std::to_string(options_.retry_period.count() / 1000.0).substr(0, 4) + " s");
    last_failure_ = e.what();
    return;
  }
  if (!last_failure_.empty()) log_(LogLevel::info, "joined DDS after earlier failures");
  last_failure_.clear();
  log_(LogLevel::info, "publishing on DDS domain " + std::to_string(options_.participant.domain_id) +
                           (options_.participant.config_file.empty() ? std::string()
                                                                     : " (" + options_.participant.config_file + ")") +
                           ": reports " + list(options_.reports.partitions) + ", alarms " +
                           list(options_.alarms.partitions) + ", health " + list(options_.health.partitions) +
                           ", geometry " + list(options_.geometry.partitions));
}

std::uint64_t Uplink::publish(idl::SuperquadricReport report) { return reports_->publish(std::move(report)); }
std::uint64_t Uplink::publish(idl::Alarm alarm) { return alarms_->publish(std::move(alarm)); }
std::uint64_t Uplink::publish(idl::BrickHealth health) { return health_->publish(std::move(health)); }
std::uint64_t Uplink::publish(idl::GeometryBlob blob) { return geometry_->publish(std::move(blob)); }

void Uplink::service() {
  if (!dds_ && std::chrono::steady_clock::now() - last_attempt_ >= options_.retry_period) try_connect();
  if (!dds_) return;
  reports_->service(std::chrono::milliseconds(0));
  alarms_->service(std::chrono::milliseconds(0));
}

void Uplink::flush(std::chrono::milliseconds timeout) {
  if (!dds_) return;
  reports_->service(timeout);
  alarms_->service(timeout);
  reports_->finish_holds();
  alarms_->finish_holds();
}

UplinkStatus Uplink::status() const {
  UplinkStatus s = counters_;
  s.connected = dds_ != nullptr;
  s.pending_reports = reports_->pending();
  s.pending_alarms = alarms_->pending();
  s.evicted = reports_->evicted() + alarms_->evicted();
  return s;
}

}  // namespace sfc::uplink
