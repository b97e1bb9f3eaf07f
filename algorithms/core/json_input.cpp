#include "algorithms/core/json_input.h"

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"

namespace wb {
namespace {

struct TooDeep {};

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& source) {
  using Event = nlohmann::json::parse_event_t;
  // `depth` counts the containers already open around the one starting.
  const auto limitDepth = [](int depth, Event event, nlohmann::json&) {
    if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxJsonDepth) throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limitDepth);
  } catch (const TooDeep&) {
    throwInput(source, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throwInput(source, std::string("not valid JSON (") + e.what() + ")");
  }
}

nlohmann::json readJsonFile(const std::string& path) { return parseJson(readFile(path), path); }

}  // namespace wb
