#include <chrono>
#include <cstdio>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/mesh_planner.h"
#include "algorithms/planning/plan.h"
#include "app/cli/commands.h"

namespace wb::cli {
std::string helpMesh() {
  return "usage: weldbench-cli mesh SCAN [--upper-diameter-mm D] [--lower-diameter-mm D] [--method default|paper]\n"
         "                          [--plan FILE] [--pose \"x,y,z,a,b,c\" --convention C --hand-eye X.json | --ucs "
         "U.json]\n"
         "                          [--json FILE|-]\n\n"
         "Steel-mesh welding points (seed 000): the bars of both layers, every crossing, its gap, spot (gap under\n"
         "spot_max_gap_mm) or arc welding, and the points P (the gap's centre), E1, F1, G1, H1, in the scan's frame.\n"
         "The default method fits each bar as a cylinder (diameter given or fitted) and takes\n"
         "gap = axis distance - r_upper - r_lower; --method paper runs seed 000's chain for comparison.\n"
         "JSON keys: bars (id, layer, point, direction, diameter_mm, fitted_diameter_mm, length_mm, points, rms_mm),\n"
         "crossings (upper, lower, gap_mm, process, M, N, P, E1, F1, G1, H1, passes, path), up, background_plane,\n"
         "method, warnings, diagnostics, total_ms, and with --plan: plan, plan_frame, welds.\n\noptions:\n" +
         planFrameHelp(
             "the welds as a plan (DESIGN §4): one weld per crossing,\n"
             "                                 spot at E1, arc H1 -> E1 -> G1 (and back)") +
         readOptionsHelp() + describeOptions(meshPlannerDecl());
}

int runMesh(const Args& args) {
  const StageDecl& decl = meshPlannerDecl();
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), kPlanFrameKeys.begin(), kPlanFrameKeys.end());
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  // Everything the user gave is checked before the scan is read.
  const nlohmann::json params = args.validatedValues(decl, "mesh");
  const PlanFrame frame = planFrameFrom(args, "mesh");
  planOutputFrom(args);

  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  const MeshResult r = planMesh(*cloud, params);
  nlohmann::json j = meshResultToJson(r);
  j["file"] = path;
  j.update(unitJson(args));
  AtomicFileSet files;  // no result, no plan: never one output without the other
  if (const auto plan = addPlanOutput(args, j, files, [&] { return meshPlan(r, params, frame); }))
    j["welds"] = plan->welds.size();
  j["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
