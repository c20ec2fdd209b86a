// What the DDS tests share: a DDS domain of their own and the loopback Cyclone config.
//
// Each test executable takes its domain id from its process id so that ctest -j runs of several
// executables never see each other's samples (Cyclone ports are derived from the domain id).
#pragma once

#include <unistd.h>

#include <string>

#include "sfc/dds/participant.hpp"

namespace sfc::test {

inline dds_domainid_t unique_domain_id() { return static_cast<dds_domainid_t>(getpid() % 200 + 1); }

inline std::string loopback_config() { return SFC_DDS_LOOPBACK_CONFIG; }

inline dds::ParticipantOptions loopback_participant() {
  return {.domain_id = unique_domain_id(), .config_file = loopback_config()};
}

}  // namespace sfc::test
