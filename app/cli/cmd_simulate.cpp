#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/cli/commands.h"

namespace wb::cli {

std::string helpSimulate() {
  std::string h =
      "usage: weldbench-cli simulate SHAPE [options] -o SCAN.pcd --truth TRUTH.json [--json FILE|-]\n\n"
      "Makes a deterministic, realistic scan (one camera, hidden surfaces removed, range noise along the ray,\n"
      "incidence-dependent density, background table, outliers) and its ground truth.\n"
      "JSON keys: shape, output, truth, points, params.\n\n"
      "  --output, -o <file>            the scan, .pcd or .ply (required)\n"
      "  --truth <file>                 the ground-truth JSON (required)\n";
  for (const auto& shape : simulatorShapes()) {
    const StageDecl& d = simulatorDecl(shape);
    h += "\n" + shape + ": " + d.help + "\n" + describeOptions(d);
  }
  return h;
}

int runSimulate(const Args& args) {
  const std::string shape = args.requirePositional(
      0, "SHAPE (" + [] {
        std::string s;
        for (const auto& n : simulatorShapes()) s += (s.empty() ? "" : "|") + n;
        return s;
      }() + ")");
  const StageDecl& decl = simulatorDecl(shape);
  std::vector<std::string> allowed = {"output", "truth"};
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  if (!args.has("output")) throwInput("simulate", "missing -o SCAN.pcd");
  if (!args.has("truth")) throwInput("simulate", "missing --truth TRUTH.json");
  args.checkPositionalCount(1);
  const nlohmann::json params = validateParams(decl, args.declaredValues(decl), "simulate " + shape);
  const std::string out = args.get("output"), truthPath = args.get("truth");
  checkCloudOutputName(out);
  checkOutputs(args, {{out, "-o"}, {truthPath, "--truth"}});
  const SimulatedScan scan = simulate(shape, params);
  AtomicFileSet files;  // the scan, its truth and the JSON, or none of them
  writeCloud(*scan.cloud, out, files);
  files.add(truthPath, scan.truth.dump(2) + "\n");
  nlohmann::json j = {
      {"shape", shape}, {"output", out}, {"truth", truthPath}, {"points", scan.cloud->size()}, {"params", params}};
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
