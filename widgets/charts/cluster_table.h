#pragma once
// The cluster table of the workbench (Euclidean clusters, region growing,
// RANSAC with several models): per cluster id its colour swatch, point
// count, centroid and extent. Clicking a row asks for that cluster to be
// highlighted (clusterActivated); clicking it again, or a click off the rows,
// clears the highlight (id -1).
#include <Eigen/Core>
#include <QColor>
#include <QTableWidget>
#include <vector>

#include "algorithms/core/cloud.h"
#include "widgets/view/cloud_colours.h"

namespace wb {

struct ClusterStats {
  int id = 0;
  std::size_t points = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // axis-aligned extent
};

// Per label >= 0 (one label per point of `cloud`), in id order; ids without points are left out.
std::vector<ClusterStats> clusterStats(const Cloud& cloud, const std::vector<int>& labels);

// The colour of cluster `id` in the view and the table (golden-ratio hues).
// The hues repeat every kClusterColourCycle ids, so that a cluster preview
// fits the one-byte-a-point class path (clusterClasses) and the table's
// swatch is the view's colour for every id.
constexpr int kClusterColourCycle = 255;
QColor clusterColour(int id);
// The same as the bytes a class table holds.
Rgb8 clusterRgb(int id);

// The cluster preview by class (CloudView::setPointClasses): a point with
// label < 0 (unassigned) is class 0, one in cluster id is class
// 1 + id % kClusterColourCycle.
std::vector<std::uint8_t> clusterClasses(const std::vector<int>& labels);
// The table for clusterClasses: class 0 `unassigned`, class 1 + j clusterColour(j).
ClassColours clusterClassColours(Rgb8 unassigned);

class ClusterTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { IdColumn, PointsColumn, CentroidColumn, ExtentColumn, ColumnCount };

  explicit ClusterTable(QWidget* parent = nullptr);
  void setClusters(std::vector<ClusterStats> clusters);
  const std::vector<ClusterStats>& clusters() const { return clusters_; }
  int highlighted() const { return highlighted_; }

 signals:
  void clusterActivated(int id);  // -1: none

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void onClicked(int row);
  std::vector<ClusterStats> clusters_;
  int highlighted_ = -1;
};

}  // namespace wb
