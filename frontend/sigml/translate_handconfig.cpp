// `handconfig` and `split_handconfig`: the handshape (stdlib/hamnosys.zbd),
// the extended finger direction and the palm orientation of each hand.
#include <fmt/format.h>

#include "frontend/sigml/translator.h"

namespace zebc::sigml {
namespace {

constexpr std::string_view kShapeList =
    "fist, flat, finger2, finger23, finger23spread, finger2345, pinch12, pinch12open, pinchall, cee12, "
    "cee12open, ceeall";

// The attributes of a handconfig that describe one hand, without the
// `second_` prefix.
constexpr std::string_view kHandAttributes[] = {"handshape", "thumbpos", "mainbend", "bend1",   "bend2",
                                                "bend3",     "bend4",    "bend5",    "ceeopening", "extfidir",
                                                "palmor"};
constexpr std::string_view kNotTranslated[] = {"specialfingers", "exempteddigits", "contactpair", "contactkind",
                                               "thumbenclosed",  "thumbcontact",   "abs_palmor",  "rel_palmor"};

// The attribute `name` for the hand, read from `second_name` on the weak
// hand when the element has it (and `weak_second`).
std::string attribute_name(pugi::xml_node e, std::string_view name, bool weak_second) {
  const std::string second = fmt::format("second_{}", name);
  if (weak_second && e.attribute(second.c_str())) return second;
  return std::string(name);
}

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

}  // namespace

bool Handshape::modified() const {
  if (!thumb.empty() || !main_bend.empty() || !cee_opening.empty()) return true;
  for (const std::string& b : bend)
    if (!b.empty()) return true;
  return false;
}

// Reads one hand's attributes (`second_` ones on the weak hand) into `state`.
struct HandconfigReader {
  Translator& t;
  pugi::xml_node e;
  bool weak_second;
  bool mirror;

  std::string name(std::string_view a) const { return attribute_name(e, a, weak_second); }
  const char* value(std::string_view a) const { return e.attribute(name(a).c_str()).value(); }
  bool has(std::string_view a) const { return static_cast<bool>(e.attribute(name(a).c_str())); }

  void shape(Handshape& s) const {
    if (has("handshape")) {
      if (!handshape_definition(value("handshape"))) t.invalid_value(e, name("handshape"), kShapeList);
      else s = Handshape{value("handshape"), "", "", {}, ""};
    }
    word(s.thumb, "thumbpos", is_thumb_position, "out, across or opposed");
    word(s.main_bend, "mainbend", is_finger_bend, "bent, round, hooked, dblbent or dblhooked");
    for (int digit = 2; digit <= 5; ++digit)
      word(s.bend[digit - 2], fmt::format("bend{}", digit), is_finger_bend, "bent, round, hooked, dblbent or dblhooked");
    if (has("bend1")) t.unsupported(e, name("bend1"), "attribute `bend1` (the thumb's bend)");
    word(s.cee_opening, "ceeopening", [](std::string_view w) { return w == "slack" || w == "tight"; }, "slack or tight");
  }

  void word(std::string& into, std::string_view a, bool (*valid)(std::string_view), std::string_view expected) const {
    if (!has(a)) return;
    if (valid(value(a))) into = value(a);
    else t.invalid_value(e, name(a), expected);
  }

  void orientation(HandState& s) const {
    auto finger = t.direction_attribute(e, name("extfidir").c_str());
    auto palm = t.direction_attribute(e, name("palmor").c_str());
    if (mirror) {
      if (finger) finger = finger->mirrored();
      if (palm) palm = palm->mirrored();
    }
    if (finger) s.finger_dir = finger;
    if (palm && palm->x == 0 && palm->y == 0) {
      t.contradiction(e, "the palm cannot face along the extended fingers (`palmor` out or in)",
                      "HamNoSys gives the palm orientation as if the fingers pointed out: it faces up, down, "
                      "left, right or between them (u, d, l, r, ul, ur, dl, dr)");
      palm.reset();
    }
    if (palm) {
      s.palm_dir = palm;
      s.palm_absolute = false;
    }
  }
};

void Translator::handconfig(pugi::xml_node e, Posture& into, std::optional<Hand> only) {
  static const std::vector<std::string_view> known = with_second(kHandAttributes);
  static const std::vector<std::string_view> not_translated = with_second(kNotTranslated);
  check_attributes(e, known, not_translated);
  std::vector<Hand> hands = hands_of(symmetry, only, e);
  // A weak hand already in the sign shares what has no `second_` form.
  if (!only && hands.size() == 1 && into.is_active(Hand::Weak)) hands.push_back(Hand::Weak);
  for (Hand h : hands) {
    const bool weak = h == Hand::Weak;
    const bool mirror = weak && symmetry.mirrored && !only;
    HandconfigReader reader{*this, e, weak, mirror};
    HandState& state = into.hand(h);
    reader.shape(state.shape);
    reader.orientation(state);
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
