// Every SVG zebc writes is well-formed XML that an XML parser reads (a text
// with `<` or `&` escaped), so browsers and GitHub show it: the sign sheet of
// `compile --format svg`, the chart of `eval --svg` (its labels say
// "score < 0.5") and the plots of `comfort-plot`.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <filesystem>
#include <string>

#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;
using zebc::testing::run_zebc;
using zebc::testing::TempDir;

namespace {

const std::string kRoot = ZEBC_SOURCE_DIR;

// Empty when `path` parses as XML with an <svg> root, else why not.
std::string svg_problem(const fs::path& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(path.c_str());
  if (!r) return path.string() + ": " + r.description() + " at offset " + std::to_string(r.offset);
  if (std::string(doc.document_element().name()) != "svg") return path.string() + ": the root is not <svg>";
  return "";
}

TEST(SvgWellFormed, TheSignSheet) {
  TempDir out;
  auto r = run_zebc({"compile", kRoot + "/examples/immeuble.zbd", "--format", "svg", "-o", out / "immeuble.svg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(svg_problem(out / "immeuble.svg"), "");
}

TEST(SvgWellFormed, TheEvaluationChart) {
  TempDir out;
  auto r = run_zebc({"eval", "--examples", kRoot + "/examples", "--handshapes", kRoot + "/tests/eval/handshapes.zbd",
                     "--seeds", "1", "--hs-solves", "1", "--svg", out / "eval.svg"},
                    600);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(svg_problem(out / "eval.svg"), "");
}

TEST(SvgWellFormed, TheComfortPlots) {
  TempDir out;
  auto r = run_zebc({"comfort-plot", kRoot + "/stdlib/comfort.json", "-o", out.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t svgs = 0;
  for (const auto& e : fs::directory_iterator(out.path()))
    if (e.path().extension() == ".svg") {
      ++svgs;
      EXPECT_EQ(svg_problem(e.path()), "");
    }
  EXPECT_GT(svgs, 0u);
}

}  // namespace
