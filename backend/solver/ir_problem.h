// From the IR to a solver Problem (issue 6, first integration): the
// constraints of one ir::KeyPosture, in its dependency order, with subjects
// mapped to the skeleton's sites and bone vectors through
// skeleton::language_key / find_site / find_bone_vector, and each target
// compiled once to an expression program (ir/passes/expression_program.h)
// whose leaves are the skeleton's sites and bone vectors:
//  - an expression reading nothing of the body compiles to one constant, a
//    fixed target;
//  - exactly a site (`@T_TIP(r)`) or a bone vector (`NRM!palm(l)`) becomes a
//    live, differentiated target (both ends of a contact move);
//  - anything else (`@PA(r) + <FWD | small>`, a TargetOf, arithmetic on
//    live reads) becomes a live expression, its program interpreted on the
//    current posture (value and Jacobian) at every descent iteration;
//    TargetOf reads the target of the constraint it names (static
//    substitution, docs/language.md section 7).
// Scope Kept constraints are included like the others (a KEEP in force).
#pragma once

#include <string>
#include <vector>

#include "backend/skeleton/model.h"
#include "backend/solver/problem.h"
#include "ir/ir.h"

namespace zebc::solver {

struct IrMappingError {
  ir::ConstraintId constraint;
  std::string message;  // e.g. "no site `XYZ(r)` in the skeleton"
};

struct IrProblem {
  Problem problem;                      // constraints in the key posture's order
  std::vector<ir::ConstraintId> ids;    // problem.constraints[i] comes from ids[i]
  std::vector<IrMappingError> errors;   // constraints that could not be mapped (left out)
};

IrProblem problem_from_key_posture(const Model& model, const ir::Sign& sign, const ir::KeyPosture& key);

// The canonical skeleton spelling of an IR site / bone vector ("PA(r)", "index(l,3)").
std::string skeleton_key(const ir::SiteRef& site);
std::string skeleton_key(const ir::BoneVectorRef& vector);

}  // namespace zebc::solver
