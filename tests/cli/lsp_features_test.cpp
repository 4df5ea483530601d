// `zebc lsp`'s language features checked against the rest of the
// toolchain rather than against goldens: formatting gives the bytes of
// `zebc fmt` (the edit applied with this file's own UTF-16 arithmetic, on
// texts with accents), diagnostics point where `zebc check` does, and the
// completions list the whole vocabulary of stdlib/skeleton.json and every
// macro in reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "tests/cli/lsp_test_client.h"

namespace {

namespace lsp = zebc::testing::lsp;
using lsp::json;
using zebc::testing::read_file;

// The answers of a session: initialize, `text` opened as NAME, `requests`
// (each a method and params without textDocument), shutdown and exit.
std::vector<json> answers(const std::string& name, const std::string& text,
                          const std::vector<std::pair<std::string, json>>& requests,
                          const std::vector<std::string>& server_args = {}) {
  std::string input = lsp::initialize();
  input += lsp::frame(lsp::notification(
      "textDocument/didOpen",
      {{"textDocument", {{"uri", lsp::data_uri(name)}, {"languageId", "zebedee"}, {"version", 1}, {"text", text}}}}));
  int id = 10;
  for (auto [method, params] : requests) {
    params["textDocument"] = {{"uri", lsp::data_uri(name)}};
    input += lsp::frame(lsp::request(id++, method, params));
  }
  const auto r = lsp::run_session(input + lsp::shutdown_and_exit(99), server_args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<json> out;
  for (const std::string& body : lsp::unframe(r.out)) out.push_back(json::parse(body));
  return out;
}

json result_of(const std::vector<json>& all, int id) {
  for (const json& m : all)
    if (m.value("id", json()) == id) return m.contains("result") ? m["result"] : m;
  ADD_FAILURE() << "no answer to request " << id;
  return nullptr;
}

// A canonical file made messy: keywords in lower case, indentation lost.
std::string messy(std::string text) {
  text = lsp::replace_all(text, "Place ", "place ");
  text = lsp::replace_all(text, "KEY_POSTURE(", "key_posture (");
  return lsp::replace_all(text, "\n  ", "\n ");
}

class LspFormatting : public ::testing::TestWithParam<std::string> {};

TEST_P(LspFormatting, GivesTheBytesOfZebcFmt) {
  zebc::testing::TempDir dir;
  const std::string text = messy(read_file(lsp::source_dir() + "/" + GetParam()));
  const std::string path = dir / "messy.zbd";
  std::ofstream(path, std::ios::binary) << text;
  const auto fmt = zebc::testing::run_zebc({"fmt", path});
  ASSERT_EQ(fmt.exit_code, 0) << fmt.err;
  ASSERT_NE(fmt.out, text);
  const json edits = result_of(answers("messy.zbd", text, {{"textDocument/formatting", json::object()}}), 10);
  ASSERT_TRUE(edits.is_array()) << edits.dump();
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(lsp::apply_edits(text, edits), fmt.out);
}

INSTANTIATE_TEST_SUITE_P(Examples, LspFormatting,
                         ::testing::Values("examples/immeuble.zbd", "examples/merci.zbd", "examples/lexicon/cafe.zbd",
                                           "tests/data/lsp/errors.zbd"));

TEST(LspFeatures, DiagnosticsPointWhereTheTextIsInUtf16) {
  const std::string text = read_file(lsp::source_dir() + "/tests/data/lsp/errors.zbd");
  const auto all = answers("errors.zbd", text, {});
  ASSERT_GE(all.size(), 2u);
  const json& diagnostics = all[1]["params"]["diagnostics"];
  ASSERT_EQ(diagnostics.size(), 3u) << all[1].dump();
  EXPECT_EQ(diagnostics[1]["code"], "Z0201");
  EXPECT_EQ(lsp::offset_of(text, diagnostics[1]["range"]["start"]), text.find("@PAX"));
  EXPECT_EQ(lsp::offset_of(text, diagnostics[1]["range"]["end"]), text.find("@PAX") + 4);
}

// An error inside a stdlib macro's text is shown at the document's call of
// the macro, where the linguist can act on it, with the macro's place as
// related information.
TEST(LspFeatures, AnErrorInAStdlibMacroIsShownAtItsCall) {
  const std::string text =
      "SEQUENCE \"flat\"\n  KEY_POSTURE(0) {\n    #HS_flat(UP)\n  }\nEnd \"flat\"\n";
  const auto all = answers("flat.zbd", text, {});
  ASSERT_GE(all.size(), 2u);
  const json& diagnostics = all[1]["params"]["diagnostics"];
  ASSERT_FALSE(diagnostics.empty()) << all[1].dump();
  for (const json& d : diagnostics) {
    EXPECT_EQ(lsp::offset_of(text, d["range"]["start"]), text.find("#HS_flat")) << d.dump();
    bool in_stdlib = false;
    for (const json& r : d["relatedInformation"])
      in_stdlib = in_stdlib || r["location"]["uri"].get<std::string>().find("fingers.zbd") != std::string::npos;
    EXPECT_TRUE(in_stdlib) << d.dump();
  }
}

// A SiGML document is read through its translation, and its diagnostics
// point into the XML, as `zebc check`'s do.
TEST(LspFeatures, ASigmlDocumentsDiagnosticsPointIntoTheXml) {
  const std::string text = read_file(lsp::source_dir() + "/tests/data/sigml/contradiction.sigml");
  const auto all = answers("../sigml/contradiction.sigml", text, {});
  ASSERT_GE(all.size(), 2u);
  const json& diagnostics = all[1]["params"]["diagnostics"];
  ASSERT_EQ(diagnostics.size(), 1u) << all[1].dump();
  EXPECT_EQ(diagnostics[0]["code"], "Z0807");
  EXPECT_EQ(lsp::offset_of(text, diagnostics[0]["range"]["start"]), text.find("<handconfig"));
}

// A DEP's hover says when the server's command line overrides it.
TEST(LspFeatures, ADepsHoverNamesTheOverrideOfTheCommandLine) {
  const std::string text = read_file(lsp::source_dir() + "/tests/data/lsp/greeting.zbd");
  const std::size_t dep = text.find("DEP reach") + 5;
  const std::size_t line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(dep), '\n'));
  const std::size_t column = dep - (text.rfind('\n', dep) + 1);
  const json at = {{"position", {{"line", line}, {"character", column}}}};
  const auto plain = answers("greeting.zbd", text, {{"textDocument/hover", at}});
  const std::string before = result_of(plain, 10)["contents"]["value"].get<std::string>();
  EXPECT_NE(before.find("DEP reach = 4"), std::string::npos) << before;
  EXPECT_EQ(before.find("overridden"), std::string::npos) << before;
  const auto overridden = answers("greeting.zbd", text, {{"textDocument/hover", at}}, {"--dep", "reach=6", "--dep", "reach=7"});
  const std::string after = result_of(overridden, 10)["contents"]["value"].get<std::string>();
  EXPECT_NE(after.find("overridden by `--dep reach=7`"), std::string::npos) << after;
}

std::set<std::string> labels(const json& completion) {
  std::set<std::string> out;
  for (const json& item : completion["items"]) out.insert(item["label"].get<std::string>());
  return out;
}

std::set<std::string> vocabulary(const std::string& table) {
  std::ifstream in(lsp::source_dir() + "/stdlib/skeleton.json");
  const json skeleton = json::parse(in);  // kept: items() refers into it
  std::set<std::string> out;
  for (const auto& entry : skeleton["vocabulary"][table].items()) out.insert(entry.key());
  return out;
}

TEST(LspFeatures, CompletionsListTheVocabularyTheMacrosAndTheKeywords) {
  const std::string text = read_file(lsp::source_dir() + "/tests/data/lsp/greeting.zbd") +
                           "SEQUENCE \"y\"\n  KEY_POSTURE(0) {\n    Place @\n    #\n    Orient DIR!\n    \n"
                           "    // @\n  }\nEnd \"y\"\n";
  auto at = [](int line, int character) { return json{{"position", {{"line", line}, {"character", character}}}}; };
  const auto all = answers("greeting.zbd", text,
                           {{"textDocument/completion", at(36, 11)}, {"textDocument/completion", at(37, 5)},
                            {"textDocument/completion", at(38, 15)}, {"textDocument/completion", at(39, 4)},
                            {"textDocument/completion", at(40, 8)}});
  EXPECT_EQ(labels(result_of(all, 10)), vocabulary("sites"));
  const auto macros = labels(result_of(all, 11));
  for (const char* m : {"wave", "palm_toward", "fingers_toward", "HS_flat", "wrench", "I_open"})
    EXPECT_TRUE(macros.count(m)) << m;
  EXPECT_EQ(labels(result_of(all, 12)), vocabulary("bones"));
  const auto words = labels(result_of(all, 13));
  for (const char* k : {"KEY_POSTURE", "Place", "Orient", "along", "UP", "small", "s"}) EXPECT_TRUE(words.count(k)) << k;
  EXPECT_TRUE(labels(result_of(all, 14)).empty()) << "nothing in a comment";
}

TEST(LspFeatures, HoverOnAStdlibMacroGivesItsCommentAndFile) {
  const std::string text = read_file(lsp::source_dir() + "/tests/data/lsp/greeting.zbd");
  const json hover = result_of(
      answers("greeting.zbd", text, {{"textDocument/hover", {{"position", {{"line", 16}, {"character", 9}}}}}}), 10);
  const std::string value = hover["contents"]["value"];
  EXPECT_NE(value.find("MACRO HS_flat($h)"), std::string::npos) << value;
  EXPECT_NE(value.find("defined in `<stdlib>/handshapes.zbd`"), std::string::npos) << value;
}

}  // namespace
