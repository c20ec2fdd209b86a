// DDS Security across vendors, with the test PKI of tests/comms/security: a brick with Cyclone's
// security plugins publishes reports, a Fast DDS station holding the operator's identity and grant
// authenticates, is allowed to read and decrypts them, and a Fast DDS station without security,
// started at the same time, receives nothing. (A secure Fast DDS 2.9 *brick* cannot reach a secure
// Cyclone 0.10 reader: docs/comms.md, "What was verified".)
#include <gtest/gtest.h>

#include <csignal>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "dds_test_environment.hpp"
#include "pki_fixture.hpp"
#include "received_json.hpp"
#include "sample_reports.hpp"
#include "sfc/dds/endpoint.hpp"

using namespace sfc;
using namespace std::chrono_literals;

namespace {

using Station = interop_test::Child;
using interop_test::read_file;
using interop_test::wait_exit;

// `args` followed by the six security flags of `who`'s files.
std::vector<std::string> with_identity(std::vector<std::string> args, const std::filesystem::path& pki,
                                       const std::string& who) {
  const dds::SecurityOptions id = test::test_identity(pki, who);
  for (const auto& [flag, file] : {std::pair{"--identity-ca", id.identity_ca},
                                   {"--identity-cert", id.identity_certificate},
                                   {"--private-key", id.private_key},
                                   {"--permissions-ca", id.permissions_ca},
                                   {"--governance", id.governance},
                                   {"--permissions", id.permissions}}) {
    args.emplace_back(flag);
    args.push_back(file);
  }
  return args;
}

std::vector<std::string> station_args(dds_domainid_t domain, const std::string& count, const std::string& timeout) {
  return {"--domain", std::to_string(domain), "--profile", SFC_INTEROP_FASTDDS_PROFILE, "--partition", "operator",
          "--count", count, "--timeout", timeout};
}

}  // namespace

TEST(InteropFastDdsSecurity, AuthenticatedFastDdsStationDecryptsWhatASecureCycloneBrickSends) {
  const std::filesystem::path& pki = test::test_pki();
  test::TempDirectory dir("sfc-interop-security");
  auto options = test::loopback_participant();
  options.security = test::test_identity(pki, "brick");
  dds::Participant participant(options);
  dds::Topic<idl::SuperquadricReport> topic(participant);
  dds::Writer<idl::SuperquadricReport> writer(participant, topic, {"operator"});

  constexpr int kReports = 3;
  const Station secure = interop_test::spawn(SFC_INTEROP_SUBSCRIBER,
                               with_identity(station_args(participant.domain_id(), std::to_string(kReports), "60"),
                                             pki, "operator"),
                               dir.path(), "secure");
  // Without security: it may discover nothing of the brick, and must receive nothing.
  const Station plain =
      interop_test::spawn(SFC_INTEROP_SUBSCRIBER, station_args(participant.domain_id(), "1", "15"), dir.path(), "plain");

  const bool matched = writer.wait_for_readers(1, 30s);
  if (!matched) kill(secure.pid, SIGTERM);
  ASSERT_TRUE(matched) << "the authenticated Fast DDS station was not matched within 30 s; its stderr:\n"
                       << read_file(secure.err);
  std::this_thread::sleep_for(1s);   // time for the other station to be matched, were it allowed
  EXPECT_EQ(writer.matched_readers(), 1U) << "the station without security was matched";
  std::vector<idl::SuperquadricReport> sent;
  for (int i = 1; i <= kReports; ++i) sent.push_back(test::sample_report(static_cast<std::uint64_t>(i)));
  for (const auto& r : sent) writer.write(r);
  EXPECT_TRUE(writer.wait_for_acks(30s));

  ASSERT_EQ(wait_exit(secure), 0) << read_file(secure.err);
  std::istringstream lines(read_file(secure.out));
  std::size_t i = 0;
  for (std::string line; std::getline(lines, line); ++i) {
    ASSERT_LT(i, sent.size()) << "more reports than were sent: " << line.substr(0, 300);
    EXPECT_TRUE(interop_test::report_from_json(nlohmann::json::parse(line)) == sent[i]) << "report " << i + 1;
  }
  EXPECT_EQ(i, sent.size());

  EXPECT_EQ(wait_exit(plain), 1) << "the station without security did not time out:\n" << read_file(plain.err);
  EXPECT_EQ(read_file(plain.out), "") << "the station without security received samples";
  EXPECT_NE(read_file(plain.err).find("received 0 of 1"), std::string::npos) << read_file(plain.err);
}

