#include "algorithms/vision/edges.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace wb::vision {

cv::Mat greyFloat(const cv::Mat& image) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  cv::Mat out;
  grey.convertTo(out, CV_32F, grey.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  return out;
}

void sobelGradients(const cv::Mat& smoothed, EdgeMap& map) {
  cv::Sobel(smoothed, map.gx, CV_32F, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smoothed, map.gy, CV_32F, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::magnitude(map.gx, map.gy, map.magnitude);
}

namespace {
// Directions only where they are used, on edge pixels: atan2 over 5 MP costs more than the rest.
void edgeDirections(EdgeMap& map) {
  map.direction_deg = cv::Mat::zeros(map.magnitude.size(), CV_32F);
  for (int y = 0; y < map.edges.rows; ++y) {
    const std::uint8_t* e = map.edges.ptr<std::uint8_t>(y);
    const float* ax = map.gx.ptr<float>(y);
    const float* ay = map.gy.ptr<float>(y);
    float* d = map.direction_deg.ptr<float>(y);
    for (int x = 0; x < map.edges.cols; ++x)
      if (e[x]) d[x] = static_cast<float>(std::fmod(std::atan2(ay[x], ax[x]) * 180 / M_PI + 360, 360));
  }
}
}  // namespace

cv::Mat suppressNonMaxima(const cv::Mat& gx, const cv::Mat& gy, const cv::Mat& magnitude, float floor) {
  cv::Mat out = cv::Mat::zeros(magnitude.size(), CV_8U);
  for (int y = 1; y + 1 < magnitude.rows; ++y) {
    const float* m = magnitude.ptr<float>(y);
    const float* up = magnitude.ptr<float>(y - 1);
    const float* down = magnitude.ptr<float>(y + 1);
    const float* ax = gx.ptr<float>(y);
    const float* ay = gy.ptr<float>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 1; x + 1 < magnitude.cols; ++x) {
      if (m[x] <= 0 || m[x] < floor) continue;
      const bool horizontal = std::abs(ax[x]) >= std::abs(ay[x]);
      const float before = horizontal ? m[x - 1] : up[x];
      const float after = horizontal ? m[x + 1] : down[x];
      if (m[x] > before && m[x] >= after) o[x] = 255;
    }
  }
  return out;
}

cv::Mat hysteresis(const cv::Mat& candidates, const cv::Mat& magnitude, double low, double high) {
  cv::Mat out = cv::Mat::zeros(candidates.size(), CV_8U);
  std::vector<cv::Point> stack;
  for (int y = 0; y < candidates.rows; ++y) {
    const std::uint8_t* c = candidates.ptr<std::uint8_t>(y);
    const float* m = magnitude.ptr<float>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < candidates.cols; ++x)
      if (c[x] && m[x] >= high) {
        o[x] = 255;
        stack.emplace_back(x, y);
      }
  }
  while (!stack.empty()) {
    const cv::Point p = stack.back();
    stack.pop_back();
    for (int y = std::max(p.y - 1, 0); y <= std::min(p.y + 1, out.rows - 1); ++y) {
      const std::uint8_t* c = candidates.ptr<std::uint8_t>(y);
      const float* m = magnitude.ptr<float>(y);
      std::uint8_t* o = out.ptr<std::uint8_t>(y);
      for (int x = std::max(p.x - 1, 0); x <= std::min(p.x + 1, out.cols - 1); ++x) {
        if (o[x] || !c[x] || m[x] < low) continue;
        o[x] = 255;
        stack.emplace_back(x, y);
      }
    }
  }
  return out;
}

namespace {
cv::Mat smooth(const cv::Mat& grey, double sigma) {
  if (sigma <= 0) return grey;
  cv::Mat out;
  cv::GaussianBlur(grey, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}
}  // namespace

EdgeMap edgeGradients(const cv::Mat& image, double sigma_px) {
  EdgeMap map;
  sobelGradients(smooth(greyFloat(image), sigma_px), map);
  return map;
}

EdgeMap edgesFromGradients(const EdgeMap& gradients, double low, double high) {
  EdgeMap map;
  map.gx = gradients.gx, map.gy = gradients.gy, map.magnitude = gradients.magnitude;  // shared, only read
  map.edges =
      hysteresis(suppressNonMaxima(map.gx, map.gy, map.magnitude, static_cast<float>(low)), map.magnitude, low, high);
  edgeDirections(map);
  return map;
}

EdgeMap detectEdges(const cv::Mat& image, const EdgeOptions& options) {
  return edgesFromGradients(edgeGradients(image, options.sigma_px), options.low_gradient, options.high_gradient);
}

cv::Mat cannyEdges(const cv::Mat& image, const EdgeOptions& options) {
  // cv::Canny takes 8-bit images; the smoothed grey values rounded to 8 bits.
  cv::Mat grey8, edges;
  smooth(greyFloat(image), options.sigma_px).convertTo(grey8, CV_8U);
  cv::Canny(grey8, edges, options.low_gradient, options.high_gradient, 3, true);
  return edges;
}

}  // namespace wb::vision
