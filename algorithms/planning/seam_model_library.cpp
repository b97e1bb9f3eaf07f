#include "algorithms/planning/seam_model_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/planning/fillet_seam_planner.h"
#include "algorithms/planning/plan_reader.h"
#include "algorithms/planning/torch_frame.h"
#include "algorithms/planning/trajectory/bspline.h"

namespace wb {
namespace {

using Eigen::Vector3d;
using nlohmann::json;

constexpr double kBSplineSampleMm = 0.5;
constexpr double kDefaultSpeedMmS = 10;

json vec(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

std::vector<Vector3d> pointList(const PlanReader& r, const json& v, const std::string& path) {
  if (!v.is_array()) r.fail(path, "expected an array of [x, y, z]");
  std::vector<Vector3d> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    const auto p = r.numbers(v[i], at, 3);
    for (double c : p)
      if (std::abs(c) > kMaxCoordinateMm) r.fail(at, formatNumber(c) + " mm is beyond 100 m (units must be mm)");
    out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

// Consecutive repeats would give zero-length segments (no tangent).
std::vector<Vector3d> withoutRepeats(const std::vector<Vector3d>& in) {
  std::vector<Vector3d> out;
  for (const auto& p : in)
    if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
  return out;
}

SeamModel parseModel(const PlanReader& r, const json& m, const std::string& at) {
  if (!m.is_object()) r.fail(at, "expected an object with \"name\" and \"points\" or \"bspline\"");
  r.onlyKeys(m, at,
             {"name", "closed", "points", "bspline", "approach", "process", "speed_mm_s", "poses", "description"});
  SeamModel model;
  model.name = r.text(r.member(m, at, "name", "the model's name"), at + ".name");
  if (model.name.empty()) r.fail(at + ".name", "empty name");
  const std::string here = at + " \"" + model.name + "\"";
  if (m.contains("closed")) {
    if (!m["closed"].is_boolean()) r.fail(here + ": closed", "expected true or false, got " + m["closed"].dump());
    model.closed = m["closed"].get<bool>();
  }
  if (m.contains("points") == m.contains("bspline"))
    r.fail(here, "give the seam as \"points\" or as \"bspline\", one of them");
  if (m.contains("points")) {
    model.points = withoutRepeats(pointList(r, m["points"], here + ": points"));
  } else {
    const json& b = m["bspline"];
    const std::string bat = here + ": bspline";
    if (!b.is_object()) r.fail(bat, "expected {\"degree\": 3, \"control_points\": [[x, y, z], ...]}");
    r.onlyKeys(b, bat, {"degree", "control_points"});
    const int degree = b.contains("degree") ? r.integer(b["degree"], bat + ".degree", 1, 5) : 3;
    const auto control = pointList(r, r.member(b, bat, "control_points", "[[x, y, z], ...]"), bat + ".control_points");
    if (int(control.size()) < degree + 1)
      r.fail(bat + ".control_points", std::to_string(control.size()) + " control points; a degree-" +
                                          std::to_string(degree) + " B-spline needs at least " +
                                          std::to_string(degree + 1));
    const traj::BSpline curve(control, degree, model.closed);
    const double length = curve.length();
    if (!(length > 0)) r.fail(bat, "the curve has no length");
    const auto n = std::size_t(std::ceil(length / kBSplineSampleMm)) + 1;
    model.points = traj::sampleEqualArcLength(curve, std::min<std::size_t>(n, 200000));
    model.bspline = {{"degree", degree}, {"control_points", b["control_points"]}};
  }
  if (model.points.size() < 2) r.fail(here + ": points", "fewer than 2 distinct points (a seam needs a length)");
  if (model.closed && model.points.size() < 3) r.fail(here + ": points", "a closed seam needs at least 3 points");
  if (m.contains("approach")) {
    const auto a = r.numbers(m["approach"], here + ": approach", 3);
    model.approach = Vector3d(a[0], a[1], a[2]);
    if (model.approach.norm() < 1e-9) r.fail(here + ": approach", "zero vector (the tool's Z towards the work)");
    model.approach.normalize();
  }
  if (m.contains("process")) {
    const std::string p = r.text(m["process"], here + ": process");
    if (p == "spot")
      model.process = WeldProcess::Spot;
    else if (p != "arc")
      r.fail(here + ": process", "unknown process '" + p + "' (expected arc or spot)");
  }
  if (m.contains("speed_mm_s")) {
    model.speed_mm_s = r.number(m["speed_mm_s"], here + ": speed_mm_s");
    if (model.speed_mm_s <= 0) r.fail(here + ": speed_mm_s", formatNumber(model.speed_mm_s) + " must be > 0");
  }
  if (m.contains("poses")) {
    if (!m["poses"].is_array()) r.fail(here + ": poses", "expected an array of {\"p\", \"q\"}");
    for (std::size_t k = 0; k < m["poses"].size(); ++k)
      model.poses.push_back(r.pose(m["poses"][k], here + ": poses[" + std::to_string(k) + "]"));
    if (model.process == WeldProcess::Arc && model.poses.size() < 2)
      r.fail(here + ": poses", "an arc weld needs at least 2 poses, got " + std::to_string(model.poses.size()));
  }
  return model;
}

void addModels(const std::string& text, const std::string& source, std::vector<SeamModel>& models,
               std::map<std::string, std::string>& where) {
  const PlanReader r(source);
  const json j = parseJson(text, source);
  if (!j.is_object()) r.fail("", "a model library must be a JSON object with \"models\"");
  auto add = [&](SeamModel m, const std::string& at) {
    if (auto it = where.find(m.name); it != where.end())
      r.fail(at + " \"" + m.name + "\"", "the name is used twice (also " + it->second + ")");
    where[m.name] = source + ": " + at;
    models.push_back(std::move(m));
  };
  if (!j.contains("models")) {  // a file holding one model
    add(parseModel(r, j, "model"), "model");
    return;
  }
  r.onlyKeys(j, "", {"version", "units", "models", "name", "description"});
  if (j.contains("units") && r.text(j["units"], "units") != "mm")
    r.fail("units", "'" + j["units"].get<std::string>() + "' is not supported (model seams are in mm)");
  if (j.contains("version") && r.integer(j["version"], "version", 1, 1000) != 1)
    r.fail("version", j["version"].dump() + " is not a version this build reads (1)");
  const json& list = j["models"];
  if (!list.is_array()) r.fail("models", "expected an array of models");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "models[" + std::to_string(i) + "]";
    add(parseModel(r, list[i], at), at);
  }
}

}  // namespace

double SeamModel::length() const {
  double s = 0;
  for (std::size_t i = 1; i < points.size(); ++i) s += (points[i] - points[i - 1]).norm();
  if (closed && points.size() > 2) s += (points.front() - points.back()).norm();
  return s;
}

const SeamModel* SeamModelLibrary::find(const std::string& name) const {
  for (const auto& m : models)
    if (m.name == name) return &m;
  return nullptr;
}

SeamModelLibrary parseSeamModelLibrary(const std::string& text, const std::string& source) {
  SeamModelLibrary lib;
  lib.source = source;
  std::map<std::string, std::string> where;
  addModels(text, source, lib.models, where);
  if (lib.models.empty()) throwInput(source, "models: the library has no models");
  return lib;
}

SeamModelLibrary loadSeamModelLibrary(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return parseSeamModelLibrary(readFile(path), path);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(path, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
  if (ec) throwInput(path, "cannot list the folder (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  SeamModelLibrary lib;
  lib.source = path;
  std::map<std::string, std::string> where;
  for (const auto& f : files) addModels(readFile(f), f, lib.models, where);
  if (lib.models.empty()) throwInput(path, "the folder holds no models (*.json)");
  return lib;
}

json seamModelToJson(const SeamModel& m) {
  json o = {{"name", m.name}, {"closed", m.closed}};
  if (!m.bspline.is_null()) {
    o["bspline"] = m.bspline;
  } else {
    json pts = json::array();
    for (const auto& p : m.points) pts.push_back(vec(p));
    o["points"] = pts;
  }
  o["approach"] = vec(m.approach);
  o["process"] = weldProcessName(m.process);
  o["speed_mm_s"] = m.speed_mm_s;
  if (!m.poses.empty()) {
    json poses = json::array();
    for (const auto& p : m.poses) {
      json pose = {{"p", vec(p.p)}, {"q", {p.q.w(), p.q.x(), p.q.y(), p.q.z()}}};
      if (p.v > 0) pose["v"] = p.v;
      poses.push_back(pose);
    }
    o["poses"] = poses;
  }
  return o;
}

json seamModelLibraryToJson(const SeamModelLibrary& library) {
  json models = json::array();
  for (const auto& m : library.models) models.push_back(seamModelToJson(m));
  return {{"version", 1}, {"units", "mm"}, {"models", models}};
}

const StageDecl& seamModelFromPlanDecl() {
  static const StageDecl d{
      "seam_model_from_plan",
      QT_TRANSLATE_NOOP("wb::Params", "Model seam from a plan"),
      QT_TRANSLATE_NOOP("wb::Params", "A library model made from an earlier plan's first arc weld."),
      {Param::from(filletSeamDecl().at("standoff_mm"))
           .byDefault(0.0)
           .help(QT_TRANSLATE_NOOP("wb::Params",
                                   "How far the plan's tool centre point is from the seam, up the torch axis: the "
                                   "model's seam is that far along the tool's Z from each pose."))}};
  return d;
}

SeamModel seamModelFromPlan(const Plan& plan, const std::string& name, double standoff_mm) {
  const std::string source = plan.source.empty() ? "plan" : plan.source;
  if (name.empty()) throwInput(source, "the model needs a name");
  for (const auto& w : plan.welds) {
    if (w.process != WeldProcess::Arc) continue;
    SeamModel m;
    m.name = name;
    m.process = WeldProcess::Arc;
    m.speed_mm_s = w.speed_mm_s > 0 ? w.speed_mm_s : kDefaultSpeedMmS;
    m.poses = w.poses;
    for (const auto& p : w.poses) m.points.push_back(p.p + standoff_mm * (p.q * Vector3d::UnitZ()));
    m.points = withoutRepeats(m.points);
    if (m.points.size() < 2) throwInput(source, "weld " + w.id + ": its poses do not span a seam");
    m.approach = (w.poses.front().q * Vector3d::UnitZ()).normalized();
    return m;
  }
  throwInput(source, "the plan has no arc weld to make a model seam of");
}

SeamModel seamModelFromPoints(const std::vector<Vector3d>& points, const std::string& name, const std::string& source) {
  if (name.empty()) throwInput(source, "the model needs a name");
  SeamModel m;
  m.name = name;
  m.points = withoutRepeats(points);
  if (m.points.size() < 2) throwInput(source, "fewer than 2 distinct points (a seam needs a length)");
  const double mean = m.length() / double(m.points.size() - 1);
  if (m.points.size() > 3 && (m.points.front() - m.points.back()).norm() < 1.5 * mean) {
    m.closed = true;
    if ((m.points.front() - m.points.back()).norm() < 1e-6) m.points.pop_back();
  }
  return m;
}

std::vector<PlanPose> seamModelPoses(const SeamModel& m) {
  if (!m.poses.empty()) return m.poses;
  std::vector<PlanPose> out;
  const std::size_t n = m.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    // The travel direction: the central difference (one-sided at an open end).
    const std::size_t a = (i == 0 ? (m.closed ? n - 1 : 0) : i - 1);
    const std::size_t b = (i + 1 == n ? (m.closed ? 0 : n - 1) : i + 1);
    Vector3d t = m.points[b] - m.points[a];
    if (t.norm() < 1e-12) t = Vector3d::UnitX();
    PlanPose p;
    p.p = m.points[i];
    p.q = toolOrientation(-m.approach, t.normalized());
    out.push_back(p);
  }
  if (m.closed && !out.empty()) out.push_back(out.front());  // once round, back to the start
  return out;
}

}  // namespace wb
