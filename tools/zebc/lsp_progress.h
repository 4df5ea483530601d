// Work-done progress the server starts: it asks the client to create a
// token (window/workDoneProgress/create, waiting for the answer), then
// sends `$/progress` begin, reports and end with it. Nothing at all when
// the client does not support it or does not answer.
#pragma once

#include <optional>
#include <string>

#include "tools/zebc/lsp_solving.h"

namespace zebc::lsp {

class Progress {
 public:
  Progress(Client& client, const std::string& title, const std::string& message);
  ~Progress();  // ends it, if end() was not called
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void report(const std::string& message, unsigned percentage);
  void end(const std::string& message);

 private:
  void send(json value);
  Client& client_;
  std::optional<std::string> token_;
};

}  // namespace zebc::lsp
