#pragma once
// "The graphic display method" (issue 3): a histogram of one per-point value
// (a pass-through field, the distances to a RANSAC plane) with the stage's
// limits drawn on it as handles the operator drags. In Range mode two handles
// are a [min, max] pair; in Threshold mode one handle is a distance
// threshold t, drawn at -t and +t (the distances are signed). In Threshold
// mode the axis is zoomed to the band, ±kZoom t (issue 21 item 8: a 0.06 mm
// band was a sliver of a ±75 mm axis), unless showAll; the points beyond the
// axis are counted and named above the plot ("N points beyond ±x mm").
#include <QString>
#include <QWidget>
#include <cstddef>
#include <vector>

namespace wb {

// A threshold for the distances to a fitted model, from the noise of the
// points near it: sigma = 1.4826 * MAD of the distances within a window
// around zero (refined twice), suggested = 3 sigma, lowered to the valley of
// the |distance| histogram when that valley lies nearer (a second surface
// close below, e.g. the table 2 mm under a plate).
struct ThresholdSuggestion {
  double sigma = 0;
  double valley = 0;  // 0 when no valley was found
  double threshold = 0;
  bool valid = false;
};
ThresholdSuggestion suggestThreshold(const std::vector<float>& distances);

class HistogramWidget : public QWidget {
  Q_OBJECT

 public:
  enum class Mode { Range, Threshold };
  static constexpr int kBins = 120;
  // Threshold mode, zoomed: the axis spans ±kZoom × the threshold.
  static constexpr double kZoom = 4;

  explicit HistogramWidget(QWidget* parent = nullptr);

  // The values to count. Range mode: the axis spans their 0.5 and 99.5
  // percentiles. Threshold mode: ±kZoom × the threshold, or with showAll the
  // farthest |value| and the threshold lines. An empty list shows "no data".
  void setValues(std::vector<float> values, Mode mode);
  Mode mode() const { return mode_; }
  // Sets the handles without emitting (the panel is the source of truth).
  // A new threshold re-zooms the axis to it, except while a line is dragged
  // (the axis stays under the mouse; it follows on release).
  void setRange(double lo, double hi);
  void setThreshold(double t);
  // Threshold mode: the whole range of the values instead of the band.
  void setShowAll(bool all);
  bool showAll() const { return showAll_; }
  // How many values lie beyond the axis (not drawn, named above the plot).
  std::size_t outsideCount() const { return outside_; }
  // The note above the plot ("" when every value is on the axis).
  QString outsideText() const;
  double rangeLo() const { return lo_; }
  double rangeHi() const { return hi_; }
  double threshold() const { return threshold_; }
  double axisMin() const { return axisLo_; }
  double axisMax() const { return axisHi_; }
  const std::vector<int>& bins() const { return bins_; }

  // Widget x of a value and back (for tests that drag a handle).
  int xOf(double value) const;
  double valueAt(int x) const;

  QSize sizeHint() const override { return {320, mode_ == Mode::Threshold ? 156 : 140}; }  // + the note's line
  QSize minimumSizeHint() const override { return {160, 90}; }

 signals:
  void rangeEdited(double lo, double hi);
  void thresholdEdited(double t);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  enum class Drag { None, Lo, Hi, Threshold };
  QRect plotRect() const;
  void rebin();

  std::vector<float> values_;
  std::vector<int> bins_;
  std::size_t outside_ = 0;
  bool showAll_ = false;
  Mode mode_ = Mode::Range;
  double dataLo_ = 0, dataHi_ = 1;
  double axisLo_ = 0, axisHi_ = 1;
  double lo_ = 0, hi_ = 1, threshold_ = 1;
  double zoomedFor_ = 0;  // the threshold the zoomed axis spans kZoom times
  Drag drag_ = Drag::None;
};

}  // namespace wb
