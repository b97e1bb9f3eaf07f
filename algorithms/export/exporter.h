#pragma once
// Robot program export (issue 8): one exporter per vendor behind a small
// interface. Every exporter writes every pose of every weld in the vendor's
// own units and rotation convention (DESIGN §3), with a joint move to an
// approach point above the first pose and a linear retreat above the last
// (both offset along the tool's -Z by `approach_mm`), arc on/off around arc
// welds and an arc spot (arc on, dwell, arc off) at spot welds.
//
// Each vendor's rules live in its own .cpp: rapid_exporter.cpp,
// krl_exporter.cpp, jbi_exporter.cpp, fanuc_exporter.cpp,
// urscript_exporter.cpp, table_exporter.cpp (csv and json).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/planning/plan.h"

namespace wb {

// The export settings, declared once in exportOptionsDecl() (the CLI's flags
// and help, the GUI's panel).
struct ExportOptions {
  std::string name;                 // program name wanted; each exporter sanitises it to its controller's rules
  double approach_mm = 50;          // approach/retreat distance along the tool's -Z
  double travel_speed_mm_s = 100;   // linear approach and retreat moves
  double joint_speed_percent = 20;  // joint moves to the approach points
  double spot_time_s = 0.5;         // arc-on dwell of a spot weld
  double weld_blend_mm = 1;         // corner blending between the inner poses of an arc weld; 0 = exact stops
  int tool_number = 1;              // Fanuc UT / Yaskawa TOOL: the controller's tool that holds the plan's tool
  int user_frame = 0;               // Fanuc UF / Yaskawa USER: 0 = write poses in the robot base frame
  int weld_schedule = 1;            // Fanuc Arc Start[n], Yaskawa ASF#/AEF#(n), ABB arcdata sched
  int arc_output = 1;               // KUKA $OUT[n] / UR standard digital output n switching the arc
  int kuka_status = 2;              // KUKA S for the PTP approach points (LIN ignores S and T)
  int kuka_turn = 2;                // KUKA T for the PTP approach points
  std::string fanuc_config = "N U T, 0, 0, 0";
  std::string yaskawa_rconf = "0,0,0,0,0,0,0,0";
  double tool_mass_kg = 1;  // ABB tooldata load (must be > 0 on the controller)
  std::string date;         // "YYYY-MM-DD HH:MM" for JBI ///DATE and Fanuc CREATE; "" = now
};

const StageDecl& exportOptionsDecl();
// From a JSON object validated against exportOptionsDecl() (every key present).
ExportOptions exportOptionsFromJson(const nlohmann::json& params);

struct ProgramFile {
  std::string extension;  // ".mod", ".src", ".dat", ...
  std::string text;
};

struct ExportedProgram {
  std::string name;                   // the program name as written in the file
  std::vector<ProgramFile> files;     // the first is the main file
  std::vector<std::string> warnings;  // anything rounded, renamed or assumed
  std::size_t moves = 0;              // motion instructions written
};

class Exporter {
 public:
  virtual ~Exporter() = default;
  virtual const char* format() const = 0;  // "rapid", "krl", ...
  virtual const char* label() const = 0;   // "ABB RAPID module (.mod)"
  // Extensions of the files written, main first (lower case).
  virtual std::vector<std::string> extensions() const = 0;
  // The controller's name for `wanted`: allowed characters, length, first character.
  virtual std::string programName(const std::string& wanted) const = 0;
  // True when the controller requires the file name to be the program name (KRL).
  virtual bool fileNameIsProgramName() const { return false; }
  // Throws InputError (naming plan.source and the weld or option) for
  // anything the controller cannot take: speeds, counts, numbers out of range.
  // A plan in the camera frame (isCameraFrame) is written all the same, but
  // with cameraFrameWarning() first in `warnings` and in the header comment of
  // the program: whoever loads it on a controller sees it.
  ExportedProgram write(const Plan& plan, const ExportOptions& options) const;

 protected:
  // The program itself. `notes` (warnings about the whole plan, from write())
  // go into the main file's header comment, through exporting::headerNotes.
  virtual ExportedProgram writeProgram(const Plan& plan, const ExportOptions& options,
                                       const std::vector<std::string>& notes) const = 0;
};

// "the plan is in the camera frame ...": the warning of every export of a
// plan in the camera frame (stderr and the JSON on the CLI, the dialog's list).
std::string cameraFrameWarning();

const std::vector<const Exporter*>& exporters();
// Throws InputError "<source>: unknown export format 'x' (known: rapid, krl, ...)".
const Exporter& findExporter(const std::string& format, const std::string& source);
std::string knownExportFormats();  // "rapid, krl, jbi, fanuc, urscript, csv, json"

}  // namespace wb
