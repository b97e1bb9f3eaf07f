// Universal Robots URScript (.script), from the URScript manual:
// - def name(): ... end, a Python-like identifier;
// - poses p[x, y, z, rx, ry, rz] in metres and a rotation vector in radians
//   (axis · angle, built with Eigen::AngleAxisd, stable near 180°);
// - set_tcp(pose) sets the TCP from the flange; poses are given in the plan
//   frame and mapped to the base with pose_trans(frame, pose);
// - movej(pose, a rad/s², v rad/s), movel(pose, a m/s², v m/s),
//   movep(pose, a, v, r) for process moves at constant speed with blend radius r (m),
//   each at its pose's "v" or the weld's speed_mm_s;
// - set_standard_digital_out(n, b), n in 0..7, sleep(s).
// The file is one def, as the controller runs it when sent to its script port;
// a PolyScope Script node that includes it calls name() after it.
// The arc is switched by the local functions wb_arc_on()/wb_arc_off() on
// standard digital output arc_output: a cell with a welding URCap replaces
// their bodies with its calls.
// Printed precision: 0.000001 m (0.001 mm) and 0.000001 rad (0.00006°).
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/export/export_common.h"

namespace wb {
namespace {

using namespace exporting;

std::string urPose(const Eigen::Isometry3d& t) {
  const auto v = poseToValues(t, PoseConvention::UR);
  std::string s = "p[";
  for (std::size_t i = 0; i < 6; ++i) s += (i ? ", " : "") + fixed(v[i], 6);
  return s + "]";
}

class UrScriptExporter : public Exporter {
 public:
  const char* format() const override { return "urscript"; }
  const char* label() const override { return "Universal Robots URScript (.script)"; }
  std::vector<std::string> extensions() const override { return {".script"}; }
  std::string programName(const std::string& wanted) const override {
    return sanitizeName(wanted, 63, false, "weldbench", "p");
  }

  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = programName(o.name);
    if (!o.name.empty() && out.name != o.name)
      out.warnings.push_back("program name '" + o.name + "' written as '" + out.name + "' (URScript identifier)");
    const std::string rule = "tool speed at most 1 m/s";
    checkSpeed(plan, nullptr, "travel_speed_mm_s", o.travel_speed_mm_s, 0.001, 1000, rule);
    if (o.arc_output > 7)
      throwInput("export", "--arc-output " + std::to_string(o.arc_output) + ": UR standard digital outputs are 0..7");
    const auto paths = weldPaths(plan, o.approach_mm);
    for (const auto& w : paths) checkWeldMoveSpeeds(plan, w, 0.001, 1000, rule);

    // Joint speed: percent of 180°/s, the slowest joint's nominal maximum on UR3..UR10.
    const std::string vj = trimmed(o.joint_speed_percent / 100.0 * kPi, 4);
    const std::string travel = "a=1.2, v=" + trimmed(o.travel_speed_mm_s / 1000.0, 6);
    const std::string blend = trimmed(o.weld_blend_mm / 1000.0, 6);
    const std::string out_n = std::to_string(o.arc_output);
    std::vector<std::string> l;
    l.push_back("def " + out.name + "():");
    for (const auto& n : headerNotes(notes, 0)) l.push_back("  # " + n);
    l.push_back("  # WeldBench plan " + commentText(plan.source, 80) + ": " + planSummary(plan));
    l.push_back("  # Poses in the plan frame \"" + commentText(plan.frame_name, 40) +
                "\" (wb_frame), TCP of plan tool \"" + commentText(plan.tool_name, 40) + "\".");
    l.push_back("  # Units: metres, m/s and rotation vectors in radians. Approach and retreat " +
                trimmed(o.approach_mm, 3) + " mm along the tool -Z.");
    l.push_back("  set_tcp(" + urPose(plan.flange_T_tcp) + ")");
    l.push_back("  wb_frame = " + urPose(plan.base_T_frame));
    l.push_back("  def wb_arc_on():");
    l.push_back("    # user call: switches the arc; replace with the welding URCap's arc-on if there is one");
    l.push_back("    set_standard_digital_out(" + out_n + ", True)");
    l.push_back("  end");
    l.push_back("  def wb_arc_off():");
    l.push_back("    set_standard_digital_out(" + out_n + ", False)");
    l.push_back("  end");
    for (const auto& w : paths) {
      auto at = [&](const Eigen::Isometry3d& t) { return "pose_trans(wb_frame, " + urPose(t) + ")"; };
      l.push_back("  # weld " + std::to_string(w.index + 1) + " (id " + commentText(w.weld->id, 40) +
                  "): " + weldProcessName(w.weld->process) + ", layer " + std::to_string(w.weld->layer) + ", bead " +
                  std::to_string(w.weld->bead));
      l.push_back("  movej(" + at(w.approach) + ", a=1.4, v=" + vj + ")");
      l.push_back("  movel(" + at(w.poses[0]) + ", " + travel + ")");
      l.push_back("  wb_arc_on()");
      if (w.weld->process == WeldProcess::Arc) {
        for (std::size_t k = 1; k < w.poses.size(); ++k)
          l.push_back("  movep(" + at(w.poses[k]) + ", a=1.2, v=" + trimmed(weldMoveSpeed(w, k) / 1000.0, 6) +
                      ", r=" + (k + 1 < w.poses.size() ? blend : "0") + ")");
        out.moves += w.poses.size() - 1;
      } else {
        l.push_back("  sleep(" + trimmed(o.spot_time_s, 3) + ")");
      }
      l.push_back("  wb_arc_off()");
      l.push_back("  movel(" + at(w.retreat) + ", " + travel + ")");
      out.moves += 3;
    }
    l.push_back("end");
    std::ostringstream s;
    for (const auto& line : l) s << line << "\n";
    out.files.push_back({".script", s.str()});
    return out;
  }
};

}  // namespace

const Exporter& urscriptExporter() {
  static const UrScriptExporter e;
  return e;
}

}  // namespace wb
