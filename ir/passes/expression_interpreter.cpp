// The interpreter of expression programs (expression_program.h): values,
// and derivatives built in registers. Runs in the solver's inner loop.
#include <algorithm>

#include "ir/passes/expression_program.h"

namespace zebc::ir {
namespace {

// Per thread (a program is shared read-only by the solver's threads); sized
// once, so that an evaluation allocates nothing.
std::vector<Value>& slots(std::size_t n) {
  thread_local std::vector<Value> values;
  if (values.size() < n) values.resize(n);
  return values;
}

// The registers of one evaluation: 0 is the caller's matrix, the others
// per-thread scratch of the same size.
class Registers {
 public:
  Registers(std::uint16_t count, Eigen::Index dofs, Eigen::Matrix3Xd& out) : out_(out) {
    thread_local std::vector<Eigen::Matrix3Xd> pool;
    if (pool.size() < count) pool.resize(count);
    for (std::uint16_t r = 1; r < count; ++r) {
      if (pool[r].cols() != dofs) pool[r].setZero(3, dofs);
    }
    if (out.cols() != dofs) out.setZero(3, dofs);
    pool_ = &pool;
  }
  Eigen::Matrix3Xd& operator[](std::uint16_t r) const { return r == 0 ? out_ : (*pool_)[r]; }

 private:
  Eigen::Matrix3Xd& out_;
  std::vector<Eigen::Matrix3Xd>* pool_ = nullptr;
};

// d(in)/d(posture) in the columns `cols`, from its operands' derivatives
// (already in the registers compile() chose) and values. Numbers never vary
// (every leaf is a vector), so only vectors carry a derivative.
void derive(const Program& p, const Instruction& in, const std::vector<Value>& v, const std::vector<int>& cols,
            const Registers& regs) {
  Eigen::Matrix3Xd& jac = regs[in.jacobian];
  auto varies = [&](std::uint32_t s) { return p.code[s].code != Code::Constant; };
  switch (in.code) {
    case Code::Add:
    case Code::Sub: {
      const bool both = varies(in.a) && varies(in.b);
      const Eigen::Matrix3Xd& jb = regs[p.code[in.b].jacobian];
      if (in.code == Code::Add && both) {
        for (int k : cols) jac.col(k) += jb.col(k);
      } else if (in.code == Code::Sub && both) {
        for (int k : cols) jac.col(k) -= jb.col(k);
      } else if (in.code == Code::Sub && !varies(in.a)) {
        for (int k : cols) jac.col(k) = -jac.col(k);
      }
      break;
    }
    case Code::Scale:
      for (int k : cols) jac.col(k) *= v[in.b].number;
      break;
    case Code::Neg:
      for (int k : cols) jac.col(k) = -jac.col(k);
      break;
    case Code::Scaled: {
      const Eigen::Matrix3Xd& dj = regs[p.code[in.a].jacobian];
      const Eigen::Vector3d& dir = v[in.a].vector;
      const double len = v[in.b].number;
      const double norm = dir.norm();
      if (norm > 0) {
        const Eigen::Vector3d u = dir / norm;
        const Eigen::Matrix3d project = (len / norm) * (Eigen::Matrix3d::Identity() - u * u.transpose());
        for (int k : cols) jac.col(k).noalias() = project * dj.col(k);
      } else {
        for (int k : cols) jac.col(k).setZero();
      }
      break;
    }
    case Code::Unit: {
      const double norm = v[in.a].vector.norm();
      if (norm > 0) {
        const Eigen::Vector3d u = v[in.a].vector / norm;
        const Eigen::Matrix3d project = (Eigen::Matrix3d::Identity() - u * u.transpose()) / norm;
        // In place, column by column: each column only reads itself.
        for (int k : cols) jac.col(k) = project * jac.col(k).eval();
      }
      break;
    }
    default: break;  // Constant, Leaf: set where they are read; Mul, VectorOf: numbers, constant
  }
}

}  // namespace

Value step(const Instruction& in, const Value& a, const Value& b, const Value& c) {
  Value v;
  switch (in.code) {
    case Code::VectorOf: v.vector = Eigen::Vector3d(a.number, b.number, c.number); break;
    case Code::Scaled:
      v.vector = a.vector.norm() > 0 ? Eigen::Vector3d(a.vector.normalized() * b.number) : Eigen::Vector3d::Zero();
      break;
    case Code::Add:
      if (in.number) v.number = a.number + b.number;
      else v.vector = a.vector + b.vector;
      break;
    case Code::Sub:
      if (in.number) v.number = a.number - b.number;
      else v.vector = a.vector - b.vector;
      break;
    case Code::Mul: v.number = a.number * b.number; break;
    case Code::Scale: v.vector = a.vector * b.number; break;
    case Code::Neg:
      v.number = -a.number;
      v.vector = -a.vector;
      break;
    case Code::Unit:
      v.vector = a.vector;
      if (v.vector.norm() > 0) v.vector.normalize();
      break;
    case Code::Constant:
    case Code::Leaf: break;
  }
  return v;
}

namespace {

// The one walk over a program, for the value alone and for the value with
// its Jacobian: `leaf(in)` reads a leaf's value, `after(in, v)` follows each
// operation (its derivative, or nothing).
template <class Leaf, class After>
Value run(const Program& p, Leaf leaf, After after) {
  std::vector<Value>& v = slots(p.code.size());
  for (std::size_t i = 0; i < p.code.size(); ++i) {
    const Instruction& in = p.code[i];
    if (in.code == Code::Constant) {
      v[i] = p.constants[in.a];
    } else if (in.code == Code::Leaf) {
      v[i].vector = leaf(in);
    } else {
      v[i] = step(in, v[in.a], v[in.b], v[in.c]);
      after(in, v);
    }
  }
  return v[p.code.size() - 1];
}

}  // namespace

Value evaluate(const Program& p, const Leaves& leaves) {
  return run(
      p, [&](const Instruction& in) { return leaves.value(in.a); }, [](const Instruction&, std::vector<Value>&) {});
}

Value evaluate(const Program& p, const Leaves& leaves, const std::vector<int>& cols, Eigen::Index dofs,
               Eigen::Matrix3Xd& jacobian) {
  const Registers regs(p.registers, dofs, jacobian);
  const Value value = run(
      p, [&](const Instruction& in) { return leaves.value(in.a, regs[in.jacobian]); },
      [&](const Instruction& in, std::vector<Value>& v) { derive(p, in, v, cols, regs); });
  // A constant: no derivative.
  if (p.code.size() == 1 && p.code[0].code == Code::Constant) {
    for (int k : cols) jacobian.col(k).setZero();
  }
  return value;
}

}  // namespace zebc::ir
