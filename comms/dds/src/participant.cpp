#include "sfc/dds/participant.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "sfc/dds/dds_error.hpp"

namespace sfc::dds {

// Cyclone keeps one configuration per domain per process: the first participant creates the
// domain from its file, later participants with the same file share it (reference counted).
struct Participant::DomainLease {
  dds_entity_t domain = 0;
  std::string config_file;
  ~DomainLease() {
    if (domain > 0) dds_delete(domain);
  }
};

namespace {

std::mutex registry_mutex;
std::map<dds_domainid_t, std::weak_ptr<void>>& registry() {
  static std::map<dds_domainid_t, std::weak_ptr<void>> domains;
  return domains;
}

std::string checked_config_path(const std::string& file) {
  std::error_code ec;
  const auto path = std::filesystem::absolute(file, ec);
  if (ec || !std::filesystem::is_regular_file(path, ec)) {
    throw DdsError(0, "Cyclone DDS config file '" + file +
                          "' does not exist or is not a regular file. Violated constraint: "
                          "config_file names a readable Cyclone XML file (see configs/dds/)");
  }
  std::ifstream probe(path);
  if (!probe) {
    throw DdsError(0, "Cyclone DDS config file '" + path.string() + "' cannot be read (permissions?)");
  }
  return path.string();
}

}  // namespace

Participant::Participant(const ParticipantOptions& options) : domain_id_(options.domain_id) {
  if (!options.config_file.empty()) {
    if (options.domain_id == DDS_DOMAIN_DEFAULT || options.domain_id > 230) {
      throw DdsError(0, "ParticipantOptions: domain_id = " + std::to_string(options.domain_id) +
                            " with config_file '" + options.config_file +
                            "'. Violated constraint: 0 <= domain_id <= 230");
    }
    const std::string path = checked_config_path(options.config_file);
    std::lock_guard lock(registry_mutex);
    auto& slot = registry()[options.domain_id];
    auto existing = std::static_pointer_cast<DomainLease>(slot.lock());
    if (existing) {
      if (existing->config_file != path) {
        throw DdsError(DDS_RETCODE_PRECONDITION_NOT_MET,
                       "domain " + std::to_string(options.domain_id) + " already runs in this process with config '" +
                           existing->config_file + "'; cannot also use '" + path +
                           "'. Violated constraint: one Cyclone config per domain per process");
      }
      domain_ = existing;
    } else {
      auto lease = std::make_shared<DomainLease>();
      lease->config_file = path;
      // Cyclone reads "file://" URIs itself, so its own diagnostics name the file and line.
      const std::string uri = "file://" + path;
      lease->domain = check(dds_create_domain(options.domain_id, uri.c_str()), "dds_create_domain",
                            "domain " + std::to_string(options.domain_id) + ", config '" + path +
                                "' (Cyclone printed the reason above if the XML is invalid)");
      domain_ = lease;
      slot = lease;
    }
  }
  participant_ = check(dds_create_participant(options.domain_id, nullptr, nullptr), "dds_create_participant",
                       "domain " + std::to_string(options.domain_id) +
                           (options.config_file.empty() ? ", config from CYCLONEDDS_URI"
                                                        : ", config '" + options.config_file + "'"));
}

Participant::~Participant() {
  if (participant_ > 0) dds_delete(participant_);
}

}  // namespace sfc::dds
