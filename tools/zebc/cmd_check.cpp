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
#include <variant>
#include <vector>

#include <fmt/format.h>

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

struct CheckArgs {
  std::vector<std::string> paths;
  std::string format = "text";
  bool no_solve = false, werror = false, no_time = false;
  SemaArgs sema;
  SolverArgs solver;
};

// The arguments, or the exit code when they are not usable.
std::variant<CheckArgs, int> parse_check_args(std::span<const std::string> args) {
  CheckArgs a;
  ArgParser ap("check",
               "check PATH... [--jobs N] [--format text|json|sarif|junit] [--werror] [--no-solve] [--no-time] "
               "[solver options] [--dep NAME=EXPR]...");
  ap.positionals(&a.paths, "PATH", 1, "Zebedee or SiGML files, or directories searched recursively for *.zbd and *.sigml");
  ap.flag("--no-solve", &a.no_solve, "stop before solving: report everything semantic analysis and the IR passes find");
  ap.option("--format", &a.format, "text|json|sarif|junit",
            "report format (text on stderr; json, sarif, junit on stdout)");
  ap.flag("--werror", &a.werror, "treat warnings as errors for the exit code (and JUnit failures)");
  ap.flag("--no-time", &a.no_time, "leave the time out of the summary and the reports (reproducible output)");
  add_solver_options(ap, a.solver);
  add_sema_options(ap, a.sema);
  if (auto code = ap.parse(args)) return *code;
  if (a.format != "text" && a.format != "json" && a.format != "sarif" && a.format != "junit") {
    std::cerr << fmt::format("zebc check: error: unknown format `{}` (expected text, json, sarif or junit)\n", a.format);
    return kExitUsage;
  }
  return a;
}

// What every file is checked with (the stdlib's models only when solving);
// false after reporting an unusable option or stdlib.
bool check_settings(const CheckArgs& a, CheckSettings& settings) {
  auto options = lower_options("check", a.sema);
  auto params = options ? solver_params("check", a.solver) : std::nullopt;
  if (!options || !params) return false;
  settings.solve = !a.no_solve;
  settings.attribute_signs = a.format == "junit";
  if (!settings.solve) {
    settings.toolchain = pipeline::Toolchain{*options, *params, nullptr};
    return true;
  }
  auto toolchain = load_toolchain("check", *options, *params, a.solver);
  if (!toolchain) return false;
  settings.toolchain = std::move(*toolchain);
  return true;
}

// The report in the asked format on stdout, the summary on stderr; the exit
// code.
int finish_check(const CheckArgs& a, const CheckRun& run, bool ok, bool io_failure) {
  const CheckTotals t = totals(run);
  if (a.format == "json") std::cout << json_report(run, t).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (a.format == "sarif") std::cout << sarif_report(run) << "\n";
  if (a.format == "junit") std::cout << junit_report(run, t);
  std::cout.flush();
  std::cerr << summary_text(run, t);
  if (!ok || io_failure || t.io_failure || !std::cout) return kExitUsage;
  if (t.errors > 0 || (a.werror && t.warnings > 0)) return kExitInputErrors;
  return kExitOk;
}

int run_check(std::span<const std::string> args) {
  const auto t0 = std::chrono::steady_clock::now();
  auto parsed = parse_check_args(args);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const CheckArgs& a = std::get<CheckArgs>(parsed);
  CheckSettings settings;
  if (!check_settings(a, settings)) return kExitUsage;

  SourceManager global_sources;
  diag::DiagnosticEngine global(global_sources);
  bool io_failure = false;
  const std::vector<std::string> files = collect_files(a.paths, {".zbd", ".sigml"}, global, io_failure);
  Progress progress(files.size());
  if (a.format == "text")
    for (const auto& d : global.diagnostics()) std::cerr << diag::render_text(d, global_sources);

  // Files in parallel; whatever is left of the jobs goes to each file's solver.
  const int jobs = std::max(1, settings.toolchain.params.jobs);
  const int file_threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, files.size())));
  settings.toolchain.params.jobs = std::max(1, jobs / file_threads);

  CheckRun run;
  run.files = files;
  run.global = &global;
  run.solve = settings.solve;
  run.werror = a.werror;
  run.show_time = !a.no_time;
  run.jobs = jobs;
  run.acceptance = settings.toolchain.params.acceptance;
  const bool ok = check_files(files, settings, file_threads, run.reports, [&](const FileReport& r, std::size_t finished) {
    if (a.format == "text" && !r.diagnostics().empty()) {
      progress.clear();
      for (const auto& d : r.diagnostics()) std::cerr << diag::render_text(d, r.sources());
    }
    progress.show(finished, r.path);
  });
  progress.clear();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return finish_check(a, run, ok, io_failure);
}

const CommandRegistration kRegistration("check", "lint and solve files and directories of signs", run_check);

}  // namespace
}  // namespace zebc::driver
