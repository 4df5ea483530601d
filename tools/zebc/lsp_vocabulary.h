// The body's vocabulary as hovers and completions describe it: each site
// and bone of the language with its summary and, per argument form, how it
// is written (`@PA(h)`, `@I_KN(h, 1..3)`) and the skeleton bone it is on,
// per side (docs/skeleton.md, "The vocabulary"). The names, summaries and
// forms are the language's reading of stdlib/skeleton.json
// (frontend/vocabulary, its one reader), the bones those of the loaded
// skeleton model. Built once when the server starts, then only read.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "backend/skeleton/model.h"

namespace zebc::lsp {

struct VocabularyEntry {
  std::string name, summary;
  // Per form, e.g. "`@PA(h)`: on `wrist_l` (l), `wrist_r` (r)".
  std::vector<std::string> forms;
};

class BodyVocabulary {
 public:
  // Empty, after logging why, when the vocabulary cannot be read.
  static BodyVocabulary build(const std::string& stdlib_dir, const skeleton::Model& model);

  const VocabularyEntry* site(const std::string& name) const;
  const VocabularyEntry* bone(const std::string& name) const;
  const std::map<std::string, VocabularyEntry>& sites() const { return sites_; }
  const std::map<std::string, VocabularyEntry>& bones() const { return bones_; }

 private:
  std::map<std::string, VocabularyEntry> sites_, bones_;
};

}  // namespace zebc::lsp
