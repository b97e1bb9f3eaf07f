// Edges (seed 001 §4.1(2)) against hand-computed Sobel values and cv::Canny.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "algorithms/vision/edges.h"

namespace wb::vision {
namespace {

// 0 left of column `col`, 100 from it on.
cv::Mat stepImage(int size, int col) {
  cv::Mat im(size, size, CV_8U, cv::Scalar(0));
  im.colRange(col, size).setTo(100);
  return im;
}

TEST(Edges, SobelOnAStepIsFourTimesTheStep) {
  EdgeMap map;
  sobelGradients(greyFloat(stepImage(12, 6)), map);
  // Columns 5 and 6 see 0 on one side and 100 on the other: (1 + 2 + 1) * 100.
  EXPECT_FLOAT_EQ(map.gx.at<float>(4, 5), 400.f);
  EXPECT_FLOAT_EQ(map.gx.at<float>(4, 6), 400.f);
  EXPECT_FLOAT_EQ(map.gx.at<float>(4, 4), 0.f);
  EXPECT_FLOAT_EQ(map.gy.at<float>(4, 5), 0.f);
  EdgeOptions raw;
  raw.sigma_px = 0;
  const EdgeMap edges = detectEdges(stepImage(12, 6), raw);
  ASSERT_EQ(edges.edges.at<std::uint8_t>(4, 5), 255);
  EXPECT_NEAR(edges.direction_deg.at<float>(4, 5), 0.f, 0.1f);  // rising to the right
}

TEST(Edges, SuppressionKeepsTheFirstOfATwoPixelPlateau) {
  EdgeMap map;
  sobelGradients(greyFloat(stepImage(12, 6)), map);
  const cv::Mat nms = suppressNonMaxima(map.gx, map.gy, map.magnitude);
  // Column 5: 400 > 0 (column 4) and 400 >= 400 (column 6); column 6: 400 > 400 fails.
  for (int y = 1; y < 11; ++y)
    for (int x = 0; x < 12; ++x) EXPECT_EQ(nms.at<std::uint8_t>(y, x), x == 5 ? 255 : 0) << x << "," << y;
}

TEST(Edges, SuppressionKeepsTheMiddleOfARamp) {
  cv::Mat im = stepImage(12, 6);
  im.col(5).setTo(50);  // 0 0 0 0 0 50 100 ...: Sobel 200, 400, 200 at columns 4, 5, 6
  EdgeMap map;
  sobelGradients(greyFloat(im), map);
  EXPECT_FLOAT_EQ(map.magnitude.at<float>(3, 4), 200.f);
  EXPECT_FLOAT_EQ(map.magnitude.at<float>(3, 5), 400.f);
  const cv::Mat nms = suppressNonMaxima(map.gx, map.gy, map.magnitude);
  EXPECT_EQ(nms.at<std::uint8_t>(3, 5), 255);
  EXPECT_EQ(nms.at<std::uint8_t>(3, 4), 0);
  EXPECT_EQ(nms.at<std::uint8_t>(3, 6), 0);
}

TEST(Edges, VerticalClassComparesRows) {
  cv::Mat im = stepImage(12, 6).t();  // rising downwards at row 6
  EdgeMap map;
  sobelGradients(greyFloat(im), map);
  EdgeOptions raw;
  raw.sigma_px = 0;
  EXPECT_NEAR(detectEdges(im, raw).direction_deg.at<float>(5, 4), 90.f, 0.1f);  // rising downwards
  const cv::Mat nms = suppressNonMaxima(map.gx, map.gy, map.magnitude);
  EXPECT_EQ(nms.at<std::uint8_t>(5, 4), 255);
  EXPECT_EQ(nms.at<std::uint8_t>(6, 4), 0);
}

TEST(Edges, HysteresisGrowsFromStrongOverEightNeighbours) {
  // One diagonal of candidates with magnitudes 25 15 15 5 15; low 10, high 20.
  cv::Mat cand = cv::Mat::zeros(8, 8, CV_8U), mag = cv::Mat::zeros(8, 8, CV_32F);
  const float m[] = {25, 15, 15, 5, 15};
  for (int i = 0; i < 5; ++i) {
    cand.at<std::uint8_t>(1 + i, 1 + i) = 255;
    mag.at<float>(1 + i, 1 + i) = m[i];
  }
  mag.at<float>(1, 3) = 30;  // strong but not a candidate: never an edge
  const cv::Mat e = hysteresis(cand, mag, 10, 20);
  EXPECT_EQ(e.at<std::uint8_t>(1, 1), 255);
  EXPECT_EQ(e.at<std::uint8_t>(2, 2), 255);
  EXPECT_EQ(e.at<std::uint8_t>(3, 3), 255);
  EXPECT_EQ(e.at<std::uint8_t>(4, 4), 0);  // under low
  EXPECT_EQ(e.at<std::uint8_t>(5, 5), 0);  // above low but cut off from every strong pixel
  EXPECT_EQ(e.at<std::uint8_t>(1, 3), 0);
  EXPECT_EQ(cv::countNonZero(e), 3);
}

TEST(Edges, CannyContainsOursOnCleanSteps) {
  // A vertical, a horizontal and a 10-degree step (all in the horizontal/vertical classes of both methods).
  std::vector<cv::Mat> images{stepImage(64, 30), stepImage(64, 30).t(), cv::Mat(64, 64, CV_8U, cv::Scalar(20))};
  cv::fillConvexPoly(images[2], std::vector<cv::Point>{{28, 0}, {39, 63}, {63, 63}, {63, 0}}, cv::Scalar(120));
  for (std::size_t i = 0; i < images.size(); ++i) {
    EdgeOptions options;
    options.sigma_px = 0;  // both see the same integer grey values (cv::Canny rounds a smoothed image to 8 bits)
    const cv::Mat ours = detectEdges(images[i], options).edges, canny = cannyEdges(images[i], options);
    ASSERT_GT(cv::countNonZero(ours), 50) << i;
    cv::Mat outside;
    cv::bitwise_and(ours, ~canny, outside);
    // Away from the image border, where the two treat the border differently.
    EXPECT_EQ(cv::countNonZero(outside(cv::Rect(2, 2, 60, 60))), 0) << i;
  }
}

}  // namespace
}  // namespace wb::vision
