#include "production/spc_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"

namespace wb::production {

const StageDecl& spcDecl() {
  static const StageDecl d{
      "spc",
      QT_TRANSLATE_NOOP("wb::Params", "Control chart"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "A Shewhart control chart of one recorded quantity with run rules and process capability."),
      {
          Param::choice("chart", {"individuals", "xbar_r"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Chart"))
              .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Individuals and moving range"),
                             QT_TRANSLATE_NOOP("wb::Params", "X-bar and R")})
              .choiceHelp({QT_TRANSLATE_NOOP("wb::Params", "One point per inspection; sigma from the moving range."),
                           QT_TRANSLATE_NOOP("wb::Params",
                                             "One point per subgroup of consecutive inspections; sigma from the "
                                             "mean range.")})
              .byDefault("individuals")
              .help(QT_TRANSLATE_NOOP("wb::Params", "Which Shewhart chart to draw.")),
          Param::integer("subgroup_size")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Subgroup size"))
              .range(2, 25)
              .step(1)
              .byDefault(5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Consecutive inspections per subgroup of the X-bar and R chart.")),
          Param::choice("rule_set", {"nelson", "western_electric"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Run rules"))
              .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Nelson (8 rules)"),
                             QT_TRANSLATE_NOOP("wb::Params", "Western Electric (4 rules)")})
              .byDefault("nelson")
              .help(QT_TRANSLATE_NOOP("wb::Params", "The rules that flag a process out of control.")),
          Param::integer("baseline_first")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Baseline from"))
              .range(1, 1e9)
              .step(1)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "The first chart point (1 = the oldest) of the stretch the control limits "
                                      "are computed from.")),
          Param::integer("baseline_count")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Baseline points"))
              .range(0, 1e9)
              .step(1)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "How many chart points the control limits come from; 0 = all from the first.")),
          Param::text("lsl")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Lower specification limit"))
              .byDefault("")
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "In the quantity's unit; empty = none, or the standard's when one is chosen.")),
          Param::text("usl")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Upper specification limit"))
              .byDefault("")
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "In the quantity's unit; empty = none, or the standard's when one is chosen.")),
          Param::choice("spec_standard", {"none", "iso5817", "aws_d1_1"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Limits from"))
              .choiceLabels({QT_TRANSLATE_NOOP("wb::Params", "Given limits only"),
                             QT_TRANSLATE_NOOP("wb::Params", "ISO 5817 at the quality level"),
                             QT_TRANSLATE_NOOP("wb::Params", "AWS D1.1 (statically loaded)")})
              .byDefault("none")
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Specification limits from a weld standard's table at the level and "
                                      "nominal sizes (throat about the nominal throat, legs about the nominal leg).")),
      }};
  return d;
}

namespace {

std::optional<double> limitText(const nlohmann::json& spc, const char* key, const std::string& source) {
  const std::string text = spc.value(key, std::string());
  if (text.find_first_not_of(" \t") == std::string::npos) return std::nullopt;
  double v = 0;
  if (!parseNumberText(text, v) || !std::isfinite(v))
    throwInput(source, std::string(key) + " '" + text + "' is not a number (leave it empty for none)");
  return v;
}

}  // namespace

SpcOptions spcOptionsFrom(const nlohmann::json& spc, const nlohmann::json& grading, const std::string& source) {
  SpcOptions o;
  o.chart = spc.value("chart", o.chart);
  o.subgroup_size = spc.value("subgroup_size", o.subgroup_size);
  o.rule_set =
      spc.value("rule_set", std::string("nelson")) == "western_electric" ? RuleSet::WesternElectric : RuleSet::Nelson;
  o.baseline_first = spc.value("baseline_first", std::size_t(1));
  o.baseline_count = spc.value("baseline_count", std::size_t(0));
  o.lsl = limitText(spc, "lsl", source);
  o.usl = limitText(spc, "usl", source);
  o.standard = spc.value("spec_standard", o.standard);
  o.grading = gradingOptionsFrom(grading);
  return o;
}

SpcReport evaluateSpc(const std::string& quantity, const std::vector<double>& values, const SpcOptions& o) {
  SpcReport r;
  r.quantity = quantity;
  const bool subgroups = o.chart == "xbar_r";
  const std::size_t points = subgroups ? values.size() / std::size_t(std::max(o.subgroup_size, 1)) : values.size();
  const std::size_t need = subgroups ? 1 : 2;
  if (points < std::max<std::size_t>(need, 2))
    throw InputError(std::to_string(values.size()) + " values of " + quantity + " are too few for " +
                     (subgroups ? "two subgroups of " + std::to_string(o.subgroup_size) : std::string("a chart")) +
                     " (at least " + std::to_string(subgroups ? 2 * o.subgroup_size : 2) + ")");
  r.baseline_begin = o.baseline_first - 1;
  r.baseline_end = o.baseline_count == 0 ? points : std::min(points, r.baseline_begin + o.baseline_count);
  if (r.baseline_begin >= points)
    throw InputError("the baseline starts at point " + std::to_string(o.baseline_first) + " but the chart has " +
                     std::to_string(points) + " points");
  if (subgroups) {
    const XbarRChart c = xbarRChart(values, o.subgroup_size, r.baseline_begin, r.baseline_end);
    r.values = c.means;
    r.spread = c.ranges;
    r.limits = c.xbar;
    r.spread_limits = c.range;
    r.sigma_within = c.sigma_within;
  } else {
    const IndividualsChart c = individualsChart(values, r.baseline_begin, r.baseline_end);
    r.values = values;
    r.spread = c.moving_ranges;
    r.limits = c.individuals;
    r.spread_limits = c.moving_range;
    r.sigma_within = c.sigma_within;
  }
  if (!(r.sigma_within > 0))
    throw InputError("every value of " + quantity + " in the baseline is the same: the chart has no spread");
  // The rules test the chart's points against its own centre line and sigma (of a mean, for subgroups).
  const double point_sigma = subgroups ? r.sigma_within / std::sqrt(double(o.subgroup_size)) : r.sigma_within;
  r.violations = findRuleViolations(r.values, r.limits.center, point_sigma, o.rule_set);

  if (o.standard != "none") {
    const LimitTable& table = o.standard == "aws_d1_1" ? awsD11FilletTable() : iso5817FilletTable();
    const std::string level = o.standard == "aws_d1_1" ? table.data["levels"][0].get<std::string>() : o.grading.level;
    r.spec = specLimits(table, quantity, level, o.grading);
  }
  if (o.lsl) r.spec.lower = o.lsl, r.spec.sources.push_back("given: lower " + formatNumber(*o.lsl));
  if (o.usl) r.spec.upper = o.usl, r.spec.sources.push_back("given: upper " + formatNumber(*o.usl));
  if (r.spec.lower || r.spec.upper) r.capability = capability(values, r.sigma_within, r.spec.lower, r.spec.upper);
  return r;
}

std::vector<std::string> rulesPerPoint(const SpcReport& report) {
  std::vector<std::string> out(report.values.size());
  for (const auto& v : report.violations)
    if (v.index < out.size()) out[v.index] += (out[v.index].empty() ? "" : ", ") + v.name();
  return out;
}

namespace {
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

std::size_t valuesPerPoint(const SpcOptions& o) { return o.chart == "xbar_r" ? std::size_t(o.subgroup_size) : 1; }

std::size_t lastValueOf(std::size_t point, const SpcOptions& o, std::size_t series_size) {
  return std::min(series_size - 1, (point + 1) * valuesPerPoint(o) - 1);
}

std::string spcPointsCsv(const SpcReport& report, const std::vector<SeriesPoint>& series, const SpcOptions& o) {
  const std::vector<std::string> rules = rulesPerPoint(report);
  const std::size_t per_point = valuesPerPoint(o);
  std::ostringstream csv;
  csv << "point,value,inspection_id,part_id,inspected_at,station,rules\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::size_t point = i / per_point;
    if (point >= report.values.size()) break;
    const auto& p = series[i];
    csv << point + 1 << ',' << formatNumber(p.value) << ',' << p.inspection_id << ',' << csvField(p.part_id) << ','
        << p.inspected_at << ',' << csvField(p.station) << ',' << csvField(rules[point]) << '\n';
  }
  return csv.str();
}

nlohmann::json spcReportJson(const SpcReport& r, const SpcOptions& o) {
  auto limitsJson = [](const ControlLimits& l) {
    return nlohmann::json{{"center", l.center}, {"lower", l.lower}, {"upper", l.upper}};
  };
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["quantity"] = r.quantity;
  j["chart_type"] = o.chart;
  j["points"] = r.values.size();
  j["control_limits"] = limitsJson(r.limits);
  j[o.chart == "xbar_r" ? "range_limits" : "moving_range_limits"] = limitsJson(r.spread_limits);
  j["sigma_within"] = r.sigma_within;
  j["baseline_points"] = {r.baseline_begin + 1, r.baseline_end};
  j["rules"] = o.rule_set == RuleSet::Nelson ? "nelson" : "western_electric";
  j["violations"] = nlohmann::json::array();
  for (const auto& v : r.violations)
    j["violations"].push_back(
        {{"rule", v.name()}, {"description", v.description()}, {"point", v.index + 1}, {"from_point", v.first + 1}});
  nlohmann::json spec;
  spec["lower"] = opt(r.spec.lower);
  spec["upper"] = opt(r.spec.upper);
  spec["sources"] = r.spec.sources;
  spec["notes"] = r.spec.notes;
  j["specification"] = spec;
  if (r.capability) {
    const Capability& c = *r.capability;
    j["capability"] = {{"n", c.n},
                       {"mean", c.mean},
                       {"sigma_within", c.sigma_within},
                       {"sigma_overall", c.sigma_overall},
                       {"cp", opt(c.cp)},
                       {"cpk", opt(c.cpk)},
                       {"cpu", opt(c.cpu)},
                       {"cpl", opt(c.cpl)},
                       {"pp", opt(c.pp)},
                       {"ppk", opt(c.ppk)}};
  } else {
    j["capability"] = nullptr;
  }
  return j;
}

}  // namespace wb::production
