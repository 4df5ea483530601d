#include "tools/zebc/lsp_progress.h"

#include <atomic>
#include <chrono>

namespace zebc::lsp {
namespace {

// A client that never answers must not hold the solver up for long.
constexpr std::chrono::milliseconds kCreateTimeout{2000};

}  // namespace

Progress::Progress(Client& client, const std::string& title, const std::string& message) : client_(client) {
  if (!client.supports_progress()) return;
  static std::atomic<unsigned> count{0};
  const std::string token = "zebc-solve-" + std::to_string(++count);
  if (!client.ask("window/workDoneProgress/create", {{"token", token}}, kCreateTimeout)) return;
  token_ = token;
  send({{"kind", "begin"}, {"title", title}, {"message", message}, {"percentage", 0}, {"cancellable", false}});
}

Progress::~Progress() {
  if (token_) end("stopped");
}

void Progress::send(json value) { client_.notify("$/progress", {{"token", *token_}, {"value", std::move(value)}}); }

void Progress::report(const std::string& message, unsigned percentage) {
  if (token_) send({{"kind", "report"}, {"message", message}, {"percentage", percentage}});
}

void Progress::end(const std::string& message) {
  if (!token_) return;
  send({{"kind", "end"}, {"message", message}});
  token_.reset();
}

}  // namespace zebc::lsp
