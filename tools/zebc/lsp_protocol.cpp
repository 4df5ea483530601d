#include "tools/zebc/lsp_protocol.h"

namespace zebc::lsp {
namespace {

// JSON-RPC ids are numbers or strings; LSP's are integers or strings.
bool valid_id(const json& id) { return id.is_number_integer() || id.is_string(); }

Incoming invalid(json id, std::string problem) {
  Incoming in;
  in.id = std::move(id);
  in.problem = std::move(problem);
  return in;
}

}  // namespace

Incoming classify(const json& message) {
  if (!message.is_object()) return invalid(nullptr, "a message must be a JSON object");
  const auto id_it = message.find("id");
  const bool has_id = id_it != message.end();
  json id = has_id && valid_id(*id_it) ? *id_it : json(nullptr);
  if (has_id && id.is_null() && !id_it->is_null()) return invalid(nullptr, "`id` must be an integer or a string");
  const auto version = message.find("jsonrpc");
  if (version == message.end() || *version != "2.0") return invalid(id, "`jsonrpc` must be \"2.0\"");
  const auto method = message.find("method");
  if (method == message.end()) {
    const bool is_error = message.contains("error");
    if (!has_id || (!message.contains("result") && !is_error))
      return invalid(id, "a message needs a `method`, or an `id` and a `result` or an `error`");
    Incoming in;
    in.kind = Incoming::Kind::Response;
    in.id = id;
    in.is_error = is_error;
    in.result = is_error ? message.at("error") : message.at("result");
    return in;
  }
  if (!method->is_string()) return invalid(id, "`method` must be a string");
  const auto params = message.find("params");
  // `"params": null` is taken for no params: some clients write it so.
  if (params != message.end() && !params->is_null() && !params->is_object() && !params->is_array())
    return invalid(id, "`params` must be an object or an array");
  Incoming in;
  in.kind = has_id ? Incoming::Kind::Request : Incoming::Kind::Notification;
  in.id = id;
  in.method = method->get<std::string>();
  in.params = params == message.end() ? json(nullptr) : *params;
  if (has_id && id.is_null()) return invalid(nullptr, "`id` must be an integer or a string");
  return in;
}

json response(const json& id, json result) { return {{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}}; }

json error_response(const json& id, int code, std::string_view message) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", std::string(message)}}}};
}

json notification(std::string_view method, json params) {
  return {{"jsonrpc", "2.0"}, {"method", std::string(method)}, {"params", std::move(params)}};
}

json request(const json& id, std::string_view method, json params) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"method", std::string(method)}, {"params", std::move(params)}};
}

std::string dump(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

std::optional<json> parse(std::string_view body) {
  json value = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return std::nullopt;
  return value;
}

}  // namespace zebc::lsp
