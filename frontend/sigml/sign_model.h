// What the importer builds from a SiGML sign before writing it as Zebedee: a
// timeline of postures, each the state of the two hands (their handshape,
// their orientation, where one of their sites is), joined by transitions.
// Everything is kept symbolic (sites, direction words, dependency names), so
// the written sign reads as a person would write it and the weak hand can be
// mirrored from the strong one.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/sigml/direction.h"
#include "frontend/source/source_range.h"

namespace zebc::sigml {

enum class Hand { Strong = 0, Weak = 1 };
inline Hand other(Hand h) { return h == Hand::Strong ? Hand::Weak : Hand::Strong; }
inline const char* hand_arg(Hand h) { return h == Hand::Strong ? "s" : "w"; }

// A site of one hand: `@I_TIP(s)`, `@I_KN(w, 2)`.
struct HandSite {
  std::string name = "PA";
  int phalanx = 0;  // 0: none
  std::string text(Hand h) const;
};

// A length: a number or a dependency `[name]`, times a factor.
struct Length {
  std::string dep;  // empty: `value` alone
  double value = 1;
  std::string text() const;
};

struct Offset {
  Vec dir;  // whole-number axis weights where possible (direction_text)
  Length length;
  // Instead of `dir`: a bone vector of the other hand, `$o` standing for it
  // ("NRM!palm($o)": out of the other palm).
  std::string bone_dir;
};

inline Offset along(Vec dir, Length length) { return Offset{dir, std::move(length), ""}; }

// A point: a body site (none: the other hand's site), plus offsets.
struct Point {
  std::string site;       // "ST", "SH"; empty when `on_hand` is set
  char side = 0;          // 0 none, 'l' or 'r': the site's side argument
  std::optional<HandSite> on_hand;  // a site of the other hand
  std::vector<Offset> anchor;   // offsets that belong to the place itself (below the chin)
  bool midline = false;         // a body place on the body's midline (no side)
  std::vector<Offset> offsets;  // distances, sides, movements
  // `second_location`: the place is halfway between this one and `between`.
  std::shared_ptr<const Point> between;
  Point mirrored() const;
  std::string anchor_text(Hand placed) const;  // the site and its anchor offsets
  std::string text(Hand placed) const;  // `placed`: the hand the point is for
};

struct Placement {
  HandSite part;
  Point target;
  // Near a body location (not touching): the way out of its surface. The
  // palm is then moved out further by the hand's own extent along it, so
  // that the part of the hand nearest the body, not its centre, is at the
  // distance HamNoSys implies (docs/sigml.md, "Distances").
  std::optional<Vec> body_out;
};

// A HamNoSys handshape with its modifiers, as written in the SiGML.
struct Handshape {
  std::string base;                // "flat", "finger2"; empty: none given yet
  std::string thumb;               // thumbpos: out across opposed; empty: the base's
  std::string main_bend;           // mainbend, for the selected fingers
  std::array<std::string, 4> bend;  // bend2..bend5 (index .. little)
  std::string cee_opening;         // slack, tight
  std::string special_fingers;     // specialfingers: the digits (2-5) selected instead of the base's
  // `second_handshape`...: the shape is between this one and `between`.
  std::shared_ptr<const Handshape> between;
  bool modified() const;
};

// A hand's kinds of statement, HandState's fields in the order they are
// written.
enum class Field : std::uint8_t { Shape, FingerDir, PalmDir, Place };
constexpr std::size_t kFieldCount = 4;

struct HandState {
  Handshape shape;
  std::optional<Vec> finger_dir;   // extfidir (DIR!palm)
  // palmor as written: relative to the finger direction (palm_normal), or,
  // after a wrist motion turned it, the palm normal itself.
  std::optional<Vec> palm_dir;
  bool palm_absolute = false;
  std::optional<Placement> place;
  // Per Field, the element that last changed its statement (where that
  // statement's diagnostics go); invalid for what no element gave (the
  // signing space of a hand never placed).
  std::array<SourceRange, kFieldCount> origin;
};

// The way the palm faces (NRM!palm). HamNoSys writes the palm orientation as
// if the fingers pointed out from the body: the written direction's up-down
// and left-right part is turned with the hand, by the elevation and then the
// bearing that bring "out" onto the finger direction (docs/sigml.md, "Palm
// orientation"). nullopt when no palm orientation is given, or it has no
// such part (`o`, `i`: along the fingers).
std::optional<Vec> palm_normal(const HandState& state);

// The macro calls of stdlib/hamnosys.zbd that make `shape`, `$h` standing
// for the hand, and a comment that says it in HamNoSys words.
std::vector<std::string> handshape_calls(const Handshape& shape);
std::string handshape_comment(const Handshape& shape);
// The state of each finger (index .. little) `shape` gives, "" when it has no base.
std::array<std::string, 4> finger_states_of(const Handshape& shape);

struct Posture {
  std::array<HandState, 2> hands;
  std::array<bool, 2> active = {true, false};
  HandState& hand(Hand h) { return hands[static_cast<int>(h)]; }
  const HandState& hand(Hand h) const { return hands[static_cast<int>(h)]; }
  bool is_active(Hand h) const { return active[static_cast<int>(h)]; }
};

struct Transition {
  double duration = 8;  // time units (0.04 s each)
  double accel = 0;
  std::array<std::optional<Vec>, 2> arc;  // the bulge of each hand's placed site
};

struct Step {
  Transition transition;  // from the previous posture (unused for the first)
  Posture posture;
  double hold = 0;  // the key posture's duration
  std::string comment;  // what made it: "directedmotion d"
  SourceRange origin;   // the element that made it (its diagnostics go there)
};

struct SignDraft {
  std::string gloss;
  std::vector<std::string> header;  // comment lines
  std::map<std::string, std::pair<double, std::string>> deps;  // name -> default, comment
  std::vector<Step> steps;
};

// A key posture's statements (to tell two postures apart).
std::string posture_text(const Posture& p);

// The lines of one hand's statements, per Field (the handshape's comment and
// macro calls, `Orient DIR!palm`, `Orient NRM!palm`, `Place`), each empty
// when the hand has no such statement.
std::array<std::vector<std::string>, kFieldCount> hand_statements(const HandState& state, Hand h);

// A Zebedee text with, per line, where it came from (invalid: from what
// came before it).
struct OriginText {
  std::string text;
  std::vector<SourceRange> line_origins;
  void line(std::string s, SourceRange from);  // s without its newline
};

// The sign as Zebedee source (not yet in the canonical layout), each line
// with the element it came from: a statement from the element that set it
// (from the motion, when the motion changed it), a key posture and the
// transition into it from the element that made it, the rest from `sign`.
OriginText zebedee_text(const SignDraft& draft, SourceRange sign);

}  // namespace zebc::sigml
