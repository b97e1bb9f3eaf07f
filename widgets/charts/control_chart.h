#pragma once
// A Shewhart control chart (issue 22, Tools > Production records): the
// values in inspection order, the centre line and control limits, the
// specification limits, the baseline the limits came from shaded, and the
// points that break a run rule in red. Hovering a point shows its text and
// rules; clicking it emits pointActivated (the page opens that inspection).
// Drawn for 100,000 points by reducing the line to each pixel column's
// minimum and maximum; flagged points are always drawn one by one.
#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <vector>

namespace wb {

struct ControlChartModel {
  std::vector<double> values;
  double center = 0, lower = 0, upper = 0;  // control limits
  std::optional<double> lsl, usl;           // specification limits
  std::size_t baseline_begin = 0, baseline_end = 0;
  std::vector<QString> rules;  // per point: the rules it completes, "" for none (empty: none flagged)
  std::vector<QString> tips;   // per point: what it is (part, time, station); may be empty
  QString title, y_label;
};

class ControlChart : public QWidget {
  Q_OBJECT

 public:
  explicit ControlChart(QWidget* parent = nullptr);

  void setModel(ControlChartModel model);
  const ControlChartModel& model() const { return model_; }
  void setEmptyText(const QString& text);
  void clear();

  // The point drawn nearest to `pos` within a few pixels, or -1.
  int pointAt(const QPoint& pos) const;
  // Where point i is drawn (widget coordinates); for tests and the page.
  QPointF pointPosition(int i) const;
  int flaggedCount() const;
  // The y range drawn (the data's and every limit, with a margin).
  double yMin() const { return y0_; }
  double yMax() const { return y1_; }

  QSize sizeHint() const override { return {640, 240}; }
  QSize minimumSizeHint() const override { return {280, 140}; }

 signals:
  void pointActivated(int index);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QRectF plotRect() const;
  QPointF map(double i, double v) const;
  int nearestFlagged(const QPoint& pos, double radius) const;
  ControlChartModel model_;
  double y0_ = 0, y1_ = 1;
  int hover_ = -1;
  QString empty_;
};

}  // namespace wb
