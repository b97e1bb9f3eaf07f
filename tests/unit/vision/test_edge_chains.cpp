// Edge chains (seed 001 Eq. 11) on drawn edge maps, counted by hand.
#include <gtest/gtest.h>

#include "algorithms/vision/edge_chains.h"

namespace wb::vision {
namespace {

struct Drawing {
  cv::Mat edges = cv::Mat::zeros(60, 60, CV_8U);
  cv::Mat direction = cv::Mat::zeros(60, 60, CV_32F);
  void put(int x, int y, float deg) {
    edges.at<std::uint8_t>(y, x) = 255;
    direction.at<float>(y, x) = deg;
  }
  void erase(int x, int y) { edges.at<std::uint8_t>(y, x) = 0; }
  // Row y from x0 to x1 inclusive, gradient pointing down (90 deg) as under a horizontal edge.
  void row(int y, int x0, int x1, float deg = 90) {
    for (int x = x0; x <= x1; ++x) put(x, y, deg);
  }
};

ChainOptions anyLength() {
  ChainOptions o;
  o.min_length_px = 1;
  return o;
}

TEST(EdgeChains, CrossingLinesWithDifferentDirectionsStaySeparate) {
  Drawing d;
  d.row(20, 5, 54);                              // 50 px, 90 deg
  for (int y = 0; y < 50; ++y) d.put(30, y, 0);  // 50 px, 0 deg, drawn over the row's pixel (30, 20)
  const auto chains = linkEdgeChains(d.edges, d.direction, anyLength());
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_EQ(chains[0].length(), 50u);  // the column
  EXPECT_EQ(chains[1].length(), 49u);  // the row, bridging (30, 20) from (29, 20) to (31, 20)
  for (const auto& p : chains[0].pixels) EXPECT_EQ(p.x, 30);
  for (const auto& p : chains[1].pixels) EXPECT_EQ(p.y, 20);
}

TEST(EdgeChains, OnePixelGapJoinsThreeBreak) {
  Drawing one;
  one.row(10, 5, 54);
  one.erase(20, 10);
  auto chains = linkEdgeChains(one.edges, one.direction, anyLength());
  ASSERT_EQ(chains.size(), 1u);
  ASSERT_EQ(chains[0].length(), 49u);
  // In order from one end to the other.
  const int step = chains[0].pixels[1].x - chains[0].pixels[0].x;
  EXPECT_EQ(std::abs(step), 1);
  for (std::size_t i = 1; i < chains[0].length(); ++i) {
    const int dx = chains[0].pixels[i].x - chains[0].pixels[i - 1].x;
    EXPECT_TRUE(dx == step || dx == 2 * step) << i;
  }

  Drawing two = one;
  two.erase(21, 10);  // a gap of 2: three pixels apart
  EXPECT_EQ(linkEdgeChains(two.edges, two.direction, anyLength()).size(), 2u);

  Drawing three = two;
  three.erase(22, 10);
  chains = linkEdgeChains(three.edges, three.direction, anyLength());
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_EQ(chains[0].length(), 32u);  // 23..54
  EXPECT_EQ(chains[1].length(), 15u);  // 5..19
}

TEST(EdgeChains, DirectionTurnOfMoreThanSixtyDegreesBreaks) {
  Drawing d;
  d.row(10, 5, 24, 90);
  d.row(10, 25, 44, 90 + 59);  // 59 < 60: linked
  EXPECT_EQ(linkEdgeChains(d.edges, d.direction, anyLength()).size(), 1u);
  d.row(10, 25, 44, 90 + 61);
  EXPECT_EQ(linkEdgeChains(d.edges, d.direction, anyLength()).size(), 2u);
  d.row(10, 25, 44, 90 - 350);  // 100 deg = -260 deg: 10 deg apart modulo 360
  EXPECT_EQ(linkEdgeChains(d.edges, d.direction, anyLength()).size(), 1u);
}

TEST(EdgeChains, LengthAndRoiFilters) {
  Drawing d;
  d.row(10, 5, 54);  // 50
  d.row(40, 5, 24);  // 20
  ChainOptions o;
  o.min_length_px = 30;
  auto chains = linkEdgeChains(d.edges, d.direction, o);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].length(), 50u);
  o.min_length_px = 1;
  o.roi = cv::Rect(0, 0, 30, 30);  // columns 0..29, rows 0..29: the first row's 5..29
  chains = linkEdgeChains(d.edges, d.direction, o);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].length(), 25u);
  for (const auto& p : chains[0].pixels) EXPECT_LT(p.x, 30);
  EXPECT_FLOAT_EQ(chains[0].direction_deg[0], 90.f);
}

}  // namespace
}  // namespace wb::vision
