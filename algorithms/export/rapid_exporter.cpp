// ABB RAPID module (.mod), from ABB's RAPID and RobotWare Arc rules:
// - identifiers: a letter, then letters, digits, '_'; at most 32 characters;
// - robtarget [[x,y,z],[q1,q2,q3,q4],[cf1,cf4,cf6,cfx],[eax_a..eax_f]] in mm, q1 the
//   scalar part of a unit quaternion, 9E+09 for unused external axes;
// - tooldata [robhold,[tframe],[mass,[cog],[aom],ix,iy,iz]], mass > 0;
// - wobjdata [robhold,ufprog,ufmec,[uframe],[oframe]], uframe in world (= base);
// - speeddata [v_tcp mm/s, v_ori deg/s, v_leax mm/s, v_reax deg/s], v_tcp <= 7000;
// - ArcLStart moves to the seam start and strikes the arc there, ArcL welds,
//   ArcLEnd welds to the end and ends the process; welddata's weld_speed is the
//   welding speed. A move to a pose with its own "v" gets a speeddata and a
//   welddata of that speed (one pair for each distinct speed of a weld).
// Printed precision: 0.001 mm, quaternion components 6 decimals (RAPID num is
// single precision; the rotation error is below 0.0002°).
#include <algorithm>
#include <sstream>

#include "algorithms/core/pose_convention.h"
#include "algorithms/export/export_common.h"

namespace wb {
namespace {

using namespace exporting;

constexpr const char* kEol = "\r\n";  // RobotStudio and the controller write CRLF

std::string pos(const Eigen::Vector3d& t) {
  return "[" + fixed(t.x(), 3) + "," + fixed(t.y(), 3) + "," + fixed(t.z(), 3) + "]";
}

std::string orient(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q = canonicalQuaternion(Eigen::Quaterniond(R));  // q1 >= 0
  return "[" + fixed(q.w(), 6) + "," + fixed(q.x(), 6) + "," + fixed(q.y(), 6) + "," + fixed(q.z(), 6) + "]";
}

std::string pose(const Eigen::Isometry3d& t) { return "[" + pos(t.translation()) + "," + orient(t.linear()) + "]"; }

std::string robtarget(const Eigen::Isometry3d& t) {
  return "[" + pos(t.translation()) + "," + orient(t.linear()) + ",[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]]";
}

// v_tcp as printed (trimmed to 0.001 mm/s).
std::string speeddata(const std::string& v_tcp) { return "[" + v_tcp + ",500,5000,1000]"; }
std::string speeddata(double mm_s) { return speeddata(trimmed(mm_s, 3)); }

// arcdata [sched, mode, voltage, wirefeed, control, current, voltage2, wirefeed2, control2].
std::string arcdata(int sched) { return "[" + std::to_string(sched) + ",0,0,0,0,0,0,0,0]"; }
constexpr const char* kNoArc = "[0,0,0,0,0,0,0,0,0]";

class RapidExporter : public Exporter {
 public:
  const char* format() const override { return "rapid"; }
  const char* label() const override { return "ABB RAPID module (.mod)"; }
  std::vector<std::string> extensions() const override { return {".mod"}; }
  std::string programName(const std::string& wanted) const override {
    return sanitizeName(wanted, 32, false, "WeldBench", "M");
  }

  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = programName(o.name);
    if (!o.name.empty() && out.name != o.name)
      out.warnings.push_back("module name '" + o.name + "' written as '" + out.name + "' (RAPID identifier rules)");
    checkSpeed(plan, nullptr, "travel_speed_mm_s", o.travel_speed_mm_s, 0.001, 7000, "speeddata v_tcp <= 7000");
    const auto paths = weldPaths(plan, o.approach_mm);
    for (const auto& w : paths) checkWeldMoveSpeeds(plan, w, 0.001, 7000, "speeddata v_tcp <= 7000");

    // The welding speeds of each arc weld as written (trimmed to 0.001 mm/s), the weld's speed_mm_s first (its
    // speeddata vWb<id> and welddata wdWb<id>), then each other speed of a pose's "v" in the order they come.
    std::vector<std::vector<std::string>> speeds(paths.size());
    std::vector<std::vector<std::size_t>> moveSpeed(paths.size());  // per pose k >= 1: index into speeds
    for (const auto& w : paths) {
      auto& list = speeds[w.index];
      list.push_back(trimmed(weldSpeed(w), 3));
      if (w.weld->process != WeldProcess::Arc) continue;
      moveSpeed[w.index].push_back(0);  // pose 0: no welding move arrives there
      for (std::size_t k = 1; k < w.poses.size(); ++k) {
        const std::string v = trimmed(weldMoveSpeed(w, k), 3);
        const auto at = std::find(list.begin(), list.end(), v);
        moveSpeed[w.index].push_back(std::size_t(at - list.begin()));
        if (at == list.end()) list.push_back(v);
      }
    }
    auto suffix = [&](const WeldPath& w, std::size_t k) {
      const std::size_t j = moveSpeed[w.index][k];
      return std::to_string(w.index + 1) + (j == 0 ? "" : "_v" + std::to_string(j));
    };

    std::vector<std::string> l;
    const std::string wobj = "wbTool\\WObj:=wbWobj";
    l.push_back("MODULE " + out.name);
    for (const auto& n : headerNotes(notes, 0)) l.push_back("  ! " + n);
    l.push_back("  ! WeldBench plan " + commentText(plan.source, 80) + ": " + planSummary(plan));
    l.push_back("  ! Robot targets are in work object wbWobj (plan frame \"" + commentText(plan.frame_name, 40, "\"") +
                "\") for the TCP of wbTool (plan tool \"" + commentText(plan.tool_name, 40, "\"") + "\").");
    l.push_back("  ! Units mm; orientation quaternion [q1,q2,q3,q4] = [w,x,y,z]; speeds mm/s.");
    l.push_back("  ! Approach and retreat " + trimmed(o.approach_mm, 3) + " mm along the tool -Z.");
    l.push_back("  ! Arm configuration is left to the controller (ConfJ\\Off, ConfL\\Off): run it in manual first.");
    l.push_back("  ! seamdata/welddata follow the RobotWare Arc layout with schedule " +
                std::to_string(o.weld_schedule) + ": tune them for the cell before welding.");
    // Tool load: the controller refuses a mass <= 0; a torch's mass sits along it, so the
    // centre of gravity is put half way to the TCP.
    const Eigen::Vector3d cog = plan.flange_T_tcp.translation() / 2;
    l.push_back("  PERS tooldata wbTool:=[TRUE," + pose(plan.flange_T_tcp) + ",[" + trimmed(o.tool_mass_kg, 3) + "," +
                pos(cog) + ",[1,0,0,0],0,0,0]];");
    l.push_back("  PERS wobjdata wbWobj:=[FALSE,TRUE,\"\"," + pose(plan.base_T_frame) + ",[[0,0,0],[1,0,0,0]]];");
    l.push_back("  CONST speeddata vWbTravel:=" + speeddata(o.travel_speed_mm_s) + ";");
    const bool blend = o.weld_blend_mm > 0;
    const std::string b = trimmed(o.weld_blend_mm, 3), bo = trimmed(o.weld_blend_mm / 10, 4);
    if (blend)
      l.push_back("  CONST zonedata zWbWeld:=[FALSE," + b + "," + b + "," + b + "," + bo + "," + b + "," + bo + "];");
    // seamdata as RobotWare Arc lays it out: 2 times, the ignition arcdata, 5 ignition/heat values, the
    // heat arcdata, 2 values, an arcdata, 2 values, the fill arcdata, the postflow time. All zero but
    // the schedule: the cell's welding engineer owns these values.
    l.push_back("  PERS seamdata smWb:=[0,0," + arcdata(o.weld_schedule) + ",0,0,0,0,0," + std::string(kNoArc) +
                ",0,0," + kNoArc + ",0,0," + kNoArc + ",0];");
    for (const auto& w : paths) {
      const std::string id = std::to_string(w.index + 1);
      const bool arc = w.weld->process == WeldProcess::Arc;
      l.push_back("  ! weld " + id + " (id " + commentText(w.weld->id, 40) + "): " + weldProcessName(w.weld->process) +
                  ", layer " + std::to_string(w.weld->layer) + ", bead " + std::to_string(w.weld->bead) + ", " +
                  std::to_string(w.poses.size()) + (w.poses.size() == 1 ? " pose" : " poses") +
                  (arc ? ", " + trimmed(weldSpeed(w), 3) + " mm/s" : ", " + trimmed(o.spot_time_s, 3) + " s"));
      if (arc) l.push_back("  CONST speeddata vWb" + id + ":=" + speeddata(weldSpeed(w)) + ";");
      // welddata [weld_speed, org_weld_speed, main_arc, org_arc]. A spot does not travel; its zero-length
      // ArcLEnd gets the travel speed rather than a speed of 0.
      l.push_back("  PERS welddata wdWb" + id + ":=[" + trimmed(arc ? weldSpeed(w) : o.travel_speed_mm_s, 3) + ",0," +
                  arcdata(o.weld_schedule) + "," + kNoArc + "];");
      // Poses with their own "v": a speeddata and a welddata for each other speed, vWb<id>_v<j>/wdWb<id>_v<j>.
      for (std::size_t j = 1; j < speeds[w.index].size(); ++j) {
        const std::string& v = speeds[w.index][j];
        const std::string n = id + "_v" + std::to_string(j);
        l.push_back("  CONST speeddata vWb" + n + ":=" + speeddata(v) + ";");
        l.push_back("  PERS welddata wdWb" + n + ":=[" + v + ",0," + arcdata(o.weld_schedule) + "," + kNoArc + "];");
      }
      l.push_back("  CONST robtarget pWb" + id + "A:=" + robtarget(w.approach) + ";");
      for (std::size_t k = 0; k < w.poses.size(); ++k)
        l.push_back("  CONST robtarget pWb" + id + "_" + std::to_string(k + 1) + ":=" + robtarget(w.poses[k]) + ";");
      l.push_back("  CONST robtarget pWb" + id + "R:=" + robtarget(w.retreat) + ";");
    }
    l.push_back("");
    l.push_back("  PROC main()");
    l.push_back("    ConfJ\\Off;");
    l.push_back("    ConfL\\Off;");
    for (const auto& w : paths) {
      const std::string id = std::to_string(w.index + 1);
      const std::string p = "pWb" + id;
      const std::string seam = ",smWb,wdWb" + id + ",";
      l.push_back("    ! weld " + id + " (id " + commentText(w.weld->id, 40) + ")");
      l.push_back("    MoveJ " + p + "A,vWbTravel,fine," + wobj + ";");
      if (w.weld->process == WeldProcess::Arc) {
        const std::size_t n = w.poses.size();
        l.push_back("    ArcLStart " + p + "_1,vWbTravel" + seam + "fine," + wobj + ";");
        for (std::size_t k = 1; k + 1 < n; ++k)
          l.push_back("    ArcL " + p + "_" + std::to_string(k + 1) + ",vWb" + suffix(w, k) + ",smWb,wdWb" +
                      suffix(w, k) + "," + (blend ? "zWbWeld," : "fine,") + wobj + ";");
        l.push_back("    ArcLEnd " + p + "_" + std::to_string(n) + ",vWb" + suffix(w, n - 1) + ",smWb,wdWb" +
                    suffix(w, n - 1) + ",fine," + wobj + ";");
        out.moves += n;
      } else {
        // Arc spot: strike at the pose, hold, end the process at the same pose.
        l.push_back("    ArcLStart " + p + "_1,vWbTravel" + seam + "fine," + wobj + ";");
        l.push_back("    WaitTime " + trimmed(o.spot_time_s, 3) + ";");
        l.push_back("    ArcLEnd " + p + "_1,vWbTravel" + seam + "fine," + wobj + ";");
        out.moves += 2;
      }
      l.push_back("    MoveL " + p + "R,vWbTravel,fine," + wobj + ";");
      out.moves += 2;
    }
    l.push_back("  ENDPROC");
    l.push_back("ENDMODULE");
    std::ostringstream s;
    for (const auto& line : l) s << line << kEol;
    out.files.push_back({".mod", s.str()});
    return out;
  }
};

}  // namespace

const Exporter& rapidExporter() {
  static const RapidExporter e;
  return e;
}

}  // namespace wb
