#pragma once
// A line chart of one series against a shared x quantity (the angle round a
// pipe saddle, the distance along a seam): axes with the two ends of each
// range labelled, the series as a line (gaps where the x step jumps, e.g. an
// unseen stretch of seam) or as dots, a title, and a note when empty; a
// marker (a vertical line) may show one x, e.g. the section looked at.
#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <limits>
#include <vector>

namespace wb {

class SeriesChart : public QWidget {
  Q_OBJECT

 public:
  explicit SeriesChart(QWidget* parent = nullptr);

  // `gap` > 0: consecutive points further apart in x than this are not joined.
  void setSeries(std::vector<QPointF> points, const QColor& colour, double gap = 0);
  void setLabels(const QString& title, const QString& x_label, const QString& y_label);
  void setEmptyText(const QString& text);
  // The marker at x (NaN: none); clear() removes it too.
  void setMarker(double x);
  double marker() const { return marker_; }
  void clear();

  const std::vector<QPointF>& points() const { return points_; }
  QString title() const { return title_; }
  // The y range drawn (the data's, widened to a visible span).
  double yMin() const { return y0_; }
  double yMax() const { return y1_; }

  QSize sizeHint() const override { return {420, 180}; }
  QSize minimumSizeHint() const override { return {240, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<QPointF> points_;
  QColor colour_ = QColor(255, 150, 20);
  double gap_ = 0;
  double marker_ = std::numeric_limits<double>::quiet_NaN();
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
  QString title_, xLabel_, yLabel_, empty_;
};

}  // namespace wb
