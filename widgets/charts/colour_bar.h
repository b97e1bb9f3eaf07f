#pragma once
// A horizontal colour bar for the distance-to-model colour map: the map of
// cloud_colours.h (heightColour) from `lo` to `hi`, with the two ends and
// zero (when inside) labelled in the unit, and a title. The workbench shows
// it only while the points are coloured by that map.
#include <QString>
#include <QWidget>

namespace wb {

class ColourBar : public QWidget {
  Q_OBJECT

 public:
  explicit ColourBar(QWidget* parent = nullptr);

  // The colour map runs from heightColour(0) at lo to heightColour(1) at hi.
  void setRange(double lo, double hi, const QString& unit);
  void setTitle(const QString& title);
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  QString unit() const { return unit_; }
  QString title() const { return title_; }
  // The range as the bar writes it: "-3.00 … 3.00 mm".
  QString rangeText() const;
  // The text written at a value's tick ("-3.00").
  QString valueText(double value) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int decimals() const;
  double lo_ = 0, hi_ = 1;
  QString unit_;
  QString title_;
};

}  // namespace wb
