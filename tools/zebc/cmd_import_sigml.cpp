// `zebc import-sigml PATH... [-o DIR] [--summary] [--format text|json|sarif]`:
// translates gestural SiGML signs into Zebedee (docs/sigml.md).
//
// Each `hamgestural_sign` becomes DIR/NAME.zbd, NAME the input file's stem
// (with the sign's number after it when a file holds several), in the
// canonical layout. Without -o the signs are printed on stdout. The files
// are written all or nothing. Diagnostics go to stderr; `--summary` prints
// on stdout how many signs were translated fully, partly and not at all, and
// what was left out, with counts. Exit 1 when a diagnostic is an error, 2 on
// a usage or I/O error.
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "backend/emit/output_files.h"
#include "frontend/diagnostics/load_error.h"
#include "frontend/diagnostics/render.h"

#include "frontend/sigml/import.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"
#include "tools/zebc/input_files.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;

struct Tally {
  std::size_t files = 0, full = 0, partial = 0, none = 0;
  std::map<std::string, std::size_t> missing;
  void add(const sigml::ImportedSign& s) {
    (s.coverage == sigml::Coverage::Full ? full : s.coverage == sigml::Coverage::Partial ? partial : none) += 1;
    for (const std::string& m : s.missing) ++missing[m];
  }
  std::size_t signs() const { return full + partial + none; }
};

std::string share(std::size_t n, std::size_t of) {
  return fmt::format("{:5} ({:.1f} %)", n, of ? 100.0 * static_cast<double>(n) / static_cast<double>(of) : 0.0);
}

void print_summary(const Tally& t) {
  std::cout << fmt::format("zebc import-sigml: {} signs in {} files\n", t.signs(), t.files);
  std::cout << fmt::format("  translated fully   {}\n", share(t.full, t.signs()));
  std::cout << fmt::format("  translated partly  {}\n", share(t.partial, t.signs()));
  std::cout << fmt::format("  not translated     {}\n", share(t.none, t.signs()));
  if (t.missing.empty()) return;
  std::vector<std::pair<std::size_t, std::string>> by_count;
  for (const auto& [what, n] : t.missing) by_count.push_back({n, what});
  std::sort(by_count.begin(), by_count.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::cout << "left out (occurrences):\n";
  for (const auto& [n, what] : by_count) std::cout << fmt::format("  {:6}  {}\n", n, what);
}

std::unique_ptr<diag::DiagnosticConsumer> renderer(const std::string& format) {
  if (format == "json") return std::make_unique<diag::JsonRenderer>(std::cerr);
  if (format == "sarif") return std::make_unique<diag::SarifRenderer>(std::cerr);
  return std::make_unique<diag::TextRenderer>(std::cerr);
}

// The .zbd files of one SiGML file's signs; a name already taken (two
// inputs with one stem) gets `-2`, `-3`... after it.
void add_outputs(const std::string& path, const sigml::ImportedFile& imported, const std::string& out_dir,
                 std::set<std::string>& taken, std::vector<emit::OutputFile>& outputs) {
  if (out_dir.empty()) {
    std::cout << sigml::joined_text(imported);
    return;
  }
  const std::string stem = fs::path(path).stem().string();
  for (std::size_t k = 0; k < imported.signs.size(); ++k) {
    const sigml::ImportedSign& s = imported.signs[k];
    if (s.coverage == sigml::Coverage::None) continue;
    const std::string base = imported.signs.size() == 1 ? stem : fmt::format("{}_{}", stem, k + 1);
    std::string name = base;
    for (int n = 2; !taken.insert(name).second; ++n) name = fmt::format("{}-{}", base, n);
    outputs.push_back({fs::path(out_dir) / (name + ".zbd"), s.zebedee});
  }
}

int run_import_sigml(std::span<const std::string> args) {
  std::vector<std::string> paths;
  std::string out_dir, format = "text";
  bool summary = false;
  ArgParser ap("import-sigml", "import-sigml PATH... [-o DIR] [--summary] [--format text|json|sarif]");
  ap.positionals(&paths, "PATH", 1, "SiGML files, or directories searched recursively for *.sigml");
  ap.option("--output", &out_dir, "DIR", "write each sign as DIR/NAME.zbd (default: print them on stdout)");
  ap.alias("-o", "--output");
  ap.flag("--summary", &summary, "print how many signs were translated fully, partly or not, and what was left out");
  ap.option("--format", &format, "text|json|sarif", "diagnostics format on stderr (default text)");
  if (auto code = ap.parse(args)) return *code;
  if (format != "text" && format != "json" && format != "sarif") {
    std::cerr << fmt::format("zebc import-sigml: error: unknown format `{}` (expected text, json or sarif)\n", format);
    return kExitUsage;
  }
  if (!out_dir.empty() && !fs::is_directory(out_dir)) {
    std::cerr << fmt::format("zebc import-sigml: error: `{}` is not a directory\n", out_dir);
    return kExitUsage;
  }
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  auto render = renderer(format);
  diags.add_consumer(render.get());
  bool io_failure = false;
  Tally tally;
  std::vector<emit::OutputFile> outputs;
  std::set<std::string> taken;
  for (const std::string& path : collect_files(paths, {".sigml"}, diags, io_failure)) {
    LoadResult loaded = sources.load_file(path);
    if (!loaded.file) {
      diags.report(diag::cannot_read(*loaded.error));
      io_failure = true;
      continue;
    }
    const sigml::ImportedFile imported = sigml::import_file(sources, *loaded.file, diags);
    ++tally.files;
    for (const auto& s : imported.signs) tally.add(s);
    add_outputs(path, imported, out_dir, taken, outputs);
  }
  diags.finish();
  if (auto failed = emit::write_outputs(outputs)) {
    std::cerr << fmt::format("zebc import-sigml: error: {}\n", *failed);
    return kExitUsage;
  }
  if (summary) print_summary(tally);
  if (io_failure) return kExitUsage;
  return diags.has_errors() ? kExitInputErrors : kExitOk;
}

const CommandRegistration kRegistration("import-sigml", "translate gestural SiGML (HamNoSys) signs into Zebedee",
                                        run_import_sigml);

}  // namespace
}  // namespace zebc::driver
