#include "widgets/charts/histogram_widget.h"

#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <array>
#include <cmath>

namespace wb {

namespace {

double quantile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

}  // namespace

ThresholdSuggestion suggestThreshold(const std::vector<float>& distances) {
  ThresholdSuggestion s;
  if (distances.size() < 3) return s;
  std::vector<float> absd(distances.size());
  for (std::size_t i = 0; i < distances.size(); ++i) absd[i] = std::fabs(distances[i]);
  // Start from the half of the points nearest the model, then refine: the
  // window of 5 sigma holds the inliers' noise but not a surface farther off.
  double window = quantile(absd, 0.5);
  std::vector<float> near;
  for (int pass = 0; pass < 3; ++pass) {
    near.clear();
    for (float d : distances)
      if (std::fabs(d) <= window) near.push_back(d);
    if (near.size() < 3) break;
    const double med = quantile(near, 0.5);
    std::vector<float> dev(near.size());
    for (std::size_t i = 0; i < near.size(); ++i) dev[i] = std::fabs(near[i] - float(med));
    s.sigma = 1.4826 * quantile(dev, 0.5);
    if (!(s.sigma > 0)) break;
    window = 5 * s.sigma;
  }
  if (!(s.sigma > 0)) return s;
  s.threshold = 3 * s.sigma;
  // Valley of the |d| histogram (bins of sigma/4) between 1.5 and 8 sigma.
  const double width = s.sigma / 4;
  const int n = int(std::ceil(8 * s.sigma / width)) + 1;
  std::vector<int> h(std::size_t(n), 0);
  for (float d : absd) {
    const int b = int(d / width);
    if (b < n) ++h[std::size_t(b)];
  }
  const int first = int(1.5 * s.sigma / width);
  int best = -1;
  for (int b = first + 1; b + 1 < n; ++b) {
    // A valley: a minimum with more points on both sides farther out.
    if (h[b] <= h[b - 1] && h[b] < *std::max_element(h.begin() + b, h.end()) && (best < 0 || h[b] < h[best])) best = b;
  }
  if (best >= 0 && h[std::size_t(best)] < h[std::size_t(first)] / 2) {
    s.valley = (best + 0.5) * width;
    s.threshold = std::min(s.threshold, s.valley);
  }
  s.valid = true;
  return s;
}

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("histogram"));
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void HistogramWidget::setValues(std::vector<float> values, Mode mode) {
  values_ = std::move(values);
  const bool modeChanged = mode != mode_;
  mode_ = mode;
  if (modeChanged) updateGeometry();  // Threshold mode is taller by the note's line
  if (values_.empty()) {
    dataLo_ = 0;
    dataHi_ = 1;
  } else if (mode_ == Mode::Threshold) {
    // Shown all: 5 % beyond the farthest point, so the lines can be dragged past it.
    double far = 0;
    for (float v : values_) far = std::max(far, double(std::fabs(v)));
    const double a = std::max(1.05 * far, 1e-3);
    dataLo_ = -a;
    dataHi_ = a;
  } else {
    dataLo_ = quantile(values_, 0.005);
    dataHi_ = quantile(values_, 0.995);
    if (!(dataHi_ > dataLo_)) {
      dataLo_ -= 0.5;
      dataHi_ += 0.5;
    }
  }
  rebin();
}

void HistogramWidget::rebin() {
  if (mode_ == Mode::Threshold) {
    // Symmetric around zero: the band and a few times its width, or
    // everything, wide enough to show the threshold lines.
    // While a line is dragged the band keeps the width it had when the drag began (a preview
    // finishing under the mouse brings new values, not a new axis).
    if (drag_ == Drag::None || !(zoomedFor_ > 0)) zoomedFor_ = threshold_;
    const double a = showAll_ || !(zoomedFor_ > 0) ? std::max(dataHi_, 1.25 * threshold_) : kZoom * zoomedFor_;
    axisLo_ = -a;
    axisHi_ = a;
  } else {
    const double pad = 0.05 * (dataHi_ - dataLo_);
    axisLo_ = dataLo_ - pad;
    axisHi_ = dataHi_ + pad;
  }
  bins_.assign(kBins, 0);
  outside_ = 0;
  const double scale = kBins / (axisHi_ - axisLo_);
  for (float v : values_) {
    if (v < axisLo_ || v > axisHi_) {
      ++outside_;
      continue;
    }
    ++bins_[std::size_t(std::clamp(int(std::floor((v - axisLo_) * scale)), 0, kBins - 1))];
  }
  update();
}

void HistogramWidget::setRange(double lo, double hi) {
  lo_ = lo;
  hi_ = hi;
  update();
}

void HistogramWidget::setThreshold(double t) {
  const bool changed = t != threshold_;
  threshold_ = t;
  if (mode_ != Mode::Threshold || drag_ != Drag::None)
    update();
  else if (showAll_ ? 1.25 * t > axisHi_ : changed)
    rebin();
  else
    update();
}

void HistogramWidget::setShowAll(bool all) {
  if (all == showAll_) return;
  showAll_ = all;
  rebin();
}

QString HistogramWidget::outsideText() const {
  if (outside_ == 0 || mode_ != Mode::Threshold) return QString();
  return tr("%1 point(s) beyond ±%2 mm", "", int(std::min<std::size_t>(outside_, 2147483647)))
      .arg(locale().toString(qulonglong(outside_)), locale().toString(axisHi_, 'g', 3));
}

// Threshold mode keeps a line above the plot for the note of the points beyond the axis.
QRect HistogramWidget::plotRect() const { return rect().adjusted(8, mode_ == Mode::Threshold ? 22 : 6, -8, -20); }

int HistogramWidget::xOf(double value) const {
  const QRect r = plotRect();
  const double t = std::clamp((value - axisLo_) / (axisHi_ - axisLo_), 0.0, 1.0);
  return r.left() + int(std::lround(t * r.width()));
}

double HistogramWidget::valueAt(int x) const {
  const QRect r = plotRect();
  const double t = std::clamp(double(x - r.left()) / std::max(1, r.width()), 0.0, 1.0);
  return axisLo_ + t * (axisHi_ - axisLo_);
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  const QRect r = plotRect();
  p.setPen(palette().mid().color());
  p.drawRect(r.adjusted(0, 0, -1, -1));
  if (values_.empty()) {
    p.setPen(palette().text().color());
    p.drawText(r, Qt::AlignCenter, tr("no data"));
    return;
  }
  // Square-root heights so that a thin tail (the points a limit removes) still shows.
  const int peak = std::max(1, *std::max_element(bins_.begin(), bins_.end()));
  const double barWidth = double(r.width()) / kBins;
  for (int b = 0; b < kBins; ++b) {
    if (bins_[std::size_t(b)] == 0) continue;
    const double centre = axisLo_ + (b + 0.5) * (axisHi_ - axisLo_) / kBins;
    const bool kept = mode_ == Mode::Range ? centre >= lo_ && centre <= hi_ : std::fabs(centre) <= threshold_;
    const int h = int(std::lround(std::sqrt(double(bins_[std::size_t(b)]) / peak) * (r.height() - 2)));
    const QRectF bar(r.left() + b * barWidth, r.bottom() - h, std::max(1.0, barWidth - 0.5), h);
    p.fillRect(bar, kept ? QColor(60, 140, 220) : QColor(150, 150, 150));
  }
  auto handle = [&](double value, const QColor& colour) {
    const int x = xOf(value);
    p.setPen(QPen(colour, 2));
    p.drawLine(x, r.top(), x, r.bottom());
    p.setBrush(colour);
    const QPoint tri[3] = {{x - 6, r.top()}, {x + 6, r.top()}, {x, r.top() + 9}};
    p.drawPolygon(tri, 3);
  };
  const QColor handleColour(230, 120, 20);
  if (mode_ == Mode::Range) {
    handle(lo_, handleColour);
    handle(hi_, handleColour);
  } else {
    handle(-threshold_, handleColour);
    handle(threshold_, handleColour);
    p.setPen(QPen(palette().text().color(), 1, Qt::DotLine));
    p.drawLine(xOf(0), r.top(), xOf(0), r.bottom());
  }
  p.setPen(palette().text().color());
  const QRect labels(r.left(), r.bottom() + 2, r.width(), 16);
  const QLocale l = locale();
  p.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, l.toString(axisLo_, 'g', 4));
  p.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, l.toString(axisHi_, 'g', 4));
  const QString current = mode_ == Mode::Range
                              ? QStringLiteral("%1 … %2").arg(l.toString(lo_, 'g', 5), l.toString(hi_, 'g', 5))
                              : QStringLiteral("±%1").arg(l.toString(threshold_, 'g', 4));
  p.drawText(labels, Qt::AlignHCenter | Qt::AlignVCenter, current);
  const QString note = outsideText();
  if (!note.isEmpty()) p.drawText(QRect(r.left(), 2, r.width(), r.top() - 4), Qt::AlignRight | Qt::AlignVCenter, note);
}

void HistogramWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || values_.empty()) return;
  const int x = event->pos().x();
  // The nearest handle within 10 px.
  struct Candidate {
    Drag drag;
    int x;
  };
  const std::array<Candidate, 2> candidates =
      mode_ == Mode::Range
          ? std::array<Candidate, 2>{{{Drag::Lo, xOf(lo_)}, {Drag::Hi, xOf(hi_)}}}
          : std::array<Candidate, 2>{{{Drag::Threshold, xOf(threshold_)}, {Drag::Threshold, xOf(-threshold_)}}};
  int best = 11;
  drag_ = Drag::None;
  for (const Candidate& c : candidates) {
    if (std::abs(c.x - x) < best) {
      best = std::abs(c.x - x);
      drag_ = c.drag;
    }
  }
}

void HistogramWidget::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) {
    const int x = event->pos().x();
    const bool near = mode_ == Mode::Range
                          ? std::min(std::abs(x - xOf(lo_)), std::abs(x - xOf(hi_))) <= 10
                          : std::min(std::abs(x - xOf(threshold_)), std::abs(x - xOf(-threshold_))) <= 10;
    setCursor(near ? Qt::SizeHorCursor : Qt::ArrowCursor);
    return;
  }
  const double v = valueAt(event->pos().x());
  if (drag_ == Drag::Lo) {
    lo_ = std::min(v, hi_);
    emit rangeEdited(lo_, hi_);
  } else if (drag_ == Drag::Hi) {
    hi_ = std::max(v, lo_);
    emit rangeEdited(lo_, hi_);
  } else {
    threshold_ = std::max(std::fabs(v), 1e-6);
    emit thresholdEdited(threshold_);
  }
  update();
}

void HistogramWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ != Drag::None) mouseMoveEvent(event);
  const bool rezoom = drag_ == Drag::Threshold && !showAll_;
  drag_ = Drag::None;
  if (rezoom) rebin();  // the band's new width
}

}  // namespace wb
