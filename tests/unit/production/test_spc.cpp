// SPC by hand (issue 22): control limits and capability of small series
// worked out on paper (the arithmetic is in the comments), and each run rule
// on a series made to break it, next to one a point short of breaking it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/core/error.h"
#include "production/spc.h"
#include "production/spc_report.h"

using namespace wb::production;

namespace {

constexpr double kTol = 1e-9;

// x = 10 12 11 13 12 14 11 12: sum 95, mean 11.875; moving ranges 2 1 2 1 2 3 1, sum 12, MR-bar 12/7.
const std::vector<double> kSeries = {10, 12, 11, 13, 12, 14, 11, 12};

// The (rule name, index) pairs a series breaks.
std::set<std::pair<std::string, std::size_t>> fired(const std::vector<double>& x, RuleSet set) {
  std::set<std::pair<std::string, std::size_t>> s;
  for (const auto& v : findRuleViolations(x, 0.0, 1.0, set)) s.insert({v.name(), v.index});
  return s;
}

std::vector<double> repeat(std::vector<double> pattern, std::size_t n) {
  std::vector<double> x;
  for (std::size_t i = 0; i < n; ++i) x.push_back(pattern[i % pattern.size()]);
  return x;
}

}  // namespace

TEST(ChartConstants, PublishedTableValues) {
  EXPECT_DOUBLE_EQ(chartConstants(2).d2, 1.128);
  EXPECT_DOUBLE_EQ(chartConstants(2).D4, 3.267);
  EXPECT_DOUBLE_EQ(chartConstants(5).A2, 0.577);
  EXPECT_DOUBLE_EQ(chartConstants(7).D3, 0.076);
  EXPECT_DOUBLE_EQ(chartConstants(25).d2, 3.931);
  // A2 = 3 / (d2 sqrt n) and D4 = 1 + 3 d3 / d2 to the table's three decimals.
  for (int n = 2; n <= 25; ++n) {
    const auto& k = chartConstants(n);
    EXPECT_EQ(k.n, n);
    EXPECT_NEAR(k.A2, 3 / (k.d2 * std::sqrt(double(n))), 0.0015) << n;
    EXPECT_NEAR(k.D4, 1 + 3 * k.d3 / k.d2, 0.003) << n;
  }
  EXPECT_THROW(chartConstants(1), wb::InputError);
  EXPECT_THROW(chartConstants(26), wb::InputError);
}

TEST(IndividualsChart, LimitsByHand) {
  const auto c = individualsChart(kSeries);
  const double mr_bar = 12.0 / 7.0, sigma = mr_bar / 1.128;
  EXPECT_NEAR(c.individuals.center, 11.875, kTol);
  EXPECT_NEAR(c.sigma_within, sigma, kTol);
  EXPECT_NEAR(c.individuals.upper, 11.875 + 3 * sigma, kTol);
  EXPECT_NEAR(c.individuals.lower, 11.875 - 3 * sigma, kTol);
  EXPECT_NEAR(c.moving_range.center, mr_bar, kTol);
  EXPECT_NEAR(c.moving_range.upper, 3.267 * mr_bar, kTol);
  EXPECT_EQ(c.moving_range.lower, 0.0);
  EXPECT_EQ(c.moving_ranges, (std::vector<double>{2, 1, 2, 1, 2, 3, 1}));
}

TEST(IndividualsChart, BaselineIsASubrange) {
  // Values 3..6 (11 13 12 14): mean 12.5; the moving ranges between them 2 1 2, MR-bar 5/3.
  const auto c = individualsChart(kSeries, 2, 6);
  EXPECT_NEAR(c.individuals.center, 12.5, kTol);
  EXPECT_NEAR(c.moving_range.center, 5.0 / 3.0, kTol);
  EXPECT_NEAR(c.individuals.upper, 12.5 + 3 * (5.0 / 3.0) / 1.128, kTol);
  EXPECT_EQ(c.moving_ranges.size(), kSeries.size() - 1);  // the chart still covers the whole series
}

TEST(IndividualsChart, RefusesWhatItCannotChart) {
  EXPECT_THROW(individualsChart({1.0}), wb::InputError);
  EXPECT_THROW(individualsChart(kSeries, 5, 6), wb::InputError);  // one value
  EXPECT_THROW(individualsChart(kSeries, 0, 9), wb::InputError);  // beyond the series
  EXPECT_THROW(individualsChart({1.0, NAN, 2.0}), wb::InputError);
}

TEST(XbarRChart, LimitsByHand) {
  // Subgroups of 3: {1 2 3} {2 4 6} {5 5 8} {3 4 8}, the 13th value dropped. Means 2 4 6 5, grand mean 4.25;
  // ranges 2 4 3 5, R-bar 3.5.
  const std::vector<double> x = {1, 2, 3, 2, 4, 6, 5, 5, 8, 3, 4, 8, 9};
  const auto c = xbarRChart(x, 3);
  EXPECT_EQ(c.means, (std::vector<double>{2, 4, 6, 5}));
  EXPECT_EQ(c.ranges, (std::vector<double>{2, 4, 3, 5}));
  EXPECT_NEAR(c.xbar.center, 4.25, kTol);
  EXPECT_NEAR(c.xbar.upper, 4.25 + 1.023 * 3.5, kTol);
  EXPECT_NEAR(c.xbar.lower, 4.25 - 1.023 * 3.5, kTol);
  EXPECT_NEAR(c.range.center, 3.5, kTol);
  EXPECT_NEAR(c.range.upper, 2.574 * 3.5, kTol);
  EXPECT_EQ(c.range.lower, 0.0);
  EXPECT_NEAR(c.sigma_within, 3.5 / 1.693, kTol);
  // Baseline: the first two subgroups, grand mean 3, R-bar 3.
  const auto b = xbarRChart(x, 3, 0, 2);
  EXPECT_NEAR(b.xbar.upper, 3 + 1.023 * 3, kTol);
  EXPECT_THROW(xbarRChart(x, 3, 0, 5), wb::InputError);
  EXPECT_THROW(xbarRChart({1, 2}, 3), wb::InputError);
}

TEST(Capability, TwoSidedByHand) {
  // Sum of squared deviations from 11.875: 10.875 (= 1139 - 8 x 11.875^2), so sigma overall sqrt(10.875 / 7).
  const double sw = (12.0 / 7.0) / 1.128, so = std::sqrt(10.875 / 7);
  const auto c = capability(kSeries, sw, 8.0, 16.0);
  EXPECT_EQ(c.n, 8u);
  EXPECT_NEAR(c.mean, 11.875, kTol);
  EXPECT_NEAR(c.sigma_overall, so, kTol);
  EXPECT_NEAR(*c.cp, 8 / (6 * sw), kTol);
  EXPECT_NEAR(*c.cpu, 4.125 / (3 * sw), kTol);
  EXPECT_NEAR(*c.cpl, 3.875 / (3 * sw), kTol);
  EXPECT_NEAR(*c.cpk, 3.875 / (3 * sw), kTol);  // the nearer limit is the lower
  EXPECT_NEAR(*c.pp, 8 / (6 * so), kTol);
  EXPECT_NEAR(*c.ppk, 3.875 / (3 * so), kTol);
}

TEST(Capability, OneSided) {
  const double sw = 0.5;
  const auto u = capability(kSeries, sw, std::nullopt, 13.0);
  EXPECT_FALSE(u.cp.has_value());
  EXPECT_FALSE(u.cpl.has_value());
  EXPECT_NEAR(*u.cpk, 1.125 / 1.5, kTol);
  const auto l = capability(kSeries, sw, 10.0, std::nullopt);
  EXPECT_NEAR(*l.cpk, 1.875 / 1.5, kTol);
  EXPECT_THROW(capability(kSeries, sw, std::nullopt, std::nullopt), wb::InputError);
  EXPECT_THROW(capability(kSeries, sw, 16.0, 8.0), wb::InputError);
  EXPECT_THROW(capability(kSeries, 0.0, 8.0, 16.0), wb::InputError);
  EXPECT_THROW(capability({1.0}, sw, 0.0, 2.0), wb::InputError);
}

// Each series is centred at 0 with sigma 1.
TEST(RunRules, OnePointBeyondThreeSigma) {
  const std::vector<double> x = {0.5, 3.5, 0.1, 0.0, -3.0, 0.0, 0.0, -3.01};
  using P = std::set<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(fired(x, RuleSet::Nelson), (P{{"nelson_1", 1}, {"nelson_1", 7}}));  // exactly 3 sigma is inside
  EXPECT_EQ(fired(x, RuleSet::WesternElectric), (P{{"western_electric_1", 1}, {"western_electric_1", 7}}));
}

TEST(RunRules, PointsOnOneSide) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  std::vector<double> x = {-0.5};
  for (int i = 0; i < 8; ++i) x.push_back(0.5);  // 8 on one side: Western Electric 4, not yet Nelson 2
  EXPECT_EQ(fired(x, RuleSet::Nelson), P{});
  EXPECT_EQ(fired(x, RuleSet::WesternElectric), (P{{"western_electric_4", 8}}));
  x.push_back(0.5);  // the 9th: Nelson 2 at its completing point
  EXPECT_EQ(fired(x, RuleSet::Nelson), (P{{"nelson_2", 9}}));
  x.push_back(0.0);  // on the centre line: the run ends
  x.push_back(0.5);
  EXPECT_EQ(fired(x, RuleSet::Nelson), (P{{"nelson_2", 9}}));
}

TEST(RunRules, SixPointsTrending) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  std::vector<double> x = {0.3, 0.0, 0.1, 0.2, 0.3, 0.4};  // 5 rising after a fall
  EXPECT_EQ(fired(x, RuleSet::Nelson), P{});
  x.push_back(0.5);
  EXPECT_EQ(fired(x, RuleSet::Nelson), (P{{"nelson_3", 6}}));
  x.push_back(0.5);  // equal: the trend ends
  EXPECT_EQ(fired(x, RuleSet::Nelson), (P{{"nelson_3", 6}}));
  EXPECT_EQ(fired({0.5, 0.4, 0.3, 0.2, 0.1, 0.0}, RuleSet::Nelson), (P{{"nelson_3", 5}}));
}

TEST(RunRules, FourteenAlternating) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(fired(repeat({0.5, -0.5}, 13), RuleSet::Nelson), P{});
  EXPECT_EQ(fired(repeat({0.5, -0.5}, 14), RuleSet::Nelson), (P{{"nelson_4", 13}}));
}

TEST(RunRules, TwoOfThreeBeyondTwoSigma) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(fired({0.0, 2.5, 0.5, 2.2}, RuleSet::Nelson), (P{{"nelson_5", 3}}));
  EXPECT_EQ(fired({0.0, 2.5, 0.5, 2.2}, RuleSet::WesternElectric), (P{{"western_electric_2", 3}}));
  EXPECT_EQ(fired({0.0, 2.5, -2.5}, RuleSet::Nelson), P{});      // opposite sides
  EXPECT_EQ(fired({2.5, 0.5, 0.5, 2.2}, RuleSet::Nelson), P{});  // not within 3 points
  // At the start 2 of the first 2 is 2 of 3; it fires when completed, not at the point after.
  EXPECT_EQ(fired({2.5, 2.2, 0.5}, RuleSet::Nelson), (P{{"nelson_5", 1}}));
}

TEST(RunRules, FourOfFiveBeyondOneSigma) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(fired({1.5, 1.2, 0.5, 1.1, 1.3}, RuleSet::Nelson), (P{{"nelson_6", 4}}));
  EXPECT_EQ(fired({1.5, 1.2, 0.5, 1.1, 1.3}, RuleSet::WesternElectric), (P{{"western_electric_3", 4}}));
  EXPECT_EQ(fired({1.5, 1.2, 0.5, 0.5, 1.3}, RuleSet::Nelson), P{});
}

TEST(RunRules, FifteenWithinOneSigma) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  // Up, down, down, up: never 6 trending, 14 alternating or 9 on one side.
  EXPECT_EQ(fired(repeat({0.3, 0.6, -0.3, -0.6}, 14), RuleSet::Nelson), P{});
  EXPECT_EQ(fired(repeat({0.3, 0.6, -0.3, -0.6}, 15), RuleSet::Nelson), (P{{"nelson_7", 14}}));
}

TEST(RunRules, EightBeyondOneSigmaEitherSide) {
  using P = std::set<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(fired(repeat({1.5, -1.5}, 7), RuleSet::Nelson), P{});
  EXPECT_EQ(fired(repeat({1.5, -1.5}, 8), RuleSet::Nelson), (P{{"nelson_8", 7}}));
}

TEST(RunRules, DescribedAndRefused) {
  const auto v = findRuleViolations({0, 4}, 0, 1, RuleSet::Nelson);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].first, 1u);
  EXPECT_EQ(v[0].description(), "1 point beyond 3 sigma");
  EXPECT_THROW(findRuleViolations({1, 2}, 0, 0, RuleSet::Nelson), wb::InputError);
  EXPECT_THROW(findRuleViolations({1, INFINITY}, 0, 1, RuleSet::Nelson), wb::InputError);
}

// The shared evaluation (CLI and page): a baseline of 20 points repeating 10.1 10.2 9.9 9.8 (mean 10; moving
// ranges 0.1 0.3 ..., ten of 0.1 and nine of 0.3: MR-bar 3.7 / 19, sigma 0.17264), then a shift to 10.3, 1.74
// sigma above. 10.2 and 9.8 are beyond 1 sigma, so the baseline breaks nothing. 1-based: 4 of 5 beyond 1 sigma
// above completes at point 24 (points 20-24: 9.8 and four 10.3), 8 in a row beyond 1 sigma at 27 (9.8 at point
// 20 is beyond, below), 9 on one side at 29 (points 21-29).
TEST(SpcReport, ShiftAfterTheBaselineIsFlaggedWhereTheRulesSay) {
  std::vector<double> x;
  const double pattern[4] = {10.1, 10.2, 9.9, 9.8};
  for (int i = 0; i < 20; ++i) x.push_back(pattern[i % 4]);
  for (int i = 0; i < 12; ++i) x.push_back(10.3);
  SpcOptions o;
  o.baseline_count = 20;
  o.standard = "iso5817";
  o.grading.nominal_throat_mm = 10;  // level C: deficit min(0.3 + 0.1 x 10, 1.0) = 1.0, excess min(1 + 2, 4) = 3
  const SpcReport r = evaluateSpc("throat_mm", x, o);
  const double sigma = (3.7 / 19) / 1.128;
  EXPECT_NEAR(r.limits.center, 10.0, kTol);
  EXPECT_NEAR(r.limits.upper, 10.0 + 3 * sigma, kTol);
  EXPECT_EQ(r.baseline_begin, 0u);
  EXPECT_EQ(r.baseline_end, 20u);
  std::set<std::pair<std::string, std::size_t>> first;  // each rule's first firing, 1-based
  std::set<std::string> seen;
  for (const auto& v : r.violations)
    if (seen.insert(v.name()).second) first.insert({v.name(), v.index + 1});
  using P = std::set<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(first, (P{{"nelson_6", 24}, {"nelson_8", 27}, {"nelson_2", 29}}));
  ASSERT_TRUE(r.spec.lower && r.spec.upper);
  EXPECT_NEAR(*r.spec.lower, 9.0, kTol);
  EXPECT_NEAR(*r.spec.upper, 13.0, kTol);
  ASSERT_TRUE(r.capability);
  const double mean = (10.0 * 20 + 10.3 * 12) / 32;
  EXPECT_NEAR(*r.capability->cpk, (mean - 9.0) / (3 * sigma), kTol);
  EXPECT_EQ(rulesPerPoint(r)[23], "nelson_6");
  // A given limit wins over the standard's on its side.
  o.lsl = 9.5;
  EXPECT_NEAR(*evaluateSpc("throat_mm", x, o).spec.lower, 9.5, kTol);
}

TEST(SpcReport, SubgroupsAndRefusals) {
  // Subgroups of 2: (1, 3) (2, 4) (3, 5): means 2 3 4, ranges 2 2 2; R-bar 2, sigma 2 / 1.128.
  SpcOptions o;
  o.chart = "xbar_r";
  o.subgroup_size = 2;
  const SpcReport r = evaluateSpc("q", {1, 3, 2, 4, 3, 5}, o);
  EXPECT_EQ(r.values, (std::vector<double>{2, 3, 4}));
  EXPECT_NEAR(r.limits.upper, 3 + 1.880 * 2, kTol);
  EXPECT_NEAR(r.spread_limits.upper, 3.267 * 2, kTol);
  EXPECT_FALSE(r.capability.has_value());
  EXPECT_THROW(evaluateSpc("q", {1, 2, 3}, o), wb::InputError);  // one subgroup
  SpcOptions flat;
  EXPECT_THROW(evaluateSpc("q", {5, 5, 5, 5}, flat), wb::InputError);
  flat.baseline_first = 9;
  EXPECT_THROW(evaluateSpc("q", {1, 2, 3, 4}, flat), wb::InputError);
  EXPECT_THROW(spcOptionsFrom({{"lsl", "4,5"}}, nlohmann::json::object(), "spc"), wb::InputError);
  EXPECT_FALSE(spcOptionsFrom({{"lsl", " "}}, nlohmann::json::object(), "spc").lsl.has_value());
}
