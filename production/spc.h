#pragma once
// Statistical process control of recorded weld measurements (issue 22 §3):
// Shewhart individuals / moving-range and X-bar / R charts with limits from a
// chosen baseline, the Western Electric and Nelson run rules, and process
// capability (Cp, Cpk within; Pp, Ppk overall) against specification limits.
// Pure functions on a series of values in inspection order; no database, no Qt.
// Bad input (too few values, a baseline outside the series, a non-finite
// value, limits the wrong way round) is an InputError without a source: the
// caller knows which database and quantity it read.
//
// Conventions (those of Montgomery, "Introduction to Statistical Quality
// Control", and of Minitab's control-chart tests):
// - sigma within is MR-bar / d2(2) for individuals, R-bar / d2(n) for
//   subgroups; sigma overall is the sample standard deviation (n - 1);
// - a point "beyond k sigma" is strictly beyond center +- k sigma; a point on
//   the centre line is on neither side, so it ends a same-side run;
// - a rule fires at the point that completes its pattern, and again at every
//   later point that completes it (a run of 11 on one side fires Nelson 2 at
//   its 9th, 10th and 11th points); the "k of m beyond" rules fire only when
//   the completing point is itself one of the k, and near the series' start
//   count in the points there are (the first 2 beyond 2 sigma are 2 of 3).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace wb::production {

// Shewhart constants for subgroups of n = 2..25 (ASTM E2587, Table 1).
struct ChartConstants {
  int n;
  double d2, d3, A2, D3, D4;
};
// InputError outside 2..25.
const ChartConstants& chartConstants(int n);

struct ControlLimits {
  double center = 0, lower = 0, upper = 0;
};

struct IndividualsChart {
  ControlLimits individuals;          // mean +- 3 sigma
  ControlLimits moving_range;         // MR-bar; lower 0 (D3(2) = 0), upper D4(2) x MR-bar
  double sigma_within = 0;            // MR-bar / d2(2)
  std::vector<double> moving_ranges;  // |x[i] - x[i-1]| for i = 1..n-1 of the whole series
  std::size_t baseline_begin = 0, baseline_end = 0;
};

// The limits come from values[baseline_begin, baseline_end) (all of them by
// default); InputError when the baseline has fewer than 2 values or
// lies outside the series, or a value is not finite.
IndividualsChart individualsChart(const std::vector<double>& values, std::size_t baseline_begin = 0,
                                  std::optional<std::size_t> baseline_end = std::nullopt);

struct XbarRChart {
  int subgroup_size = 0;
  std::vector<double> means, ranges;  // one per complete subgroup, in order (a trailing partial one is dropped)
  ControlLimits xbar;                 // grand mean +- A2 x R-bar
  ControlLimits range;                // R-bar; D3 x R-bar, D4 x R-bar
  double sigma_within = 0;            // R-bar / d2(n)
  std::size_t baseline_begin = 0, baseline_end = 0;  // in subgroups
};

// Consecutive subgroups of `n` values; the limits from subgroups
// [baseline_begin, baseline_end) (all by default).
XbarRChart xbarRChart(const std::vector<double>& values, int n, std::size_t baseline_begin = 0,
                      std::optional<std::size_t> baseline_end = std::nullopt);

enum class RuleSet { WesternElectric, Nelson };

struct RuleViolation {
  RuleSet set;
  int rule;                         // 1-based within its set (Western Electric 1-4, Nelson 1-8)
  std::size_t index;                // the point that completes the pattern
  std::size_t first;                // the pattern's first point
  std::string name() const;         // e.g. "nelson_2"
  std::string description() const;  // e.g. "9 points in a row on one side of the centre line"
};

// Every violation of the set's rules by `values` against the centre line and
// sigma (e.g. a chart's individuals.center and sigma_within), ordered by index,
// then rule. InputError for sigma <= 0 or a non-finite value.
std::vector<RuleViolation> findRuleViolations(const std::vector<double>& values, double center, double sigma,
                                              RuleSet set);

struct Capability {
  std::size_t n = 0;
  double mean = 0, sigma_within = 0, sigma_overall = 0;
  std::optional<double> lsl, usl;
  // Cp and Pp need both limits; Cpk / Ppk are the smaller of the one-sided
  // indices the limits allow (Cpu = (USL - mean) / 3 sigma, Cpl = (mean - LSL) / 3 sigma).
  std::optional<double> cp, cpk, cpu, cpl, pp, ppk;
};

// InputError for fewer than 2 values, no limit, LSL >= USL, or sigma_within <= 0.
Capability capability(const std::vector<double>& values, double sigma_within, std::optional<double> lsl,
                      std::optional<double> usl);

}  // namespace wb::production
