// The export options (declared once) and the table of exporters.
#include <algorithm>

#include "algorithms/core/error.h"
#include "algorithms/export/export_common.h"
#include "algorithms/export/exporter.h"

namespace wb {

// Defined in each vendor's .cpp.
const Exporter& rapidExporter();
const Exporter& krlExporter();
const Exporter& jbiExporter();
const Exporter& fanucExporter();
const Exporter& urscriptExporter();
const Exporter& csvExporter();
const Exporter& jsonExporter();

const StageDecl& exportOptionsDecl() {
  static const StageDecl d{
      "export",
      QT_TRANSLATE_NOOP("wb::Params", "Robot program export"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Writes a plan as a robot program with approach and retreat moves, arc on/off "
                        "around arc welds and an arc spot at spot welds."),
      {
          Param::text("name")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Program name"))
              .byDefault("")
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Program name; empty = the output file name. Sanitised to the "
                                      "controller's rules (characters, length).")),
          Param::real("approach_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Approach distance"))
              .unit("mm")
              .range(0, 1000, Bound::Exclusive)
              .step(1)
              .byDefault(50)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Approach and retreat points lie this far from the first and last pose "
                                      "of each weld, along the tool's -Z.")),
          Param::real("travel_speed_mm_s")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Travel speed"))
              .unit("mm/s")
              .range(0, 2000, Bound::Exclusive)
              .step(10)
              .byDefault(100)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Speed of the linear approach and retreat moves.")),
          Param::real("joint_speed_percent")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Joint speed"))
              .unit("%")
              .range(0, 100, Bound::Exclusive)
              .step(1)
              .byDefault(20)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Speed of the joint moves to the approach points, in percent.")),
          Param::real("spot_time_s")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Spot time"))
              .unit("s")
              .range(0, 10, Bound::Exclusive)
              .step(0.1)
              .byDefault(0.5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Arc-on dwell of a spot weld.")),
          Param::real("weld_blend_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Weld blending"))
              .unit("mm")
              .range(0, 10)
              .step(0.1)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Corner blending between the inner poses of an arc weld (ABB zone, KUKA "
                                      "C_DIS, UR blend radius; Fanuc CNT100, Yaskawa PL=1); 0 = stop at "
                                      "every pose.")),
          Param::integer("tool_number")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Tool number"))
              .range(0, 63)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Fanuc UT / Yaskawa TOOL number that holds the plan's tool on the "
                                      "controller.")),
          Param::integer("user_frame")
              .label(QT_TRANSLATE_NOOP("wb::Params", "User frame"))
              .range(0, 63)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Fanuc UF / Yaskawa USER number that holds the plan's frame; 0 = write "
                                      "the poses in the robot base frame.")),
          Param::integer("weld_schedule")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Weld schedule"))
              .range(1, 99)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Fanuc Arc Start[n], Yaskawa ASF#/AEF#(n), ABB arcdata schedule.")),
          Param::integer("arc_output")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Arc output"))
              .range(0, 4096)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Digital output that switches the arc in the KUKA ($OUT[n]) and UR "
                                      "(standard digital out n) programs.")),
          Param::integer("kuka_status")
              .label(QT_TRANSLATE_NOOP("wb::Params", "KUKA S"))
              .range(0, 7)
              .byDefault(2)
              .help(QT_TRANSLATE_NOOP("wb::Params", "KUKA Status of the PTP approach points (LIN ignores S and T).")),
          Param::integer("kuka_turn")
              .label(QT_TRANSLATE_NOOP("wb::Params", "KUKA T"))
              .range(0, 63)
              .byDefault(2)
              .help(QT_TRANSLATE_NOOP("wb::Params", "KUKA Turn of the PTP approach points.")),
          Param::text("fanuc_config")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Fanuc CONFIG"))
              .byDefault("N U T, 0, 0, 0")
              .help(QT_TRANSLATE_NOOP("wb::Params", "Fanuc configuration string of every position.")),
          Param::text("yaskawa_rconf")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Yaskawa RCONF"))
              .byDefault("0,0,0,0,0,0,0,0")
              .help(QT_TRANSLATE_NOOP("wb::Params", "Yaskawa ///RCONF values (0/1, comma separated).")),
          Param::real("tool_mass_kg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Tool mass"))
              .unit("kg")
              .range(0, 100, Bound::Exclusive)
              .step(0.1)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Torch mass in the ABB tooldata (centre of gravity half way to the "
                                      "TCP).")),
          Param::text("date")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Date"))
              .byDefault("")
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Date written into JBI and Fanuc headers, YYYY-MM-DD HH:MM; empty = "
                                      "now.")),
      }};
  return d;
}

ExportOptions exportOptionsFromJson(const nlohmann::json& p) {
  ExportOptions o;
  o.name = p.at("name").get<std::string>();
  o.approach_mm = p.at("approach_mm").get<double>();
  o.travel_speed_mm_s = p.at("travel_speed_mm_s").get<double>();
  o.joint_speed_percent = p.at("joint_speed_percent").get<double>();
  o.spot_time_s = p.at("spot_time_s").get<double>();
  o.weld_blend_mm = p.at("weld_blend_mm").get<double>();
  o.tool_number = p.at("tool_number").get<int>();
  o.user_frame = p.at("user_frame").get<int>();
  o.weld_schedule = p.at("weld_schedule").get<int>();
  o.arc_output = p.at("arc_output").get<int>();
  o.kuka_status = p.at("kuka_status").get<int>();
  o.kuka_turn = p.at("kuka_turn").get<int>();
  o.fanuc_config = p.at("fanuc_config").get<std::string>();
  o.yaskawa_rconf = p.at("yaskawa_rconf").get<std::string>();
  o.tool_mass_kg = p.at("tool_mass_kg").get<double>();
  o.date = p.at("date").get<std::string>();
  return o;
}

std::string cameraFrameWarning() {
  // No quotes or semicolons: it goes into every controller's comments as it is.
  return "the plan is in the camera frame, not in the robot base or a user frame: its poses would send the robot "
         "to the wrong place. Plan with a hand-eye result and the shooting pose, or with a UCS result";
}

ExportedProgram Exporter::write(const Plan& plan, const ExportOptions& options) const {
  std::vector<std::string> notes;
  if (isCameraFrame(plan)) notes.push_back(cameraFrameWarning());
  ExportedProgram p = writeProgram(plan, options, notes);
  p.warnings.insert(p.warnings.begin(), notes.begin(), notes.end());
  for (auto& w : exporting::unusedPoseSpeedWarnings(plan)) p.warnings.push_back(std::move(w));
  return p;
}

const std::vector<const Exporter*>& exporters() {
  static const std::vector<const Exporter*> all = {&rapidExporter(), &krlExporter(),      &jbiExporter(),
                                                   &fanucExporter(), &urscriptExporter(), &csvExporter(),
                                                   &jsonExporter()};
  return all;
}

std::string knownExportFormats() {
  std::string s;
  for (const Exporter* e : exporters()) s += (s.empty() ? "" : ", ") + std::string(e->format());
  return s;
}

const Exporter& findExporter(const std::string& format, const std::string& source) {
  for (const Exporter* e : exporters())
    if (format == e->format()) return *e;
  throwInput(source, "unknown export format '" + format + "' (known: " + knownExportFormats() + ")");
}

}  // namespace wb
