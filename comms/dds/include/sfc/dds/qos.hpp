// The QoS the report topics use, as validated options.
//
// Reports are state: a collection point that joins late must get the latest reports of every
// brick, so the defaults are RELIABLE + TRANSIENT_LOCAL durability with KEEP_LAST history of
// `history_depth` samples per instance (an instance is one brick: brick_id is the key). Writers
// and readers must both ask for transient-local for late joiners to be served.
//
//   sfc::dds::QosOptions qos{.history_depth = 32};
//   qos.validate();   // throws std::invalid_argument naming the bad field
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <dds/dds.h>

namespace sfc::dds {

struct QosOptions {
  bool reliable = true;
  bool transient_local = true;
  // KEEP_LAST depth per brick; 0 means KEEP_ALL (bounded by max_samples).
  std::int32_t history_depth = 16;
  // How long a reliable write may block on a full history before it fails with a timeout.
  std::chrono::milliseconds max_blocking_time{1000};
  // Resource limit on samples held per entity (KEEP_ALL readers and writers); -1 is unlimited.
  std::int32_t max_samples = -1;

  void validate() const;
};

// dds_qos_t owned by a unique_ptr; create with make_qos().
struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

// The Cyclone QoS for `options` (validated), with `partitions` when not empty.
QosPtr make_qos(const QosOptions& options);
void set_partitions(dds_qos_t* qos, const std::vector<std::string>& partitions);

}  // namespace sfc::dds
