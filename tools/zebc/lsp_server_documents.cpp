// The documents' notifications (didOpen, didChange, didClose, and the
// watched files changing on disk), the diagnostics they publish, and the
// lookups of the requests: a document by its `textDocument.uri`, its
// navigation index.
#include <fmt/format.h>

#include "tools/zebc/lsp_analysis.h"
#include "tools/zebc/lsp_log.h"
#include "tools/zebc/lsp_server.h"

namespace zebc::lsp {
namespace {

const std::string& uri_of(const json& params) {
  return params.at("textDocument").at("uri").get_ref<const std::string&>();
}

}  // namespace

void Server::register_notifications() {
  notifications_["textDocument/didOpen"] = [this](const json& p) { open(p); return json(); };
  notifications_["textDocument/didChange"] = [this](const json& p) { change(p); return json(); };
  notifications_["textDocument/didClose"] = [this](const json& p) { close(p); return json(); };
  notifications_["initialized"] = [](const json&) { return json(); };
  notifications_["$/cancelRequest"] = [this](const json& p) {
    take_cancelled(p.at("id"));  // answered already, or just now as cancelled
    return json();
  };
  // A USEd file (or the stdlib) saved: every open document may read it.
  notifications_["workspace/didChangeWatchedFiles"] = [this](const json&) {
    indexes_.clear();
    for (const std::string& uri : store_.uris()) analyze_and_publish(uri);
    return json();
  };
}

void Server::open(const json& params) {
  const json& doc = params.at("textDocument");
  const std::string& uri = doc.at("uri").get_ref<const std::string&>();
  store_.open(uri, doc.at("text").get<std::string>(), doc.value("version", std::int64_t{0}));
  analyze_and_publish(uri);
}

void Server::change(const json& params) {
  const std::string& uri = uri_of(params);
  std::string error;
  const std::int64_t version = params.at("textDocument").value("version", std::int64_t{0});
  if (!store_.change(uri, version, params.at("contentChanges"), error)) {
    log(fmt::format("didChange of `{}` ignored: {}", uri, error));
    return;
  }
  analyze_and_publish(uri);
}

void Server::close(const json& params) {
  const std::string& uri = uri_of(params);
  store_.close(uri);
  indexes_.erase(uri);
  if (solver_) solver_->forget(uri);
  send(publish_notification(uri, std::nullopt, json::array()));
}

void Server::analyze_and_publish(const std::string& uri) {
  const std::optional<Document> doc = store_.snapshot(uri);
  if (!doc) return;
  Analysis a = analyze(toolchain_, *doc);
  store_.update_if_current(uri, doc->generation, [&](Document& d) {
    d.fixes = std::move(a.published.fixes);
    d.dep_types = std::move(a.dep_types);
    send(publish_notification(uri, d.version, a.published.diagnostics));
  });
  if (solver_) solver_->schedule(uri);
}

Document Server::document(const json& params) const {
  const std::string& uri = uri_of(params);
  std::optional<Document> doc = store_.snapshot(uri);
  if (!doc) throw RequestError{error_code::kInvalidParams, fmt::format("`{}` is not an open document", uri)};
  return std::move(*doc);
}

SyntaxIndex& Server::index(const Document& doc) {
  auto& [generation, built] = indexes_[doc.uri];
  if (!built || generation != doc.generation) {
    built.reset();  // the old one's memory first
    built = std::make_unique<SyntaxIndex>(toolchain_.lower.stdlib_dir, doc);
    generation = doc.generation;
  }
  return *built;
}

}  // namespace zebc::lsp
