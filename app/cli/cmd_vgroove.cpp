// weldbench-cli vgroove: V-groove multi-layer, multi-bead planning (DESIGN
// §4.1, seed 003 §2.2).

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/vgroove_planner.h"
#include "app/cli/commands.h"

namespace wb::cli {

std::string helpVGroove() {
  return "usage: weldbench-cli vgroove SCAN [--bead-area-mm2 A] [--layers N] [--beads-per-layer 1,2,3]\n"
         "                           [--preset paper003] [--method default|paper003] [--plan PLAN.json]\n"
         "                           [--pose \"x,y,z,a,b,c\" --convention C --hand-eye X.json | --ucs U.json]\n"
         "                           [--json FILE|-]\n\n"
         "V-groove multi-layer, multi-bead planning (seed 003 §2.2): the plates' top surface, the groove's\n"
         "centreline, cutting planes every --section-spacing-mm of arc length, per section the four lines (plate\n"
         "tops, bevels) and the feature points Pt1 (left top edge), Pt2, Pt3 (the bevels' lower ends) and Pt4\n"
         "(right top edge), checked against the rules (opening angle, depth, width) and smoothed along the seam;\n"
         "the equal-area bead layout (layers root first, beads left to right, each bead the same share of the\n"
         "section), each bead's torch point and axis, and the travel speed per section where a bead's area\n"
         "departs from the standard one (v = v_standard S_standard / S_actual). Scan frame, mm.\n"
         "--preset paper003 takes seed 003's values (13.0 mm2 beads at 6.0 mm/s, 1,2,3 beads, alpha 10 deg,\n"
         "45 +- 5 deg, 8-12 mm, its method); the options given beside it win.\n"
         "JSON keys: sections (each s_mm, Pt1..Pt4, area_mm2, groove_angle_deg, depth_mm, centre, direction,\n"
         "top_width_mm, root_gap_mm, bead_area_mm2, speed_mm_s, points, status measured|filled, reason), layers\n"
         "(each layer, beads: each bead, poses, speed_mm_s {min, max}), beads, beads_per_layer, poses,\n"
         "rejected_sections, length_mm, groove_points, smoothing_window, top_plane, method, warnings, timing_ms,\n"
         "and with --plan: plan, plan_frame.\n\noptions:\n"
         "  --preset <name>                paper003: seed 003's values\n" +
         planFrameHelp("the beads as a plan (DESIGN §4): one arc weld a bead in welding order, per-pose speeds \"v\"") +
         readOptionsHelp() + describeOptions(vgroovePlannerDecl());
}

int runVGroove(const Args& args) {
  const StageDecl& decl = vgroovePlannerDecl();
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), kPlanFrameKeys.begin(), kPlanFrameKeys.end());
  allowed.push_back("preset");
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  // Everything the user gave is checked before the scan is read.
  nlohmann::json params = args.validatedValues(decl, "vgroove");
  if (args.has("preset")) {
    if (args.get("preset") != "paper003")
      throwInput("vgroove", "--preset " + args.get("preset") + ": unknown preset (paper003)");
    const nlohmann::json preset = vgroovePaperPreset();  // items() must not outlive it
    for (const auto& [k, v] : preset.items())
      if (!args.has(k)) params[k] = v;
    params = validateParams(decl, params, "vgroove");
  }
  const PlanFrame frame = planFrameFrom(args, "vgroove");
  planOutputFrom(args);

  const auto cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  Progress progress;
  const VGrooveResult r = planVGroove(*cloud, params, path, progress);
  nlohmann::json j = vgrooveResultToJson(r);
  j["file"] = path;
  j.update(unitJson(args));
  if (args.has("preset")) j["preset"] = args.get("preset");
  AtomicFileSet files;  // no result, no plan
  addPlanOutput(args, j, files, [&] { return vgroovePlan(r, params, frame); });
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
