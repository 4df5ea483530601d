// `zebc lsp` over pipes, as an editor runs it: what depends on the order in
// which the client and the server talk. The background solver (progress,
// then the diagnostics with the solving ones, inlay hints, the figures in a
// hover), a newer text superseding a solve, a cancel of a request already
// answered. Each read waits for the next message with a generous limit;
// nothing sleeps a fixed time or asserts on a duration.
#include <gtest/gtest.h>

#include <functional>

#include "tests/cli/lsp_test_client.h"

namespace {

namespace lsp = zebc::testing::lsp;
using lsp::json;

constexpr int kTimeoutMs = 180000;  // a solve on a loaded machine, under sanitizers

class LspProcess {
 public:
  explicit LspProcess(std::vector<std::string> args) {
    int in[2], out[2];
    if (::pipe(in) != 0 || ::pipe(out) != 0) return;
    args.insert(args.begin(), {ZEBC_BINARY, "lsp"});
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(in[0], STDIN_FILENO);
      ::dup2(out[1], STDOUT_FILENO);
      for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(ZEBC_BINARY, argv.data());
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    to_ = in[1];
    from_ = out[0];
  }
  ~LspProcess() {
    if (to_ >= 0) ::close(to_);
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (from_ >= 0) ::close(from_);
  }
  LspProcess(const LspProcess&) = delete;
  LspProcess& operator=(const LspProcess&) = delete;

  void send(const json& message) {
    const std::string bytes = lsp::frame(message);
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(to_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

  // The next message, or nullopt after kTimeoutMs or at the end of output.
  std::optional<json> next() {
    while (true) {
      const std::size_t end = buffer_.find("\r\n\r\n");
      if (end != std::string::npos) {
        const std::size_t n = std::stoul(buffer_.substr(16, end - 16));  // after "Content-Length: "
        if (buffer_.size() >= end + 4 + n) {
          json message = json::parse(buffer_.substr(end + 4, n));
          buffer_.erase(0, end + 4 + n);
          return message;
        }
      }
      pollfd p{from_, POLLIN, 0};
      if (::poll(&p, 1, kTimeoutMs) <= 0) return std::nullopt;
      char chunk[65536];
      const ssize_t got = ::read(from_, chunk, sizeof chunk);
      if (got <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(got));
    }
  }

  // The next message `wanted` accepts; the others are passed to `seen`.
  std::optional<json> until(const std::function<bool(const json&)>& wanted,
                            const std::function<void(const json&)>& seen = [](const json&) {}) {
    while (std::optional<json> m = next()) {
      if (wanted(*m)) return m;
      seen(*m);
    }
    return std::nullopt;
  }

  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    exited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  bool exited_ = false;
  std::string buffer_;
};

json open_params(const std::string& name, const std::string& text, int version = 1) {
  return {{"textDocument",
           {{"uri", lsp::data_uri(name)}, {"languageId", "zebedee"}, {"version", version}, {"text", text}}}};
}

std::string greeting() { return zebc::testing::read_file(lsp::source_dir() + "/tests/data/lsp/greeting.zbd"); }

bool is_method(const json& m, const std::string& method) { return m.value("method", "") == method; }

bool has_solving_diagnostic(const json& publish) {
  for (const json& d : publish["params"]["diagnostics"])
    if (d["code"].get<std::string>().rfind("Z06", 0) == 0) return true;
  return false;
}

TEST(LspInteractive, SolvesInTheBackgroundWithProgressThenInlayHintsAndHovers) {
  LspProcess server({"--solve-delay", "50"});
  server.send(lsp::request(1, "initialize", {{"capabilities", {{"window", {{"workDoneProgress", true}}}}}}));
  ASSERT_TRUE(server.until([](const json& m) { return m.value("id", json()) == 1; }));
  server.send(lsp::notification("initialized", json::object()));
  server.send(lsp::notification("textDocument/didOpen", open_params("greeting.zbd", greeting())));
  std::vector<std::string> progress;
  std::vector<json> publishes;
  const auto end = server.until(
      [](const json& m) { return is_method(m, "$/progress") && m["params"]["value"]["kind"] == "end"; },
      [&](const json& m) {
        if (is_method(m, "window/workDoneProgress/create"))
          server.send({{"jsonrpc", "2.0"}, {"id", m["id"]}, {"result", nullptr}});
        if (is_method(m, "$/progress")) progress.push_back(m["params"]["value"]["kind"]);
        if (is_method(m, "textDocument/publishDiagnostics")) publishes.push_back(m);
      });
  ASSERT_TRUE(end) << "no end of progress";
  EXPECT_EQ((*end)["params"]["value"]["message"], "2 key postures solved");
  EXPECT_EQ(progress, (std::vector<std::string>{"begin", "report"}));
  ASSERT_EQ(publishes.size(), 2u);
  EXPECT_FALSE(has_solving_diagnostic(publishes[0])) << publishes[0].dump();
  EXPECT_TRUE(has_solving_diagnostic(publishes[1])) << publishes[1].dump();

  const json doc = {{"uri", lsp::data_uri("greeting.zbd")}};
  server.send(lsp::request(2, "textDocument/inlayHint",
                           {{"textDocument", doc}, {"range", {{"start", {{"line", 0}, {"character", 0}}},
                                                              {"end", {{"line", 40}, {"character", 0}}}}}}));
  const auto hints = server.until([](const json& m) { return m.value("id", json()) == 2; });
  ASSERT_TRUE(hints);
  ASSERT_EQ((*hints)["result"].size(), 2u) << hints->dump();
  EXPECT_EQ((*hints)["result"][0]["position"], json({{"line", 14}, {"character", 18}}));
  EXPECT_EQ((*hints)["result"][0]["label"].get<std::string>().rfind("IK score 0.", 0), 0u);

  server.send(lsp::request(3, "textDocument/hover", {{"textDocument", doc}, {"position", {{"line", 26}, {"character", 4}}}}));
  const auto hover = server.until([](const json& m) { return m.value("id", json()) == 3; });
  ASSERT_TRUE(hover);
  const std::string text = (*hover)["result"]["contents"]["value"];
  EXPECT_NE(text.find("key posture 2 of `salut`, duration 3\n\nIK score "), std::string::npos) << text;
  server.send(lsp::request(4, "shutdown"));
  server.send(lsp::notification("exit"));
  EXPECT_EQ(server.wait(), 0);
}

// However the solves of the older texts go (abandoned, or finished and
// dropped), the diagnostics never go back to an older version, and the
// last text's solving diagnostics arrive.
TEST(LspInteractive, ANewerTextSupersedesTheSolveOfAnOlderOne) {
  LspProcess server({"--solve-delay", "0"});
  server.send(lsp::request(1, "initialize", {{"capabilities", json::object()}}));
  server.send(lsp::notification("initialized", json::object()));
  const std::string text = greeting();
  server.send(lsp::notification("textDocument/didOpen", open_params("greeting.zbd", text)));
  for (int version = 2; version <= 4; ++version)
    server.send(lsp::notification("textDocument/didChange",
                                  {{"textDocument", {{"uri", lsp::data_uri("greeting.zbd")}, {"version", version}}},
                                   {"contentChanges", {{{"text", text + std::string(version, '\n')}}}}}));
  int last_version = 0;
  const auto solved = server.until(
      [](const json& m) {
        return is_method(m, "textDocument/publishDiagnostics") && m["params"]["version"] == 4 && has_solving_diagnostic(m);
      },
      [&](const json& m) {
        if (!is_method(m, "textDocument/publishDiagnostics")) return;
        EXPECT_GE(m["params"]["version"].get<int>(), last_version) << m.dump();
        last_version = m["params"]["version"];
      });
  EXPECT_TRUE(solved) << "no solving diagnostics for the last text";
  server.send(lsp::request(2, "shutdown"));
  server.send(lsp::notification("exit"));
  EXPECT_EQ(server.wait(), 0);
}

TEST(LspInteractive, ACancelOfAnAnsweredRequestGetsNoAnswer) {
  LspProcess server({"--no-solve"});
  server.send(lsp::request(1, "initialize", {{"capabilities", json::object()}}));
  server.send(lsp::notification("textDocument/didOpen", open_params("greeting.zbd", greeting())));
  server.send(lsp::request(2, "textDocument/documentSymbol", {{"textDocument", {{"uri", lsp::data_uri("greeting.zbd")}}}}));
  ASSERT_TRUE(server.until([](const json& m) { return m.value("id", json()) == 2; }));
  server.send(lsp::notification("$/cancelRequest", {{"id", 2}}));
  server.send(lsp::request(3, "shutdown"));
  const auto next = server.next();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->dump(), R"({"id":3,"jsonrpc":"2.0","result":null})");
  server.send(lsp::notification("exit"));
  EXPECT_EQ(server.wait(), 0);
}

}  // namespace
