// parseJson (issue 20): the one parser of users' JSON, with its depth limit.
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/core/json_output.h"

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

// Each byte that is not part of a valid UTF-8 sequence becomes the text \xHH (RFC 3629's rules, by hand).
TEST(JsonOutput, TextThatIsNotUtf8IsEscaped) {
  EXPECT_EQ(wb::validUtf8("plain"), "plain");
  EXPECT_EQ(wb::validUtf8("Gr\xC3\xBC\xC3\x9F \xE6\xB5\x8B \xF0\x9F\x94\xA5"),
            "Gr\xC3\xBC\xC3\x9F \xE6\xB5\x8B \xF0\x9F\x94\xA5");
  EXPECT_EQ(wb::validUtf8("a\xFF"
                          "b"),
            "a\\xFF"
            "b");                                                        // split: \xFFb would be one escape
  EXPECT_EQ(wb::validUtf8("\xC0\x80"), "\\xC0\\x80");                    // overlong NUL
  EXPECT_EQ(wb::validUtf8("\xED\xA0\x80"), "\\xED\\xA0\\x80");           // a surrogate
  EXPECT_EQ(wb::validUtf8("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // beyond U+10FFFF
  EXPECT_EQ(wb::validUtf8("x\xE6\xB5"), "x\\xE6\\xB5");                  // cut short
  nlohmann::json j;
  j["file"] = "a\xFE";
  j["list"] = {"ok", "\x80"};
  j["k\xFF"] = 1;
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error);
  const nlohmann::json back = nlohmann::json::parse(wb::dumpJson(j));
  EXPECT_EQ(back["file"], "a\\xFE");
  EXPECT_EQ(back["list"][1], "\\x80");
  EXPECT_EQ(back["k\\xFF"], 1);
}
