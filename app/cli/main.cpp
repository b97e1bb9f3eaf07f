// weldbench-cli: the headless front end (DESIGN §4). No Qt Widgets, no VTK.
#include <fcntl.h>
#include <unistd.h>

#include <pcl/console/print.h>
#include <algorithm>
#include <cerrno>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <vector>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "app/cli/commands.h"

namespace wb::cli {

const std::vector<Command>& commandTable() {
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
      {"seam", "seam from one frame (image + organised cloud) or a stereo pair: edges, chains, 3-D points, B-spline",
       runSeam, helpSeam},
      {"stereo-calibrate", "a stereo pair's calibration from target image pairs: stereo.yaml with the rectification",
       runStereoCalibrate, helpStereoCalibrate},
      {"saddle", "pipe intersection: both pipes, the kind, the intersection curve, torch path, plan", runSaddle,
       helpSaddle},
      {"vgroove", "V-groove multi-layer, multi-bead plan: sections, Pt1-Pt4, equal-area beads, speeds", runVGroove,
       helpVGroove},
      {"match", "observed seam matched to the CAD seams: model, model_T_observed, the model's path as a plan", runMatch,
       helpMatch},
      {"segment", "weld seam pixels found by the segmentation network: mask, ROI, confidence, skeleton, 3-D points",
       runSegment, helpSegment},
      {"ucs", "cone-block user frame: cone apexes, camera_T_ucs, with taught points base_T_camera", runUcs, helpUcs},
      {"run-job", "a production job on scans: each inspected, its report written, its record in the results database",
       runRunJob, helpRunJob},
      {"watch", "a production job on a folder: each new complete scan inspected, recorded, moved to done/ or failed/",
       runWatch, helpWatch},
      {"spc", "control chart, run rules and capability of one recorded quantity from the results database", runSpc,
       helpSpc},
  };
  return table;
}

}  // namespace wb::cli

namespace {

const std::vector<wb::cli::Command>& commands() { return wb::cli::commandTable(); }

std::string usage() {
  std::string u = "usage: weldbench-cli COMMAND [ARGS] [--json FILE|-]\n\ncommands:\n";
  std::size_t width = 0;
  for (const auto& c : commands()) width = std::max(width, std::string(c.name).size() + 2);
  for (const auto& c : commands()) {
    std::string n = c.name;
    n.resize(width, ' ');  // the summaries in one column, however long a name
    u += "  " + n + c.summary + "\n";
  }
  return u +
         "\nweldbench-cli COMMAND --help lists a command's options with units and ranges.\n"
         "Exit codes: 0 success, 2 bad input (the message names the file and the problem).\n";
}

std::string commandNames() {
  std::string s;
  for (const auto& c : commands()) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

// A closed standard descriptor would be given to the next file opened, and
// the result printed into it. Stdout is held read-only on /dev/null, so that
// printing the result fails (exit 2) as it does on a full disk.
void occupyClosedStandardFds() {
  for (const int fd : {0, 1, 2})
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
      const int got = ::open("/dev/null", fd == 2 ? O_WRONLY : O_RDONLY);
      if (got >= 0 && got != fd) {
        ::dup2(got, fd);
        ::close(got);
      }
    }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wb::cli;
  occupyClosedStandardFds();
  wb::installTempFileCleanup();
  const std::string name = argc < 2 ? "" : argv[1];
  if (name.empty()) {
    std::cerr << "weldbench-cli: missing COMMAND (weldbench-cli --help lists them)\n";
    return kExitBadInput;
  }
  if (name == "--help" || name == "-h" || name == "help") {
    try {
      printStdout(usage());
    } catch (const wb::InputError& e) {
      std::cerr << "weldbench-cli: " << e.what() << "\n";
      return kExitBadInput;
    }
    return kExitOk;
  }
  // Bad input is one line from us: OpenCV's decoders would add their own warnings on stderr, and PCL prints
  // PCL_ERROR lines on success (RANSAC method pcl: "Sample points too similar or collinear!" for every sample
  // that hit a duplicate point). Ceres is silenced where its options are built (calib::silenceSolverLog).
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  for (const auto& c : commands()) {
    if (name != c.name) continue;
    try {
      const Args args = parseArgs(argc, argv);
      if (args.help) {
        printStdout(c.help());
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
  std::cerr << "weldbench-cli: unknown command '" << name << "' (known: " << commandNames() << ")\n";
  return kExitBadInput;
}
