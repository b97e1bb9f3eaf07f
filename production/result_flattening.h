#pragma once
// A command's JSON result as the database's rows (production/README.md,
// "Measurements"): every number outside a slice array as a Measurement with
// its path, every number inside one ("slices", "sections") as a SliceSeries
// along the slices, every object with a "verdict" string as a Verdict.
#include <nlohmann/json.hpp>

#include "production/results_store.h"

namespace wb::production {

// Fills r.measurements, r.slices, r.verdicts and r.verdict ("fail" when any
// grading failed, else "pass" when one passed, else "measured").
void addCommandResult(InspectionRecord& r, const nlohmann::json& result);

// The overall verdict of a set of gradings (as addCommandResult sets it).
std::string overallVerdict(const std::vector<Verdict>& verdicts);

}  // namespace wb::production
