#include "algorithms/vision/edge_chains.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"

namespace wb::vision {
namespace {

double angleBetween(double a, double b) {
  double d = std::abs(a - b);
  if (d >= 360) d = std::fmod(d, 360.0);  // directions are in [0, 360) from detectEdges: rarely needed
  return d > 180 ? 360 - d : d;
}

}  // namespace

std::vector<EdgeChain> linkEdgeChains(const cv::Mat& edges, const cv::Mat& direction_deg, const ChainOptions& options) {
  const cv::Rect roi = options.roi.empty() ? cv::Rect(0, 0, edges.cols, edges.rows)
                                           : (options.roi & cv::Rect(0, 0, edges.cols, edges.rows));
  // -1 no edge, 0 free, 1 taken.
  cv::Mat state(edges.size(), CV_8S, cv::Scalar(-1));
  for (int y = roi.y; y < roi.br().y; ++y)
    for (int x = roi.x; x < roi.br().x; ++x)
      if (edges.at<std::uint8_t>(y, x)) state.at<signed char>(y, x) = 0;
  const int rx = options.link_dx_px, ry = options.link_dy_px;
  auto linked = [&](cv::Point a, cv::Point b) {
    return angleBetween(direction_deg.at<float>(a), direction_deg.at<float>(b)) < options.link_angle_deg;
  };
  // The free linked neighbours of p.
  auto neighbours = [&](cv::Point p, std::vector<cv::Point>& out) {
    out.clear();
    for (int y = std::max(p.y - ry, roi.y); y <= std::min(p.y + ry, roi.br().y - 1); ++y) {
      const signed char* s = state.ptr<signed char>(y);
      for (int x = std::max(p.x - rx, roi.x); x <= std::min(p.x + rx, roi.br().x - 1); ++x)
        if (s[x] == 0 && (x != p.x || y != p.y) && linked(p, cv::Point(x, y))) out.emplace_back(x, y);
    }
  };
  // The nearest of them (the first in raster order among equals); false when there is none.
  auto nearest = [&](cv::Point p, std::vector<cv::Point>& scratch, cv::Point& best) {
    neighbours(p, scratch);
    int bestD = 1 << 30;
    for (const cv::Point& q : scratch) {
      const cv::Point d = q - p;
      if (d.dot(d) < bestD) bestD = d.dot(d), best = q;
    }
    return !scratch.empty();
  };

  std::vector<EdgeChain> chains;
  std::vector<cv::Point> component, stack, near;
  cv::Mat seen(edges.size(), CV_8U, cv::Scalar(0));
  for (int y = roi.y; y < roi.br().y; ++y)
    for (int x = roi.x; x < roi.br().x; ++x) {
      if (state.at<signed char>(y, x) != 0) continue;
      // The pixel's linked component (flood fill), then its end: the pixel farthest from the start.
      component.clear();
      stack.assign(1, cv::Point(x, y));
      seen.at<std::uint8_t>(y, x) = 1;
      while (!stack.empty()) {
        const cv::Point p = stack.back();
        stack.pop_back();
        component.push_back(p);
        neighbours(p, near);
        for (const cv::Point& q : near)
          if (!seen.at<std::uint8_t>(q)) {
            seen.at<std::uint8_t>(q) = 1;
            stack.push_back(q);
          }
      }
      cv::Point end = component.front();
      double farthest = -1;
      for (const cv::Point& p : component) {
        const cv::Point d = p - component.front();
        if (d.dot(d) > farthest) farthest = d.dot(d), end = p;
      }
      // Walk from the end; pixels the walk leaves (spurs beside it) are taken too, so they start no chain.
      EdgeChain chain;
      cv::Point p = end;
      state.at<signed char>(p) = 1;
      for (;;) {
        chain.pixels.push_back(p);
        chain.direction_deg.push_back(direction_deg.at<float>(p));
        if (!nearest(p, near, p)) break;
        state.at<signed char>(p) = 1;
      }
      for (const cv::Point& q : component) state.at<signed char>(q) = 1;
      if (static_cast<int>(chain.length()) >= options.min_length_px) chains.push_back(std::move(chain));
    }
  std::stable_sort(chains.begin(), chains.end(),
                   [](const EdgeChain& a, const EdgeChain& b) { return a.length() > b.length(); });
  return chains;
}

cv::Rect darkRegionRoi(const cv::Mat& image, double threshold, int margin_px, const std::string& source,
                       cv::Rect within) {
  const cv::Rect all(0, 0, image.cols, image.rows);
  within = within.empty() ? all : within & all;
  if (within.empty()) throwInput(source, "the region searched for the seam's dark region lies outside the image");
  const cv::Mat grey = greyFloat(image(within));
  cv::Mat dark = grey < threshold;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  double span = -1;
  for (int k = 1; k < n; ++k) {
    const double w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    if (std::hypot(w, h) > span) span = std::hypot(w, h), best = k;
  }
  if (best == 0)
    throwInput(source, "no pixel darker than " + std::to_string(threshold).substr(0, 5) +
                           " for the seam's region of interest (is the image taken at high exposure?)");
  const cv::Rect r(stats.at<int>(best, cv::CC_STAT_LEFT) + within.x - margin_px,
                   stats.at<int>(best, cv::CC_STAT_TOP) + within.y - margin_px,
                   stats.at<int>(best, cv::CC_STAT_WIDTH) + 2 * margin_px,
                   stats.at<int>(best, cv::CC_STAT_HEIGHT) + 2 * margin_px);
  return r & all;
}

}  // namespace wb::vision
