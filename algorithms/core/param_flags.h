#pragma once
// A declaration's parameters given as command-line flags: the key leaf_mm is
// typed --leaf-mm, and messages about a flag's value name the flag as typed
// (the recipe path keeps naming its JSON keys: validateParams).
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/core/params.h"

namespace wb {

// "leaf_mm" -> "--leaf-mm".
std::string flagName(std::string key);

// validateParams for values given as flags (`given` holds only declared
// keys, e.g. from parseParamText): the same checks and result, each message
// naming the flag, e.g. "tjoint: --slice-step-mm = 0 is out of range (0, 50] mm".
nlohmann::json validateFlags(const StageDecl& decl, const nlohmann::json& given, const std::string& source);

}  // namespace wb
