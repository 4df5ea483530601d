// The language server: one message at a time from the client, in the order
// they came (lsp_stdio.h reads them), answered through `write` (one JSON
// text per call, framed by the caller). The lifecycle of the protocol:
//
//   before `initialize`   requests are answered ServerNotInitialized
//                         (-32002), notifications dropped (but `exit`);
//   `initialize`          the capabilities: only what is implemented;
//   `shutdown`            then every request is InvalidRequest (-32600);
//   `exit`                exited(), exit code 0 after `shutdown`, else 1
//                         (also when the input ends without it).
//
// JSON that does not parse is answered ParseError (-32700, id null), a
// message that is not JSON-RPC InvalidRequest (-32600), an unknown request
// MethodNotFound (-32601), bad params InvalidParams (-32602); an exception
// in a handler InternalError (-32603), and the server goes on. A request
// the client cancelled before it was handled is answered RequestCancelled
// (-32800). Notifications never get a response. Diagnostics are published
// on every didOpen and didChange (lowering and IR checks); the background
// solver (lsp_solving.h) adds the solving ones when the text is still.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>

#include "backend/pipeline/toolchain.h"
#include "tools/zebc/lsp_documents.h"
#include "tools/zebc/lsp_index.h"
#include "tools/zebc/lsp_solving.h"
#include "tools/zebc/lsp_vocabulary.h"

namespace zebc::lsp {

struct ServerOptions {
  bool solve = true;  // the background solver (and inlay hints)
  std::chrono::milliseconds solve_delay{500};
  bool test_hooks = false;  // `zebc/throwForTesting`: a handler that throws
};

class Server final : private Client {
 public:
  using Write = std::function<void(const std::string& json_text)>;
  Server(const pipeline::Toolchain& toolchain, ServerOptions options, Write write);
  ~Server() override;

  // One message's body, as read.
  void receive(std::string_view body);
  // A frame whose header was bad (lsp_transport.h): answered ParseError.
  void bad_frame(const std::string& problem);
  // A `$/cancelRequest` seen by the reader before the request it cancels
  // may have been handled (thread-safe).
  void cancel_ahead(const json& id);
  // The input ended: as `exit`.
  void end_of_input();
  bool exited() const { return exited_; }
  int exit_code() const { return shut_down_ ? 0 : 1; }
  // Stops the background solver; false when it is still solving a sign.
  bool stop_solver(std::chrono::milliseconds grace);
  const DocumentStore& documents() const { return store_; }

 private:
  using Handler = std::function<json(const json& params)>;
  void register_requests();
  void register_notifications();
  void send(const json& message);
  void request(const Incoming& in);
  void notification(const Incoming& in);
  void response(const Incoming& in);
  bool take_cancelled(const json& id);

  json initialize(const json& params);
  void open(const json& params);
  void change(const json& params);
  void close(const json& params);
  void analyze_and_publish(const std::string& uri);
  Document document(const json& params) const;
  SyntaxIndex& index(const Document& doc);

  // Client, for the background solver.
  void notify(std::string_view method, json params) override;
  std::optional<json> ask(std::string_view method, json params, std::chrono::milliseconds timeout) override;
  bool supports_progress() const override { return progress_support_; }
  bool supports_inlay_refresh() const override { return inlay_refresh_support_; }

  const pipeline::Toolchain& toolchain_;
  const ServerOptions options_;
  const Write write_;
  const BodyVocabulary vocabulary_;
  DocumentStore store_;
  std::map<std::string, Handler> requests_, notifications_;
  // The navigation indexes, per document, of the generation they were built for.
  std::map<std::string, std::pair<std::uint64_t, std::unique_ptr<SyntaxIndex>>> indexes_;
  bool initialized_ = false, shut_down_ = false, exited_ = false;
  bool progress_support_ = false, inlay_refresh_support_ = false;

  std::mutex cancel_mutex_;
  std::set<std::string> cancelled_;  // ids, dumped

  // Requests to the client awaiting an answer (the solver's).
  std::mutex asks_mutex_;
  std::condition_variable answered_;
  std::map<std::string, std::optional<json>> asks_;  // id -> the answer, once there
  std::uint64_t next_ask_ = 0;

  std::unique_ptr<BackgroundSolver> solver_;  // last: stopped before the rest goes
};

}  // namespace zebc::lsp
