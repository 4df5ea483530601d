// `zebc view FILE [-o PAGE.html] [--compare] [FILE2] [--watch [--host H]
// [--port N]] [compile options]`: the signer in the browser (docs/viewer.md).
// Compiles FILE (a .zbd; or a `zebc compile --frames` JSON output) and
// writes one self-contained HTML page that plays it: the 3D signer, the
// timeline, each constraint's target, the diagnostics. With two files (or
// --compare A B) the page shows both signers side by side, in step. With
// --watch it serves the page on 127.0.0.1 and recompiles when FILE or a
// file it USEs is saved (tools/zebc/watch_server.h).
//
// Exit code: 0 when the page was written, 1 on errors in the input (no
// page; the solver's findings still give one, exit code 1), 2 on usage or
// I/O failure.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "backend/emit/output_files.h"
#include "backend/viewer/view_data.h"
#include "frontend/diagnostics/render.h"
#include "tools/zebc/command.h"
#include "tools/zebc/compile_run.h"
#include "tools/zebc/viewer_page.h"
#include "tools/zebc/watch_server.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;

bool is_json_output(const std::string& path) { return fs::path(path).extension() == ".json"; }

// One input as a view, or nullopt after its diagnostics or error were
// printed; `exit_code` raised to 1 when the solver found errors.
std::optional<nlohmann::json> input_view(const std::string& path, const CompileSettings& settings, int& exit_code) {
  if (is_json_output(path)) {
    try {
      return output_view(path, settings);
    } catch (const std::exception& e) {
      std::cerr << fmt::format("zebc view: error: {}: {}\n", path, e.what());
      exit_code = kExitUsage;
      return std::nullopt;
    }
  }
  diag::TextRenderer text(std::cerr);
  const auto compiled = lower_file(path, settings, &text);
  if (!compiled->unit.lowered() || compiled->unit.diags().has_errors()) {
    compiled->unit.diags().finish();
    exit_code = compiled->unit.lowered() ? kExitInputErrors : kExitUsage;
    return std::nullopt;
  }
  solve_file(*compiled, settings, true);
  if (compiled->unit.diags().has_errors()) exit_code = kExitInputErrors;
  return compiled_view(*compiled, settings);
}

std::string default_page(const std::string& input) { return fs::path(input).filename().replace_extension(".html").string(); }

int write_page(const std::vector<std::string>& files, const std::string& output, const CompileSettings& settings) {
  std::string error;
  const auto assets = load_viewer_assets(error);
  if (!assets) {
    std::cerr << "zebc view: error: " << error << "\n";
    return kExitUsage;
  }
  int exit_code = kExitOk;
  std::vector<nlohmann::json> views;
  for (const std::string& f : files) {
    auto v = input_view(f, settings, exit_code);
    if (!v) return exit_code;
    views.push_back(std::move(*v));
  }
  const std::string path = output.empty() ? default_page(files[0]) : output;
  try {
    const std::string page = view_page(*assets, std::move(views), settings, nullptr);
    if (auto err = emit::write_outputs({{path, page}})) throw std::runtime_error(*err);
  } catch (const std::exception& e) {
    std::cerr << "zebc view: error: " << e.what() << "\n";
    return kExitUsage;
  }
  std::cout << fmt::format("wrote {}; open it in a browser: file://{}\n", path, fs::absolute(path).string());
  return exit_code;
}

int run_view(std::span<const std::string> args) {
  std::vector<std::string> files;
  CompileArgs compile_args;
  bool compare = false, watch = false;
  std::string output, host = "127.0.0.1", port = "8765";
  ArgParser ap("view", "view FILE [FILE2] [-o PAGE.html] [--compare] [--watch [--host H] [--port N]] [compile options]");
  ap.positionals(&files, "FILE", 1,
                 "the sign file (.zbd) or a `zebc compile --frames` JSON output; a second one to compare with");
  ap.option("--output", &output, "PAGE", "the page to write (default: FILE's name with .html, here)");
  ap.alias("-o", "--output");
  ap.flag("--compare", &compare, "two files side by side, in step (the same as giving two files)");
  ap.flag("--watch", &watch, "serve the page and update it whenever FILE or a file it USEs is saved");
  ap.option("--host", &host, "HOST", "with --watch: the address to listen on (default 127.0.0.1, this machine only)");
  ap.option("--port", &port, "N", "with --watch: the port (default 8765; 0 picks a free one)");
  add_compile_options(ap, compile_args);
  if (auto code = ap.parse(args)) return *code;
  if (files.size() > 2 || (compare && files.size() != 2)) {
    std::cerr << fmt::format("zebc view: error: expected {} FILE, got {}\n", compare ? "two" : "one or two", files.size());
    return kExitUsage;
  }
  if (watch && (files.size() != 1 || is_json_output(files[0]) || !output.empty())) {
    std::cerr << "zebc view: error: --watch serves one .zbd file (no second file, no -o)\n";
    return kExitUsage;
  }
  if (!output.empty()) {
    if (auto err = emit::check_output_path(output)) {
      std::cerr << "zebc view: error: " << *err << "\n";
      return kExitUsage;
    }
  }
  const auto settings = compile_settings("view", compile_args);
  if (!settings) return kExitUsage;
  if (watch) return serve_watch(files[0], host, port, *settings);
  return write_page(files, output, *settings);
}

const CommandRegistration kRegistration("view", "write the signer's 3D page (HTML), or serve it live with --watch",
                                        run_view);

}  // namespace
}  // namespace zebc::driver
