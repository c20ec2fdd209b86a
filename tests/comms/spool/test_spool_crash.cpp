#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "sfc/spool/spool.hpp"
#include "temp_directory.hpp"

using namespace sfc;

namespace {

std::vector<std::uint8_t> payload(std::uint64_t seq) {
  std::vector<std::uint8_t> p(256 * 1024);   // large, so a kill often lands mid-write
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(seq + i / 1024);
  return p;
}

std::size_t count_records(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ".rec" ? 1 : 0;
  return n;
}

}  // namespace

TEST(SpoolCrash, SigkillMidWriteLosesNothingThatWasStored) {
  test::TempDirectory dir("sfc-spool-kill");
  const auto spool_dir = dir.path() / "spool";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The writer: appends until it is killed.
    try {
      spool::Spool s({.directory = spool_dir});
      for (;;) s.append(payload(s.next_sequence()));
    } catch (...) {
      _exit(3);
    }
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((!std::filesystem::exists(spool_dir) || count_records(spool_dir) < 12) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "writer exited on its own with status " << status;

  spool::Spool s({.directory = spool_dir});
  const auto pending = s.pending();
  ASSERT_GE(pending.size(), 12U);
  for (std::size_t i = 0; i < pending.size(); ++i) {
    ASSERT_EQ(pending[i], i + 1) << "records must be contiguous from 1";
    ASSERT_EQ(s.read(pending[i]), payload(pending[i]));
  }
  EXPECT_EQ(s.recovery().corrupt_records_removed, 0U);
  EXPECT_LE(s.recovery().temporary_files_removed, 1U);
  EXPECT_EQ(s.next_sequence(), pending.back() + 1);
}
