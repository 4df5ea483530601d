// Typed indices into the skeleton model's flat arrays: zebc::Index, the id
// of the AST and the IR too (docs/architecture.md, "Conventions"). An id is
// a small value, never a pointer: a model can be copied or shared across
// threads and its ids stay valid. Default-constructed, an id is none.
#pragma once

#include "frontend/source/index.h"
#include "frontend/source/indexed_vector.h"
#include "ir/kinds.h"

namespace zebc::skeleton {

using BlockId = Index<struct BlockTag>;  // a block of the hierarchy (terminal or not)
using BoneId = Index<struct BoneTag>;    // a node of the bone tree (one per terminal block)
using DofId = Index<struct DofTag>;      // an entry of the posture vector
using SiteId = Index<struct SiteTag>;    // a body site
using RangeId = Index<struct RangeTag>;  // a dynamic range
using DistributionId = Index<struct DistributionTag>;

// The model's tables, addressed by their ids: bone_name[bone], dofs[dof].
template <class T>
using PerBone = IndexedVector<BoneTag, T>;
template <class T>
using PerDof = IndexedVector<DofTag, T>;
using DofRange = IndexRange<DofTag>;  // the DOFs of a bone, consecutive in the posture

// Which side of the body an element belongs to (the language's sides).
using Side = ir::Side;

}  // namespace zebc::skeleton
