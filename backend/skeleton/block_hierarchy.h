// The thesis' functional blocks (docs/anatomy.md section 1; thesis chapter II 2.1):
// a hierarchy of nested blocks, terminal ones being real bones, with oriented
// horizontal connections between siblings and, in every non-terminal block, an
// entry and/or exit sub-block through which connections reach the bones.
//
// `walk_blocks` is Algorithme 1 (depth-first walk, terminals and their
// connections first); `build_bone_tree` is Algorithme 2 (one node per
// terminal, an edge to the terminal's antecedent), whose node order is the
// depth-first, parents-before-children order of the runtime model.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backend/skeleton/ids.h"

namespace zebc::skeleton {

struct Block {
  std::string name;
  std::string summary;
  int level = 0;
  bool conscious = false;
  Side side = Side::None;
  BlockId parent;                     // containment (vertical relation); none for the root
  std::vector<BlockId> children;      // sub-blocks, in file order
  BlockId entry;                      // non-terminal: the sub-block connections enter by
  BlockId exit;                       // non-terminal: the sub-block connections leave from
  std::vector<BlockId> connections;   // successors among the siblings (horizontal relation)
  BlockId antecedent;                 // the sibling whose connection leads here, if any

  bool terminal() const { return children.empty(); }
};

struct BlockHierarchy {
  IndexedVector<BlockTag, Block> blocks;
  BlockId root;

  const Block& operator[](BlockId id) const { return blocks[id]; }
  Block& operator[](BlockId id) { return blocks[id]; }
};

// Algorithme 1: visits `start` and, recursively, what it leads to. A
// non-terminal block is entered through its entry sub-block; `on_terminal`
// runs for each terminal, then `on_block` for every block (terminal or not),
// then the block's connections are walked.
void walk_blocks(const BlockHierarchy& h, BlockId start,
                 const std::function<void(BlockId)>& on_terminal,
                 const std::function<void(BlockId)>& on_block);

// The terminal a connection physically reaches when it enters `b`
// (recursively through entries) or leaves it (through exits); none if a
// non-terminal on the way names no entry (exit).
BlockId entry_terminal(const BlockHierarchy& h, BlockId b);
BlockId exit_terminal(const BlockHierarchy& h, BlockId b);

// The terminal whose joint a terminal block hangs from: the exit terminal of
// its antecedent, or, for an entry sub-block without antecedent, its parent's
// antecedent terminal (recursively). None for the root's entry terminal.
BlockId antecedent_terminal(const BlockHierarchy& h, BlockId terminal);

// Algorithme 2: the classic bone tree, one bone per node. node_block[b] is
// the terminal block of bone b; node_parent[b] < b is its parent (none for
// the root).
struct BoneTree {
  PerBone<BlockId> node_block;
  PerBone<BoneId> node_parent;
};
BoneTree build_bone_tree(const BlockHierarchy& h);

}  // namespace zebc::skeleton
