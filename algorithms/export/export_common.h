#pragma once
// Pieces every exporter shares: the motion sequence of a weld, number
// formatting that never prints NaN or exponents, name sanitising, and the
// refusal messages. Internal to algorithms/export.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "algorithms/export/exporter.h"

namespace wb::exporting {

// The moves of one weld, all frame_T_tcp in mm:
//   joint move -> approach, linear -> poses[0], (arc on | spot), linear through
//   poses[1..], (arc off), linear -> retreat.
struct WeldPath {
  std::size_t index = 0;  // in plan.welds
  const PlanWeld* weld = nullptr;
  Eigen::Isometry3d approach = Eigen::Isometry3d::Identity();  // poses[0] moved by -approach_mm along its own Z
  std::vector<Eigen::Isometry3d> poses;
  Eigen::Isometry3d retreat = Eigen::Isometry3d::Identity();  // poses.back() moved by -approach_mm along its own Z
};
std::vector<WeldPath> weldPaths(const Plan& plan, double approach_mm);

// `v` with exactly `decimals` decimals, "%.*f" (never an exponent); "-0.000"
// becomes "0.000". Throws std::logic_error on NaN/Inf: the plan parser and the
// option checks keep them out, so one here is a bug, and no file is written.
std::string fixed(double v, int decimals);
// Like fixed() but without trailing zeros: 8.5 -> "8.5", 100 -> "100".
std::string trimmed(double v, int max_decimals);

// Letters, digits and '_' only (runs of anything else become one '_'), first
// character a letter (else `prefix` is put in front), at most `max_length`
// characters, upper-cased when `upper`. Empty input gives `fallback`.
std::string sanitizeName(const std::string& wanted, std::size_t max_length, bool upper, const std::string& fallback,
                         const std::string& prefix = "P");
// Printable ASCII without the characters in `forbidden`, at most `max_length`.
std::string commentText(const std::string& text, std::size_t max_length, const std::string& forbidden = "");

// The header comment lines of Exporter::write's notes: "WARNING: <note>",
// through commentText(.., forbidden), each line at most `width` characters
// (words wrapped; 0 = one line a note). The caller adds its comment marker.
std::vector<std::string> headerNotes(const std::vector<std::string>& notes, std::size_t width,
                                     const std::string& forbidden = "");

// "plan.json: welds[2] (id w3): <problem>" as an InputError.
[[noreturn]] void refuseWeld(const Plan& plan, const WeldPath& path, const std::string& problem);
// "plan.json: <problem>" as an InputError (options, counts).
[[noreturn]] void refuse(const Plan& plan, const std::string& problem);

// Checks a speed against a controller's range [lo, hi] mm/s; `what` says which
// speed ("travel_speed_mm_s", "welding speed") and `rule` the controller's rule.
void checkSpeed(const Plan& plan, const WeldPath* path, const std::string& what, double mm_s, double lo, double hi,
                const std::string& rule);

struct Date {
  int year = 2000, month = 1, day = 1, hour = 0, minute = 0;
};
// options.date parsed ("YYYY-MM-DD HH:MM"), or the local time now when empty.
Date exportDate(const ExportOptions& options);

// The weld's own speed_mm_s (the welding moves of an arc weld whose poses
// carry no "v").
double weldSpeed(const WeldPath& path);

// The speed of the welding move of an arc weld that arrives at poses[k]
// (1 <= k < poses.size()): the pose's "v" when given (> 0), else the weld's
// speed_mm_s. The one rule every exporter writes its welding moves with.
double weldMoveSpeed(const WeldPath& path, std::size_t k);
// What messages call that speed: "welding speed" when it is the weld's
// speed_mm_s, "poses[k].v" when it is the pose's own.
std::string weldMoveSpeedName(const WeldPath& path, std::size_t k);
// checkSpeed of every welding move of an arc weld (weldMoveSpeed, named by
// weldMoveSpeedName); nothing for a spot weld.
void checkWeldMoveSpeeds(const Plan& plan, const WeldPath& path, double lo, double hi, const std::string& rule);
// True when any pose of the plan carries its own "v".
bool hasPoseSpeeds(const Plan& plan);
// Warnings for the "v" no welding move uses: the first pose of an arc weld (reached at the travel speed before
// the arc is struck) and a spot's pose. Exporter::write adds them to every export's warnings.
std::vector<std::string> unusedPoseSpeedWarnings(const Plan& plan);

// One line "<what>: <n> welds (<a> arc, <s> spot), <p> poses" for headers.
std::string planSummary(const Plan& plan);

}  // namespace wb::exporting
