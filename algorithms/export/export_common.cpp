#include "algorithms/export/export_common.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <stdexcept>

#include "algorithms/core/error.h"

namespace wb::exporting {

std::vector<WeldPath> weldPaths(const Plan& plan, double approach_mm) {
  std::vector<WeldPath> out;
  const Eigen::Translation3d back(0, 0, -approach_mm);  // along the tool's -Z: away from the work
  for (std::size_t i = 0; i < plan.welds.size(); ++i) {
    WeldPath w;
    w.index = i;
    w.weld = &plan.welds[i];
    for (const auto& p : plan.welds[i].poses) w.poses.push_back(p.frame_T_tcp());
    w.approach = w.poses.front() * back;
    w.retreat = w.poses.back() * back;
    out.push_back(std::move(w));
  }
  return out;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) throw std::logic_error("export: a non-finite number reached a program writer");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-') {
    bool zero = true;
    for (char c : s.substr(1)) zero = zero && (c == '0' || c == '.');
    if (zero) s = s.substr(1);
  }
  return s;
}

std::string trimmed(double v, int max_decimals) {
  std::string s = fixed(v, max_decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string sanitizeName(const std::string& wanted, std::size_t max_length, bool upper, const std::string& fallback,
                         const std::string& prefix) {
  std::string s;
  for (unsigned char c : wanted) {
    if (std::isalnum(c) && c < 128)
      s += char(upper ? std::toupper(c) : c);
    else if (c == '_' || !s.empty()) {
      if (s.empty() || s.back() != '_') s += '_';
    }
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty()) return fallback;
  if (!std::isalpha(static_cast<unsigned char>(s[0]))) s = prefix + s;
  if (s.size() > max_length) s.resize(max_length);
  while (s.size() > 1 && s.back() == '_') s.pop_back();
  return s;
}

std::string commentText(const std::string& text, std::size_t max_length, const std::string& forbidden) {
  std::string s;
  for (unsigned char c : text) {
    if (c < 32 || c > 126) c = '?';
    if (forbidden.find(char(c)) != std::string::npos) c = '_';
    s += char(c);
  }
  if (s.size() > max_length) s.resize(max_length);
  return s;
}

std::vector<std::string> headerNotes(const std::vector<std::string>& notes, std::size_t width,
                                     const std::string& forbidden) {
  std::vector<std::string> out;
  for (const auto& note : notes) {
    const std::string text = commentText("WARNING: " + note, 1000, forbidden);
    if (width == 0) {
      out.push_back(text);
      continue;
    }
    std::string line, word;
    std::istringstream words(text);
    while (words >> word) {
      if (word.size() > width) word.resize(width);
      if (!line.empty() && line.size() + 1 + word.size() > width) {
        out.push_back(line);
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

void refuse(const Plan& plan, const std::string& problem) { throwInput(plan.source, problem); }

void refuseWeld(const Plan& plan, const WeldPath& path, const std::string& problem) {
  throwInput(plan.source, "welds[" + std::to_string(path.index) + "] (id " + path.weld->id + "): " + problem);
}

void checkSpeed(const Plan& plan, const WeldPath* path, const std::string& what, double mm_s, double lo, double hi,
                const std::string& rule) {
  if (mm_s >= lo && mm_s <= hi) return;
  const std::string problem = what + " " + formatNumber(mm_s) + " mm/s is out of the controller's range [" +
                              formatNumber(lo) + ", " + formatNumber(hi) + "] mm/s (" + rule + ")";
  if (path) refuseWeld(plan, *path, problem);
  refuse(plan, problem);
}

Date exportDate(const ExportOptions& options) {
  Date d;
  if (options.date.empty()) {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    d = {tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min};
    return d;
  }
  char extra = 0;
  const int n =
      std::sscanf(options.date.c_str(), "%4d-%2d-%2d %2d:%2d%c", &d.year, &d.month, &d.day, &d.hour, &d.minute, &extra);
  if (n != 5 || d.year < 1970 || d.year > 2099 || d.month < 1 || d.month > 12 || d.day < 1 || d.day > 31 ||
      d.hour < 0 || d.hour > 23 || d.minute < 0 || d.minute > 59)
    throwInput("export", "--date '" + options.date + "' is not a date YYYY-MM-DD HH:MM (1970..2099)");
  return d;
}

double weldSpeed(const WeldPath& path) { return path.weld->speed_mm_s; }

double weldMoveSpeed(const WeldPath& path, std::size_t k) {
  if (path.weld->process != WeldProcess::Arc || k == 0 || k >= path.weld->poses.size())
    throw std::logic_error("export: weldMoveSpeed of a move that is not a welding move of an arc weld");
  const double v = path.weld->poses[k].v;
  return v > 0 ? v : path.weld->speed_mm_s;
}

std::string weldMoveSpeedName(const WeldPath& path, std::size_t k) {
  return path.weld->poses.at(k).v > 0 ? "poses[" + std::to_string(k) + "].v" : "welding speed";
}

void checkWeldMoveSpeeds(const Plan& plan, const WeldPath& path, double lo, double hi, const std::string& rule) {
  if (path.weld->process != WeldProcess::Arc) return;
  for (std::size_t k = 1; k < path.weld->poses.size(); ++k)
    checkSpeed(plan, &path, weldMoveSpeedName(path, k), weldMoveSpeed(path, k), lo, hi, rule);
}

bool hasPoseSpeeds(const Plan& plan) {
  for (const auto& w : plan.welds)
    for (const auto& p : w.poses)
      if (p.v > 0) return true;
  return false;
}

std::vector<std::string> unusedPoseSpeedWarnings(const Plan& plan) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < plan.welds.size(); ++i) {
    const PlanWeld& w = plan.welds[i];
    if (w.poses.empty() || !(w.poses[0].v > 0)) continue;
    out.push_back("weld " + w.id + ": poses[0].v " + formatNumber(w.poses[0].v) + " mm/s is not used (" +
                  (w.process == WeldProcess::Arc
                       ? "the first pose of an arc weld is reached at the travel speed before the arc is struck)"
                       : "a spot weld does not travel)"));
  }
  return out;
}

std::string planSummary(const Plan& plan) {
  std::size_t arc = 0, spot = 0, poses = 0;
  for (const auto& w : plan.welds) {
    (w.process == WeldProcess::Arc ? arc : spot)++;
    poses += w.poses.size();
  }
  return std::to_string(plan.welds.size()) + " welds (" + std::to_string(arc) + " arc, " + std::to_string(spot) +
         " spot), " + std::to_string(poses) + " poses";
}

}  // namespace wb::exporting
