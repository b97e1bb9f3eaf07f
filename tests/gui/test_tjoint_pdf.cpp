// The T-joint PDF report (issue 21 item 10) on a simulated weld, graded
// with a nominal throat so that the chart draws the ISO 5817 throat limits:
// its legend lists every line the chart draws ("a min" was dropped for want
// of room), and no heading is the last thing on a page, however far down
// the content before it pushes it (a heading was orphaned at a page end).
#include <QCoreApplication>
#include <QImage>
#include <QPainter>
#include <QtTest>

#include "algorithms/core/params.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/inspection/tjoint_report.h"
#include "algorithms/inspection/weld_standards.h"
#include "algorithms/simulation/scan_simulator.h"
#include "app/gui/tools/inspection/tjoint_drawing.h"
#include "app/gui/tools/inspection/tjoint_pdf.h"
#include "tests/gui/gui_test_support.h"

namespace {

// Pixels of `colour` (within a few levels: antialiasing) in `area`.
int pixelsOf(const QImage& image, const QRectF& area, const QColor& colour) {
  int n = 0;
  const QRect r = area.toAlignedRect().intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= 12 && std::abs(c.green() - colour.green()) <= 12 &&
          std::abs(c.blue() - colour.blue()) <= 12)
        ++n;
    }
  return n;
}

}  // namespace

class TJointPdfTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nlohmann::json o = {{"seed", 6201},          {"spacing_mm", 0.3},     {"weld_length_mm", 60.0},
                        {"base_width_mm", 60.0}, {"rib_height_mm", 30.0}, {"noise_mm", 0.03},
                        {"leg_height_mm", 6.0},  {"leg_width_mm", 6.0},   {"convexity_mm", 0.2}};
    const wb::SimulatedScan scan = wb::simulate("tjoint", o);
    result_ = wb::inspectTJoint(*scan.cloud, wb::validateParams(wb::tjointDecl(), nlohmann::json::object(), "test"));
    QVERIFY(!result_.slices.empty());
    wb::GradingOptions options;
    options.level = "C";
    options.nominal_throat_mm = 4.2;  // the legs' 6 / sqrt(2): limits on both sides
    grades_ = wb::gradeTJoint(result_, options);
    info_.scan_name = "tjoint.pcd";
    info_.date = "2026-12-25 11:00";
  }

  void theChartLegendListsEveryLimitItDraws() {
    const std::vector<wb::ChartLimit> limits = wb::sizeChartLimits(grades_, false, "C");
    QCOMPARE(int(limits.size()), 3);  // nominal a, a max (C), a min (C)
    // As the PDF draws it: the column's width (800 - 2 x 42 units), 240 high.
    const QRectF area(0, 0, 716, 240);
    QImage image(716, 240, QImage::Format_RGB32);
    image.fill(Qt::white);
    {
      QPainter p(&image);
      wb::paintSizeChart(p, area, result_, limits, -1);
    }
    wb::test::saveScreenshot(image, QStringLiteral("tjoint_pdf_chart.png"));
    // The legend sits above the plot; each limit's dashed swatch in its colour there.
    const QRectF legendBand(area.left(), area.top(), area.width(), wb::sizeChartPlotRect(area).top() - area.top());
    for (const wb::ChartLimit& l : limits)
      QVERIFY2(pixelsOf(image, legendBand, l.colour) >= 10,
               qPrintable(QStringLiteral("no legend entry for %1 (%2 pixels of its colour above the plot)")
                              .arg(l.name)
                              .arg(pixelsOf(image, legendBand, l.colour))));
  }

  void noHeadingEndsAPage() {
    // Warnings at the top push everything after them down a line each, so
    // that every heading meets the end of a page for some count.
    int pages = 0;
    for (int warnings = 0; warnings <= 48; ++warnings) {
      wb::TJointResult r = result_;
      for (int k = 0; k < warnings; ++k) r.warnings.push_back("warning " + std::to_string(k));
      std::vector<wb::PdfBlock> layout;
      const QByteArray pdf = wb::tjointPdfReport(r, grades_, info_, false, &layout);
      QVERIFY(pdf.startsWith("%PDF"));
      QVERIFY(!layout.empty());
      pages = std::max(pages, layout.back().page);
      for (std::size_t k = 0; k < layout.size(); ++k) {
        if (layout[k].heading.isEmpty()) continue;
        const bool followed = k + 1 < layout.size() && layout[k + 1].page == layout[k].page;
        QVERIFY2(followed, qPrintable(QStringLiteral("with %1 warnings the heading \"%2\" ends page %3")
                                          .arg(warnings)
                                          .arg(layout[k].heading)
                                          .arg(layout[k].page)));
      }
    }
    QVERIFY(pages >= 2);
  }

 private:
  wb::TJointResult result_;
  wb::TJointGrades grades_;
  wb::ReportInfo info_;
};

QTEST_MAIN(TJointPdfTest)
#include "test_tjoint_pdf.moc"
