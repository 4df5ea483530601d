// Writing a SignDraft as Zebedee source.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "frontend/sigml/sign_model.h"

namespace zebc::sigml {
namespace {

std::string with_hand(std::string call, Hand h) {
  for (std::size_t at = call.find("$h"); at != std::string::npos; at = call.find("$h", at))
    call.replace(at, 2, hand_arg(h));
  return call;
}

// Components within 1e-9 of a whole number made whole, so that an axis
// direction turned by right angles is written as words.
Vec round_whole(Vec v) {
  auto snap = [](double c) { return std::fabs(c - std::round(c)) < 1e-9 ? std::round(c) : c; };
  return {snap(v.x), snap(v.y), snap(v.z)};
}

// A gloss inside a Zebedee string: quotes and backslashes escaped.
std::string quoted(const std::string& gloss) {
  std::string out;
  for (char c : gloss) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// The palm centre to the wrist is about 0.7 units, to the fingertips 1.4.
constexpr double kPalmToWrist = 0.7, kPalmToTips = 1.4;

// ` + <OUT | k>`: how far the hand reaches towards the body from its palm
// centre, given the way its fingers point (nothing for a hand flat to it).
std::string extent_text(const HandState& state) {
  if (!state.place || !state.place->body_out || !state.finger_dir || state.place->part.name != "PA") return "";
  const Vec out = state.place->body_out->unit();
  const double along = state.finger_dir->unit().dot(out);  // > 0: the wrist is towards the body
  const double k = along > 0 ? kPalmToWrist * along : -kPalmToTips * along;
  if (k < 0.1) return "";
  return fmt::format(" + <{} | {}>", direction_text(*state.place->body_out), number_text(k));
}

void write_transition(OriginText& out, const Step& step) {
  out.line(fmt::format("  TRANSITION({}) {{", number_text(step.transition.duration)), step.origin);
  if (step.transition.accel != 0) out.line(fmt::format("    Accel {}", number_text(step.transition.accel)), {});
  for (Hand h : {Hand::Strong, Hand::Weak}) {
    const auto& arc = step.transition.arc[static_cast<int>(h)];
    const HandState& state = step.posture.hand(h);
    if (!arc || arc->zero() || !state.place || !step.posture.is_active(h)) continue;
    out.line(fmt::format("    Arc {} : <{} | {}>", state.place->part.text(h), direction_text(arc->unit()),
                         number_text(arc->norm())),
             {});
  }
  out.line("  }", {});
}

// Where a hand's statement in `step` goes: the element that set it, unless
// the step's motion changed it since `before` (then the motion).
SourceRange statement_origin(const Step& step, const Step* before, Hand h, std::size_t field,
                             const std::vector<std::string>& lines) {
  const SourceRange set = step.posture.hand(h).origin[field];
  if (before != nullptr && before->posture.is_active(h)) {
    const HandState& was = before->posture.hand(h);
    const bool changed = hand_statements(was, h)[field] != lines;
    if (changed && was.origin[field] == set && step.origin.valid()) return step.origin;
  }
  return set.valid() ? set : step.origin;
}

void write_key_posture(OriginText& out, const Step& step, const Step* before) {
  out.line("", {});
  out.line(fmt::format("  KEY_POSTURE({}) {{  // {}", number_text(step.hold), step.comment), step.origin);
  for (Hand h : {Hand::Strong, Hand::Weak}) {
    if (!step.posture.is_active(h)) continue;
    const auto statements = hand_statements(step.posture.hand(h), h);
    for (std::size_t f = 0; f < kFieldCount; ++f) {
      const SourceRange from = statement_origin(step, before, h, f, statements[f]);
      for (const std::string& line : statements[f]) out.line("    " + line, from);
    }
  }
  out.line("  }", {});
}

// ` + <DIR | LENGTH>`, or nothing for a zero offset.
std::string offset_text(const Offset& o, Hand placed) {
  if (!o.bone_dir.empty()) {
    std::string dir = o.bone_dir;
    dir.replace(dir.find("$o"), 2, hand_arg(other(placed)));
    return fmt::format(" + <{} | {}>", dir, o.length.text());
  }
  if (o.dir.zero()) return "";
  return fmt::format(" + <{} | {}>", direction_text(o.dir), o.length.text());
}

}  // namespace

std::optional<Vec> palm_normal(const HandState& state) {
  if (!state.palm_dir) return std::nullopt;
  if (state.palm_absolute) return state.palm_dir;
  const Vec p{state.palm_dir->x, state.palm_dir->y, 0};
  if (p.zero()) return std::nullopt;  // reported when read (SigmlContradiction)
  if (!state.finger_dir) return p;
  const Vec e = state.finger_dir->unit();
  const double elevation = std::asin(std::clamp(e.y, -1.0, 1.0));
  const double bearing = std::atan2(e.x, e.z);
  // Pitch about x by -elevation, then yaw about y by the bearing.
  const Vec pitched{p.x, p.y * std::cos(elevation), -p.y * std::sin(elevation)};
  const Vec turned{pitched.x * std::cos(bearing) + pitched.z * std::sin(bearing), pitched.y,
                   -pitched.x * std::sin(bearing) + pitched.z * std::cos(bearing)};
  return round_whole(turned);
}

std::string HandSite::text(Hand h) const {
  if (phalanx > 0) return fmt::format("@{}({}, {})", name, hand_arg(h), phalanx);
  return fmt::format("@{}({})", name, hand_arg(h));
}

std::string Length::text() const {
  if (dep.empty()) return number_text(value);
  if (std::fabs(value - 1) < 1e-9) return fmt::format("[{}]", dep);
  return fmt::format("{} * [{}]", number_text(value), dep);
}

Point Point::mirrored() const {
  Point p = *this;
  if (p.side) p.side = p.side == 'l' ? 'r' : 'l';
  for (Offset& o : p.anchor) o.dir = o.dir.mirrored();
  for (Offset& o : p.offsets) o.dir = o.dir.mirrored();
  if (p.between) p.between = std::make_shared<const Point>(p.between->mirrored());
  return p;
}

std::string Point::anchor_text(Hand placed) const {
  std::string out = on_hand ? on_hand->text(other(placed))
                    : side  ? fmt::format("@{}({})", site, side)
                            : fmt::format("@{}", site);
  for (const Offset& o : anchor) out += offset_text(o, placed);
  return out;
}

// A place between two: `A + 0.5 * (B - A)`, then the offsets.
std::string Point::text(Hand placed) const {
  std::string out = anchor_text(placed);
  if (between) {
    const std::string a = anchor.empty() ? out : fmt::format("({})", out);
    const std::string b = between->anchor_text(placed);
    out += fmt::format(" + 0.5 * ({} - {})", b, a);
  }
  for (const Offset& o : offsets) out += offset_text(o, placed);
  return out;
}

std::array<std::vector<std::string>, kFieldCount> hand_statements(const HandState& state, Hand h) {
  std::array<std::vector<std::string>, kFieldCount> out;
  if (!state.shape.base.empty()) {
    auto& shape = out[static_cast<std::size_t>(Field::Shape)];
    shape.push_back(fmt::format("// {}", handshape_comment(state.shape)));
    for (const std::string& call : handshape_calls(state.shape)) shape.push_back(with_hand(call, h));
  }
  if (state.finger_dir)
    out[static_cast<std::size_t>(Field::FingerDir)].push_back(
        fmt::format("Orient DIR!palm({}) along {}", hand_arg(h), direction_text(*state.finger_dir)));
  if (auto n = palm_normal(state))
    out[static_cast<std::size_t>(Field::PalmDir)].push_back(
        fmt::format("Orient NRM!palm({}) along {}", hand_arg(h), direction_text(*n)));
  if (state.place)
    out[static_cast<std::size_t>(Field::Place)].push_back(fmt::format(
        "Place {} at {}{}", state.place->part.text(h), state.place->target.text(h), extent_text(state)));
  return out;
}

std::string posture_text(const Posture& p) {
  std::string out;
  for (Hand h : {Hand::Strong, Hand::Weak}) {
    if (!p.is_active(h)) continue;
    for (const std::vector<std::string>& lines : hand_statements(p.hand(h), h))
      for (const std::string& line : lines) out += line + "\n";
  }
  return out;
}

void OriginText::line(std::string s, SourceRange from) {
  text += s;
  text += '\n';
  line_origins.push_back(from);
}

OriginText zebedee_text(const SignDraft& draft, SourceRange sign) {
  OriginText out;
  for (const std::string& line : draft.header) out.line(line.empty() ? "//" : "// " + line, sign);
  out.line("", {});
  out.line(fmt::format("SEQUENCE \"{}\"", quoted(draft.gloss)), {});
  OriginText body;
  for (std::size_t i = 0; i < draft.steps.size(); ++i) {
    const Step& step = draft.steps[i];
    if (i > 0) write_transition(body, step);
    write_key_posture(body, step, i > 0 ? &draft.steps[i - 1] : nullptr);
  }
  // Only the dependencies the sign reads (an offset a later motion took back
  // is no longer there).
  for (const auto& [name, dep] : draft.deps)
    if (body.text.find(fmt::format("[{}]", name)) != std::string::npos)
      out.line(fmt::format("  DEP {} = {}  // {}", name, number_text(dep.first), dep.second), {});
  out.text += body.text;
  out.line_origins.insert(out.line_origins.end(), body.line_origins.begin(), body.line_origins.end());
  out.line(fmt::format("End \"{}\"", quoted(draft.gloss)), sign);
  return out;
}

}  // namespace zebc::sigml
