// JSON-RPC 2.0 as the Language Server Protocol uses it: the error codes,
// what an incoming message is (request, notification, response, or invalid),
// and the messages the server sends. Every JSON text the server writes goes
// through `dump`, which never throws on the invalid UTF-8 a file on disk may
// hold (it is replaced by U+FFFD).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace zebc::lsp {

using json = nlohmann::json;

// JSON-RPC's and LSP's error codes.
namespace error_code {
inline constexpr int kParseError = -32700;
inline constexpr int kInvalidRequest = -32600;
inline constexpr int kMethodNotFound = -32601;
inline constexpr int kInvalidParams = -32602;
inline constexpr int kInternalError = -32603;
inline constexpr int kServerNotInitialized = -32002;
inline constexpr int kRequestCancelled = -32800;
}  // namespace error_code

// Thrown by a request's handler to answer with this error (an invalid
// rename, a formatter failure); anything else thrown is an InternalError.
struct RequestError {
  int code = error_code::kInternalError;
  std::string message;
};

struct Incoming {
  enum class Kind { Request, Notification, Response, Invalid };
  Kind kind = Kind::Invalid;
  json id;  // null for notifications and when the id is missing or invalid
  std::string method;
  json params;   // null when absent
  json result;   // a response's result or error object
  bool is_error = false;
  std::string problem;  // Invalid: why
};

// What `message` (a parsed JSON value) is. Never throws.
Incoming classify(const json& message);

json response(const json& id, json result);
json error_response(const json& id, int code, std::string_view message);
json notification(std::string_view method, json params);
json request(const json& id, std::string_view method, json params);

// Compact JSON, invalid UTF-8 replaced, never throwing.
std::string dump(const json& value);

// Parses `body`; nullopt when it is not JSON.
std::optional<json> parse(std::string_view body);

}  // namespace zebc::lsp
