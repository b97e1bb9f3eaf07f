#include "production/result_flattening.h"

#include <cmath>
#include <limits>
#include <map>

namespace wb::production {

namespace {

// Arrays whose elements are the slices along one weld, and arrays whose
// elements are the welds of one scan.
bool isSliceArray(const std::string& key) { return key == "slices" || key == "sections"; }
bool isWeldArray(const std::string& key) { return key == "crossings" || key == "welds"; }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

struct Flattener {
  InspectionRecord& r;
  std::map<std::pair<std::string, std::string>, std::size_t> series;  // (quantity, weld) -> index in r.slices

  void scalar(const std::string& path, const std::string& weld, double v) { r.measurements.push_back({path, weld, v}); }

  void sliceValue(const std::string& quantity, const std::string& weld, std::size_t slice, std::size_t count,
                  double v) {
    auto it = series.find({quantity, weld});
    if (it == series.end()) {
      it = series.emplace(std::make_pair(quantity, weld), r.slices.size()).first;
      r.slices.push_back({quantity, weld, std::vector<double>(count, std::numeric_limits<double>::quiet_NaN())});
    }
    r.slices[it->second].values[slice] = v;
  }

  // Walks `j` at `path`; inside a slice array `slice` >= 0 and `slice_path`
  // is the path with the slice index taken out.
  void walk(const nlohmann::json& j, const std::string& path, const std::string& weld, long slice,
            std::size_t slice_count) {
    if (j.is_boolean() || j.is_null() || j.is_string()) return;
    if (j.is_number()) {
      const double v = j.get<double>();
      if (slice >= 0)
        sliceValue(path, weld, std::size_t(slice), slice_count, v);
      else
        scalar(path, weld, v);
      return;
    }
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string key = it.key();
        const nlohmann::json& v = it.value();
        const std::string sub = join(path, key);
        if (v.is_array() && slice < 0 && isSliceArray(key) && !v.empty() && v[0].is_object()) {
          for (std::size_t i = 0; i < v.size(); ++i) walk(v[i], sub + "[]", weld, long(i), v.size());
        } else if (v.is_array() && slice < 0 && weld.empty() && isWeldArray(key) && !v.empty() && v[0].is_object()) {
          for (std::size_t i = 0; i < v.size(); ++i) {
            const auto& e = v[i];
            std::string id = std::to_string(i);
            if (e.is_object() && e.contains("id") && (e["id"].is_string() || e["id"].is_number_integer()))
              id = e["id"].is_string() ? e["id"].get<std::string>() : std::to_string(e["id"].get<long long>());
            walk(e, sub + "[]", id, slice, slice_count);
          }
        } else {
          walk(v, sub, weld, slice, slice_count);
        }
      }
      return;
    }
    if (j.is_array())
      for (std::size_t i = 0; i < j.size(); ++i)
        walk(j[i], path + "[" + std::to_string(i) + "]", weld, slice, slice_count);
  }
};

std::vector<std::string> stringsOf(const nlohmann::json& j) {
  std::vector<std::string> out;
  if (j.is_array())
    for (const auto& x : j)
      if (x.is_string()) out.push_back(x.get<std::string>());
  return out;
}

}  // namespace

std::string overallVerdict(const std::vector<Verdict>& verdicts) {
  bool pass = false;
  for (const auto& v : verdicts) {
    if (v.verdict == "error") return "error";
    if (v.verdict == "fail") return "fail";
    if (v.verdict == "pass") pass = true;
  }
  return pass ? "pass" : "measured";
}

void addCommandResult(InspectionRecord& r, const nlohmann::json& result) {
  Flattener f{r, {}};
  f.walk(result, "", "", -1, 0);
  if (result.is_object())
    for (auto it = result.begin(); it != result.end(); ++it) {
      const nlohmann::json& g = it.value();
      if (!g.is_object() || !g.contains("verdict") || !g["verdict"].is_string()) continue;
      Verdict v;
      v.source = it.key();
      v.standard = g.value("standard", "");
      v.level = g.contains("level") && g["level"].is_string() ? g["level"].get<std::string>() : "";
      v.verdict = g["verdict"].get<std::string>();
      // The reasons of the level graded (tjoint's iso5817.levels.C.reasons), else the one reason.
      if (g.contains("levels") && g["levels"].is_object() && g["levels"].contains(v.level))
        v.reasons = stringsOf(g["levels"][v.level].value("reasons", nlohmann::json::array()));
      if (v.reasons.empty() && g.contains("reason") && g["reason"].is_string())
        v.reasons.push_back(g["reason"].get<std::string>());
      r.verdicts.push_back(v);
    }
  r.verdict = overallVerdict(r.verdicts);
}

}  // namespace wb::production
