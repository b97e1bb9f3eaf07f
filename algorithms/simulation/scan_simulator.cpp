#include "algorithms/simulation/scan_simulator.h"
#include "algorithms/core/json_output.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "algorithms/simulation/sim_scene.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wb {

using sim::Vector3d;

namespace sim {

// ---- small helpers shared by the shapes ---------------------------------------------------------------------------

nlohmann::json jvec(const Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json jmatrix(const Eigen::Matrix4d& m) { return matrix4Json(m); }

nlohmann::json ScanFrame::jpoint(const Vector3d& p) const { return jvec(point(p)); }
nlohmann::json ScanFrame::jdir(const Vector3d& v) const { return jvec(dir(v).normalized()); }
nlohmann::json ScanFrame::jplane(const Vector3d& n, const Vector3d& p) const {
  const Vector3d ns = dir(n).normalized(), ps = point(p);
  return nlohmann::json::array({ns.x(), ns.y(), ns.z(), -ns.dot(ps)});
}
nlohmann::json ScanFrame::jline(const Vector3d& p, const Vector3d& d) const {
  return {{"point", jpoint(p)}, {"direction", jdir(d)}};
}

int ShapeBuild::addLabel(const std::string& name) {
  labels.push_back(name);
  return static_cast<int>(labels.size()) - 1;
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

// SplitMix64 finaliser: decorrelates the streams derived from one seed.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<double> parseNumberList(const std::string& text, const std::string& source, const std::string& key) {
  std::vector<double> out;
  std::string item;
  std::stringstream ss(text);
  std::size_t offset = 0;
  while (std::getline(ss, item, ',')) {
    const std::size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    const std::string trimmed = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    double v = 0;  // as the files read numbers: no hex
    if (!parseNumberText(trimmed, v) || !std::isfinite(v))
      throwInput(source, key + " '" + text + "' at character " + std::to_string(offset + 1) +
                             ": expected a number, got '" + trimmed + "'");
    out.push_back(v);
    offset += item.size() + 1;
  }
  return out;
}

void badCombination(const std::string& source, const std::string& problem) { throwInput(source, problem); }

namespace {

const std::vector<ShapeInfo>& shapes() {
  // Per-shape camera defaults: the T-joint and the saddle are seen obliquely
  // so that both of their surfaces face the camera; meshes, cone blocks and
  // grooves from above, as the papers' cameras look at them.
  static const std::vector<ShapeInfo> s = {
      {"tjoint", {400, 45, 0, 0}, tjointParams, buildTJoint},
      {"mesh", {400, 0, 0, 25}, meshParams, buildMesh},
      {"cones", {400, 0, 0, 0}, conesParams, buildCones},
      {"saddle", {400, 35, 30, 0}, saddleParams, buildSaddle},
      {"vgroove", {400, 0, 0, 0}, vgrooveParams, buildVGroove},
      {"pipe", {400, 35, 30, 0}, pipeParams, buildPipe},
      {"narrow-seam", {400, 0, 90, 0}, narrowSeamParams, buildNarrowSeam},
      {"curved-vgroove", {400, 0, 90, 0}, curvedVGrooveParams, buildCurvedVGroove},
  };
  return s;
}

// The scan options every shape shares, declared once; only their defaults
// depend on the shape.
std::vector<ParamDecl> commonParams(const ViewDefaults& v) {
  return {
      Param::integer("seed")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Seed"))
          .range(0, 9007199254740992.0)
          .byDefault(1)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Random seed: the same seed gives the same scan.")),
      Param::real("noise_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Range noise"))
          .unit("mm")
          .range(0, 5)
          .step(0.01)
          .byDefault(0.03)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Standard deviation of the Gaussian noise along each viewing ray.")),
      Param::real("outlier_fraction")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Outlier fraction"))
          .range(0, 0.5)
          .step(0.001)
          .byDefault(0.01)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Fraction of the returns moved along their ray, in front of or behind the surface "
                                  "(a tenth of them far away).")),
      Param::real("spacing_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Point spacing"))
          .unit("mm")
          .range(0.01, 20)
          .step(0.01)
          .byDefault(0.15)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Pixel footprint at the working distance (the papers' scanners: "
                                  "0.1-0.2 mm).")),
      Param::real("distance_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Working distance"))
          .unit("mm")
          .range(50, 5000)
          .step(10)
          .byDefault(v.distance_mm)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Distance from the camera to the point it looks at.")),
      Param::real("fov_width_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Field of view width"))
          .unit("mm")
          .range(0, 5000)
          .step(10)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Width of the image at the working distance (along the image rows); 0 = fit the "
                                  "part.")),
      Param::real("fov_height_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Field of view height"))
          .unit("mm")
          .range(0, 5000)
          .step(10)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Height of the image at the working distance (along the image columns); 0 = fit "
                                  "the part.")),
      Param::real("view_tilt_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "View tilt"))
          .unit("deg")
          .range(0, 80)
          .step(1)
          .byDefault(v.tilt_deg)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Angle between the optical axis and the part's vertical.")),
      Param::real("view_azimuth_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "View azimuth"))
          .unit("deg")
          .range(-360, 360)
          .step(5)
          .byDefault(v.azimuth_deg)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Direction (from the part's +x, about its +z) from which the tilted camera looks.")),
      Param::boolean("background")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Table"))
          .byDefault(true)
          .help(QT_TRANSLATE_NOOP("wb::Params", "A table plane below the part.")),
      Param::real("table_gap_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Table gap"))
          .unit("mm")
          .range(0, 1000)
          .step(1)
          .byDefault(v.table_gap_mm)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Gap between the part's underside and the table (a fixture, support blocks).")),
      Param::boolean("random_pose")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Random pose"))
          .byDefault(false)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Give the scan in the camera frame of a randomly rolled, slightly jittered camera "
                                  "instead of the part frame.")),
      Param::boolean("dropout")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Incidence dropout"))
          .byDefault(true)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Keep a return with probability cos(incidence)^power and none beyond the maximum "
                                  "incidence.")),
      Param::real("dropout_power")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Dropout power"))
          .range(0, 20)
          .step(0.1)
          .byDefault(1)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Exponent of cos(incidence) in the probability of keeping a return.")),
      Param::real("max_incidence_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum incidence"))
          .unit("deg")
          .range(0, 90, Bound::Exclusive)
          .step(1)
          .byDefault(80)
          .help(QT_TRANSLATE_NOOP("wb::Params", "No return where the ray meets the surface more obliquely than this.")),
  };
}

const ShapeInfo& shapeInfo(const std::string& shape) {
  for (const auto& s : shapes())
    if (shape == s.name) return s;
  std::string known;
  for (const auto& s : shapes()) known += (known.empty() ? "" : ", ") + std::string(s.name);
  throwInput("simulate", "unknown shape '" + shape + "' (known shapes: " + known + ")");
}

}  // namespace

double NormalSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - uniform01(rng_);  // (0, 1]
  const double u2 = uniform01(rng_);
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2 * M_PI * u2);
}

RangeModel::RangeModel(const nlohmann::json& p)
    : noise(p["noise_mm"].get<double>()),
      outlier_fraction(p["outlier_fraction"].get<double>()),
      power(p["dropout_power"].get<double>()),
      cos_max(std::cos(p["max_incidence_deg"].get<double>() * M_PI / 180)),
      dropout(p["dropout"].get<bool>()) {}

bool RangeModel::sample(const Ray& ray, const Hit& hit, std::mt19937_64& rng, NormalSource& normal, double& t,
                        bool& outlier) const {
  const double cosi = -ray.d.dot(hit.n);
  if (cosi <= 0) return false;  // grazing or numerically back-facing
  if (dropout) {
    if (cosi < cos_max) return false;
    const double keep = power == 1 ? cosi : std::pow(cosi, power);
    if (uniform01(rng) >= keep) return false;
  }
  t = hit.t;
  outlier = false;
  if (noise > 0) t += noise * normal.next();
  if (outlier_fraction > 0 && uniform01(rng) < outlier_fraction) {
    outlier = true;
    if (uniform01(rng) < 0.1) {
      t = hit.t * uniform(rng, 0.3, 1.3);
    } else {
      const double offset = uniform(rng, 0.5, 15);
      t = hit.t + (uniform01(rng) < 0.5 ? -offset : offset);
    }
  }
  return true;
}

PreparedScene prepareScene(const std::string& shape, const nlohmann::json& params) {
  PreparedScene s;
  s.shape = shape;
  s.source = "simulate " + shape;
  const std::string& source = s.source;
  const StageDecl& decl = simulatorDecl(shape);
  // A null JSON (as `{}` makes) means "all defaults".
  s.params = validateParams(decl, params.is_null() ? nlohmann::json::object() : params, "simulate");
  const nlohmann::json& p = s.params;
  const auto& info = shapeInfo(shape);
  s.seed = p["seed"].get<std::uint64_t>();
  const std::uint64_t seed = s.seed;

  std::mt19937_64 scene_rng(mixSeed(seed, 0x5CE4E));
  s.build = info.build(p, scene_rng, source);
  ShapeBuild& build = s.build;
  if (p["background"].get<bool>()) {
    s.table_label = build.addLabel("table");
    // Large enough to fill every view; 10 mm thick. First, because most rays
    // end on it and a near first hit lets the other solids give up early.
    build.scene.primitives.insert(
        build.scene.primitives.begin(),
        makeBox(s.table_label, Vector3d(build.target.x(), build.target.y(), build.table_z - 5),
                Eigen::Matrix3d::Identity(), Vector3d(5000, 5000, 5)));
  }

  // ---- camera ----
  const double distance = p["distance_mm"].get<double>();
  double tilt = p["view_tilt_deg"].get<double>() * M_PI / 180;
  double azimuth = p["view_azimuth_deg"].get<double>() * M_PI / 180;
  Vector3d target = build.target;
  double roll = 0;
  const bool random_pose = p["random_pose"].get<bool>();
  std::mt19937_64 pose_rng(mixSeed(seed, 0x9053));
  if (random_pose) {
    // Jitter the view a little (the part stays seen from the same side) and
    // roll the camera freely about its optical axis.
    tilt = std::clamp(tilt + uniform(pose_rng, -5, 5) * M_PI / 180, 0.0, 85 * M_PI / 180);
    azimuth += uniform(pose_rng, -10, 10) * M_PI / 180;
    target += Vector3d(uniform(pose_rng, -5, 5), uniform(pose_rng, -5, 5), uniform(pose_rng, -2, 2));
    roll = uniform(pose_rng, 0, 2 * M_PI);
  }
  if (distance <= build.radius + 5)
    throwInput(source, "distance_mm = " + formatNumber(distance) +
                           " puts the camera inside or next to the part: "
                           "it must be more than " +
                           formatNumber(build.radius + 5) + " mm");
  const Vector3d to_camera(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
  const Vector3d centre = target + distance * to_camera;
  const Vector3d zc = -to_camera;
  Vector3d xc(-std::sin(azimuth), std::cos(azimuth), 0);
  Vector3d yc = zc.cross(xc);
  {
    const Vector3d xr = std::cos(roll) * xc + std::sin(roll) * yc;
    yc = zc.cross(xr);
    xc = xr;
  }
  s.part_T_camera.linear().col(0) = xc;
  s.part_T_camera.linear().col(1) = yc;
  s.part_T_camera.linear().col(2) = zc;
  s.part_T_camera.translation() = centre;
  const double spacing = p["spacing_mm"].get<double>();
  const double fov_w = p["fov_width_mm"].get<double>() > 0 ? p["fov_width_mm"].get<double>() : build.fov_width;
  const double fov_h = p["fov_height_mm"].get<double>() > 0 ? p["fov_height_mm"].get<double>() : build.fov_height;
  s.width = std::max(1, static_cast<int>(std::lround(fov_w / spacing)));
  s.height = std::max(1, static_cast<int>(std::lround(fov_h / spacing)));
  if (double(s.width) * double(s.height) > 60e6)
    throwInput(source, "the image would have " + formatNumber(double(s.width) * s.height) +
                           " rays (more than 60 million): use a larger spacing_mm or a smaller field of view");
  s.focal = distance / spacing;
  s.depth_limit = 3 * distance;
  if (random_pose) s.scan_T_part = s.part_T_camera.inverse();
  return s;
}

}  // namespace sim

std::vector<std::string> simulatorShapes() {
  std::vector<std::string> out;
  for (const auto& s : sim::shapes()) out.push_back(s.name);
  return out;
}

const StageDecl& simulatorDecl(const std::string& shape) {
  static const std::map<std::string, StageDecl> decls = [] {
    std::map<std::string, StageDecl> m;
    for (const auto& s : sim::shapes()) {
      StageDecl d;
      d.type = s.name;
      d.label = QT_TRANSLATE_NOOP("wb::Params", "Simulated scan");
      d.help = QT_TRANSLATE_NOOP("wb::Params",
                                 "A deterministic scan of an analytic part, seen from one camera, with its ground "
                                 "truth.");
      d.params = sim::commonParams(s.view);
      for (auto& p : s.params()) d.params.push_back(std::move(p));
      m.emplace(s.name, std::move(d));
    }
    return m;
  }();
  const auto& info = sim::shapeInfo(shape);  // throws for an unknown shape
  return decls.at(info.name);
}

SimulatedScan simulate(const std::string& shape, const nlohmann::json& params, Progress& progress) {
  using namespace sim;
  progress.setStep("building the part");
  PreparedScene scene = prepareScene(shape, params);
  const nlohmann::json& p = scene.params;
  const std::uint64_t seed = scene.seed;
  const ShapeBuild& build = scene.build;
  const bool background = scene.table_label >= 0;
  ScanFrame frame;
  frame.scan_T_part = scene.scan_T_part;
  const Eigen::Isometry3d& scan_T_part = frame.scan_T_part;
  const Vector3d centre = scene.part_T_camera.translation();
  const Vector3d zc = scene.part_T_camera.linear().col(2);

  // ---- ray cast, one image row per task; each row has its own random stream ----
  const RangeModel range(p);
  const double depth_limit = scene.depth_limit;
  const int W = scene.width, H = scene.height;
  const double focal = scene.focal;
  const Eigen::Matrix3d R = scene.part_T_camera.linear();
  // Blocks of rows are cast in parallel into their own buffers and joined in
  // row order afterwards (an ordered section would make threads wait on each
  // other, which is ruinous when the cores are shared).
  constexpr int kRowsPerBlock = 16;
  const int blocks = (H + kRowsPerBlock - 1) / kRowsPerBlock;
  std::vector<std::vector<pcl::PointXYZ>> block_points(blocks);
  std::vector<std::vector<int>> block_labels(blocks);
  int blocks_done = 0;
  bool cancelled = false;
  progress.setStep("casting rays");

#pragma omp parallel for schedule(dynamic, 1)
  for (int blk = 0; blk < blocks; ++blk) {
    bool skip;
#pragma omp atomic read
    skip = cancelled;
    if (skip) continue;
    auto& pts = block_points[blk];
    auto& labs = block_labels[blk];
    const int v_end = std::min(H, (blk + 1) * kRowsPerBlock);
    pts.reserve(static_cast<std::size_t>(v_end - blk * kRowsPerBlock) * W);  // no regrowth; pages touched as used
    labs.reserve(pts.capacity());
    for (int v = blk * kRowsPerBlock; v < v_end; ++v) {
      std::mt19937_64 rng(mixSeed(seed, 0x10000 + static_cast<std::uint64_t>(v)));
      NormalSource normal(rng);
      const double yv = (v + 0.5 - 0.5 * H) / focal;
      for (int u = 0; u < W; ++u) {
        const double xu = (u + 0.5 - 0.5 * W) / focal;
        const Ray ray{centre, (R * Vector3d(xu, yv, 1)).normalized()};
        Hit hit;
        if (!build.scene.intersect(ray, depth_limit, hit)) continue;
        double t = 0;
        bool outlier = false;
        if (!range.sample(ray, hit, rng, normal, t, outlier)) continue;
        const int label = outlier ? -1 : hit.label;
        const Vector3d x = scan_T_part * (centre + t * ray.d);
        pts.emplace_back(static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z()));
        labs.push_back(label);
      }
    }
    int done;
#pragma omp atomic capture
    done = ++blocks_done;
#ifdef _OPENMP
    const bool master = omp_get_thread_num() == 0;
#else
    const bool master = true;
#endif
    if (master) {  // Progress need not be thread-safe: only one thread talks to it
      progress.setProgress(0.9 * done / blocks);
      if (progress.isCancelled()) {
#pragma omp atomic write
        cancelled = true;
      }
    }
  }
  if (cancelled || progress.isCancelled()) throw Cancelled();

  std::size_t total = 0, outliers = 0;
  for (const auto& b : block_points) total += b.size();
  auto cloud = std::make_shared<Cloud>();
  SimulatedScan out;
  auto& cloud_points = cloud->points->points;
  cloud_points.reserve(total);
  out.labels.reserve(total);
  for (int blk = 0; blk < blocks; ++blk) {
    cloud_points.insert(cloud_points.end(), block_points[blk].begin(), block_points[blk].end());
    out.labels.insert(out.labels.end(), block_labels[blk].begin(), block_labels[blk].end());
    for (int l : block_labels[blk]) outliers += l < 0;
    std::vector<pcl::PointXYZ>().swap(block_points[blk]);
    std::vector<int>().swap(block_labels[blk]);
  }
  cloud->points->width = static_cast<std::uint32_t>(total);
  cloud->points->height = 1;
  cloud->points->is_dense = true;
  cloud->source = "simulated " + shape + " (seed " + std::to_string(seed) + ")";
  out.cloud = cloud;

  // ---- truth ----
  nlohmann::json truth = build.truth(frame);
  truth["shape"] = shape;
  truth["options"] = p;
  truth["camera_T_part"] = jmatrix(scan_T_part.matrix());
  truth["viewpoint"] = frame.jpoint(centre);
  truth["optical_axis"] = frame.jdir(zc);
  truth["image_size"] = {W, H};
  truth["focal_px"] = focal;
  truth["points"] = total;
  truth["outliers"] = outliers;
  truth["labels"] = build.labels;
  if (background) truth["table_plane"] = frame.jplane(Vector3d::UnitZ(), Vector3d(0, 0, build.table_z));
  out.truth = std::move(truth);
  progress.setProgress(1.0);
  return out;
}

}  // namespace wb
