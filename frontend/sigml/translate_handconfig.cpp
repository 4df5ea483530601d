// `handconfig` and `split_handconfig`: the handshape (stdlib/hamnosys.zbd),
// the extended finger direction and the palm orientation of each hand.
#include <fmt/format.h>

#include "frontend/sigml/translator.h"

namespace zebc::sigml {
namespace {

constexpr std::string_view kShapeList =
    "fist, flat, finger2, finger23, finger23spread, finger2345, pinch12, pinch12open, pinchall, cee12, "
    "cee12open, ceeall";

// The attributes of a handconfig. Each `second_NAME` gives, with NAME, a
// value between two (HamNoSys' "between" sign): a handshape between two, a
// direction between two (docs/sigml.md, "Between two values").
constexpr std::string_view kHandAttributes[] = {"handshape", "thumbpos", "mainbend", "bend1",   "bend2",
                                                "bend3",     "bend4",    "bend5",    "ceeopening", "extfidir",
                                                "palmor",    "rel_palmor", "abs_palmor", "specialfingers"};
constexpr std::string_view kNotTranslated[] = {"exempteddigits", "contactpair",
                                               "contactkind",    "thumbenclosed",  "thumbcontact"};

// The names and their `second_` forms (kept alive for the string_views).
template <std::size_t N>
std::vector<std::string_view> with_second(const std::string_view (&names)[N]) {
  static std::vector<std::string> seconds;
  seconds.reserve(N);  // no reallocation: the views below point into it
  std::vector<std::string_view> out(std::begin(names), std::end(names));
  for (auto n : names) seconds.push_back(fmt::format("second_{}", n));
  for (const std::string& s : seconds) out.push_back(s);
  return out;
}

bool is_cee_opening(std::string_view w) { return w == "slack" || w == "tight"; }

// The sum of two unit directions: the one between them.
std::optional<Vec> between(std::optional<Vec> a, std::optional<Vec> b) {
  if (!a || !b) return a ? a : b;
  const Vec sum = a->unit() + b->unit();
  if (sum.zero()) return std::nullopt;
  return sum;
}

}  // namespace

bool Handshape::modified() const {
  if (!thumb.empty() || !main_bend.empty() || !cee_opening.empty() || !special_fingers.empty() || between) return true;
  for (const std::string& b : bend)
    if (!b.empty()) return true;
  return false;
}

// Reads a handconfig's attributes (`prefix` "" or "second_") into a hand's state.
struct HandconfigReader {
  Translator& t;
  pugi::xml_node e;

  static std::string name(std::string_view prefix, std::string_view a) { return fmt::format("{}{}", prefix, a); }
  const char* value(const std::string& a) const { return e.attribute(a.c_str()).value(); }
  bool has(const std::string& a) const { return static_cast<bool>(e.attribute(a.c_str())); }

  // The handshape and its modifiers with `prefix`, over `s`; false when none is there.
  bool shape(Handshape& s, std::string_view prefix) const {
    bool any = false;
    const std::string hs = name(prefix, "handshape");
    if (has(hs)) {
      any = true;
      if (!handshape_definition(value(hs))) t.invalid_value(e, hs, kShapeList);
      else s = Handshape{value(hs), "", "", {}, "", "", nullptr};
    }
    any |= word(s.thumb, name(prefix, "thumbpos"), is_thumb_position, "out, across or opposed");
    any |= word(s.main_bend, name(prefix, "mainbend"), is_finger_bend, "bent, round, hooked, dblbent or dblhooked");
    for (int digit = 2; digit <= 5; ++digit)
      any |= word(s.bend[digit - 2], name(prefix, fmt::format("bend{}", digit)), is_finger_bend,
                  "bent, round, hooked, dblbent or dblhooked");
    if (has(name(prefix, "bend1"))) t.unsupported(e, name(prefix, "bend1"), "attribute `bend1` (the thumb's bend)");
    any |= word(s.cee_opening, name(prefix, "ceeopening"), is_cee_opening, "slack or tight");
    modifiers_that_apply(s, prefix);
    return any;
  }

  // A pinch's or a C's thumb is part of the shape: `thumbpos` does not move
  // it; `ceeopening` is only a C's; `specialfingers` selects other fingers.
  void modifiers_that_apply(Handshape& s, std::string_view prefix) const {
    const auto def = handshape_definition(s.base);
    if (!def) return;
    const bool contact = def->thumb == "pinch" || def->thumb == "pinchall" || def->thumb == "cee";
    if (contact && !s.thumb.empty() && has(name(prefix, "thumbpos"))) {
      t.unsupported(e, name(prefix, "thumbpos"), fmt::format("`thumbpos` of the `{}` handshape (its thumb is part of it)", s.base));
      s.thumb.clear();
    }
    const std::string special = name(prefix, "specialfingers");
    if (has(special)) {
      const std::string_view digits = value(special);
      const bool valid = !digits.empty() && digits.find_first_not_of("2345") == std::string_view::npos;
      if (!valid) t.invalid_value(e, special, "the fingers 2 (index) to 5 (little) that the handshape selects, e.g. `5`");
      else if (contact) t.unsupported(e, special, fmt::format("`specialfingers` of the `{}` handshape", s.base));
      else s.special_fingers = std::string(digits);
    }
    if (def->thumb != "cee" && !s.cee_opening.empty() && has(name(prefix, "ceeopening"))) {
      t.unsupported(e, name(prefix, "ceeopening"), fmt::format("`ceeopening` of the `{}` handshape (not a C)", s.base));
      s.cee_opening.clear();
    }
  }

  bool word(std::string& into, const std::string& a, bool (*valid)(std::string_view), std::string_view expected) const {
    if (!has(a)) return false;
    if (valid(value(a))) into = value(a);
    else t.invalid_value(e, a, expected);
    return true;
  }

  void shapes(Handshape& s) const {
    shape(s, "");
    Handshape second = s;
    second.between.reset();
    if (shape(second, "second_") && !second.base.empty()) s.between = std::make_shared<const Handshape>(second);
  }

  // The palm orientation as written (one or two of the eight directions
  // around the fingers), or nullopt after a diagnostic.
  std::optional<Vec> palm() const {
    std::optional<Vec> p = between(t.direction_attribute(e, "palmor"), t.direction_attribute(e, "second_palmor"));
    if (!p && (has("palmor") || has("second_palmor")) && e.attribute("palmor") && e.attribute("second_palmor"))
      t.invalid_value(e, "second_palmor", "a palm orientation that is not the opposite of `palmor`");
    if (!p) return std::nullopt;
    if (p->x == 0 && p->y == 0) {
      t.contradiction(e, diag::msg::PalmFacesAlongFingers(std::nullopt, value("palmor"))
                             .note(diag::msg::PalmorIsAsIfFingersOut()));

      return std::nullopt;
    }
    if (p->z != 0)
      t.unsupported(e, "palmor", fmt::format("the out or in part of `palmor=\"{}\"` (along the fingers)", value("palmor")));
    return Vec{p->x, p->y, 0};
  }

  void orientation(HandState& s, bool mirror) const {
    auto finger = between(t.direction_attribute(e, "extfidir"), t.direction_attribute(e, "second_extfidir"));
    if (!finger && has("extfidir") && has("second_extfidir"))
      t.invalid_value(e, "second_extfidir", "a direction that is not the opposite of `extfidir`");
    auto p = palm();
    if (mirror) {
      if (finger) finger = finger->mirrored();
      if (p) p = p->mirrored();
    }
    if (finger) s.finger_dir = finger;
    if (p) {
      s.palm_dir = p;
      s.palm_absolute = e.attribute("abs_palmor").as_bool();
    }
  }
};

// Reported once per element, whatever the number of hands it is read for.
void Translator::handconfig(pugi::xml_node e, Posture& into, std::optional<Hand> only) {
  static const std::vector<std::string_view> known = with_second(kHandAttributes);
  static const std::vector<std::string_view> not_translated = with_second(kNotTranslated);
  check_attributes(e, known, not_translated);
  HandState read = {};
  const HandconfigReader reader{*this, e};
  for (Hand h : hands_of(symmetry, only)) {
    HandState& state = into.hand(h);
    if (h == hands_of(symmetry, only).front()) {
      reader.shapes(state.shape);
      reader.orientation(state, false);
      read = state;
    } else {
      // The other hand of a symmetric sign: the same, mirrored under lr_symm.
      state.shape = read.shape;
      if (read.finger_dir && (e.attribute("extfidir") || e.attribute("second_extfidir")))
        state.finger_dir = symmetry.mirrored ? read.finger_dir->mirrored() : *read.finger_dir;
      if (read.palm_dir && (e.attribute("palmor") || e.attribute("second_palmor"))) {
        state.palm_dir = symmetry.mirrored ? read.palm_dir->mirrored() : *read.palm_dir;
        state.palm_absolute = read.palm_absolute;
      }
    }
    into.active[static_cast<int>(h)] = true;
  }
}

void Translator::split_handconfig(pugi::xml_node e, Posture& into) {
  check_attributes(e, {});
  int k = 0;
  for (pugi::xml_node c : e.children()) {
    if (c.type() != pugi::node_element) continue;
    if (std::string_view(c.name()) != "handconfig" || k > 1) {
      unknown_element(c, "`split_handconfig` (two `handconfig`, one a hand)");
      continue;
    }
    handconfig(c, into, k == 0 ? Hand::Strong : Hand::Weak);
    ++k;
  }
}

}  // namespace zebc::sigml
