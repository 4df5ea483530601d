// Reading the vocabulary part of stdlib/skeleton.json with nlohmann-json.
#include "frontend/vocabulary/vocabulary.h"

#include <fstream>
#include <mutex>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace zebc::vocabulary {
namespace {

using nlohmann::json;

// A hand_phalanx form's range of phalanges: {"min": 1, "max": 3}.
bool read_phalanx(const json& form, Form& out, std::string& error) {
  const json* p = form.contains("phalanx") ? &form["phalanx"] : nullptr;
  if (p == nullptr || !p->is_object() || !p->contains("min") || !p->contains("max") || !(*p)["min"].is_number_integer() ||
      !(*p)["max"].is_number_integer()) {
    error = "a hand_phalanx form needs \"phalanx\": {\"min\", \"max\"}";
    return false;
  }
  out.phalanx_min = (*p)["min"].get<int>();
  out.phalanx_max = (*p)["max"].get<int>();
  if (out.phalanx_min >= 1 && out.phalanx_min <= out.phalanx_max) return true;
  error = "a hand_phalanx form's phalanx needs 1 <= min <= max";
  return false;
}

bool read_form(const json& f, Form& out, std::string& error) {
  const std::string args = f.is_object() && f.contains("args") && f["args"].is_string() ? f["args"].get<std::string>() : "";
  if (args == "none") out.args = Arguments::None;
  else if (args == "hand") out.args = Arguments::Hand;
  else if (args == "hand_phalanx") out.args = Arguments::HandPhalanx;
  else {
    error = fmt::format("field `args` must be \"none\", \"hand\" or \"hand_phalanx\", not \"{}\"", args);
    return false;
  }
  return out.args != Arguments::HandPhalanx || read_phalanx(f, out, error);
}

bool read_forms(const json& entry, Entry& out, std::string& error) {
  if (!entry.is_object() || !entry.contains("forms") || !entry["forms"].is_array()) {
    error = "has no \"forms\" array";
    return false;
  }
  if (entry.contains("summary") && entry["summary"].is_string()) out.summary = entry["summary"].get<std::string>();
  for (const json& f : entry["forms"]) {
    Form form;
    if (!read_form(f, form, error)) return false;
    for (const Form& seen : out.forms) {
      if (seen.args != form.args) continue;
      error = "two forms with the same arguments";
      return false;
    }
    out.forms.push_back(form);
  }
  return true;
}

void read_table(const json& vocab, const char* key, const char* what, std::map<std::string, Entry>& out) {
  if (!vocab.contains(key) || !vocab[key].is_object())
    throw DataError("", fmt::format("the vocabulary has no \"{}\" object", key));
  for (auto it = vocab[key].begin(); it != vocab[key].end(); ++it) {
    Entry e;
    e.name = it.key();
    std::string why;
    if (!read_forms(it.value(), e, why)) throw DataError(e.name, fmt::format("{} `{}`: {}", what, e.name, why));
    out.emplace(e.name, std::move(e));
  }
}

std::vector<std::string> keys(const std::map<std::string, Entry>& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

}  // namespace

const Form* Entry::form_with(std::size_t count) const {
  for (const Form& f : forms) {
    std::size_t n = f.args == Arguments::None ? 0 : f.args == Arguments::Hand ? 1 : 2;
    if (n == count) return &f;
  }
  return nullptr;
}

Vocabulary Vocabulary::parse(const std::string& json_text) {
  const json doc = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw DataError("", "not valid JSON");
  return read(doc);
}

Vocabulary Vocabulary::read(const json& doc) {
  if (!doc.is_object() || !doc.contains("vocabulary") || !doc["vocabulary"].is_object())
    throw DataError("", "no \"vocabulary\" object");
  Vocabulary v;
  const json& vocab = doc["vocabulary"];
  read_table(vocab, "sites", "site", v.sites_);
  read_table(vocab, "bones", "bone", v.bones_);
  return v;
}

// The last vocabulary read, with the text it was read from: `zebc check`
// lowers every file of a lexicon with the same skeleton, and parsing its
// JSON was an eighth of lowering a small file. Compared by content, so an
// edited skeleton (`zebc view --watch`) is read again.
struct LoadedVocabulary {
  std::mutex mutex;
  std::string path, text;
  std::optional<Vocabulary> vocabulary;
};

Vocabulary Vocabulary::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError("", fmt::format("cannot read `{}`", path));
  std::ostringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  static LoadedVocabulary last;
  std::lock_guard<std::mutex> lock(last.mutex);
  if (last.vocabulary && last.path == path && last.text == text) return *last.vocabulary;
  std::optional<Vocabulary> v;
  try {
    v = parse(text);
  } catch (const DataError& e) {
    throw DataError(e.entry(), fmt::format("`{}`: {}", path, e.what()));
  }
  last.path = path;
  last.text = std::move(text);
  last.vocabulary = v;
  return *v;
}

const Entry* Vocabulary::site(const std::string& name) const {
  auto it = sites_.find(name);
  return it == sites_.end() ? nullptr : &it->second;
}
const Entry* Vocabulary::bone(const std::string& name) const {
  auto it = bones_.find(name);
  return it == bones_.end() ? nullptr : &it->second;
}
std::vector<std::string> Vocabulary::site_names() const { return keys(sites_); }
std::vector<std::string> Vocabulary::bone_names() const { return keys(bones_); }

std::string usage(const std::string& sigil_name, const Form& form) {
  switch (form.args) {
    case Arguments::None: return sigil_name;
    case Arguments::Hand: return sigil_name + "(h)";
    case Arguments::HandPhalanx: return fmt::format("{}(h, {}..{})", sigil_name, form.phalanx_min, form.phalanx_max);
  }
  return sigil_name;
}

}  // namespace zebc::vocabulary
