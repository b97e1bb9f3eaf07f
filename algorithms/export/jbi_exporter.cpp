// Yaskawa Motoman INFORM job (.JBI), from Yaskawa's job data format
// ("Interface with an offline teaching system"):
// - /JOB, //NAME (at most 8 characters here, the NX100 limit that every
//   controller accepts), //POS with ///NPOS C,BC,EC,P,BP,EX (C = the number
//   of C positions written), ///USER n (POSTYPE USER), ///TOOL n,
//   ///POSTYPE BASE|USER, ///RECTAN, ///RCONF, then Cxxxxx=X,Y,Z,Rx,Ry,Rz in
//   mm and degrees with R = Rz·Ry·Rx (fixed axes X, Y, Z);
// - //INST, ///DATE YYYY/MM/DD HH:MM, ///COMM (at most 32 characters),
//   ///ATTR SC,RW, ///GROUP1 RB1, NOP ... END;
// - MOVJ C... VJ=percent (0.01 resolution), MOVL C... V=mm/s (0.1
//   resolution; each welding move at its own speed: a pose's "v" or the
//   weld's speed_mm_s), PL=1 blends, ARCON ASF#(n) / ARCOF AEF#(n), TIMER T=s;
//   every C position is used by exactly one move; comments ' at most 32 characters.
// The controller's own tool and user frame files hold the tool and the frame:
// ///TOOL tool_number must be the plan's tool; with user_frame 0 the poses
// are written in the robot base frame (base_T_frame · frame_T_tcp).
// Printed precision: 0.001 mm and 0.0001°.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/export/export_common.h"

namespace wb {
namespace {

using namespace exporting;

constexpr const char* kEol = "\r\n";
constexpr std::size_t kMaxPositions = 9999;  // C00000..C09998: a job larger than that is split by the planner

std::string position(const Eigen::Isometry3d& t) {
  const auto v = poseToValues(t, PoseConvention::Rpy);  // x, y, z, Rx, Ry, Rz
  return fixed(v[0], 3) + "," + fixed(v[1], 3) + "," + fixed(v[2], 3) + "," + fixed(v[3], 4) + "," + fixed(v[4], 4) +
         "," + fixed(v[5], 4);
}

std::string cName(std::size_t i) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "C%05zu", i);
  return buf;
}

std::string twoDigits(int v) { return (v < 10 ? "0" : "") + std::to_string(v); }

class JbiExporter : public Exporter {
 public:
  const char* format() const override { return "jbi"; }
  const char* label() const override { return "Yaskawa Motoman INFORM job (.jbi)"; }
  std::vector<std::string> extensions() const override { return {".jbi"}; }
  std::string programName(const std::string& wanted) const override {
    return sanitizeName(wanted, 8, true, "WELDBNCH", "J");
  }

  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = programName(o.name);
    if (!o.name.empty() && out.name != o.name)
      out.warnings.push_back("job name '" + o.name + "' written as '" + out.name + "' (8 characters, A-Z 0-9 _)");
    const std::string rule = "MOVL V 0.1..1500.0 mm/s";
    checkSpeed(plan, nullptr, "travel_speed_mm_s", o.travel_speed_mm_s, 0.1, 1500, rule);
    if (o.tool_number > 63) refuse(plan, "tool_number " + std::to_string(o.tool_number) + ": Yaskawa tools are 0..63");
    // RCONF: comma-separated 0/1 flags (6 on NX100, more on later controllers).
    {
      const std::string& r = o.yaskawa_rconf;
      bool ok = r.size() % 2 == 1;  // "f,f,...,f"
      for (std::size_t i = 0; ok && i < r.size(); ++i) ok = i % 2 == 0 ? (r[i] == '0' || r[i] == '1') : r[i] == ',';
      const std::size_t flags = (r.size() + 1) / 2;
      if (!ok || flags < 6 || flags > 24)
        throwInput("export", "--yaskawa-rconf '" + r + "' is not 6 to 24 comma-separated 0/1 flags");
    }
    if (o.joint_speed_percent < 0.01)
      throwInput("export",
                 "--joint-speed-percent " + formatNumber(o.joint_speed_percent) + ": Yaskawa VJ is 0.01..100.00 %");
    const auto paths = weldPaths(plan, o.approach_mm);
    std::size_t total = 0;
    for (const auto& w : paths) {
      total += w.poses.size() + 2;
      checkWeldMoveSpeeds(plan, w, 0.1, 1500, rule);
      // One warning for each speed rounded, the weld's own or a pose's (at its first pose).
      std::vector<double> warned;
      for (std::size_t k = 1; w.weld->process == WeldProcess::Arc && k < w.poses.size(); ++k) {
        const double v = weldMoveSpeed(w, k), rounded = std::round(v * 10) / 10;
        if (std::abs(rounded - v) <= 1e-9 || std::find(warned.begin(), warned.end(), v) != warned.end()) continue;
        warned.push_back(v);
        const std::string which = v == weldSpeed(w) ? "speed" : "poses[" + std::to_string(k) + "].v";
        out.warnings.push_back("weld " + w.weld->id + ": " + which + " " + formatNumber(v) +
                               " mm/s written as V=" + fixed(rounded, 1) + " (resolution 0.1 mm/s)");
      }
    }
    if (total > kMaxPositions)
      refuse(plan, "the job needs " + std::to_string(total) + " C positions; the limit is " +
                       std::to_string(kMaxPositions) + " (split the plan)");
    const bool user = o.user_frame > 0;
    const Date d = exportDate(o);

    std::vector<std::string> l = {"/JOB", "//NAME " + out.name, "//POS",
                                  "///NPOS " + std::to_string(total) + ",0,0,0,0,0"};
    if (user) l.push_back("///USER " + std::to_string(o.user_frame));
    l.push_back("///TOOL " + std::to_string(o.tool_number));
    l.push_back(user ? "///POSTYPE USER" : "///POSTYPE BASE");
    l.push_back("///RECTAN");
    l.push_back("///RCONF " + o.yaskawa_rconf);
    std::vector<std::string> inst;
    std::size_t c = 0;
    const std::string vTravel = " V=" + fixed(o.travel_speed_mm_s, 1);
    const std::string pl = o.weld_blend_mm > 0 ? " PL=1" : "";
    const std::string sched = "#(" + std::to_string(o.weld_schedule) + ")";
    for (const auto& w : paths) {
      const Eigen::Isometry3d to = user ? Eigen::Isometry3d::Identity() : plan.base_T_frame;
      auto put = [&](const Eigen::Isometry3d& frame_T_tcp) {
        l.push_back(cName(c) + "=" + position(to * frame_T_tcp));
        return cName(c++);
      };
      const bool arc = w.weld->process == WeldProcess::Arc;
      inst.push_back("'" + commentText("weld " + std::to_string(w.index + 1) + " " + weldProcessName(w.weld->process) +
                                           " " + w.weld->id,
                                       31));
      inst.push_back("MOVJ " + put(w.approach) + " VJ=" + fixed(o.joint_speed_percent, 2));
      inst.push_back("MOVL " + put(w.poses[0]) + vTravel);
      if (arc) {
        inst.push_back("ARCON ASF" + sched);
        for (std::size_t k = 1; k < w.poses.size(); ++k)
          inst.push_back("MOVL " + put(w.poses[k]) + " V=" + fixed(weldMoveSpeed(w, k), 1) +
                         (k + 1 < w.poses.size() ? pl : ""));
        inst.push_back("ARCOF AEF" + sched);
      } else {
        inst.push_back("ARCON ASF" + sched);
        inst.push_back("TIMER T=" + fixed(o.spot_time_s, 2));
        inst.push_back("ARCOF AEF" + sched);
      }
      inst.push_back("MOVL " + put(w.retreat) + vTravel);
    }
    out.moves = c;
    l.push_back("//INST");
    l.push_back("///DATE " + std::to_string(d.year) + "/" + twoDigits(d.month) + "/" + twoDigits(d.day) + " " +
                twoDigits(d.hour) + ":" + twoDigits(d.minute));
    l.push_back("///COMM " + commentText("WeldBench " + std::to_string(plan.welds.size()) + " welds", 32));
    l.push_back("///ATTR SC,RW");
    l.push_back("///GROUP1 RB1");
    l.push_back("NOP");
    for (const auto& n : headerNotes(notes, 31)) l.push_back("'" + n);
    l.insert(l.end(), inst.begin(), inst.end());
    l.push_back("END");
    std::ostringstream s;
    for (const auto& line : l) s << line << kEol;
    out.files.push_back({".jbi", s.str()});
    out.warnings.push_back("TOOL " + std::to_string(o.tool_number) + " on the controller must equal the plan tool " +
                           plan.tool_name);
    if (user)
      out.warnings.push_back("USER frame " + std::to_string(o.user_frame) +
                             " on the controller must equal the plan frame " + plan.frame_name);
    return out;
  }
};

}  // namespace

const Exporter& jbiExporter() {
  static const JbiExporter e;
  return e;
}

}  // namespace wb
