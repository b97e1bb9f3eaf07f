#pragma once
// Drawing a T-joint inspection with QPainter (QtGui only, no widgets): the
// 2-D cross-section of one slice and the per-slice chart of h, b and the
// throat along the weld. Shared by the inspection page (on screen) and the
// PDF report, so that both show the same picture.
#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <vector>

#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/inspection/tjoint_report.h"

namespace wb {

// A horizontal limit line on the size chart (e.g. "a max (C)" at 5.8 mm).
struct ChartLimit {
  QString name;
  QColor colour;
  double value_mm = 0;
};

// The limits of the chosen standard (aws: AWS D1.1, else ISO 5817 at
// `level`) that apply to h, b or the throat along the whole weld, taken from
// the grading (so they are the limits it used): nominal throat and its
// maximum and minimum, the AWS minimum leg. Empty without nominal sizes;
// `note` then says what to enter to see them.
std::vector<ChartLimit> sizeChartLimits(const TJointGrades& grades, bool aws, const std::string& level,
                                        QString* note = nullptr);

// The cross-section of slice `s` of `r`, to scale in `area`: profile points,
// both plates, root, toes, legs h and b, the line through the toes, the
// throat, the fitted face and the convexity, with their values.
void paintCrossSection(QPainter& painter, const QRectF& area, const TJointResult& r, const TJointSlice& s);

// The chart of h, b and the throat along the weld in `area`, with `limits`
// as dashed lines, `note` under the legend and slice `current` (-1: none)
// marked by a vertical line.
void paintSizeChart(QPainter& painter, const QRectF& area, const TJointResult& r, const std::vector<ChartLimit>& limits,
                    int current, const QString& note = QString());

// The plot rectangle paintSizeChart uses inside `area`, and the s range it
// spans, to map a mouse position back to a slice.
QRectF sizeChartPlotRect(const QRectF& area);
bool sizeChartSRange(const TJointResult& r, double& s0, double& s1);

// Pass / fail colours of the badges.
QColor verdictColour(const std::string& verdict);

}  // namespace wb
