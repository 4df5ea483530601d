// A HamNoSys handshape as calls of stdlib/hamnosys.zbd: the base shape's macro
// when it is unmodified, else one state macro per finger and one for the thumb.
#include <fmt/format.h>

#include "frontend/sigml/sign_model.h"
#include "frontend/sigml/tables.h"

namespace zebc::sigml {
namespace {

constexpr const char* kFinger[] = {"I", "M", "R", "L"};

// The thumb of a pinch or a C is part of the shape: `thumbpos` does not move it.
bool thumb_in_contact(std::string_view thumb) { return thumb == "pinch" || thumb == "pinchall" || thumb == "cee"; }

std::string cee_gap(std::string_view opening) {
  return opening == "slack" ? "0.9" : opening == "tight" ? "0.35" : "0.6";
}

std::string thumb_call(const Handshape& s, std::string_view base_thumb) {
  std::string_view thumb = base_thumb;
  if (!s.thumb.empty() && !thumb_in_contact(base_thumb)) thumb = s.thumb;
  if (thumb == "cee") return fmt::format("#HN_T_cee($h, {})", cee_gap(s.cee_opening));
  return fmt::format("#HN_T_{}($h)", thumb);
}

// A finger's state: its own bend, else the main bend when the base shape
// selects it (extends it; on a pinch or a C, the fingers on the thumb),
// else the base's state.
std::string_view finger_state(const Handshape& s, std::string_view base_state, int finger, bool contact) {
  if (!s.bend[finger].empty()) return s.bend[finger];
  const bool selected = contact ? base_state == "round" : base_state == "straight" || base_state == "spread";
  if (selected && !s.main_bend.empty()) return s.main_bend;
  return base_state;
}

// `specialfingers`: the base's selected states given, in order, to the digits
// named (finger2 with `5`: the little finger out, the index closed).
std::array<std::string_view, 4> selected_by(const std::string& digits, const HandshapeDefinition& def) {
  std::vector<std::string_view> selected;
  for (std::string_view st : def.fingers)
    if (st != "closed") selected.push_back(st);
  std::array<std::string_view, 4> out = {"closed", "closed", "closed", "closed"};
  for (std::size_t k = 0; k < digits.size(); ++k)
    out[digits[k] - '2'] = selected.empty() ? "straight" : selected[std::min(k, selected.size() - 1)];
  return out;
}

// A finger halfway between two states: between extended and folded it is
// rounded; otherwise the first shape's state is kept.
std::string_view halfway(std::string_view a, std::string_view b) {
  const bool a_out = a == "straight" || a == "spread", b_out = b == "straight" || b == "spread";
  if ((a_out && b == "closed") || (b_out && a == "closed")) return "round";
  return a;
}

std::array<std::string_view, 4> finger_states(const Handshape& s, const HandshapeDefinition& def) {
  const std::array<std::string_view, 4> base = s.special_fingers.empty() ? def.fingers : selected_by(s.special_fingers, def);
  std::array<std::string_view, 4> states;
  for (int f = 0; f < 4; ++f) states[f] = finger_state(s, base[f], f, thumb_in_contact(def.thumb));
  return states;
}

}  // namespace

std::array<std::string, 4> finger_states_of(const Handshape& s) {
  std::array<std::string, 4> out;
  const auto def = handshape_definition(s.base);
  if (!def) return out;
  const auto states = finger_states(s, *def);
  for (int f = 0; f < 4; ++f) out[f] = std::string(states[f]);
  return out;
}

std::vector<std::string> handshape_calls(const Handshape& s) {
  const auto def = handshape_definition(s.base);
  if (!def) return {};
  Handshape plain = s;
  if (plain.thumb == def->thumb) plain.thumb.clear();  // the base's own thumb, said again
  if (!plain.modified()) return {fmt::format("#HN_{}($h)", s.base)};
  std::array<std::string_view, 4> states = finger_states(s, *def);
  if (s.between)
    if (const auto other = handshape_definition(s.between->base)) {
      const auto second = finger_states(*s.between, *other);
      for (int f = 0; f < 4; ++f) states[f] = halfway(states[f], second[f]);
    }
  std::vector<std::string> calls;
  for (int f = 0; f < 4; ++f) calls.push_back(fmt::format("#HN_{}_{}($h)", kFinger[f], states[f]));
  calls.push_back(thumb_call(s, def->thumb));
  return calls;
}

std::string handshape_comment(const Handshape& s) {
  std::string out = fmt::format("handshape {}", s.base);
  if (!s.thumb.empty()) out += fmt::format(", thumb {}", s.thumb);
  if (!s.main_bend.empty()) out += fmt::format(", {}", s.main_bend);
  for (int f = 0; f < 4; ++f)
    if (!s.bend[f].empty()) out += fmt::format(", finger {} {}", f + 2, s.bend[f]);
  if (!s.cee_opening.empty()) out += fmt::format(", opening {}", s.cee_opening);
  if (!s.special_fingers.empty()) out += fmt::format(", fingers {} selected", s.special_fingers);
  if (s.between) out += fmt::format("; between it and {}", handshape_comment(*s.between));
  return out;
}

}  // namespace zebc::sigml
