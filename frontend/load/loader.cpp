// The loader: a depth-first walk of the USE graph with a stack of the files
// being loaded (for cycles) and a set of the files done (for "each file once").
#include "frontend/load/loader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <system_error>

#include <fmt/format.h>

#include "frontend/diagnostics/messages.h"
#include "frontend/parse/parser.h"
#include "frontend/source/stdlib_name.h"

namespace zebc::load {
namespace fs = std::filesystem;
namespace {

std::string canonical_path(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : c.string();
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The prelude's files as parsed before: `zebc check` lowers every file of a
// lexicon with the same prelude, and parsing it again was about half of
// lowering a small file. A tree is reused only for the same text at the
// same file id (the ranges hold the id; the prelude loads in the same order
// for every file of one kind) and only if it parsed without a diagnostic,
// so that it is what parsing would give.
class ParsedPrelude {
 public:
  std::optional<ast::File> find(const std::string& path, FileId id, std::string_view text) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = files_.find({path, id.index});
    if (it == files_.end() || it->second.first != text) return std::nullopt;
    return it->second.second;
  }
  void keep(const std::string& path, FileId id, std::string_view text, const ast::File& tree) {
    std::lock_guard<std::mutex> lock(mutex_);
    files_.insert_or_assign({path, id.index}, std::pair{std::string(text), tree});
  }

 private:
  std::mutex mutex_;
  std::map<std::pair<std::string, std::uint32_t>, std::pair<std::string, ast::File>> files_;
};

ParsedPrelude& parsed_prelude() {
  static ParsedPrelude cache;
  return cache;
}

class Loader {
 public:
  Loader(const std::string& stdlib_dir, SourceManager& sources, diag::DiagnosticEngine& diags)
      : stdlib_(stdlib_dir), sources_(sources), diags_(diags) {}

  // Loads one file (registered as `file`, known as `path`) and its USEs.
  // `path` is the canonical key; the file's name in `sources_` (as written
  // by the user, relative or not) is what its own USEs are resolved
  // against, and what diagnostics print unless it lies in the stdlib
  // (name_for_display).
  void load(FileId file, const std::string& path, bool from_stdlib) {
    done_.insert(path);  // claimed now; completed when pushed to files_
    stack_.push_back({path, {}});
    const std::string user_name = sources_.name(file);
    ast::File tree = parse(file, path, from_stdlib);
    for (const ast::Item& item : tree.items) {
      if (const auto* use = std::get_if<ast::Use>(&item)) resolve_use(*use, user_name, from_stdlib);
    }
    stack_.pop_back();
    program_.files.push_back({path, std::move(tree), from_stdlib});
  }

  Program take() { return std::move(program_); }

  // A file inside the stdlib is shown as `<stdlib>/REL` in diagnostics (not
  // the main file: that one keeps the name the user gave it).
  void name_for_display(FileId file) {
    std::string in_stdlib = stdlib_name(sources_.name(file), stdlib_.string());
    if (!in_stdlib.empty()) sources_.set_display_name(file, std::move(in_stdlib));
  }

 private:
  struct Active {
    std::string path;
    SourceRange use;  // the USE in this file that led to the next one
  };

  void resolve_use(const ast::Use& use, const std::string& user_path, bool from_stdlib) {
    fs::path relative = (fs::path(user_path).parent_path() / use.path).lexically_normal();
    fs::path in_stdlib = (stdlib_ / use.path).lexically_normal();
    std::string found;
    fs::path shown;  // the path it is read from (its name in `sources_`)
    if (is_file(relative)) found = canonical_path(shown = relative);
    else if (is_file(in_stdlib)) found = canonical_path(shown = in_stdlib);
    if (found.empty()) {
      auto d = diag::msg::UseNotFoundHere(use.path_range, use.path);
      d.note(diag::msg::LookedForPaths(relative.string(), shown_name(in_stdlib.string())));
      diags_.report(std::move(d));
      return;
    }
    stack_.back().use = use.range;
    auto active = std::find_if(stack_.begin(), stack_.end(), [&](const Active& a) { return a.path == found; });
    if (active != stack_.end()) {
      auto d = diag::msg::UseClosesCycle(use.range, fs::path(found).filename().string());
      for (auto it = active; it != stack_.end(); ++it) {
        std::string next = it + 1 == stack_.end() ? found : (it + 1)->path;
        d.note(diag::msg::FileUsesFileHere(fs::path(it->path).filename().string(), fs::path(next).filename().string()),
               it->use);
      }
      diags_.report(std::move(d));
      return;
    }
    if (done_.count(found) != 0 || found == deferred_) return;  // the main file comes last anyway
    LoadResult r = sources_.load_file(shown.string());
    if (!r.file) {
      diags_.report(diag::msg::UsedFileUnreadable(use.path_range, use.path, r.error->reason));
      return;
    }
    name_for_display(*r.file);
    load(*r.file, found, from_stdlib);
  }

  ast::File parse(FileId file, const std::string& path, bool from_stdlib) {
    const std::string_view text = sources_.contents(file);
    if (from_stdlib)
      if (std::optional<ast::File> kept = parsed_prelude().find(path, file, text)) return std::move(*kept);
    const std::size_t before = diags_.diagnostics().size();
    const std::size_t errors_before = diags_.error_count();
    ast::File tree = parse::parse_file(sources_, file, diags_);
    if (diags_.error_count() > errors_before) program_.syntax_errors = true;
    if (from_stdlib && diags_.diagnostics().size() == before) parsed_prelude().keep(path, file, text, tree);
    return tree;
  }

  // `<stdlib>/REL` for a path inside the stdlib, the path otherwise.
  std::string shown_name(const std::string& path) const {
    std::string in_stdlib = stdlib_name(path, stdlib_.string());
    return in_stdlib.empty() ? path : in_stdlib;
  }

  fs::path stdlib_;
  SourceManager& sources_;
  diag::DiagnosticEngine& diags_;
  Program program_;
  std::vector<Active> stack_;
  std::set<std::string> done_;

 public:
  std::string deferred_;  // the main file: never loaded early by a prelude USE
  bool claimed(const std::string& path) const { return done_.count(path) != 0; }
};

}  // namespace

std::optional<Program> load_program(FileId main, const std::string& stdlib_dir, SourceManager& sources,
                                    diag::DiagnosticEngine& diags) {
  std::error_code ec;
  if (stdlib_dir.empty() || !fs::is_directory(stdlib_dir, ec)) {
    diags.report(diag::msg::StdlibDirectoryNotFound(std::nullopt, stdlib_dir));
    return std::nullopt;
  }
  std::vector<fs::path> prelude;
  for (const auto& e : fs::directory_iterator(stdlib_dir, ec)) {
    if (e.path().extension() == ".zbd" && is_file(e.path())) prelude.push_back(e.path());
  }
  std::sort(prelude.begin(), prelude.end());

  Loader loader(stdlib_dir, sources, diags);
  std::string main_path = canonical_path(sources.name(main));
  loader.deferred_ = main_path;
  for (const fs::path& p : prelude) {
    std::string path = canonical_path(p);
    if (loader.claimed(path) || path == main_path) continue;
    LoadResult r = sources.load_file(p.string());
    if (!r.file) {
      diags.report(diag::msg::StdlibFileUnreadable(std::nullopt, p.string(), r.error->reason));

      return std::nullopt;
    }
    loader.name_for_display(*r.file);
    loader.load(*r.file, path, /*from_stdlib=*/true);
  }
  loader.load(main, main_path, /*from_stdlib=*/false);
  return loader.take();
}

}  // namespace zebc::load
