// `zebc check PATH... [--jobs N] [--format text|json|sarif|junit] [--werror]
// [--no-solve] [--no-time] [solver options] [--dep NAME=EXPR]... [--deps
// FILE.json] [--left-handed] [--stdlib DIR]`: lints and verifies a sign
// database. Each PATH is a file or a directory searched recursively for
// `*.zbd` (sorted by path, so the order and the output are deterministic).
// Every file goes through loading, semantic analysis and the IR passes, and
// unless --no-solve every key posture of every sign is solved
// (backend/compile/solve_module.h) and the solving diagnostics reported
// (backend/compile/solve_diagnostics.h). A file with errors before solving
// is not solved.
//
// Files are checked on --jobs threads (check_run.h: each file on its own
// source manager); the output is in the files' order and byte-identical for
// any number of jobs (with --no-time, which leaves the time out).
//
// Output: `--format text` (default) prints diagnostics on stderr, each file's
// as soon as it and the files before it are done; `json` prints one JSON
// document on stdout at the end, `sarif` one SARIF 2.1.0 log, `junit` one
// JUnit XML report (check_report.h). In every format the summary goes to
// stderr; on a terminal, a progress line too.
//
// Exit code: 0 clean, 1 errors (or warnings with --werror), 2 usage or I/O
// failure (a path that does not exist, an unreadable file or stdlib).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/comfort_hook.h"
#include "backend/compile/stdlib_models.h"
#include "frontend/diagnostics/render.h"
#include "tools/zebc/check_report.h"
#include "tools/zebc/check_run.h"
#include "tools/zebc/command.h"
#include "tools/zebc/input_files.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {
namespace fs = std::filesystem;


// "[3/60] signs/a.zbd" on one terminal line, rewritten in place; nothing at
// all when stderr is not a terminal.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), enabled_(total > 0 && ::isatty(STDERR_FILENO) == 1) {}
  void show(std::size_t done, const std::string& last) {
    if (!enabled_) return;
    std::cerr << fmt::format("\r\x1b[Kzebc check: [{}/{}] {}", done, total_, last) << std::flush;
    shown_ = true;
  }
  void clear() {
    if (!shown_) return;
    std::cerr << "\r\x1b[K" << std::flush;
    shown_ = false;
  }

 private:
  std::size_t total_;
  bool enabled_;
  bool shown_ = false;
};

// Checks every file on `jobs` threads and hands each report to `done`, on
// the calling thread, in the files' order.
template <class Done>
bool check_files(const std::vector<std::string>& files, const CheckSettings& settings, int jobs,
                 std::vector<FileReport>& reports, Done&& done) {
  const std::size_t n = files.size();
  std::vector<std::optional<FileReport>> slots(n);
  std::vector<std::string> failures(n);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      std::optional<FileReport> r;
      std::string failure;
      try {
        r = check_file(files[i], settings);
      } catch (const std::exception& e) {
        failure = e.what();
      } catch (...) {
        failure = "unknown exception";
      }
      std::lock_guard lock(mutex);
      slots[i] = std::move(r);
      failures[i] = failure.empty() && !slots[i] ? "unknown failure" : failure;
      ++finished;
      ready.notify_one();
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), n);
  // The calling thread only waits and hands reports on, so even one job
  // gets its own worker: reports stream out while later files are checked.
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    std::unique_lock lock(mutex);
    ready.wait(lock, [&] { return slots[i].has_value() || !failures[i].empty(); });
    std::optional<FileReport> r = std::move(slots[i]);
    const std::size_t count = finished;
    lock.unlock();
    if (!r) {
      std::cerr << fmt::format("zebc check: internal error while checking `{}`: {}\n", files[i], failures[i]);
      ok = false;
      continue;
    }
    done(*r, count);
    reports.push_back(std::move(*r));
  }
  for (auto& t : pool) t.join();
  return ok;
}

int run_check(std::span<const std::string> args) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> paths;
  std::string format = "text";
  bool no_solve = false, werror = false, no_time = false;
  SemaArgs sema_args;
  SolverArgs solver_args;
  ArgParser ap("check",
               "check PATH... [--jobs N] [--format text|json|sarif|junit] [--werror] [--no-solve] [--no-time] "
               "[solver options] [--dep NAME=EXPR]...");
  ap.positionals(&paths, "PATH", 1, "Zebedee or SiGML files, or directories searched recursively for *.zbd and *.sigml");
  ap.flag("--no-solve", &no_solve, "stop before solving: report everything semantic analysis and the IR passes find");
  ap.option("--format", &format, "text|json|sarif|junit",
            "report format (text on stderr; json, sarif, junit on stdout)");
  ap.flag("--werror", &werror, "treat warnings as errors for the exit code (and JUnit failures)");
  ap.flag("--no-time", &no_time, "leave the time out of the summary and the reports (reproducible output)");
  add_solver_options(ap, solver_args);
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  if (format != "text" && format != "json" && format != "sarif" && format != "junit") {
    std::cerr << fmt::format("zebc check: error: unknown format `{}` (expected text, json, sarif or junit)\n", format);
    return kExitUsage;
  }
  auto options = lower_options("check", sema_args);
  if (!options) return kExitUsage;
  auto params = solver_params("check", solver_args);
  if (!params) return kExitUsage;

  CheckSettings settings;
  settings.lower = *options;
  settings.solve = !no_solve;
  settings.attribute_signs = format == "junit";
  compile::StdlibModels models;
  if (settings.solve) {
    models = compile::load_stdlib_models(options->stdlib_dir);
    if (!models.error.empty()) {
      std::cerr << "zebc check: error: " << models.error << "\n";
      return kExitUsage;
    }
    settings.model = &*models.skeleton;
    settings.comfort = solver_args.no_comfort ? solver::Comfort(solver::neutral_comfort)
                                              : compile::comfort_hook(*models.skeleton, *models.comfort);
  }

  SourceManager global_sources;
  diag::DiagnosticEngine global(global_sources);
  bool io_failure = false;
  const std::vector<std::string> files = collect_files(paths, {".zbd", ".sigml"}, global, io_failure);
  Progress progress(files.size());
  if (format == "text")
    for (const auto& d : global.diagnostics()) std::cerr << diag::render_text(d, global_sources);

  // Files in parallel; whatever is left of the jobs goes to each file's solver.
  const int jobs = std::max(1, params->jobs);
  const int file_threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, files.size())));
  settings.params = *params;
  settings.params.jobs = std::max(1, jobs / file_threads);

  CheckRun run;
  run.files = files;
  run.global = &global;
  run.solve = settings.solve;
  run.werror = werror;
  run.show_time = !no_time;
  run.jobs = jobs;
  run.acceptance = params->acceptance;
  const bool ok = check_files(files, settings, file_threads, run.reports, [&](const FileReport& r, std::size_t finished) {
    if (format == "text" && !r.diagnostics().empty()) {
      progress.clear();
      for (const auto& d : r.diagnostics()) std::cerr << diag::render_text(d, *r.sources);
    }
    progress.show(finished, r.path);
  });
  progress.clear();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const CheckTotals t = totals(run);

  if (format == "json") std::cout << json_report(run, t).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (format == "sarif") std::cout << sarif_report(run) << "\n";
  if (format == "junit") std::cout << junit_report(run, t);
  std::cout.flush();
  std::cerr << summary_text(run, t);
  if (!ok || io_failure || t.io_failure || !std::cout) return kExitUsage;
  if (t.errors > 0 || (werror && t.warnings > 0)) return kExitInputErrors;
  return kExitOk;
}

const CommandRegistration kRegistration("check", "lint and solve files and directories of signs", run_check);

}  // namespace
}  // namespace zebc::driver
