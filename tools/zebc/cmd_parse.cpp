// `zebc parse FILE... [--dump-ast] [--format text|json|sarif]`: parses each
// file, reports syntax errors, optionally prints the AST as JSON.
//
// Diagnostics go to stderr in every format; the AST dump goes to stdout
// (one JSON document per file; with several files, a JSON array).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontend/ast/dump.h"
#include "frontend/diagnostics/load_error.h"
#include "frontend/diagnostics/render.h"
#include "frontend/parse/parser.h"
#include "frontend/source/source_manager.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

int run_parse(std::span<const std::string> args) {
  std::vector<std::string> files;
  bool dump_ast = false;
  std::string format = "text";
  std::string stdlib;
  ArgParser ap("parse", "parse FILE... [--dump-ast] [--format text|json|sarif]");
  ap.positionals(&files, "FILE", 1, "Zebedee source files (.zbd)");
  ap.flag("--dump-ast", &dump_ast, "print the AST of each file as JSON on stdout");
  ap.option("--format", &format, "text|json|sarif", "diagnostics format on stderr (default text)");
  ap.option("--stdlib", &stdlib, "DIR", "standard library directory (unused by parse)");
  if (auto code = ap.parse(args)) return *code;
  if (format != "text" && format != "json" && format != "sarif") {
    std::cerr << fmt::format("zebc parse: error: unknown format `{}` (expected text, json or sarif)\n", format);
    return kExitUsage;
  }
  (void)resolve_stdlib(stdlib);

  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  std::unique_ptr<diag::DiagnosticConsumer> renderer;
  if (format == "text") renderer = std::make_unique<diag::TextRenderer>(std::cerr);
  else if (format == "json") renderer = std::make_unique<diag::JsonRenderer>(std::cerr);
  else renderer = std::make_unique<diag::SarifRenderer>(std::cerr);
  diags.add_consumer(renderer.get());

  bool io_failure = false;
  std::vector<std::string> dumps;
  for (const auto& path : files) {
    LoadResult loaded = sources.load_file(path);
    if (!loaded.file) {
      const LoadError& e = *loaded.error;
      diags.report(diag::cannot_read(e));
      io_failure = true;
      continue;
    }
    ast::File tree = parse::parse_file(sources, *loaded.file, diags);
    if (dump_ast) dumps.push_back(ast::dump_json(tree, sources));
  }
  diags.finish();
  if (dump_ast) {
    if (dumps.size() == 1) {
      std::cout << dumps[0] << "\n";
    } else {
      std::cout << "[\n";
      for (std::size_t i = 0; i < dumps.size(); ++i) std::cout << dumps[i] << (i + 1 < dumps.size() ? ",\n" : "\n");
      std::cout << "]\n";
    }
  }
  if (io_failure) return kExitUsage;
  return diags.has_errors() ? kExitInputErrors : kExitOk;
}

const CommandRegistration kRegistration("parse", "parse files, report syntax errors, dump the AST", run_parse);

}  // namespace
}  // namespace zebc::driver
