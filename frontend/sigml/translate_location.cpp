// Locations: `location_bodyarm` (a place on the body), `location_hand` (a
// place on the other hand), `handconstellation` (the two hands against each
// other) and `split_location`, each as a `Place` of one site of the hand.
#include <fmt/format.h>

#include "frontend/sigml/translator.h"

namespace zebc::sigml {
namespace {

constexpr std::string_view kBodyLocations =
    "head, headtop, forehead, eyebrows, eyes, nose, nostrils, lips, teeth, tongue, chin, underchin, cheek, ear, "
    "earlobe, neck, shoulders, shouldertop, chest, stomach, belowstomach, upperarm, elbow, elbowinside, lowerarm";
constexpr std::string_view kHandLocations =
    "tip, nail, midjoint, base, thumbside, pinkyside, palm, handback, wristback, thumbball";
constexpr Vec kRightward{-1, 0, 0};

Vec toward(Hand h) { return h == Hand::Strong ? kRightward : kRightward.mirrored(); }

std::string_view contact_dep(std::string_view contact, Region region) {
  if (contact == "touch") return "touch";
  if (contact == "close") return "close";
  if (contact == "armextended") return "extended";
  return region == Region::Head ? "near_head" : "near_body";
}

// The site of the hand a contact with the body is made with, when the SiGML
// does not say: the index tip of a pointing hand that touches the place and
// whose finger does not point away from it (`out`), else the palm.
HandSite default_part(const HandState& s, std::string_view contact, std::optional<Vec> out = std::nullopt) {
  const std::string& b = s.shape.base;
  const bool pointing = b == "finger2" || b == "finger23" || b == "finger23spread" || b.starts_with("pinch");
  const bool away = out && s.finger_dir && s.finger_dir->unit().dot(out->unit()) > 0.3;
  if (contact == "touch" && pointing && !away) return HandSite{"I_TIP"};
  return HandSite{"PA"};
}

}  // namespace

void Translator::location_bodyarm(pugi::xml_node e, Posture& into, std::optional<Hand> only) {
  check_attributes(e, {"location", "side", "contact", "second_location", "second_side"}, {"approx_location"});
  std::vector<pugi::xml_node> parts;
  for (pugi::xml_node c : e.children())
    if (c.type() == pugi::node_element) {
      if (std::string_view(c.name()) == "location_hand" && parts.size() < 2) parts.push_back(c);
      else unknown_element(c, "`location_bodyarm` (a `location_hand`: the part of the hand at the place)");
    }
  const std::vector<Hand> hands = hands_of(symmetry, only);
  std::optional<BodyLocation> loc;
  std::optional<Point> p = place_of(e, "location", "side", loc, hands.front());
  if (!p) return;
  if (e.attribute("second_side") && !e.attribute("second_location"))
    missing_attribute(e, "second_location");
  if (e.attribute("second_location")) {
    std::optional<BodyLocation> second;
    auto q = place_of(e, "second_location", "second_side", second, hands.front());
    if (q && q->anchor_text(Hand::Strong) != p->anchor_text(Hand::Strong)) p->between = std::make_shared<const Point>(*q);
  }
  const std::string contact = e.attribute("contact").value();
  if (!contact.empty() && contact != "touch" && contact != "close" && contact != "armextended")
    invalid_value(e, "contact", "touch, close or armextended");
  // Two hands at one place on the midline stand side by side.
  const bool centred = p->midline && (!p->between || p->between->midline);
  if (hands.size() == 2 && centred) p->offsets.push_back(along(toward(Hand::Strong), dep("apart")));
  // Without contact HamNoSys places the hand in front of the location, in
  // the signing space; a contact comes at it out of its surface.
  const bool contact_made = contact == "touch" || contact == "close";
  const Vec out = !contact_made ? Vec{0, 0, 1} : p->side == 'l' ? loc->out.mirrored() : loc->out;
  p->offsets.push_back(along(out, dep(contact_dep(contact, loc->region))));
  for (std::size_t k = 0; k < hands.size(); ++k) {
    const Hand h = hands[k];
    HandState& state = into.hand(h);
    std::optional<HandSite> part;
    if (!parts.empty()) part = hand_part(parts[std::min(k, parts.size() - 1)]);
    const Point at = k == 0 ? *p : p->mirrored();  // the other hand of a symmetric sign
    std::optional<Vec> body_out;
    if (contact != "touch") body_out = k == 0 ? out : out.mirrored();
    state.place = Placement{part.value_or(default_part(state, contact, k == 0 ? out : out.mirrored())), at, body_out};
    into.active[static_cast<int>(h)] = true;
  }
}

// A body location as written by `location` and `side` (or their `second_`
// forms): the site, its side and its anchor offsets; nullopt after a
// diagnostic.
std::optional<Point> Translator::place_of(pugi::xml_node e, const char* location, const char* side_attr,
                                          std::optional<BodyLocation>& loc, Hand h) {
  loc = body_location(e.attribute(location).value());
  if (!loc) {
    if (!e.attribute(location)) missing_attribute(e, location);
    else invalid_value(e, location, kBodyLocations);
    return std::nullopt;
  }
  const std::string side = e.attribute(side_attr).value();
  if (side == "dorsal") {
    unsupported(e, side_attr, "side `dorsal` of a body location (the location is left out)");
    return std::nullopt;
  }
  if (!side.empty() && side != "front" && side != "right_at" && side != "left_at" && side != "right_beside" &&
      side != "left_beside") {
    invalid_value(e, side_attr, "right_at, left_at, right_beside, left_beside or front");
    return std::nullopt;
  }
  char s = side.starts_with("right") ? 'r' : side.starts_with("left") ? 'l' : 0;
  // A place with two sides and no middle, unnamed: the hand's own side (the
  // other arm's, for a place on the arm).
  if (!s && !loc->centred) s = h == Hand::Strong ? loc->default_side : (loc->default_side == 'r' ? 'l' : 'r');
  Point p;
  p.site = std::string(loc->site);
  p.midline = !s;
  const Vec side_dir = s == 'l' ? kRightward.mirrored() : kRightward;
  if (s && loc->sided) p.side = s;
  else if (s) p.anchor.push_back(along(side_dir, Length{"", 0.6}));
  if (!loc->shift.zero()) p.anchor.push_back(along(loc->shift, Length{"", loc->shift.norm()}));
  if (side.ends_with("beside")) p.anchor.push_back(along(side_dir, dep("beside")));
  return p;
}

// One site of a hand from `location`, `digits` (its first) and `side`, or
// their `second_` forms; nullopt after a diagnostic.
std::optional<HandSite> Translator::hand_site(pugi::xml_node e, std::string_view prefix, std::size_t digit_index) {
  const std::string loc_attr = fmt::format("{}location", prefix), digits_attr = fmt::format("{}digits", prefix),
                    side_attr = fmt::format("{}side", prefix);
  const std::string_view location = e.attribute(loc_attr.c_str()).value();
  const std::string_view digits = e.attribute(digits_attr.c_str()).value();
  const std::string_view side = e.attribute(side_attr.c_str()).value();
  if (!side.empty() && side != "palmar" && side != "dorsal" && side != "right_beside" && side != "left_beside") {
    invalid_value(e, side_attr, "palmar, dorsal, right_beside or left_beside");
    return std::nullopt;
  }
  if (!digits.empty() && digits.find_first_not_of("12345") != std::string_view::npos) {
    invalid_value(e, digits_attr, "the digits 1 (thumb) to 5 (little finger), e.g. `2` or `23`");
    return std::nullopt;
  }
  const int digit = digit_index < digits.size() ? digits[digit_index] - '0' : digits.empty() ? 0 : digits.front() - '0';
  if (location.empty()) return digit ? hand_location("tip", digit, side) : HandSite{"PA"};
  // A location of the whole hand (the palm) with digits is that location.
  auto site = hand_location(location, digit, side);
  if (!site && digit) site = hand_location(location, 0, side);
  if (!site) invalid_value(e, loc_attr, kHandLocations);
  return site;
}

// The site of a hand that is placed (a contact's own part): one site, the
// first of several digits.
std::optional<HandSite> Translator::hand_part(pugi::xml_node e) {
  check_attributes(e, {"location", "digits", "side", "contact"}, {"second_location", "second_digits", "second_side"});
  const std::string_view digits = e.attribute("digits").value();
  if (digits.size() > 1)
    unsupported(e, "digits", fmt::format("the digits after the first of `digits=\"{}\"` (a site of the hand placed)", digits));
  return hand_site(e, "", 0);
}

// A place on the other hand: its site, or the point between two sites (two
// digits, `digits="23"`, or a `second_location`).
std::optional<Point> Translator::hand_target(pugi::xml_node e) {
  check_attributes(e, {"location", "digits", "side", "contact", "second_location", "second_digits", "second_side"});
  auto first = hand_site(e, "", 0);
  if (!first) return std::nullopt;
  Point p;
  p.on_hand = *first;
  std::optional<HandSite> second;
  if (e.attribute("second_location") || e.attribute("second_digits")) second = hand_site(e, "second_", 0);
  else if (std::string_view(e.attribute("digits").value()).size() > 1) second = hand_site(e, "", 1);
  if (std::string_view(e.attribute("digits").value()).size() > 2)
    unsupported(e, "digits", fmt::format("the digits after the second of `digits=\"{}\"` (the place is between the first two)",
                                         e.attribute("digits").value()));
  if (second && (second->name != first->name || second->phalanx != first->phalanx)) {
    Point q;
    q.on_hand = *second;
    p.between = std::make_shared<const Point>(q);
  }
  return p;
}

void Translator::location_hand(pugi::xml_node e, Posture& into, Hand placed) {
  auto target = hand_target(e);
  if (!target) return;
  std::optional<HandSite> part;
  for (pugi::xml_node c : e.children())
    if (c.type() == pugi::node_element) {
      if (std::string_view(c.name()) == "location_hand" && !part) part = hand_part(c);
      else unknown_element(c, "`location_hand` (one `location_hand`: the part of the hand placed there)");
    }
  const std::string contact = e.attribute("contact").value();
  if (!contact.empty() && contact != "touch" && contact != "close") invalid_value(e, "contact", "touch or close");
  Point p = *target;
  // Off the other hand's surface: out of its palm, or out of its back for a
  // site on the back (a knuckle, a nail, the back of the hand or wrist).
  const std::string_view side = e.attribute("side").value();
  const std::string& n = p.on_hand->name;
  const bool back = side == "dorsal" || n.ends_with("_NA") || n.ends_with("_KN") || n == "H_BACK" || n == "WRt";
  // No contact written: near the place.
  p.offsets.push_back({{}, dep(contact == "touch" ? "touch" : "near_hand"), back ? "-NRM!palm($o)" : "NRM!palm($o)"});
  if (side.ends_with("beside")) p.offsets.push_back(along(side == "right_beside" ? kRightward : kRightward.mirrored(), dep("near_hand")));
  HandState& state = into.hand(placed);
  state.place = Placement{part.value_or(default_part(state, "touch")), p, std::nullopt};
  into.active[static_cast<int>(placed)] = true;
  if (!into.is_active(other(placed)) || !into.hand(other(placed)).place) place_default(into, other(placed));
}

void Translator::handconstellation(pugi::xml_node e, Posture& into) {
  check_attributes(e, {"contact"});
  std::vector<HandSite> parts;
  std::optional<pugi::xml_node> where;
  for (pugi::xml_node c : e.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = c.name();
    if (name == "location_hand" && parts.size() < 2) {
      if (auto site = hand_part(c)) parts.push_back(*site);
      else parts.push_back(HandSite{"PA"});
    } else if (name == "location_bodyarm" && !where) {
      where = c;
    } else {
      unknown_element(c, "`handconstellation` (two `location_hand`, then a `location_bodyarm`)");
    }
  }
  if (parts.size() == 2) constellation_ = {parts[0], parts[1]};
  const std::string contact = e.attribute("contact").value();
  if (!contact.empty() && contact != "touch" && contact != "close") invalid_value(e, "contact", "touch or close");
  HandState& strong = into.hand(Hand::Strong);
  if (where) location_bodyarm(*where, into, Hand::Strong);
  if (!strong.place) strong.place = Placement{constellation_[0], neutral_space(Hand::Strong), std::nullopt};
  strong.place->part = constellation_[0];
  Point p;
  p.on_hand = constellation_[0];
  // Apart: across the body's midline when the hands mirror each other (the
  // weak on the signer's left), else along the strong palm's normal, the
  // way it faces the weak hand.
  if (contact != "touch") {
    const Length gap = dep(contact == "close" ? "near_hand" : "apart");
    if (symmetry.mirrored) p.offsets.push_back(along(kRightward.mirrored(), gap));
    else p.offsets.push_back({{}, gap, "NRM!palm($o)"});
  }
  into.hand(Hand::Weak).place = Placement{constellation_[1], p, std::nullopt};
  into.active = {true, true};
}

void Translator::split_location(pugi::xml_node e, Posture& into) {
  check_attributes(e, {});
  int k = 0;
  for (pugi::xml_node c : e.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = c.name();
    const Hand h = k == 0 ? Hand::Strong : Hand::Weak;
    if (k > 1) unknown_element(c, "`split_location` (two locations, one a hand)");
    else if (name == "location_bodyarm") location_bodyarm(c, into, h);
    else if (name == "location_hand") location_hand(c, into, h);
    else unknown_element(c, "`split_location` (a `location_bodyarm` or `location_hand` a hand)");
    ++k;
  }
}

// Where a hand is when the SiGML gives no location: the signing space in
// front of the body, the hand on its own side.
Point Translator::neutral_space(Hand h) {
  Point p;
  p.site = "ABST";
  p.offsets.push_back(along(toward(h), dep("apart")));
  p.offsets.push_back(along({0, 0, 1}, dep("near_body")));
  return p;
}

void Translator::place_default(Posture& p, Hand h) {
  HandState& state = p.hand(h);
  if (!state.place) state.place = Placement{HandSite{"PA"}, neutral_space(h), Vec{0, 0, 1}};
  p.active[static_cast<int>(h)] = true;
}

}  // namespace zebc::sigml
