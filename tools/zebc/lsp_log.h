// The server's log: one line per event on stderr, which editors show in
// their language-server log (stdout carries the protocol and nothing else).
#pragma once

#include <unistd.h>

#include <mutex>
#include <string>
#include <string_view>

namespace zebc::lsp {

inline void log(std::string_view message) {
  static std::mutex mutex;
  std::string text = "zebc lsp: ";
  text.append(message);
  text += '\n';
  std::lock_guard<std::mutex> lock(mutex);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(STDERR_FILENO, text.data() + done, text.size() - done);
    if (n <= 0) return;  // nowhere to log: not worth failing for
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace zebc::lsp
