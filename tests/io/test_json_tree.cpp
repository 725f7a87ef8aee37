// dismantle (src/io/json_tree.hpp): a JSON tree emptied from its leaves up, so that no
// array or object is destroyed with children (nlohmann::json allocates to destroy those).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/json_tree.hpp"

namespace undex {
namespace {

TEST(JsonTree, DismantleEmptiesEveryContainerFromTheLeavesUp) {
  nlohmann::json j = nlohmann::json::parse(R"({"a": [1, [2, {"b": [3, 4]}], {}], "c": {"d": {"e": "f"}}, "g": 5})");
  dismantle(j);
  EXPECT_TRUE(j.is_object());
  EXPECT_TRUE(j.empty());
  nlohmann::json list = nlohmann::json::parse("[[1, [2]], {\"x\": [3]}]");
  dismantle(list);
  EXPECT_TRUE(list.is_array());
  EXPECT_TRUE(list.empty());
  nlohmann::json scalar = 3.5;
  dismantle(scalar);
  EXPECT_EQ(scalar, 3.5) << "a scalar is left as it is";
}

}  // namespace
}  // namespace undex
