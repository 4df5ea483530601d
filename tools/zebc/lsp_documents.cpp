#include "tools/zebc/lsp_documents.h"

#include <algorithm>
#include <utility>

#include "tools/zebc/lsp_positions.h"
#include "tools/zebc/lsp_uri.h"

namespace zebc::lsp {

bool apply_change(std::string& text, const json& change) {
  if (!change.is_object() || !change.contains("text") || !change["text"].is_string()) return false;
  const std::string& replacement = change["text"].get_ref<const std::string&>();
  const auto range = change.find("range");
  if (range == change.end()) {
    text = replacement;
    return true;
  }
  if (!range->is_object() || !range->contains("start") || !range->contains("end")) return false;
  const auto start = position_from_json((*range)["start"]), end = position_from_json((*range)["end"]);
  if (!start || !end) return false;
  const LineIndex index(text);
  std::uint32_t from = index.offset(*start), to = index.offset(*end);
  if (to < from) std::swap(from, to);
  text.replace(from, to - from, replacement);
  return true;
}

std::uint64_t DocumentStore::open(const std::string& uri, std::string text, std::int64_t version) {
  std::lock_guard<std::mutex> lock(mutex_);
  Document doc;
  doc.uri = uri;
  doc.path = path_from_uri(uri);
  doc.text = std::move(text);
  doc.version = version;
  doc.generation = ++generations_;
  documents_.insert_or_assign(uri, std::move(doc));
  return generations_;
}

std::optional<std::uint64_t> DocumentStore::change(const std::string& uri, std::int64_t version, const json& changes,
                                                   std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = documents_.find(uri);
  if (it == documents_.end()) {
    error = "a change to a document that is not open";
    return std::nullopt;
  }
  if (!changes.is_array()) {
    error = "`contentChanges` must be an array";
    return std::nullopt;
  }
  std::string text = it->second.text;
  for (const json& c : changes) {
    if (!apply_change(text, c)) {
      error = "a malformed content change (the document is left as it was)";
      return std::nullopt;
    }
  }
  Document& doc = it->second;
  doc.text = std::move(text);
  doc.version = version;
  doc.generation = ++generations_;
  doc.fixes.clear();
  doc.solved.clear();
  return doc.generation;
}

bool DocumentStore::close(const std::string& uri) {
  std::lock_guard<std::mutex> lock(mutex_);
  return documents_.erase(uri) > 0;
}

std::optional<Document> DocumentStore::snapshot(const std::string& uri) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = documents_.find(uri);
  if (it == documents_.end()) return std::nullopt;
  return it->second;
}

bool DocumentStore::update_if_current(const std::string& uri, std::uint64_t generation,
                                      const std::function<void(Document&)>& f) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = documents_.find(uri);
  if (it == documents_.end() || it->second.generation != generation) return false;
  f(it->second);
  return true;
}

std::vector<std::string> DocumentStore::uris() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [uri, doc] : documents_) out.push_back(uri);
  return out;
}

}  // namespace zebc::lsp
