// weldbench-cli saddle: pipe intersections (DESIGN §4.1, seed 001 §4-5).

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/saddle_planner.h"
#include "app/cli/commands.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {

std::string helpSaddle() {
  return "usage: weldbench-cli saddle SCAN [--seam SEAM.csv] [--method default|paper001] [--plan PLAN.json]\n"
         "                          [--pose \"x,y,z,a,b,c\" --convention C --hand-eye X.json | --ucs U.json]\n"
         "                          [--json FILE|-]\n\n"
         "Pipe intersections (seed 001 §4-5): both pipes fitted in the scan (RANSAC cylinders, then a joint\n"
         "refinement), the kind (orthogonal, oblique, offset, oblique_offset), the general intersection curve,\n"
         "the seam observed in the cloud near it (or --seam, the seam found in the images), torch frames into the\n"
         "corner, and the path: key frames on a closed cubic B-spline with interpolated poses (B-spline positions,\n"
         "Squad orientations). Scan frame, mm.\n"
         "JSON keys: pipes (two, main then branch: point, axis, radius_mm, role, inliers, rms_mm), kind,\n"
         "axis_angle_deg, offset_mm, curve_length_mm, seam_rms_mm (observed seam to the model curve),\n"
         "seen_fraction, poses, key_frames, max_step_deg (largest torch-axis change between neighbouring poses),\n"
         "position_rms_mm, attitude_rms_rad, attitude_max_rad (seed 001 Eqs. 15-16 against the model), method,\n"
         "warnings, timing_ms, and with --plan: plan, plan_frame.\n\noptions:\n"
         "  --seam <file>                  the seam from the images (seam -o: CSV x,y,z in mm, the scan's frame)\n" +
         planFrameHelp("the torch path as a plan (DESIGN §4): one arc weld round the saddle") + readOptionsHelp() +
         describeOptions(saddlePlannerDecl());
}

int runSaddle(const Args& args) {
  const StageDecl& decl = saddlePlannerDecl();
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), kPlanFrameKeys.begin(), kPlanFrameKeys.end());
  allowed.push_back("seam");
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  // Everything the user gave is checked before the scan is read.
  const nlohmann::json params = args.validatedValues(decl, "saddle");
  const PlanFrame frame = planFrameFrom(args, "saddle");
  if (args.has("seam") && args.get("seam").empty()) throwInput("saddle", "--seam needs a file name");
  planOutputFrom(args);
  const std::vector<Eigen::Vector3d> seam =
      args.has("seam") ? calib::readPointsCsv(args.get("seam")) : std::vector<Eigen::Vector3d>{};

  const auto cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  Progress progress;
  const SaddleResult r = planSaddle(*cloud, params, seam, path, progress);
  nlohmann::json j = saddleResultToJson(r);
  j["file"] = path;
  j.update(unitJson(args));
  if (!seam.empty()) j["seam"] = args.get("seam");
  AtomicFileSet files;  // no result, no plan
  addPlanOutput(args, j, files, [&] { return saddlePlan(r, params, frame); });
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
