// The peer publisher (peer_publisher.cpp) as a child process of a test, in the test's DDS domain;
// it ends when the object goes (its stdin closes).
//   sfc::test::PeerPublisher peer({.partition = "operator", .count = 10, .history_depth = 4});
//   ASSERT_EQ(peer.read_line(), "published 10");
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include "dds_test_environment.hpp"
#include "peer_process.hpp"

namespace sfc::test {

struct PeerOptions {
  std::string partition;
  int count = 1;
  int history_depth = 0;         // 0: keep all
  std::size_t draco_bytes = 0;   // > 0: large reports that travel in fragments
  bool idlc = false;             // publish on the idlc type instead of sfc_dds's own sertype
};

class PeerPublisher : public PeerProcess {
 public:
  explicit PeerPublisher(const PeerOptions& o) : PeerProcess(arguments(o), false, environment(o)) {}

 private:
  static std::vector<std::string> arguments(const PeerOptions& o) {
    std::vector<std::string> argv = {SFC_DDS_PEER_PUBLISHER, std::to_string(unique_domain_id()), loopback_config(),
                                     o.partition, std::to_string(o.count), std::to_string(o.history_depth)};
    if (o.draco_bytes > 0) argv.push_back(std::to_string(o.draco_bytes));
    return argv;
  }
  // The test's environment, with the peer's choice of report type.
  static std::vector<std::string> environment(const PeerOptions& o) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e)
      if (std::strncmp(*e, "SFC_DDS_REPORT_SERTYPE=", 23) != 0) env.emplace_back(*e);
    if (o.idlc) env.emplace_back("SFC_DDS_REPORT_SERTYPE=idlc");
    return env;
  }
};

}  // namespace sfc::test
