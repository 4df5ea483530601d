#include "backend/skeleton/block_hierarchy.h"

namespace zebc::skeleton {

void walk_blocks(const BlockHierarchy& h, BlockId start,
                 const std::function<void(BlockId)>& on_terminal,
                 const std::function<void(BlockId)>& on_block) {
  const Block& current = h[start];
  // A non-terminal block is entered through its entry sub-block.
  if (current.entry.valid()) {
    walk_blocks(h, current.entry, on_terminal, on_block);
  } else if (on_terminal) {
    on_terminal(start);
  }
  if (on_block) on_block(start);
  for (BlockId next : current.connections) walk_blocks(h, next, on_terminal, on_block);
}

BlockId entry_terminal(const BlockHierarchy& h, BlockId b) {
  while (b.valid() && !h[b].terminal()) b = h[b].entry;
  return b;
}

BlockId exit_terminal(const BlockHierarchy& h, BlockId b) {
  while (b.valid() && !h[b].terminal()) b = h[b].exit;
  return b;
}

BlockId antecedent_terminal(const BlockHierarchy& h, BlockId terminal) {
  BlockId b = terminal;
  while (b.valid()) {
    const Block& block = h[b];
    if (block.antecedent.valid()) return exit_terminal(h, block.antecedent);
    // No sibling leads here: the physical link comes from the enclosing block,
    // which is only possible for its entry sub-block.
    if (!block.parent.valid() || h[block.parent].entry != b) return BlockId();
    b = block.parent;
  }
  return BlockId();
}

namespace {
// Construire_Arbre: one node per terminal, linked to its antecedent's node.
void build(const BlockHierarchy& h, BlockId current, BoneTree& tree, IndexedVector<BlockTag, BoneId>& lookup) {
  const Block& block = h[current];
  if (block.entry.valid()) {
    build(h, block.entry, tree, lookup);
  } else {
    const BoneId node = tree.node_block.push_back(current);
    const BlockId before = antecedent_terminal(h, current);
    tree.node_parent.push_back(before.valid() ? lookup[before] : BoneId());
    lookup[current] = node;
  }
  for (BlockId next : block.connections) build(h, next, tree, lookup);
}
}  // namespace

BoneTree build_bone_tree(const BlockHierarchy& h) {
  BoneTree tree;
  if (!h.root.valid()) return tree;
  IndexedVector<BlockTag, BoneId> lookup(h.blocks.size());
  build(h, h.root, tree, lookup);
  return tree;
}

}  // namespace zebc::skeleton
