// The peers of the interoperability tests as child processes: a program started with its stdout
// and stderr in files, its exit status, and those files read back.
//
//   const interop_test::Child c = interop_test::spawn(SFC_INTEROP_SUBSCRIBER, {"--domain", "7"}, dir, "station");
//   EXPECT_EQ(interop_test::wait_exit(c), 0) << interop_test::read_file(c.err);
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace sfc::interop_test {

struct Child {
  pid_t pid = 0;
  std::filesystem::path out;   // its stdout
  std::filesystem::path err;   // its stderr
};

// Starts `program` with `args`, its output in `dir`/`name`.out and .err.
inline Child spawn(const char* program, const std::vector<std::string>& args, const std::filesystem::path& dir,
                   const std::string& name) {
  Child c{0, dir / (name + ".out"), dir / (name + ".err")};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv{const_cast<char*>(program)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = posix_spawn(&c.pid, program, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(std::string("cannot start ") + program + ": " + std::strerror(rc));
  return c;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Waits for the child; its exit status, or -1 if it did not exit normally.
inline int wait_exit(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace sfc::interop_test
