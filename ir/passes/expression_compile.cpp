// compile(): an IR expression to its flat program (expression_program.h),
// folding constants as it goes and choosing where each derivative is built.
#include <algorithm>
#include <cmath>
#include <optional>

#include "ir/passes/expression_program.h"
#include "frontend/source/overloaded.h"
#include "ir/passes/expressions.h"

namespace zebc::ir {
namespace {


using Slot = std::optional<std::uint32_t>;  // nullopt: malformed

class Compiler {
 public:
  Compiler(const Sign& sign, Reading reading) : sign_(sign), reading_(reading) {}

  Program run(ExprId root) {
    if (!emit(root, 0)) {
      program_.well_formed = false;
    } else {
      allocate_registers();
    }
    return std::move(program_);
  }

 private:
  // Emits the tree of `id`, operands first; its value's slot.
  Slot emit(ExprId id, int depth) {
    if (!sign_.exprs.contains(id) || depth > kMaxExpressionDepth) return std::nullopt;
    const Expr& e = sign_.expr(id);
    Slot s = std::visit(Overloaded{
                            [&](const ConstNumber& n) { return constant(true, Value{n.value, {}}); },
                            [&](const ConstVector& v) {
                              if (v.value[0] != 0 || v.value[1] != 0 || v.value[2] != 0) program_.rigid = false;
                              return constant(false, Value{0, {v.value[0], v.value[1], v.value[2]}});
                            },
                            [&](const SiteValue&) { return leaf(id); },
                            [&](const BoneVectorValue&) { return leaf(id); },
                            [&](const TargetOf& t) { return target_of(id, t, depth); },
                            [&](const VectorOf& v) { return vector_of(v, depth); },
                            [&](const Scaled& v) { return scaled(v, depth); },
                            [&](const Arith& a) { return arith(a, depth); },
                        },
                        e.node);
    if (s && reading_ == Reading::Posture && e.type == Type::Direction && !program_.code[*s].number)
      s = push({Code::Unit, false, 0, *s}, 1);
    return s;
  }

  Slot target_of(ExprId id, const TargetOf& t, int depth) {
    if (reading_ == Reading::Constant) return leaf(id);  // reads another target: no constant
    if (!sign_.constraints.contains(t.constraint)) return std::nullopt;
    return emit(sign_.constraint(t.constraint).target, depth + 1);
  }

  Slot vector_of(const VectorOf& v, int depth) {
    program_.rigid = false;
    Slot x = emit(v.x, depth + 1);
    Slot y = x ? emit(v.y, depth + 1) : x;
    Slot z = y ? emit(v.z, depth + 1) : y;
    if (!z || !is_number(*x) || !is_number(*y) || !is_number(*z)) return std::nullopt;
    return push({Code::VectorOf, false, 0, *x, *y, *z}, 3);
  }

  Slot scaled(const Scaled& v, int depth) {
    Slot vec = emit(v.vector, depth + 1);
    Slot len = vec ? emit(v.length, depth + 1) : vec;
    if (!len || is_number(*vec) || !is_number(*len)) return std::nullopt;
    return push({Code::Scaled, false, 0, *vec, *len}, 2);
  }

  Slot arith(const Arith& a, int depth) {
    Slot lhs = emit(a.lhs, depth + 1);
    if (!lhs) return std::nullopt;
    if (a.op == Op::Neg) return push({Code::Neg, is_number(*lhs), 0, *lhs}, 1);
    Slot rhs = emit(a.rhs, depth + 1);
    if (!rhs) return std::nullopt;
    const bool ln = is_number(*lhs), rn = is_number(*rhs);
    switch (a.op) {
      case Op::Add:
      case Op::Sub:
        if (ln != rn) return std::nullopt;
        return push({a.op == Op::Add ? Code::Add : Code::Sub, ln, 0, *lhs, *rhs}, 2);
      case Op::Mul:
        if (ln && rn) return push({Code::Mul, true, 0, *lhs, *rhs}, 2);
        if (ln) return push({Code::Scale, false, 0, *rhs, *lhs}, 2);
        if (rn) return push({Code::Scale, false, 0, *lhs, *rhs}, 2);
        return std::nullopt;  // vector * vector is not Zebedee
      case Op::Neg: break;
    }
    return std::nullopt;
  }

  bool is_number(std::uint32_t slot) const { return program_.code[slot].number; }

  Slot constant(bool number, const Value& v) {
    program_.constants.push_back(v);
    return append({Code::Constant, number, 0, static_cast<std::uint32_t>(program_.constants.size() - 1)});
  }

  Slot leaf(ExprId id) {
    if (reading_ == Reading::Constant) return std::nullopt;  // no constant: nothing more to compile
    program_.leaves.push_back(id);
    return append({Code::Leaf, false, 0, static_cast<std::uint32_t>(program_.leaves.size() - 1)});
  }

  Slot append(const Instruction& in) {
    program_.code.push_back(in);
    return static_cast<std::uint32_t>(program_.code.size() - 1);
  }

  // Appends an operation on `arity` operands; executed now when they are
  // all constants, which are then the last instructions (each constant
  // subtree folded to one), replaced by its value.
  Slot push(const Instruction& in, std::size_t arity) {
    const std::uint32_t ops[3] = {in.a, in.b, in.c};
    for (std::size_t i = 0; i < arity; ++i) {
      if (program_.code[ops[i]].code != Code::Constant) return append(in);
    }
    const Value none;
    const Value* v[3] = {&none, &none, &none};
    for (std::size_t i = 0; i < arity; ++i) v[i] = &program_.constants[program_.code[ops[i]].a];
    if (in.code == Code::Scaled && !normalised(Vec3{v[0]->vector.x(), v[0]->vector.y(), v[0]->vector.z()}))
      program_.defined = false;
    const Value folded = step(in, *v[0], *v[1], *v[2]);
    program_.code.resize(program_.code.size() - arity);
    program_.constants.resize(program_.constants.size() - arity);
    return constant(in.number, folded);
  }

  // Where each derivative is built, from the result down: in its user's
  // register when the user updates it in place (a sum with a constant, a
  // negation, a scaling, a normalisation), in a fresh one above the
  // registers in use when the user reads two (both terms of a sum vary, the
  // vector of `<V | L>`).
  void allocate_registers() {
    std::vector<std::uint16_t> next(program_.code.size(), 1);
    auto varies = [&](std::uint32_t s) { return program_.code[s].code != Code::Constant; };
    auto give = [&](std::uint32_t s, std::uint16_t reg, std::uint16_t above) {
      program_.code[s].jacobian = reg;
      next[s] = above;
      program_.registers = std::max(program_.registers, above);
    };
    for (std::size_t i = program_.code.size(); i-- > 0;) {
      const Instruction& in = program_.code[i];
      const std::uint16_t r = in.jacobian, n = next[i];
      switch (in.code) {
        case Code::Scaled: give(in.a, n, static_cast<std::uint16_t>(n + 1)); break;
        case Code::Add:
        case Code::Sub:
          if (varies(in.a) && varies(in.b)) {
            give(in.a, r, n);
            give(in.b, n, static_cast<std::uint16_t>(n + 1));
          } else {
            give(varies(in.a) ? in.a : in.b, r, n);
          }
          break;
        case Code::Scale:
        case Code::Neg:
        case Code::Unit: give(in.a, r, n); break;
        default: break;
      }
    }
  }

  const Sign& sign_;
  Reading reading_;
  Program program_;
};

}  // namespace

Program compile(const Sign& sign, ExprId root, Reading reading) { return Compiler(sign, reading).run(root); }

}  // namespace zebc::ir
