// `zebc lsp`'s transport and JSON-RPC robustness, end to end: each bad
// message (malformed JSON, not JSON-RPC, an unknown method, bad params, a
// bad header, a wrong or oversized Content-Length, a handler that throws)
// gets the error the protocol names, compared byte for byte, and the server
// still answers the next request. The lifecycle: ServerNotInitialized
// before `initialize`, InvalidRequest after `shutdown`, the exit codes.
// Notifications and the client's responses never get an answer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/cli/lsp_test_client.h"

namespace {

namespace lsp = zebc::testing::lsp;
using lsp::json;

const std::string kProbeUri = "file:///lsp-probe.zbd";

// initialize, an empty document opened (its diagnostics published), then
// `middle`, a probe request (id 100: the outline of that document), and
// shutdown + exit.
std::string around(const std::string& middle) {
  return lsp::initialize() +
         lsp::frame(lsp::notification("textDocument/didOpen",
                                      {{"textDocument", {{"uri", kProbeUri}, {"languageId", "zebedee"},
                                                         {"version", 1}, {"text", ""}}}})) +
         middle + lsp::frame(lsp::request(100, "textDocument/documentSymbol", {{"textDocument", {{"uri", kProbeUri}}}})) +
         lsp::shutdown_and_exit(101);
}

// The answers to `middle` alone: what came between the probe document's
// diagnostics and the probe's answer, which must be there.
std::vector<std::string> answers_to(const std::string& middle, const std::vector<std::string>& extra = {}) {
  const auto r = lsp::run_session(around(middle), extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> bodies = lsp::unframe(r.out);
  EXPECT_GE(bodies.size(), 4u) << r.out;
  if (bodies.size() < 4) return {};
  EXPECT_EQ(bodies[bodies.size() - 2], R"({"id":100,"jsonrpc":"2.0","result":[]})") << "the server must still answer";
  EXPECT_EQ(bodies.back(), R"({"id":101,"jsonrpc":"2.0","result":null})");
  return {bodies.begin() + 2, bodies.end() - 2};
}

std::string error(const std::string& id, int code, const std::string& message) {
  return R"({"error":{"code":)" + std::to_string(code) + R"(,"message":)" + json(message).dump() + R"(},"id":)" + id +
         R"(,"jsonrpc":"2.0"})";
}

using Answers = std::vector<std::string>;

TEST(LspProtocol, MalformedJsonIsAParseErrorWithANullId) {
  EXPECT_EQ(answers_to(lsp::frame(std::string("{\"jsonrpc\": \"2.0\", \"id\": 3,"))),
            Answers{error("null", -32700, "the message is not valid JSON")});
}

TEST(LspProtocol, WhatIsNotAJsonRpcMessageIsAnInvalidRequest) {
  const std::string middle = lsp::frame(std::string("[1,2]")) +
                             lsp::frame(std::string(R"({"jsonrpc":"1.0","id":7,"method":"shutdown"})")) +
                             lsp::frame(std::string(R"({"jsonrpc":"2.0","id":8,"method":5})")) +
                             lsp::frame(std::string(R"({"jsonrpc":"2.0","id":{"a":1},"method":"shutdown"})")) +
                             lsp::frame(std::string(R"({"jsonrpc":"2.0","id":9,"method":"shutdown","params":3})")) +
                             lsp::frame(std::string(R"({"jsonrpc":"2.0","id":10})"));
  EXPECT_EQ(answers_to(middle),
            (Answers{error("null", -32600, "a message must be a JSON object"),
                     error("7", -32600, "`jsonrpc` must be \"2.0\""), error("8", -32600, "`method` must be a string"),
                     error("null", -32600, "`id` must be an integer or a string"),
                     error("9", -32600, "`params` must be an object or an array"),
                     error("10", -32600, "a message needs a `method`, or an `id` and a `result` or an `error`")}));
}

TEST(LspProtocol, UnknownRequestIsMethodNotFoundAndUnknownNotificationIsIgnored) {
  const std::string middle =
      lsp::frame(lsp::request(5, "textDocument/colorPresentation", json::object())) +
      lsp::frame(lsp::notification("zebc/somethingElse", json::object())) +
      lsp::frame(lsp::notification("$/setTrace", {{"value", "off"}}));
  EXPECT_EQ(answers_to(middle), Answers{error("5", -32601, "unknown method `textDocument/colorPresentation`")});
}

TEST(LspProtocol, BadParamsAreInvalidParams) {
  const std::string middle =
      lsp::frame(lsp::request(6, "textDocument/hover", {{"textDocument", {{"uri", kProbeUri}}}})) +
      lsp::frame(lsp::request(7, "textDocument/hover",
                              {{"textDocument", {{"uri", kProbeUri}}}, {"position", {{"line", -1}, {"character", 0}}}})) +
      lsp::frame(lsp::request(8, "textDocument/formatting", {{"textDocument", {{"uri", "file:///not-open.zbd"}}}}));
  EXPECT_EQ(answers_to(middle),
            (Answers{error("6", -32602,
                           "invalid params of `textDocument/hover`: [json.exception.out_of_range.403] key 'position' "
                           "not found"),
                     error("7", -32602, "`position` must be {\"line\", \"character\"}"),
                     error("8", -32602, "`file:///not-open.zbd` is not an open document")}));
}

TEST(LspProtocol, AnExceptionInAHandlerIsAnInternalErrorAndTheServerGoesOn) {
  EXPECT_EQ(answers_to(lsp::frame(lsp::request(9, "zebc/throwForTesting")), {"--test-hooks"}),
            Answers{error("9", -32603, "internal error in `zebc/throwForTesting`: thrown for testing")});
}

TEST(LspProtocol, NotificationsThatFailGetNoAnswer) {
  const std::string middle =
      lsp::frame(lsp::notification("textDocument/didChange",
                                   {{"textDocument", {{"uri", "file:///not-open.zbd"}, {"version", 2}}},
                                    {"contentChanges", json::array()}})) +
      lsp::frame(lsp::notification("textDocument/didOpen", {{"textDocument", json::object()}})) +
      lsp::frame(lsp::notification("textDocument/didChange",
                                   {{"textDocument", {{"uri", kProbeUri}, {"version", 2}}},
                                    {"contentChanges", {{{"range", "nowhere"}, {"text", "x"}}}}}));
  EXPECT_EQ(answers_to(middle), Answers{});
}

TEST(LspProtocol, AHeaderWithoutContentLengthIsAParseError) {
  EXPECT_EQ(answers_to("Content-Type: application/vscode-jsonrpc; charset=utf-8\r\n\r\n"),
            Answers{error("null", -32700, "a message header without `Content-Length`")});
}

TEST(LspProtocol, AMisspelledHeaderLosesItsMessageOnly) {
  EXPECT_EQ(answers_to("Content-Lenght: 5\r\n\r\nhello"),
            Answers{error("null", -32700, "a message header without `Content-Length`")});
}

TEST(LspProtocol, AnInvalidContentLengthIsAParseError) {
  EXPECT_EQ(answers_to("Content-Length: -12\r\n\r\n"), Answers{error("null", -32700, "an invalid Content-Length `-12`")});
}

TEST(LspProtocol, ATooShortContentLengthCutsTheMessageAndTheRestIsSkipped) {
  const std::string body = lsp::request(11, "shutdown").dump();
  EXPECT_EQ(answers_to("Content-Length: 10\r\n\r\n" + body), Answers{error("null", -32700, "the message is not valid JSON")});
}

TEST(LspProtocol, AContentLengthOverTheLimitIsRefusedWithoutWaitingForIt) {
  EXPECT_EQ(answers_to("Content-Length: 99999999999\r\n\r\n{}"),
            Answers{error("null", -32700, "a Content-Length of 99999999999 bytes is over the limit of 67108864")});
}

TEST(LspProtocol, LineFeedsAloneAreTakenAsLineEnds) {
  EXPECT_EQ(answers_to("Content-Length: 2\n\n{}"), Answers{error("null", -32600, "`jsonrpc` must be \"2.0\"")});
}

TEST(LspProtocol, AContentLengthLargerThanTheInputEndsIt) {
  const auto r = lsp::run_session(lsp::initialize() + "Content-Length: 1000\r\n\r\n{\"jsonrpc\":\"2.0\"}");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // no shutdown
  EXPECT_EQ(lsp::unframe(r.out).size(), 1u);
}

// (A cancel of a request already answered: lsp_interactive_test.cpp, where
// the answer is awaited before the cancel is sent.)
TEST(LspProtocol, ClientResponsesAndCancelsOfUnknownRequestsGetNoAnswer) {
  const std::string middle = lsp::frame(std::string(R"({"jsonrpc":"2.0","id":"zebc-99","result":null})")) +
                             lsp::frame(std::string(R"({"jsonrpc":"2.0","id":"zebc-98","error":{"code":1,"message":"no"}})")) +
                             lsp::frame(lsp::notification("$/cancelRequest", {{"id", 4242}}));
  EXPECT_EQ(answers_to(middle), Answers{});
}

// Whether the cancel is read before the request is handled depends on the
// threads: either way exactly one answer, the result or RequestCancelled.
TEST(LspProtocol, ACancelledRequestIsAnsweredOnce) {
  const std::string middle =
      lsp::frame(lsp::request(13, "textDocument/documentSymbol", {{"textDocument", {{"uri", kProbeUri}}}})) +
      lsp::frame(lsp::notification("$/cancelRequest", {{"id", 13}}));
  const Answers answers = answers_to(middle);
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_TRUE(answers[0] == R"({"id":13,"jsonrpc":"2.0","result":[]})" ||
              answers[0] == error("13", -32800, "the request was cancelled"))
      << answers[0];
}

TEST(LspProtocol, RequestsBeforeInitializeAreRefusedAndNotificationsDropped) {
  const std::string input =
      lsp::frame(lsp::request(1, "textDocument/hover", json::object())) +
      lsp::frame(lsp::notification("textDocument/didOpen",
                                   {{"textDocument", {{"uri", kProbeUri}, {"version", 1}, {"text", "x"}}}})) +
      lsp::initialize(2) + lsp::frame(lsp::request(3, "initialize", json::object())) + lsp::shutdown_and_exit(4);
  const auto r = lsp::run_session(input);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto bodies = lsp::unframe(r.out);
  ASSERT_EQ(bodies.size(), 4u) << r.out;
  EXPECT_EQ(bodies[0], error("1", -32002, "the server is not initialized yet: send `initialize` first"));
  EXPECT_EQ(bodies[1].rfind(R"({"id":2,"jsonrpc":"2.0","result":{"capabilities":{)", 0), 0u) << bodies[1];
  EXPECT_EQ(bodies[2], error("3", -32600, "`initialize` was already received"));
  EXPECT_EQ(bodies[3], R"({"id":4,"jsonrpc":"2.0","result":null})");
}

TEST(LspProtocol, AfterShutdownRequestsAreInvalidAndExitIsZero) {
  const auto r = lsp::run_session(lsp::initialize() + lsp::frame(lsp::request(2, "shutdown")) +
                                  lsp::frame(lsp::request(3, "textDocument/hover", json::object())) +
                                  lsp::frame(lsp::notification("exit")) + lsp::initialize(4));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto bodies = lsp::unframe(r.out);
  ASSERT_EQ(bodies.size(), 3u) << r.out;  // nothing after `exit`
  EXPECT_EQ(bodies[1], R"({"id":2,"jsonrpc":"2.0","result":null})");
  EXPECT_EQ(bodies[2], error("3", -32600, "the server is shutting down: only `exit` is taken"));
}

TEST(LspProtocol, ExitCodes) {
  EXPECT_EQ(lsp::run_session(lsp::initialize() + lsp::frame(lsp::notification("exit"))).exit_code, 1);
  EXPECT_EQ(lsp::run_session(lsp::frame(lsp::notification("exit"))).exit_code, 1);
  EXPECT_EQ(lsp::run_session(lsp::initialize() + lsp::frame(lsp::request(2, "shutdown"))).exit_code, 0);
  EXPECT_EQ(lsp::run_session(lsp::initialize()).exit_code, 1);
  EXPECT_EQ(lsp::run_session("").exit_code, 1);
}

TEST(LspProtocol, StdoutHoldsNothingButFramesAndLogsGoToStderr) {
  const auto r = lsp::run_session(lsp::initialize() + "Content-Length: x\r\n\r\n" + lsp::shutdown_and_exit(2));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(lsp::unframe(r.out).size(), 3u) << r.out;
  EXPECT_NE(r.err.find("zebc lsp: bad message: an invalid Content-Length `x`"), std::string::npos) << r.err;
}

}  // namespace
