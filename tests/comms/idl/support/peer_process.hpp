// A helper process of a test with its stdin and stdout on pipes: the test reads its lines and
// writes commands; closing stdin (the destructor) tells it to end, and the destructor reaps it.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace sfc::test {

class PeerProcess {
 public:
  // With `with_stderr` its stderr goes to the same pipe as its stdout. `env` (NAME=value entries)
  // replaces the test's environment when given.
  explicit PeerProcess(const std::vector<std::string>& argv, bool with_stderr = false,
                       const std::optional<std::vector<std::string>>& env = std::nullopt) {
    std::signal(SIGPIPE, SIG_IGN);   // a peer that died must fail the test, not kill it
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    if (with_stderr) posix_spawn_file_actions_adddup2(&actions, out[1], 2);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<char*> envp;
    if (env) {
      for (const auto& e : *env) envp.push_back(const_cast<char*>(e.c_str()));
      envp.push_back(nullptr);
    }
    const int rc = posix_spawn(&pid_, argv.at(0).c_str(), &actions, nullptr, args.data(),
                               env ? envp.data() : environ);
    posix_spawn_file_actions_destroy(&actions);
    close(in[0]);
    close(out[1]);
    if (rc != 0) {
      close(in[1]);
      close(out[0]);
      throw std::runtime_error("cannot start " + argv.at(0));
    }
    stdin_ = in[1];
    stdout_ = fdopen(out[0], "r");
  }
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;
  ~PeerProcess() {
    close_stdin();
    exit_status();
    fclose(stdout_);
  }

  // The next line of its stdout without the newline; "" at end of file (see at_end()).
  std::string read_line() {
    std::string line;
    for (int c = std::fgetc(stdout_); c != EOF; c = std::fgetc(stdout_)) {
      if (c == '\n') return line;
      line += static_cast<char>(c);
    }
    at_end_ = true;
    return line;
  }
  bool at_end() const { return at_end_; }
  // Every line up to end of file (the peer exited or closed stdout).
  std::vector<std::string> read_all() {
    std::vector<std::string> lines;
    for (std::string l = read_line(); !at_end() || !l.empty(); l = read_line()) {
      lines.push_back(l);
      if (at_end()) break;
    }
    return lines;
  }
  void send_line(const std::string& line) {
    const std::string text = line + "\n";
    if (stdin_ >= 0 && write(stdin_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
      throw std::runtime_error("peer process " + std::to_string(pid_) + " no longer reads its stdin");
    }
  }
  void close_stdin() {
    if (stdin_ >= 0) close(stdin_);
    stdin_ = -1;
  }
  // False once it has exited (then exit_status() returns at once).
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    pid_ = 0;
    return false;
  }
  // Waits for it to exit: its exit code, or 128 + signal.
  int exit_status() {
    if (pid_ > 0) {
      int status = 0;
      waitpid(pid_, &status, 0);
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      pid_ = 0;
    }
    return status_;
  }

 private:
  pid_t pid_ = 0;
  int stdin_ = -1;
  FILE* stdout_ = nullptr;
  int status_ = -1;
  bool at_end_ = false;
};

}  // namespace sfc::test
