// parseJson (issue 20): the one parser of users' JSON, with its depth limit.
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"

namespace wb {
namespace {

std::string nested(int depth) { return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'); }

std::string errorOf(const std::string& text) {
  try {
    parseJson(text, "r.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JsonInput, SixtyFourLevelsAreAccepted) {
  nlohmann::json j = parseJson(nested(64), "r.json");
  int depth = 0;
  for (const nlohmann::json* v = &j; v && v->is_array(); v = v->empty() ? nullptr : &(*v)[0]) ++depth;
  EXPECT_EQ(depth, 64);
  // Objects count the same as arrays: 63 arrays around one object.
  EXPECT_NO_THROW(parseJson(std::string(63, '[') + "{\"a\": 1}" + std::string(63, ']'), "r.json"));
}

TEST(JsonInput, DeeperIsOneClearLine) {
  EXPECT_EQ(errorOf(nested(65)), "r.json: JSON nested deeper than 64 levels");
  EXPECT_EQ(errorOf(std::string(64, '[') + "{\"a\": 1}" + std::string(64, ']')),
            "r.json: JSON nested deeper than 64 levels");
  // What crashed the CLI (exit 139): a value nested 100,000 deep inside a recipe.
  EXPECT_EQ(errorOf(R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": )" + nested(100000) + "}]}"),
            "r.json: JSON nested deeper than 64 levels");
}

TEST(JsonInput, InvalidJsonNamesTheSource) {
  EXPECT_EQ(errorOf("{").rfind("r.json: not valid JSON (", 0), 0u) << errorOf("{");
  EXPECT_EQ(errorOf("[1e999]").rfind("r.json: not valid JSON (", 0), 0u) << errorOf("[1e999]");
  EXPECT_EQ(parseJson(R"({"a": [1, {"b": null}]})", "r.json")["a"][1].contains("b"), true);
}

}  // namespace
}  // namespace wb
