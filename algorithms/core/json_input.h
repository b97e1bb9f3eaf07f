#pragma once
// The one way to parse JSON from a user's file (recipes, plans, hand-eye
// results, sessions, truth files). Nesting is limited: nlohmann's dump() and
// comparisons recurse, and a recipe nested 100,000 deep overflowed the stack
// while its error message quoted the value (exit 139, no message).
#include <nlohmann/json.hpp>
#include <string>

namespace wb {

// Containers inside containers: 64 levels (a plan needs 5, a recipe 4).
constexpr int kMaxJsonDepth = 64;

// Throws InputError "<source>: not valid JSON (...)" or "<source>: JSON nested
// deeper than 64 levels".
nlohmann::json parseJson(const std::string& text, const std::string& source);
// readFile, then parseJson naming the path.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace wb
