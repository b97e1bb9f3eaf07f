#pragma once
// The hand-eye calibration page (issue 4): load the robot poses and the target
// observations (pose CSV, images, or 3-D features), pick the setup and the
// convention (the first pose is decoded at once, so a wrong convention shows),
// run on a worker thread with progress, see base, flange poses, camera and
// target in 3D, the residual table with outliers highlighted and a bar chart,
// the uncertainty and the warnings, the tool and frame as each robot vendor's
// pendant takes them, save the JSON and export the vendor frames. A changed
// input clears the result (Save and Export wait for the next run).
// Self-contained: the main window only has to add it as a page.
#include <QImage>
#include <QWidget>
#include <memory>

#include "calibration/handeye/handeye.h"
#include "widgets/job_runner.h"

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace wb {

class FramesView;
class ResidualChart;

class HandEyePage : public QWidget {
  Q_OBJECT

 public:
  enum class TargetKind { PoseCsv, Images, Points3d };

  explicit HandEyePage(QWidget* parent = nullptr);
  ~HandEyePage() override;

  // The inputs, as the controls hold them (also for tests and a session).
  void setSetup(calib::HandEyeSetup setup);
  void setRobotFile(const QString& path);
  void setTargetFile(const QString& path, TargetKind kind = TargetKind::PoseCsv);
  void setConvention(const QString& name);  // "auto" or a convention name
  void setGrid(const QString& grid);
  void setIntrinsics(const QString& intrinsics);  // empty: calibrate from the images
  void setSkipUndetected(bool skip);              // images: drop those without the target

  // Starts the calibration on a worker thread; finished() follows.
  void run();
  void cancel();
  bool isRunning() const;

  // The last result (null before the first success).
  const calib::HandEyeResult* result() const { return result_.get(); }
  QString lastError() const { return lastError_; }
  // The decoded first robot pose shown under the convention box.
  QString posePreview() const;

  // The page as shown, with the 3D view's OpenGL content (QWidget::grab misses it).
  QImage renderToImage();

  // Writes the JSON result / the exports (PREFIX.yaml, _abb, _kuka, _fanuc, _ur). Throws InputError.
  void saveJson(const QString& path) const;
  QStringList exportFrames(const QString& prefix) const;

 signals:
  void finished(bool ok);

 protected:
  // A language change re-translates the texts set once in the constructor (retranslateTexts).
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void updatePreview();
  void onFinished(std::shared_ptr<calib::HandEyeResult> result, QString error);
  void showResult();
  void showPendantValues();
  // Any input changed: the shown result no longer belongs to the inputs.
  void clearResult();
  // Grid, intrinsics and skipping apply to images only.
  void updateImageInputs();
  void browseRobot();
  void browseTarget();

  QComboBox* setupBox_ = nullptr;
  QLineEdit* robotEdit_ = nullptr;
  QComboBox* targetKindBox_ = nullptr;
  QLineEdit* targetEdit_ = nullptr;
  QComboBox* conventionBox_ = nullptr;
  QLineEdit* gridEdit_ = nullptr;
  QLineEdit* intrinsicsEdit_ = nullptr;
  QCheckBox* skipBox_ = nullptr;
  QGroupBox* inputs_ = nullptr;
  QLabel* previewLabel_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QPushButton* exportButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* summaryLabel_ = nullptr;
  QLabel* warningsLabel_ = nullptr;
  QTableWidget* table_ = nullptr;
  QComboBox* pendantBox_ = nullptr;
  QTableWidget* pendantTable_ = nullptr;
  ResidualChart* chart_ = nullptr;
  FramesView* frames_ = nullptr;
  QLabel* framesCaption_ = nullptr;

  JobRunner jobs_;
  std::shared_ptr<calib::HandEyeResult> result_;
  calib::PoseList robotPoses_;  // of the last run, for the 3D view
  QString lastError_;
  int inputsVersion_ = 0;  // counts input changes; a run's result of older inputs is dropped
};

}  // namespace wb
