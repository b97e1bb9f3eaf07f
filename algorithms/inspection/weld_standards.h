#pragma once
// Grading a measured fillet weld against limit tables that are data, not
// code: resources/standards/iso5817_fillet.json (ISO 5817 levels B, C, D) and
// resources/standards/aws_d1_1_fillet.json (AWS D1.1 fillet profile and
// undersize), compiled into the library.
//
// A table: {"standard", "title", "levels": [...], "short_imperfection":
// {"max_length_mm", "per_length_mm"} or {"max_fraction"}, "checks": [{"id",
// "name", "quantity", "compare": "le"|"ge", "needs" (an option that must be
// given, e.g. "nominal_throat_mm"), "limits": {level: limit}}]}. A limit is
// {"unlimited": true}, {"not_permitted": true}, {"const", "coef", "basis",
// "max"} (limit = min(const + coef x basis, max)) or {"basis", "steps":
// [{"basis_le"|"basis_lt": x, "limit": y}, ..., {"limit": y}]}, optionally
// with "short": true (values over 0 and within the limit are short
// imperfections, allowed up to the table's short_imperfection length) and
// "basis_fallback" (a slice quantity used when the basis option is 0).
//
// Slice quantities: convexity_mm, face_width_mm, throat_mm, asymmetry_mm,
// toe_angle_min_deg, throat_excess_mm and throat_deficit_mm (throat minus /
// below nominal_throat_mm), leg_undersize_mm (nominal_leg_mm minus the
// smaller leg); bases may also be nominal_throat_mm and nominal_leg_mm.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/inspection/tjoint_inspection.h"

namespace wb {

// The grading options, declared once (type "weld_grading"): level,
// nominal_throat_mm, tolerance_mm, nominal_leg_mm.
const StageDecl& gradingDecl();
// The parameters the inspection page shows with controls of its own.
namespace grading_params {
const ParamDecl& level();
const ParamDecl& nominalThroat();  // 0 = not given
const ParamDecl& nominalLeg();     // 0 = not given
}  // namespace grading_params

struct GradingOptions {
  std::string level = "C";       // the ISO 5817 level required by the drawing
  double nominal_throat_mm = 0;  // 0 = not given
  double nominal_leg_mm = 0;     // 0 = not given
  double tolerance_mm = 0.1;     // sizes (mm) up to this are no imperfection
};
// From parameters validated against gradingDecl().
GradingOptions gradingOptionsFrom(const nlohmann::json& params);

struct LimitTable {
  nlohmann::json data;
  std::string source;
};

// Parses and checks a table; InputError names `source` and the bad entry.
LimitTable parseLimitTable(const std::string& text, const std::string& source);
const LimitTable& iso5817FilletTable();
const LimitTable& awsD11FilletTable();

struct Grade {
  // {"standard", "title", "levels": {level: {"verdict": "pass"|"fail",
  // "reasons": [...], "notes": [...]}}, "checks": [{"id", "name", "quantity",
  // per level {"limit", "failed_slices", "worst", "worst_s_mm", ...}}]} and,
  // when a required level is given and the table has it, "level",
  // "verdict" and "reason" at that level.
  nlohmann::json summary;
  // Per slice (same order as the result's): {level: {"verdict", "reasons", "notes"}}.
  std::vector<nlohmann::json> slices;
};

// Grades every valid slice and the whole weld. `required_level` may be
// empty (no overall verdict) or one of the table's levels.
Grade gradeWeld(const TJointResult& result, const LimitTable& table, const GradingOptions& options,
                const std::string& required_level = "");

// The specification limits a table sets on one measured quantity at one
// level, for process capability (issue 22): throat_mm from the checks on
// throat_deficit_mm / throat_excess_mm about nominal_throat_mm, leg_height_mm
// and leg_width_mm from leg_undersize_mm about nominal_leg_mm, and any
// quantity the table checks directly ("le" an upper limit, "ge" a lower). A
// "not permitted" deficit or excess is the grading's tolerance_mm; a limit
// whose basis is each slice's own measurement (convexity by face width) has
// no one value and is left out with a note, as is a check needing an option
// not given. InputError when the table has no such level.
struct SpecLimits {
  std::optional<double> lower, upper;
  std::vector<std::string> sources;  // e.g. "ISO 5817 5213 (C): nominal 5 - 0.80"
  std::vector<std::string> notes;    // limits left out, and why
};
SpecLimits specLimits(const LimitTable& table, const std::string& quantity, const std::string& level,
                      const GradingOptions& options);

}  // namespace wb
