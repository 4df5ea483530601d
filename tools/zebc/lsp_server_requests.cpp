// The requests the server answers and the capabilities `initialize`
// announces for them: the two lists are kept side by side here, so that
// nothing is announced that is not answered.
#include <stdexcept>

#include "tools/zebc/lsp_code_actions.h"
#include "tools/zebc/lsp_completion.h"
#include "tools/zebc/lsp_formatting.h"
#include "tools/zebc/lsp_hover.h"
#include "tools/zebc/lsp_inlay_hints.h"
#include "tools/zebc/lsp_navigation.h"
#include "tools/zebc/lsp_server.h"
#include "tools/zebc/lsp_symbols.h"

namespace zebc::lsp {
namespace {

Position position_of(const json& params) {
  const auto p = position_from_json(params.at("position"));
  if (!p) throw RequestError{error_code::kInvalidParams, "`position` must be {\"line\", \"character\"}"};
  return *p;
}

json capabilities(bool solving) {
  json c = {
      {"positionEncoding", "utf-16"},
      {"textDocumentSync", {{"openClose", true}, {"change", 2}}},  // 2: incremental
      {"documentFormattingProvider", true},
      {"documentSymbolProvider", true},
      {"hoverProvider", true},
      {"definitionProvider", true},
      {"referencesProvider", true},
      {"completionProvider", {{"triggerCharacters", {"@", "#", "!", "[", "$"}}}},
      {"signatureHelpProvider", {{"triggerCharacters", {"(", ","}}}},
      {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
      {"renameProvider", {{"prepareProvider", true}}},
  };
  if (solving) c["inlayHintProvider"] = true;
  return c;
}

}  // namespace

json Server::initialize(const json& params) {
  if (initialized_) throw RequestError{error_code::kInvalidRequest, "`initialize` was already received"};
  const json caps = params.is_object() ? params.value("capabilities", json::object()) : json::object();
  const json none = json::object();
  progress_support_ = caps.value("window", none).value("workDoneProgress", false);
  inlay_refresh_support_ = caps.value("workspace", none).value("inlayHint", none).value("refreshSupport", false);
  initialized_ = true;
  return {{"capabilities", capabilities(options_.solve)}, {"serverInfo", {{"name", "zebc"}, {"version", ZEBC_VERSION}}}};
}

void Server::register_requests() {
  auto& r = requests_;
  r["initialize"] = [this](const json& p) { return initialize(p); };
  r["shutdown"] = [this](const json&) {
    shut_down_ = true;
    return json();
  };
  r["textDocument/formatting"] = [this](const json& p) { return format_document(document(p)); };
  r["textDocument/documentSymbol"] = [this](const json& p) { return document_symbols(index(document(p))); };
  r["textDocument/hover"] = [this](const json& p) {
    const Document doc = document(p);
    return hover(doc, index(doc), {vocabulary_, toolchain_.lower}, position_of(p));
  };
  r["textDocument/definition"] = [this](const json& p) { return definition(index(document(p)), position_of(p)); };
  r["textDocument/references"] = [this](const json& p) {
    const bool declarations = p.value("context", json::object()).value("includeDeclaration", true);
    return references(index(document(p)), position_of(p), declarations);
  };
  r["textDocument/prepareRename"] = [this](const json& p) { return prepare_rename(index(document(p)), position_of(p)); };
  r["textDocument/rename"] = [this](const json& p) {
    return rename(index(document(p)), position_of(p), p.at("newName").get<std::string>());
  };
  r["textDocument/completion"] = [this](const json& p) {
    return completion(index(document(p)), vocabulary_, position_of(p));
  };
  r["textDocument/signatureHelp"] = [this](const json& p) { return signature_help(index(document(p)), position_of(p)); };
  r["textDocument/codeAction"] = [this](const json& p) { return code_actions(document(p), p); };
  if (options_.solve)
    r["textDocument/inlayHint"] = [this](const json& p) { return inlay_hints(document(p), p.at("range")); };
  if (options_.test_hooks)
    r["zebc/throwForTesting"] = [](const json&) -> json { throw std::runtime_error("thrown for testing"); };
}

}  // namespace zebc::lsp
