#pragma once
// The T-joint inspection report as PDF (QPdfWriter + QPainter, QtGui only, no
// printer dialog): the same content as the HTML report of tjoint_report.h
// (verdicts with reasons, the numbers, the chart of h, b and the throat with
// the limits, one cross-section, every slice), on A4 pages.
#include <QByteArray>
#include <QString>
#include <vector>

#include "algorithms/inspection/tjoint_report.h"

namespace wb {

// Where the report's blocks went, in the order laid down: a heading (its
// text) or content under it (empty), on page `page` (1-based), from `top` to
// `bottom` in the page's units (A4 800 across). For tests of the page breaks.
struct PdfBlock {
  int page = 0;
  QString heading;
  double top = 0, bottom = 0;
};

// The PDF's bytes. `aws` chooses the standard whose limits the chart draws;
// `layout`, when given, receives the blocks. A heading always has content
// after it on its page.
QByteArray tjointPdfReport(const TJointResult& result, const TJointGrades& grades, const ReportInfo& info,
                           bool aws = false, std::vector<PdfBlock>* layout = nullptr);

// Writes it atomically (a temporary file renamed over `path`); throws InputError naming the file.
void writeTJointPdfReport(const QString& path, const TJointResult& result, const TJointGrades& grades,
                          const ReportInfo& info, bool aws = false);

}  // namespace wb
