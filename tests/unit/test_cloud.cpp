#include <gtest/gtest.h>

#include "algorithms/core/cloud.h"

TEST(Cloud, SubsetCarriesAttributes) {
  wb::Cloud c;
  for (int i = 0; i < 5; ++i) {
    c.points->push_back(pcl::PointXYZ(float(i), float(2 * i), float(3 * i)));
    c.intensity.push_back(float(10 * i));
    c.rgb.push_back(std::uint32_t(i) << 16);
  }
  auto s = c.subset({4, 1});
  ASSERT_EQ(s->size(), 2u);
  EXPECT_FLOAT_EQ((*s->points)[0].y, 8.0f);
  EXPECT_FLOAT_EQ(s->intensity[1], 10.0f);
  EXPECT_FLOAT_EQ(s->field("r", 0), 4.0f);
  EXPECT_FALSE(s->hasNormals());
  EXPECT_NO_THROW(s->checkConsistent());
}

TEST(Cloud, BoundsAndUnitGuess) {
  wb::Cloud c;
  c.points->push_back(pcl::PointXYZ(-1, 0, 2));
  c.points->push_back(pcl::PointXYZ(3, -4, 2.5f));
  const auto b = wb::computeBounds(c);
  EXPECT_EQ(b.min, Eigen::Vector3f(-1, -4, 2));
  EXPECT_EQ(b.max, Eigen::Vector3f(3, 0, 2.5f));
  EXPECT_EQ(wb::guessUnit(b), "m");  // extent 4 < 5
  c.points->push_back(pcl::PointXYZ(300, 0, 0));
  EXPECT_EQ(wb::guessUnit(wb::computeBounds(c)), "mm");
}

TEST(Cloud, OrganisationSurvivesSubsetAndIsChecked) {
  wb::Cloud c;
  c.width = 3, c.height = 2;
  for (std::uint32_t px : {0u, 2u, 5u}) {
    c.points->push_back(pcl::PointXYZ(float(px), 0, 1));
    c.pixel.push_back(px);
  }
  EXPECT_TRUE(c.isOrganised());
  EXPECT_NO_THROW(c.checkConsistent());
  const auto s = c.subset({2, 0});
  EXPECT_EQ(s->width, 3u);
  EXPECT_EQ(s->height, 2u);
  EXPECT_EQ(s->pixel, (std::vector<std::uint32_t>{5, 0}));
  c.pixel[2] = 6;  // outside 3 x 2
  EXPECT_THROW(c.checkConsistent(), std::logic_error);
  c.pixel.pop_back();  // not one per point
  EXPECT_THROW(c.checkConsistent(), std::logic_error);
  wb::Cloud list;
  list.points->push_back(pcl::PointXYZ(0, 0, 0));
  EXPECT_FALSE(list.isOrganised());
  EXPECT_TRUE(list.subset({0})->pixel.empty());
}
