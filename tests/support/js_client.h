// The real JavaScript clients of zebc's outputs (tests/js: three.js'
// BVHLoader and GLTFLoader, the Khronos glTF validator), run by Node. They
// are installed in the build tree (ZEBC_JS_WORK_DIR) with `npm ci` from
// tests/js/package-lock.json the first time, and again when the manifest
// changes. Without Node or npm the tests that need them fail: they are part
// of CI (scripts/install-deps.sh installs both).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "process.h"

namespace zebc::testing {

// Runs a shell command; its exit code (-1 if it did not exit).
inline int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline bool copy_if_changed(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (std::filesystem::exists(to) && read_file(from) == read_file(to)) return false;
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
  return true;
}

// Holds an exclusive lock on a file while alive: CTest runs the client
// tests side by side, and one `npm ci` at a time may touch the folder.
class FileLock {
 public:
  explicit FileLock(const std::filesystem::path& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

// The clients' folder in the build tree, installed; "" and a test failure
// when it cannot be set up.
inline std::filesystem::path install_js_clients() {
  namespace fs = std::filesystem;
  for (const char* tool : {"node", "npm"}) {
    if (run_shell(fmt::format("{} --version >/dev/null 2>&1", tool)) != 0) {
      ADD_FAILURE() << "`" << tool << "` is not installed: the JavaScript client tests need Node.js and npm "
                    << "(Debian: apt-get install nodejs npm; scripts/install-deps.sh does it)";
      return {};
    }
  }
  const fs::path source = fs::path(ZEBC_SOURCE_DIR) / "tests" / "js";
  const fs::path work = ZEBC_JS_WORK_DIR;
  fs::create_directories(work);
  const FileLock lock(work / ".install.lock");
  for (const auto& e : fs::directory_iterator(source)) {
    if (e.path().extension() == ".mjs") copy_if_changed(e.path(), work / e.path().filename());
  }
  const bool manifest_changed = copy_if_changed(source / "package.json", work / "package.json") |
                                copy_if_changed(source / "package-lock.json", work / "package-lock.json");
  if (manifest_changed) fs::remove_all(work / "node_modules");
  if (!fs::exists(work / "node_modules" / ".package-lock.json")) {
    const std::string log = (work / "npm-ci.log").string();
    const int code = run_shell(fmt::format("cd {} && timeout 600 npm ci --no-audit --no-fund >{} 2>&1",
                                           shell_quote(work.string()), shell_quote(log)));
    if (code != 0) {
      ADD_FAILURE() << "npm ci failed in " << work << " (exit " << code << "):\n" << read_file(log);
      return {};
    }
  }
  return work;
}

}  // namespace zebc::testing
