#pragma once
// Tools > Production records (issue 22 §3): the results database a job
// records into, charted as `weldbench-cli spc` charts it. Choose the database
// (an SQLite file or a postgresql:// connection string), the part type and
// quantity, and filter by station, time and verdict; the chart options come
// from spcDecl() and gradingDecl(). The series is read and evaluated on a
// worker thread (production/spc_report.h, the CLI's code); the page draws the
// control chart and its moving-range (or range) chart, the run rules' flags,
// the limits and the capability. Clicking a point asks for that inspection's
// report (reportRequested); Export CSV writes the chart's points.
#include <QWidget>
#include <memory>
#include <optional>

#include "production/results_store.h"
#include "production/spc_report.h"
#include "widgets/job_runner.h"

class QCheckBox;
class QComboBox;
class QDateTimeEdit;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace wb {

class ControlChart;
class StagePanel;

// One evaluation, as the page shows it.
struct ProductionChart {
  QString database;  // as the store describes itself
  production::SeriesQuery query;
  production::SpcOptions options;
  std::vector<production::SeriesPoint> series;
  production::SpcReport report;
};

class ProductionPage : public QWidget {
  Q_OBJECT

 public:
  explicit ProductionPage(QWidget* parent = nullptr);
  ~ProductionPage() override;

  // Opens the database and fills the part types (and for the first, its stations and quantities).
  // A failure shows its message and keeps what was shown.
  bool openDatabase(const QString& target);
  QString database() const;

  QComboBox* partTypeBox() const { return partType_; }
  QComboBox* quantityBox() const { return quantity_; }
  QComboBox* stationBox() const { return station_; }
  QComboBox* verdictBox() const { return verdict_; }
  StagePanel* chartParameters() const { return spcParams_; }
  StagePanel* gradingParameters() const { return gradingParams_; }
  ControlChart* chart() const { return chart_; }
  ControlChart* spreadChart() const { return spreadChart_; }
  // Time filter: both ends or neither (UTC).
  void setTimeRange(const QDateTime& from, const QDateTime& to);
  void clearTimeRange();

  // Reads the series and evaluates it on a worker thread; finished() follows.
  void run();
  bool isRunning() const;
  const ProductionChart* shown() const { return shown_.get(); }
  QString statusText() const;
  QString summaryText() const;

  // The chart's points as `weldbench-cli spc --csv` writes them.
  bool exportCsv(const QString& path);

 signals:
  void finished(bool ok);
  // A point was clicked and its inspection has a report file; the main window opens it with the desktop.
  void reportRequested(const QString& path, const QString& inspectionId);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void fillChoices();
  void setStatus(const QString& text, bool error);
  void show(std::shared_ptr<ProductionChart> chart);
  void openPoint(int index);
  production::SeriesQuery query() const;

  QLineEdit* databaseEdit_ = nullptr;
  QComboBox* partType_ = nullptr;
  QComboBox* quantity_ = nullptr;
  QComboBox* station_ = nullptr;
  QComboBox* verdict_ = nullptr;
  QCheckBox* timeFilter_ = nullptr;
  QDateTimeEdit* from_ = nullptr;
  QDateTimeEdit* to_ = nullptr;
  StagePanel* spcParams_ = nullptr;
  StagePanel* gradingParams_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* exportButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* summary_ = nullptr;
  ControlChart* chart_ = nullptr;
  ControlChart* spreadChart_ = nullptr;

  JobRunner jobs_;
  QString database_;
  std::shared_ptr<ProductionChart> shown_;
};

}  // namespace wb
