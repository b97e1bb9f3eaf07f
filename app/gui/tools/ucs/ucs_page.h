#pragma once
// The cone-block user-frame (UCS) calibration page (issue 5 item 6): the
// scan (the main window's or one opened here), the taught points (PA, PB,
// PC, ... in order) with a preview of what was read, the number of blocks,
// the machined half-angle (optionally fixed), the Z rule and the checkpoint
// mode; the calibration runs on a worker thread with progress and cancel.
// The scan is drawn with each block's fitted cone, its apex marked and
// labelled, and the UCS axes (CloudView overlays); tables list the cones and
// the residuals / checkpoints per axis (seed 003 table 2), with the three
// transforms beside them, the library's warnings and refusals in the page,
// and the result saved as the file `weldbench-cli ucs --json` writes.
// Self-contained: the main window only has to open it.
#include <QImage>
#include <QWidget>
#include <memory>

#include "algorithms/core/cloud.h"
#include "calibration/ucs/ucs_calibration.h"
#include "widgets/job_runner.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace wb {

class CloudView;

class UcsPage : public QWidget {
  Q_OBJECT

 public:
  explicit UcsPage(QWidget* parent = nullptr);
  ~UcsPage() override;

  // The scan to calibrate from (shared, never modified); null clears it.
  void setScan(CloudPtr scan);
  // The main window's loaded scan: taken unless a scan was opened here.
  void offerLoadedScan(CloudPtr scan);
  // Reads a scan file on a worker thread; scanLoaded() follows.
  void openScanFile(const QString& path);
  CloudPtr scan() const { return scan_; }

  // Reads the taught points at once and shows what was read (or the problem).
  void setTaughtFile(const QString& path);
  QString taughtPreview() const;

  // Starts the calibration on a worker thread; finished() follows.
  void run();
  void cancel();
  bool isRunning() const;

  // The last successful result (null before one, and after a refused run).
  const ucs::UcsResult* result() const { return result_.get(); }
  // The message of the last failure ("" after a success).
  QString lastError() const { return lastError_; }
  // The warnings shown for the last result, one a line.
  QString warningsText() const;

  CloudView* view() const { return view_; }
  // The page as shown, with the 3D view's OpenGL content (QWidget::grab misses it).
  QImage renderToImage();

  // Writes the result as `weldbench-cli ucs --json` does, atomically. Throws InputError.
  void saveResult(const QString& path) const;

  // Overlay names in the view.
  static const QString kConesOverlay;  // "ucs cones": cones, apex markers, labels
  static const QString kFrameOverlay;  // "ucs frame": the UCS axes
  // The apex markers' colour (magenta: not in the height colours or the frame's).
  static const QColor kApexColour;

 signals:
  void scanLoaded(bool ok);
  void finished(bool ok);

 protected:
  // A language change re-translates the texts set once in the constructor (retranslateTexts).
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void updateZRuleHelp();
  void updateTaughtPreview();
  void setBusy(bool busy);
  void onScanRead(CloudPtr scan, QString error);
  void onFinished(std::shared_ptr<ucs::UcsResult> result, QString error);
  void showResult();
  void clearResult();
  void drawResult();
  void browseScan();
  void browseTaught();
  void saveDialog();
  nlohmann::json paramsFromControls() const;

  QLabel* scanCaption_ = nullptr;
  QLineEdit* scanEdit_ = nullptr;
  QPushButton* openScanButton_ = nullptr;
  QLabel* scanInfo_ = nullptr;
  QLabel* taughtCaption_ = nullptr;
  QLineEdit* taughtEdit_ = nullptr;
  QPushButton* browseTaughtButton_ = nullptr;
  QLabel* taughtPreview_ = nullptr;
  QLabel* blocksCaption_ = nullptr;
  QSpinBox* blocksSpin_ = nullptr;
  QCheckBox* fixAngleCheck_ = nullptr;
  QDoubleSpinBox* angleSpin_ = nullptr;
  QLabel* zRuleCaption_ = nullptr;
  QComboBox* zRuleBox_ = nullptr;
  QLabel* zRuleHelp_ = nullptr;
  QCheckBox* checkpointsCheck_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stepLabel_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  QLabel* errorLabel_ = nullptr;
  QLabel* warningsLabel_ = nullptr;
  QPlainTextEdit* transforms_ = nullptr;
  QTableWidget* coneTable_ = nullptr;
  QTableWidget* residualTable_ = nullptr;
  CloudView* view_ = nullptr;

  CloudPtr scan_;
  bool scanFromFile_ = false;  // opened here: the main window's scan does not replace it
  JobRunner jobs_;             // the calibration
  JobRunner scanReader_;       // reading the scan file
  std::shared_ptr<ucs::UcsResult> result_;
  CloudPtr resultScan_;   // the scan the result was computed from
  QString resultTaught_;  // the taught file of the result ("" without)
  QString lastError_;
};

}  // namespace wb
