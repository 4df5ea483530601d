// What the `zebc lsp` tests share: framing messages, running a whole
// session from a file on stdin (deterministic: `--no-solve`, the server
// answers in order), the golden sessions of tests/data/lsp, and a server
// run interactively over pipes for the background solver (each read waits
// for a message with a generous time limit, never a fixed sleep).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frontend/source/uri.h"
#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace zebc::testing::lsp {

using nlohmann::json;

inline std::string frame(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}
inline std::string frame(const json& message) { return frame(message.dump()); }

inline json request(int id, const std::string& method, json params = nullptr) {
  json r = {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}};
  if (!params.is_null()) r["params"] = std::move(params);
  return r;
}
inline json notification(const std::string& method, json params = nullptr) {
  json n = {{"jsonrpc", "2.0"}, {"method", method}};
  if (!params.is_null()) n["params"] = std::move(params);
  return n;
}
inline std::string initialize(int id = 1) { return frame(request(id, "initialize", {{"capabilities", json::object()}})); }
inline std::string shutdown_and_exit(int id) {
  return frame(request(id, "shutdown")) + frame(notification("exit"));
}

// The bodies of the frames of `out`, in order; a malformed frame fails.
inline std::vector<std::string> unframe(const std::string& out) {
  std::vector<std::string> bodies;
  static const std::string kHeader = "Content-Length: ";
  for (std::size_t i = 0; i < out.size();) {
    const std::size_t end = out.find("\r\n\r\n", i);
    if (out.compare(i, kHeader.size(), kHeader) != 0 || end == std::string::npos) {
      ADD_FAILURE() << "not a frame at byte " << i << ": " << out.substr(i, 80);
      break;
    }
    const std::size_t n = std::stoul(out.substr(i + kHeader.size(), end - i - kHeader.size()));
    bodies.push_back(out.substr(end + 4, n));
    i = end + 4 + n;
  }
  return bodies;
}

// Runs `zebc lsp --no-solve EXTRA...` with `input` on stdin.
inline RunResult run_session(const std::string& input, const std::vector<std::string>& extra = {}) {
  TempDir dir;
  const std::string in = dir / "session.in";
  std::ofstream(in, std::ios::binary) << input;
  std::vector<std::string> args = {"lsp", "--no-solve"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_zebc(args, 120, in);
}

// The source tree as a path and as it is written in a `file://` URI.
inline std::string source_dir() { return std::filesystem::weakly_canonical(ZEBC_SOURCE_DIR).string(); }
inline std::string uri_path(const std::string& path) { return percent_encoded_path(path); }
inline std::string root_uri() { return "file://" + uri_path(source_dir()); }
inline std::string data_uri(const std::string& name) { return root_uri() + "/tests/data/lsp/" + name; }

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); !from.empty() && at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// A golden session's line with its placeholders filled: `@ROOTURI@` (the
// source tree's `file://` URI), `@ROOT@` (its path), `@VERSION@`, and
// `"@TEXT(path)@"`, a JSON string of the file's contents.
inline std::string fill_placeholders(std::string line) {
  static const std::regex text(R"re("@TEXT\(([^)]+)\)@")re");
  std::smatch m;
  while (std::regex_search(line, m, text))
    line.replace(m.position(0), m.length(0), json(read_file(source_dir() + "/" + m[1].str())).dump());
  line = replace_all(line, "@ROOTURI@", root_uri());
  line = replace_all(line, "@ROOT@", source_dir());
  return replace_all(line, "@VERSION@", ZEBC_VERSION);
}
// The reverse, for writing goldens.
inline std::string with_placeholders(std::string line) {
  line = replace_all(line, root_uri(), "@ROOTURI@");
  line = replace_all(line, source_dir(), "@ROOT@");
  return replace_all(line, "\"version\":\"" ZEBC_VERSION "\"", "\"version\":\"@VERSION@\"");
}

// One byte offset of `text` from an LSP position (UTF-16), written apart
// from the server's own conversion so that each checks the other.
inline std::size_t offset_of(const std::string& text, const json& position) {
  std::size_t i = 0;
  for (int line = position.at("line").get<int>(); line > 0 && i < text.size(); ++i)
    if (text[i] == '\n') --line;
  for (int units = position.at("character").get<int>(); units > 0 && i < text.size() && text[i] != '\n';) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int bytes = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    units -= bytes == 4 ? 2 : 1;
    i += static_cast<std::size_t>(bytes);
  }
  return i;
}

// `text` with LSP TextEdits applied (non-overlapping, any order).
inline std::string apply_edits(std::string text, json edits) {
  std::sort(edits.begin(), edits.end(), [&](const json& a, const json& b) {
    return offset_of(text, a["range"]["start"]) > offset_of(text, b["range"]["start"]);
  });
  for (const json& e : edits) {
    const std::size_t from = offset_of(text, e["range"]["start"]), to = offset_of(text, e["range"]["end"]);
    text.replace(from, to - from, e["newText"].get<std::string>());
  }
  return text;
}

}  // namespace zebc::testing::lsp
