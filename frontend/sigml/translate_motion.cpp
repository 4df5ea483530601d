// Motions: each turns the posture it starts from into the steps (transitions
// and key postures) that follow it (docs/sigml.md, "Motions").
#include <cmath>

#include <fmt/format.h>

#include "frontend/sigml/translator.h"

namespace zebc::sigml {
namespace {

constexpr double kMoveTime = 8, kQuarterTime = 4, kWristTime = 4, kReturnTime = 6;
constexpr std::string_view kSpeedAttributes[] = {"fast", "slow", "halt"};

bool named(pugi::xml_node e, std::string_view name) { return name == e.name(); }

std::vector<pugi::xml_node> children(pugi::xml_node e) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c : e.children())
    if (c.type() == pugi::node_element) out.push_back(c);
  return out;
}

// The speed words of a motion: `fast` and `slow` scale its time; `halt`
// stops it sharply, at full speed (Accel > 0: no slowing into the end).
Transition timed(pugi::xml_node e, double time) {
  Transition t;
  t.duration = time;
  if (e.attribute("fast").as_bool()) t.duration = time * 0.6;
  if (e.attribute("slow").as_bool()) t.duration = time * 1.5;
  if (e.attribute("halt").as_bool()) t.accel = 1;
  const double speed = e.attribute("speed").as_double(0);
  if (speed > 0) t.duration /= speed;  // `speed`: a multiple of the normal speed
  return t;
}

std::string_view size_dep(std::string_view size, std::string_view stem, std::string& buffer) {
  buffer = size == "small" ? fmt::format("{}_small", stem) : size == "big" ? fmt::format("{}_big", stem) : std::string(stem);
  return buffer;
}

// Appends an offset to a point, or cancels the last one when it goes back.
void move_point(Point& p, const Offset& o) {
  if (!p.offsets.empty()) {
    const Offset& last = p.offsets.back();
    if (last.bone_dir.empty() && (last.dir + o.dir).zero() && last.length.dep == o.length.dep &&
        std::fabs(last.length.value - o.length.value) < 1e-9) {
      p.offsets.pop_back();
      return;
    }
  }
  p.offsets.push_back(o);
}

bool same_offset(const Offset& a, const Offset& b) {
  return a.bone_dir == b.bone_dir && (a.dir - b.dir).zero() && a.length.dep == b.length.dep &&
         std::fabs(a.length.value - b.length.value) < 1e-9;
}

bool same_base(const Point& a, const Point& b) {
  const bool hands = a.on_hand.has_value() == b.on_hand.has_value() &&
                     (!a.on_hand || (a.on_hand->name == b.on_hand->name && a.on_hand->phalanx == b.on_hand->phalanx));
  return hands && a.site == b.site && a.side == b.side;
}

// `o`'s changes merged into `s`: the offsets `o` added after their common
// start; a target of `o` elsewhere replaces `s`'s.
void merge_place(Placement& s, const Placement& o) {
  if (!same_base(s.target, o.target)) {
    s = o;
    return;
  }
  std::size_t common = 0;
  while (common < s.target.offsets.size() && common < o.target.offsets.size() &&
         same_offset(s.target.offsets[common], o.target.offsets[common]))
    ++common;
  for (std::size_t k = common; k < o.target.offsets.size(); ++k) move_point(s.target, o.target.offsets[k]);
  s.part = o.part;
}

// A hand placed on the other hand moves with it: moving both would move it twice.
bool carried(const HandState& s, const std::vector<Hand>& moving) {
  return moving.size() == 2 && s.place && s.place->target.on_hand;
}

Vec for_hand(Vec v, Hand h, const Symmetry& s) { return h == Hand::Weak && s.mirrored ? v.mirrored() : v; }

}  // namespace

// `NAME` and `second_NAME`: a direction, or the one between the two; nullopt
// after a diagnostic.
std::optional<Vec> Translator::between_directions(pugi::xml_node e, const char* name) {
  const std::string second = fmt::format("second_{}", name);
  auto a = direction_attribute(e, name);
  auto b = direction_attribute(e, second.c_str());
  if (!e.attribute(name)) {
    missing_attribute(e, name);
    return std::nullopt;
  }
  if (!a) return std::nullopt;
  if (!b) return a;
  const Vec sum = a->unit() + b->unit();
  if (sum.zero()) {
    invalid_value(e, second, fmt::format("a direction that is not the opposite of `{}`", name));
    return std::nullopt;
  }
  return sum;
}

// A directed motion: the hand's site moves by a straight (or curved) stroke.
std::vector<Step> Translator::directed(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"direction", "size", "curve", "curve_size", "second_direction", "fast", "slow", "halt", "speed"},
                   {"ellipse_direction", "zigzag_size", "zigzag_style", "alternating", "rest", "tense"});
  auto dir = between_directions(e, "direction");
  if (!dir) return {};
  auto curve = direction_attribute(e, "curve");
  const std::string_view size = e.attribute("size").value();
  if (!size.empty() && size != "small" && size != "big") invalid_value(e, "size", "small or big");
  const std::string_view curve_size_word = e.attribute("curve_size").value();
  if (!curve_size_word.empty() && curve_size_word != "small" && curve_size_word != "big")
    invalid_value(e, "curve_size", "small or big");
  std::string b;
  const Length length = dep(size_dep(size, "move", b));
  const double units = distance(length.dep).units;
  const std::string_view curve_size = e.attribute("curve_size").value();
  const double bulge = units * (curve_size == "small" ? 0.15 : curve_size == "big" ? 0.45 : 0.3);
  Step step{timed(e, kMoveTime), from, 0, fmt::format("directedmotion {}", e.attribute("direction").value()), {}};
  const std::vector<Hand> hands = hands_of(symmetry, only);
  for (Hand h : hands) {
    HandState& s = step.posture.hand(h);
    if (!s.place) place_default(step.posture, h);
    if (carried(s, hands)) continue;
    const Vec d = for_hand(*dir, h, symmetry);
    move_point(s.place->target, Offset{d, length, ""});
    if (curve) step.transition.arc[static_cast<int>(h)] = for_hand(curve->unit(), h, symmetry) * bulge;
  }
  return {step};
}

// A circle about `axis`, from the direction `start` (from the centre to the
// hand) by quarter turns, counterclockwise seen from where the axis points.
std::vector<Step> Translator::circular(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"axis", "size", "start", "end", "fast", "slow", "halt", "second_axis", "speed"},
                   {"clockplus", "alternating", "rest", "tense", "ellipse_direction", "zigzag_size",
                    "zigzag_style"});
  auto axis = between_directions(e, "axis");
  if (!axis) return {};
  const std::string_view size = e.attribute("size").value();
  if (!size.empty() && size != "small" && size != "big") invalid_value(e, "size", "small or big");
  std::string b;
  const Length radius = dep(size_dep(size, "circle", b));
  const Vec a = axis->unit();
  Vec s0 = std::fabs(a.y) < 0.9 ? Vec{0, 1, 0} : Vec{0, 0, 1};
  if (auto start = direction_attribute(e, "start")) s0 = *start;
  s0 = (s0 - a * s0.dot(a));
  if (s0.zero()) s0 = std::fabs(a.y) < 0.9 ? Vec{0, 1, 0} : Vec{0, 0, 1};
  s0 = s0.unit();
  const Vec t = a.cross(s0);
  int quarters = 4;
  if (auto end = direction_attribute(e, "end")) {
    const Vec en = (*end - a * end->dot(a)).unit();
    double angle = std::atan2(en.dot(t), en.dot(s0));
    if (angle <= 0.1) angle += 2 * M_PI;
    quarters = std::max(1, static_cast<int>(std::lround(angle / (M_PI / 2))));
  }
  std::vector<Step> steps;
  Posture p = from;
  for (int q = 1; q <= quarters; ++q) {
    const double th1 = q * M_PI / 2, mid = th1 - M_PI / 4;
    // From the start, so that each key posture has one offset (none after a full turn).
    Vec from_start = s0 * (std::cos(th1) - 1) + t * std::sin(th1);
    if (from_start.norm() < 1e-9) from_start = {};
    const Vec outward = s0 * std::cos(mid) + t * std::sin(mid);
    Step step{timed(e, kQuarterTime), p, 0, fmt::format("circularmotion {}, quarter {}", e.attribute("axis").value(), q), {}};
    const std::vector<Hand> hands = hands_of(symmetry, only);
    for (Hand h : hands) {
      HandState& s = step.posture.hand(h);
      if (!s.place) place_default(step.posture, h);
      if (carried(s, hands)) continue;
      s.place->target = from.hand(h).place ? from.hand(h).place->target : neutral_space(h);
      const Vec c = for_hand(from_start, h, symmetry);
      if (!c.zero()) move_point(s.place->target, Offset{c, Length{radius.dep, c.norm()}, ""});
      step.transition.arc[static_cast<int>(h)] = for_hand(outward, h, symmetry) * (distance(radius.dep).units * 0.29);
    }
    p = step.posture;
    steps.push_back(std::move(step));
  }
  return steps;
}

// A wrist motion: the hand turns about the wrist and back, its finger
// direction and palm normal turned together so that they stay square.
std::vector<Step> Translator::wrist(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"motion", "size", "fast", "slow", "halt", "speed"}, {"alternating", "rest", "tense"});
  const std::string_view motion = e.attribute("motion").value();
  const std::string_view size = e.attribute("size").value();
  if (!size.empty() && size != "small" && size != "big") invalid_value(e, "size", "small or big");
  const double k = size == "small" ? 0.25 : size == "big" ? 0.7 : 0.45;  // tan of the angle
  // Each motion as the (finger, palm) turns of its key postures, in the
  // hand's frame: E the finger direction, N the palm normal, R = E x N.
  std::vector<std::array<double, 3>> turns;  // weights of N on E, R on E, R on N
  if (motion == "nodding") turns = {{k, 0, 0}, {-k, 0, 0}, {0, 0, 0}};
  else if (motion == "swinging") turns = {{0, k, 0}, {0, -k, 0}, {0, 0, 0}};
  else if (motion == "twisting") turns = {{0, 0, k}, {0, 0, -k}, {0, 0, 0}};
  else if (motion == "stircw") turns = {{k, 0, 0}, {0, k, 0}, {-k, 0, 0}, {0, -k, 0}, {0, 0, 0}};
  else if (motion == "stirccw") turns = {{0, -k, 0}, {-k, 0, 0}, {0, k, 0}, {k, 0, 0}, {0, 0, 0}};
  else {
    if (!e.attribute("motion")) missing_attribute(e, "motion");
    else invalid_value(e, "motion", "nodding, swinging, twisting, stircw or stirccw");
    return {};
  }
  std::vector<Step> steps;
  Posture p = from;
  for (const auto& w : turns) {
    Step step{timed(e, kWristTime), p, 0, fmt::format("wristmotion {}", motion), {}};
    for (Hand h : hands_of(symmetry, only)) {
      const HandState& start = from.hand(h);
      HandState& s = step.posture.hand(h);
      const std::optional<Vec> normal = palm_normal(start);
      if (!start.finger_dir || !normal) {
        unsupported(e, "motion", "a wrist motion of a hand with no finger direction and palm orientation");
        return {};
      }
      const Vec E = start.finger_dir->unit();
      const Vec N = (*normal - E * normal->dot(E)).unit();
      // The mirrored hand turns the mirrored way (R flips with the mirror).
      const Vec R = h == Hand::Weak && symmetry.mirrored && hands_of(symmetry, only).size() == 2 ? N.cross(E) : E.cross(N);
      s.finger_dir = E + N * w[0] + R * w[1];
      s.palm_dir = N - E * w[0] + R * w[2];
      s.palm_absolute = true;
    }
    p = step.posture;
    steps.push_back(std::move(step));
  }
  return steps;
}

// Finger play: the extended fingers wiggle, bent at the knuckle two by two
// (index and ring, then middle and little), then back: an approximation of
// HamNoSys' free finger movement (docs/sigml.md, "Motions").
std::vector<Step> Translator::finger_play(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"fast", "slow", "halt", "speed"}, {"digits"});
  std::vector<Step> steps;
  for (int phase = 0; phase < 3; ++phase) {
    Step step{timed(e, kWristTime), from, 0, "fingerplay", {}};
    for (Hand h : hands_of(symmetry, only)) {
      Handshape& shape = step.posture.hand(h).shape;
      const std::array<std::string, 4> states = finger_states_of(shape);
      for (int f = 0; f < 4 && phase < 2; ++f)
        if (f % 2 == phase && (states[f] == "straight" || states[f] == "spread")) shape.bend[f] = "bent";
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

std::vector<Step> Translator::hold(pugi::xml_node e, const Posture& from) {
  check_attributes(e, {});
  return {Step{timed({}, kMoveTime), from, 0, "nomotion", {}}};
}

// A motion to a target: the motions inside it, then the target's hand
// configuration and location in their last key posture.
std::vector<Step> Translator::targeted(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"fast", "slow", "halt", "speed"}, {"rest", "tense"});
  std::vector<Step> steps;
  std::vector<pugi::xml_node> targets;
  for (pugi::xml_node c : children(e)) {
    if (named(c, "changeposture")) check_attributes(c, {});
    else if (is_posture_item(c)) targets.push_back(c);
    else steps = combine(steps, motion(c, from, only), from);
  }
  const bool moved = !steps.empty();
  if (!moved) steps.push_back(Step{timed(e, kMoveTime), from, 0, "tgt_motion", {}});
  Posture end = steps.back().posture;
  const Posture saved = current;
  current = end;
  for (pugi::xml_node t : targets) posture_item(t, only);
  steps.back().posture = current;
  current = saved;
  if (!moved) return steps;  // its speed is already the target's own
  const Transition speed = timed(e, steps.back().transition.duration);
  steps.back().transition.duration = speed.duration;
  if (speed.accel != 0) steps.back().transition.accel = speed.accel;
  return steps;
}

bool same(const std::optional<Vec>& a, const std::optional<Vec>& b) {
  return a.has_value() == b.has_value() && (!a || (*a - *b).zero());
}

// Steps of two motions made at once from `from`: the longer one, with what
// the other changed (handshape, orientation, place) applied to its last key
// posture.
std::vector<Step> Translator::combine(std::vector<Step> a, std::vector<Step> b, const Posture& from) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  if (b.size() > a.size()) std::swap(a, b);
  Step& last = a.back();
  const Step& other = b.back();
  for (Hand h : {Hand::Strong, Hand::Weak}) {
    const int i = static_cast<int>(h);
    const HandState& o = other.posture.hand(h);
    const HandState& start = from.hand(h);
    HandState& s = last.posture.hand(h);
    if (handshape_comment(o.shape) != handshape_comment(start.shape)) s.shape = o.shape;
    if (!same(o.finger_dir, start.finger_dir)) s.finger_dir = o.finger_dir;
    if (!same(o.palm_dir, start.palm_dir) || o.palm_absolute != start.palm_absolute) {
      s.palm_dir = o.palm_dir;
      s.palm_absolute = o.palm_absolute;
    }
    if (o.place && s.place) merge_place(*s.place, *o.place);
    else if (o.place) s.place = o.place;
    if (other.transition.arc[i] && !last.transition.arc[i]) last.transition.arc[i] = other.transition.arc[i];
    last.posture.active[i] = last.posture.active[i] || other.posture.active[i];
  }
  last.transition.duration = std::max(last.transition.duration, other.transition.duration);
  return a;
}

std::vector<Step> Translator::sequence(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"fused"});
  std::vector<Step> steps;
  for (pugi::xml_node c : children(e))
    for (Step& s : motion(c, steps.empty() ? from : steps.back().posture, only)) steps.push_back(std::move(s));
  return steps;
}

std::vector<Step> Translator::parallel(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {}, {"alternating"});
  std::vector<Step> steps;
  for (pugi::xml_node c : children(e)) steps = combine(std::move(steps), motion(c, from, only), from);
  return steps;
}

// A repeated motion: `fromstart` comes back to the start and does it again
// (`fromstart_several`: three times in all); `reverse` goes back the way it came.
std::vector<Step> Translator::repeated(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  check_attributes(e, {"repetition", "speed"}, {"second_repetition", "repetition_baseshift", "alternating"});
  std::string_view kind = e.attribute("repetition").value();
  if (kind != "fromstart" && kind != "fromstart_several" && kind != "reverse") {
    if (!e.attribute("repetition")) missing_attribute(e, "repetition");
    else invalid_value(e, "repetition", "fromstart, fromstart_several or reverse");
    kind = "once";
  }
  std::vector<Step> body;
  for (pugi::xml_node c : children(e)) body = combine(std::move(body), motion(c, from, only), from);
  if (body.empty()) return body;
  const double speed = e.attribute("speed").as_double(0);
  if (speed > 0)
    for (Step& b : body) b.transition.duration /= speed;
  std::vector<Step> steps = body;
  if (kind == "once") return steps;
  const bool back_at_start = posture_text(body.back().posture) == posture_text(from);
  const Step back{timed({}, kReturnTime), from, 0, fmt::format("rpt_motion {}: back to the start", kind), {}};
  if (kind == "reverse") {
    for (std::size_t i = body.size() - 1; i-- > 0;)
      steps.push_back(Step{body[i + 1].transition, body[i].posture, 0, "rpt_motion reverse", {}});
    steps.push_back(back);
    return steps;
  }
  const int times = kind == "fromstart" ? 2 : 3;
  for (int k = 1; k < times; ++k) {
    if (!back_at_start) steps.push_back(back);
    steps.insert(steps.end(), body.begin(), body.end());
  }
  return steps;
}

// Each hand its own motion: the first child for the strong hand, the second
// for the weak one, key posture by key posture.
std::vector<Step> Translator::split(pugi::xml_node e, const Posture& from) {
  check_attributes(e, {});
  const std::vector<pugi::xml_node> c = children(e);
  if (c.size() != 2) {
    for (std::size_t k = 2; k < c.size(); ++k) unknown_element(c[k], "`split_motion` (two motions, one a hand)");
  }
  std::vector<Step> a = c.size() > 0 ? motion(c[0], from, Hand::Strong) : std::vector<Step>{};
  std::vector<Step> b = c.size() > 1 ? motion(c[1], from, Hand::Weak) : std::vector<Step>{};
  std::vector<Step> steps;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const Step& sa = a.empty() ? Step{{}, from, 0, "", {}} : a[std::min(i, a.size() - 1)];
    const Step& sb = b.empty() ? Step{{}, from, 0, "", {}} : b[std::min(i, b.size() - 1)];
    Step s = i < a.size() ? sa : Step{sb.transition, sa.posture, 0, sa.comment, sa.origin};
    s.posture.hands[1] = sb.posture.hands[1];
    s.posture.active[1] = sb.posture.active[1] || sa.posture.active[1];
    s.transition.arc[1] = i < b.size() ? sb.transition.arc[1] : std::nullopt;
    if (i < b.size()) s.transition.duration = std::max(s.transition.duration, sb.transition.duration);
    steps.push_back(std::move(s));
  }
  return steps;
}

// Each step of a motion comes from the innermost motion element that made
// it (a repeat's or a sequence's steps from their own motions).
std::vector<Step> Translator::motion(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  std::vector<Step> steps = motion_steps(e, from, only);
  for (Step& s : steps)
    if (!s.origin.valid()) s.origin = element_range(e);
  return steps;
}

std::vector<Step> Translator::motion_steps(pugi::xml_node e, const Posture& from, std::optional<Hand> only) {
  const std::string_view n = e.name();
  if (n == "directedmotion") return directed(e, from, only);
  if (n == "circularmotion") return circular(e, from, only);
  if (n == "wristmotion") return wrist(e, from, only);
  if (n == "nomotion" || n == "no_motion") return hold(e, from);
  if (n == "tgt_motion") return targeted(e, from, only);
  if (n == "par_motion") return parallel(e, from, only);
  if (n == "seq_motion") return sequence(e, from, only);
  if (n == "rpt_motion") return repeated(e, from, only);
  if (n == "split_motion") return split(e, from);
  if (n == "fingerplay") return finger_play(e, from, only);
  unknown_element(e, "a sign's manual part (a hand configuration, a location or a motion)");
  return {};
}

}  // namespace zebc::sigml
