// A station written with eProsima Fast DDS instead of Cyclone: it proves that the @final report
// types of comms/idl/sfc_report.idl, compiled by fastddsgen, read what the brick's Cyclone writers
// send.
//
//   sfc_interop_fastdds_subscriber --domain 7 --profile fastdds-loopback.xml --partition operator
//                                  --count 5 --timeout 30 --out /tmp/blobs
//                                  [--identity-ca PEM --identity-cert PEM --private-key PEM
//                                   --permissions-ca PEM --governance P7S --permissions P7S]
//
// Joins the domain with the participant profile of the XML file (see fastdds-loopback.xml: how a
// Fast DDS participant finds Cyclone peers on 127.0.0.1 without multicast), subscribes to the four
// report topics in the given partitions (default "*") with the brick's QoS (reliable,
// transient-local, keep-last 16 per brick), and prints each sample as one JSON line on stdout
// (sample_json.hpp). With --out, every Draco blob is also written as <brick>-<topic>-<seq>.drc and
// its JSON names the file. Exits 0 after --count samples, 1 when --timeout passes first
// ("timeout after S s: received k of N samples"), 2 on a usage or setup error. The six security files
// (all or none) turn on Fast DDS's builtin authentication, access control and encryption.
#include <CLI/CLI.hpp>

#include <cctype>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "fastdds_participant.hpp"
#include "sample_json.hpp"
#include "sfc_reportPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using sfc::interop::SecurityFiles;

namespace {

// Shared by the four listeners: the output stream, the sample count, and the wake-up of main().
class Output {
 public:
  Output(std::size_t wanted, std::optional<std::filesystem::path> out_dir)
      : wanted_(wanted), out_dir_(std::move(out_dir)) {}

  // Writes the blob under --out (if given) and records its file name in `bytes_json`.
  void save_blob(const std::string& brick, const char* topic, std::uint64_t sequence,
                 const std::vector<uint8_t>& blob, nlohmann::ordered_json& bytes_json) {
    if (!out_dir_ || blob.empty()) return;
    const auto path = *out_dir_ / (file_safe(brick) + "-" + topic + "-" + std::to_string(sequence) + ".drc");
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(blob.data()), static_cast<std::streamsize>(blob.size()));
    if (!file) {
      std::cerr << "sfc_interop_fastdds_subscriber: cannot write " << path << "\n";
      return;
    }
    bytes_json["file"] = path.string();
  }

  void print(const nlohmann::ordered_json& sample) {
    std::lock_guard lock(mutex_);
    std::cout << sample.dump() << std::endl;
    ++received_;
    if (wanted_ > 0 && received_ >= wanted_) done_.notify_all();
  }

  // True when `wanted` samples arrived before `timeout`.
  bool wait(std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    return done_.wait_for(lock, timeout, [&] { return wanted_ > 0 && received_ >= wanted_; });
  }

  std::size_t received() {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  static std::string file_safe(std::string s) {
    for (char& c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
    return s;
  }

  std::mutex mutex_;
  std::condition_variable done_;
  std::size_t wanted_;
  std::size_t received_ = 0;
  std::optional<std::filesystem::path> out_dir_;
};

// Where a sample type keeps its Draco blob, if it has one.
void save_blobs(Output& out, const sfc::report::SuperquadricReport& r, nlohmann::ordered_json& j) {
  out.save_blob(r.brick_id(), "report", r.sequence_number(), r.unexplained_points_draco(),
                j["unexplained_points_draco"]);
}
void save_blobs(Output& out, const sfc::report::GeometryBlob& b, nlohmann::ordered_json& j) {
  out.save_blob(b.brick_id(), "geometry", b.sequence_number(), b.draco(), j["draco"]);
}
void save_blobs(Output&, const sfc::report::Alarm&, nlohmann::ordered_json&) {}
void save_blobs(Output&, const sfc::report::BrickHealth&, nlohmann::ordered_json&) {}

template <class T>
class PrintingListener : public fdds::DataReaderListener {
 public:
  PrintingListener(Output& out, std::string topic) : out_(out), topic_(std::move(topic)) {}

  void on_data_available(fdds::DataReader* reader) override {
    T sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;   // a dispose or unregister notice carries no sample
      nlohmann::ordered_json j = sfc::interop::to_json(sample);
      save_blobs(out_, sample, j);
      out_.print(j);
    }
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    std::cerr << "sfc_interop_fastdds_subscriber: " << topic_ << ": "
              << (status.current_count_change > 0 ? "matched" : "lost") << " a writer ("
              << status.current_count << " matched)\n";
  }

  void on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& status) override {
    std::cerr << "sfc_interop_fastdds_subscriber: " << topic_ << ": a writer offers an incompatible QoS (policy id "
              << status.last_policy_id << ")\n";
  }

  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) override {
    std::cerr << "sfc_interop_fastdds_subscriber: " << topic_ << ": " << status.total_count << " sample(s) lost\n";
  }

 private:
  Output& out_;
  std::string topic_;
};

struct Options {
  int domain = 0;
  std::string profile_file;
  std::string profile_name = "sfc_loopback";
  std::vector<std::string> partitions{"*"};
  std::size_t count = 0;
  int timeout_s = 30;
  std::string out_dir;
  int history_depth = 16;
  SecurityFiles security;
};


// One topic's topic, listener and reader; the participant owns and deletes the entities.
template <class PubSubType>
void subscribe(fdds::DomainParticipant& participant, fdds::Subscriber& subscriber, const char* topic_name,
               const Options& options, Output& out,
               std::vector<std::unique_ptr<fdds::DataReaderListener>>& listeners) {
  fdds::TypeSupport type(new PubSubType());
  if (type.register_type(&participant) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot register type " + type.get_type_name());
  fdds::Topic* topic = participant.create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error(std::string("cannot create topic ") + topic_name);

  // The brick's QoS (docs/report-format.md): reliable, transient-local, keep-last per brick.
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = options.history_depth;

  using Sample = typename PubSubType::type;
  listeners.push_back(std::make_unique<PrintingListener<Sample>>(out, topic_name));
  if (subscriber.create_datareader(topic, qos, listeners.back().get()) == nullptr)
    throw std::runtime_error(std::string("cannot create a reader on ") + topic_name);
}

int run(const Options& options) {
  std::optional<std::filesystem::path> out_dir;
  if (!options.out_dir.empty()) {
    out_dir = options.out_dir;
    std::filesystem::create_directories(*out_dir);
  }
  fdds::DomainParticipant* participant = sfc::interop::create_participant(
      "sfc_interop_fastdds_subscriber", options.domain, options.profile_file, options.profile_name, &options.security);
  if (participant == nullptr) return 2;

  Output out(options.count, out_dir);
  std::vector<std::unique_ptr<fdds::DataReaderListener>> listeners;
  int status = 0;
  try {
    // Partitions are a subscriber QoS, as on the Cyclone side.
    fdds::SubscriberQos sqos = fdds::SUBSCRIBER_QOS_DEFAULT;
    for (const auto& p : options.partitions) sqos.partition().push_back(p.c_str());
    fdds::Subscriber* subscriber = participant->create_subscriber(sqos);
    if (subscriber == nullptr) throw std::runtime_error("cannot create a subscriber");
    subscribe<sfc::report::SuperquadricReportPubSubType>(*participant, *subscriber, "SfcSuperquadricReport",
                                                         options, out, listeners);
    subscribe<sfc::report::AlarmPubSubType>(*participant, *subscriber, "SfcAlarm", options, out, listeners);
    subscribe<sfc::report::BrickHealthPubSubType>(*participant, *subscriber, "SfcBrickHealth", options, out,
                                                  listeners);
    subscribe<sfc::report::GeometryBlobPubSubType>(*participant, *subscriber, "SfcGeometryBlob", options, out,
                                                   listeners);
    std::cerr << "sfc_interop_fastdds_subscriber: listening on domain " << options.domain << "\n";
    if (!out.wait(std::chrono::seconds(options.timeout_s))) {
      if (options.count > 0) {
        std::cerr << "sfc_interop_fastdds_subscriber: timeout after " << options.timeout_s << " s: received "
                  << out.received() << " of " << options.count << " samples\n";
        status = 1;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "sfc_interop_fastdds_subscriber: " << e.what() << "\n";
    status = 2;
  }
  // Readers go before their listeners.
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"Subscribe to the SFC report topics with Fast DDS and print each sample as JSON"};
  app.add_option("--domain", options.domain, "DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--profile", options.profile_file, "Fast DDS XML profiles file (default: Fast DDS defaults)");
  app.add_option("--profile-name", options.profile_name, "participant profile in that file")
      ->capture_default_str();
  app.add_option("--partition", options.partitions, "partition to read (repeatable; DDS wildcards allowed)")
      ->capture_default_str();
  app.add_option("--count", options.count, "exit 0 after this many samples (0: run until the timeout)");
  app.add_option("--timeout", options.timeout_s, "seconds; exit 1 if fewer than --count samples arrived")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--out", options.out_dir, "directory for the Draco blobs received (.drc)");
  app.add_option("--history", options.history_depth, "KEEP_LAST depth per brick")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  CLI::Option_group* security = options.security.add_options(app);
  try {
    app.parse(argc, argv);
    SecurityFiles::check(security);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run(options);
}
