#include "algorithms/planning/fillet_seam_planner.h"

#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/planning/torch_frame.h"

namespace wb {

using Eigen::Vector3d;
using nlohmann::json;

const StageDecl& filletSeamDecl() {
  static const StageDecl d{
      "fillet_seam",
      QT_TRANSLATE_NOOP("wb::Params", "Fillet seam path"),
      QT_TRANSLATE_NOOP("wb::Params", "A torch path along the root line of a T-joint."),
      {
          Param::real("standoff_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Stand-off"))
              .unit("mm")
              .range(0, 50)
              .step(0.5)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Distance of the tool centre point from the root, up the torch axis.")),
          Param::real("work_angle_deg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Work angle"))
              .unit("deg")
              .range(0, 180)
              .step(1)
              .byDefault(0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Angle of the torch from the base plate towards the rib; 0 = on the bisector of "
                                      "the joint.")),
          Param::real("travel_angle_deg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Travel angle"))
              .unit("deg")
              .range(-60, 60)
              .step(1)
              .byDefault(10)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Tilt of the torch along the travel: positive pushes (the wire points ahead), "
                                      "negative drags.")),
          Param::boolean("reverse")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Reverse travel"))
              .byDefault(false)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Weld from the end of the root line back to its start.")),
          Param::real("pose_spacing_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Pose spacing"))
              .unit("mm")
              .range(0, 1000)
              .step(1)
              .byDefault(10)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Distance between the poses along the weld; 0 = start and end only.")),
          Param::real("approach_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Approach distance"))
              .unit("mm")
              .range(0, 1000)
              .step(1)
              .byDefault(20)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "The approach point lies this far up the torch axis from the start.")),
          Param::real("retreat_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Retreat distance"))
              .unit("mm")
              .range(0, 1000)
              .step(1)
              .byDefault(20)
              .help(QT_TRANSLATE_NOOP("wb::Params", "The retreat point lies this far up the torch axis from the end.")),
          Param::real("speed_mm_s")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Welding speed"))
              .unit("mm/s")
              .range(0, 500, Bound::Exclusive)
              .step(0.5)
              .byDefault(6)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Travel speed while welding.")),
      }};
  return d;
}

namespace {

Vector3d vecFrom(const json& j, const std::string& key, const std::string& source, std::size_t n = 3) {
  if (!j.is_array() || j.size() < n)
    throwInput(source, key + ": expected an array of " + std::to_string(n) + " numbers");
  Vector3d v;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number()) throwInput(source, key + "[" + std::to_string(k) + "]: expected a number");
    v(k) = j[k].get<double>();
  }
  if (!v.allFinite()) throwInput(source, key + ": not finite");
  return v;
}

}  // namespace

FilletSeamInput filletSeamInputFromTJointJson(const json& j, const std::string& source) {
  FilletSeamInput in;
  in.source = source;
  if (!j.is_object()) throwInput(source, "expected a JSON object with rib_plane, base_plane and joint_line");
  for (const char* k : {"rib_plane", "base_plane", "joint_line"})
    if (!j.contains(k)) throwInput(source, std::string("missing key '") + k + "'");
  in.rib_normal = vecFrom(j["rib_plane"], "rib_plane", source, 4);
  in.base_normal = vecFrom(j["base_plane"], "base_plane", source, 4);
  const json& line = j["joint_line"];
  if (!line.is_object() || !line.contains("point") || !line.contains("direction"))
    throwInput(source, "joint_line: expected {\"point\": [x,y,z], \"direction\": [x,y,z]}");
  in.root_point = vecFrom(line["point"], "joint_line.point", source);
  in.root_direction = vecFrom(line["direction"], "joint_line.direction", source);
  if (j.contains("weld_length_mm") && j["weld_length_mm"].is_number()) {
    in.length_mm = j["weld_length_mm"].get<double>();
  } else if (j.contains("slices") && j["slices"].is_array() && !j["slices"].empty()) {
    for (const auto& s : j["slices"])
      if (s.contains("s_mm") && s["s_mm"].is_number()) in.length_mm = std::max(in.length_mm, s["s_mm"].get<double>());
  } else {
    throwInput(source, "no weld length: expected 'weld_length_mm' or 'slices' with s_mm");
  }
  return in;
}

FilletSeamPath planFilletSeam(const FilletSeamInput& in, const json& params) {
  const json p = validateParams(filletSeamDecl(), params.is_null() ? json::object() : params, "fillet seam");
  const std::string& src = in.source;
  if (!(in.length_mm > 0))
    throwInput(src, "fillet seam: the weld length must be positive, got " + formatNumber(in.length_mm));
  if (!(in.rib_normal.norm() > 0) || !(in.base_normal.norm() > 0) || !(in.root_direction.norm() > 0))
    throwInput(src, "fillet seam: zero plane normal or root direction");
  const Vector3d nr = in.rib_normal.normalized(), nb = in.base_normal.normalized();
  // The root line is where the planes meet: its direction from their normals
  // (the given direction only chooses the sense).
  Vector3d d = nr.cross(nb);
  if (d.norm() < std::sin(5 * M_PI / 180))
    throwInput(src, "fillet seam: the rib and base planes are (nearly) parallel: no root line");
  d.normalize();
  if (d.dot(in.root_direction) < 0) d = -d;
  SeamCorner corner;
  if (!seamCorner(d, nb, nr, corner))
    throwInput(src, "fillet seam: the rib and base planes are (nearly) parallel: no root line");
  const double phi = corner.opening_rad;

  FilletSeamPath out;
  out.joint_angle_deg = phi * 180 / M_PI;
  double w = 0;
  if (!workAngle(corner, p["work_angle_deg"].get<double>() * M_PI / 180, w))
    throwInput(src, "fillet seam: work_angle_deg = " + formatNumber(w * 180 / M_PI) +
                        " lies outside the joint's opening (0, " + formatNumber(out.joint_angle_deg) + ") deg");
  out.work_angle_deg = w * 180 / M_PI;
  const double tau = p["travel_angle_deg"].get<double>() * M_PI / 180;
  out.travel_angle_deg = tau * 180 / M_PI;
  const bool reverse = p["reverse"].get<bool>();
  const Vector3d t = reverse ? Vector3d(-d) : d;
  out.travel_direction = t;
  const Vector3d a = torchAxis(corner, t, w, tau);
  out.torch_axis = a;
  const Eigen::Quaterniond q = toolOrientation(a, t);

  // Root from the given point, measured along d (its projection keeps the
  // start where the inspection put it even if the direction was refined).
  const Vector3d start = reverse ? Vector3d(in.root_point + in.length_mm * d) : in.root_point;
  const double standoff = p["standoff_mm"].get<double>(), spacing = p["pose_spacing_mm"].get<double>();
  const int steps = spacing > 0 ? std::max(1, int(std::ceil(in.length_mm / spacing - 1e-9))) : 1;
  for (int k = 0; k <= steps; ++k) {
    PlanPose pose;
    pose.p = start + (in.length_mm * k / steps) * t + standoff * a;
    pose.q = q;
    out.poses.push_back(pose);
  }
  out.approach = out.poses.front();
  out.approach.p += p["approach_mm"].get<double>() * a;
  out.retreat = out.poses.back();
  out.retreat.p += p["retreat_mm"].get<double>() * a;
  return out;
}

Plan filletSeamPlan(const FilletSeamPath& path, const json& params, const Eigen::Isometry3d& frame_T_input,
                    const std::string& frame_name, const std::string& weld_id) {
  const json p = validateParams(filletSeamDecl(), params.is_null() ? json::object() : params, "fillet seam");
  Plan plan;
  plan.frame_name = frame_name;
  plan.tool_name = "torch";
  PlanWeld w;
  w.id = weld_id;
  w.process = WeldProcess::Arc;
  w.speed_mm_s = p["speed_mm_s"].get<double>();
  const Eigen::Quaterniond r(frame_T_input.linear());
  for (const auto& pose : path.poses) {
    PlanPose q;
    q.p = frame_T_input * pose.p;
    q.q = (r * pose.q).normalized();
    w.poses.push_back(q);
  }
  plan.welds.push_back(std::move(w));
  return plan;
}

}  // namespace wb
