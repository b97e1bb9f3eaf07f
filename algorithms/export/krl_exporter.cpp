// KUKA KRL program: NAME.src (DEF NAME() ... END) and NAME.dat (DEFDAT NAME
// ... ENDDAT), from KUKA's KRL rules:
// - the module name is the file name and the name after DEF and DEFDAT; KRL
//   names have at most 24 characters: letters, digits, '_', not starting with a digit;
// - FRAME/E6POS {X, Y, Z in mm, A, B, C in degrees} with R = Rz(A)·Ry(B)·Rx(C);
//   S (Status) and T (Turn) are used by PTP motions only, LIN ignores them;
// - $BASE and $TOOL hold the work frame and the TCP, $IPO_MODE = #BASE for a
//   robot-guided tool; $VEL.CP is in m/s (at most 2 m/s here), $VEL_AXIS[i] in percent;
//   a welding LIN runs at its pose's "v" or the weld's speed_mm_s, $VEL.CP
//   written before the first and wherever the speed changes;
// - the advance run executes outputs early, so the arc switches behind
//   WAIT SEC 0 (an advance-run stop) to happen where the robot is.
// Arc on/off are clearly marked user calls (WB_ARC_ON, WB_ARC_OFF, WB_SPOT)
// defined as local subprograms in the .src: they switch $OUT[arc_output];
// a cell with ArcTech replaces their bodies with its ARC ON / ARC OFF inline forms.
// Printed precision: 0.001 mm and 0.001°.
#include <cmath>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/export/export_common.h"

namespace wb {
namespace {

using namespace exporting;

constexpr const char* kEol = "\r\n";  // the KRC's own files are CRLF

std::string frameText(const Eigen::Isometry3d& t) {
  const auto v = poseToValues(t, PoseConvention::Kuka);  // x, y, z, A, B, C
  return "X " + fixed(v[0], 3) + ",Y " + fixed(v[1], 3) + ",Z " + fixed(v[2], 3) + ",A " + fixed(v[3], 3) + ",B " +
         fixed(v[4], 3) + ",C " + fixed(v[5], 3);
}

std::string mps(double mm_s) { return trimmed(mm_s / 1000.0, 6); }

class KrlExporter : public Exporter {
 public:
  const char* format() const override { return "krl"; }
  const char* label() const override { return "KUKA KRL program (.src + .dat)"; }
  std::vector<std::string> extensions() const override { return {".src", ".dat"}; }
  std::string programName(const std::string& wanted) const override {
    return sanitizeName(wanted, 24, false, "WELDBENCH", "P");
  }
  bool fileNameIsProgramName() const override { return true; }

  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = programName(o.name);
    if (!o.name.empty() && out.name != o.name)
      out.warnings.push_back("program name '" + o.name + "' written as '" + out.name + "' (KRL name rules)");
    const std::string rule = "$VEL.CP <= 2 m/s, resolution 0.000001 m/s";
    checkSpeed(plan, nullptr, "travel_speed_mm_s", o.travel_speed_mm_s, 0.001, 2000, rule);
    if (o.arc_output < 1) refuse(plan, "arc_output 0: KUKA outputs are $OUT[1] and up");
    const auto paths = weldPaths(plan, o.approach_mm);
    for (const auto& w : paths) checkWeldMoveSpeeds(plan, w, 0.001, 2000, rule);

    const std::string st = ",S " + std::to_string(o.kuka_status) + ",T " + std::to_string(o.kuka_turn) +
                           ",E1 0.0,E2 0.0,E3 0.0,E4 0.0,E5 0.0,E6 0.0}";
    std::vector<std::string> dat, src;
    dat.push_back("&ACCESS RVP");
    dat.push_back("&REL 1");
    dat.push_back("DEFDAT " + out.name);
    for (const auto& n : headerNotes(notes, 0)) dat.push_back("; " + n);
    dat.push_back("; WeldBench plan " + commentText(plan.source, 80) + ": " + planSummary(plan));
    dat.push_back("; mm and degrees, A,B,C: R = Rz(A)*Ry(B)*Rx(C); S and T steer the PTP approach moves only");
    dat.push_back("DECL FRAME WB_BASE={" + frameText(plan.base_T_frame) + "}");
    dat.push_back("DECL FRAME WB_TOOL={" + frameText(plan.flange_T_tcp) + "}");

    src.push_back("&ACCESS RVP");
    src.push_back("&REL 1");
    src.push_back("DEF " + out.name + "()");
    for (const auto& n : headerNotes(notes, 0)) src.push_back("; " + n);
    src.push_back("; WeldBench plan " + commentText(plan.source, 80) + ": " + planSummary(plan));
    src.push_back("; $BASE = plan frame \"" + commentText(plan.frame_name, 40) + "\", $TOOL = plan tool \"" +
                  commentText(plan.tool_name, 40) + "\"; poses in " + out.name + ".dat");
    src.push_back("; Approach and retreat " + trimmed(o.approach_mm, 3) + " mm along the tool -Z. $VEL.CP in m/s.");
    src.push_back("; Arc on/off: user calls WB_ARC_ON/WB_ARC_OFF/WB_SPOT at the end of this file switch $OUT[" +
                  std::to_string(o.arc_output) + "].");
    src.push_back("BAS(#INITMOV,0)");
    src.push_back("$BASE=WB_BASE");
    src.push_back("$TOOL=WB_TOOL");
    src.push_back("$IPO_MODE=#BASE");
    const bool blend = o.weld_blend_mm > 0;
    if (blend) src.push_back("$APO.CDIS=" + trimmed(o.weld_blend_mm, 3));
    // $VEL_AXIS[] is an INT array: whole percent.
    const long joint = std::lround(o.joint_speed_percent);
    if (joint < 1) throwInput("export", "--joint-speed-percent: KUKA $VEL_AXIS is a whole 1..100 %");
    if (std::abs(double(joint) - o.joint_speed_percent) > 1e-9)
      out.warnings.push_back("joint speed " + formatNumber(o.joint_speed_percent) + "% written as " +
                             std::to_string(joint) + "% ($VEL_AXIS is whole percent)");
    for (int a = 1; a <= 6; ++a) src.push_back("$VEL_AXIS[" + std::to_string(a) + "]=" + std::to_string(joint));

    for (const auto& w : paths) {
      const std::string id = std::to_string(w.index + 1);
      const std::string x = "XW" + id;
      const bool arc = w.weld->process == WeldProcess::Arc;
      const std::string what = "; weld " + id + " (id " + commentText(w.weld->id, 40) +
                               "): " + weldProcessName(w.weld->process) + ", layer " + std::to_string(w.weld->layer) +
                               ", bead " + std::to_string(w.weld->bead);
      dat.push_back(what);
      dat.push_back("DECL E6POS " + x + "A={" + frameText(w.approach) + st);
      for (std::size_t k = 0; k < w.poses.size(); ++k)
        dat.push_back("DECL E6POS " + x + "P" + std::to_string(k + 1) + "={" + frameText(w.poses[k]) + st);
      dat.push_back("DECL E6POS " + x + "R={" + frameText(w.retreat) + st);

      src.push_back(what);
      src.push_back("$VEL.CP=" + mps(o.travel_speed_mm_s));
      src.push_back("PTP " + x + "A");
      src.push_back("LIN " + x + "P1");
      if (arc) {
        src.push_back("WB_ARC_ON()");
        const std::size_t n = w.poses.size();
        std::string vel;  // $VEL.CP as last written: set before the first welding LIN, then where it changes
        for (std::size_t k = 1; k < n; ++k) {
          const std::string v = mps(weldMoveSpeed(w, k));
          if (v != vel) src.push_back("$VEL.CP=" + v);
          vel = v;
          src.push_back("LIN " + x + "P" + std::to_string(k + 1) + (blend && k + 1 < n ? " C_DIS" : ""));
        }
        src.push_back("WB_ARC_OFF()");
        src.push_back("$VEL.CP=" + mps(o.travel_speed_mm_s));
        out.moves += n - 1;
      } else {
        src.push_back("WB_SPOT(" + trimmed(o.spot_time_s, 3) + ")");
      }
      src.push_back("LIN " + x + "R");
      out.moves += 3;
    }
    src.push_back("END");
    const std::string outNum = std::to_string(o.arc_output);
    for (const auto& line :
         {std::string(""),
          std::string("DEF WB_ARC_ON()"),
          std::string("; USER CALL: arc on at the current position (replace with ArcTech ARC ON if used)"),
          std::string("WAIT SEC 0 ; advance-run stop: switch where the robot is"),
          "$OUT[" + outNum + "]=TRUE",
          std::string("END"),
          std::string(""),
          std::string("DEF WB_ARC_OFF()"),
          std::string("; USER CALL: arc off at the current position (replace with ArcTech ARC OFF if used)"),
          std::string("WAIT SEC 0 ; advance-run stop: switch where the robot is"),
          "$OUT[" + outNum + "]=FALSE",
          std::string("END"),
          std::string(""),
          std::string("DEF WB_SPOT(DWELL_S:IN)"),
          std::string("REAL DWELL_S"),
          std::string("; USER CALL: arc spot: arc on, hold DWELL_S seconds, arc off"),
          std::string("WAIT SEC 0 ; advance-run stop: switch where the robot is"),
          "$OUT[" + outNum + "]=TRUE",
          std::string("WAIT SEC DWELL_S"),
          "$OUT[" + outNum + "]=FALSE",
          std::string("END")})
      src.push_back(line);
    dat.push_back("ENDDAT");

    std::ostringstream s, d;
    for (const auto& line : src) s << line << kEol;
    for (const auto& line : dat) d << line << kEol;
    out.files.push_back({".src", s.str()});
    out.files.push_back({".dat", d.str()});
    return out;
  }
};

}  // namespace

const Exporter& krlExporter() {
  static const KrlExporter e;
  return e;
}

}  // namespace wb
