#pragma once
// The T-joint inspection report as PDF (QPdfWriter + QPainter, QtGui only, no
// printer dialog): the same content as the HTML report of tjoint_report.h
// (verdicts with reasons, the numbers, the chart of h, b and the throat with
// the limits, one cross-section, every slice), on A4 pages.
#include <QByteArray>
#include <QString>

#include "algorithms/inspection/tjoint_report.h"

namespace wb {

// The PDF's bytes. `aws` chooses the standard whose limits the chart draws.
QByteArray tjointPdfReport(const TJointResult& result, const TJointGrades& grades, const ReportInfo& info,
                           bool aws = false);

// Writes it atomically (a temporary file renamed over `path`); throws InputError naming the file.
void writeTJointPdfReport(const QString& path, const TJointResult& result, const TJointGrades& grades,
                          const ReportInfo& info, bool aws = false);

}  // namespace wb
