#include "widgets/charts/cluster_table.h"

#include <QEvent>
#include <QHeaderView>
#include <QLocale>
#include <QPixmap>
#include <cmath>

namespace wb {

std::vector<ClusterStats> clusterStats(const Cloud& cloud, const std::vector<int>& labels) {
  std::vector<ClusterStats> all;
  const auto& pts = *cloud.points;
  const std::size_t n = std::min(labels.size(), pts.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int l = labels[i];
    if (l < 0) continue;
    if (std::size_t(l) >= all.size()) all.resize(std::size_t(l) + 1);
    ClusterStats& s = all[std::size_t(l)];
    const Eigen::Vector3d p = pts[i].getVector3fMap().cast<double>();
    if (s.points == 0) s.min = s.max = p;
    s.min = s.min.cwiseMin(p);
    s.max = s.max.cwiseMax(p);
    s.centroid += p;
    ++s.points;
  }
  std::vector<ClusterStats> out;
  for (std::size_t l = 0; l < all.size(); ++l) {
    if (all[l].points == 0) continue;
    all[l].id = int(l);
    all[l].centroid /= double(all[l].points);
    out.push_back(all[l]);
  }
  return out;
}

QColor clusterColour(int id) {
  const int k = id >= 0 ? id % kClusterColourCycle : id;
  return QColor::fromHsvF(std::fmod(k * 0.618034, 1.0), 0.85, 0.95);
}

Rgb8 clusterRgb(int id) {
  const QColor q = clusterColour(id);
  return Rgb8{std::uint8_t(q.red()), std::uint8_t(q.green()), std::uint8_t(q.blue())};
}

std::vector<std::uint8_t> clusterClasses(const std::vector<int>& labels) {
  std::vector<std::uint8_t> out(labels.size());
  for (std::size_t k = 0; k < labels.size(); ++k)
    out[k] = labels[k] < 0 ? 0 : static_cast<std::uint8_t>(1 + labels[k] % kClusterColourCycle);
  return out;
}

ClassColours clusterClassColours(Rgb8 unassigned) {
  ClassColours c;
  c.rgb[0] = unassigned;
  for (int j = 0; j < kClusterColourCycle; ++j) c.rgb[std::size_t(1 + j)] = clusterRgb(j);
  return c;
}

ClusterTable::ClusterTable(QWidget* parent) : QTableWidget(parent) {
  setObjectName(QStringLiteral("clusterTable"));
  setColumnCount(ColumnCount);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  setToolTip(tr("Click a row to highlight that cluster in the view; click it again to show all."));
  verticalHeader()->hide();
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(true);
  connect(this, &QTableWidget::cellClicked, this, [this](int row, int) { onClicked(row); });
  retranslate();
}

void ClusterTable::retranslate() {
  setHorizontalHeaderLabels({tr("Id"), tr("Points"), tr("Centroid (mm)"), tr("Extent (mm)")});
}

void ClusterTable::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QTableWidget::changeEvent(event);
}

void ClusterTable::setClusters(std::vector<ClusterStats> clusters) {
  clusters_ = std::move(clusters);
  highlighted_ = -1;
  clearSelection();
  setRowCount(int(clusters_.size()));
  const QLocale locale;
  auto vec = [&](const Eigen::Vector3d& v, const QString& sep) {
    return locale.toString(v.x(), 'f', 1) + sep + locale.toString(v.y(), 'f', 1) + sep + locale.toString(v.z(), 'f', 1);
  };
  for (int row = 0; row < int(clusters_.size()); ++row) {
    const ClusterStats& s = clusters_[std::size_t(row)];
    QPixmap swatch(14, 14);
    swatch.fill(clusterColour(s.id));
    auto* id = new QTableWidgetItem(QIcon(swatch), QString::number(s.id));
    id->setData(Qt::UserRole, s.id);
    setItem(row, IdColumn, id);
    auto* count = new QTableWidgetItem(locale.toString(qulonglong(s.points)));
    count->setData(Qt::UserRole, qulonglong(s.points));
    count->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(row, PointsColumn, count);
    auto* centroid = new QTableWidgetItem(vec(s.centroid, QStringLiteral(", ")));
    centroid->setToolTip(tr("Centroid (mm): %1").arg(centroid->text()));
    setItem(row, CentroidColumn, centroid);
    auto* extent = new QTableWidgetItem(vec(s.max - s.min, QStringLiteral(" × ")));
    extent->setToolTip(tr("Extent along x, y, z (mm): %1").arg(extent->text()));
    setItem(row, ExtentColumn, extent);
  }
}

void ClusterTable::onClicked(int row) {
  if (row < 0 || row >= int(clusters_.size())) return;
  const int id = clusters_[std::size_t(row)].id;
  if (id == highlighted_) {
    highlighted_ = -1;
    clearSelection();
  } else {
    highlighted_ = id;
  }
  emit clusterActivated(highlighted_);
}

}  // namespace wb
