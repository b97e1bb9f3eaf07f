#include "algorithms/simulation/frame_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/simulation/scan_simulator.h"
#include "algorithms/simulation/sim_scene.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wb {

using sim::Vector3d;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// Grey value of a white, fully lit Lambertian surface at exposure 1: a plate
// facing the lamp comes out near the papers' normal grey expectation (120-180).
constexpr double kGain = 180;

std::vector<ParamDecl> renderParams() {
  return {
      Param::real("exposure")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Exposure"))
          .range(0.01, 50, Bound::Exclusive)
          .step(0.1)
          .byDefault(1)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Exposure relative to a normal capture (seed 004's high grey-expectation capture "
                                  "is about 2-2.5: the plates saturate, the seam stays dark).")),
      Param::real("light_offset_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Lamp offset"))
          .unit("mm")
          .range(0, 2000)
          .step(10)
          .byDefault(120)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Distance of the point lamp from the camera centre, towards the image's top left.")),
      Param::real("ambient")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Ambient light"))
          .range(0, 1)
          .step(0.01)
          .byDefault(0.12)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Share of the light that reaches every surface, shadowed or not.")),
      Param::real("specular")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Specular strength"))
          .range(0, 10)
          .step(0.1)
          .byDefault(0.5)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Height of the Blinn-Phong lobe on the metal (pipes, plates, beads).")),
      Param::real("shininess")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Shininess"))
          .range(1, 5000)
          .step(5)
          .byDefault(60)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Blinn-Phong exponent: higher is a smaller, sharper highlight.")),
      Param::real("texture")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Texture"))
          .range(0, 1)
          .step(0.01)
          .byDefault(0.15)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Amplitude of the albedo's noise texture (mill scale, stains).")),
      Param::real("scratches")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Scratches"))
          .range(0, 1)
          .step(0.05)
          .byDefault(0.3)
          .help(
              QT_TRANSLATE_NOOP("wb::Params", "Density and contrast of brushing streaks and scratches on the metal.")),
      Param::real("seam_contrast")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Seam contrast"))
          .range(-1, 1)
          .step(0.05)
          .byDefault(0.8)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "How much darker the seam band is than the metal beside it (negative: brighter, "
                                  "a polished bead).")),
      Param::boolean("shadows")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Shadows"))
          .byDefault(true)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Cast shadows from the lamp.")),
      Param::real("vignetting")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Vignetting"))
          .range(0, 1)
          .step(0.05)
          .byDefault(0.3)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Share of the brightness lost at the image corners.")),
      Param::real("read_noise")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Read noise"))
          .unit("DN")
          .range(0, 50)
          .step(0.5)
          .byDefault(1.5)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Standard deviation of the Gaussian noise added to every pixel.")),
      Param::real("shot_noise")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Shot noise"))
          .unit("DN")
          .range(0, 20)
          .step(0.1)
          .byDefault(0.4)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Variance of the photon noise per grey value (variance = this x value).")),
      Param::real("motion_blur_px")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Motion blur"))
          .unit("px")
          .range(0, 100)
          .step(1)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Length of the motion blur during the exposure; 0 = none.")),
      Param::real("motion_blur_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Motion blur direction"))
          .unit("deg")
          .range(-180, 180)
          .step(5)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params", "Direction of the motion in the image, from +u towards +v.")),
      Param::integer("clutter_objects")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Clutter objects"))
          .range(0, 50)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Clamps and fixtures painted into the image (bars with a bolt head, and round "
                                  "fixtures), each with its cast shadow; about half lie across the seam and hide it "
                                  "there (labelled background). The organised cloud does not see them.")),
      Param::integer("clutter_spatter")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Spatter dots"))
          .range(0, 20000)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Bright and dark spatter dots (1-3 px) painted into the image, most of them near "
                                  "the seam; the labels under them do not change.")),
      Param::integer("clutter_glare")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Glare spots"))
          .range(0, 50)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Elongated bright reflections added to the image (up to saturation); the labels "
                                  "under them do not change.")),
      Param::integer("clutter_cables")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Cables"))
          .range(0, 20)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Dark curved cables or hoses (4-16 px thick) painted across the image, a seam-like "
                                  "distractor; they hide what lies under them (labelled background).")),
      Param::real("distortion_k1")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Radial distortion k1"))
          .range(-1, 1)
          .step(0.01)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "OpenCV's k1 of the frame's lens (written to the YAML); 0 = an ideal pinhole, as "
                                  "the scan's camera.")),
      Param::real("distortion_k2")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Radial distortion k2"))
          .range(-1, 1)
          .step(0.01)
          .byDefault(0)
          .help(QT_TRANSLATE_NOOP("wb::Params", "OpenCV's k2 of the frame's lens.")),
      Param::real("baseline_mm")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Stereo baseline"))
          .unit("mm")
          .range(1, 2000, Bound::Exclusive)
          .step(5)
          .byDefault(80)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Distance between the two cameras of a stereo pair, placed either side of the "
                                  "scan's camera along its x axis.")),
      Param::real("toe_in_deg")
          .label(QT_TRANSLATE_NOOP("wb::Params", "Stereo toe-in"))
          .unit("deg")
          .range(-30, 30)
          .step(0.5)
          .byDefault(6)
          .help(QT_TRANSLATE_NOOP("wb::Params",
                                  "Angle by which the two cameras of a pair turn towards each other (half each).")),
  };
}

// ---- texture: hashed lattice noise fixed to the part ----------------------------------------------------------------

inline std::uint64_t hash4(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t seed) {
  std::uint64_t h = seed ^ (static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull);
  h ^= static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

inline double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

// Value noise in [0, 1): trilinear with smoothstep weights over a unit lattice.
double valueNoise(double x, double y, double z, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy), iz = static_cast<std::int64_t>(fz);
  double tx = x - fx, ty = y - fy, tz = z - fz;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  tz = tz * tz * (3 - 2 * tz);
  double c[2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy) {
      const double a = unit(hash4(ix, iy + dy, iz + dz, seed)), b = unit(hash4(ix + 1, iy + dy, iz + dz, seed));
      c[dz][dy] = a + (b - a) * tx;
    }
  const double c0 = c[0][0] + (c[0][1] - c[0][0]) * ty, c1 = c[1][0] + (c[1][1] - c[1][0]) * ty;
  return c0 + (c1 - c0) * tz;
}

struct Texture {
  double amplitude = 0, scratches = 0;
  std::uint64_t seed = 0;
  Eigen::Matrix3d brush;  // rows: brushing direction first, then two across it

  // Albedo factor at part point p with normal n: blotches at 3 mm and grain at
  // 0.4 mm, brushing streaks (long along the brush, thin across it) and
  // scratches, each a short line in the surface's tangent plane, one per 5 mm
  // cell at most.
  double at(const Vector3d& p, const Vector3d& n) const {
    double f = 1;
    if (amplitude > 0) {
      const double blotch = valueNoise(p.x() / 3, p.y() / 3, p.z() / 3, seed) - 0.5;
      const double grain = valueNoise(p.x() / 0.4, p.y() / 0.4, p.z() / 0.4, seed + 1) - 0.5;
      f += amplitude * (1.4 * blotch + 0.8 * grain);
    }
    if (scratches > 0) {
      const Vector3d q = brush * p;
      f += 0.5 * scratches * (valueNoise(q.x() / 8, q.y() / 0.06, q.z() / 0.06, seed + 2) - 0.5);
      constexpr double kCell = 5;
      const auto cx = static_cast<std::int64_t>(std::floor(p.x() / kCell));
      const auto cy = static_cast<std::int64_t>(std::floor(p.y() / kCell));
      const auto cz = static_cast<std::int64_t>(std::floor(p.z() / kCell));
      std::uint64_t h = hash4(cx, cy, cz, seed + 3);
      auto next = [&h] {
        h = sim::mixSeed(h, 1);
        return unit(h);
      };
      if (next() < scratches) {
        const Vector3d a = kCell * Vector3d(cx + next(), cy + next(), cz + next());
        Vector3d u(next() - 0.5, next() - 0.5, next() - 0.5);
        const double half_len = 1 + 2 * next(), width = 0.02 + 0.04 * next();
        const double bright = next() < 0.7 ? 0.6 : -0.4;  // most scratches catch the light
        u -= u.dot(n) * n;
        if (u.squaredNorm() > 1e-12) {
          u.normalize();
          const Vector3d w = p - a;
          const double along = w.dot(u);
          const double across = (w - along * u - w.dot(n) * n).norm();
          if (std::abs(along) < half_len && across < width) f *= 1 + bright * (1 - across / width);
        }
      }
    }
    return std::max(0.05, f);
  }
};

// ---- the seam band, rasterised per view
// ------------------------------------------------------------------------------

struct BandSample {
  int u;
  float cover;  // share of the pixel the band covers
  float t;      // range of the seam there (mm along the ray)
};

struct SeamView {
  std::vector<Eigen::Vector2d> pixels;
  std::vector<char> visible;
};

struct View {
  Eigen::Isometry3d part_T_camera;
  vision::CameraIntrinsics K;
  std::uint64_t stream = 0;  // random stream base of this camera
};

struct RenderOptions {
  double exposure, light_offset, ambient, specular, shininess, seam_contrast, vignetting, read_noise, shot_noise,
      blur_px, blur_deg;
  bool shadows;
  int clutter_objects, clutter_spatter, clutter_glare, clutter_cables;
  explicit RenderOptions(const nlohmann::json& r)
      : exposure(r["exposure"].get<double>()),
        light_offset(r["light_offset_mm"].get<double>()),
        ambient(r["ambient"].get<double>()),
        specular(r["specular"].get<double>()),
        shininess(r["shininess"].get<double>()),
        seam_contrast(r["seam_contrast"].get<double>()),
        vignetting(r["vignetting"].get<double>()),
        read_noise(r["read_noise"].get<double>()),
        shot_noise(r["shot_noise"].get<double>()),
        blur_px(r["motion_blur_px"].get<double>()),
        blur_deg(r["motion_blur_deg"].get<double>()),
        shadows(r["shadows"].get<bool>()),
        clutter_objects(r["clutter_objects"].get<int>()),
        clutter_spatter(r["clutter_spatter"].get<int>()),
        clutter_glare(r["clutter_glare"].get<int>()),
        clutter_cables(r["clutter_cables"].get<int>()) {}
  bool clutter() const { return clutter_objects + clutter_spatter + clutter_glare + clutter_cables > 0; }
};

vision::CameraIntrinsics intrinsicsOf(const sim::PreparedScene& s, const nlohmann::json& render) {
  vision::CameraIntrinsics K;
  K.K << s.focal, 0, 0.5 * (s.width - 1), 0, s.focal, 0.5 * (s.height - 1), 0, 0, 1;
  K.width = s.width;
  K.height = s.height;
  const double k1 = render["distortion_k1"].get<double>(), k2 = render["distortion_k2"].get<double>();
  if (k1 != 0 || k2 != 0) K.distortion = {k1, k2, 0, 0, 0};
  return K;
}

// Projects every seam point into the view; visible = in front, inside the
// image and not hidden (the first hit towards it is no nearer than 0.05 mm).
std::vector<SeamView> seamViews(const sim::PreparedScene& s, const View& view) {
  std::vector<SeamView> out;
  const Eigen::Isometry3d camera_T_part = view.part_T_camera.inverse();
  const Vector3d centre = view.part_T_camera.translation();
  for (const auto& seam : s.build.seams) {
    SeamView sv;
    for (const Vector3d& p : seam.points) {
      const Vector3d pc = camera_T_part * p;
      const Eigen::Vector2d px = pc.z() > 0 ? view.K.project(pc) : Eigen::Vector2d(-1e9, -1e9);
      bool vis = pc.z() > 0 && px.x() >= -0.5 && px.y() >= -0.5 && px.x() <= view.K.width - 0.5 &&
                 px.y() <= view.K.height - 0.5;
      if (vis) {
        const double dist = (p - centre).norm();
        sim::Hit hit;
        vis = !s.build.scene.intersect(sim::Ray{centre, (p - centre) / dist}, dist - 0.05, hit);
      }
      sv.pixels.push_back(px);
      sv.visible.push_back(vis ? 1 : 0);
    }
    out.push_back(std::move(sv));
  }
  return out;
}

std::vector<std::vector<BandSample>> rasteriseBands(const sim::PreparedScene& s, const View& view,
                                                    const std::vector<SeamView>& views) {
  const int W = view.K.width, H = view.K.height;
  std::vector<std::vector<BandSample>> rows(H);
  const Eigen::Isometry3d camera_T_part = view.part_T_camera.inverse();
  for (std::size_t k = 0; k < s.build.seams.size(); ++k) {
    const auto& seam = s.build.seams[k];
    const auto& sv = views[k];
    for (std::size_t i = 0; i + 1 < seam.points.size(); ++i) {
      if (!sv.visible[i] || !sv.visible[i + 1] || seam.width(i) <= 0) continue;
      const Vector3d c0 = camera_T_part * seam.points[i], c1 = camera_T_part * seam.points[i + 1];
      const Eigen::Vector2d p0 = sv.pixels[i], p1 = sv.pixels[i + 1], d = p1 - p0;
      const double w0 = 0.5 * seam.width(i) * view.K.fx() / c0.z(), w1 = 0.5 * seam.width(i + 1) * view.K.fx() / c1.z();
      const double t0 = c0.norm(), t1 = c1.norm();
      const double reach = std::max(w0, w1) + 1;
      const int u_lo = std::max(0, static_cast<int>(std::floor(std::min(p0.x(), p1.x()) - reach)));
      const int u_hi = std::min(W - 1, static_cast<int>(std::ceil(std::max(p0.x(), p1.x()) + reach)));
      const int v_lo = std::max(0, static_cast<int>(std::floor(std::min(p0.y(), p1.y()) - reach)));
      const int v_hi = std::min(H - 1, static_cast<int>(std::ceil(std::max(p0.y(), p1.y()) + reach)));
      const double dd = d.squaredNorm();
      for (int v = v_lo; v <= v_hi; ++v)
        for (int u = u_lo; u <= u_hi; ++u) {
          const Eigen::Vector2d q(u, v);
          const double a = dd > 0 ? std::clamp((q - p0).dot(d) / dd, 0.0, 1.0) : 0.0;
          const double dist = (q - (p0 + a * d)).norm(), w = w0 + a * (w1 - w0);
          // The pixel as a unit box across the band [-w, w].
          const double cover = std::clamp(std::min(dist + 0.5, w) - std::max(dist - 0.5, -w), 0.0, 1.0);
          if (cover > 0) rows[v].push_back({u, static_cast<float>(cover), static_cast<float>(t0 + a * (t1 - t0))});
        }
    }
  }
  for (auto& row : rows) {
    std::sort(row.begin(), row.end(),
              [](const BandSample& a, const BandSample& b) { return a.u != b.u ? a.u < b.u : a.cover > b.cover; });
    row.erase(std::unique(row.begin(), row.end(), [](const BandSample& a, const BandSample& b) { return a.u == b.u; }),
              row.end());
  }
  return rows;
}

std::vector<std::uint8_t> pixelClasses(const sim::ShapeBuild& b, int table_label) {
  std::vector<std::uint8_t> out(b.labels.size(), static_cast<std::uint8_t>(PixelClass::PlateB));
  for (std::size_t i = 0; i < b.labels.size(); ++i) {
    if (i < b.pixel_classes.size()) {
      out[i] = static_cast<std::uint8_t>(b.pixel_classes[i]);
    } else if (b.labels[i].find("bead") != std::string::npos) {
      out[i] = static_cast<std::uint8_t>(PixelClass::Weld);
    } else if (i == 0) {
      out[i] = static_cast<std::uint8_t>(PixelClass::PlateA);
    }
  }
  if (table_label >= 0) out[table_label] = static_cast<std::uint8_t>(PixelClass::Background);
  return out;
}

// 2-D clutter painted over the rendered radiance, before blur and noise (so
// it is blurred and noisy as the rest): clamps and fixtures, spatter, glare
// and cables, so that an image network learns the weld and not the
// renderer's clean scenes (issue 19). The clutter is in the image only: the
// organised cloud and the seams' truth are the part's. What hides the part
// is labelled background; spatter and glare leave the labels as they are.
// One random stream per frame, from the seed.
void paintClutter(cv::Mat& radiance, cv::Mat& labels, const RenderOptions& ro, std::uint64_t seed) {
  const int W = radiance.cols, H = radiance.rows;
  const double S = std::min(W, H);
  const double white = ro.exposure * kGain;
  const auto weld_class = static_cast<std::uint8_t>(PixelClass::Weld);
  std::vector<cv::Point> weld;
  for (int v = 0; v < H; v += 2) {
    const std::uint8_t* lab = labels.ptr<std::uint8_t>(v);
    for (int u = 0; u < W; u += 2)
      if (lab[u] == weld_class) weld.emplace_back(u, v);
  }
  std::mt19937_64 rng(sim::mixSeed(seed, 0xC1A77E));
  auto somewhere = [&](double near_weld, double spread) {
    if (!weld.empty() && sim::uniform01(rng) < near_weld) {
      const cv::Point& w = weld[rng() % weld.size()];
      return cv::Point2d(w.x + sim::uniform(rng, -spread, spread) * S, w.y + sim::uniform(rng, -spread, spread) * S);
    }
    return cv::Point2d(sim::uniform(rng, 0, W), sim::uniform(rng, 0, H));
  };
  // The lamp is at the top left: shadows fall towards the bottom right.
  const cv::Point2d away(M_SQRT1_2, M_SQRT1_2);
  // An opaque layer: `mask` (255 inside) hides the part, its copy shifted by
  // `shadow` darkens what lies beside it; value(u, v) is the layer's radiance.
  auto opaque = [&](const cv::Mat& mask, cv::Point2d shadow, double shadow_factor, auto value) {
    const cv::Rect all(0, 0, W, H);
    cv::Rect box = cv::boundingRect(mask);
    const cv::Point s(static_cast<int>(std::lround(shadow.x)), static_cast<int>(std::lround(shadow.y)));
    const cv::Rect shadow_box = (box + s) & all;
    for (int v = shadow_box.y; v < shadow_box.y + shadow_box.height; ++v) {
      float* rad = radiance.ptr<float>(v);
      const int sv = v - s.y;
      if (sv < 0 || sv >= H) continue;
      const std::uint8_t* m = mask.ptr<std::uint8_t>(sv);
      const std::uint8_t* here = mask.ptr<std::uint8_t>(v);
      for (int u = shadow_box.x; u < shadow_box.x + shadow_box.width; ++u) {
        const int su = u - s.x;
        if (su >= 0 && su < W && m[su] && !here[u]) rad[u] *= static_cast<float>(shadow_factor);
      }
    }
    for (int v = box.y; v < box.y + box.height; ++v) {
      float* rad = radiance.ptr<float>(v);
      std::uint8_t* lab = labels.ptr<std::uint8_t>(v);
      const std::uint8_t* m = mask.ptr<std::uint8_t>(v);
      for (int u = box.x; u < box.x + box.width; ++u)
        if (m[u]) {
          rad[u] = static_cast<float>(value(u, v));
          lab[u] = static_cast<std::uint8_t>(PixelClass::Background);
        }
    }
  };
  cv::Mat mask(H, W, CV_8U);
  for (int i = 0; i < ro.clutter_objects; ++i) {
    mask.setTo(0);
    const cv::Point2d c = somewhere(0.5, 0.02);
    const double base = white * sim::uniform(rng, 0.12, 0.9);
    const double grain = sim::uniform(rng, 0, 0.12);
    const std::uint64_t tex = rng();
    double size;
    if (sim::uniform01(rng) < 0.3) {  // a round fixture or a magnet
      size = sim::uniform(rng, 0.04, 0.1) * S;
      cv::circle(mask, c, static_cast<int>(size), 255, cv::FILLED);
    } else {  // a clamp's bar with a bolt head at one end
      const double L = sim::uniform(rng, 0.2, 0.6) * S, w = sim::uniform(rng, 0.04, 0.11) * S;
      const double a = sim::uniform(rng, 0, M_PI);
      const cv::Point2d d(std::cos(a), std::sin(a)), e(-d.y, d.x);
      std::vector<cv::Point> corners;
      for (const auto& k : {cv::Point2d(-1, -1), cv::Point2d(1, -1), cv::Point2d(1, 1), cv::Point2d(-1, 1)}) {
        const cv::Point2d q = c + 0.5 * L * k.x * d + 0.5 * w * k.y * e;
        corners.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
      }
      cv::fillConvexPoly(mask, corners, 255);
      cv::circle(mask, c + 0.5 * L * d, static_cast<int>(0.7 * w), 255, cv::FILLED);
      size = w;
    }
    // Lit from the top left, with a grain of its own.
    opaque(mask, away * sim::uniform(rng, 0.15, 0.5) * size, sim::uniform(rng, 0.25, 0.55), [&](int u, int v) {
      const double t = ((u - c.x) * away.x + (v - c.y) * away.y) / (size + 1);
      const double n = unit(hash4(u / 3, v / 3, 0, tex)) - 0.5;
      return base * std::clamp(1.0 - 0.35 * t + grain * n, 0.2, 1.6);
    });
  }
  for (int i = 0; i < ro.clutter_cables; ++i) {
    mask.setTo(0);
    // A cubic Bezier from one border to another.
    auto border = [&] {
      const double t = sim::uniform01(rng);
      switch (rng() % 4) {
        case 0:
          return cv::Point2d(t * W, -10);
        case 1:
          return cv::Point2d(t * W, H + 10);
        case 2:
          return cv::Point2d(-10, t * H);
        default:
          return cv::Point2d(W + 10, t * H);
      }
    };
    const cv::Point2d p0 = border(), p3 = border(), p1 = somewhere(0.3, 0.1), p2 = somewhere(0, 0);
    std::vector<cv::Point> line;
    for (int k = 0; k <= 64; ++k) {
      const double t = k / 64.0, r = 1 - t;
      const cv::Point2d q = r * r * r * p0 + 3 * r * r * t * p1 + 3 * r * t * t * p2 + t * t * t * p3;
      line.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
    }
    const int thick = static_cast<int>(sim::uniform(rng, 4, 16));
    cv::polylines(mask, line, false, 255, thick);
    const double base = white * sim::uniform(rng, 0.03, 0.2);
    cv::Mat highlight = cv::Mat::zeros(H, W, CV_8U);
    std::vector<cv::Point> shifted = line;
    for (auto& q : shifted) q -= cv::Point(thick / 4, thick / 4);
    cv::polylines(highlight, shifted, false, 255, std::max(1, thick / 4));
    opaque(mask, away * (0.6 * thick), sim::uniform(rng, 0.3, 0.6),
           [&](int u, int v) { return highlight.at<std::uint8_t>(v, u) ? 3 * base : base; });
  }
  for (int i = 0; i < ro.clutter_glare; ++i) {
    const cv::Point2d c = somewhere(0.4, 0.05);
    const double a = sim::uniform(rng, 0.02, 0.12) * S, b = a * sim::uniform(rng, 0.08, 0.4);
    const double th = sim::uniform(rng, 0, M_PI), amp = white * sim::uniform(rng, 0.4, 2.5);
    const cv::Point2d d(std::cos(th), std::sin(th));
    const int r = static_cast<int>(std::ceil(2 * a));
    const cv::Rect box =
        cv::Rect(static_cast<int>(c.x) - r, static_cast<int>(c.y) - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, W, H);
    for (int v = box.y; v < box.y + box.height; ++v) {
      float* rad = radiance.ptr<float>(v);
      for (int u = box.x; u < box.x + box.width; ++u) {
        const double x = (u - c.x) * d.x + (v - c.y) * d.y, y = -(u - c.x) * d.y + (v - c.y) * d.x;
        rad[u] += static_cast<float>(amp * std::exp(-2 * (x * x / (a * a) + y * y / (b * b))));
      }
    }
  }
  for (int i = 0; i < ro.clutter_spatter; ++i) {
    const cv::Point2d c = somewhere(0.75, 0.03);
    const double radius = sim::uniform(rng, 0.5, 3);
    const double value =
        sim::uniform01(rng) < 0.6 ? white * sim::uniform(rng, 0.9, 1.8) : white * sim::uniform(rng, 0.02, 0.15);
    cv::circle(radiance, c, static_cast<int>(std::lround(radius)), cv::Scalar(value), cv::FILLED);
  }
}

struct RenderedView {
  SimulatedFrame frame;
  std::vector<SeamView> seams;
  std::size_t points = 0, outliers = 0;
};

RenderedView renderView(const sim::PreparedScene& s, const View& view, const RenderOptions& ro, const Vector3d& lamp,
                        const Texture& texture, Progress& progress, double progress_base, double progress_span) {
  using namespace sim;
  const int W = view.K.width, H = view.K.height;
  RenderedView out;
  out.seams = seamViews(s, view);
  const auto bands = rasteriseBands(s, view, out.seams);
  const auto classes = pixelClasses(s.build, s.table_label);
  const RangeModel range(s.params);
  const Eigen::Matrix3d R = view.part_T_camera.linear();
  const Vector3d centre = view.part_T_camera.translation();
  const double f = view.K.fx(), cx = view.K.cx(), cy = view.K.cy();
  const double r2_corner = cx * cx + cy * cy + 1e-12;
  const bool distorted = view.K.hasDistortion();
  // Below this n.h the lobe adds under 1e-4 of white: pow is skipped there.
  const double metal_cutoff = ro.specular > 0 ? std::pow(1e-4 / ro.specular, 1 / ro.shininess) : 1.0;

  auto& cloud = out.frame.frame.points;
  cloud.width = static_cast<std::uint32_t>(W);
  cloud.height = static_cast<std::uint32_t>(H);
  cloud.is_dense = false;
  cloud.points.resize(static_cast<std::size_t>(W) * H);
  cv::Mat radiance(H, W, CV_32F);
  cv::Mat labels(H, W, CV_8U);
  std::vector<std::size_t> row_points(H, 0), row_outliers(H, 0);
  int rows_done = 0;
  bool cancelled = false;

#pragma omp parallel for schedule(dynamic, 4)
  for (int v = 0; v < H; ++v) {
    bool skip;
#pragma omp atomic read
    skip = cancelled;
    if (skip) continue;
    std::mt19937_64 rng(mixSeed(s.seed, view.stream + static_cast<std::uint64_t>(v)));
    NormalSource normal(rng);
    float* rad = radiance.ptr<float>(v);
    std::uint8_t* lab = labels.ptr<std::uint8_t>(v);
    pcl::PointXYZ* pts = &cloud.points[static_cast<std::size_t>(v) * W];
    const auto& band = bands[v];
    std::size_t cursor = 0;
    const double yv = (v - cy) / f;
    for (int u = 0; u < W; ++u) {
      // The pixel's ray, camera frame (through the lens model when it distorts).
      const Vector3d dc = distorted ? view.K.ray(u, v) : Vector3d((u - cx) / f, yv, 1).normalized();
      const Ray ray{centre, R * dc};
      pts[u] = pcl::PointXYZ(kNaN, kNaN, kNaN);
      lab[u] = static_cast<std::uint8_t>(PixelClass::Background);
      const double vignette = 1 - ro.vignetting * ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / r2_corner;
      while (cursor < band.size() && band[cursor].u < u) ++cursor;
      const BandSample* bs = cursor < band.size() && band[cursor].u == u ? &band[cursor] : nullptr;
      Hit hit;
      if (!s.build.scene.intersect(ray, s.depth_limit, hit)) {
        rad[u] = 0;  // nothing behind: the dark hall
        continue;
      }
      double t = 0;
      bool outlier = false;
      if (range.sample(ray, hit, rng, normal, t, outlier)) {
        const Vector3d pc = t * dc;
        pts[u] = pcl::PointXYZ(static_cast<float>(pc.x()), static_cast<float>(pc.y()), static_cast<float>(pc.z()));
        ++row_points[v];
        row_outliers[v] += outlier;
      }
      const Vector3d p = centre + hit.t * ray.d;
      const Vector3d& n = hit.n;
      const std::uint8_t cls = classes[hit.label];
      const bool metal = cls != static_cast<std::uint8_t>(PixelClass::Background);
      Vector3d l = lamp - p;
      const double lamp_dist = l.norm();
      l /= lamp_dist;
      const double ndl = n.dot(l);
      double lit = ndl > 0 ? 1.0 : 0.0;
      if (lit > 0 && ro.shadows) {
        Hit blocker;
        if (s.build.scene.intersect(Ray{p + 1e-4 * n, l}, lamp_dist, blocker)) lit = 0;
      }
      double seam = 1;
      std::uint8_t cls_out = cls;
      if (metal && s.build.in_weld && s.build.in_weld(p)) {  // a groove's faces: cut, oxidised, darker
        seam = 1 - 0.5 * ro.seam_contrast;
        cls_out = static_cast<std::uint8_t>(PixelClass::Weld);
      }
      if (bs && std::abs(hit.t - bs->t) < 10) {  // the band lies on this surface, not far behind it
        seam = 1 - ro.seam_contrast * bs->cover;
        if (bs->cover >= 0.5) cls_out = static_cast<std::uint8_t>(PixelClass::Weld);
      }
      lab[u] = cls_out;
      const double albedo = (metal ? 0.62 : 0.35) * texture.at(p, n) * seam;
      double value = albedo * (ro.ambient + (1 - ro.ambient) * lit * std::max(0.0, ndl));
      if (lit > 0) {
        const Vector3d h = (l - ray.d).normalized();
        const double ndh = n.dot(h);
        if (ndh > (metal ? metal_cutoff : 0.0)) {
          // The seam band scatters rather than mirrors: its lobe shrinks with it.
          const double ks = metal ? ro.specular * std::clamp(seam, 0.0, 1.0) : 0.03;
          value += ks * std::pow(ndh, metal ? ro.shininess : 8.0);
        }
      }
      rad[u] = static_cast<float>(ro.exposure * kGain * value * vignette);
    }
    int done;
#pragma omp atomic capture
    done = ++rows_done;
#ifdef _OPENMP
    const bool master = omp_get_thread_num() == 0;
#else
    const bool master = true;
#endif
    if (master && (done & 15) == 0) {
      progress.setProgress(progress_base + progress_span * done / H);
      if (progress.isCancelled()) {
#pragma omp atomic write
        cancelled = true;
      }
    }
  }
  if (cancelled || progress.isCancelled()) throw Cancelled();
  if (ro.clutter()) paintClutter(radiance, labels, ro, mixSeed(s.seed, view.stream));

  if (ro.blur_px >= 1) {
    // The sensor integrates while the part moves: a line kernel in the linear domain.
    const int size = 2 * static_cast<int>(std::ceil(0.5 * ro.blur_px)) + 1;
    cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
    const double a = ro.blur_deg * M_PI / 180, half = 0.5 * ro.blur_px, c = 0.5 * (size - 1);
    const int steps = 8 * size;
    for (int i = 0; i <= steps; ++i) {
      const double s_ = -half + 2 * half * i / steps;
      kernel.at<float>(static_cast<int>(std::lround(c + s_ * std::sin(a))),
                       static_cast<int>(std::lround(c + s_ * std::cos(a)))) += 1.0f;
    }
    kernel /= cv::sum(kernel)[0];
    cv::Mat blurred;
    cv::filter2D(radiance, blurred, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    radiance = blurred;
  }

  cv::Mat image(H, W, CV_8U);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < H; ++v) {
    std::mt19937_64 rng(mixSeed(s.seed, view.stream + 0x80000 + static_cast<std::uint64_t>(v)));
    NormalSource normal(rng);
    const float* rad = radiance.ptr<float>(v);
    std::uint8_t* px = image.ptr<std::uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      double x = rad[u];
      const double sigma = std::sqrt(ro.read_noise * ro.read_noise + ro.shot_noise * std::max(0.0, x));
      if (sigma > 0) x += sigma * normal.next();
      px[u] = static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
    }
  }
  for (int v = 0; v < H; ++v) {
    out.points += row_points[v];
    out.outliers += row_outliers[v];
  }
  out.frame.frame.image = image;
  out.frame.frame.intrinsics = view.K;
  out.frame.labels = labels;
  return out;
}

nlohmann::json jpixels(const SeamView& sv) {
  nlohmann::json px = nlohmann::json::array();
  for (const auto& p : sv.pixels) px.push_back({p.x(), p.y()});
  return px;
}

// The truth common to frames and pairs, in the frame of `camera` (the left one).
nlohmann::json viewTruth(const sim::PreparedScene& s, const View& camera, const RenderedView& rv,
                         const nlohmann::json& render) {
  using namespace sim;
  ScanFrame fr;
  fr.scan_T_part = camera.part_T_camera.inverse();
  nlohmann::json truth = s.build.truth(fr);
  truth["shape"] = s.shape;
  truth["options"] = s.params;
  truth["render"] = render;
  truth["camera_T_part"] = jmatrix(fr.scan_T_part.matrix());
  truth["viewpoint"] = jvec(Vector3d::Zero());
  truth["optical_axis"] = jvec(Vector3d::UnitZ());
  truth["image_size"] = {camera.K.width, camera.K.height};
  truth["focal_px"] = camera.K.fx();
  nlohmann::json K = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) K.push_back({camera.K.K(r, 0), camera.K.K(r, 1), camera.K.K(r, 2)});
  truth["camera_matrix"] = K;
  truth["distortion_coefficients"] = camera.K.distortion;
  truth["points"] = rv.points;
  truth["outliers"] = rv.outliers;
  truth["labels"] = s.build.labels;
  if (s.table_label >= 0) truth["table_plane"] = fr.jplane(Vector3d::UnitZ(), Vector3d(0, 0, s.build.table_z));
  truth["label_classes"] = {{"background", 0}, {"weld", 1}, {"plate_a", 2}, {"plate_b", 3}};
  std::array<std::size_t, 4> counts{};
  const cv::Mat& lab = rv.frame.labels;
  for (int v = 0; v < lab.rows; ++v)
    for (int u = 0; u < lab.cols; ++u) ++counts[std::min<int>(3, lab.at<std::uint8_t>(v, u))];
  truth["label_counts"] = {
      {"background", counts[0]}, {"weld", counts[1]}, {"plate_a", counts[2]}, {"plate_b", counts[3]}};
  nlohmann::json seams = nlohmann::json::array();
  for (const auto& seam : s.build.seams) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : seam.points) pts.push_back(fr.jpoint(p));
    nlohmann::json entry = {{"name", seam.name}, {"width_mm", seam.width_mm}, {"points", std::move(pts)}};
    if (!seam.widths.empty()) entry["widths_mm"] = seam.widths;
    seams.push_back(std::move(entry));
  }
  truth["seams"] = std::move(seams);
  return truth;
}

struct Prepared {
  sim::PreparedScene scene;
  nlohmann::json render;
  Texture texture;
  Vector3d lamp;
};

Prepared prepare(const std::string& shape, const nlohmann::json& params) {
  const StageDecl& rdecl = frameRenderDecl();
  nlohmann::json scan_params = nlohmann::json::object(), render_params = nlohmann::json::object();
  if (!params.is_null()) {
    if (!params.is_object()) throwInput("simulate " + shape, "the options must be a JSON object");
    for (auto it = params.begin(); it != params.end(); ++it)
      (rdecl.find(it.key()) ? render_params : scan_params)[it.key()] = it.value();
  }
  Prepared p{sim::prepareScene(shape, scan_params), validateParams(rdecl, render_params, "simulate " + shape), {}, {}};
  p.texture.amplitude = p.render["texture"].get<double>();
  p.texture.scratches = p.render["scratches"].get<double>();
  p.texture.seed = sim::mixSeed(p.scene.seed, 0x7E47);
  {
    // Brushing along a direction drawn from the seed, in the part's xy plane.
    std::mt19937_64 rng(sim::mixSeed(p.scene.seed, 0xB5054));
    const double a = sim::uniform(rng, 0, M_PI);
    const Vector3d d(std::cos(a), std::sin(a), 0);
    const Vector3d e = Vector3d::UnitZ().cross(d);
    p.texture.brush.row(0) = d;
    p.texture.brush.row(1) = e;
    p.texture.brush.row(2) = Vector3d::UnitZ();
  }
  const Eigen::Isometry3d& cam = p.scene.part_T_camera;
  const double off = p.render["light_offset_mm"].get<double>();
  p.lamp = cam * Vector3d(-off * M_SQRT1_2, -off * M_SQRT1_2, 0);
  return p;
}

}  // namespace

const StageDecl& frameRenderDecl() {
  static const StageDecl decl = [] {
    StageDecl d;
    d.type = "frame";
    d.label = QT_TRANSLATE_NOOP("wb::Params", "Rendered frame");
    d.help = QT_TRANSLATE_NOOP("wb::Params",
                               "A grey image of the simulated part from the scan's camera, with its organised cloud, "
                               "pixel labels and the seams in 3-D and in pixels.");
    d.params = renderParams();
    return d;
  }();
  return decl;
}

SimulatedFrame simulateFrame(const std::string& shape, const nlohmann::json& params, Progress& progress) {
  progress.setStep("building the part");
  Prepared p = prepare(shape, params);
  const RenderOptions ro(p.render);
  View view{p.scene.part_T_camera, intrinsicsOf(p.scene, p.render), 0x200000};
  progress.setStep("rendering");
  RenderedView rv = renderView(p.scene, view, ro, p.lamp, p.texture, progress, 0, 1);
  nlohmann::json truth = viewTruth(p.scene, view, rv, p.render);
  for (std::size_t k = 0; k < rv.seams.size(); ++k) {
    truth["seams"][k]["pixels"] = jpixels(rv.seams[k]);
    truth["seams"][k]["visible"] = rv.seams[k].visible;
  }
  SimulatedFrame out = std::move(rv.frame);
  out.frame.source = "simulated " + shape + " (seed " + std::to_string(p.scene.seed) + ")";
  out.truth = std::move(truth);
  progress.setProgress(1.0);
  return out;
}

SimulatedStereo simulateStereo(const std::string& shape, const nlohmann::json& params, Progress& progress) {
  progress.setStep("building the part");
  Prepared p = prepare(shape, params);
  const RenderOptions ro(p.render);
  // Clutter is painted per image, not placed in the scene: the two cameras would not agree on it.
  if (ro.clutter())
    throwInput("simulate " + shape, "the clutter options apply to a single frame, not to a stereo pair");
  const double baseline = p.render["baseline_mm"].get<double>();
  const double toe_in = p.render["toe_in_deg"].get<double>() * M_PI / 180;
  // The two cameras either side of the scan's camera along its x axis, each
  // turned by half the toe-in about its y axis towards the other's view, the
  // right one a little off in pitch and roll as a real rig is (drawn from the
  // seed, within 0.3 deg).
  std::mt19937_64 rng(sim::mixSeed(p.scene.seed, 0x57E4E0));
  const double pitch = sim::uniform(rng, -0.3, 0.3) * M_PI / 180, roll = sim::uniform(rng, -0.3, 0.3) * M_PI / 180;
  Eigen::Isometry3d scan_T_left = Eigen::Isometry3d::Identity(), scan_T_right = Eigen::Isometry3d::Identity();
  scan_T_left.linear() = Eigen::AngleAxisd(0.5 * toe_in, Vector3d::UnitY()).toRotationMatrix();
  scan_T_left.translation() = Vector3d(-0.5 * baseline, 0, 0);
  scan_T_right.linear() = (Eigen::AngleAxisd(-0.5 * toe_in, Vector3d::UnitY()) *
                           Eigen::AngleAxisd(pitch, Vector3d::UnitX()) * Eigen::AngleAxisd(roll, Vector3d::UnitZ()))
                              .toRotationMatrix();
  scan_T_right.translation() = Vector3d(0.5 * baseline, 0, 0);
  const Eigen::Isometry3d left_T_right = scan_T_left.inverse() * scan_T_right;
  const View left{p.scene.part_T_camera * scan_T_left, intrinsicsOf(p.scene, p.render), 0x200000};
  const View right{p.scene.part_T_camera * scan_T_right, left.K, 0x300000};
  progress.setStep("rendering the left image");
  RenderedView rl = renderView(p.scene, left, ro, p.lamp, p.texture, progress, 0, 0.5);
  progress.setStep("rendering the right image");
  RenderedView rr = renderView(p.scene, right, ro, p.lamp, p.texture, progress, 0.5, 0.5);

  SimulatedStereo out;
  const Eigen::Isometry3d right_T_left = left_T_right.inverse();
  out.R = right_T_left.linear();
  out.T = right_T_left.translation();
  nlohmann::json truth = viewTruth(p.scene, left, rl, p.render);
  for (std::size_t k = 0; k < rl.seams.size(); ++k) {
    truth["seams"][k]["pixels_left"] = jpixels(rl.seams[k]);
    truth["seams"][k]["visible_left"] = rl.seams[k].visible;
    truth["seams"][k]["pixels_right"] = jpixels(rr.seams[k]);
    truth["seams"][k]["visible_right"] = rr.seams[k].visible;
  }
  nlohmann::json R = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) R.push_back({out.R(r, 0), out.R(r, 1), out.R(r, 2)});
  truth["R"] = R;
  truth["T"] = sim::jvec(out.T);
  truth["baseline_mm"] = baseline;
  const std::string source = "simulated " + shape + " (seed " + std::to_string(p.scene.seed) + ")";
  out.left = std::move(rl.frame);
  out.left.frame.source = source + ", left";
  out.right = std::move(rr.frame);
  out.right.frame.source = source + ", right";
  out.left.truth = truth;
  out.truth = std::move(truth);
  progress.setProgress(1.0);
  return out;
}

}  // namespace wb
