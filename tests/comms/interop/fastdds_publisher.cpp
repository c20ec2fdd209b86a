// A brick written with eProsima Fast DDS instead of Cyclone: it publishes the samples of
// sent_samples.hpp (among them a ~2 MB geometry blob) with the brick's QoS, so a test can check that
// Cyclone readers (sfc::dds, sfc listen) decode what another vendor writes.
//
//   sfc_interop_fastdds_publisher --domain 7 --profile fastdds-loopback.xml --readers 2 --timeout 60
//
// Partitions as the brick's routes would place them: reports, health and blobs in "operator", the
// alarms in "nuclear-experts", one more report in "archive". Waits until every writer has matched
// --readers readers, writes everything, waits until every reader acknowledged it, and exits 0;
// exits 1 when --timeout passes first (naming what it waited for), 2 on a usage or setup error.
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "fastdds_from_idl.hpp"
#include "fastdds_participant.hpp"
#include "sent_samples.hpp"
#include "sfc_reportPubSubTypes.h"

// Under ASan (the sanitized test build), Fast DDS 2.9 deletes a participant's statistics readers
// through a base pointer of another size; that defect is Fast DDS's, not the code under test.
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  int domain = 0;
  std::string profile_file;
  std::string profile_name = "sfc_loopback";
  int readers = 1;
  int timeout_s = 60;
};

class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The participant's topics (one per type name) and one publisher per partition.
class Publishing {
 public:
  explicit Publishing(fdds::DomainParticipant& participant) : participant_(participant) {}

  // A writer of `topic_name` in `partition` with the brick's QoS: reliable, transient-local,
  // keep-last 16 per brick. Asynchronous publication lets Fast DDS fragment a sample larger than a
  // datagram from its own thread, which its documentation asks for large data. `awaited`: whether
  // wait_for_readers() waits for this writer's readers.
  template <class PubSubType>
  fdds::DataWriter& writer(const char* topic_name, const std::string& partition, bool awaited = true) {
    fdds::Topic* topic = topic_for<PubSubType>(topic_name);
    fdds::PublisherQos pqos = fdds::PUBLISHER_QOS_DEFAULT;
    pqos.partition().push_back(partition.c_str());
    fdds::Publisher* publisher = participant_.create_publisher(pqos);
    if (publisher == nullptr) throw SetupError("cannot create a publisher in partition " + partition);
    fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 16;
    qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    fdds::DataWriter* writer = publisher->create_datawriter(topic, qos);
    if (writer == nullptr) throw SetupError(std::string("cannot create a writer on ") + topic_name);
    writers_.push_back({writer, std::string(topic_name) + " in " + partition, awaited});
    return *writer;
  }

  // Waits until every awaited writer has matched `count` readers; false (naming the first that has
  // not) when `deadline` passes first.
  bool wait_for_readers(int count, Clock::time_point deadline) {
    for (const auto& [writer, what, awaited] : writers_) {
      while (awaited) {
        fdds::PublicationMatchedStatus status;
        writer->get_publication_matched_status(status);
        if (status.current_count >= count) break;
        if (Clock::now() > deadline) {
          std::cerr << "sfc_interop_fastdds_publisher: " << what << " matched " << status.current_count << " of "
                    << count << " readers\n";
          return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
    return true;
  }

  bool wait_for_acks(Clock::time_point deadline) {
    for (const auto& [writer, what, awaited] : writers_) {
      const auto left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0 || writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(left)) != ReturnCode_t::RETCODE_OK) {
        std::cerr << "sfc_interop_fastdds_publisher: " << what << ": not every reader acknowledged every sample\n";
        return false;
      }
    }
    return true;
  }

 private:
  template <class PubSubType>
  fdds::Topic* topic_for(const char* topic_name) {
    if (fdds::TopicDescription* found = participant_.lookup_topicdescription(topic_name))
      return static_cast<fdds::Topic*>(found);
    fdds::TypeSupport type(new PubSubType());
    if (type.register_type(&participant_) != ReturnCode_t::RETCODE_OK)
      throw SetupError("cannot register type " + type.get_type_name());
    fdds::Topic* topic = participant_.create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw SetupError(std::string("cannot create topic ") + topic_name);
    return topic;
  }

  struct Named {
    fdds::DataWriter* writer;
    std::string what;
    bool awaited;
  };
  fdds::DomainParticipant& participant_;
  std::vector<Named> writers_;
};

template <class Value>
void write_all(fdds::DataWriter& writer, const std::vector<Value>& values) {
  for (const Value& v : values) {
    auto sample = sfc::interop_test::to_fastdds(v);
    if (!writer.write(&sample)) throw std::runtime_error("write failed for sequence " + std::to_string(v.sequence_number));
  }
}

int publish(fdds::DomainParticipant& participant, const Options& options) {
  namespace report = sfc::report;
  const sfc::interop_test::SentSamples sent = sfc::interop_test::sent_samples();

  Publishing pub(participant);
  auto& reports = pub.writer<report::SuperquadricReportPubSubType>("SfcSuperquadricReport", "operator");
  // The test has no reader of the archive: its report must stay unseen by the operator's readers.
  auto& archive = pub.writer<report::SuperquadricReportPubSubType>("SfcSuperquadricReport", "archive", false);
  auto& alarms = pub.writer<report::AlarmPubSubType>("SfcAlarm", "nuclear-experts");
  auto& health = pub.writer<report::BrickHealthPubSubType>("SfcBrickHealth", "operator");
  auto& geometry = pub.writer<report::GeometryBlobPubSubType>("SfcGeometryBlob", "operator");

  write_all(archive, std::vector{sent.hidden});
  const auto deadline = Clock::now() + std::chrono::seconds(options.timeout_s);
  std::cerr << "sfc_interop_fastdds_publisher: waiting for " << options.readers << " reader(s) on domain "
            << options.domain << "\n";
  if (!pub.wait_for_readers(options.readers, deadline)) return 1;
  write_all(reports, sent.reports);
  write_all(alarms, sent.alarms);
  write_all(health, sent.health);
  write_all(geometry, sent.blobs);
  // A reader that leaves before it acknowledged (sfc listen stops after --count) holds this up
  // until Fast DDS drops it at the end of its participant's lease (10 s for Cyclone's default).
  if (!pub.wait_for_acks(deadline)) return 1;
  std::cerr << "sfc_interop_fastdds_publisher: " << sent.count() << " samples acknowledged\n";
  return 0;
}

int run(const Options& options) {
  fdds::DomainParticipant* participant = sfc::interop::create_participant(
      "sfc_interop_fastdds_publisher", options.domain, options.profile_file, options.profile_name);
  if (participant == nullptr) return 2;
  int status = 0;
  try {
    status = publish(*participant, options);
  } catch (const SetupError& e) {
    std::cerr << "sfc_interop_fastdds_publisher: " << e.what() << "\n";
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "sfc_interop_fastdds_publisher: " << e.what() << "\n";
    status = 1;
  }
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"Publish the SFC interoperability samples with Fast DDS"};
  app.add_option("--domain", options.domain, "DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--profile", options.profile_file, "Fast DDS XML profiles file (default: Fast DDS defaults)");
  app.add_option("--profile-name", options.profile_name, "participant profile in that file")->capture_default_str();
  app.add_option("--readers", options.readers, "readers each operator/expert writer waits for")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--timeout", options.timeout_s, "seconds; exit 1 if the readers did not match or acknowledge")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run(options);
}
