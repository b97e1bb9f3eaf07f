#include "algorithms/planning/plan.h"
#include "algorithms/core/json_output.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/planning/plan_reader.h"

namespace wb {
namespace {

using nlohmann::json;

json transformJson(const Eigen::Isometry3d& t) { return matrix4Json(t.matrix()); }

}  // namespace

const char* weldProcessName(WeldProcess p) { return p == WeldProcess::Spot ? "spot" : "arc"; }

Eigen::Isometry3d PlanPose::frame_T_tcp() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = p;
  return t;
}

bool isCameraFrame(const Plan& plan) {
  const std::string& n = plan.frame_name;
  const std::string c = kCameraFrameName;
  return n.size() == c.size() && std::equal(n.begin(), n.end(), c.begin(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
         });
}

Plan placePlan(const Plan& plan, const PlanFrame& frame) {
  if (!isCameraFrame(plan))
    throwInput(plan.source,
               "the plan is in the frame \"" + plan.frame_name + "\", not the camera's: it is placed already");
  Plan out = plan;
  out.frame_name = frame.name;
  out.base_T_frame = frame.base_T_frame;
  const Eigen::Quaterniond r(frame.frame_T_camera.linear());
  for (auto& w : out.welds)
    for (auto& p : w.poses) {
      p.p = frame.frame_T_camera * p.p;
      p.q = (r * p.q).normalized();
    }
  return out;
}

Plan parsePlan(const std::string& text, const std::string& source) {
  const PlanReader r(source);
  json j = parseJson(text, source);
  if (!j.is_object()) r.fail("", "a plan must be a JSON object with \"frame\", \"tool\" and \"welds\"");
  r.onlyKeys(j, "", {"units", "frame", "tool", "welds", "name", "description", "version"});
  Plan plan;
  plan.source = source;
  if (j.contains("units")) {
    plan.units = r.text(j["units"], "units");
    if (plan.units != "mm") r.fail("units", "'" + plan.units + "' is not supported (plans are in mm)");
  }

  const json& frame = r.member(j, "", "frame", "{\"name\": ..., \"base_T_frame\": 4x4}");
  if (!frame.is_object()) r.fail("frame", "expected an object {\"name\": ..., \"base_T_frame\": 4x4}");
  r.onlyKeys(frame, "frame", {"name", "base_T_frame"});
  if (frame.contains("name")) plan.frame_name = r.text(frame["name"], "frame.name");
  plan.base_T_frame = r.transform(r.member(frame, "frame", "base_T_frame", "the work frame in the robot base, 4x4"),
                                  "frame.base_T_frame");

  const json& tool = r.member(j, "", "tool", "{\"name\": ..., \"flange_T_tcp\": 4x4}; the program moves the TCP");
  if (!tool.is_object()) r.fail("tool", "expected an object {\"name\": ..., \"flange_T_tcp\": 4x4}");
  r.onlyKeys(tool, "tool", {"name", "flange_T_tcp"});
  if (tool.contains("name")) plan.tool_name = r.text(tool["name"], "tool.name");
  plan.flange_T_tcp =
      r.transform(r.member(tool, "tool", "flange_T_tcp", "the torch TCP on the flange, 4x4"), "tool.flange_T_tcp");

  const json& welds = r.member(j, "", "welds", "an array of welds");
  if (!welds.is_array()) r.fail("welds", "expected an array");
  if (welds.empty()) r.fail("welds", "the plan has no welds");
  std::map<std::string, std::size_t> ids;
  for (std::size_t i = 0; i < welds.size(); ++i) {
    const std::string at = "welds[" + std::to_string(i) + "]";
    const json& w = welds[i];
    if (!w.is_object()) r.fail(at, "expected an object");
    r.onlyKeys(w, at, {"id", "process", "poses", "speed_mm_s", "layer", "bead", "name", "description"});
    PlanWeld weld;
    if (w.contains("id")) {
      if (w["id"].is_string())
        weld.id = w["id"].get<std::string>();
      else if (w["id"].is_number_integer())
        weld.id = std::to_string(w["id"].get<long long>());
      else
        r.fail(at + ".id", "expected a string or a whole number, got " + w["id"].dump());
    } else {
      weld.id = std::to_string(i + 1);
    }
    if (weld.id.empty()) r.fail(at + ".id", "empty id");
    if (auto it = ids.find(weld.id); it != ids.end())
      r.fail(at + ".id", "duplicate id '" + weld.id + "' (also welds[" + std::to_string(it->second) + "])");
    ids[weld.id] = i;

    const std::string process = r.text(r.member(w, at, "process", "\"spot\" or \"arc\""), at + ".process");
    if (process == "spot")
      weld.process = WeldProcess::Spot;
    else if (process == "arc")
      weld.process = WeldProcess::Arc;
    else
      r.fail(at + ".process", "unknown process '" + process + "' (expected spot or arc)");

    const json& poses = r.member(w, at, "poses", "an array of {\"p\", \"q\"}");
    if (!poses.is_array()) r.fail(at + ".poses", "expected an array");
    for (std::size_t k = 0; k < poses.size(); ++k)
      weld.poses.push_back(r.pose(poses[k], at + ".poses[" + std::to_string(k) + "]"));
    if (weld.process == WeldProcess::Arc && weld.poses.size() < 2)
      r.fail(at + ".poses",
             "an arc weld needs at least 2 poses (start and end), got " + std::to_string(weld.poses.size()));
    if (weld.process == WeldProcess::Spot && weld.poses.size() != 1)
      r.fail(at + ".poses",
             "a spot weld has exactly 1 pose, got " + std::to_string(weld.poses.size()) + " (make one weld per spot)");

    if (w.contains("speed_mm_s")) {
      weld.speed_mm_s = r.number(w["speed_mm_s"], at + ".speed_mm_s");
      if (weld.speed_mm_s <= 0) r.fail(at + ".speed_mm_s", formatNumber(weld.speed_mm_s) + " must be > 0");
    } else if (weld.process == WeldProcess::Arc) {
      r.fail(at, "missing \"speed_mm_s\" (the welding travel speed of an arc weld, mm/s)");
    }
    if (w.contains("layer")) weld.layer = r.integer(w["layer"], at + ".layer", 0, 999);
    if (w.contains("bead")) weld.bead = r.integer(w["bead"], at + ".bead", 0, 999);
    plan.welds.push_back(std::move(weld));
  }
  return plan;
}

Plan loadPlan(const std::string& path) { return parsePlan(readFile(path), path); }

json planToJson(const Plan& plan) {
  json welds = json::array();
  for (const auto& w : plan.welds) {
    json poses = json::array();
    for (const auto& p : w.poses) {
      json pose = {{"p", {p.p.x(), p.p.y(), p.p.z()}}, {"q", {p.q.w(), p.q.x(), p.q.y(), p.q.z()}}};
      if (p.v > 0) pose["v"] = p.v;
      poses.push_back(pose);
    }
    json o = {{"id", w.id}, {"process", weldProcessName(w.process)}, {"poses", poses}};
    if (w.speed_mm_s > 0) o["speed_mm_s"] = w.speed_mm_s;
    o["layer"] = w.layer;
    o["bead"] = w.bead;
    welds.push_back(o);
  }
  return {{"units", plan.units},
          {"frame", {{"name", plan.frame_name}, {"base_T_frame", transformJson(plan.base_T_frame)}}},
          {"tool", {{"name", plan.tool_name}, {"flange_T_tcp", transformJson(plan.flange_T_tcp)}}},
          {"welds", welds}};
}

void savePlan(const Plan& plan, const std::string& path, AtomicFileSet& files) {
  files.add(path, dumpJson(planToJson(plan)) + "\n");
}

void savePlan(const Plan& plan, const std::string& path) {
  AtomicFileSet files;
  savePlan(plan, path, files);
  files.commit();
}

}  // namespace wb
