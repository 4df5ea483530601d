#include "tools/zebc/lsp_solving.h"

#include <algorithm>
#include <exception>

#include <fmt/format.h>

#include "backend/pipeline/compilation_unit.h"
#include "tools/zebc/lsp_diagnostics.h"
#include "tools/zebc/lsp_log.h"
#include "tools/zebc/lsp_progress.h"

namespace zebc::lsp {
namespace {

std::vector<SolvedKeyPosture> figures(const pipeline::CompilationUnit& unit) {
  std::vector<SolvedKeyPosture> out;
  for (const compile::SolvedSign& solved : unit.solved().signs) {
    const ir::Sign& sign = unit.module().signs.at(solved.sign);
    for (const compile::SolvedKeyPosture& k : solved.key_postures) {
      const SourceRange r = sign.key_postures.at(k.key_posture).range;
      out.push_back({sign.name, k.key_posture + 1, r.begin, r.end, k.solution.ik_score, k.solution.comfort,
                     k.solution.accepted});
    }
  }
  return out;
}

}  // namespace

BackgroundSolver::BackgroundSolver(const pipeline::Toolchain& toolchain, DocumentStore& store, Client& client,
                                   std::chrono::milliseconds delay)
    : toolchain_(toolchain), store_(store), client_(client), delay_(delay), thread_([this] { run(); }) {}

BackgroundSolver::~BackgroundSolver() {
  stop(std::chrono::hours(24));
  if (thread_.joinable()) thread_.join();
}

void BackgroundSolver::schedule(const std::string& uri) {
  std::lock_guard<std::mutex> lock(mutex_);
  due_[uri] = std::chrono::steady_clock::now() + delay_;
  wake_.notify_all();
}

void BackgroundSolver::forget(const std::string& uri) {
  std::lock_guard<std::mutex> lock(mutex_);
  due_.erase(uri);
}

bool BackgroundSolver::stop(std::chrono::milliseconds grace) {
  std::unique_lock<std::mutex> lock(mutex_);
  stopping_ = true;
  wake_.notify_all();
  if (!wake_.wait_for(lock, grace, [this] { return !busy_; })) return false;
  lock.unlock();
  if (thread_.joinable()) thread_.join();
  return true;
}

void BackgroundSolver::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    if (due_.empty()) {
      wake_.wait(lock);
      continue;
    }
    const auto next = std::min_element(due_.begin(), due_.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    if (std::chrono::steady_clock::now() < next->second) {
      wake_.wait_until(lock, next->second);
      continue;
    }
    const std::string uri = next->first;
    due_.erase(next);
    busy_ = true;
    lock.unlock();
    try {
      solve(uri);
    } catch (const std::exception& e) {
      log(fmt::format("solving `{}` failed: {}", uri, e.what()));
    }
    lock.lock();
    busy_ = false;
    wake_.notify_all();
  }
}

bool BackgroundSolver::current(const std::string& uri, std::uint64_t generation) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return false;
  }
  return store_.update_if_current(uri, generation, [](Document&) {});
}

void BackgroundSolver::solve(const std::string& uri) {
  const std::optional<Document> doc = store_.snapshot(uri);
  if (!doc) return;
  pipeline::CompilationUnit unit(doc->path, toolchain_);
  if (!unit.lower_text(doc->text) || !unit.solvable() || unit.module().signs.empty()) return;
  const auto& signs = unit.module().signs;
  Progress progress(client_, "Solving", signs.front().name);
  for (std::uint32_t s = 0; s < signs.size(); ++s) {
    if (!current(uri, doc->generation)) return progress.end("abandoned: the text changed");
    progress.report(fmt::format("{} ({}/{})", signs[s].name, s + 1, signs.size()),
                    static_cast<unsigned>(100 * s / signs.size()));
    unit.solve_sign(s);
  }
  std::vector<SolvedKeyPosture> solved = figures(unit);
  const std::size_t count = solved.size();
  const bool published = store_.update_if_current(uri, doc->generation, [&](Document& d) {
    LocationMapper where(unit.sources(), file_named(unit.sources(), d.path).value_or(FileId{}), d.uri);
    Published p = publishable(unit.diags().diagnostics(), where);
    d.fixes = std::move(p.fixes);
    d.solved = std::move(solved);
    client_.notify("textDocument/publishDiagnostics",
                   publish_notification(d.uri, d.version, p.diagnostics).at("params"));
  });
  if (!published) return progress.end("abandoned: the text changed");
  progress.end(fmt::format("{} key postures solved", count));
  if (client_.supports_inlay_refresh()) client_.ask("workspace/inlayHint/refresh", nullptr, std::chrono::milliseconds(0));
}

}  // namespace zebc::lsp
