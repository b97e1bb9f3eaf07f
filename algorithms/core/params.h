#pragma once
// One declaration per parameter (DESIGN §2). A stage declares each of its
// parameters once; the GUI builds its panel, the CLI its flags and help, the
// recipe its JSON keys and the validator its checks from that declaration.
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

// Marks a string for Qt's lupdate without making this library depend on Qt.
// The GUI translates it with QCoreApplication::translate(scope, text).
#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(scope, text) text
#endif
// All parameter and stage labels and help texts use this scope.
#define WB_PARAM_SCOPE "wb::Params"

namespace wb {

enum class ParamType {
  Real,     // double
  Integer,  // whole number
  Boolean,  // true/false
  Choice,   // one of `choices`
  Text,     // free string (e.g. a field name checked against the cloud at run time)
  Vector3,  // [x, y, z]; the range applies to each component
  Matrix4,  // 4x4 row-major nested array (a rigid transform)
};

const char* paramTypeName(ParamType t);

// What a parameter is to the GUI, so that a view binds to the meaning instead
// of spelling a stage's key (a histogram edits whichever parameter is the
// range's minimum; the crop box handles edit the box's corners).
enum class ParamRole {
  None,
  RangeField,       // the field a range cuts (pass-through's field)
  RangeMin,         // lower end of that range
  RangeMax,         // upper end of that range
  InlierThreshold,  // a model fit's inlier distance (the distance histogram's threshold)
  BoxMin,           // a box's minimum corner (Vector3)
  BoxMax,           // a box's maximum corner (Vector3)
  BoxPose,          // the box's pose (Matrix4)
};

// Whether a range's lower end belongs to it.
enum class Bound { Inclusive, Exclusive };

struct ParamDecl {
  std::string key;         // recipe key and CLI flag (--key), snake_case
  const char* label = "";  // short label, QT_TRANSLATE_NOOP(WB_PARAM_SCOPE, ...)
  std::string unit;        // "mm", "deg", "" (DESIGN §3: mm and degrees)
  ParamType type = ParamType::Real;
  double min = -std::numeric_limits<double>::infinity();  // inclusive unless min_exclusive
  double max = std::numeric_limits<double>::infinity();   // inclusive
  bool min_exclusive = false;                             // e.g. a leaf size must be > 0
  double step = 0;                                        // GUI step; 0 = let the GUI choose
  // When log_hi > log_lo > 0 (logScale): the GUI's slider spans [log_lo, log_hi]
  // in equal ratios and its spin box steps relative to the value; `step` is unused.
  double log_lo = 0, log_hi = 0;
  nlohmann::json default_value;            // always valid against this declaration
  const char* help = "";                   // one sentence, QT_TRANSLATE_NOOP(WB_PARAM_SCOPE, ...)
  std::vector<std::string> choices;        // for Choice
  std::vector<const char*> choice_labels;  // per choice, for the GUI (QT_TRANSLATE_NOOP); may be empty
  std::vector<const char*> choice_help;    // per choice, one sentence; may be empty
  ParamRole role = ParamRole::None;
  // When set, the unit is that of the point field named by this other
  // parameter's value (pass-through on intensity is not in mm): see unitIn().
  std::string unit_from;

  // "(0, 100] mm", "one of inliers, outliers", ... for messages and --help.
  std::string describeRange() const;
  bool isLogScale() const { return log_lo > 0 && log_hi > log_lo; }
  // The unit given the stage's other values: `unit`, or the unit of the
  // field that `unit_from` names ("mm" for x, y, z; "" for intensity, ...).
  std::string unitIn(const nlohmann::json& params) const;
};

// The unit of a point field: "mm" for x, y, z and distance, "" for the others
// (intensity, colours, normals, curvature are unitless).
std::string fieldUnit(const std::string& field);

// Named builder of a ParamDecl, so that a declaration reads as what it says:
//   Param::real("distance_mm").unit("mm").range(0, 1000, Bound::Exclusive)
//       .step(0.1).byDefault(1.0).label(...).help(...)
// It converts to ParamDecl where one is expected.
class Param {
 public:
  static Param real(std::string key);
  static Param integer(std::string key);
  static Param boolean(std::string key);
  static Param choice(std::string key, std::vector<std::string> choices);
  static Param text(std::string key);
  static Param vector3(std::string key);
  static Param matrix4(std::string key);
  // A copy of an existing declaration to refine (see ParamGroup).
  static Param from(const ParamDecl& decl);

  Param& label(const char* text);
  Param& help(const char* text);
  Param& unit(std::string unit);
  // [lo, hi], or (lo, hi] with Bound::Exclusive.
  Param& range(double lo, double hi, Bound lower = Bound::Inclusive);
  Param& step(double step);
  // For a positive value whose useful settings span decades (an inlier
  // threshold from 0.01 to 100 mm): the GUI's slider runs over [lo, hi] on a
  // logarithmic scale and its spin box steps by a 1-2-5 step of about a tenth
  // of the value, with decimals for lo. The declared range still bounds the
  // value. Throws std::logic_error unless 0 < lo < hi.
  Param& logScale(double lo, double hi);
  Param& byDefault(nlohmann::json value);
  Param& role(ParamRole role);
  Param& unitFrom(std::string fieldKey);
  // A label and a sentence for each choice, in the order of the choices.
  Param& choiceLabels(std::vector<const char*> labels);
  Param& choiceHelp(std::vector<const char*> help);
  // The same declaration under another key (a prefixed copy in a group).
  Param& key(std::string key);

  const ParamDecl& decl() const { return d_; }
  operator ParamDecl() const { return d_; }  // NOLINT(google-explicit-constructor): reads as a declaration

 private:
  explicit Param(std::string key, ParamType type);
  ParamDecl d_;
};

// A relation between two of a stage's parameters that validation checks
// after each value passed its own range (Ceres' OPTION_LE_OPTION is the
// model): `lesser` <= `greater`, component by component for vectors.
struct ParamConstraint {
  std::string lesser, greater;
};

struct StageDecl {
  std::string type;        // recipe "type", e.g. "voxel_grid"
  const char* label = "";  // QT_TRANSLATE_NOOP(WB_PARAM_SCOPE, ...)
  const char* help = "";   // QT_TRANSLATE_NOOP(WB_PARAM_SCOPE, ...)
  std::vector<ParamDecl> params;
  std::vector<ParamConstraint> constraints;

  const ParamDecl* find(const std::string& key) const;
  // The declaration of `key`; throws std::logic_error when there is none
  // (a programming error: the caller names one of its own keys).
  const ParamDecl& at(const std::string& key) const;
  // The parameter with this role, or nullptr.
  const ParamDecl* findRole(ParamRole role) const;
  // Every parameter at its default, as a JSON object.
  nlohmann::json defaults() const;
};

// Checks `given` (a JSON object of key -> value, other keys such as "type"
// listed in `ignore`) against the declaration: unknown keys, wrong types and
// out-of-range values throw InputError naming `source`, the stage, the key,
// the value and the expected range. Missing keys get their defaults.
// Returns the complete, normalised parameter object.
nlohmann::json validateParams(const StageDecl& decl, const nlohmann::json& given, const std::string& source,
                              const std::vector<std::string>& ignore = {"type"});

// Another stage's parameters offered inside this declaration under other
// keys (seed 000's pass-through and plane inside the mesh planner, as
// paper_pass_min, ...): each member keeps the inner declaration's type, unit
// and range, and values() hands the inner stage its own keys back.
class ParamGroup {
 public:
  explicit ParamGroup(const StageDecl& inner) : inner_(&inner) {}
  // The inner parameter `innerKey` as `outerKey`, to refine with a label,
  // default and help of its own. Throws std::logic_error for an unknown key.
  Param take(const std::string& innerKey, const std::string& outerKey);
  // {innerKey: outer[outerKey]} for every member.
  nlohmann::json values(const nlohmann::json& outer) const;
  const StageDecl& inner() const { return *inner_; }

 private:
  const StageDecl* inner_;
  std::vector<std::pair<std::string, std::string>> keys_;  // inner, outer
};

// Typed access to validated parameters: each parameter is declared together
// with the options member it fills, so that run() reads a struct instead of
// indexing string keys, and the member's default initialiser is the one
// default (no byDefault() needed).
template <class Options>
class OptionsDecl {
 public:
  template <class Member>
  OptionsDecl& bind(Member Options::*member, Param param) {
    ParamDecl d = param;
    if (d.default_value.is_null()) d.default_value = toJson(Options{}.*member);
    const std::string key = d.key;
    params_.push_back(std::move(d));
    setters_.push_back([member, key](Options& o, const nlohmann::json& j) { o.*member = j.at(key).get<Member>(); });
    return *this;
  }
  const std::vector<ParamDecl>& params() const { return params_; }
  // `validated` has passed validateParams against a declaration holding params().
  Options read(const nlohmann::json& validated, Options start = Options{}) const {
    for (const auto& set : setters_) set(start, validated);
    return start;
  }

 private:
  template <class Member>
  static nlohmann::json toJson(const Member& v) {
    return nlohmann::json(v);
  }
  std::vector<ParamDecl> params_;
  std::vector<std::function<void(Options&, const nlohmann::json&)>> setters_;
};

// Parses a command-line value (text) into JSON of the declared type, e.g.
// "1.5" -> 1.5, "true" -> true, "1,2,3" -> [1,2,3]. Throws InputError.
nlohmann::json parseParamText(const ParamDecl& decl, const std::string& text, const std::string& source);

}  // namespace wb
