#include "sfc/dds/qos.hpp"

#include <stdexcept>
#include <string>

namespace sfc::dds {

void QosOptions::validate() const {
  if (history_depth < 0) {
    throw std::invalid_argument("QosOptions: history_depth = " + std::to_string(history_depth) +
                                ". Violated constraint: history_depth >= 0 (0 = keep all)");
  }
  if (max_blocking_time.count() < 0) {
    throw std::invalid_argument("QosOptions: max_blocking_time = " + std::to_string(max_blocking_time.count()) +
                                " ms. Violated constraint: max_blocking_time >= 0");
  }
  if (max_samples == 0 || max_samples < -1) {
    throw std::invalid_argument("QosOptions: max_samples = " + std::to_string(max_samples) +
                                ". Violated constraint: max_samples == -1 (unlimited) or max_samples >= 1");
  }
  if (history_depth > 0 && max_samples > 0 && history_depth > max_samples) {
    throw std::invalid_argument("QosOptions: history_depth = " + std::to_string(history_depth) +
                                " with max_samples = " + std::to_string(max_samples) +
                                ". Violated constraint: history_depth <= max_samples");
  }
}

QosPtr make_qos(const QosOptions& options) {
  options.validate();
  QosPtr qos(dds_create_qos());
  if (options.reliable) {
    dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(options.max_blocking_time.count()));
  } else {
    dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(qos.get(), options.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (options.history_depth == 0) {
    dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
  } else {
    dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, options.history_depth);
  }
  dds_qset_resource_limits(qos.get(), options.max_samples, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  // Cyclone serves late joiners from the durability-service history (default: the last sample
  // only), not from the writer history, so the two must agree for late joiners to get `depth`.
  dds_qset_durability_service(qos.get(), 0,
                              options.history_depth == 0 ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                              options.history_depth, options.max_samples, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return qos;
}

void set_partitions(dds_qos_t* qos, const std::vector<std::string>& partitions) {
  if (partitions.empty()) return;
  std::vector<const char*> names;
  names.reserve(partitions.size());
  for (const auto& p : partitions) names.push_back(p.c_str());
  dds_qset_partition(qos, static_cast<uint32_t>(names.size()), names.data());
}

}  // namespace sfc::dds
