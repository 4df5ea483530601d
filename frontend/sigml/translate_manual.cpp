// A sign's manual part: its postures (hand configurations and locations)
// and its motions, in the order SiGML gives them, as a timeline.
#include <algorithm>

#include <fmt/format.h>

#include "frontend/sigml/translator.h"

namespace zebc::sigml {
namespace {

constexpr double kFirstHold = 4, kLastHold = 4;

bool named(pugi::xml_node e, std::string_view name) { return name == e.name(); }

constexpr std::string_view kNonManual[] = {
    "mouthing_tier", "mouth_picture", "mouth_gesture", "mouthing_par", "facialexpr_tier", "facial_expr_par",
    "eye_brows",     "eye_lids",      "eye_gaze",      "eyegaze_tier", "body_tier",       "body_movement",
    "head_tier",     "head_movement", "head_par",      "shoulder_tier", "shoulder_movement", "extra_tier",
    "extra_movement", "nose"};

bool non_manual_element(std::string_view name) {
  return std::find(std::begin(kNonManual), std::end(kNonManual), name) != std::end(kNonManual);
}

// The tier a non-manual element belongs to: its nearest `*_tier` ancestor
// (or itself).
std::string tier_of(pugi::xml_node e) {
  for (pugi::xml_node t = e; t; t = t.parent()) {
    const std::string_view name = t.name();
    if (name.ends_with("_tier")) return std::string(name);
  }
  return e.name();
}

}  // namespace

// Non-manual features: kept with the sign (its header comment and the
// outputs' `imported` object), reported once (a note).
void Translator::nonmanual(pugi::xml_node n) {
  std::vector<NonManualFeature> features;
  for (const pugi::xpath_node& found : n.select_nodes(".//*")) {
    const pugi::xml_node e = found.node();
    if (!non_manual_element(e.name())) {
      unknown_element(e, "`sign_nonmanual`");
      continue;
    }
    NonManualFeature f{tier_of(e), e.name(), {}};
    for (pugi::xml_attribute a : e.attributes()) f.attributes.emplace_back(a.name(), a.value());
    if (!f.attributes.empty()) features.push_back(std::move(f));
  }
  if (features.empty()) return;
  sign_->non_manual = std::move(features);
  diags_.report(diag::msg::NonManualKeptAsComment(element_range(n), sign_->gloss));
}

std::vector<std::string> Translator::header(const ImportedSign& sign) const {
  std::vector<std::string> lines = {
      fmt::format("[{}] imported from {} by `zebc import-sigml`", sign.gloss, sources_.display_name(file_)),
      "(gestural SiGML, HamNoSys 4; docs/sigml.md says how each element is read)."};
  if (!sign.non_manual.empty()) {
    std::vector<std::string> features;
    for (const NonManualFeature& f : sign.non_manual) {
      std::string text = f.feature;
      for (const auto& [name, value] : f.attributes) text += fmt::format(" {}={}", name, value);
      features.push_back(std::move(text));
    }
    lines.push_back(fmt::format("Non-manual, not animated: {}.", fmt::join(features, "; ")));
  }
  if (!sign.missing.empty()) lines.push_back(fmt::format("Not translated: {}.", fmt::join(sign.missing, "; ")));
  return lines;
}

bool Translator::is_posture_item(pugi::xml_node e) const {
  for (std::string_view n : {"handconfig", "split_handconfig", "location_bodyarm", "location_hand",
                             "handconstellation", "split_location"})
    if (named(e, n)) return true;
  return false;
}

// `only`: the one hand a split motion's target is for. Each statement the
// element changes is marked as its (HandState::origin).
void Translator::posture_item(pugi::xml_node e, std::optional<Hand> only) {
  const Posture before = current;
  read_posture_item(e, only);
  for (Hand h : {Hand::Strong, Hand::Weak}) {
    const auto was = hand_statements(before.hand(h), h);
    const auto now = hand_statements(current.hand(h), h);
    for (std::size_t f = 0; f < kFieldCount; ++f)
      if (was[f] != now[f]) current.hand(h).origin[f] = element_range(e);
  }
}

void Translator::read_posture_item(pugi::xml_node e, std::optional<Hand> only) {
  const std::string_view n = e.name();
  if (n == "handconfig") handconfig(e, current, only);
  else if (n == "split_handconfig") split_handconfig(e, current);
  else if (n == "location_bodyarm") location_bodyarm(e, current, only);
  else if (n == "location_hand") location_hand(e, current, only.value_or(Hand::Strong));
  else if (n == "handconstellation") handconstellation(e, current);
  else if (n == "split_location") split_location(e, current);
}

// The first key posture: every hand in use placed (in the signing space when
// the SiGML gives no location).
// Its diagnostics go to its first hand configuration or location, or to
// `fallback` (the first motion) when there is none.
void Translator::start(SourceRange fallback) {
  if (started_) return;
  for (Hand h : {Hand::Strong, Hand::Weak})
    if (current.is_active(h)) place_default(current, h);
  draft.steps.push_back(Step{{}, current, kFirstHold, "the initial posture", first_item_.valid() ? first_item_ : fallback});
  started_ = true;
}

void Translator::motion_item(pugi::xml_node e) {
  start(element_range(e));
  for (Step& s : motion(e, current)) {
    current = s.posture;
    draft.steps.push_back(std::move(s));
  }
}

void Translator::manual(pugi::xml_node m) {
  check_attributes(m, {"both_hands", "lr_symm", "outofphase"}, {"nondominant", "oi_symm", "ud_symm", "holdover"});
  const std::size_t first_step = draft.steps.size();
  const Symmetry saved = symmetry;
  symmetry.both_hands = m.attribute("both_hands").as_bool() || m.attribute("lr_symm").as_bool();
  symmetry.mirrored = m.attribute("lr_symm").as_bool();
  if (symmetry.both_hands) current.active = {true, true};
  for (pugi::xml_node c : m.children()) {
    if (c.type() != pugi::node_element) continue;
    if (named(c, "sign_manual")) {
      manual(c);
    } else if (is_posture_item(c)) {
      if (!started_) {
        if (!first_item_.valid()) first_item_ = element_range(c);
        posture_item(c);
        continue;
      }
      posture_item(c);
      draft.steps.push_back(Step{{}, current, 0, fmt::format("`{}`", c.name()), element_range(c)});
    } else {
      motion_item(c);
    }
  }
  if (m.attribute("outofphase").as_bool() && symmetry.both_hands) out_of_phase(first_step);
  symmetry = saved;
}

// `outofphase`: the hands alternate. The weak hand reaches each key posture
// one step after the strong one (its first motion starts as the strong
// hand's second does), an approximation of moving half a cycle apart.
void Translator::out_of_phase(std::size_t first_step) {
  const std::size_t from = std::max<std::size_t>(first_step, 1);
  if (from >= draft.steps.size()) return;
  // The weak hand's last key posture, reached one step late.
  Step last = draft.steps.back();
  last.posture.hands[0] = draft.steps.back().posture.hands[0];
  last.transition.arc[0].reset();
  last.comment = "outofphase: the weak hand's last";
  for (std::size_t i = draft.steps.size(); i-- > from + 1;) {
    draft.steps[i].posture.hands[1] = draft.steps[i - 1].posture.hands[1];
    draft.steps[i].transition.arc[1] = draft.steps[i - 1].transition.arc[1];
  }
  draft.steps[from].posture.hands[1] = draft.steps[from - 1].posture.hands[1];
  draft.steps[from].transition.arc[1].reset();
  draft.steps.push_back(std::move(last));
  current = draft.steps.back().posture;
}

ImportedSign Translator::translate(pugi::xml_node sign) {
  ImportedSign out;
  sign_ = &out;
  out.coverage = Coverage::Full;
  out.range = element_range(sign);
  out.gloss = sign.attribute("gloss").value();
  draft = SignDraft{};
  draft.gloss = out.gloss;
  current = Posture{};
  started_ = false;
  first_item_ = {};
  constellation_ = {};
  check_attributes(sign, {"gloss"});
  bool any_manual = false;
  for (pugi::xml_node c : sign.children()) {
    if (c.type() != pugi::node_element) continue;
    if (named(c, "sign_manual")) {
      manual(c);
      any_manual = true;
    } else if (named(c, "sign_nonmanual")) {
      nonmanual(c);
    } else {
      unknown_element(c, "`hamgestural_sign` (a `sign_nonmanual` and a `sign_manual`)");
    }
  }
  if (!any_manual || (!started_ && !current.is_active(Hand::Strong) && !current.is_active(Hand::Weak)) ||
      (!started_ && current.hand(Hand::Strong).shape.base.empty() && !current.hand(Hand::Strong).place)) {
    diags_.report(diag::msg::NoManualPart(out.range, out.gloss));

    out.coverage = Coverage::None;
    sign_ = nullptr;
    return out;
  }
  start(out.range);
  draft.steps.back().hold = kLastHold;
  draft.header = header(out);
  OriginText text = zebedee_text(draft, out.range);
  out.zebedee = std::move(text.text);
  out.line_origins = std::move(text.line_origins);
  sign_ = nullptr;
  return out;
}

}  // namespace zebc::sigml
