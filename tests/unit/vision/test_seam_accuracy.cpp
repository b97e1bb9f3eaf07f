// The mono + depth seam (seed 001 §4.1-4.2) against the simulator's truth: rendered frames of an orthogonal
// pipe intersection (main radius 50 mm, branch 30 mm), the seam's points compared with the true intersection
// curve. Seed 001 Table 4: RMS 0.1789 mm, largest error 1.56 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "algorithms/core/error.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/seam_lift.h"

namespace wb::vision {
namespace {

using Eigen::Vector3d;

struct Truth {
  std::vector<Vector3d> curve;  // the whole intersection, camera frame
  cv::Rect roi;                 // the visible seam's pixels and 25 px around: what an operator would draw
  double visible_mm = 0;        // length of the visible part
};

Truth truthOf(const SimulatedFrame& f) {
  Truth t;
  const auto& seam = f.truth["seams"][0];
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  const std::size_t n = seam["points"].size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = seam["points"][i];
    t.curve.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    if (!seam["visible"][i].get<int>()) continue;
    const auto& px = seam["pixels"][i];
    x0 = std::min(x0, int(px[0].get<double>())), x1 = std::max(x1, int(px[0].get<double>()));
    y0 = std::min(y0, int(px[1].get<double>())), y1 = std::max(y1, int(px[1].get<double>()));
  }
  for (std::size_t i = 0; i < n; ++i)
    if (seam["visible"][i].get<int>() && seam["visible"][(i + 1) % n].get<int>())
      t.visible_mm += (t.curve[(i + 1) % n] - t.curve[i]).norm();
  constexpr int kMargin = 25;
  t.roi = cv::Rect(x0 - kMargin, y0 - kMargin, x1 - x0 + 2 * kMargin, y1 - y0 + 2 * kMargin) &
          cv::Rect(0, 0, f.frame.image.cols, f.frame.image.rows);
  return t;
}

// Distance to the closed polyline of the true curve (0.1 deg apart round the branch: segments under 0.06 mm).
double distanceToCurve(const Vector3d& x, const std::vector<Vector3d>& c) {
  double best = 1e300;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vector3d a = c[i], ab = c[(i + 1) % c.size()] - a;
    const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + s * ab - x).norm());
  }
  return best;
}

struct Accuracy {
  double rms = 0, max = 0, length = 0;
};

Accuracy run(const SimulatedFrame& f, const Truth& truth, const std::string& method) {
  nlohmann::json given = {{"method", method}};
  const SeamOptions o0 = seamOptionsFrom(validateParams(monoSeamDecl(), given, "test"),
                                         validateParams(traj::bsplineFitDecl(), nlohmann::json::object(), "test"));
  SeamOptions o = o0;
  o.chains.roi = truth.roi;
  const MonoSeam seam = findMonoSeam(f.frame, o, "pipe frame");
  Accuracy a;
  for (const Vector3d& p : seam.points) {
    const double d = distanceToCurve(p, truth.curve);
    a.rms += d * d;
    a.max = std::max(a.max, d);
  }
  a.rms = std::sqrt(a.rms / double(seam.points.size()));
  a.length = seam.length_mm;
  return a;
}

TEST(SeamAccuracy, OrthogonalPipeAgainstTruth) {
  for (int seed : {1, 2, 3}) {
    const SimulatedFrame f = simulateFrame("pipe", {{"seed", seed}});
    const Truth truth = truthOf(f);
    ASSERT_GT(truth.visible_mm, 50) << seed;
    const Accuracy def = run(f, truth, "default"), paper = run(f, truth, "paper001");
    std::cout << "seed " << seed << ": default RMS " << def.rms << " mm, max " << def.max << " mm, length "
              << def.length << " of " << truth.visible_mm << " mm visible; paper001 RMS " << paper.rms << " mm, max "
              << paper.max << " mm, length " << paper.length << " mm\n";
    // Seed 001 Table 4 for the paper's method, and the goal for ours.
    EXPECT_LE(paper.rms, 0.1789) << seed;
    EXPECT_LE(paper.max, 1.56) << seed;
    EXPECT_LE(def.rms, 0.09) << seed;
    EXPECT_LE(def.max, 0.8) << seed;
    // Most of the visible seam is found (the rest is where the branch wall is seen edge-on).
    EXPECT_GE(def.length, 0.6 * truth.visible_mm) << seed;
    EXPECT_GE(paper.length, 0.6 * truth.visible_mm) << seed;
  }
}

TEST(SeamAccuracy, OtherPipesAndViews) {
  // Not seed 001's case, so its Table 4 does not apply; the default method's goal does.
  for (const nlohmann::json& params :
       {nlohmann::json{{"seed", 4}, {"axis_angle_deg", 70}}, nlohmann::json{{"seed", 4}, {"view_azimuth_deg", -40}},
        nlohmann::json{{"seed", 4}, {"main_radius_mm", 40}, {"branch_radius_mm", 25}}}) {
    const SimulatedFrame f = simulateFrame("pipe", params);
    const Truth truth = truthOf(f);
    const Accuracy def = run(f, truth, "default");
    std::cout << params.dump() << ": default RMS " << def.rms << " mm, max " << def.max << " mm, length " << def.length
              << " of " << truth.visible_mm << " mm visible\n";
    EXPECT_LE(def.rms, 0.09) << params.dump();
    EXPECT_LE(def.max, 0.8) << params.dump();
    EXPECT_GE(def.length, 0.6 * truth.visible_mm) << params.dump();
  }
}

TEST(SeamAccuracy, NoSeamInAnEmptyRoiIsAnInputError) {
  const SimulatedFrame f = simulateFrame("pipe", {{"seed", 1}, {"spacing_mm", 0.3}});
  SeamOptions o;
  o.chains.roi = cv::Rect(0, 0, 40, 40);  // the table in a corner: no chain, or none on a groove
  EXPECT_THROW(findMonoSeam(f.frame, o, "pipe frame"), InputError);
}

// What the seam page draws and charts (issue 15 item 8): every chain in the ROI is a seam chain or a rejected one;
// a rejected chain's groove count is the number of its pixels that liftEdgePixel lifts, which is under the seam
// chain share (a seam chain's is not); the fitted points' distances to the curve give the fit's RMS; the edges
// and chains of findSeamEdges are detectEdges' and linkEdgeChains' on the ROI's crop.
TEST(SeamAccuracy, RejectedChainsFittedPointsAndTheEdgesStep) {
  const SimulatedFrame f = simulateFrame("pipe", {{"seed", 1}});
  SeamOptions o;
  o.chains.roi = truthOf(f).roi;
  const MonoSeam seam = findMonoSeam(f.frame, o, "pipe frame");
  ASSERT_FALSE(seam.chains.empty());
  ASSERT_FALSE(seam.rejected_chains.empty());
  EXPECT_EQ(seam.chains.size() + seam.rejected_chains.size(), seam.candidate_chains);
  ASSERT_EQ(seam.rejected_groove_px.size(), seam.rejected_chains.size());
  auto grooves = [&](const EdgeChain& c) {
    std::size_t n = 0;
    Vector3d p;
    for (std::size_t i = 0; i < c.length(); ++i) n += liftEdgePixel(f.frame, c.pixels[i], c.direction_deg[i], o, p);
    return n;
  };
  for (std::size_t k = 0; k < seam.rejected_chains.size(); ++k) {
    const EdgeChain& c = seam.rejected_chains[k];
    EXPECT_EQ(seam.rejected_groove_px[k], grooves(c)) << k;
    EXPECT_TRUE(double(seam.rejected_groove_px[k]) < o.min_seam_fraction * double(c.length()) ||
                seam.rejected_groove_px[k] < 2)
        << k;
  }
  for (const EdgeChain& c : seam.chains) EXPECT_GE(double(grooves(c)), o.min_seam_fraction * double(c.length()));
  ASSERT_EQ(seam.fitted.size(), seam.fit.parameters.size());
  double ss = 0;
  for (std::size_t i = 0; i < seam.fitted.size(); ++i)
    ss += (seam.fit.curve.eval(seam.fit.parameters[i]) - seam.fitted[i]).squaredNorm();
  EXPECT_NEAR(std::sqrt(ss / double(seam.fitted.size())), seam.fit.rms_mm, 1e-12);

  const SeamEdges edges = findSeamEdges(f.frame.image, o.edges, o.chains);
  const int margin = static_cast<int>(std::ceil(4 * o.edges.sigma_px)) + 3;
  const cv::Rect crop(o.chains.roi.x - margin, o.chains.roi.y - margin, o.chains.roi.width + 2 * margin,
                      o.chains.roi.height + 2 * margin);
  EXPECT_EQ(edges.crop, crop);
  const EdgeMap map = detectEdges(f.frame.image(crop), o.edges);
  EXPECT_EQ(cv::countNonZero(map.edges != edges.map.edges), 0);
  ChainOptions inCrop = o.chains;
  inCrop.roi = o.chains.roi - crop.tl();
  EXPECT_EQ(linkEdgeChains(map.edges, map.direction_deg, inCrop).size(), seam.candidate_chains);
  EXPECT_EQ(edges.chains.size(), seam.candidate_chains);
  // A moved threshold with the same smoothing and crop reuses the gradients and gives what a fresh call gives.
  EdgeOptions higher = o.edges;
  higher.high_gradient = 35;
  const SeamEdges reused = findSeamEdges(f.frame.image, higher, o.chains, &edges);
  const SeamEdges fresh = findSeamEdges(f.frame.image, higher, o.chains);
  EXPECT_TRUE(reused.reused_gradients);
  EXPECT_FALSE(fresh.reused_gradients);
  EXPECT_EQ(cv::countNonZero(reused.map.edges != fresh.map.edges), 0);
  EXPECT_LT(cv::countNonZero(reused.map.edges), cv::countNonZero(edges.map.edges));
  ASSERT_EQ(reused.chains.size(), fresh.chains.size());
  for (std::size_t k = 0; k < fresh.chains.size(); ++k) EXPECT_EQ(reused.chains[k].pixels, fresh.chains[k].pixels);
  // Another smoothing does not reuse them.
  EdgeOptions smoother = o.edges;
  smoother.sigma_px = 1.5;
  EXPECT_FALSE(findSeamEdges(f.frame.image, smoother, o.chains, &edges).reused_gradients);
  // An ROI wholly outside the image, far or within the smoothing margin of its border: nothing, and no crash.
  for (int beyond : {10, 1}) {
    ChainOptions outside = o.chains;
    outside.roi = cv::Rect(f.frame.image.cols + beyond, 0, 50, f.frame.image.rows);
    const SeamEdges none = findSeamEdges(f.frame.image, o.edges, outside);
    EXPECT_TRUE(none.crop.empty()) << beyond;
    EXPECT_TRUE(none.chains.empty()) << beyond;
  }
}

}  // namespace
}  // namespace wb::vision
