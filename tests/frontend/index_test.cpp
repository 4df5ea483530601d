// The typed index and the vector it addresses (frontend/source/index.h,
// indexed_vector.h): what the AST, the IR and the skeleton model's tables
// are built on.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frontend/source/index.h"
#include "frontend/source/indexed_vector.h"

namespace zebc {
namespace {

using FruitId = Index<struct FruitTag>;
using Fruits = IndexedVector<struct FruitTag, std::string>;

TEST(Index, ADefaultIndexIsNoneAndZeroIsValid) {
  EXPECT_FALSE(FruitId{}.valid());
  EXPECT_EQ(FruitId{}.index, FruitId::kNone);
  EXPECT_TRUE(FruitId{0}.valid());
  EXPECT_LT(FruitId{1}, FruitId{2});
  EXPECT_LT(FruitId{2}, FruitId{});  // none sorts after every valid index
}

TEST(IndexedVector, PushBackAnswersTheNewElementsIdAndTheIdReadsIt) {
  Fruits fruits;
  const FruitId apple = fruits.push_back("apple");
  const FruitId pear = fruits.emplace_back(4, 'p');
  EXPECT_EQ(apple, FruitId{0});
  EXPECT_EQ(pear, FruitId{1});
  EXPECT_EQ(fruits[apple], "apple");
  EXPECT_EQ(fruits[pear], "pppp");
  fruits[apple] = "quince";
  EXPECT_EQ(fruits[apple], "quince");
  EXPECT_EQ(fruits.size(), 2u);
  EXPECT_EQ(fruits.back(), "pppp");
}

TEST(IndexedVector, ContainsItsIdsButNotNoneNorAnIdPastTheEnd) {
  const Fruits fruits(3, "fig");
  EXPECT_TRUE(fruits.contains(FruitId{2}));
  EXPECT_FALSE(fruits.contains(FruitId{3}));
  EXPECT_FALSE(fruits.contains(FruitId{}));
  EXPECT_FALSE(Fruits().contains(FruitId{0}));
}

TEST(IndexedVector, IdsEnumerateTheElementsInOrderAsIterationDoes) {
  Fruits fruits;
  for (const char* name : {"apple", "pear", "plum"}) fruits.push_back(name);
  std::vector<std::string> by_id, by_value;
  for (FruitId id : fruits.ids()) by_id.push_back(fruits[id]);
  for (const std::string& name : fruits) by_value.push_back(name);
  EXPECT_EQ(by_id, (std::vector<std::string>{"apple", "pear", "plum"}));
  EXPECT_EQ(by_value, by_id);
  EXPECT_EQ(fruits.items(), by_id);
  EXPECT_EQ(fruits.ids().size(), 3u);
  EXPECT_TRUE(Fruits().ids().empty());
}

TEST(IndexedVector, AVectorOfBoolsIsWritableThroughItsIds) {
  IndexedVector<struct FruitTag, bool> ripe(2, false);
  ripe[FruitId{1}] = true;
  EXPECT_FALSE(ripe[FruitId{0}]);
  EXPECT_TRUE(ripe[FruitId{1}]);
}

TEST(IndexRange, ASliceHasItsIdsInOrderAndKnowsWhatItContains) {
  const IndexRange<struct FruitTag> slice(FruitId{3}, FruitId{6});
  std::vector<FruitId> ids(slice.begin(), slice.end());
  EXPECT_EQ(ids, (std::vector<FruitId>{FruitId{3}, FruitId{4}, FruitId{5}}));
  EXPECT_EQ(slice.size(), 3u);
  EXPECT_EQ(slice[1], FruitId{4});
  EXPECT_TRUE(slice.contains(FruitId{5}));
  EXPECT_FALSE(slice.contains(FruitId{6}));
  EXPECT_FALSE(slice.contains(FruitId{}));
  EXPECT_TRUE(IndexRange<struct FruitTag>(FruitId{2}, FruitId{2}).empty());
}

}  // namespace
}  // namespace zebc
