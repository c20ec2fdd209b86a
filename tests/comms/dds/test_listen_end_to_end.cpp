#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "dds_test_environment.hpp"
#include "sfc/dds/endpoint.hpp"
#include "superquadric_reports.hpp"
#include "temp_directory.hpp"

extern char** environ;

using namespace sfc;
using namespace std::chrono_literals;

namespace {

int run_listen(const std::vector<std::string>& args, const std::filesystem::path& output, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, (output.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv{const_cast<char*>(SFC_LISTEN_EXECUTABLE)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid, SFC_LISTEN_EXECUTABLE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc;
}

std::vector<nlohmann::json> json_lines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

}  // namespace

TEST(ListenEndToEnd, PrintsReportsFlagsTheGapAndWritesPictures) {
  test::TempDirectory dir("sfc-listen-e2e");
  const std::string domain = std::to_string(test::unique_domain_id());
  pid_t pid = 0;
  ASSERT_EQ(run_listen({"--config", test::loopback_config(), "--domain", domain, "--partition", "operator", "--json",
                        "--count", "3", "--timeout", "20", "--out", (dir.path() / "out").string(), "--resolution", "8"},
                       dir.path() / "stdout", pid),
            0);

  dds::Participant participant(test::loopback_participant());
  dds::Topic<idl::SuperquadricReport> topic(participant);
  dds::Writer<idl::SuperquadricReport> writer(participant, topic, {"operator"});
  dds::Writer<idl::SuperquadricReport> elsewhere(participant, topic, {"archive"});
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));
  elsewhere.write(test::superquadric_report(100));   // must not reach a listener of "operator"
  for (std::uint64_t seq : {1, 2, 4}) writer.write(test::superquadric_report(seq));

  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  std::ifstream err(dir.path() / "stdout.err");
  const std::string errors((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  ASSERT_EQ(WEXITSTATUS(status), 0) << errors;

  const auto lines = json_lines(dir.path() / "stdout");
  std::vector<std::uint64_t> reports;
  bool gap = false;
  for (const auto& line : lines) {
    if (line["type"] == "report") {
      reports.push_back(line["sequence"]);
      EXPECT_EQ(line["parts"].size(), 4U);
      EXPECT_NEAR(line["parts"][0]["parameters"][0].get<double>(), 0.30, line["parts"][0]["error_bound"][0].get<double>());
    }
    if (line["type"] == "gap") {
      gap = true;
      EXPECT_EQ(line["missing_from"], 3);
      EXPECT_EQ(line["missing_to"], 3);
    }
  }
  EXPECT_EQ(reports, (std::vector<std::uint64_t>{1, 2, 4}));
  EXPECT_TRUE(gap);
  for (const char* ext : {".ply", ".gltf", ".png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / (std::string("ranger3d-01-4") + ext))) << ext;
  }
  EXPECT_GT(std::filesystem::file_size(dir.path() / "out" / "ranger3d-01-4.png"), 1000U);
}

TEST(ListenEndToEnd, TimeoutShortOfCountFailsWithAMessage) {
  test::TempDirectory dir("sfc-listen-timeout");
  pid_t pid = 0;
  ASSERT_EQ(run_listen({"--config", test::loopback_config(), "--domain", std::to_string(test::unique_domain_id()),
                        "--count", "1", "--timeout", "0.5"},
                       dir.path() / "stdout", pid),
            0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::ifstream err(dir.path() / "stdout.err");
  std::string message;
  std::getline(err, message);
  EXPECT_EQ(message, "sfc listen: timeout after 0.5 s: received 0 of 1 reports");
}

TEST(ListenEndToEnd, MissingConfigIsAClearError) {
  test::TempDirectory dir("sfc-listen-noconfig");
  pid_t pid = 0;
  ASSERT_EQ(run_listen({"--config", "/nonexistent.xml"}, dir.path() / "stdout", pid), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_NE(WEXITSTATUS(status), 0);
  std::ifstream err(dir.path() / "stdout.err");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("/nonexistent.xml"), std::string::npos) << text;
}
