// What the manifest says about a brick's uplink: the DDS domain and Cyclone config, where each
// topic goes (its route: partitions and history), the spool, and the timing of acknowledgements.
//
//   config:
//     domain: 0
//     dds_config: dds/loopback.xml              # empty: CYCLONEDDS_URI, as for any Cyclone program
//     spool: {directory: "", max_records: 10000, max_mb: 256}
//     routes:
//       reports: {partitions: [operator, archive], history: 32}
//       alarms:  {partitions: [nuclear-experts], history: 32}
//       health:  {partitions: [operator], history: 1}
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sfc/dds/participant.hpp"

namespace sfc::uplink {

struct Route {
  std::vector<std::string> partitions{"operator"};
  std::uint32_t history = 32;   // samples kept per brick for late joiners; 0 = all
};

struct UplinkOptions {
  dds::ParticipantOptions participant;
  Route reports, alarms, health{{"operator"}, 1}, geometry{{"operator"}, 2};
  std::filesystem::path spool_directory;   // holds reports/ and alarms/
  std::size_t spool_max_records = 10000;   // per topic
  std::uintmax_t spool_max_bytes = 256ULL << 20;
  bool spool_durable = true;               // fsync; off only in benchmarks of the logic
  std::chrono::milliseconds ack_timeout{500};     // wait after a write for subscribers to acknowledge it
  // An acknowledged record leaves the spool once a subscriber that acknowledged it is still
  // matched this long after: DDS acknowledges on arrival, so a station that was shutting down
  // may have acknowledged what it never showed.
  std::chrono::milliseconds ack_hold{2000};
  std::chrono::milliseconds retry_period{5000};   // between attempts to join DDS after a failure
  std::string vehicle_id;
  float speed_m_per_s = 0.0F;
  std::uint32_t max_unexplained_points = 20000;
  int position_bits = 12;   // Draco, for unexplained points and geometry blobs

  // From a dds-publisher config already checked against its schema (defaults filled in).
  // `brick_id` names the default spool directory.
  static UplinkOptions from_json(const nlohmann::json& config, const std::string& brick_id);
};

// Where a brick keeps its spool when the manifest does not say: systemd's StateDirectory when the
// unit has one ($STATE_DIRECTORY), else $XDG_STATE_HOME/sfc/<brick>, else ~/.local/state/sfc/<brick>.
std::filesystem::path default_spool_directory(const std::string& brick_id);

}  // namespace sfc::uplink
