#include "backend/solver/subproblems.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace zebc::solver {
namespace {
// No constraint yet (a DOF's first owner, a root's group).
constexpr std::size_t kNoConstraint = std::numeric_limits<std::size_t>::max();

// The root of `i` in a union-find forest over constraints, halving its path.
std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Per bone, the hand whose finger or thumb it belongs to (the bone lies in a
// sub-block of `hand_l`/`hand_r` other than the hand's entry, the wrist and
// palm), as that hand's block; none for every other bone.
skeleton::PerBone<skeleton::BlockId> finger_hand(const Model& model) {
  skeleton::PerBone<skeleton::BlockId> out(model.bone_name.size());
  for (const char* name : {"hand_l", "hand_r"}) {
    const auto hand = skeleton::find_block(model, name);
    if (!hand) continue;
    for (skeleton::BoneId b : model.bones()) {
      skeleton::BlockId below;
      for (skeleton::BlockId k = model.bone_block[b]; k.valid(); k = model.blocks[k].parent) {
        if (k == *hand) {
          if (below.valid() && below != model.blocks[*hand].entry) out[b] = *hand;
          break;
        }
        below = k;
      }
    }
  }
  return out;
}

void sort_unique(DofList& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
}  // namespace

std::vector<ConstraintGroup> split_problem(const Model& model, const Problem& problem, bool split,
                                           bool hold_references) {
  const std::size_t n = problem.constraints.size();
  const DofMask owned_mask = hold_references ? subject_dofs(model, problem) : DofMask();
  const DofMask* owned = hold_references ? &owned_mask : nullptr;
  if (!split || n <= 1) {
    ConstraintGroup all;
    all.constraints.resize(n);
    std::iota(all.constraints.begin(), all.constraints.end(), std::size_t{0});
    all.dofs = movable_dofs(model, problem, owned);
    return n == 0 ? std::vector<ConstraintGroup>{} : std::vector<ConstraintGroup>{all};
  }
  std::vector<DofList> dofs(n);
  for (std::size_t i = 0; i < n; ++i) dofs[i] = constraint_dofs(model, problem.constraints[i], owned);
  // Union-find over constraints sharing a DOF (through its first owner).
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  skeleton::PerDof<std::size_t> owner(model.dofs.size(), kNoConstraint);
  for (std::size_t i = 0; i < n; ++i) {
    for (skeleton::DofId k : dofs[i]) {
      std::size_t& o = owner[k];
      if (o == kNoConstraint) {
        o = i;
      } else {
        const std::size_t a = find_root(parent, o), b = find_root(parent, i);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<ConstraintGroup> groups;
  std::vector<std::size_t> group_of(n, kNoConstraint);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = find_root(parent, i);
    if (group_of[root] == kNoConstraint) {
      group_of[root] = groups.size();
      groups.emplace_back();
    }
    ConstraintGroup& g = groups[group_of[root]];
    g.constraints.push_back(i);
    g.dofs.insert(g.dofs.end(), dofs[i].begin(), dofs[i].end());
  }
  for (ConstraintGroup& g : groups) sort_unique(g.dofs);
  return groups;
}

namespace {

// Per constraint of a group: the finger stage it goes to (a hand block, or
// none for the arm), the DOFs it moves, and of those its own hand's fingers'.
struct HandAssignment {
  std::vector<skeleton::BlockId> hand;
  std::vector<DofList> dofs, finger_dofs;
};

skeleton::PerDof<skeleton::BlockId> dof_hands(const Model& model, const skeleton::PerBone<skeleton::BlockId>& hand_of) {
  skeleton::PerDof<skeleton::BlockId> dof_hand(model.dofs.size());
  for (skeleton::BoneId b : model.bones()) {
    for (skeleton::DofId k : model.bone_dofs[b]) dof_hand[k] = hand_of[b];
  }
  return dof_hand;
}

// A constraint on a finger goes to its hand's stage when its hand's finger
// DOFs alone can meet it.
HandAssignment assign_to_hands(const Model& model, const Problem& problem, const ConstraintGroup& group,
                               const DofMask* owned, const skeleton::PerBone<skeleton::BlockId>& hand_of) {
  const skeleton::PerDof<skeleton::BlockId> dof_hand = dof_hands(model, hand_of);
  const std::size_t n = group.constraints.size();
  HandAssignment a{std::vector<skeleton::BlockId>(n), std::vector<DofList>(n), std::vector<DofList>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const Constraint& c = problem.constraints[group.constraints[i]];
    a.dofs[i] = constraint_dofs(model, c, owned);
    if (!c.subject.bone.valid()) continue;
    const skeleton::BlockId h = hand_of[c.subject.bone];
    if (!h.valid()) continue;
    bool other_fingers = false;
    for (skeleton::DofId k : a.dofs[i]) {
      const skeleton::BlockId dh = dof_hand[k];
      if (dh == h) a.finger_dofs[i].push_back(k);
      other_fingers = other_fingers || (dh.valid() && dh != h);
    }
    // A Place that needs more than the fingers (a fingertip on the body, on
    // the other hand) is the arm's; so is anything reading the other hand's
    // fingers. An orientation is met by the fingers once the palm is placed.
    if (other_fingers || a.finger_dofs[i].empty()) continue;
    if (c.kind == ConstraintKind::Place && a.finger_dofs[i].size() < a.dofs[i].size()) continue;
    a.hand[i] = h;
  }
  return a;
}

// Whether the group orients the palm of `hand_block` by two vectors that
// are not parallel (DIR! and NRM!): the palm's whole frame is then set.
bool palm_framed(const Model& model, const Problem& problem, const ConstraintGroup& group, skeleton::BlockId hand) {
  const skeleton::BlockId palm_block = skeleton::entry_terminal(model.blocks, hand);
  std::vector<Eigen::Vector3d> palm_vectors;
  for (std::size_t ci : group.constraints) {
    const Constraint& c = problem.constraints[ci];
    if (c.kind != ConstraintKind::Place && c.subject.bone.valid() &&
        model.bone_block[c.subject.bone] == palm_block) {
      palm_vectors.push_back(c.subject.local);
    }
  }
  for (std::size_t a = 0; a < palm_vectors.size(); ++a) {
    for (std::size_t b = a + 1; b < palm_vectors.size(); ++b) {
      if (palm_vectors[a].cross(palm_vectors[b]).norm() > 0.5) return true;
    }
  }
  return false;
}

// Fingers aimed at world directions are met by the fingers alone only once
// the palm's whole frame is set: such a constraint is staged only if the
// palm is framed. Otherwise ([PLUIE]: fingers along DOWN + FWD, only the
// palm's normal given) the fingers themselves point the palm, and the group
// is one. A target that reads the hand (DIR!palm with the given NRM!palm's
// target substituted, [ARBRE]) follows the palm wherever the arm puts it.
void keep_framed(const Model& model, const Problem& problem, const ConstraintGroup& group,
                 const skeleton::PerBone<skeleton::BlockId>& hand_of, HandAssignment& a) {
  for (std::size_t i = 0; i < a.hand.size(); ++i) {
    if (!a.hand[i].valid()) continue;
    const skeleton::BlockId palm_block = skeleton::entry_terminal(model.blocks, a.hand[i]);
    const Constraint& fc = problem.constraints[group.constraints[i]];
    const bool reads_hand =
        fc.target.is_live() && std::any_of(fc.target.reads.begin(), fc.target.reads.end(), [&](skeleton::BoneId b) {
          return hand_of[b] == a.hand[i] || model.bone_block[b] == palm_block;
        });
    if (!reads_hand && !palm_framed(model, problem, group, a.hand[i])) a.hand[i] = skeleton::BlockId();
  }
}

// A finger constraint whose finger DOFs an arm constraint moves joins the
// arm (its finger would otherwise be moved again after the arm's stage).
void join_arm_moved(const Model& model, HandAssignment& a) {
  const std::size_t n = a.hand.size();
  for (bool changed = true; changed;) {
    changed = false;
    DofMask arm_moves(model.dofs.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (a.hand[i].valid()) continue;
      for (skeleton::DofId k : a.dofs[i]) arm_moves[k] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!a.hand[i].valid()) continue;
      if (std::any_of(a.finger_dofs[i].begin(), a.finger_dofs[i].end(),
                      [&](skeleton::DofId k) { return arm_moves[k] != 0; })) {
        a.hand[i] = skeleton::BlockId();
        changed = true;
      }
    }
  }
}

// The stages, the hands in the order their first constraint comes.
StagedGroup stages_of(const ConstraintGroup& group, const HandAssignment& a) {
  StagedGroup staged;
  std::vector<skeleton::BlockId> hand_stage;  // the hand of each stage in staged.hands
  for (std::size_t i = 0; i < a.hand.size(); ++i) {
    const std::size_t c = group.constraints[i];
    if (!a.hand[i].valid()) {
      staged.arm.constraints.push_back(c);
      staged.arm.dofs.insert(staged.arm.dofs.end(), a.dofs[i].begin(), a.dofs[i].end());
      continue;
    }
    auto at = std::find(hand_stage.begin(), hand_stage.end(), a.hand[i]);
    if (at == hand_stage.end()) {
      hand_stage.push_back(a.hand[i]);
      staged.hands.emplace_back();
      at = std::prev(hand_stage.end());
    }
    ConstraintGroup& g = staged.hands[static_cast<std::size_t>(at - hand_stage.begin())];
    g.constraints.push_back(c);
    g.dofs.insert(g.dofs.end(), a.finger_dofs[i].begin(), a.finger_dofs[i].end());
  }
  return staged;
}

}  // namespace

std::optional<StagedGroup> stage_hands(const Model& model, const Problem& problem, const ConstraintGroup& group,
                                       const DofMask* owned) {
  const skeleton::PerBone<skeleton::BlockId> hand_of = finger_hand(model);
  HandAssignment a = assign_to_hands(model, problem, group, owned, hand_of);
  keep_framed(model, problem, group, hand_of, a);
  join_arm_moved(model, a);
  StagedGroup staged = stages_of(group, a);
  if (staged.arm.constraints.empty() || staged.hands.empty()) return std::nullopt;
  sort_unique(staged.arm.dofs);
  for (ConstraintGroup& g : staged.hands) sort_unique(g.dofs);
  return staged;
}

}  // namespace zebc::solver
