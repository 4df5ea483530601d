// The server's dispatch and lifecycle (lsp_server.h); the documents'
// notifications are in lsp_server_documents.cpp, the requests' table in
// lsp_server_requests.cpp.
#include "tools/zebc/lsp_server.h"

#include <exception>

#include <fmt/format.h>

#include "tools/zebc/lsp_log.h"

namespace zebc::lsp {

Server::Server(const pipeline::Toolchain& toolchain, ServerOptions options, Write write)
    : toolchain_(toolchain),
      options_(options),
      write_(std::move(write)),
      vocabulary_(BodyVocabulary::build(toolchain.lower.stdlib_dir, toolchain.model())) {
  register_requests();
  register_notifications();
  if (options_.solve) solver_ = std::make_unique<BackgroundSolver>(toolchain_, store_, static_cast<Client&>(*this), options_.solve_delay);
}

Server::~Server() { solver_.reset(); }

void Server::send(const json& message) { write_(dump(message)); }

void Server::receive(std::string_view body) {
  const std::optional<json> message = parse(body);
  if (!message) {
    send(error_response(nullptr, error_code::kParseError, "the message is not valid JSON"));
    return;
  }
  const Incoming in = classify(*message);
  switch (in.kind) {
    case Incoming::Kind::Invalid: send(error_response(in.id, error_code::kInvalidRequest, in.problem)); break;
    case Incoming::Kind::Response: response(in); break;
    case Incoming::Kind::Notification: notification(in); break;
    case Incoming::Kind::Request: request(in); break;
  }
}

void Server::bad_frame(const std::string& problem) {
  log("bad message: " + problem);
  send(error_response(nullptr, error_code::kParseError, problem));
}

void Server::cancel_ahead(const json& id) {
  std::lock_guard<std::mutex> lock(cancel_mutex_);
  cancelled_.insert(dump(id));
}

bool Server::take_cancelled(const json& id) {
  std::lock_guard<std::mutex> lock(cancel_mutex_);
  return cancelled_.erase(dump(id)) > 0;
}

void Server::end_of_input() {
  if (!exited_) log(shut_down_ ? "the input ended after `shutdown`" : "the input ended without `shutdown`");
  exited_ = true;
}

bool Server::stop_solver(std::chrono::milliseconds grace) { return !solver_ || solver_->stop(grace); }

void Server::request(const Incoming& in) {
  auto fail = [&](int code, std::string_view message) { send(error_response(in.id, code, message)); };
  if (take_cancelled(in.id)) return fail(error_code::kRequestCancelled, "the request was cancelled");
  if (!initialized_ && in.method != "initialize")
    return fail(error_code::kServerNotInitialized, "the server is not initialized yet: send `initialize` first");
  if (shut_down_) return fail(error_code::kInvalidRequest, "the server is shutting down: only `exit` is taken");
  const auto handler = requests_.find(in.method);
  if (handler == requests_.end()) return fail(error_code::kMethodNotFound, fmt::format("unknown method `{}`", in.method));
  try {
    send(lsp::response(in.id, handler->second(in.params)));
  } catch (const RequestError& e) {
    fail(e.code, e.message);
  } catch (const json::exception& e) {
    fail(error_code::kInvalidParams, fmt::format("invalid params of `{}`: {}", in.method, e.what()));
  } catch (const std::exception& e) {
    log(fmt::format("internal error in `{}`: {}", in.method, e.what()));
    fail(error_code::kInternalError, fmt::format("internal error in `{}`: {}", in.method, e.what()));
  }
}

void Server::notification(const Incoming& in) {
  if (in.method == "exit") {
    exited_ = true;
    return;
  }
  if (!initialized_) return;  // dropped, as the protocol says
  const auto handler = notifications_.find(in.method);
  if (handler == notifications_.end()) {
    if (in.method.rfind("$/", 0) != 0) log(fmt::format("ignored notification `{}`", in.method));
    return;
  }
  try {
    handler->second(in.params);
  } catch (const std::exception& e) {
    log(fmt::format("`{}` failed: {}", in.method, e.what()));
  }
}

void Server::response(const Incoming& in) {
  std::lock_guard<std::mutex> lock(asks_mutex_);
  const auto it = asks_.find(dump(in.id));
  if (it == asks_.end()) return;  // nobody waits for it (any more)
  if (in.is_error) {
    log(fmt::format("the client answered an error: {}", dump(in.result)));
    asks_.erase(it);
  } else {
    it->second = in.result;
  }
  answered_.notify_all();
}

void Server::notify(std::string_view method, json params) { send(lsp::notification(method, std::move(params))); }

std::optional<json> Server::ask(std::string_view method, json params, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(asks_mutex_);
  const json id = fmt::format("zebc-{}", ++next_ask_);
  const std::string key = dump(id);
  asks_[key];
  send(lsp::request(id, method, std::move(params)));
  answered_.wait_for(lock, timeout, [&] {
    const auto it = asks_.find(key);
    return it == asks_.end() || it->second.has_value();
  });
  std::optional<json> answer;
  if (const auto it = asks_.find(key); it != asks_.end()) {
    answer = std::move(it->second);
    asks_.erase(it);
  }
  return answer;
}

}  // namespace zebc::lsp
