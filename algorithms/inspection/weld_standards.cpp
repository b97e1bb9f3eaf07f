#include "algorithms/inspection/weld_standards.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/inspection/standard_texts.h"

namespace wb {

extern const char* const kIso5817FilletJson;
extern const char* const kAwsD11FilletJson;

namespace grading_params {
const ParamDecl& level() {
  static const ParamDecl d =
      Param::choice("level", {"B", "C", "D"})
          .label(QT_TRANSLATE_NOOP("wb::Params", "Quality level"))
          .byDefault("C")
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "The ISO 5817 quality level on the drawing; the verdict is given at it."));
  return d;
}
const ParamDecl& nominalThroat() {
  static const ParamDecl d =
      Param::real("nominal_throat_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Nominal throat"))
          .unit("mm")
          .range(0, 100)
          .step(0.1)
          .byDefault(0.0)
          .help(
              QT_TRANSLATE_NOOP("wb::Params",
                                "Throat thickness a on the drawing, for ISO 5817's throat checks; 0 = not given (those "
                                "checks are skipped)."));
  return d;
}
const ParamDecl& nominalLeg() {
  static const ParamDecl d =
      Param::real("nominal_leg_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Nominal leg"))
          .unit("mm")
          .range(0, 100)
          .step(0.1)
          .byDefault(0.0)
          .help(QT_TRANSLATE_NOOP(
              "wb::Params", "Fillet weld size (leg) on the drawing, for AWS D1.1's undersize check; 0 = not given."));
  return d;
}
}  // namespace grading_params

const StageDecl& gradingDecl() {
  static const StageDecl d{
      "weld_grading",
      QT_TRANSLATE_NOOP("wb::Params", "Weld grading"),
      QT_TRANSLATE_NOOP("wb::Params", "Grades the measured weld against ISO 5817 and AWS D1.1 limit tables."),
      {
          grading_params::level(),
          grading_params::nominalThroat(),
          Param::real("tolerance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Imperfection tolerance"))
              .unit("mm")
              .range(0, 10)
              .step(0.01)
              .byDefault(0.1)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "Deviations up to this size (the measurement's uncertainty) are not imperfections: a "
                  "throat this much under the nominal is not too small and adds no short-imperfection "
                  "length.")),
          grading_params::nominalLeg(),
      }};
  return d;
}

GradingOptions gradingOptionsFrom(const nlohmann::json& p) {
  GradingOptions o;
  o.level = p.value("level", std::string("C"));
  o.nominal_throat_mm = p.value("nominal_throat_mm", 0.0);
  o.nominal_leg_mm = p.value("nominal_leg_mm", 0.0);
  o.tolerance_mm = p.value("tolerance_mm", 0.1);
  return o;
}

namespace {

const std::vector<std::string>& knownQuantities() {
  static const std::vector<std::string> q = {
      "convexity_mm",     "face_width_mm",     "throat_mm",        "asymmetry_mm",      "toe_angle_min_deg",
      "throat_excess_mm", "throat_deficit_mm", "leg_undersize_mm", "nominal_throat_mm", "nominal_leg_mm"};
  return q;
}

bool known(const std::string& q) {
  const auto& k = knownQuantities();
  return std::find(k.begin(), k.end(), q) != k.end();
}

void checkLimit(const nlohmann::json& lim, const std::string& where, const std::string& source) {
  if (!lim.is_object()) throwInput(source, where + ": expected an object");
  if (lim.value("unlimited", false) || lim.value("not_permitted", false)) return;
  if (lim.contains("basis") && (!lim["basis"].is_string() || !known(lim["basis"].get<std::string>())))
    throwInput(source, where + ".basis: unknown quantity " + lim["basis"].dump());
  if (lim.contains("basis_fallback") &&
      (!lim["basis_fallback"].is_string() || !known(lim["basis_fallback"].get<std::string>())))
    throwInput(source, where + ".basis_fallback: unknown quantity " + lim["basis_fallback"].dump());
  if (lim.contains("steps")) {
    if (!lim["steps"].is_array() || lim["steps"].empty()) throwInput(source, where + ".steps: expected a list");
    if (!lim.contains("basis")) throwInput(source, where + ": steps need a basis");
    for (std::size_t i = 0; i < lim["steps"].size(); ++i)
      if (!lim["steps"][i].contains("limit") || !lim["steps"][i]["limit"].is_number())
        throwInput(source, where + ".steps[" + std::to_string(i) + "].limit: expected a number");
    return;
  }
  if (!lim.contains("const") || !lim["const"].is_number())
    throwInput(source, where + ".const: expected a number (or unlimited, not_permitted, steps)");
  if (lim.contains("coef") && !lim.contains("basis")) throwInput(source, where + ": coef needs a basis");
  for (const char* k : {"coef", "max"})
    if (lim.contains(k) && !lim[k].is_number()) throwInput(source, where + "." + k + ": expected a number");
}

struct Limit {
  enum Kind { Unlimited, NotPermitted, Value, NotChecked } kind = NotChecked;
  double value = 0;
  bool is_short = false;
  std::string formula;  // how the value came about, for reasons
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

Limit evalLimit(const nlohmann::json& lim, const std::map<std::string, double>& q) {
  Limit r;
  r.is_short = lim.value("short", false);
  if (lim.value("unlimited", false)) {
    r.kind = Limit::Unlimited;
    return r;
  }
  if (lim.value("not_permitted", false)) {
    r.kind = Limit::NotPermitted;
    r.formula = "not permitted";
    return r;
  }
  double basis = 0;
  std::string basis_name;
  if (lim.contains("basis")) {
    basis_name = lim["basis"].get<std::string>();
    auto it = q.find(basis_name);
    if ((it == q.end() || !(it->second > 0)) && lim.contains("basis_fallback")) {
      basis_name = lim["basis_fallback"].get<std::string>();
      it = q.find(basis_name);
    }
    if (it == q.end() || !std::isfinite(it->second)) return r;  // NotChecked
    basis = it->second;
  }
  r.kind = Limit::Value;
  if (lim.contains("steps")) {
    for (const auto& st : lim["steps"]) {
      if (st.contains("basis_le") && !(basis <= st["basis_le"].get<double>())) continue;
      if (st.contains("basis_lt") && !(basis < st["basis_lt"].get<double>())) continue;
      r.value = st["limit"].get<double>();
      r.formula = num(r.value) + " for " + basis_name + " " + num(basis);
      return r;
    }
    r.kind = Limit::NotChecked;
    return r;
  }
  const double c = lim["const"].get<double>(), k = lim.value("coef", 0.0);
  r.value = c + k * basis;
  r.formula = num(c);
  if (k != 0) r.formula += " + " + num(k) + " x " + basis_name + " " + num(basis);
  if (lim.contains("max") && lim["max"].get<double>() < r.value) {
    r.value = lim["max"].get<double>();
    r.formula = "max " + num(r.value);
  }
  return r;
}

std::map<std::string, double> sliceQuantities(const TJointSlice& s, const TJointResult& res, const GradingOptions& o) {
  std::map<std::string, double> q;
  q["throat_mm"] = s.throat_mm;
  q["asymmetry_mm"] = s.asymmetry_mm;
  if (res.measures_face) {
    q["convexity_mm"] = s.convexity_mm;
    q["face_width_mm"] = s.face_width_mm;
    q["toe_angle_min_deg"] = std::min(s.toe_angle_base_deg, s.toe_angle_rib_deg);
  } else {
    q["face_width_mm"] = s.face_width_mm;
  }
  if (o.nominal_throat_mm > 0) {
    q["nominal_throat_mm"] = o.nominal_throat_mm;
    q["throat_excess_mm"] = s.throat_mm - o.nominal_throat_mm;
    q["throat_deficit_mm"] = o.nominal_throat_mm - s.throat_mm;
  }
  if (o.nominal_leg_mm > 0) {
    q["nominal_leg_mm"] = o.nominal_leg_mm;
    q["leg_undersize_mm"] = o.nominal_leg_mm - std::min(s.leg_height_mm, s.leg_width_mm);
  }
  return q;
}

std::string unitOf(const std::string& quantity) {
  return quantity.size() > 4 && quantity.compare(quantity.size() - 4, 4, "_deg") == 0 ? " deg" : " mm";
}

}  // namespace

LimitTable parseLimitTable(const std::string& text, const std::string& source) {
  LimitTable t;
  t.source = source;
  t.data = parseJson(text, source);
  const auto& d = t.data;
  if (!d.is_object()) throwInput(source, "expected a JSON object");
  if (!d.contains("standard") || !d["standard"].is_string()) throwInput(source, "standard: expected a name");
  if (!d.contains("levels") || !d["levels"].is_array() || d["levels"].empty())
    throwInput(source, "levels: expected a list of level names");
  if (!d.contains("checks") || !d["checks"].is_array()) throwInput(source, "checks: expected a list");
  for (std::size_t i = 0; i < d["checks"].size(); ++i) {
    const auto& c = d["checks"][i];
    const std::string where = "checks[" + std::to_string(i) + "]";
    for (const char* k : {"id", "name", "quantity", "compare"})
      if (!c.contains(k) || !c[k].is_string()) throwInput(source, where + "." + k + ": expected text");
    if (!known(c["quantity"].get<std::string>()))
      throwInput(source, where + ".quantity: unknown quantity " + c["quantity"].dump());
    const std::string cmp = c["compare"].get<std::string>();
    if (cmp != "le" && cmp != "ge") throwInput(source, where + ".compare: expected \"le\" or \"ge\"");
    if (!c.contains("limits") || !c["limits"].is_object()) throwInput(source, where + ".limits: expected an object");
    for (const auto& lv : d["levels"]) {
      const std::string level = lv.get<std::string>();
      if (!c["limits"].contains(level)) throwInput(source, where + ".limits: no limit for level " + level);
      checkLimit(c["limits"][level], where + ".limits." + level, source);
    }
  }
  return t;
}

const LimitTable& iso5817FilletTable() {
  static const LimitTable t = parseLimitTable(kIso5817FilletJson, "resources/standards/iso5817_fillet.json");
  return t;
}

const LimitTable& awsD11FilletTable() {
  static const LimitTable t = parseLimitTable(kAwsD11FilletJson, "resources/standards/aws_d1_1_fillet.json");
  return t;
}

Grade gradeWeld(const TJointResult& res, const LimitTable& table, const GradingOptions& opt,
                const std::string& required_level) {
  const auto& d = table.data;
  Grade g;
  const std::size_t ns = res.slices.size();
  g.slices.assign(ns, nlohmann::json::object());
  const double step = ns >= 2 ? res.slices[1].s_mm - res.slices[0].s_mm : std::max(res.weld_length_mm, 1.0);
  std::vector<std::map<std::string, double>> quantities(ns);
  int unmeasured = 0;
  for (std::size_t i = 0; i < ns; ++i) {
    if (res.slices[i].valid)
      quantities[i] = sliceQuantities(res.slices[i], res, opt);
    else
      ++unmeasured;
  }
  // The short-imperfection rule of the table (or of a check).
  auto shortAllowance = [&](const nlohmann::json& check, double& window, double& allowed) {
    const nlohmann::json& si = check.contains("short_imperfection") ? check["short_imperfection"]
                                                                    : d.value("short_imperfection", nlohmann::json());
    const double length = std::max(res.weld_length_mm, step);
    if (si.contains("max_fraction")) {
      window = length;
      allowed = si["max_fraction"].get<double>() * length;
    } else {
      window = si.value("per_length_mm", 100.0);
      allowed = si.value("max_length_mm", 25.0);
      if (length < window) allowed *= length / window, window = length;
    }
  };

  g.summary["standard"] = d["standard"];
  g.summary["title"] = d.value("title", "");
  g.summary["table"] = table.source;
  nlohmann::json levels = nlohmann::json::object();
  nlohmann::json checks_out = nlohmann::json::array();
  for (const auto& lv : d["levels"]) {
    const std::string level = lv.get<std::string>();
    levels[level] = {{"verdict", "pass"}, {"reasons", nlohmann::json::array()}, {"notes", nlohmann::json::array()}};
    for (std::size_t i = 0; i < ns; ++i)
      g.slices[i][level] = {{"verdict", res.slices[i].valid ? "pass" : "not measured"},
                            {"reasons", nlohmann::json::array()}};
  }
  for (const auto& c : d["checks"]) {
    const std::string id = c["id"].get<std::string>(), name = c["name"].get<std::string>();
    const std::string quantity = c["quantity"].get<std::string>();
    const bool ge = c["compare"].get<std::string>() == "ge";
    const std::string label = name + " (" + id + ")";
    nlohmann::json cj = {{"id", id}, {"name", name}, {"quantity", quantity}, {"levels", nlohmann::json::object()}};
    for (const auto& lv : d["levels"]) {
      const std::string level = lv.get<std::string>();
      const nlohmann::json& lim = c["limits"][level];
      nlohmann::json& L = levels[level];
      nlohmann::json lj = nlohmann::json::object();
      if (c.contains("needs") && !(c["needs"].get<std::string>() == "nominal_throat_mm" ? opt.nominal_throat_mm > 0
                                                                                        : opt.nominal_leg_mm > 0)) {
        L["notes"].push_back(label + ": not checked, needs " + c["needs"].get<std::string>());
        lj["status"] = "not checked";
        cj["levels"][level] = lj;
        continue;
      }
      int failed = 0, checked = 0, short_count = 0;
      double worst = std::nan(""), worst_limit = std::nan(""), worst_s = 0, fail_lo = 0, fail_hi = 0;
      std::string worst_formula;
      std::vector<double> short_s;  // positions of slices with a short imperfection
      bool unlimited = false;
      for (std::size_t i = 0; i < ns; ++i) {
        if (!res.slices[i].valid) continue;
        const auto& q = quantities[i];
        const auto it = q.find(quantity);
        if (it == q.end() || !std::isfinite(it->second)) continue;
        const Limit lm = evalLimit(lim, q);
        if (lm.kind == Limit::NotChecked) continue;
        ++checked;
        if (lm.kind == Limit::Unlimited) {
          unlimited = true;
          continue;
        }
        const double v = it->second;
        // Sizes in mm within the tolerance are no imperfection; "not
        // permitted" is then a limit of the tolerance.
        const double tol = ge ? 0.0 : opt.tolerance_mm;
        const double limit = lm.kind == Limit::NotPermitted ? tol : lm.value;
        const double excess = ge ? limit - v : v - limit;  // > 0: beyond the limit
        const bool beyond = excess > 0;
        const bool imperfection = lm.is_short && (ge ? v < 0 : v > tol);
        if (!std::isfinite(worst) || excess > (ge ? worst_limit - worst : worst - worst_limit)) {
          worst = v;
          worst_limit = limit;
          worst_s = res.slices[i].s_mm;
          worst_formula = lm.formula;
        }
        auto& sj = g.slices[i][level];
        if (beyond) {
          if (failed == 0) fail_lo = res.slices[i].s_mm;
          fail_hi = res.slices[i].s_mm;
          ++failed;
          sj["verdict"] = "fail";
          sj["reasons"].push_back(label + ": " + num(v) + unitOf(quantity) + (ge ? " < " : " > ") + num(limit) +
                                  unitOf(quantity) + " (" + lm.formula + ")");
        } else if (imperfection) {
          ++short_count;
          short_s.push_back(res.slices[i].s_mm);
          if (!sj.contains("notes")) sj["notes"] = nlohmann::json::array();
          sj["notes"].push_back(label + ", short imperfection: " + num(v) + unitOf(quantity) + " within " + num(limit) +
                                unitOf(quantity));
        }
      }
      if (checked == 0) {
        L["notes"].push_back(label + ": not checked (the method does not measure " + quantity + ")");
        lj["status"] = "not checked";
        cj["levels"][level] = lj;
        continue;
      }
      lj["status"] = unlimited && failed == 0 ? "unlimited" : (failed ? "fail" : "pass");
      lj["checked_slices"] = checked;
      lj["failed_slices"] = failed;
      if (std::isfinite(worst)) {
        lj["worst"] = worst;
        lj["worst_limit"] = worst_limit;
        lj["worst_s_mm"] = worst_s;
        lj["limit_rule"] = worst_formula;
      }
      if (failed) {
        L["verdict"] = "fail";
        L["reasons"].push_back(label + ": " + std::to_string(failed) + " of " + std::to_string(checked) +
                               " slices beyond the limit (s " + num(fail_lo) + " to " + num(fail_hi) + " mm), worst " +
                               num(worst) + unitOf(quantity) + (ge ? " < " : " > ") + num(worst_limit) +
                               unitOf(quantity) + " at s " + num(worst_s) + " mm");
      }
      if (short_count) {
        double window = 100, allowed = 25;
        shortAllowance(c, window, allowed);
        // Longest total length of short imperfections within any window.
        double most = 0;
        for (std::size_t a = 0, b = 0; a < short_s.size(); ++a) {
          while (b < short_s.size() && short_s[b] < short_s[a] + window - 1e-9) ++b;
          most = std::max(most, double(b - a) * step);
        }
        lj["short_imperfections_mm"] = most;
        lj["short_allowed_mm"] = allowed;
        if (most > allowed + 1e-9) {
          L["verdict"] = "fail";
          L["reasons"].push_back(label + ": short imperfections total " + num(most) + " mm within " + num(window) +
                                 " mm of weld, more than the " + num(allowed) + " mm allowed");
        } else {
          L["notes"].push_back(label + ": short imperfections over " + num(most) + " mm (allowed " + num(allowed) +
                               " mm in " + num(window) + " mm)");
        }
      }
      cj["levels"][level] = lj;
    }
    checks_out.push_back(cj);
  }
  for (auto& [level, L] : levels.items()) {
    if (unmeasured)
      L["notes"].push_back(std::to_string(unmeasured) + " of " + std::to_string(ns) +
                           " slices could not be measured and are not graded");
    if (L["verdict"] == "pass" && L["reasons"].empty()) L["reasons"].push_back(kEveryCheckWithinLimits);
  }
  g.summary["levels"] = levels;
  g.summary["checks"] = checks_out;
  if (!required_level.empty() && levels.contains(required_level)) {
    g.summary["level"] = required_level;
    g.summary["verdict"] = levels[required_level]["verdict"];
    std::string reason;
    for (const auto& r : levels[required_level]["reasons"])
      reason += (reason.empty() ? "" : "; ") + r.get<std::string>();
    g.summary["reason"] = reason;
  }
  return g;
}

SpecLimits specLimits(const LimitTable& table, const std::string& quantity, const std::string& level,
                      const GradingOptions& opt) {
  const auto& d = table.data;
  const auto& levels = d["levels"];
  if (std::find(levels.begin(), levels.end(), level) == levels.end())
    throwInput(table.source, "no level \"" + level + "\" (levels: " + levels.dump() + ")");
  // The options a limit's basis may be: nothing of a slice's own.
  std::map<std::string, double> basis;
  if (opt.nominal_throat_mm > 0) basis["nominal_throat_mm"] = opt.nominal_throat_mm;
  if (opt.nominal_leg_mm > 0) basis["nominal_leg_mm"] = opt.nominal_leg_mm;
  const bool leg = quantity == "leg_height_mm" || quantity == "leg_width_mm";
  SpecLimits out;
  const std::string who = d.value("standard", table.source);
  for (const auto& c : d["checks"]) {
    const std::string q = c["quantity"].get<std::string>(), id = c.value("id", q);
    const bool ge = c.value("compare", "le") == "ge";
    // The check's quantity as an offset about a nominal: value = nominal + sign x checked quantity.
    double nominal = 0, sign = 0;
    const char* needs = nullptr;
    if (q == quantity) {
      sign = 1;
    } else if (quantity == "throat_mm" && (q == "throat_excess_mm" || q == "throat_deficit_mm")) {
      sign = q == "throat_excess_mm" ? 1 : -1;
      nominal = opt.nominal_throat_mm;
      needs = "nominal_throat_mm";
    } else if (leg && q == "leg_undersize_mm") {
      sign = -1;
      nominal = opt.nominal_leg_mm;
      needs = "nominal_leg_mm";
    } else {
      continue;
    }
    if (!c["limits"].contains(level)) continue;
    const std::string where = who + " " + id + " (" + level + ")";
    if (needs && !(nominal > 0)) {
      out.notes.push_back(where + ": needs " + needs);
      continue;
    }
    const Limit lm = evalLimit(c["limits"][level], basis);
    if (lm.kind == Limit::Unlimited) continue;
    if (lm.kind == Limit::NotChecked) {
      out.notes.push_back(where + ": the limit depends on each slice's " +
                          c["limits"][level].value("basis", std::string("measurement")));
      continue;
    }
    const double limit = lm.kind == Limit::NotPermitted ? (ge ? 0.0 : opt.tolerance_mm) : lm.value;
    const double value = nominal + sign * limit;
    // An upper limit on the checked quantity bounds the measured one above when it grows with it.
    const bool upper = (sign > 0) != ge;
    auto& slot = upper ? out.upper : out.lower;
    if (!slot || (upper ? value < *slot : value > *slot)) slot = value;
    const std::string formula = lm.kind == Limit::NotPermitted ? "not permitted beyond the tolerance " + num(limit)
                                : lm.formula.empty()           ? num(limit)
                                                               : lm.formula;
    out.sources.push_back(
        where + ": " + (upper ? "upper " : "lower ") + num(value) +
        (needs ? std::string(" = nominal ") + num(nominal) + (sign > 0 ? " + " : " - ") + "(" + formula + ")"
               : " (" + formula + ")"));
  }
  return out;
}

}  // namespace wb
