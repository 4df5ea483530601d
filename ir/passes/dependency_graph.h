// The constraint-dependency graph of each key posture (docs/language.md section 7,
// docs/anatomy.md section 6.1, thesis chapter III 3.1).
//
// Edge C1 -> C2 when C1's target reads a value that C2 determines:
//   - a site (`SiteValue`) that C2 places (C2 is `Place` of exactly that site:
//     same name, side and phalanx);
//   - a bone vector (`BoneVectorValue`) that C2 orients *along* a direction
//     (exactly that vector: DIR/NRM, bone, side, phalanx).
// Exact match only [choice]: a site on a bone that C2 orients, or a vector of
// a bone whose site C2 places, does move, but by an amount only the solver
// knows, so such reads stay live instead of creating edges. `Orient ... _|_`
// determines no value and creates no edge. When two constraints determine the
// same value (a conflict or a repetition, reported by find_conflicts), the
// first in the key posture's order is the one read.
//
// For each key posture, order_constraints:
//   - orders KeyPosture::constraints from the nodes of out-degree 0: every
//     constraint comes after the constraints it reads; among the constraints
//     that are ready, the one listed first goes first, so the order is
//     deterministic and keeps the source order where nothing forces another;
//   - substitutes statically (copy on write: new expression nodes are
//     appended, shared ones are never modified, so a KEEP original and its
//     kept copy may read different things):
//       a read of a site placed by C2            -> TargetOf{C2}  (a point)
//       a read of a vector oriented along D by C2 -> D normalised, folded to
//         a ConstVector of type direction when D is constant, otherwise
//         TargetOf{C2} of type direction (TargetOf of an orientation means
//         its direction, normalised);
//   - fills `depends_on` (the distinct constraints read, by increasing id)
//     and `live`: the target, after substitution, still reads a site or a
//     bone vector, or reads the target of a live constraint (a live target
//     must be evaluated on the posture being solved);
//   - reports each cycle (a strongly connected set of constraints, or one that
//     reads its own subject) as one error Z0530 whose notes list every member
//     with its location and what it reads. Members of a cycle, and
//     constraints that read them, keep their targets unsubstituted and are
//     listed after the rest, in their previous order.
// Running it twice gives the same IR as running it once.
#pragma once

#include <vector>

#include "frontend/diagnostics/diagnostic.h"
#include "ir/ir.h"

namespace zebc::ir {

std::vector<diag::Diagnostic> order_constraints(Sign& sign);

}  // namespace zebc::ir
