// lsp_bench: the language server's latency and memory while a linguist
// types. The server's own code (tools/zebc/lsp_*.cpp) runs in process, fed
// the JSON-RPC messages an editor sends: one sign opened, then keystrokes
// replayed as incremental didChange notifications (a statement typed
// character by character into a key posture, then erased with backspace,
// over and over, so the text is as often broken as whole), each answered by
// its publishDiagnostics (lowering and IR checks, as on every change; the
// background solver is off, it runs only once the text is still).
//
//   build/bench/lsp_bench [--edits N] [--file SIGN.zbd]
//
// Prints the per-edit latency (median, p95, max: from the notification
// received to the diagnostics written) over the first 100 edits and over
// all, the latency of the outline (documentSymbol) asked after each edit,
// and the resident memory after 100 edits and after N, with the growth. Goals: median under 50 ms, growth under 10 % (docs/editors.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "backend/pipeline/toolchain.h"
#include "tools/zebc/lsp_positions.h"
#include "tools/zebc/lsp_server.h"

#include "example_signs.h"

using namespace zebc;
using lsp::json;

namespace {

struct Options {
  std::size_t edits = 10000;
  std::string file = std::string(ZEBC_SOURCE_DIR) + "/examples/lexicon/cafe.zbd";
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--edits") o.edits = std::strtoul(argv[i + 1], nullptr, 10);
    else if (flag == "--file") o.file = argv[i + 1];
    else std::fprintf(stderr, "lsp_bench: unknown option %s\n", argv[i]);
  }
  return o;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Resident memory in KiB (/proc/self/status, VmRSS).
long rss_kib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  return -1;
}

// The keystrokes: `typed` inserted one character at a time at `at`, then
// erased one character at a time, again and again. Returns the change
// (range in UTF-16, as an editor sends it) of keystroke `k`, and applies it
// to `text`, which the bench keeps in step with the server's.
json keystroke(std::string& text, std::size_t at, const std::string& typed, std::size_t k) {
  const std::size_t cycle = 2 * typed.size(), step = k % cycle;
  const lsp::LineIndex lines(text);
  if (step < typed.size()) {  // type typed[step]
    const auto where = static_cast<std::uint32_t>(at + step);
    const json p = lsp::position_json(lines.position(where));
    text.insert(where, 1, typed[step]);
    return {{"range", {{"start", p}, {"end", p}}}, {"text", std::string(1, typed[step])}};
  }
  const auto end = static_cast<std::uint32_t>(at + cycle - step);  // backspace
  const json range = {{"start", lsp::position_json(lines.position(end - 1))}, {"end", lsp::position_json(lines.position(end))}};
  text.erase(end - 1, 1);
  return {{"range", range}, {"text", ""}};
}

struct Figures {
  double median = 0, p95 = 0, max = 0;
};

Figures figures(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  if (ms.empty()) return {};
  return {ms[ms.size() / 2], ms[std::min(ms.size() - 1, ms.size() * 95 / 100)], ms.back()};
}

// What the replay measured: each edit's time to its diagnostics and to the
// outline after it, and the resident memory after 100 edits.
struct Replay {
  std::vector<double> ms, outline_ms;
  long rss_100 = 0;
};

// Every keystroke sent as an editor sends it; `text` follows them.
Replay replay(lsp::Server& server, const std::string& uri, std::string& text, std::size_t edits) {
  // Typed at the start of the line after the first `HERE:`: a new statement.
  const std::size_t here = text.find("HERE:");
  const std::size_t at = here == std::string::npos ? text.size() : text.find('\n', here) + 1;
  const std::string typed = "      Place @I_TIP(s) at @PA(w) + <UP | [turn]> // café\n";
  // After each edit an editor also asks for the outline (VS Code's
  // breadcrumbs), which builds the navigation index of the new text.
  const std::string outline = lsp::dump(lsp::request(2, "textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}}));
  Replay out;
  for (std::size_t k = 0; k < edits; ++k) {
    const json change = keystroke(text, at, typed, k);
    const std::string message = lsp::dump(lsp::notification(
        "textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", static_cast<std::int64_t>(k + 2)}}},
                                   {"contentChanges", json::array({change})}}));
    const auto start = std::chrono::steady_clock::now();
    server.receive(message);
    const auto diagnosed = std::chrono::steady_clock::now();
    server.receive(outline);
    out.ms.push_back(std::chrono::duration<double, std::milli>(diagnosed - start).count());
    out.outline_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - diagnosed).count());
    if (k + 1 == 100) out.rss_100 = rss_kib();
  }
  return out;
}

void print_report(const Options& options, const std::string& text, const Replay& r, long rss_end) {
  const std::vector<double>& ms = r.ms;
  const Figures first = figures({ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(100, ms.size()))});
  const Figures all = figures(ms);
  std::printf("lsp_bench: %s, %zu lines, %zu edits\n", options.file.c_str(),
              static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), options.edits);
  std::printf("  latency per edit, first 100: median %.2f ms, p95 %.2f ms, max %.2f ms\n", first.median, first.p95, first.max);
  std::printf("  latency per edit, all:       median %.2f ms, p95 %.2f ms, max %.2f ms\n", all.median, all.p95, all.max);
  const Figures symbols = figures(r.outline_ms);
  std::printf("  the outline after each edit: median %.2f ms, p95 %.2f ms, max %.2f ms\n", symbols.median, symbols.p95,
              symbols.max);
  const double growth = r.rss_100 > 0 ? 100.0 * static_cast<double>(rss_end - r.rss_100) / static_cast<double>(r.rss_100) : 0.0;
  std::printf("  resident memory: %.1f MiB after 100 edits, %.1f MiB after %zu (%+.1f %%)\n", r.rss_100 / 1024.0,
              rss_end / 1024.0, options.edits, growth);
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  const std::optional<pipeline::Toolchain> toolchain = bench::load_toolchain("lsp_bench");
  if (!toolchain) return 2;
  std::size_t published = 0;
  lsp::Server server(*toolchain, lsp::ServerOptions{false, {}, false}, [&](const std::string& text) {
    if (text.find("publishDiagnostics") != std::string::npos) ++published;
  });
  const std::string uri = "file://" + options.file;
  std::string text = read(options.file);
  server.receive(lsp::dump(lsp::request(1, "initialize", {{"capabilities", json::object()}})));
  server.receive(lsp::dump(lsp::notification(
      "textDocument/didOpen",
      {{"textDocument", {{"uri", uri}, {"languageId", "zebedee"}, {"version", 1}, {"text", text}}}})));
  const Replay r = replay(server, uri, text, options.edits);
  const long rss_end = rss_kib();
  const auto doc = server.documents().snapshot(uri);
  if (!doc || doc->text != text || published != options.edits + 1) {
    std::fprintf(stderr, "lsp_bench: the server's text or diagnostics went out of step\n");
    return 1;
  }
  print_report(options, text, r, rss_end);
  return 0;
}
