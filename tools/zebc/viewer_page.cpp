#include "tools/zebc/viewer_page.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "backend/emit/compilation.h"
#include "backend/viewer/view_data.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;

fs::path viewer_dir() {
  if (const char* env = std::getenv("ZEBC_VIEWER"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::is_directory(exe.parent_path() / "viewer", ec)) return exe.parent_path() / "viewer";
#ifdef ZEBC_SOURCE_VIEWER
  return ZEBC_SOURCE_VIEWER;
#else
  return "tools/viewer";
#endif
}

bool read_text(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return static_cast<bool>(in) || in.eof();
}

}  // namespace

std::optional<viewer::PageAssets> load_viewer_assets(std::string& error) {
  const fs::path dir = viewer_dir();
  viewer::PageAssets a;
  const std::pair<const char*, std::string*> files[] = {
      {"page/template.html", &a.template_html},
      {"page/viewer.css", &a.css},
      {"page/viewer.js", &a.viewer_js},
      {"node_modules/three/build/three.module.min.js", &a.three_js},
      {"node_modules/three/examples/jsm/controls/OrbitControls.js", &a.orbit_controls_js}};
  for (const auto& [name, text] : files) {
    if (read_text(dir / name, *text)) continue;
    error = fmt::format("the viewer's file `{}` cannot be read{}", (dir / name).string(),
                        std::string(name).rfind("node_modules", 0) == 0
                            ? ": install three.js with scripts/install-deps.sh (npm ci in tools/viewer)"
                            : "");
    return std::nullopt;
  }
  return a;
}

nlohmann::json compiled_view(const CompiledFile& compiled, const CompileSettings& settings) {
  const skeleton::Model& model = settings.toolchain.model();
  const emit::Compilation c{model, compiled.unit.module(), compiled.unit.solved(), compiled.unit.sources()};
  const nlohmann::json output =
      emit::output_json(c, compiled.unit.diags().diagnostics(), json_output_options(compiled, settings, false));
  viewer::SourceLines lines(settings.toolchain.lower.stdlib_dir);
  return viewer::view(model, output, compiled.animations, compiled.unit.path(), lines);
}

nlohmann::json output_view(const std::string& path, const CompileSettings& settings) {
  std::string text;
  if (!read_text(path, text)) throw viewer::ViewError(fmt::format("`{}` cannot be read", path));
  const skeleton::Model& model = settings.toolchain.model();
  viewer::SourceLines lines(settings.toolchain.lower.stdlib_dir);
  try {
    const nlohmann::json output = nlohmann::json::parse(text);
    return viewer::view(model, output, viewer::animations_of_output(model, output), path, lines);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's messages start with their own tag, "[json.exception.x.n] ".
    const std::string what = e.what(), reason = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 2);
    throw viewer::ViewError(fmt::format("not a `zebc compile --frames` JSON output ({})", reason));
  }
}

std::string view_page(const viewer::PageAssets& assets, std::vector<nlohmann::json> views,
                      const CompileSettings& settings, const nlohmann::json& watch) {
  std::string title;
  for (const nlohmann::json& v : views) {
    for (const nlohmann::json& s : v["signs"]) title += (title.empty() ? "" : " | ") + s["name"].get<std::string>();
  }
  const nlohmann::json data = viewer::page_data(std::move(views), settings.toolchain.params.acceptance, watch);
  return viewer::viewer_page(assets, data, title.empty() ? "zebc view" : title + " - zebc view");
}

}  // namespace zebc::driver
