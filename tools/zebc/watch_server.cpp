#include "tools/zebc/watch_server.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>

#include "backend/viewer/view_data.h"
#include "frontend/diagnostics/render.h"
#include "tools/zebc/command.h"
#include "tools/zebc/viewer_page.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kPollMs = 150;  // the page's polling and the file watcher's

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

// The files one compilation read, with what they were when read.
struct FileStamp {
  fs::path path;
  fs::file_time_type time;
  std::uintmax_t size = 0;
  bool exists = false;
};

FileStamp stamp(const fs::path& path) {
  std::error_code ec;
  FileStamp s{path, fs::last_write_time(path, ec), 0, false};
  if (ec) return s;
  s.size = fs::file_size(path, ec);
  s.exists = !ec;
  return s;
}

bool changed(const std::vector<FileStamp>& stamps) {
  for (const FileStamp& s : stamps) {
    const FileStamp now = stamp(s.path);
    if (now.exists != s.exists || now.time != s.time || now.size != s.size) return true;
  }
  return false;
}

// What the server shows: the last good views, and the last compilation's
// outcome.
struct WatchState {
  std::mutex mutex;
  int generation = 0;
  bool ok = false;
  json views = json::array();   // the last good compilation's
  json errors = json::array();  // the last compilation's diagnostics when it failed
  std::vector<FileStamp> files;
};

// Compiles `file` once and records the outcome in `state`.
void recompile(const std::string& file, const CompileSettings& settings, WatchState& state) {
  const auto started = std::chrono::steady_clock::now();
  diag::TextRenderer text(std::cerr);
  const auto compiled = lower_file(file, settings, &text);
  std::vector<FileStamp> files{stamp(file)};
  for (FileId f : compiled->unit.sources().files()) {
    const std::string& name = compiled->unit.sources().name(f);
    if (fs::path(name) != fs::path(file) && fs::exists(name)) files.push_back(stamp(name));
  }
  json view, errors = json::array();
  const bool lowered = compiled->unit.lowered() && !compiled->unit.diags().has_errors();
  bool ok = lowered;
  if (lowered) {
    // A failure past the input's checks is zebc's, not the file's: the
    // server reports it in the page and keeps serving the last good signer.
    try {
      solve_file(*compiled, settings, true);
      view = compiled_view(*compiled, settings);
    } catch (const std::exception& e) {
      ok = false;
      errors.push_back({{"code", "Z0005"}, {"severity", "error"}, {"message", fmt::format("internal error: {}", e.what())},
                        {"location", file}, {"source", ""}, {"notes", json::array()}});
    }
  } else {
    compiled->unit.diags().finish();
    viewer::SourceLines lines(settings.toolchain.lower.stdlib_dir);
    json rendered = json::array();
    for (const diag::Diagnostic& d : compiled->unit.diags().diagnostics()) rendered.push_back(json::parse(diag::render_json(d, compiled->unit.sources())));
    if (!compiled->unit.lowered()) rendered.push_back({{"code", ""}, {"severity", "error"}, {"message", "`" + file + "` cannot be read"}});
    errors = viewer::diagnostic_views(rendered, lines);
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  std::lock_guard lock(state.mutex);
  ++state.generation;
  state.ok = ok;
  state.errors = std::move(errors);
  if (ok) state.views = json::array({std::move(view)});
  state.files = std::move(files);
  std::cout << fmt::format("generation {}: {} in {:.0f} ms\n", state.generation, ok ? "compiled" : "errors", ms);
  std::cout.flush();
}

json watch_settings(const WatchState& state) {
  return {{"generation", state.generation}, {"poll_ms", kPollMs}, {"status", state.ok ? "ok" : "error"}, {"errors", state.errors}};
}

void add_routes(httplib::Server& server, WatchState& state, const viewer::PageAssets& assets, const CompileSettings& settings) {
  server.Get("/", [&](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(state.mutex);
    res.set_content(view_page(assets, state.views.get<std::vector<json>>(), settings, watch_settings(state)), "text/html; charset=utf-8");
  });
  server.Get("/state", [&](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(state.mutex);
    res.set_content(json({{"generation", state.generation}, {"status", state.ok ? "ok" : "error"}}).dump(), "application/json");
  });
  server.Get("/data.json", [&](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(state.mutex);
    const json data = viewer::page_data(state.views.get<std::vector<json>>(), settings.toolchain.params.acceptance, watch_settings(state));
    res.set_content(data.dump(), "application/json");
  });
  server.set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
  });
}

// Binds `host:port` (a port of 0: any free one); the port, or -1.
int bind(httplib::Server& server, const std::string& host, const std::string& port) {
  int p = 0;
  try {
    p = std::stoi(port);
  } catch (const std::exception&) {
    return -1;
  }
  if (p < 0 || p > 65535) return -1;
  if (p == 0) return server.bind_to_any_port(host);
  return server.bind_to_port(host, p) ? p : -1;
}

}  // namespace

int serve_watch(const std::string& file, const std::string& host, const std::string& port,
                const CompileSettings& settings) {
  std::string error;
  const auto assets = load_viewer_assets(error);
  if (!assets) {
    std::cerr << "zebc view: error: " << error << "\n";
    return kExitUsage;
  }
  WatchState state;
  recompile(file, settings, state);
  httplib::Server server;
  add_routes(server, state, *assets, settings);
  const int bound = bind(server, host, port);
  if (bound < 0) {
    std::cerr << fmt::format("zebc view: error: cannot listen on {}:{}\n", host, port);
    return kExitUsage;
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::thread listener([&] { server.listen_after_bind(); });
  std::cout << fmt::format("serving http://{}:{}/ ; watching {} (Ctrl-C stops)\n", host, bound, file);
  std::cout.flush();
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs / 3));
    bool stale = false;
    {
      std::lock_guard lock(state.mutex);
      stale = changed(state.files);
    }
    if (stale) recompile(file, settings, state);
  }
  server.stop();
  listener.join();
  std::cout << "stopped\n";
  return kExitOk;
}

}  // namespace zebc::driver
