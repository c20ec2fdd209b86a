#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>

#include "dds_take.hpp"
#include "dds_test_environment.hpp"
#include "sample_reports.hpp"

extern char** environ;

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

namespace {

// The peer publisher process: its stdin is our pipe, so it ends when we close it (or die).
class PeerPublisher {
 public:
  PeerPublisher(const std::string& partition, int count, int depth) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    const std::string domain = std::to_string(test::unique_domain_id());
    const std::string config = test::loopback_config();
    const std::string n = std::to_string(count), d = std::to_string(depth);
    const char* argv[] = {SFC_DDS_PEER_PUBLISHER, domain.c_str(), config.c_str(), partition.c_str(),
                          n.c_str(), d.c_str(), nullptr};
    if (posix_spawn(&pid_, SFC_DDS_PEER_PUBLISHER, &actions, nullptr, const_cast<char**>(argv), environ) != 0) {
      throw std::runtime_error("cannot start " SFC_DDS_PEER_PUBLISHER);
    }
    posix_spawn_file_actions_destroy(&actions);
    close(in[0]);
    close(out[1]);
    stdin_ = in[1];
    stdout_ = fdopen(out[0], "r");
  }
  ~PeerPublisher() {
    close(stdin_);
    int status = 0;
    waitpid(pid_, &status, 0);
    fclose(stdout_);
  }
  std::string read_line() {
    char buf[256] = {};
    return std::fgets(buf, sizeof buf, stdout_) != nullptr ? std::string(buf) : std::string();
  }

 private:
  pid_t pid_ = 0;
  int stdin_ = -1;
  FILE* stdout_ = nullptr;
};

}  // namespace

TEST(DdsCrossProcess, LateReaderInAnotherProcessGetsLatestReportsInItsPartitionOnly) {
  PeerPublisher peer("operator", 10, 4);
  ASSERT_EQ(peer.read_line(), "published 10\n");

  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> archive(participant, topic, {"archive"});
  dds::Reader<Report> operator_reader(participant, topic, {"operator"});
  const auto got = test::take_at_least(operator_reader, 4);
  ASSERT_EQ(got.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(got[i].value) << got[i].error;
    EXPECT_EQ(*got[i].value, test::sample_report(7 + i));
  }
  EXPECT_EQ(operator_reader.matched_writers(), 1U);
  EXPECT_EQ(archive.matched_writers(), 0U);
  EXPECT_FALSE(archive.wait(200ms));
}
