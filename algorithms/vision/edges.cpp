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
  cv::cartToPolar(map.gx, map.gy, map.magnitude, map.direction_deg, true);
}

cv::Mat suppressNonMaxima(const cv::Mat& gx, const cv::Mat& gy, const cv::Mat& magnitude) {
  cv::Mat out = cv::Mat::zeros(magnitude.size(), CV_8U);
  for (int y = 1; y + 1 < magnitude.rows; ++y) {
    const float* m = magnitude.ptr<float>(y);
    const float* ax = gx.ptr<float>(y);
    const float* ay = gy.ptr<float>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 1; x + 1 < magnitude.cols; ++x) {
      if (m[x] <= 0) continue;
      const bool horizontal = std::abs(ax[x]) >= std::abs(ay[x]);
      const float before = horizontal ? m[x - 1] : magnitude.ptr<float>(y - 1)[x];
      const float after = horizontal ? m[x + 1] : magnitude.ptr<float>(y + 1)[x];
      if (m[x] > before && m[x] >= after) o[x] = 255;
    }
  }
  return out;
}

cv::Mat hysteresis(const cv::Mat& candidates, const cv::Mat& magnitude, double low, double high) {
  cv::Mat out = cv::Mat::zeros(candidates.size(), CV_8U);
  std::vector<cv::Point> stack;
  for (int y = 0; y < candidates.rows; ++y)
    for (int x = 0; x < candidates.cols; ++x)
      if (candidates.at<std::uint8_t>(y, x) && magnitude.at<float>(y, x) >= high) {
        out.at<std::uint8_t>(y, x) = 255;
        stack.emplace_back(x, y);
      }
  while (!stack.empty()) {
    const cv::Point p = stack.back();
    stack.pop_back();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = p.x + dx, y = p.y + dy;
        if (x < 0 || y < 0 || x >= out.cols || y >= out.rows || out.at<std::uint8_t>(y, x)) continue;
        if (!candidates.at<std::uint8_t>(y, x) || magnitude.at<float>(y, x) < low) continue;
        out.at<std::uint8_t>(y, x) = 255;
        stack.emplace_back(x, y);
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

EdgeMap detectEdges(const cv::Mat& image, const EdgeOptions& options) {
  EdgeMap map;
  sobelGradients(smooth(greyFloat(image), options.sigma_px), map);
  map.edges = hysteresis(suppressNonMaxima(map.gx, map.gy, map.magnitude), map.magnitude, options.low_gradient,
                         options.high_gradient);
  return map;
}

cv::Mat cannyEdges(const cv::Mat& image, const EdgeOptions& options) {
  // cv::Canny takes 8-bit images; the smoothed grey values rounded to 8 bits.
  cv::Mat grey8, edges;
  smooth(greyFloat(image), options.sigma_px).convertTo(grey8, CV_8U);
  cv::Canny(grey8, edges, options.low_gradient, options.high_gradient, 3, true);
  return edges;
}

}  // namespace wb::vision
