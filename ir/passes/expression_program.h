// The expression language's one evaluator: an IR expression compiled to a
// flat program, and the interpreter that gives its value and, when asked,
// its derivative with respect to the posture's DOFs. The solver evaluates
// its targets with it (backend/solver/ir_problem.cpp), the passes fold
// constants with it (expressions.h: fold_constant), and semantic analysis
// folds the operators it lowers with it, so each operator's arithmetic and
// derivative is written once, here.
//
// A program is postfix: every instruction's operands are earlier
// instructions (their slots), its result the last. The IR's expression DAG
// is expanded to a tree (a shared node is evaluated at each use). An
// instruction whose operands are all constant is executed while compiling,
// so an expression that reads nothing compiles to one constant and a
// program holds constants, leaves and the operations that vary with them.
// Leaves are what an expression reads of the body (sites, bone vectors);
// whoever evaluates supplies their values and Jacobians (Leaves), so the IR
// knows nothing of the skeleton.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "ir/ir.h"

namespace zebc::ir {

// An expression nested deeper than this (a TargetOf counts as a level) is
// malformed: the solver refuses it and it is no constant. Sema's trees are
// far shallower.
inline constexpr int kMaxExpressionDepth = 64;

// A value of the expression language: a number, or a 3-vector (direction,
// vector or point alike); which one is the instruction's `number`.
struct Value {
  double number = 0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
};

enum class Code : std::uint8_t {
  Constant,  // constants[a]
  Leaf,      // leaves[a], supplied by the caller
  VectorOf,  // <a, b, c> of numbers
  Scaled,    // <a | b>: the direction of vector a, of length b
  Add,       // a + b, numbers or vectors
  Sub,       // a - b, numbers or vectors
  Mul,       // a * b, numbers
  Scale,     // vector a times number b (`k * V` and `V * k` alike)
  Neg,       // -a
  Unit,      // a normalised: how the solver reads a Direction
};

struct Instruction {
  Code code = Code::Constant;
  bool number = false;       // the value is a number (else a vector)
  std::uint16_t jacobian = 0;  // the register its derivative is built in (0: the caller's matrix)
  std::uint32_t a = 0, b = 0, c = 0;  // operand slots; Constant, Leaf: the index
};

// How the expression is read.
enum class Reading : std::uint8_t {
  // The solver's: a TargetOf reads its constraint's target, and a value of
  // type Direction is made a unit vector (its derivative projected).
  Posture,
  // The passes', which only want constants: values as written, and
  // compiling stops at the first site, bone vector or TargetOf (no constant:
  // the program is left not well_formed).
  Constant,
};

struct Program {
  std::vector<Instruction> code;
  std::vector<Value> constants;
  std::vector<ExprId> leaves;  // the SiteValue or BoneVectorValue node each Leaf reads, in order
  std::uint16_t registers = 1;  // Jacobians the interpreter needs at once (Instruction::jacobian < registers)
  // False for an invalid id, nesting past kMaxExpressionDepth, or operands
  // an operator does not take (`leaves` then holds those read before); with
  // Reading::Constant, also for an expression that reads anything.
  bool well_formed = true;
  bool defined = true;  // false when a `<V | L>` was folded with no direction (V zero)
  // No constant vector other than zero is written in the expression (a
  // vector of numbers counts as one): it moves rigidly with what it reads.
  bool rigid = true;

  bool constant() const { return well_formed && code.size() == 1 && code[0].code == Code::Constant; }
};

Program compile(const Sign& sign, ExprId root, Reading reading);

// What a program's leaves read, supplied by the caller for each evaluation.
class Leaves {
 public:
  virtual Eigen::Vector3d value(std::uint32_t leaf) const = 0;
  // The value as its derivative is computed, and d(value)/d(posture) into
  // `jacobian` (3 x the posture's DOFs; sized by the callee).
  virtual Eigen::Vector3d value(std::uint32_t leaf, Eigen::Matrix3Xd& jacobian) const = 0;

 protected:
  ~Leaves() = default;
};

// The value of a well-formed program.
Value evaluate(const Program& program, const Leaves& leaves);
// The value and its Jacobian (3 x `dofs`, per the leaves' unit) into
// `jacobian`, exact in the columns `cols` (the others are left as they
// were). Allocates nothing once its per-thread scratch is sized.
Value evaluate(const Program& program, const Leaves& leaves, const std::vector<int>& cols, Eigen::Index dofs,
               Eigen::Matrix3Xd& jacobian);

// One instruction's value from its operands' values (a, b, c as the
// instruction names them; unused ones ignored): the operators' arithmetic,
// shared by the interpreter and the compiler's folding. Not for Constant,
// Leaf.
Value step(const Instruction& in, const Value& a, const Value& b, const Value& c);

}  // namespace zebc::ir
