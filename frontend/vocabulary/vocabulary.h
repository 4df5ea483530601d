// The language's vocabulary of body sites and bones, read from the
// `vocabulary` part of stdlib/skeleton.json: the one list of these names
// (docs/language.md sections 5 and 6). Only the names and their argument forms are
// read here; the geometry is the backend's (the frontend never links it).
//
//   "vocabulary": {
//     "sides": ["l", "r"],
//     "sites": { "PA": { "forms": [ {"args": "hand", ...} ] }, ... },
//     "bones": { "index": { "forms": [ {"args": "hand_phalanx",
//                                       "phalanx": {"min": 1, "max": 3}, ...} ] } }
//   }
//
// A name may have several forms: `@AB` (none) and `@AB(h)` (hand). This is
// the one reader of the section's names and forms: the skeleton loader
// (backend/skeleton/load_vocabulary.cpp) reads each form's geometry beside
// the forms read here.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "frontend/source/data_error.h"

namespace zebc::vocabulary {

enum class Arguments { None, Hand, HandPhalanx };

struct Form {
  Arguments args = Arguments::None;  // at most one form of each kind per name
  int phalanx_min = 0;  // HandPhalanx only
  int phalanx_max = 0;
};

struct Entry {
  std::string name;
  std::string summary;
  std::vector<Form> forms;
  // The form taking `count` arguments (0, 1 or 2), if any.
  const Form* form_with(std::size_t count) const;
};

class Vocabulary {
 public:
  // Reads the vocabulary of a skeleton file. A file that cannot be read or
  // holds no valid vocabulary throws DataError: its entry is the site or bone
  // at fault ("" for the whole section), its message says what is wrong.
  static Vocabulary load(const std::string& skeleton_json_path);
  // The same from the JSON text (tests).
  static Vocabulary parse(const std::string& json_text);
  // The same from the parsed skeleton document.
  static Vocabulary read(const nlohmann::json& document);

  const Entry* site(const std::string& name) const;
  const Entry* bone(const std::string& name) const;
  std::vector<std::string> site_names() const;  // sorted
  std::vector<std::string> bone_names() const;  // sorted

 private:
  std::map<std::string, Entry> sites_;
  std::map<std::string, Entry> bones_;
};

// "none" / "hand" / "hand_phalanx": how a form is written, for messages:
// `@PA(h)`, `@I_KN(h, n)`.
std::string usage(const std::string& sigil_name, const Form& form);

}  // namespace zebc::vocabulary
