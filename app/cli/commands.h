#pragma once
#include <functional>
#include <optional>
#include <string>

#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/plan.h"
#include "app/cli/cli_common.h"

namespace wb::cli {

// One entry per weldbench-cli command. `help` returns the full help text
// (usage, then every option with type, unit, range and default).
struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args&);
  std::string (*help)();
};

// Every command, in the order `weldbench-cli --help` lists them.
const std::vector<Command>& commandTable();

int runInfo(const Args&);
std::string helpInfo();
int runFilter(const Args&);
std::string helpFilter();
int runSimulate(const Args&);
std::string helpSimulate();
int runExport(const Args&);
std::string helpExport();
int runTJoint(const Args&);
std::string helpTJoint();
int runHandeye(const Args&);
std::string helpHandeye();
int runTransform(const Args&);
std::string helpTransform();
int runMesh(const Args&);
std::string helpMesh();
int runUcs(const Args&);
std::string helpUcs();
int runSeam(const Args&);
std::string helpSeam();
int runStereoCalibrate(const Args&);
std::string helpStereoCalibrate();
int runSaddle(const Args&);
std::string helpSaddle();
int runVGroove(const Args&);
std::string helpVGroove();
int runMatch(const Args&);
std::string helpMatch();
int runSegment(const Args&);
std::string helpSegment();
int runRunJob(const Args&);
std::string helpRunJob();
int runWatch(const Args&);
std::string helpWatch();
int runSpc(const Args&);
std::string helpSpc();

// Options shared by every command that reads a cloud.
std::string readOptionsHelp();
extern const std::vector<std::string> kReadOptionKeys;
CloudReadOptions readOptionsFrom(const Args& args);
// The cloud's length unit (--unit m|cm|mm|in, default mm) as millimetres per unit; InputError for another.
double unitScaleFrom(const Args& args);
// The scan at `path` read with the read options, its points scaled to mm by --unit.
std::shared_ptr<Cloud> readScan(const Args& args, const std::string& path);
// What --unit said, for the command's JSON: {"unit": "m", "unit_scale": 1000} (mm and 1 without it).
nlohmann::json unitJson(const Args& args);

// Options shared by every planning command: --plan, and --hand-eye with
// --pose, or --ucs, which place the plan in the robot's frames. `plan_text`
// says what the plan holds ("the welds as a plan (DESIGN §4)").
extern const std::vector<std::string> kPlanFrameKeys;
std::string planFrameHelp(const std::string& plan_text);
// The plan's frame (the camera without a calibration), every combination
// checked before any file is read. InputError naming `command`.
PlanFrame planFrameFrom(const Args& args, const std::string& command);
// --plan's path ("" without it), checked with --json before any work.
std::string planOutputFrom(const Args& args);
// With --plan: the plan `make` returns, staged in `files` beside the JSON
// (written together or not at all), and `plan`, `plan_frame` in j.
std::optional<Plan> addPlanOutput(const Args& args, nlohmann::json& j, AtomicFileSet& files,
                                  const std::function<Plan()>& make);

}  // namespace wb::cli
