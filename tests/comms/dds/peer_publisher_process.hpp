// The peer publisher (peer_publisher.cpp) as a child process of a test, in the test's DDS domain:
// its stdin is our pipe, so it ends when we close it (or die); read_line() reads what it prints.
//   sfc::test::PeerPublisher peer({.partition = "operator", .count = 10, .history_depth = 4});
//   ASSERT_EQ(peer.read_line(), "published 10\n");
#pragma once

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds_test_environment.hpp"

extern char** environ;

namespace sfc::test {

struct PeerOptions {
  std::string partition;
  int count = 1;
  int history_depth = 0;         // 0: keep all
  std::size_t draco_bytes = 0;   // > 0: large reports that travel in fragments
  bool idlc = false;             // publish on the idlc type instead of sfc_dds's own sertype
};

class PeerPublisher {
 public:
  explicit PeerPublisher(const PeerOptions& o) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    // Our environment, with the peer's choice of report type.
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e)
      if (std::strncmp(*e, "SFC_DDS_REPORT_SERTYPE=", 23) != 0) env.emplace_back(*e);
    if (o.idlc) env.emplace_back("SFC_DDS_REPORT_SERTYPE=idlc");
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string domain = std::to_string(unique_domain_id());
    const std::string config = loopback_config();
    const std::string n = std::to_string(o.count), depth = std::to_string(o.history_depth),
                      bytes = std::to_string(o.draco_bytes);
    const char* argv[] = {SFC_DDS_PEER_PUBLISHER, domain.c_str(), config.c_str(), o.partition.c_str(), n.c_str(),
                          depth.c_str(), o.draco_bytes > 0 ? bytes.c_str() : nullptr, nullptr};
    const int failed = posix_spawn(&pid_, SFC_DDS_PEER_PUBLISHER, &actions, nullptr, const_cast<char**>(argv), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    close(in[0]);
    close(out[1]);
    if (failed != 0) {
      close(in[1]);
      close(out[0]);
      throw std::runtime_error("cannot start " SFC_DDS_PEER_PUBLISHER);
    }
    stdin_ = in[1];
    stdout_ = fdopen(out[0], "r");
  }
  PeerPublisher(const PeerPublisher&) = delete;
  PeerPublisher& operator=(const PeerPublisher&) = delete;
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

}  // namespace sfc::test
