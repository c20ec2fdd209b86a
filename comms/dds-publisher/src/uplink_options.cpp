#include "sfc/uplink/uplink_options.hpp"

#include "sfc/plugin.hpp"

#include <cstdlib>
#include <stdexcept>

namespace sfc::uplink {
namespace {

Route route_from(const nlohmann::json& config, const char* name, Route fallback) {
  if (!config.contains("routes") || !config["routes"].contains(name)) return fallback;
  const auto& r = config["routes"][name];
  Route route = fallback;
  if (r.contains("partitions")) route.partitions = r["partitions"].get<std::vector<std::string>>();
  if (r.contains("history")) route.history = r["history"].get<std::uint32_t>();
  return route;
}

std::chrono::milliseconds seconds(const nlohmann::json& config, const char* key, std::chrono::milliseconds fallback) {
  if (!config.contains(key)) return fallback;
  return std::chrono::milliseconds(static_cast<std::int64_t>(config[key].get<double>() * 1000.0));
}

}  // namespace

std::filesystem::path default_spool_directory(const std::string& brick_id) {
  try {
    return default_state_directory(brick_id, "spool");
  } catch (const std::runtime_error&) {
    throw std::runtime_error("no spool directory: set the dds-publisher config 'spool.directory', or HOME, "
                             "XDG_STATE_HOME or STATE_DIRECTORY");
  }
}

UplinkOptions UplinkOptions::from_json(const nlohmann::json& config, const std::string& brick_id) {
  UplinkOptions o;
  o.participant.domain_id = config.value("domain", 0);
  o.participant.config_file = config.value("dds_config", std::string());
  const nlohmann::json security = config.value("security", nlohmann::json::object());
  auto& sec = o.participant.security;
  sec.identity_ca = security.value("identity_ca", std::string());
  sec.identity_certificate = security.value("identity_certificate", std::string());
  sec.private_key = security.value("private_key", std::string());
  sec.permissions_ca = security.value("permissions_ca", std::string());
  sec.governance = security.value("governance", std::string());
  sec.permissions = security.value("permissions", std::string());
  sec.library_dir = security.value("library_dir", std::string());
  o.reports = route_from(config, "reports", o.reports);
  o.alarms = route_from(config, "alarms", o.alarms);
  o.health = route_from(config, "health", o.health);
  o.geometry = route_from(config, "geometry", o.geometry);
  const nlohmann::json spool = config.value("spool", nlohmann::json::object());
  const std::string directory = spool.value("directory", std::string());
  o.spool_directory = directory.empty() ? default_spool_directory(brick_id) : std::filesystem::path(directory);
  o.spool_max_records = spool.value("max_records", o.spool_max_records);
  o.spool_max_bytes = static_cast<std::uintmax_t>(spool.value("max_mb", 256.0) * 1024.0 * 1024.0);
  o.spool_durable = spool.value("fsync", true);
  o.ack_timeout = seconds(config, "ack_timeout", o.ack_timeout);
  o.ack_hold = seconds(config, "ack_hold", o.ack_hold);
  o.retry_period = seconds(config, "retry_period", o.retry_period);
  o.vehicle_id = config.value("vehicle_id", std::string());
  o.speed_m_per_s = config.value("speed", 0.0F);
  const nlohmann::json points = config.value("unexplained_points", nlohmann::json::object());
  o.max_unexplained_points = points.value("max", o.max_unexplained_points);
  o.position_bits = points.value("position_bits", o.position_bits);
  return o;
}

}  // namespace sfc::uplink
