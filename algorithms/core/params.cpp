#include "algorithms/core/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "algorithms/core/param_flags.h"

namespace wb {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Real:
      return "number";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::Choice:
      return "choice";
    case ParamType::Text:
      return "text";
    case ParamType::Vector3:
      return "[x, y, z]";
    case ParamType::Matrix4:
      return "4x4 matrix";
  }
  return "?";
}

std::string ParamDecl::describeRange() const {
  if (type == ParamType::Choice) {
    std::string s = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  if (type == ParamType::Boolean) return "true or false";
  if (type == ParamType::Text || type == ParamType::Matrix4) return paramTypeName(type);
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  std::string s;
  if (!lo && !hi)
    s = "any value";
  else {
    s = (lo && !min_exclusive) ? "[" : "(";
    s += lo ? formatNumber(min) : "-inf";
    s += ", ";
    s += hi ? formatNumber(max) : "inf";
    s += hi ? "]" : ")";
  }
  if (!unit.empty()) s += " " + unit;
  return s;
}

std::string fieldUnit(const std::string& field) {
  return field == "x" || field == "y" || field == "z" || field == "distance" ? "mm" : "";
}

std::string ParamDecl::unitIn(const nlohmann::json& params) const {
  if (unit_from.empty()) return unit;
  auto it = params.find(unit_from);
  return it != params.end() && it->is_string() ? fieldUnit(it->get<std::string>()) : unit;
}

Param::Param(std::string key, ParamType type) {
  d_.key = std::move(key);
  d_.type = type;
}
Param Param::real(std::string key) { return Param(std::move(key), ParamType::Real); }
Param Param::integer(std::string key) {
  Param p(std::move(key), ParamType::Integer);
  p.d_.step = 1;
  return p;
}
Param Param::boolean(std::string key) {
  Param p(std::move(key), ParamType::Boolean);
  p.d_.min = p.d_.max = 0;
  return p;
}
Param Param::choice(std::string key, std::vector<std::string> choices) {
  Param p(std::move(key), ParamType::Choice);
  p.d_.min = p.d_.max = 0;
  p.d_.choices = std::move(choices);
  if (!p.d_.choices.empty()) p.d_.default_value = p.d_.choices.front();
  return p;
}
Param Param::text(std::string key) {
  Param p(std::move(key), ParamType::Text);
  p.d_.min = p.d_.max = 0;
  p.d_.default_value = "";
  return p;
}
Param Param::vector3(std::string key) { return Param(std::move(key), ParamType::Vector3); }
Param Param::matrix4(std::string key) {
  Param p(std::move(key), ParamType::Matrix4);
  p.d_.min = p.d_.max = 0;
  p.d_.default_value = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
  return p;
}
Param& Param::label(const char* text) {
  d_.label = text;
  return *this;
}
Param& Param::help(const char* text) {
  d_.help = text;
  return *this;
}
Param& Param::unit(std::string unit) {
  d_.unit = std::move(unit);
  return *this;
}
Param& Param::range(double lo, double hi, Bound lower) {
  d_.min = lo;
  d_.max = hi;
  d_.min_exclusive = lower == Bound::Exclusive;
  return *this;
}
Param& Param::step(double step) {
  d_.step = step;
  return *this;
}
Param& Param::logScale(double lo, double hi) {
  if (!(lo > 0 && hi > lo)) throw std::logic_error("logScale of " + d_.key + " needs 0 < lo < hi");
  d_.log_lo = lo;
  d_.log_hi = hi;
  return *this;
}
Param& Param::byDefault(nlohmann::json value) {
  d_.default_value = std::move(value);
  return *this;
}
Param& Param::role(ParamRole role) {
  d_.role = role;
  return *this;
}
Param& Param::unitFrom(std::string fieldKey) {
  d_.unit_from = std::move(fieldKey);
  return *this;
}
Param& Param::choiceLabels(std::vector<const char*> labels) {
  d_.choice_labels = std::move(labels);
  return *this;
}
Param& Param::choiceHelp(std::vector<const char*> help) {
  d_.choice_help = std::move(help);
  return *this;
}
Param& Param::key(std::string key) {
  d_.key = std::move(key);
  return *this;
}

Param Param::from(const ParamDecl& decl) {
  Param p(decl.key, decl.type);
  p.d_ = decl;
  return p;
}

Param ParamGroup::take(const std::string& innerKey, const std::string& outerKey) {
  const ParamDecl* d = inner_->find(innerKey);
  if (!d) throw std::logic_error("ParamGroup: stage '" + inner_->type + "' has no key '" + innerKey + "'");
  keys_.emplace_back(innerKey, outerKey);
  Param p = Param::from(*d).key(outerKey);
  p.unitFrom("");  // unless the field it follows is in the group too
  if (!d->unit_from.empty()) {
    for (const auto& k : keys_)
      if (k.first == d->unit_from) p.unitFrom(k.second);
  }
  return p;
}

nlohmann::json ParamGroup::values(const nlohmann::json& outer) const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& k : keys_) out[k.first] = outer.at(k.second);
  return out;
}

const ParamDecl& StageDecl::at(const std::string& key) const {
  const ParamDecl* p = find(key);
  if (!p) throw std::logic_error("stage '" + type + "' declares no key '" + key + "'");
  return *p;
}

const ParamDecl* StageDecl::findRole(ParamRole role) const {
  for (const auto& p : params)
    if (p.role == role) return &p;
  return nullptr;
}

const ParamDecl* StageDecl::find(const std::string& key) const {
  for (const auto& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

nlohmann::json StageDecl::defaults() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : params) j[p.key] = p.default_value;
  return j;
}

namespace {

// How a message names a parameter: as the recipe's JSON key, or as the flag the user typed.
enum class Naming { RecipeKey, Flag };

std::string nameOf(const std::string& key, Naming naming) { return naming == Naming::Flag ? flagName(key) : key; }

std::string where(const StageDecl& decl, const ParamDecl& p, Naming naming) {
  if (naming == Naming::Flag) return flagName(p.key);
  return "stage '" + decl.type + "': key '" + p.key + "'";
}

bool inRange(const ParamDecl& p, double v) {
  if (!std::isfinite(v)) return false;
  if (p.min_exclusive ? !(v > p.min) : !(v >= p.min)) return false;
  return v <= p.max;
}

nlohmann::json checkValue(const StageDecl& decl, const ParamDecl& p, const nlohmann::json& v, const std::string& source,
                          Naming naming) {
  auto bad = [&](const std::string& why) { throwInput(source, where(decl, p, naming) + " " + why); };
  auto expect = [&](const char* what) { bad("= " + v.dump() + " is not " + std::string(what)); };
  switch (p.type) {
    case ParamType::Real: {
      if (!v.is_number()) expect("a number");
      const double d = v.get<double>();
      if (!inRange(p, d)) bad("= " + formatNumber(d) + " is out of range " + p.describeRange());
      return d;
    }
    case ParamType::Integer: {
      if (!v.is_number()) expect("an integer");
      const double d = v.get<double>();
      if (d != std::floor(d)) expect("an integer");
      if (!inRange(p, d)) bad("= " + formatNumber(d) + " is out of range " + p.describeRange());
      return static_cast<long long>(d);
    }
    case ParamType::Boolean:
      if (!v.is_boolean()) expect("true or false");
      return v;
    case ParamType::Choice: {
      if (!v.is_string()) expect(("a string, " + p.describeRange()).c_str());
      for (const auto& c : p.choices)
        if (c == v.get<std::string>()) return v;
      bad("= " + v.dump() + " is not " + p.describeRange());
      return v;
    }
    case ParamType::Text:
      if (!v.is_string()) expect("a string");
      return v;
    case ParamType::Vector3: {
      if (!v.is_array() || v.size() != 3) expect("an array of 3 numbers");
      for (const auto& c : v) {
        if (!c.is_number()) expect("an array of 3 numbers");
        if (!inRange(p, c.get<double>()))
          bad("component " + formatNumber(c.get<double>()) + " is out of range " + p.describeRange());
      }
      return v;
    }
    case ParamType::Matrix4: {
      if (!v.is_array() || v.size() != 4) expect("a 4x4 row-major nested array");
      for (const auto& row : v) {
        if (!row.is_array() || row.size() != 4) expect("a 4x4 row-major nested array");
        for (const auto& c : row)
          if (!c.is_number() || !std::isfinite(c.get<double>())) expect("a 4x4 array of finite numbers");
      }
      const auto& last = v[3];
      if (last[0].get<double>() != 0 || last[1].get<double>() != 0 || last[2].get<double>() != 0 ||
          last[3].get<double>() != 1)
        bad("has a last row other than [0, 0, 0, 1]");
      return v;
    }
  }
  return v;
}

std::string valueText(const nlohmann::json& v) {
  if (v.is_number()) return formatNumber(v.get<double>());
  if (!v.is_array()) return v.dump();
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + valueText(v[i]);
  return s + "]";
}

void checkConstraint(const StageDecl& decl, const ParamConstraint& c, const nlohmann::json& values,
                     const std::string& source, Naming naming) {
  const nlohmann::json& lo = values.at(c.lesser);
  const nlohmann::json& hi = values.at(c.greater);
  auto fail = [&](const std::string& tail) {
    const std::string stage = naming == Naming::Flag ? "" : "stage '" + decl.type + "': ";
    throwInput(source, stage + nameOf(c.lesser, naming) + " " + valueText(lo) + " is greater than " +
                           nameOf(c.greater, naming) + " " + valueText(hi) + tail);
  };
  if (lo.is_array() && hi.is_array()) {
    static const char* const kAxes[] = {"x", "y", "z", "w"};
    for (std::size_t i = 0; i < lo.size() && i < hi.size() && i < 4; ++i)
      if (lo[i].get<double>() > hi[i].get<double>())
        fail(std::string(" in ") + kAxes[i] + " (" + valueText(lo[i]) + " > " + valueText(hi[i]) + ")");
  } else if (lo.is_number() && hi.is_number() && lo.get<double>() > hi.get<double>()) {
    fail("");
  }
}

nlohmann::json validate(const StageDecl& decl, const nlohmann::json& given, const std::string& source,
                        const std::vector<std::string>& ignore, Naming naming) {
  if (!given.is_object()) throwInput(source, "stage '" + decl.type + "': parameters are not a JSON object");
  for (auto it = given.begin(); it != given.end(); ++it) {
    bool skip = false;
    for (const auto& k : ignore) skip = skip || k == it.key();
    if (skip) continue;
    if (!decl.find(it.key())) {
      if (naming == Naming::Flag) throwInput(source, "unknown option " + flagName(it.key()));
      std::string known;
      for (const auto& p : decl.params) known += (known.empty() ? "" : ", ") + p.key;
      throwInput(source, "stage '" + decl.type + "': unknown key '" + it.key() +
                             "' (known keys: " + (known.empty() ? "none" : known) + ")");
    }
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& p : decl.params) {
    auto it = given.find(p.key);
    const nlohmann::json& value = it == given.end() ? p.default_value : *it;
    if (p.unit_from.empty()) {
      out[p.key] = checkValue(decl, p, value, source, naming);
    } else {  // the range is reported in the unit of the field the stage cuts, checked (and so in `out`) before it
      ParamDecl inField = p;
      inField.unit = p.unitIn(out);
      out[p.key] = checkValue(decl, inField, value, source, naming);
    }
  }
  for (const auto& c : decl.constraints) checkConstraint(decl, c, out, source, naming);
  return out;
}

}  // namespace

nlohmann::json validateParams(const StageDecl& decl, const nlohmann::json& given, const std::string& source,
                              const std::vector<std::string>& ignore) {
  return validate(decl, given, source, ignore, Naming::RecipeKey);
}

std::string flagName(std::string key) {
  for (char& c : key)
    if (c == '_') c = '-';
  return "--" + key;
}

nlohmann::json validateFlags(const StageDecl& decl, const nlohmann::json& given, const std::string& source) {
  return validate(decl, given, source, {}, Naming::Flag);
}

nlohmann::json parseParamText(const ParamDecl& p, const std::string& text, const std::string& source) {
  auto fail = [&](const char* what) { throwInput(source, flagName(p.key) + " '" + text + "' is not " + what); };
  auto number = [&](const std::string& s) {
    double d = 0;  // read as the cloud files read numbers: no hex; an underflow is 0 or the denormal
    if (!parseNumberText(s, d)) fail("a number");
    return d;
  };
  switch (p.type) {
    case ParamType::Real:
      return number(text);
    case ParamType::Integer:
      return number(text);  // validateParams checks it is whole
    case ParamType::Boolean:
      if (text == "true" || text == "1" || text == "yes") return true;
      if (text == "false" || text == "0" || text == "no") return false;
      fail("true or false");
      return false;
    case ParamType::Choice:
    case ParamType::Text:
      return text;
    case ParamType::Vector3:
    case ParamType::Matrix4: {
      std::vector<double> vals;
      std::stringstream ss(text);
      std::string item;
      while (std::getline(ss, item, ',')) {  // "1, 2, 3": spaces around a value are what people type after a comma
        const std::size_t first = item.find_first_not_of(' '), last = item.find_last_not_of(' ');
        vals.push_back(number(first == std::string::npos ? "" : item.substr(first, last - first + 1)));
      }
      if (p.type == ParamType::Vector3) {
        if (vals.size() != 3) fail("three comma-separated numbers");
        return nlohmann::json(vals);
      }
      if (vals.size() != 16) fail("sixteen comma-separated numbers (row-major)");
      nlohmann::json m = nlohmann::json::array();
      for (int r = 0; r < 4; ++r) m.push_back({vals[4 * r], vals[4 * r + 1], vals[4 * r + 2], vals[4 * r + 3]});
      return m;
    }
  }
  return text;
}

}  // namespace wb
