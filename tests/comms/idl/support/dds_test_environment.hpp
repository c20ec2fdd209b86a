// What the DDS tests share: a DDS domain of their own and the loopback Cyclone config.
//
// Each test process takes a domain no other test process on this machine holds, so that ctest -j
// runs of several executables never see each other's samples (Cyclone ports are derived from the
// domain id). It used to be the process id modulo 200: two processes whose ids agreed modulo 200
// shared a domain, and now and then an interop test matched another test's participants.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "sfc/dds/participant.hpp"

namespace sfc::test {

// The first free domain from one derived from the process id, held by an advisory lock on a file
// in the temporary directory for as long as this process lives (the kernel drops it at exit,
// also after a crash). Children are given the domain on their command line.
inline dds_domainid_t unique_domain_id() {
  static const dds_domainid_t id = [] {
    constexpr int kDomains = 200;   // ids 1..200 keep every Cyclone port below 65536
    for (int k = 0; k < kDomains; ++k) {
      const int domain = (static_cast<int>(getpid()) + k) % kDomains + 1;
      const auto path = std::filesystem::temp_directory_path() / ("sfc-test-dds-domain-" + std::to_string(domain) + ".lock");
      const int fd = open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (flock(fd, LOCK_EX | LOCK_NB) == 0) return static_cast<dds_domainid_t>(domain);   // fd stays open
      close(fd);
    }
    return static_cast<dds_domainid_t>(getpid() % kDomains + 1);
  }();
  return id;
}

inline std::string loopback_config() { return SFC_DDS_LOOPBACK_CONFIG; }

inline dds::ParticipantOptions loopback_participant() {
  return {.domain_id = unique_domain_id(), .config_file = loopback_config()};
}

}  // namespace sfc::test
