// CSV and JSON tables for anything else: one row per plan pose with every
// convention's angles (DESIGN §3), positions in the plan frame.
// CSV columns: weld,process,layer,bead,index,speed_mm_s,x,y,z,qw,qx,qy,qz,
// kuka_a,kuka_b,kuka_c,w,p,r,ur_rx,ur_ry,ur_rz (mm, degrees, UR radians),
// and, when any pose of the plan carries its own "v", a last column v_mm_s
// (JSON: "v_mm_s" in every row): the speed of the move that arrives at the
// pose, as the programs run it: the welding move's (the pose's "v", else the
// weld's speed_mm_s) from the second pose of an arc weld on, the travel speed
// (travel_speed_mm_s) at the first pose of an arc weld and at a spot. A plan
// without "v" keeps the table it always had (users' scripts read it).
// Printed precision: 0.000001 mm and degrees, 9 decimals for quaternions and
// radians. Approach and retreat points are the program's business, not the table's.
#include <sstream>

#include "algorithms/core/json_output.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/export/export_common.h"

namespace wb {
namespace {

using namespace exporting;

struct Row {
  const PlanWeld* weld;
  std::size_t index;
  std::vector<double> quat, kuka, rpy, ur;
  double v_mm_s;  // the speed of the move arriving at the pose
};

std::vector<Row> rows(const Plan& plan, const ExportOptions& o) {
  std::vector<Row> out;
  for (const auto& w : weldPaths(plan, 0)) {
    for (std::size_t k = 0; k < w.poses.size(); ++k) {
      const bool welding = w.weld->process == WeldProcess::Arc && k > 0;
      out.push_back({w.weld, k, poseToValues(w.poses[k], PoseConvention::Quaternion),
                     poseToValues(w.poses[k], PoseConvention::Kuka), poseToValues(w.poses[k], PoseConvention::Rpy),
                     poseToValues(w.poses[k], PoseConvention::UR),
                     welding ? weldMoveSpeed(w, k) : o.travel_speed_mm_s});
    }
  }
  return out;
}

// RFC 4180: quote a field that holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

class CsvExporter : public Exporter {
 public:
  const char* format() const override { return "csv"; }
  const char* label() const override { return "CSV table, one row per pose (.csv)"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  std::string programName(const std::string& wanted) const override { return wanted; }
  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = o.name;
    std::ostringstream s;
    // A comment line before the header row: pandas (comment='#'), numpy and gnuplot skip it.
    for (const auto& n : headerNotes(notes, 0)) s << "# " << n << "\n";
    const bool v = hasPoseSpeeds(plan);
    s << "weld,process,layer,bead,index,speed_mm_s,x,y,z,qw,qx,qy,qz,kuka_a,kuka_b,kuka_c,w,p,r,ur_rx,ur_ry,ur_rz"
      << (v ? ",v_mm_s" : "") << "\n";
    for (const auto& r : rows(plan, o)) {
      s << csvField(r.weld->id) << "," << weldProcessName(r.weld->process) << "," << r.weld->layer << ","
        << r.weld->bead << "," << r.index << "," << trimmed(r.weld->speed_mm_s, 6);
      for (int i = 0; i < 3; ++i) s << "," << fixed(r.quat[std::size_t(i)], 6);
      for (int i = 3; i < 7; ++i) s << "," << fixed(r.quat[std::size_t(i)], 9);
      for (int i = 3; i < 6; ++i) s << "," << fixed(r.kuka[std::size_t(i)], 6);
      for (int i = 3; i < 6; ++i) s << "," << fixed(r.rpy[std::size_t(i)], 6);
      for (int i = 3; i < 6; ++i) s << "," << fixed(r.ur[std::size_t(i)], 9);
      if (v) s << "," << trimmed(r.v_mm_s, 6);
      s << "\n";
      ++out.moves;
    }
    out.files.push_back({".csv", s.str()});
    return out;
  }
};

class JsonExporter : public Exporter {
 public:
  const char* format() const override { return "json"; }
  const char* label() const override { return "JSON table, one entry per pose (.json)"; }
  std::vector<std::string> extensions() const override { return {".json"}; }
  std::string programName(const std::string& wanted) const override { return wanted; }
  ExportedProgram writeProgram(const Plan& plan, const ExportOptions& o,
                               const std::vector<std::string>& notes) const override {
    ExportedProgram out;
    out.name = o.name;
    const bool v = hasPoseSpeeds(plan);
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& r : rows(plan, o)) {
      nlohmann::json row = {{"weld", r.weld->id},
                            {"process", weldProcessName(r.weld->process)},
                            {"layer", r.weld->layer},
                            {"bead", r.weld->bead},
                            {"index", r.index},
                            {"speed_mm_s", r.weld->speed_mm_s},
                            {"p", {r.quat[0], r.quat[1], r.quat[2]}},
                            {"q", {r.quat[3], r.quat[4], r.quat[5], r.quat[6]}},
                            {"kuka_abc_deg", {r.kuka[3], r.kuka[4], r.kuka[5]}},
                            {"rpy_wpr_deg", {r.rpy[3], r.rpy[4], r.rpy[5]}},
                            {"ur_rotvec_rad", {r.ur[3], r.ur[4], r.ur[5]}}};
      if (v) row["v_mm_s"] = r.v_mm_s;
      poses.push_back(row);
      ++out.moves;
    }
    nlohmann::json j = planToJson(plan);
    j.erase("welds");
    if (!notes.empty()) j["warnings"] = headerNotes(notes, 0);
    j["poses"] = poses;
    out.files.push_back({".json", dumpJson(j) + "\n"});
    return out;
  }
};

}  // namespace

const Exporter& csvExporter() {
  static const CsvExporter e;
  return e;
}
const Exporter& jsonExporter() {
  static const JsonExporter e;
  return e;
}

}  // namespace wb
