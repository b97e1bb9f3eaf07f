// weldbench-cli: the headless front end (DESIGN §4). No Qt Widgets, no VTK.
#include <iostream>
#include <vector>

#include "algorithms/core/error.h"
#include "app/cli/commands.h"

namespace {

const std::vector<wb::cli::Command>& commands() {
  using namespace wb::cli;
  static const std::vector<Command> table = {
      {"info", "counts, bounds, fields, mean spacing, NaNs dropped, unit guess", runInfo, helpInfo},
      {"filter", "run a recipe on a scan and write the resulting cloud", runFilter, helpFilter},
      {"simulate", "make a realistic scan with ground truth", runSimulate, helpSimulate},
      {"export", "write a plan as a robot program (RAPID, KRL, JBI, Fanuc LS, URScript, CSV/JSON)", runExport,
       helpExport},
      {"handeye", "hand-eye calibration (eye-in-hand, eye-to-hand) from pose files or images", runHandeye, helpHandeye},
      {"tjoint", "T-joint fillet weld: angle, legs, throat, convexity along the weld, ISO 5817 grading, report",
       runTJoint, helpTJoint},
      {"transform", "camera points to robot base through a shooting pose and a hand-eye result", runTransform,
       helpTransform},
      {"mesh", "steel-mesh crossings: bars, gaps, spot/arc, welding points, plan", runMesh, helpMesh},
      {"seam", "seam from one frame (image + organised cloud): edges, chains, 3-D points, B-spline", runSeam, helpSeam},
      {"ucs", "cone-block user frame: cone apexes, camera_T_ucs, with taught points base_T_camera", runUcs, helpUcs},
  };
  return table;
}

void printUsage(std::ostream& o) {
  o << "usage: weldbench-cli COMMAND [ARGS] [--json FILE|-]\n\ncommands:\n";
  for (const auto& c : commands()) {
    std::string n = c.name;
    n.resize(12, ' ');
    o << "  " << n << c.summary << "\n";
  }
  o << "\nweldbench-cli COMMAND --help lists a command's options with units and ranges.\n"
       "Exit codes: 0 success, 2 bad input (the message names the file and the problem).\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wb::cli;
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    printUsage(std::cout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  const std::string name = argv[1];
  for (const auto& c : commands()) {
    if (name != c.name) continue;
    try {
      const Args args = parseArgs(argc, argv);
      if (args.help) {
        std::cout << c.help();
        return kExitOk;
      }
      return c.run(args);
    } catch (const wb::InputError& e) {
      std::cerr << "weldbench-cli " << name << ": " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "weldbench-cli " << name << ": internal error: " << e.what() << "\n";
      return kExitInternal;
    }
  }
  std::cerr << "weldbench-cli: unknown command '" << name << "'\n";
  printUsage(std::cerr);
  return kExitBadInput;
}
