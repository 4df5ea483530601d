// The thesis' block algorithms on small hand-built hierarchies (Algorithme 1,
// the depth-first walk; Algorithme 2, the bone tree), and on the standard
// skeleton, where `spine -> arm` must join the thorax to the clavicle.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backend/skeleton/block_hierarchy.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using zebc::skeleton::BlockHierarchy;
using zebc::skeleton::BlockId;
using zebc::skeleton::BoneId;
using zebc::skeleton::build_bone_tree;
using zebc::skeleton::walk_blocks;

// Builds blocks by name: add(name, parent) then link with entry/exit/connect.
struct Builder {
  BlockHierarchy h;
  BlockId add(const std::string& name, BlockId parent = BlockId()) {
    const BlockId id(static_cast<int>(h.blocks.size()));
    h.blocks.push_back({});
    h.blocks.back().name = name;
    h.blocks.back().parent = parent;
    if (parent.valid()) h[parent].children.push_back(id);
    else h.root = id;
    return id;
  }
  void connect(BlockId from, BlockId to) {
    h[from].connections.push_back(to);
    h[to].antecedent = from;
  }
  std::vector<std::string> names(const std::vector<BlockId>& ids) const {
    std::vector<std::string> out;
    for (BlockId id : ids) out.push_back(h[id].name);
    return out;
  }
};

// R { A -> G { B1 -> B2 -> B3 } -> C }: G entered at B1, left from B2.
struct Sample : Builder {
  BlockId r, a, g, b1, b2, b3, c;
  Sample() {
    r = add("R");
    a = add("A", r);
    g = add("G", r);
    c = add("C", r);
    b1 = add("B1", g);
    b2 = add("B2", g);
    b3 = add("B3", g);
    h[r].entry = a;
    h[g].entry = b1;
    h[g].exit = b2;
    connect(a, g);
    connect(g, c);
    connect(b1, b2);
    connect(b2, b3);
  }
};

TEST(SkeletonBlocks, DepthFirstWalkHandlesTerminalsAndTheirConnectionsFirst) {
  Sample s;
  std::vector<BlockId> terminals, all;
  walk_blocks(s.h, s.r, [&](BlockId b) { terminals.push_back(b); }, [&](BlockId b) { all.push_back(b); });
  EXPECT_EQ(s.names(terminals), (std::vector<std::string>{"A", "B1", "B2", "B3", "C"}));
  // Each block after its entry's chain, the enclosing blocks last.
  EXPECT_EQ(s.names(all), (std::vector<std::string>{"A", "B1", "B2", "B3", "G", "C", "R"}));
}

TEST(SkeletonBlocks, BoneTreeLinksEachTerminalToItsAntecedentsExitTerminal) {
  Sample s;
  const auto tree = build_bone_tree(s.h);
  EXPECT_EQ(s.names(tree.node_block.items()), (std::vector<std::string>{"A", "B1", "B2", "B3", "C"}));
  // B1 (entry of G) hangs from A; C hangs from G's exit B2, not from B3.
  EXPECT_EQ(tree.node_parent.items(), (std::vector<BoneId>{BoneId(), BoneId{0}, BoneId{1}, BoneId{2}, BoneId{2}}));
}

TEST(SkeletonBlocks, NestedEntriesAreFollowedRecursively) {
  // R { P { Q { T1 -> T2 } } -> U }: the connection P -> U leaves from P's
  // exit Q, whose exit is T2; R is entered at P, P at Q, Q at T1.
  Builder b;
  const BlockId r = b.add("R"), p = b.add("P", r), u = b.add("U", r), q = b.add("Q", p);
  const BlockId t1 = b.add("T1", q), t2 = b.add("T2", q);
  b.h[r].entry = p;
  b.h[p].entry = q;
  b.h[p].exit = q;
  b.h[q].entry = t1;
  b.h[q].exit = t2;
  b.connect(t1, t2);
  b.connect(p, u);
  EXPECT_EQ(zebc::skeleton::entry_terminal(b.h, r), t1);
  EXPECT_EQ(zebc::skeleton::exit_terminal(b.h, p), t2);
  EXPECT_EQ(zebc::skeleton::antecedent_terminal(b.h, u), t2);
  EXPECT_FALSE(zebc::skeleton::antecedent_terminal(b.h, t1).valid());
  const auto tree = build_bone_tree(b.h);
  EXPECT_EQ(b.names(tree.node_block.items()), (std::vector<std::string>{"T1", "T2", "U"}));
  EXPECT_EQ(tree.node_parent.items(), (std::vector<BoneId>{BoneId(), BoneId{0}, BoneId{1}}));
}

TEST(SkeletonBlocks, StandardSkeletonJoinsTheRightBones) {
  const auto& m = zebc::testing::stdlib_skeleton();
  auto parent_of = [&](const char* bone) {
    return m.bone_name[m.parent(zebc::testing::bone_id(m, bone))];
  };
  EXPECT_EQ(parent_of("clavicle_r"), "thorax");  // spine -> arm: the spine's exit (thorax) to the clavicle
  EXPECT_EQ(parent_of("clavicle_l"), "thorax");
  EXPECT_EQ(parent_of("neck"), "thorax");        // trunk -> neck
  EXPECT_EQ(parent_of("elbow_l"), "shoulder_l"); // shoulder complex -> elbow: its exit
  EXPECT_EQ(parent_of("wrist_r"), "elbow_r");    // arm -> hand
  EXPECT_EQ(parent_of("index_1_l"), "wrist_l");
  EXPECT_EQ(parent_of("scaphoid_l"), "wrist_l");
  EXPECT_EQ(parent_of("thumb_1_l"), "trapezium_l");  // CMC complex -> metacarpal: its exit
  EXPECT_EQ(m.bone_name[zebc::skeleton::BoneId{0}], "belly");
}

}  // namespace
