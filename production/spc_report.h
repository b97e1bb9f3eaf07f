#pragma once
// One SPC evaluation of a recorded series, the same for `weldbench-cli spc`
// and Tools > Production records: the chart chosen (individuals / moving
// range, or X-bar / R over consecutive subgroups), its limits from the chosen
// baseline, the run rules, and the capability against the specification
// limits given or read from a weld standard's table (issue 22 §3). Options are
// declared once (spcDecl, plus gradingDecl's level and nominals).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/inspection/weld_standards.h"
#include "production/results_store.h"
#include "production/spc.h"

namespace wb::production {

// Type "spc": chart, subgroup_size, rule_set, baseline_first, baseline_count,
// lsl, usl (text: a number, or empty for none), spec_standard (none, iso5817, aws_d1_1).
const StageDecl& spcDecl();

struct SpcOptions {
  std::string chart = "individuals";  // or "xbar_r"
  int subgroup_size = 5;
  RuleSet rule_set = RuleSet::Nelson;
  std::size_t baseline_first = 1;  // 1-based, in the chart's points
  std::size_t baseline_count = 0;  // 0: to the end
  std::optional<double> lsl, usl;  // given limits win over the standard's
  std::string standard = "none";
  GradingOptions grading;  // level, nominal throat and leg, tolerance: for the standard's limits
};

// From values validated against spcDecl() and gradingDecl(); InputError
// naming `source` for an lsl or usl that is not a number.
SpcOptions spcOptionsFrom(const nlohmann::json& spc, const nlohmann::json& grading, const std::string& source);

struct SpcReport {
  std::string quantity;
  std::vector<double> values;  // the chart's points: each value, or each subgroup's mean
  std::vector<double> spread;  // the second chart: moving ranges (first point none) or subgroup ranges
  ControlLimits limits, spread_limits;
  double sigma_within = 0;
  std::size_t baseline_begin = 0, baseline_end = 0;  // 0-based, in the chart's points
  std::vector<RuleViolation> violations;
  std::optional<Capability> capability;  // when a limit is known
  SpecLimits spec;                       // the limits used, where they came from, what was left out
};

// InputError when there are too few values for the chart or its baseline, or
// when the series has no spread (every value equal).
SpcReport evaluateSpc(const std::string& quantity, const std::vector<double>& values, const SpcOptions& options);

// The rules a chart point completes, joined ("nelson_2, nelson_5"), "" for none: one string per point.
std::vector<std::string> rulesPerPoint(const SpcReport& report);

// How many series values make one chart point: the subgroup size for X-bar / R, else 1.
std::size_t valuesPerPoint(const SpcOptions& options);
// The index in the series of a chart point's last value (its subgroup's last for X-bar / R), at most size - 1.
std::size_t lastValueOf(std::size_t point, const SpcOptions& options, std::size_t series_size);

// The series' points as CSV (point, value, inspection_id, part_id, inspected_at, station, rules), `point` the
// 1-based chart point each belongs to (its subgroup for X-bar / R; a trailing partial subgroup is left out).
std::string spcPointsCsv(const SpcReport& report, const std::vector<SeriesPoint>& series, const SpcOptions& options);

// The report as the CLI's JSON (keys in README "spc").
nlohmann::json spcReportJson(const SpcReport& report, const SpcOptions& options);

}  // namespace wb::production
