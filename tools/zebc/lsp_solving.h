// Solving in the background: once a document's text has been still for a
// while (500 ms by default), a worker thread lowers it in a unit of its own
// and solves its signs one by one (CompilationUnit::solve_sign), checking
// between two signs whether a newer text arrived (then it abandons: the
// figures would be of a text the editor no longer shows). It reports
// `$/progress` (begin, a report per sign, end) when the client supports
// it, then publishes the diagnostics again with the solving ones (Z06xx)
// and records each key posture's IK score and comfort for the inlay hints
// and hovers. A text with errors is not solved (as `zebc check`).
//
// The toolchain is only read; the document store is the one shared state
// (its mutex); what is published is published under it, so a result never
// lands after a newer text's diagnostics.
#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "backend/pipeline/toolchain.h"
#include "tools/zebc/lsp_documents.h"

namespace zebc::lsp {

// What the worker needs of the server's connection to the client.
class Client {
 public:
  virtual ~Client() = default;
  virtual void notify(std::string_view method, json params) = 0;
  // A request to the client, waiting for its answer up to `timeout`;
  // nullopt when there is none in time or it is an error.
  virtual std::optional<json> ask(std::string_view method, json params, std::chrono::milliseconds timeout) = 0;
  virtual bool supports_progress() const = 0;        // window.workDoneProgress
  virtual bool supports_inlay_refresh() const = 0;   // workspace.inlayHint.refreshSupport
};

class BackgroundSolver {
 public:
  BackgroundSolver(const pipeline::Toolchain& toolchain, DocumentStore& store, Client& client,
                   std::chrono::milliseconds delay);
  ~BackgroundSolver();
  BackgroundSolver(const BackgroundSolver&) = delete;
  BackgroundSolver& operator=(const BackgroundSolver&) = delete;

  // The document changed: solve it once it has been still for the delay.
  void schedule(const std::string& uri);
  void forget(const std::string& uri);
  // Stops the worker. False when it is still solving a sign after `grace`
  // (a solve cannot be interrupted): the thread is then left to the end of
  // the process.
  bool stop(std::chrono::milliseconds grace);

 private:
  void run();
  void solve(const std::string& uri);
  bool current(const std::string& uri, std::uint64_t generation);

  const pipeline::Toolchain& toolchain_;
  DocumentStore& store_;
  Client& client_;
  const std::chrono::milliseconds delay_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::string, std::chrono::steady_clock::time_point> due_;
  bool stopping_ = false;
  bool busy_ = false;
  std::thread thread_;
};

}  // namespace zebc::lsp
