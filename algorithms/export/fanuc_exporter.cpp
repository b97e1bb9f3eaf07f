// Fanuc TP program in ASCII form (.ls), from Fanuc's TP and ArcTool rules:
// - /PROG name (at most 8 characters here, A-Z 0-9 _, starting with a
//   letter: the oldest controllers' limit, accepted by all), /ATTR with
//   LINE_COUNT = the number of /MN lines, /MN, /POS, /END;
// - /MN lines "n:J P[i] pct% FINE ;", "n:L P[i] v mm/sec FINE|CNT100 ;" with
//   whole numbers (mm/sec 1..2000, or cm/min when the speed is not a whole
//   mm/sec; a welding move at its pose's "v" or the weld's speed_mm_s),
//   "Arc Start[n]" / "Arc End[n]", "WAIT t(sec)", remarks "! text" of
//   at most 32 characters;
// - /POS P[i]{ GP1: UF, UT, CONFIG, X, Y, Z in mm, W, P, R in degrees } with
//   R = Rz(R)·Ry(P)·Rx(W) (about the fixed X, Y, Z); every P[i] used in /MN
//   has exactly one /POS entry.
// UF and UT are numbers of the controller's frames: UT tool_number must hold
// the plan's tool; with user_frame 0 the poses are written in the world
// (= robot base) frame, base_T_frame · frame_T_tcp.
// Printed precision: 0.001 mm and 0.001°; speeds 1 mm/sec or 1 cm/min.
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/export/export_common.h"

namespace wb {
namespace {

using namespace exporting;

constexpr const char* kEol = "\r\n";

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string twoDigits(int v) { return (v < 10 ? "0" : "") + std::to_string(v); }

// 'N U T, 0, 0, 0': flip N|F, elbow U|D, base T|B, then three turn numbers.
bool validConfig(const std::string& c) {
  char f = 0, u = 0, t = 0, rest = 0;
  int a = 0, b = 0, d = 0;
  if (std::sscanf(c.c_str(), "%c %c %c, %d, %d, %d%c", &f, &u, &t, &a, &b, &d, &rest) != 6) return false;
  return (f == 'N' || f == 'F') && (u == 'U' || u == 'D') && (t == 'T' || t == 'B') && std::abs(a) <= 9 &&
         std::abs(b) <= 9 && std::abs(d) <= 9;
}

class FanucExporter : public Exporter {
 public:
  const char* format() const override { return "fanuc"; }
  const char* label() const override { return "Fanuc TP program, ASCII (.ls)"; }
  std::vector<std::string> extensions() const override { return {".ls"}; }
  std::string programName(const std::string& wanted) const override {
    return sanitizeName(wanted, 8, true, "WELDBNCH", "P");
  }

  // Whole mm/sec where the speed is one, else whole cm/min (1/6 mm/s steps).
  std::string speed(const Plan& plan, const WeldPath* w, const std::string& what, double mm_s,
                    std::vector<std::string>& warnings) const {
    checkSpeed(plan, w, what, mm_s, 1.0 / 6.0, 2000, "L speed 1..2000 mm/sec or 1..12000 cm/min, whole numbers");
    if (std::abs(mm_s - std::round(mm_s)) < 1e-9) return std::to_string(long(std::lround(mm_s))) + "mm/sec";
    const long cm_min = std::lround(mm_s * 6.0);
    if (std::abs(cm_min / 6.0 - mm_s) > 1e-9)
      warnings.push_back((w ? "weld " + w->weld->id + ": " : std::string()) + what + " " + formatNumber(mm_s) +
                         " mm/s written as " + std::to_string(cm_min) + "cm/min = " + formatNumber(cm_min / 6.0) +
                         " mm/s (Fanuc speeds are whole numbers)");
    return std::to_string(cm_min) + "cm/min";
  }

  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = programName(o.name);
    if (!o.name.empty() && out.name != o.name)
      out.warnings.push_back("program name '" + o.name + "' written as '" + out.name + "' (8 characters, A-Z 0-9 _)");
    if (o.tool_number < 1 || o.tool_number > 10)
      throwInput("export", "--tool-number " + std::to_string(o.tool_number) + ": Fanuc UTOOL is 1..10");
    if (o.user_frame > 9)
      throwInput("export", "--user-frame " + std::to_string(o.user_frame) + ": Fanuc UFRAME is 0..9");
    if (!validConfig(o.fanuc_config))
      throwInput("export", "--fanuc-config '" + o.fanuc_config + "' is not like 'N U T, 0, 0, 0'");
    const long joint = std::lround(o.joint_speed_percent);
    if (joint < 1) throwInput("export", "--joint-speed-percent: Fanuc J speed is a whole 1..100 %");
    if (std::abs(double(joint) - o.joint_speed_percent) > 1e-9)
      out.warnings.push_back("joint speed " + formatNumber(o.joint_speed_percent) + "% written as " +
                             std::to_string(joint) + "%");
    const std::string travel = speed(plan, nullptr, "travel_speed_mm_s", o.travel_speed_mm_s, out.warnings);
    const auto paths = weldPaths(plan, o.approach_mm);
    const bool user = o.user_frame > 0;
    const Eigen::Isometry3d to = user ? Eigen::Isometry3d::Identity() : plan.base_T_frame;
    const std::string term = o.weld_blend_mm > 0 ? "CNT100" : "FINE";
    const std::string sched = "[" + std::to_string(o.weld_schedule) + "]";

    std::vector<std::string> mn;  // /MN lines without their numbers
    std::vector<Eigen::Isometry3d> positions;
    auto p = [&](const Eigen::Isometry3d& frame_T_tcp) {
      positions.push_back(to * frame_T_tcp);
      return "P[" + std::to_string(positions.size()) + "]";
    };
    for (const auto& n : headerNotes(notes, 30, ";")) mn.push_back("  ! " + n + " ;");
    mn.push_back("  UFRAME_NUM=" + std::to_string(o.user_frame) + " ;");
    mn.push_back("  UTOOL_NUM=" + std::to_string(o.tool_number) + " ;");
    for (const auto& w : paths) {
      mn.push_back(
          "  ! " +
          commentText("weld " + std::to_string(w.index + 1) + " " + weldProcessName(w.weld->process) + " " + w.weld->id,
                      30, ";") +
          " ;");
      mn.push_back("J " + p(w.approach) + " " + std::to_string(joint) + "% FINE ;");
      mn.push_back("L " + p(w.poses[0]) + " " + travel + " FINE ;");
      mn.push_back("  Arc Start" + sched + " ;");
      if (w.weld->process == WeldProcess::Arc) {
        std::map<double, std::string> written;  // each speed converted (and its rounding warned) once a weld
        for (std::size_t k = 1; k < w.poses.size(); ++k) {
          const double mm_s = weldMoveSpeed(w, k);
          auto it = written.find(mm_s);
          if (it == written.end())
            it = written.emplace(mm_s, speed(plan, &w, weldMoveSpeedName(w, k), mm_s, out.warnings)).first;
          mn.push_back("L " + p(w.poses[k]) + " " + it->second + " " + (k + 1 < w.poses.size() ? term : "FINE") + " ;");
        }
      } else {
        mn.push_back("  WAIT " + fixed(o.spot_time_s, 2) + "(sec) ;");
      }
      mn.push_back("  Arc End" + sched + " ;");
      mn.push_back("L " + p(w.retreat) + " " + travel + " FINE ;");
    }
    out.moves = positions.size();

    const Date d = exportDate(o);
    const std::string date = "DATE " + twoDigits(d.year % 100) + "-" + twoDigits(d.month) + "-" + twoDigits(d.day) +
                             "  TIME " + twoDigits(d.hour) + ":" + twoDigits(d.minute) + ":00";
    std::vector<std::string> l = {"/PROG  " + out.name,
                                  "/ATTR",
                                  "OWNER\t\t= MNEDITOR;",
                                  "COMMENT\t\t= \"WeldBench\";",
                                  "PROG_SIZE\t= 0;",
                                  "CREATE\t\t= " + date + ";",
                                  "MODIFIED\t= " + date + ";",
                                  "FILE_NAME\t= ;",
                                  "VERSION\t\t= 0;",
                                  "LINE_COUNT\t= " + std::to_string(mn.size()) + ";",
                                  "MEMORY_SIZE\t= 0;",
                                  "PROTECT\t\t= READ_WRITE;",
                                  "TCD:  STACK_SIZE\t= 0,",
                                  "      TASK_PRIORITY\t= 50,",
                                  "      TIME_SLICE\t= 0,",
                                  "      BUSY_LAMP_OFF\t= 0,",
                                  "      ABORT_REQUEST\t= 0,",
                                  "      PAUSE_REQUEST\t= 0;",
                                  "DEFAULT_GROUP\t= 1,*,*,*,*;",
                                  "CONTROL_CODE\t= 00000000 00000000;",
                                  "/MN"};
    for (std::size_t i = 0; i < mn.size(); ++i) l.push_back(padded(std::to_string(i + 1), 4) + ":" + mn[i]);
    l.push_back("/POS");
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const auto v = poseToValues(positions[i], PoseConvention::Rpy);  // x, y, z, W, P, R
      l.push_back("P[" + std::to_string(i + 1) + "]{");
      l.push_back("   GP1:");
      l.push_back("\tUF : " + std::to_string(o.user_frame) + ", UT : " + std::to_string(o.tool_number) +
                  ",\t\tCONFIG : '" + o.fanuc_config + "',");
      l.push_back("\tX = " + padded(fixed(v[0], 3), 10) + "  mm,\tY = " + padded(fixed(v[1], 3), 10) +
                  "  mm,\tZ = " + padded(fixed(v[2], 3), 10) + "  mm,");
      l.push_back("\tW = " + padded(fixed(v[3], 3), 10) + " deg,\tP = " + padded(fixed(v[4], 3), 10) +
                  " deg,\tR = " + padded(fixed(v[5], 3), 10) + " deg");
      l.push_back("};");
    }
    l.push_back("/END");
    std::ostringstream s;
    for (const auto& line : l) s << line << kEol;
    out.files.push_back({".ls", s.str()});
    out.warnings.push_back("UTOOL " + std::to_string(o.tool_number) + " on the controller must equal the plan tool " +
                           plan.tool_name);
    if (user)
      out.warnings.push_back("UFRAME " + std::to_string(o.user_frame) +
                             " on the controller must equal the plan frame " + plan.frame_name);
    return out;
  }
};

}  // namespace

const Exporter& fanucExporter() {
  static const FanucExporter e;
  return e;
}

}  // namespace wb
