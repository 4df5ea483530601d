#include "ir/passes/keep_propagation.h"

#include <algorithm>
#include <set>
#include <string>

#include "ir/passes/names.h"

namespace zebc::ir {
namespace {
bool listed(const std::vector<ConstraintId>& ids, ConstraintId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}
}  // namespace

std::vector<diag::Diagnostic> propagate_keeps(Sign& sign) {
  for (std::size_t k = 0; k + 1 < sign.key_postures.size(); ++k) {
    // What key posture k+1 constrains itself, and what it already keeps
    // (from an earlier run of this pass).
    std::set<std::string> replaced;
    std::set<ConstraintId> already_kept;
    for (ConstraintId id : sign.key_postures[k + 1].constraints) {
      if (!sign.constraints.contains(id)) continue;
      const Constraint& c = sign.constraint(id);
      if (c.scope == Scope::Kept) {
        already_kept.insert(c.origin);
        continue;
      }
      replaced.insert(subject_key(c.subject));
    }

    std::vector<ConstraintId> copies;
    // Index loop: push_back below may reallocate sign.constraints.
    const std::vector<ConstraintId> here = sign.key_postures[k].constraints;
    for (ConstraintId id : here) {
      if (!sign.constraints.contains(id)) continue;
      if (sign.constraint(id).scope != Scope::Keep) continue;
      if (replaced.count(subject_key(sign.constraint(id).subject))) continue;
      if (k < sign.transitions.size() && !listed(sign.transitions[k].kept, id))
        sign.transitions[k].kept.push_back(id);
      if (already_kept.count(id)) continue;
      Constraint copy = sign.constraint(id);
      copy.scope = Scope::Kept;
      copy.origin = id;
      copy.depends_on.clear();
      copy.live = false;
      copies.push_back(sign.constraints.push_back(std::move(copy)));
    }
    auto& next = sign.key_postures[k + 1].constraints;
    next.insert(next.begin(), copies.begin(), copies.end());
  }
  return {};
}

}  // namespace zebc::ir
