#pragma once
// The T-joint inspection page (issue 6): run the fillet-weld inspection of
// algorithms/inspection on a scan (the main window's, or one opened here) on
// a worker thread with progress and cancel; see the joint in 3D with the two
// fitted planes, the root line and the current slice plane; scrub the slice
// along the weld and see its cross-section with toes, legs, throat and
// convexity drawn and their values; the chart of h, b and the throat along
// the weld with the limits; the verdict badges per level with their reasons;
// export the HTML and PDF reports. Grading options (level, standard, nominal
// sizes) regrade the last result at once; method and slice step need a run.
// Self-contained: the main window only opens it.
#include <QElapsedTimer>
#include <QImage>
#include <QWidget>
#include <functional>
#include <map>
#include <memory>

#include "algorithms/core/cloud.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/inspection/tjoint_report.h"
#include "app/gui/tools/inspection/tjoint_drawing.h"
#include "widgets/job_runner.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;

namespace wb {

class CloudView;
class CrossSectionView;
class SizeChartView;

class InspectionPage : public QWidget {
  Q_OBJECT

 public:
  explicit InspectionPage(QWidget* parent = nullptr);
  ~InspectionPage() override;

  // The scan to inspect (shown at once; the last result is cleared). `name`
  // names it in messages and reports.
  void setScan(CloudPtr cloud, const QString& name);
  // Reads a scan on a worker thread (what "Open scan…" does after its dialog);
  // scanLoaded or a message in the status line follows.
  void openScan(const QString& path);
  CloudPtr scan() const { return cloud_; }

  // The inputs, as the controls hold them.
  void setMethod(const QString& method);  // "default" or "paper"
  void setLevel(const QString& level);    // "B", "C" or "D"
  void setStandard(bool aws);             // false: ISO 5817, true: AWS D1.1
  void setSliceStep(double mm);
  void setNominalThroat(double mm);  // 0: not given
  void setNominalLeg(double mm);     // 0: not given

  // Starts the inspection on a worker thread; finished() follows.
  void run();
  void cancel();
  bool isRunning() const { return jobs_.isBusy(); }

  // The last result (null before the first success, and after a failure).
  const TJointResult* result() const { return result_.get(); }
  const TJointGrades* grades() const { return grades_.get(); }
  int currentSlice() const;
  void setCurrentSlice(int index);
  // The status line: the library's message after a failure.
  QString statusText() const;
  // The limit lines the chart draws now (for the standard and level chosen).
  std::vector<ChartLimit> chartLimits() const;

  // Writes the reports atomically; throw InputError naming the file.
  void exportHtml(const QString& path) const;
  void exportPdf(const QString& path) const;
  // The inputs as a production job (README "Production jobs") for `weldbench-cli run-job` and `watch`: the command
  // tjoint with this page's method, slice step, level and nominal sizes, for `partType` at `station`, recorded into
  // `database` (an SQLite file relative to the job, or postgresql://...). Checked as run-job reads it, then written
  // atomically; throws InputError naming the file and the problem (nothing written).
  // `recipe` (optional): the preprocessing recipe the job runs first (tjoint --recipe), relative to the job or
  // absolute.
  void saveJob(const QString& path, const QString& partType, const QString& station, const QString& database,
               const QString& recipe = QString()) const;
  // Asks for the part type, station, database and the job's file, then saves it; with a recipe source
  // (setJobRecipeSource) its recipe is written beside the job as NAME_recipe.json and named in it.
  void saveJobDialog();
  // Writes the recipe a saved job should run to the path given; false when there is none (the main window: the
  // workbench's shown layer).
  void setJobRecipeSource(std::function<bool(const QString& path)> source) { jobRecipe_ = std::move(source); }

  // The page as shown, with the 3D view's OpenGL content.
  QImage renderToImage();

 signals:
  void finished(bool ok);
  void scanLoaded(bool ok);

 protected:
  // A language change re-translates the texts set once in the constructor (retranslateTexts).
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void browseScan();
  void onFinished(std::shared_ptr<TJointResult> result, QString error, bool cancelled = false);
  // Run, Open and Cancel (and the status line, when running) for a job running or not.
  void showRunning(bool running);
  void regrade();
  void showResult();
  void clearResult();
  void showSlice(int index);
  void updateBadges();
  void updateOverlays();
  void setStatus(const QString& text, bool error);
  bool awsSelected() const;
  std::string requiredLevel() const;
  ReportInfo reportInfo() const;

  QPushButton* openButton_ = nullptr;
  QLabel* scanLabel_ = nullptr;
  QComboBox* methodBox_ = nullptr;
  QComboBox* levelBox_ = nullptr;
  QComboBox* standardBox_ = nullptr;
  QDoubleSpinBox* stepSpin_ = nullptr;
  QDoubleSpinBox* throatSpin_ = nullptr;
  QDoubleSpinBox* legSpin_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* htmlButton_ = nullptr;
  QPushButton* pdfButton_ = nullptr;
  QPushButton* jobButton_ = nullptr;
  std::function<bool(const QString&)> jobRecipe_;
  QProgressBar* progress_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  CloudView* view_ = nullptr;
  CrossSectionView* section_ = nullptr;
  SizeChartView* chart_ = nullptr;
  QSlider* sliceSlider_ = nullptr;
  QSpinBox* sliceSpin_ = nullptr;
  QLabel* sliceLabel_ = nullptr;
  std::map<std::string, QLabel*> values_;  // per quantity, beside the cross-section
  QLabel* headlineBadge_ = nullptr;
  QLabel* headlineReason_ = nullptr;
  std::vector<std::pair<QLabel*, QLabel*>> levelBadges_;  // badge, reason per level of the standard
  QLabel* angleLabel_ = nullptr;
  QLabel* notesLabel_ = nullptr;
  QLabel* warningsLabel_ = nullptr;

  CloudPtr cloud_;
  QString scanName_;
  // "<scan folder>/<scan>_report.<extension>", where the export dialogs start.
  QString proposedReportPath(const QString& extension) const;
  JobRunner jobs_;          // the inspection
  QElapsedTimer runClock_;  // started by Run
  JobRunner loader_;        // reading a scan
  std::shared_ptr<TJointResult> result_;
  std::shared_ptr<TJointGrades> grades_;
};

}  // namespace wb
