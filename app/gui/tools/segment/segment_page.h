#pragma once
// Tools > Find weld seam in image (issue 19 item 6): the segmentation
// network (algorithms/vision/weld_segmenter.h) on one image, as
// `weldbench-cli segment` runs it. Choose the image (PREFIX.pcd and
// PREFIX.yaml beside PREFIX.png are proposed as its frame), optionally the
// frame's organised cloud or depth image and the intrinsics, and an ONNX model
// (default: the shipped network); the parameters come from weldSegmenterDecl()
// and weldSkeletonDecl(). The network runs through the JobRunner; the image
// view shows the mask over the image, the skeleton's samples and the ROI, the
// text its confidence, size, ROI and timings; with a frame the seam's 3-D
// points are drawn over the frame's cloud in the page's 3-D view, and "Show
// in the main window" opens that cloud there with the seam over it. A failed run (a bad image or model,
// no weld) shows its message and keeps the shown result.
#include <QImage>
#include <QWidget>
#include <memory>

#include "algorithms/core/cloud.h"
#include "algorithms/vision/weld_segmenter.h"
#include "algorithms/vision/weld_skeleton.h"
#include "widgets/job_runner.h"
#include "widgets/view/cloud_overlay.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace wb {

class CloudView;
class FrameFileRows;
class ImageOverlayView;
class StagePanel;

// One run's outcome, as the page shows it.
struct SegmentResult {
  QString imagePath;
  QString cloudPath;  // the frame's cloud or depth image (empty without a frame)
  QString model;      // the network's source ("the shipped weld network" or the file)
  cv::Mat image;      // as read (CV_8UC1, CV_16UC1 or CV_8UC3)
  vision::WeldSegmentation segmentation;
  vision::WeldSkeleton skeleton;
  QString skeletonError;  // why there is no skeleton (empty when there is one)
  bool withFrame = false;
  std::size_t roiPoints = 0;  // the frame's points inside the ROI
  CloudPtr cloud;             // the frame's points (null without a frame)
};

class SegmentPage : public QWidget {
  Q_OBJECT

 public:
  explicit SegmentPage(QWidget* parent = nullptr);
  ~SegmentPage() override;

  // The inputs, as the controls hold them. Setting the image proposes
  // PREFIX.pcd and PREFIX.yaml beside it when both exist and the frame
  // fields are empty or hold the previous proposal.
  void setImageFile(const QString& path);
  void setCloudFile(const QString& path);
  void setIntrinsicsFile(const QString& path);
  void setModelFile(const QString& path);  // empty: the shipped network
  QString imageFile() const;
  QString cloudFile() const;
  QString intrinsicsFile() const;
  QString modelFile() const;

  StagePanel* segmenterParameters() const { return segmenterParams_; }
  StagePanel* skeletonParameters() const { return skeletonParams_; }
  ImageOverlayView* imageView() const { return imageView_; }
  CloudView* view() const { return view_; }

  // Starts the network on a worker thread; finished() follows.
  void run();
  void cancel();
  bool isRunning() const;

  // The shown result (null before the first success); a failure keeps it.
  const SegmentResult* result() const { return result_.get(); }
  QString statusText() const;
  QString summaryText() const;

  // The overlay name and drawing of the seam's 3-D samples (empty without a frame or with fewer than 2 points),
  // for this page's view and the main window's.
  static const char* const kSeamOverlay;
  Overlay seamOverlay() const;

  // The page as shown, with the 3-D view's OpenGL content.
  QImage renderToImage();

 signals:
  void finished(bool ok);
  // "Show in the main window": the main window opens `cloudPath` (the frame's .pcd) unless it shows it already
  // and draws seamOverlay() over it.
  void mainViewRequested(const QString& cloudPath);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void updateButtons();
  void setStatus(const QString& text, bool error);
  void onFinished(std::shared_ptr<SegmentResult> result, const QString& error);
  void showResult();
  void writeLegends();
  void writeSummary();

  FrameFileRows* files_ = nullptr;
  QLineEdit* modelEdit_ = nullptr;
  StagePanel* segmenterParams_ = nullptr;
  StagePanel* skeletonParams_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* mainViewButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* warnings_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* legend_ = nullptr;
  QLabel* viewLegend_ = nullptr;
  ImageOverlayView* imageView_ = nullptr;
  CloudView* view_ = nullptr;
  QWidget* viewBox_ = nullptr;

  JobRunner jobs_;
  std::shared_ptr<SegmentResult> result_;
};

}  // namespace wb
