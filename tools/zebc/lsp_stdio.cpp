#include "tools/zebc/lsp_stdio.h"

#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <csignal>
#include <cstdlib>
#include <deque>
#include <thread>
#include <variant>

#include "tools/zebc/lsp_log.h"
#include "tools/zebc/lsp_transport.h"

namespace zebc::lsp {
namespace {

struct EndOfInput {};
using Event = std::variant<Frame, EndOfInput>;

// Frames from the reader thread to the server's, in order.
class Inbox {
 public:
  void push(Event e) {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(e));
    ready_.notify_one();
  }
  Event pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return !events_.empty(); });
    Event e = std::move(events_.front());
    events_.pop_front();
    return e;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Event> events_;
};

void read_frames(Server& server, Inbox& inbox, const std::atomic<bool>& stop) {
  FrameReader reader(STDIN_FILENO);
  while (std::optional<Frame> frame = reader.next(&stop)) {
    if (!frame->error && frame->body.find("$/cancelRequest") != std::string::npos)
      if (const auto message = parse(frame->body); message && message->is_object())
        if (const Incoming in = classify(*message); in.method == "$/cancelRequest" && in.params.is_object())
          if (in.params.contains("id")) server.cancel_ahead(in.params["id"]);
    inbox.push(std::move(*frame));
  }
  inbox.push(EndOfInput{});
}

}  // namespace

int serve_stdio(const pipeline::Toolchain& toolchain, const ServerOptions& options) {
  const int protocol = ::dup(STDOUT_FILENO);
  if (protocol < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
    log("cannot set up stdout for the protocol");
    return 2;
  }
  std::signal(SIGPIPE, SIG_IGN);  // a client gone is a failed write, not a signal
  FrameWriter writer(protocol);
  Server server(toolchain, options, [&writer](const std::string& text) { writer.write(text); });
  Inbox inbox;
  std::atomic<bool> stop{false};
  std::thread reader([&] { read_frames(server, inbox, stop); });
  while (!server.exited()) {
    Event e = inbox.pop();
    if (std::holds_alternative<EndOfInput>(e)) server.end_of_input();
    else if (const Frame& f = std::get<Frame>(e); !f.error) server.receive(f.body);
    else server.bad_frame(*f.error);
  }
  stop = true;
  reader.join();
  const int code = server.exit_code();
  if (!server.stop_solver(std::chrono::milliseconds(200))) {
    log("exiting while a sign is being solved");
    std::_Exit(code);  // the solve cannot be interrupted, and nothing is left to write
  }
  return code;
}

}  // namespace zebc::lsp
