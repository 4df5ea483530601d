// A `zebc view --watch` server run by a test: started on a free port of
// 127.0.0.1, its stdout read for the address it serves, stopped with
// SIGINT as Ctrl-C would.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "process.h"

namespace zebc::testing {

class WatchProcess {
 public:
  // Starts `zebc view --watch FILE --port 0 EXTRA...`; port() is 0 when it
  // did not start serving within 60 s.
  explicit WatchProcess(const std::string& file, const std::vector<std::string>& extra = {})
      : log_(std::filesystem::temp_directory_path() / ("zebc-watch-" + std::to_string(::getpid()) + "-" +
                                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".out")) {
    std::vector<std::string> args{ZEBC_BINARY, "view", "--watch", file, "--port", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      if (!std::freopen(log_.c_str(), "w", stdout) || !std::freopen("/dev/null", "w", stderr)) ::_exit(127);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(ZEBC_BINARY, argv.data());
      ::_exit(127);
    }
    static const std::regex serving(R"(serving http://127\.0\.0\.1:(\d+)/)");
    for (int i = 0; i < 600 && port_ == 0 && running(); ++i) {
      std::smatch m;
      const std::string out = read_file(log_);
      if (std::regex_search(out, m, serving)) port_ = std::stoi(m[1].str());
      else std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ~WatchProcess() {
    if (pid_ > 0 && !exit_code_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    std::filesystem::remove(log_);
  }
  WatchProcess(const WatchProcess&) = delete;
  WatchProcess& operator=(const WatchProcess&) = delete;

  int port() const { return port_; }
  std::string output() const { return read_file(log_); }

  // SIGINT, then its exit code (-1 if it had to be killed after 10 s).
  int interrupt() {
    ::kill(pid_, SIGINT);
    for (int i = 0; i < 100; ++i) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return *exit_code_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    exit_code_ = -1;
    return -1;
  }

 private:
  bool running() const { return pid_ > 0 && ::waitpid(pid_, nullptr, WNOHANG) == 0; }

  std::filesystem::path log_;
  pid_t pid_ = -1;
  int port_ = 0;
  std::optional<int> exit_code_;
};

}  // namespace zebc::testing
