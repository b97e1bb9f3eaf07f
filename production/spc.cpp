#include "production/spc.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "algorithms/core/error.h"

namespace wb::production {

namespace {

// ASTM E2587-16 Table 1 (also Montgomery, Appendix VI), as published: hand
// calculations and other tools use these rounded values, so we do too.
constexpr std::array<ChartConstants, 24> kConstants = {{
    {2, 1.128, 0.853, 1.880, 0.000, 3.267},  {3, 1.693, 0.888, 1.023, 0.000, 2.574},
    {4, 2.059, 0.880, 0.729, 0.000, 2.282},  {5, 2.326, 0.864, 0.577, 0.000, 2.114},
    {6, 2.534, 0.848, 0.483, 0.000, 2.004},  {7, 2.704, 0.833, 0.419, 0.076, 1.924},
    {8, 2.847, 0.820, 0.373, 0.136, 1.864},  {9, 2.970, 0.808, 0.337, 0.184, 1.816},
    {10, 3.078, 0.797, 0.308, 0.223, 1.777}, {11, 3.173, 0.787, 0.285, 0.256, 1.744},
    {12, 3.258, 0.778, 0.266, 0.283, 1.717}, {13, 3.336, 0.770, 0.249, 0.307, 1.693},
    {14, 3.407, 0.763, 0.235, 0.328, 1.672}, {15, 3.472, 0.756, 0.223, 0.347, 1.653},
    {16, 3.532, 0.750, 0.212, 0.363, 1.637}, {17, 3.588, 0.744, 0.203, 0.378, 1.622},
    {18, 3.640, 0.739, 0.194, 0.391, 1.608}, {19, 3.689, 0.733, 0.187, 0.403, 1.597},
    {20, 3.735, 0.729, 0.180, 0.415, 1.585}, {21, 3.778, 0.724, 0.173, 0.425, 1.575},
    {22, 3.819, 0.720, 0.167, 0.434, 1.566}, {23, 3.858, 0.716, 0.162, 0.443, 1.557},
    {24, 3.895, 0.712, 0.157, 0.451, 1.548}, {25, 3.931, 0.708, 0.153, 0.459, 1.541},
}};

void requireFinite(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError("value " + std::to_string(i + 1) + " of the series is not a finite number");
}

void checkBaseline(std::size_t count, std::size_t begin, std::size_t end, std::size_t minimum, const char* what) {
  if (begin >= end || end > count || end - begin < minimum)
    throw InputError("the baseline [" + std::to_string(begin + 1) + ", " + std::to_string(end) + "] of " +
                     std::to_string(count) + " " + what + " needs at least " + std::to_string(minimum) + " " + what +
                     " inside the series");
}

double mean(std::vector<double>::const_iterator a, std::vector<double>::const_iterator b) {
  return std::accumulate(a, b, 0.0) / double(b - a);
}

// +1 above the centre line, -1 below, 0 on it.
int side(double v, double center) { return v > center ? 1 : (v < center ? -1 : 0); }

// Beyond k sigma on the side `s` (+1 / -1).
bool beyond(double v, double center, double sigma, double k, int s) {
  return s > 0 ? v > center + k * sigma : v < center - k * sigma;
}

struct RuleText {
  RuleSet set;
  int rule;
  const char* description;
};
constexpr RuleText kRuleTexts[] = {
    {RuleSet::WesternElectric, 1, "1 point beyond 3 sigma"},
    {RuleSet::WesternElectric, 2, "2 of 3 points in a row beyond 2 sigma on one side"},
    {RuleSet::WesternElectric, 3, "4 of 5 points in a row beyond 1 sigma on one side"},
    {RuleSet::WesternElectric, 4, "8 points in a row on one side of the centre line"},
    {RuleSet::Nelson, 1, "1 point beyond 3 sigma"},
    {RuleSet::Nelson, 2, "9 points in a row on one side of the centre line"},
    {RuleSet::Nelson, 3, "6 points in a row steadily increasing or decreasing"},
    {RuleSet::Nelson, 4, "14 points in a row alternating up and down"},
    {RuleSet::Nelson, 5, "2 of 3 points in a row beyond 2 sigma on one side"},
    {RuleSet::Nelson, 6, "4 of 5 points in a row beyond 1 sigma on one side"},
    {RuleSet::Nelson, 7, "15 points in a row within 1 sigma"},
    {RuleSet::Nelson, 8, "8 points in a row beyond 1 sigma, none within"},
};

}  // namespace

const ChartConstants& chartConstants(int n) {
  if (n < 2 || n > 25)
    throw InputError("a subgroup size of " + std::to_string(n) + " is outside the control-chart tables (2 to 25)");
  return kConstants[std::size_t(n - 2)];
}

IndividualsChart individualsChart(const std::vector<double>& values, std::size_t baseline_begin,
                                  std::optional<std::size_t> baseline_end) {
  requireFinite(values);
  IndividualsChart c;
  c.baseline_begin = baseline_begin;
  c.baseline_end = baseline_end.value_or(values.size());
  checkBaseline(values.size(), c.baseline_begin, c.baseline_end, 2, "values");
  c.moving_ranges.reserve(values.empty() ? 0 : values.size() - 1);
  for (std::size_t i = 1; i < values.size(); ++i) c.moving_ranges.push_back(std::abs(values[i] - values[i - 1]));
  // The baseline's moving ranges are those between two of its own values.
  const auto& k = chartConstants(2);
  const double mr_bar =
      mean(c.moving_ranges.begin() + long(c.baseline_begin), c.moving_ranges.begin() + long(c.baseline_end - 1));
  const double center = mean(values.begin() + long(c.baseline_begin), values.begin() + long(c.baseline_end));
  c.sigma_within = mr_bar / k.d2;
  c.individuals = {center, center - 3 * c.sigma_within, center + 3 * c.sigma_within};
  c.moving_range = {mr_bar, k.D3 * mr_bar, k.D4 * mr_bar};
  return c;
}

XbarRChart xbarRChart(const std::vector<double>& values, int n, std::size_t baseline_begin,
                      std::optional<std::size_t> baseline_end) {
  requireFinite(values);
  const auto& k = chartConstants(n);
  XbarRChart c;
  c.subgroup_size = n;
  for (std::size_t g = 0; (g + 1) * std::size_t(n) <= values.size(); ++g) {
    const auto a = values.begin() + long(g * std::size_t(n)), b = a + n;
    c.means.push_back(mean(a, b));
    const auto [lo, hi] = std::minmax_element(a, b);
    c.ranges.push_back(*hi - *lo);
  }
  c.baseline_begin = baseline_begin;
  c.baseline_end = baseline_end.value_or(c.means.size());
  checkBaseline(c.means.size(), c.baseline_begin, c.baseline_end, 1, "subgroups");
  const auto b0 = long(c.baseline_begin), b1 = long(c.baseline_end);
  const double grand = mean(c.means.begin() + b0, c.means.begin() + b1);
  const double r_bar = mean(c.ranges.begin() + b0, c.ranges.begin() + b1);
  c.sigma_within = r_bar / k.d2;
  c.xbar = {grand, grand - k.A2 * r_bar, grand + k.A2 * r_bar};
  c.range = {r_bar, k.D3 * r_bar, k.D4 * r_bar};
  return c;
}

std::string RuleViolation::name() const {
  return std::string(set == RuleSet::Nelson ? "nelson_" : "western_electric_") + std::to_string(rule);
}

std::string RuleViolation::description() const {
  for (const auto& t : kRuleTexts)
    if (t.set == set && t.rule == rule) return t.description;
  return {};
}

std::vector<RuleViolation> findRuleViolations(const std::vector<double>& x, double center, double sigma, RuleSet set) {
  requireFinite(x);
  if (!(sigma > 0) || !std::isfinite(sigma) || !std::isfinite(center))
    throw InputError("the rules need a finite centre line and a sigma above zero (all values equal?)");
  std::vector<RuleViolation> out;
  const std::size_t n = x.size();
  auto add = [&](int rule, std::size_t i, std::size_t first) { out.push_back({set, rule, i, first}); };

  // Points beyond k sigma on the completing point's side among the last m, the completing one among them.
  // Near the series' start the window is what there is: 2 of the first 2 is 2 of 3.
  auto kOfM = [&](std::size_t i, std::size_t k, std::size_t m, double zone, int rule) {
    const int s = side(x[i], center);
    if (s == 0 || !beyond(x[i], center, sigma, zone, s)) return;
    const std::size_t first = i + 1 >= m ? i + 1 - m : 0;
    std::size_t count = 0;
    for (std::size_t j = first; j <= i; ++j) count += beyond(x[j], center, sigma, zone, s);
    if (count >= k) add(rule, i, first);
  };
  // Length of the run ending at i for which `same(j - 1, j)` held at every step.
  std::size_t same_side = 0, trend = 0, alternate = 0, inside1 = 0, outside1 = 0;
  int trend_dir = 0, last_diff = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int s = side(x[i], center);
    same_side = (s != 0 && i > 0 && side(x[i - 1], center) == s) ? same_side + 1 : (s != 0 ? 1 : 0);
    const int d = i == 0 ? 0 : side(x[i], x[i - 1]);  // +1 up, -1 down, 0 equal
    trend = (d != 0 && d == trend_dir) ? trend + 1 : (d != 0 ? 2 : 1);
    trend_dir = d;
    alternate = (d != 0 && last_diff != 0 && d == -last_diff) ? alternate + 1 : (d != 0 ? 2 : 1);
    last_diff = d;
    const bool within1 = std::abs(x[i] - center) < sigma;
    const bool out1 = std::abs(x[i] - center) > sigma;
    inside1 = within1 ? inside1 + 1 : 0;
    outside1 = out1 ? outside1 + 1 : 0;
    const bool beyond3 = s != 0 && beyond(x[i], center, sigma, 3, s);

    if (set == RuleSet::WesternElectric) {
      if (beyond3) add(1, i, i);
      kOfM(i, 2, 3, 2, 2);
      kOfM(i, 4, 5, 1, 3);
      if (same_side >= 8) add(4, i, i - 7);
    } else {
      if (beyond3) add(1, i, i);
      if (same_side >= 9) add(2, i, i - 8);
      if (trend >= 6) add(3, i, i - 5);
      if (alternate >= 14) add(4, i, i - 13);
      kOfM(i, 2, 3, 2, 5);
      kOfM(i, 4, 5, 1, 6);
      if (inside1 >= 15) add(7, i, i - 14);
      if (outside1 >= 8) add(8, i, i - 7);
    }
  }
  return out;
}

Capability capability(const std::vector<double>& values, double sigma_within, std::optional<double> lsl,
                      std::optional<double> usl) {
  requireFinite(values);
  if (values.size() < 2) throw InputError("capability needs at least 2 values");
  if (!lsl && !usl) throw InputError("capability needs a lower or an upper specification limit");
  if (lsl && usl && !(*lsl < *usl))
    throw InputError("the lower specification limit " + formatNumber(*lsl) + " is not below the upper " +
                     formatNumber(*usl));
  if (!(sigma_within > 0) || !std::isfinite(sigma_within))
    throw InputError("capability needs a within sigma above zero (all values equal?)");
  Capability c;
  c.n = values.size();
  c.lsl = lsl;
  c.usl = usl;
  c.mean = mean(values.begin(), values.end());
  double ss = 0;
  for (double v : values) ss += (v - c.mean) * (v - c.mean);
  c.sigma_overall = std::sqrt(ss / double(values.size() - 1));
  c.sigma_within = sigma_within;
  auto indices = [&](double sigma, std::optional<double>& p, std::optional<double>& pk, std::optional<double>* upper,
                     std::optional<double>* lower) {
    std::optional<double> u, l;
    if (usl) u = (*usl - c.mean) / (3 * sigma);
    if (lsl) l = (c.mean - *lsl) / (3 * sigma);
    if (usl && lsl) p = (*usl - *lsl) / (6 * sigma);
    pk = u && l ? std::min(*u, *l) : (u ? u : l);
    if (upper) *upper = u;
    if (lower) *lower = l;
  };
  indices(c.sigma_within, c.cp, c.cpk, &c.cpu, &c.cpl);
  if (c.sigma_overall > 0) indices(c.sigma_overall, c.pp, c.ppk, nullptr, nullptr);
  return c;
}

}  // namespace wb::production
