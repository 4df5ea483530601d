// Validates a JSON document against a JSON Schema with Debian's
// python3-jsonschema, through tests/tools/validate_json.py (the draft the
// schema declares).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "tests/support/process.h"

namespace zebc::testing {

// The validator's exit code (0 valid, 1 invalid, 2 no validator or bad
// files) and its messages.
inline std::pair<int, std::string> validate_json(const std::string& schema, const std::string& document) {
  static int counter = 0;
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() /
                       ("zebc-schema-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::ofstream(tmp.string() + ".json") << document;
  const std::string cmd = "/usr/bin/python3 " +
                          shell_quote(std::string(ZEBC_SOURCE_DIR) + "/tests/tools/validate_json.py") + " " +
                          shell_quote(schema) + " " + shell_quote(tmp.string() + ".json") + " 2>" +
                          shell_quote(tmp.string() + ".err");
  const int status = std::system(cmd.c_str());
  std::string err = read_file(tmp.string() + ".err");
  fs::remove(tmp.string() + ".json");
  fs::remove(tmp.string() + ".err");
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

}  // namespace zebc::testing
