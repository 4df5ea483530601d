// The open documents: each one's text as the editor has it (unsaved
// changes included), kept in step with didOpen / didChange (incremental:
// ranges in UTF-16 positions) / didClose, and what the last analyses found
// in it. The request thread and the background solver both use the store,
// so every access goes through its mutex and readers get copies.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tools/zebc/lsp_protocol.h"

namespace zebc::lsp {

// A fix-it of a published diagnostic, as a code action offers it.
struct QuickFix {
  std::string title;
  json diagnostic;  // the LSP diagnostic it fixes
  json edit;        // a TextEdit of the document
};

// One solved key posture, for inlay hints and hovers.
struct SolvedKeyPosture {
  std::string sign;
  std::uint32_t index = 0;       // 1-based in its sign
  std::uint32_t begin = 0;       // the key posture's range in the document
  std::uint32_t end = 0;
  double ik_score = 0, comfort = 0;
  bool accepted = false;
};

struct Document {
  std::string uri, path, text;
  std::int64_t version = 0;
  std::uint64_t generation = 0;  // the store's count of changes: newer text, larger number
  std::vector<QuickFix> fixes;   // of the last published diagnostics
  // `sign/dep` -> the dependency's type, from the last lowering (signs
  // lowered without error only).
  std::map<std::string, std::string> dep_types;
  std::vector<SolvedKeyPosture> solved;  // of this generation's text, once solved
};

class DocumentStore {
 public:
  // The document's generation.
  std::uint64_t open(const std::string& uri, std::string text, std::int64_t version);
  // Applies `changes` (didChange's contentChanges) in order; the new
  // generation, or nullopt (the document unchanged, `error` set) when the
  // document is not open or a change is malformed.
  std::optional<std::uint64_t> change(const std::string& uri, std::int64_t version, const json& changes,
                                      std::string& error);
  bool close(const std::string& uri);
  std::optional<Document> snapshot(const std::string& uri) const;
  // Runs `f` on the document under the lock if its text is still that of
  // `generation` (so what `f` records matches the text); false otherwise.
  bool update_if_current(const std::string& uri, std::uint64_t generation, const std::function<void(Document&)>& f);
  std::vector<std::string> uris() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Document> documents_;
  std::uint64_t generations_ = 0;
};

// Applies one content change (`{"range", "text"}` or `{"text"}`) to `text`;
// false when it is malformed.
bool apply_change(std::string& text, const json& change);

}  // namespace zebc::lsp
