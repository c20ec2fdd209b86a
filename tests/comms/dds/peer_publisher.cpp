// Test helper: publishes reports from its own process, then stays until its stdin closes.
//   test_dds_peer_publisher DOMAIN CONFIG PARTITION COUNT HISTORY_DEPTH [DRACO_BYTES]
// Prints "published N" once all N reports are written, so the test knows when to join late.
// DRACO_BYTES makes each report carry that many bytes of points (sample_large_report), so that
// it travels in many fragments. Environment SFC_DDS_REPORT_SERTYPE=idlc publishes on the idlc type.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "large_reports.hpp"
#include "sfc/dds/endpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 6 && argc != 7) {
    std::cerr << "usage: test_dds_peer_publisher DOMAIN CONFIG PARTITION COUNT HISTORY_DEPTH [DRACO_BYTES]\n";
    return 2;
  }
  try {
    const auto domain = static_cast<dds_domainid_t>(std::stoul(argv[1]));
    sfc::dds::Participant participant({.domain_id = domain, .config_file = argv[2]});
    sfc::dds::Topic<sfc::idl::SuperquadricReport> topic(participant);
    sfc::dds::Writer<sfc::idl::SuperquadricReport> writer(participant, topic, {argv[3]},
                                                          {.history_depth = std::stoi(argv[5])});
    const unsigned long count = std::stoul(argv[4]);
    const std::size_t draco_bytes = argc == 7 ? std::stoul(argv[6]) : 0;
    for (unsigned long i = 1; i <= count; ++i)
      writer.write(draco_bytes > 0 ? sfc::test::sample_large_report(i, draco_bytes) : sfc::test::sample_report(i));
    std::cout << "published " << count << std::endl;
    // Stay alive, serving the transient-local history, until the test closes our stdin.
    for (int c = std::getchar(); c != EOF; c = std::getchar()) {
    }
  } catch (const std::exception& e) {
    std::cerr << "test_dds_peer_publisher: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
