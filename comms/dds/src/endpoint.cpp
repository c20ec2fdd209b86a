#include "sfc/dds/endpoint.hpp"

#include <thread>

namespace sfc::dds::detail {

std::string describe(const char* topic_name, const std::vector<std::string>& partitions) {
  std::string s = "topic '";
  s += topic_name;
  s += "', partitions [";
  for (std::size_t i = 0; i < partitions.size(); ++i) {
    if (i > 0) s += ", ";
    s += partitions[i];
  }
  return s + "]";
}

dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor, const char* name) {
  return check(dds_create_topic(participant, descriptor, name, nullptr, nullptr), "dds_create_topic",
               std::string("topic '") + name + "', type '" + descriptor->m_typename + "'");
}

namespace {

void check_partitions(const char* topic_name, const std::vector<std::string>& partitions) {
  if (partitions.empty()) {
    throw DdsError(0, describe(topic_name, partitions) +
                          ": no partition given. Violated constraint: at least one partition (a collection point "
                          "such as \"operator\", or \"*\" for a reader of every partition)");
  }
  for (const auto& p : partitions) {
    if (p.empty()) {
      throw DdsError(0, describe(topic_name, partitions) +
                            ": empty partition name. Violated constraint: partition names are non-empty");
    }
  }
}

}  // namespace

dds_entity_t create_writer(dds_entity_t participant, dds_entity_t topic, const char* topic_name,
                           const std::vector<std::string>& partitions, const QosOptions& options) {
  check_partitions(topic_name, partitions);
  for (const auto& p : partitions) {
    // Writers name concrete collection points; a wildcard would publish nowhere in particular.
    if (p.find_first_of("*?") != std::string::npos) {
      throw DdsError(0, describe(topic_name, partitions) + ": partition '" + p +
                            "' has a wildcard. Violated constraint: writer partitions are plain names");
    }
  }
  const std::string subject = describe(topic_name, partitions);
  QosPtr pub_qos(dds_create_qos());
  set_partitions(pub_qos.get(), partitions);
  const dds_entity_t publisher = check(dds_create_publisher(participant, pub_qos.get(), nullptr),
                                       "dds_create_publisher", subject);
  const QosPtr qos = make_qos(options);
  const dds_return_t writer = dds_create_writer(publisher, topic, qos.get(), nullptr);
  if (writer < 0) dds_delete(publisher);
  return check(writer, "dds_create_writer", subject);
}

dds_entity_t create_reader(dds_entity_t participant, dds_entity_t topic, const char* topic_name,
                           const std::vector<std::string>& partitions, const QosOptions& options) {
  check_partitions(topic_name, partitions);
  const std::string subject = describe(topic_name, partitions);
  QosPtr sub_qos(dds_create_qos());
  set_partitions(sub_qos.get(), partitions);
  const dds_entity_t subscriber = check(dds_create_subscriber(participant, sub_qos.get(), nullptr),
                                        "dds_create_subscriber", subject);
  const QosPtr qos = make_qos(options);
  const dds_return_t reader = dds_create_reader(subscriber, topic, qos.get(), nullptr);
  if (reader < 0) dds_delete(subscriber);
  return check(reader, "dds_create_reader", subject);
}

std::uint32_t matched_subscriptions(dds_entity_t writer) {
  dds_publication_matched_status_t status{};
  check(dds_get_publication_matched_status(writer, &status), "dds_get_publication_matched_status", "writer");
  return status.current_count;
}

std::uint32_t matched_publications(dds_entity_t reader) {
  dds_subscription_matched_status_t status{};
  check(dds_get_subscription_matched_status(reader, &status), "dds_get_subscription_matched_status", "reader");
  return status.current_count;
}

bool wait_until(const std::chrono::milliseconds timeout, std::uint32_t (*count)(dds_entity_t), dds_entity_t entity,
                std::uint32_t wanted) {
  // Discovery completes in milliseconds on loopback; polling keeps this free of listener threads.
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (count(entity) < wanted) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool wait_for_acks(dds_entity_t writer, std::chrono::milliseconds timeout, const std::string& subject) {
  const dds_return_t rc = dds_wait_for_acks(writer, DDS_MSECS(timeout.count()));
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  check(rc, "dds_wait_for_acks", subject);
  return true;
}

void write(dds_entity_t writer, const void* sample, const std::string& subject) {
  check(dds_write(writer, sample), "dds_write", subject);
}

dds_entity_t create_data_waitset(dds_entity_t participant, dds_entity_t reader, const std::string& subject) {
  const dds_entity_t waitset = check(dds_create_waitset(participant), "dds_create_waitset", subject);
  const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  if (condition < 0) dds_delete(waitset);
  check(condition, "dds_create_readcondition", subject);
  const dds_return_t rc = dds_waitset_attach(waitset, condition, reader);
  if (rc < 0) dds_delete(waitset);
  check(rc, "dds_waitset_attach", subject);
  return waitset;
}

void set_data_listener(dds_entity_t reader, void (*fn)(dds_entity_t, void*), void* arg, const std::string& subject) {
  if (fn == nullptr) {
    // Cyclone waits for a listener call in progress before this returns.
    check(dds_set_listener(reader, nullptr), "dds_set_listener", subject);
    return;
  }
  dds_listener_t* listener = dds_create_listener(nullptr);
  // reset_on_invoke: each arrival after a call triggers the next call.
  dds_lset_data_available_arg(listener, fn, arg, true);
  const dds_return_t rc = dds_set_listener(reader, listener);
  dds_delete_listener(listener);
  check(rc, "dds_set_listener", subject);
}

bool wait_for_data(dds_entity_t waitset, std::chrono::milliseconds timeout, const std::string& subject) {
  const dds_return_t n = dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(timeout.count()));
  check(n, "dds_waitset_wait", subject);
  return n > 0;
}

}  // namespace sfc::dds::detail
