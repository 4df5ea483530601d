// Reading "vocabulary": the language's site and bone names with their
// argument forms (none, hand, hand + phalanx). Each (name, side, phalanx)
// becomes one model site (offset converted to the bone's local frame) or one
// bone-vector entry, keyed by its canonical spelling (language_key).
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/skeleton/load_steps.h"
#include "frontend/source/data_error.h"
#include "frontend/vocabulary/vocabulary.h"

namespace zebc::skeleton::load_steps {
namespace {

using json_reader::Reader;

Side side_of(const std::string& key, const Reader& r) {
  if (key == "l") return Side::Left;
  if (key == "r") return Side::Right;
  r.fail(fmt::format("unknown side `{}` (sides are \"l\" and \"r\")", key));
}

BoneId bone_named(const Model& m, const Reader& r) {
  const std::string name = r.string("bone");
  auto id = find_bone(m, name);
  if (!id) r.fail(fmt::format("unknown bone `{}`", name));
  return *id;
}

// Calls `one(key, reader)` for every (side, phalanx) of one form.
template <class Fn>
void for_each_target(const Reader& form, const std::string& name, const vocabulary::Form& names, Fn one) {
  const std::string& source = form.source();
  auto read_one = [&](const Json& target, const std::string& key) {
    json_reader::require_object(target, source, key, fmt::format("`{}`", key));
    one(key, Reader(target, source, key, fmt::format("`{}`", key)));
  };
  if (names.args == vocabulary::Arguments::None) {
    one(name, form);
    return;
  }
  const Json& sides = form.object("sides");
  if (sides.empty()) form.fail("`sides` is empty");
  const int phalanx_min = names.phalanx_min, phalanx_max = names.phalanx_max;
  for (auto it = sides.begin(); it != sides.end(); ++it) {
    const Side side = side_of(it.key(), form);
    if (names.args == vocabulary::Arguments::Hand) {
      read_one(it.value(), language_key(name, side));
      continue;
    }
    const Json& per = it.value();
    const std::size_t count = static_cast<std::size_t>(phalanx_max - phalanx_min + 1);
    if (!per.is_array() || per.size() != count) {
      form.fail(fmt::format("side `{}` must list {} phalanges ({}..{})", it.key(), count, phalanx_min,
                            phalanx_max));
    }
    for (std::size_t k = 0; k < count; ++k) {
      read_one(per[k], language_key(name, side, phalanx_min + static_cast<int>(k)));
    }
  }
}

// Calls `on_form(name, reader, form)` for every form of every site (or
// bone) of `table`: the names and argument forms are the language's reading
// of them (`names`), the reader is the form's JSON, for its geometry.
template <class Fn>
void for_each_form(const Json& table, const std::string& source, const char* kind,
                   const std::map<std::string, const vocabulary::Entry*>& names, Fn on_form) {
  for (auto it = table.begin(); it != table.end(); ++it) {
    const std::string name = it.key();
    const std::string what = fmt::format("{} `{}`", kind, name);
    const vocabulary::Entry& entry = *names.at(name);
    const Json& forms = it.value().at("forms");
    for (std::size_t i = 0; i < forms.size(); ++i) {
      json_reader::require_object(forms[i], source, name, what + " form");
      on_form(name, Reader(forms[i], source, name, what), entry.forms[i]);
    }
  }
}

// The language's reading of the section, which validates every name's forms.
vocabulary::Vocabulary language_names(const Json& doc, const std::string& source) {
  try {
    return vocabulary::Vocabulary::read(doc);
  } catch (const DataError& e) {
    throw DataError(e.entry(), fmt::format("{}: {}", source, e.what()));
  }
}

std::map<std::string, const vocabulary::Entry*> entries(const vocabulary::Vocabulary& names, bool sites) {
  std::map<std::string, const vocabulary::Entry*> out;
  for (const std::string& n : sites ? names.site_names() : names.bone_names())
    out.emplace(n, sites ? names.site(n) : names.bone(n));
  return out;
}

}  // namespace

void read_vocabulary(const Json& doc, const std::string& source, Model& m) {
  Reader top(doc, source, "", "the skeleton file");
  json_reader::require_object(top.get("vocabulary"), source, "vocabulary", "`vocabulary`");
  const vocabulary::Vocabulary names = language_names(doc, source);

  // Site offsets are written in world axes at rest: the rest frames convert them.
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest);

  const Json& section = doc.at("vocabulary");
  const auto form_of_site = [&](const std::string& name, const Reader& form, const vocabulary::Form& f) {
    for_each_target(form, name, f, [&](const std::string& key, const Reader& r) {
      Site site;
      site.name = key;
      site.bone = bone_named(m, r);
      site.offset = rest.joint_rotation[site.bone].conjugate() * r.vector3("offset");
      const SiteId id{static_cast<std::uint32_t>(m.sites.size())};
      if (!m.site_index.emplace(key, id).second) r.fail("duplicate site");
      m.sites.push_back(std::move(site));
    });
  };
  const auto form_of_bone = [&](const std::string& name, const Reader& form, const vocabulary::Form& f) {
    for_each_target(form, name, f, [&](const std::string& key, const Reader& r) {
      BoneAxes ref;
      ref.bone = bone_named(m, r);
      ref.dir = r.vector3("dir");
      ref.nrm = r.vector3("nrm");
      if (ref.dir.norm() < 1e-9 || ref.nrm.norm() < 1e-9) r.fail("`dir` and `nrm` must not be zero");
      ref.dir.normalize();
      ref.nrm.normalize();
      if (!m.bone_vectors.emplace(key, ref).second) r.fail("duplicate bone vector");
    });
  };
  for_each_form(section.at("sites"), source, "site", entries(names, true), form_of_site);
  for_each_form(section.at("bones"), source, "bone", entries(names, false), form_of_bone);
}

}  // namespace zebc::skeleton::load_steps
