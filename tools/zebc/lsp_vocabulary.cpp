#include "tools/zebc/lsp_vocabulary.h"

#include <fmt/format.h>

#include "frontend/vocabulary/vocabulary.h"
#include "tools/zebc/lsp_log.h"

namespace zebc::lsp {
namespace {

// The model's bone for the language key of a site or a bone vector.
using BoneOf = std::optional<skeleton::BoneId> (*)(const skeleton::Model&, std::string_view);

std::optional<skeleton::BoneId> site_bone(const skeleton::Model& m, std::string_view key) {
  const auto id = skeleton::find_site(m, key);
  return id ? std::optional(m.site(*id).bone) : std::nullopt;
}

std::optional<skeleton::BoneId> vector_bone(const skeleton::Model& m, std::string_view key) {
  const auto axes = skeleton::find_bone_vector(m, key);
  return axes ? std::optional(axes->bone) : std::nullopt;
}

std::string bone_text(const skeleton::Model& m, BoneOf bone_of, const std::string& key) {
  const auto bone = bone_of(m, key);
  return bone ? fmt::format("`{}`", m.bone_name[*bone]) : "?";
}

// "`@I_KN(h, 1..3)`: on `index_1_l` `index_2_l` `index_3_l` (l), ... (r)".
std::string describe(const skeleton::Model& m, BoneOf bone_of, const std::string& sigil, const std::string& name,
                     const vocabulary::Form& form) {
  const std::string usage = vocabulary::usage(sigil + name, form);
  if (form.args == vocabulary::Arguments::None)
    return fmt::format("`{}`: on {}", usage, bone_text(m, bone_of, skeleton::language_key(name)));
  std::vector<std::string> sides;
  for (const skeleton::Side side : {skeleton::Side::Left, skeleton::Side::Right}) {
    std::vector<std::string> bones;
    if (form.args == vocabulary::Arguments::Hand) bones.push_back(bone_text(m, bone_of, skeleton::language_key(name, side)));
    for (int n = form.phalanx_min; form.args == vocabulary::Arguments::HandPhalanx && n <= form.phalanx_max; ++n)
      bones.push_back(bone_text(m, bone_of, skeleton::language_key(name, side, n)));
    sides.push_back(fmt::format("{} ({})", fmt::join(bones, " "), ir::side_letter(side)));
  }
  return fmt::format("`{}`: on {}", usage, fmt::join(sides, ", "));
}

// The entries of `names`, each looked up by `find` (a site or a bone).
template <class Find>
std::map<std::string, VocabularyEntry> table(const skeleton::Model& m, BoneOf bone_of, const std::string& sigil,
                                             const std::vector<std::string>& names, Find find) {
  std::map<std::string, VocabularyEntry> out;
  for (const std::string& name : names) {
    const vocabulary::Entry& entry = *find(name);
    VocabularyEntry e{name, entry.summary, {}};
    for (const vocabulary::Form& form : entry.forms) e.forms.push_back(describe(m, bone_of, sigil, name, form));
    out.emplace(name, std::move(e));
  }
  return out;
}

}  // namespace

BodyVocabulary BodyVocabulary::build(const std::string& stdlib_dir, const skeleton::Model& model) {
  BodyVocabulary v;
  std::optional<vocabulary::Vocabulary> vocab;
  try {
    vocab = vocabulary::Vocabulary::load(stdlib_dir + "/skeleton.json");
  } catch (const DataError& e) {
    log(fmt::format("no site or bone hovers or completions: {}", e.what()));
    return v;
  }
  v.sites_ = table(model, site_bone, "@", vocab->site_names(), [&](const std::string& n) { return vocab->site(n); });
  v.bones_ = table(model, vector_bone, "", vocab->bone_names(), [&](const std::string& n) { return vocab->bone(n); });
  return v;
}

const VocabularyEntry* BodyVocabulary::site(const std::string& name) const {
  const auto it = sites_.find(name);
  return it == sites_.end() ? nullptr : &it->second;
}

const VocabularyEntry* BodyVocabulary::bone(const std::string& name) const {
  const auto it = bones_.find(name);
  return it == bones_.end() ? nullptr : &it->second;
}

}  // namespace zebc::lsp
