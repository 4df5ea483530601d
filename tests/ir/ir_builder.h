// Builds small IR signs by hand for the passes' unit tests: one fake source
// file where constraint i sits on line i + 1, so diagnostics' ranges can be
// checked.
#pragma once

#include <string>
#include <vector>

#include "frontend/source/source_manager.h"
#include "ir/ir.h"

namespace zebc::testing {

inline ir::SiteRef site(std::string name, ir::Side side = ir::Side::None, std::uint8_t phalanx = 0) {
  return {std::move(name), side, phalanx};
}
inline ir::BoneVectorRef dir(std::string bone, ir::Side side, std::uint8_t phalanx = 0) {
  return {ir::VectorKind::Dir, std::move(bone), side, phalanx};
}
inline ir::BoneVectorRef nrm(std::string bone, ir::Side side, std::uint8_t phalanx = 0) {
  return {ir::VectorKind::Nrm, std::move(bone), side, phalanx};
}
inline constexpr ir::Side L = ir::Side::Left;
inline constexpr ir::Side R = ir::Side::Right;

class SignBuilder {
 public:
  explicit SignBuilder(SourceManager& sources, std::string name = "test") {
    std::string text;
    for (int i = 0; i < 200; ++i) text += "constraint line\n";
    file_ = sources.add_file("test.zbd", text);
    sign.name = std::move(name);
    sign.key_postures.emplace_back();
  }

  // Starts the next key posture, joined to the previous one by a transition.
  std::size_t next_key_posture(double duration = 0) {
    sign.transitions.emplace_back();
    sign.key_postures.emplace_back();
    sign.key_postures.back().duration = duration;
    return sign.key_postures.size() - 1;
  }

  ir::ExprId number(double v, ir::Type t = ir::Type::Number) { return add({t, ir::ConstNumber{v}, {}}); }
  ir::ExprId vec(double x, double y, double z, ir::Type t = ir::Type::Vector) {
    return add({t, ir::ConstVector{{x, y, z}}, {}});
  }
  ir::ExprId direction(double x, double y, double z) { return vec(x, y, z, ir::Type::Direction); }
  ir::ExprId read(ir::SiteRef s) { return add({ir::Type::Point, ir::SiteValue{std::move(s)}, {}}); }
  ir::ExprId read(ir::BoneVectorRef v) { return add({ir::Type::BoneVector, ir::BoneVectorValue{std::move(v)}, {}}); }
  ir::ExprId plus(ir::ExprId a, ir::ExprId b, ir::Type t = ir::Type::Point) {
    return add({t, ir::Arith{ir::Op::Add, a, b}, {}});
  }
  ir::ExprId minus(ir::ExprId a, ir::ExprId b, ir::Type t = ir::Type::Point) {
    return add({t, ir::Arith{ir::Op::Sub, a, b}, {}});
  }
  ir::ExprId neg(ir::ExprId a, ir::Type t = ir::Type::Vector) { return add({t, ir::Arith{ir::Op::Neg, a, {}}, {}}); }
  ir::ExprId scaled(ir::ExprId v, ir::ExprId len) {
    return add({ir::Type::Vector, ir::Scaled{v, len}, {}});
  }

  ir::ConstraintId place(ir::SiteRef s, ir::ExprId target, ir::Scope scope = ir::Scope::Here) {
    return constrain(ir::ConstraintKind::Place, std::move(s), target, scope);
  }
  ir::ConstraintId along(ir::BoneVectorRef v, ir::ExprId target, ir::Scope scope = ir::Scope::Here) {
    return constrain(ir::ConstraintKind::OrientAlong, std::move(v), target, scope);
  }
  ir::ConstraintId perp(ir::BoneVectorRef v, ir::ExprId target, ir::Scope scope = ir::Scope::Here) {
    return constrain(ir::ConstraintKind::OrientPerp, std::move(v), target, scope);
  }

  // The range of the i-th constraint created (line i + 1 of the fake file).
  SourceRange line_range(std::size_t i) const {
    std::uint32_t begin = static_cast<std::uint32_t>(i * 16);
    return {file_, begin, begin + 10};
  }

  const ir::Constraint& operator[](ir::ConstraintId id) const { return sign.constraint(id); }
  const std::vector<ir::ConstraintId>& posture(std::size_t k) const { return sign.key_postures[k].constraints; }

  ir::Sign sign;

 private:
  ir::ExprId add(ir::Expr e) { return sign.exprs.push_back(std::move(e)); }

  ir::ConstraintId constrain(ir::ConstraintKind kind, std::variant<ir::SiteRef, ir::BoneVectorRef> subject,
                             ir::ExprId target, ir::Scope scope) {
    ir::Constraint c;
    c.kind = kind;
    c.scope = scope;
    c.subject = std::move(subject);
    c.target = target;
    c.range = line_range(sign.constraints.size());
    const ir::ConstraintId id = sign.constraints.push_back(std::move(c));
    sign.key_postures.back().constraints.push_back(id);
    return id;
  }

  FileId file_;
};

}  // namespace zebc::testing
