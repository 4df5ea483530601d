#include "frontend/sigml/tables.h"

#include <map>
#include <stdexcept>

namespace zebc::sigml {
namespace {

constexpr std::string_view kStraight = "straight", kSpread = "spread", kClosed = "closed", kRound = "round";

const std::map<std::string_view, HandshapeDefinition>& handshapes() {
  static const std::map<std::string_view, HandshapeDefinition> all = {
      {"fist", {{kClosed, kClosed, kClosed, kClosed}, "across"}},
      {"flat", {{kStraight, kStraight, kStraight, kStraight}, "alongside"}},
      {"finger2", {{kStraight, kClosed, kClosed, kClosed}, "across"}},
      {"finger23", {{kStraight, kStraight, kClosed, kClosed}, "across"}},
      {"finger23spread", {{kSpread, kSpread, kClosed, kClosed}, "across"}},
      {"finger2345", {{kSpread, kSpread, kSpread, kSpread}, "across"}},
      {"pinch12", {{kRound, kClosed, kClosed, kClosed}, "pinch"}},
      {"pinch12open", {{kRound, kStraight, kStraight, kStraight}, "pinch"}},
      {"pinchall", {{kRound, kRound, kRound, kRound}, "pinchall"}},
      {"cee12", {{kRound, kClosed, kClosed, kClosed}, "cee"}},
      {"cee12open", {{kRound, kStraight, kStraight, kStraight}, "cee"}},
      {"ceeall", {{kRound, kRound, kRound, kRound}, "cee"}},
  };
  return all;
}

constexpr Vec kFwd{0, 0, 1}, kUp{0, 1, 0}, kRight{-1, 0, 0}, kDown{0, -1, 0};

const std::map<std::string_view, BodyLocation>& body_locations() {
  static const std::map<std::string_view, BodyLocation> all = {
      // HEAD is the skull's centre: the head as a place is its front, the forehead.
      {"head", {"FH", true, true, Region::Head}},
      {"headtop", {"CH", false, true, Region::Head, kUp}},
      {"forehead", {"FH", true, true, Region::Head}},
      {"eyebrows", {"FH", true, true, Region::Head, kFwd, {0, -0.3, 0}}},
      {"eyes", {"EYE", true, false, Region::Head}},
      {"nose", {"NO", true, true, Region::Head}},
      {"nostrils", {"NO", true, true, Region::Head}},
      {"lips", {"MO", false, true, Region::Head}},
      {"teeth", {"MO", false, true, Region::Head}},
      {"tongue", {"MO", false, true, Region::Head}},
      {"chin", {"CHIN", false, true, Region::Head}},
      {"underchin", {"CHIN", false, true, Region::Head, kDown, {0, -0.3, 0}}},
      {"cheek", {"CK", true, false, Region::Head, kFwd + kRight}},
      {"ear", {"EAR", true, false, Region::Head, kRight}},
      {"earlobe", {"EAR", true, false, Region::Head, kRight, {0, -0.25, 0}}},
      {"neck", {"NK", true, true, Region::Head}},
      {"shoulders", {"ST", true, true, Region::Torso, kFwd, {0, 0.5, 0}}},
      {"shouldertop", {"SH", true, false, Region::Torso, kUp}},
      {"chest", {"ST", true, true, Region::Torso}},
      {"stomach", {"AB", true, true, Region::Torso}},
      {"belowstomach", {"AB", true, true, Region::Torso, kFwd, {0, -1, 0}}},
      {"upperarm", {"ARM", true, false, Region::Arm, kRight, {}, 'l'}},
      {"elbow", {"EL", true, false, Region::Arm, kDown, {}, 'l'}},
      {"elbowinside", {"ELi", true, false, Region::Arm, kFwd, {}, 'l'}},
      {"lowerarm", {"F_ARM", true, false, Region::Arm, kUp, {}, 'l'}},
  };
  return all;
}

constexpr const char* kDigit[] = {"", "T", "I", "M", "R", "L"};

HandSite finger_site(int digit, const char* suffix, int phalanx = 0) {
  return {std::string(kDigit[digit]) + suffix, phalanx};
}

// The joint a HamNoSys finger location names: the middle joint is the base of
// phalanx 2 on a finger and of phalanx 3 on the thumb (its 1 is the metacarpal).
int joint_phalanx(std::string_view location, int digit) {
  const int base = digit == 1 ? 2 : 1;
  return location == "base" ? base : base + 1;
}

std::optional<HandSite> digit_location(std::string_view location, int digit, std::string_view side) {
  const bool palmar = side == "palmar";
  if (location == "tip") return finger_site(digit, palmar ? "_PAD" : "_TIP");
  if (location == "nail") return finger_site(digit, "_NA");
  if (location == "midjoint" || location == "base")
    return finger_site(digit, palmar ? "_INT" : "_KN", joint_phalanx(location, digit));
  if (location == "thumbside") return finger_site(digit, "_t", joint_phalanx("midjoint", digit));
  if (location == "pinkyside") return finger_site(digit, "_KNl", joint_phalanx("midjoint", digit));
  return std::nullopt;
}

}  // namespace

std::optional<HandshapeDefinition> handshape_definition(std::string_view name) {
  auto it = handshapes().find(name);
  if (it == handshapes().end()) return std::nullopt;
  return it->second;
}

bool is_finger_bend(std::string_view w) {
  return w == "bent" || w == "round" || w == "hooked" || w == "dblbent" || w == "dblhooked";
}

bool is_thumb_position(std::string_view w) { return w == "out" || w == "across" || w == "opposed"; }

std::optional<BodyLocation> body_location(std::string_view name) {
  auto it = body_locations().find(name);
  if (it == body_locations().end()) return std::nullopt;
  return it->second;
}

std::optional<HandSite> hand_location(std::string_view location, int digit, std::string_view side) {
  if (digit >= 1 && digit <= 5) return digit_location(location, digit, side);
  if (location == "tip") return HandSite{side == "palmar" ? "M_PAD" : "M_TIP"};
  if (location == "palm") return HandSite{"PA"};
  if (location == "handback") return HandSite{"H_BACK"};
  if (location == "wristback") return HandSite{"WRt"};
  if (location == "thumbball") return HandSite{"viande"};
  if (location == "pinkyside") return HandSite{"H_EDGE"};
  if (location == "thumbside") return HandSite{"I_t", 1};
  if (location == "base") return HandSite{side == "palmar" ? "M_INT" : "M_KN", 1};
  if (location == "midjoint") return HandSite{side == "palmar" ? "M_INT" : "M_KN", 2};
  if (location == "nail") return HandSite{"M_NA"};
  return std::nullopt;
}

const Distance& distance(std::string_view dep) {
  static const Distance all[] = {
      {"near_head", 1.5, "the hand in front of a place on the head, no contact (10 cm)"},
      {"near_body", 3.5, "the hand in front of a place on the body, no contact (25 cm)"},
      {"close", 1.3, "contact `close`: the hand near the place, not touching it (9 cm)"},
      {"near_hand", 0.7, "a hand near a place on the other hand, `close` or no contact (5 cm)"},
      {"touch", 0.2, "contact `touch`: half a hand's thickness (1.4 cm)"},
      {"extended", 5, "contact `armextended`: the arm stretched out (35 cm)"},
      {"beside", 1.5, "side `beside`: further out than `at` (10 cm)"},
      {"apart", 1, "half the gap between two hands at one central place (7 cm)"},
      {"move", 1.5, "a movement of the default size (10 cm)"},
      {"move_small", 0.7, "a `small` movement (5 cm)"},
      {"move_big", 3, "a `big` movement (21 cm)"},
      {"circle", 1, "the radius of a circle of the default size (7 cm)"},
      {"circle_small", 0.5, "the radius of a `small` circle (3.5 cm)"},
      {"circle_big", 2, "the radius of a `big` circle (14 cm)"},
  };
  for (const Distance& d : all)
    if (d.dep == dep) return d;
  throw std::logic_error("unknown SiGML distance");
}

}  // namespace zebc::sigml
