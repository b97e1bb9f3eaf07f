#include "app/gui/tools/inspection/tjoint_pdf.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/inspection/standard_texts.h"
#include "app/gui/tools/inspection/tjoint_drawing.h"
#include "widgets/number_text.h"

namespace wb {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }
// A verdict or level of the grade in the UI language (standard_texts.h).
QString word(const std::string& s) { return QCoreApplication::translate(kStandardScope, s.c_str()); }

// Logical page: A4 at 800 units across (1 unit = 0.2625 mm).
constexpr double kPageW = 800, kPageH = 800 * 297.0 / 210.0, kMargin = 42;

// Lays text and pictures down the pages, starting a new page when one is full.
class PageFlow {
 public:
  PageFlow(QPdfWriter& writer, QPainter& painter, std::vector<PdfBlock>* layout)
      : writer_(writer), p_(painter), layout_(layout) {
    begin();
  }

  QPainter& painter() { return p_; }
  double y() const { return y_; }
  void advance(double dy) { y_ += dy; }
  // Content from `top` down to the current position (a table row, a chart, a picture).
  void laid(double top) { record(QString(), top); }
  double width() const { return kPageW - 2 * kMargin; }
  double left() const { return kMargin; }

  // Room for `h` more units on this page, else a new page (returns true then).
  bool need(double h) {
    if (y_ + h <= kPageH - kMargin - 18) return false;
    newPage();
    return true;
  }
  void newPage() {
    footer();
    writer_.newPage();
    begin();
  }
  void finish() { footer(); }

  void font(int px, bool bold = false, bool italic = false) {
    QFont f = p_.font();
    f.setPixelSize(px);
    f.setBold(bold);
    f.setItalic(italic);
    p_.setFont(f);
  }
  // Wrapped text across the column (or `w` from `x`); advances past it.
  void text(const QString& t, QColor colour = QColor(29, 31, 36), double x = -1, double w = -1) {
    if (x < 0) x = left();
    if (w < 0) w = width() - (x - left());
    const QRectF r = p_.boundingRect(QRectF(x, y_, w, 10000), Qt::TextWordWrap, t);
    need(r.height());
    p_.setPen(colour);
    p_.drawText(QRectF(x, y_, w, r.height() + 2), Qt::TextWordWrap, t);
    const double top = y_;
    y_ += r.height() + 2;
    if (!inHeading_) laid(top);
  }
  // A heading kept with the first `next` units of what follows it: never
  // the last thing on a page (issue 21 item 10).
  void heading(const QString& t, double next = 48) {
    need(kHeadingHeight + next);
    const double top = y_;
    y_ += 12;
    font(15, true);
    inHeading_ = true;
    text(t);
    inHeading_ = false;
    p_.setPen(QColor(216, 216, 224));
    p_.drawLine(QPointF(left(), y_), QPointF(left() + width(), y_));
    y_ += 6;
    font(11);
    record(t, top);
  }

 private:
  // 12 above, the 15 px bold line and 6 below.
  static constexpr double kHeadingHeight = 12 + 20 + 6;

  void begin() {
    ++page_;
    y_ = kMargin;
  }
  void record(const QString& heading, double top) {
    if (layout_) layout_->push_back({page_, heading, top, y_});
  }
  void footer() {
    QFont f = p_.font();
    QFont small = f;
    small.setPixelSize(9);
    small.setBold(false);
    p_.setFont(small);
    p_.setPen(QColor(120, 120, 120));
    p_.drawText(QRectF(kMargin, kPageH - kMargin, kPageW - 2 * kMargin, 14), Qt::AlignRight,
                QCoreApplication::translate("wb::TJointPdf", "page %1").arg(page_));
    p_.setFont(f);
  }

  QPdfWriter& writer_;
  QPainter& p_;
  std::vector<PdfBlock>* layout_;
  double y_ = kMargin;
  int page_ = 0;
  bool inHeading_ = false;
};

// A pass/fail badge at (x, y); returns its width.
double badge(QPainter& p, double x, double y, const QString& label, const std::string& verdict) {
  const QFontMetricsF fm(p.font());
  const double w = fm.horizontalAdvance(label) + 18, h = fm.height() + 6;
  p.setPen(Qt::NoPen);
  p.setBrush(verdictColour(verdict));
  p.drawRoundedRect(QRectF(x, y, w, h), h / 2, h / 2);
  p.setPen(Qt::white);
  p.drawText(QRectF(x, y, w, h), Qt::AlignCenter, label);
  return w;
}

// A table of rows; the first row is the header, repeated on each new page;
// columns of the given widths; the last column of row r in rowColours[r].
void table(PageFlow& f, const std::vector<QStringList>& rows, const std::vector<double>& widths,
           const std::vector<QColor>& rowColours = {}) {
  QPainter& p = f.painter();
  const double h = QFontMetricsF(p.font()).height() + 5;
  auto drawRow = [&](std::size_t r) {
    const bool header = r == 0;
    QFont font = p.font();
    font.setBold(header);
    p.setFont(font);
    double x = f.left();
    for (std::size_t c = 0; c < widths.size() && c < std::size_t(rows[r].size()); ++c) {
      const QRectF cell(x, f.y(), widths[c], h);
      p.setPen(QColor(216, 216, 224));
      p.setBrush(header ? QColor(240, 241, 245) : QColor(255, 255, 255));
      p.drawRect(cell);
      const bool coloured = r < rowColours.size() && rowColours[r].isValid() && c + 1 == widths.size();
      p.setPen(coloured ? rowColours[r] : QColor(29, 31, 36));
      p.drawText(cell.adjusted(5, 0, -5, 0), (c == 0 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter,
                 rows[r][int(c)]);
      x += widths[c];
    }
    font.setBold(false);
    p.setFont(font);
    const double top = f.y();
    f.advance(h);
    f.laid(top);
  };
  if (rows.empty()) return;
  f.need(2 * h);
  drawRow(0);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (f.need(h)) drawRow(0);
    drawRow(r);
  }
}

void levelsBlock(PageFlow& f, const nlohmann::json& summary, const QString& title) {
  QPainter& p = f.painter();
  f.heading(title, 60);  // the standard's line and the first level
  f.font(10, false, true);
  f.text(qs(summary.value("standard", "")) + ": " + qs(summary.value("title", "")), QColor(80, 80, 80));
  f.font(11);
  if (!summary.contains("levels")) return;
  for (const auto& [lv, L] : summary["levels"].items()) {
    f.need(40);
    f.advance(4);
    f.font(11, true);
    const double w = badge(p, f.left(), f.y(), word(lv) + ": " + word(L.value("verdict", "")), L.value("verdict", ""));
    f.font(11);
    const double x = f.left() + std::max(w, 150.0) + 10;
    QStringList lines;
    for (const auto& r : L["reasons"]) lines << qs(r.get<std::string>());
    const double y0 = f.y();
    f.text(lines.join(QStringLiteral("\n")), QColor(29, 31, 36), x);
    for (const auto& n : L["notes"]) f.text(qs(n.get<std::string>()), QColor(110, 110, 110), x);
    f.advance(std::max(0.0, y0 + 20 - f.y()));
  }
}

}  // namespace

QByteArray tjointPdfReport(const TJointResult& r, const TJointGrades& g, const ReportInfo& info, bool aws,
                           std::vector<PdfBlock>* layout) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter writer(&buffer);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(300);
    writer.setTitle(QCoreApplication::translate("wb::TJointPdf", "T-joint weld report - %1").arg(qs(info.scan_name)));
    writer.setCreator(qs(info.generator));
    QPainter p(&writer);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(writer.width() / kPageW, writer.width() / kPageW);
    PageFlow f(writer, p, layout);

    const std::string level = g.options.level;
    const nlohmann::json& iso = g.iso.summary;
    f.font(20, true);
    f.text(QCoreApplication::translate("wb::TJointPdf", "T-joint fillet weld inspection"));
    f.font(11);
    f.text(QCoreApplication::translate("wb::TJointPdf", "Scan: %1    Date: %2    Points: %3    Method: %4")
               .arg(qs(info.scan_name), qs(info.date))
               .arg(r.points_in)
               .arg(r.method == "paper"
                        ? QCoreApplication::translate("wb::TJointPdf", "region growing and FPFH (for comparison)")
                        : QCoreApplication::translate("wb::TJointPdf", "default (WeldBench)")));
    f.text(QCoreApplication::translate("wb::TJointPdf",
                                       "Weld length: %1 mm in %2 slices    Nominal throat a: %3    Nominal leg: %4")
               .arg(fixedText(r.weld_length_mm, 1))
               .arg(r.slices.size())
               .arg(g.options.nominal_throat_mm > 0 ? fixedText(g.options.nominal_throat_mm, 2) + " mm"
                                                    : QCoreApplication::translate("wb::TJointPdf", "not given"))
               .arg(g.options.nominal_leg_mm > 0 ? fixedText(g.options.nominal_leg_mm, 2) + " mm"
                                                 : QCoreApplication::translate("wb::TJointPdf", "not given")));
    f.advance(8);
    // The verdict at the required level.
    f.font(14, true);
    p.setPen(QColor(29, 31, 36));
    const QString req = QCoreApplication::translate("wb::TJointPdf", "ISO 5817 level %1 required:").arg(qs(level));
    p.drawText(QPointF(f.left(), f.y() + 18), req);
    const double bx = f.left() + QFontMetricsF(p.font()).horizontalAdvance(req) + 12;
    const std::string verdict = iso.value("verdict", "not graded");
    badge(p, bx, f.y(), word(verdict).toUpper(), verdict);
    f.advance(32);
    f.font(11);
    f.text(qs(iso.value("reason", "")), QColor(80, 80, 80));
    f.text(QCoreApplication::translate("wb::TJointPdf", "Welding angle %1 ± %2 deg (from the two plate planes).")
               .arg(fixedText(r.angle_deg, 3), fixedText(r.angle_uncertainty_deg, 4)));
    for (const auto& w : r.warnings)
      f.text(QCoreApplication::translate("wb::TJointPdf", "Warning: %1").arg(qs(w)), QColor(179, 92, 0));

    // The numbers.
    f.heading(QCoreApplication::translate("wb::TJointPdf", "Measurements along the weld"));
    const std::vector<std::pair<std::string, QString>> rows = {
        {"leg_height_mm", QCoreApplication::translate("wb::TJointPdf", "leg height h, root to toe on the rib (mm)")},
        {"leg_width_mm", QCoreApplication::translate("wb::TJointPdf", "leg width b, root to toe on the base (mm)")},
        {"throat_mm", QCoreApplication::translate("wb::TJointPdf", "throat a (mm)")},
        {"convexity_mm", QCoreApplication::translate("wb::TJointPdf", "convexity (mm, negative = concave)")},
        {"face_width_mm", QCoreApplication::translate("wb::TJointPdf", "face width, toe to toe (mm)")},
        {"asymmetry_mm", QCoreApplication::translate("wb::TJointPdf", "asymmetry |h - b| (mm)")},
        {"toe_angle_base_deg", QCoreApplication::translate("wb::TJointPdf", "toe angle on the base (deg)")},
        {"toe_angle_rib_deg", QCoreApplication::translate("wb::TJointPdf", "toe angle on the rib (deg)")},
        {"area_mm2", QCoreApplication::translate("wb::TJointPdf", "cross-section area (mm²)")}};
    std::vector<QStringList> cells = {
        {QCoreApplication::translate("wb::TJointPdf", "quantity"), QCoreApplication::translate("wb::TJointPdf", "mean"),
         QCoreApplication::translate("wb::TJointPdf", "min"), QCoreApplication::translate("wb::TJointPdf", "max"),
         QCoreApplication::translate("wb::TJointPdf", "std"),
         QCoreApplication::translate("wb::TJointPdf", "std. error"),
         QCoreApplication::translate("wb::TJointPdf", "slices")}};
    for (const auto& [key, name] : rows) {
      const auto it = r.summary.find(key);
      if (it == r.summary.end()) {
        cells.push_back({name, QCoreApplication::translate("wb::TJointPdf", "not measured"), "", "", "", "", ""});
        continue;
      }
      const MetricSummary& m = it->second;
      cells.push_back({name, fixedText(m.mean, 3), fixedText(m.min, 3), fixedText(m.max, 3), fixedText(m.std, 3),
                       fixedText(m.n > 0 ? m.std / std::sqrt(double(m.n)) : 0, 4), QString::number(m.n)});
    }
    table(f, cells, {286, 70, 70, 70, 70, 70, 80});
    f.font(10);
    f.text(QCoreApplication::translate("wb::TJointPdf",
                                       "Plate noise %1 mm (RMS about the fitted planes), point spacing about %2 mm.")
               .arg(fixedText(r.noise_mm, 3), fixedText(r.spacing_mm, 3)),
           QColor(110, 110, 110));
    f.font(11);

    // The chart.
    QString note;
    const std::vector<ChartLimit> limits = sizeChartLimits(g, aws, aws ? "statically loaded" : level, &note);
    f.heading(QCoreApplication::translate("wb::TJointPdf", "Leg height h, leg width b and throat a along the weld"),
              250);
    f.need(250);
    const double chartTop = f.y();
    paintSizeChart(p, QRectF(f.left(), f.y(), f.width(), 240), r, limits, -1, note);
    f.advance(248);
    f.laid(chartTop);

    // Grading.
    levelsBlock(f, iso, QCoreApplication::translate("wb::TJointPdf", "ISO 5817 quality levels"));
    levelsBlock(f, g.aws.summary, QCoreApplication::translate("wb::TJointPdf", "AWS D1.1 fillet weld profile"));

    // One cross-section: the middle measured slice.
    const TJointSlice* shown = nullptr;
    for (std::size_t k = 0; k < r.slices.size() && !shown; ++k) {
      const auto& s = r.slices[(r.slices.size() / 2 + k) % r.slices.size()];
      if (s.valid) shown = &s;
    }
    if (shown) {
      f.heading(QCoreApplication::translate("wb::TJointPdf", "One cross-section (the middle of the weld)"), 380);
      f.need(380);
      const double top = f.y();
      paintCrossSection(p, QRectF(f.left(), top, 380, 370), r, *shown);
      const double x = f.left() + 400;
      const QStringList lines = {
          QCoreApplication::translate("wb::TJointPdf", "leg height h: %1 mm").arg(fixedText(shown->leg_height_mm, 3)),
          QCoreApplication::translate("wb::TJointPdf", "leg width b: %1 mm").arg(fixedText(shown->leg_width_mm, 3)),
          QCoreApplication::translate("wb::TJointPdf", "throat a: %1 mm").arg(fixedText(shown->throat_mm, 3)),
          r.measures_face
              ? QCoreApplication::translate("wb::TJointPdf", "convexity: %1 mm").arg(fixedText(shown->convexity_mm, 3))
              : QCoreApplication::translate("wb::TJointPdf", "convexity: not measured"),
          r.measures_face ? QCoreApplication::translate("wb::TJointPdf", "toe angles, base / rib: %1 / %2 deg")
                                .arg(fixedText(shown->toe_angle_base_deg, 1), fixedText(shown->toe_angle_rib_deg, 1))
                          : QString(),
          r.measures_face
              ? QCoreApplication::translate("wb::TJointPdf", "area: %1 mm²").arg(fixedText(shown->area_mm2, 2))
              : QString(),
          QCoreApplication::translate("wb::TJointPdf", "points in the slice: %1").arg(shown->points)};
      for (const auto& l : lines)
        if (!l.isEmpty()) f.text(l, QColor(29, 31, 36), x, f.width() - 400);
      f.font(10);
      f.text(QCoreApplication::translate(
                 "wb::TJointPdf",
                 "Blue: the scan's points in the slice; orange: the fitted face; dashed: the line through the toes; "
                 "green: the throat; red: the legs from the root line; purple: the convexity."),
             QColor(110, 110, 110), x, f.width() - 400);
      f.font(11);
      f.advance(std::max(0.0, top + 378 - f.y()));
      f.laid(top);  // the picture
    }

    // Every slice.
    f.heading(QCoreApplication::translate("wb::TJointPdf", "Slices (ISO 5817 verdict at level %1)").arg(qs(level)));
    std::vector<QStringList> sl = {
        {QCoreApplication::translate("wb::TJointPdf", "s (mm)"), QCoreApplication::translate("wb::TJointPdf", "h (mm)"),
         QCoreApplication::translate("wb::TJointPdf", "b (mm)"), QCoreApplication::translate("wb::TJointPdf", "a (mm)"),
         QCoreApplication::translate("wb::TJointPdf", "convexity"),
         QCoreApplication::translate("wb::TJointPdf", "min toe angle"),
         QCoreApplication::translate("wb::TJointPdf", "verdict")}};
    std::vector<QColor> colours = {QColor()};
    f.font(10);
    for (std::size_t i = 0; i < r.slices.size(); ++i) {
      const auto& s = r.slices[i];
      std::string v = "not measured";
      if (i < g.iso.slices.size() && g.iso.slices[i].contains(level))
        v = g.iso.slices[i][level].value("verdict", "not measured");
      if (s.valid)
        sl.push_back({fixedText(s.s_mm, 1), fixedText(s.leg_height_mm, 3), fixedText(s.leg_width_mm, 3),
                      fixedText(s.throat_mm, 3), r.measures_face ? fixedText(s.convexity_mm, 3) : QString(),
                      r.measures_face ? fixedText(std::min(s.toe_angle_base_deg, s.toe_angle_rib_deg), 1) : QString(),
                      word(v)});
      else
        sl.push_back({fixedText(s.s_mm, 1), "", "", "", "", "", qs(v)});
      colours.push_back(verdictColour(v));
    }
    table(f, sl, {100, 100, 100, 100, 100, 110, 106}, colours);
    f.font(11);

    f.heading(QCoreApplication::translate("wb::TJointPdf", "Method and limits"));
    f.font(10);
    f.text(QCoreApplication::translate(
               "wb::TJointPdf",
               "Limits: %1 (%2) and %3 (%4). The tables are data files; check them against the editions on the "
               "drawing. Generated by %5 on %6.")
               .arg(qs(iso.value("standard", "")), qs(iso.value("table", "")), qs(g.aws.summary.value("standard", "")),
                    qs(g.aws.summary.value("table", "")), qs(info.generator), qs(info.date)),
           QColor(80, 80, 80));
    f.finish();
  }
  buffer.close();
  return bytes;
}

void writeTJointPdfReport(const QString& path, const TJointResult& result, const TJointGrades& grades,
                          const ReportInfo& info, bool aws) {
  const QByteArray bytes = tjointPdfReport(result, grades, info, aws);
  if (!bytes.startsWith("%PDF")) throwInput(path.toStdString(), "the PDF could not be made");
  writeFileAtomically(path.toStdString(), std::string(bytes.constData(), std::size_t(bytes.size())));
}

}  // namespace wb
