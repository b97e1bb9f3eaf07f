#pragma once
// Tools > Seam from images (issue 15 item 8): the mono + depth seam of one
// camera frame (algorithms/vision/seam_lift.h), as `weldbench-cli seam
// --image --cloud --intrinsics` finds it, or the seam of a stereo pair
// (stereo_seam.h), as `seam --left --right --stereo` does (its chains drawn
// over the rectified left image, its triangulated points and curve in 3-D
// without a cloud; the preview shows the left image's edges as read). Choose the frame (PREFIX.pcd and
// PREFIX.yaml beside PREFIX.png are proposed; the main window offers the
// frame it shows), the region of interest (the whole image, a rectangle drawn
// on the image with the mouse, or seed 004's grey-level rule on the image or
// on the view taken at high exposure, as the CLI's --roi x,y,w,h, --roi grey
// and --roi-image), and the parameters from monoSeamDecl() and
// bsplineFitDecl(), the method (default | paper001) among them.
//
// Live preview: every change of an edge or chain parameter or of the ROI
// recomputes the edges and the chains (vision::findSeamEdges, the seam's own
// first two steps) on a worker thread; while one preview runs, further
// changes are collected and only the latest is computed next, so a dragged
// slider never queues work and never blocks the event loop. The image shows
// the edge pixels, each chain in its own colour and the ROI.
//
// "Find the seam" runs vision::findMonoSeam through the JobRunner (progress,
// Cancel): the seam chains are drawn in their colours, the chains it rejected
// grey and dashed with the reason in their tool tip; the 3-D view shows the
// frame's cloud with the lifted seam points and the B-spline; a chart shows
// each fitted point's distance to the curve along the seam. "Save seam…"
// writes the points as CSV x,y,z (atomically, as `seam -o`); "Make plan…"
// hands them to the planning page's pipe-intersection planner with the
// frame's cloud (as `saddle SCAN --seam SEAM.csv`). A refusal (no chain or no
// seam in the ROI, an ROI outside the image, a file that cannot be read)
// shows its message and keeps the shown seam.
#include <QImage>
#include <QRect>
#include <QWidget>
#include <memory>

#include "algorithms/core/cloud.h"
#include "algorithms/vision/seam_lift.h"
#include "algorithms/vision/stereo_seam.h"
#include "widgets/job_runner.h"
#include "widgets/view/cloud_overlay.h"

class QComboBox;
class QStackedWidget;
class QLineEdit;
class QLabel;
class QProgressBar;
class QPushButton;
class QToolButton;

namespace wb {

class CloudView;
class FrameFileRows;
class ImageOverlayView;
class SeriesChart;
class StagePanel;

// One run's outcome, as the page shows it.
struct SeamPageResult {
  QString imagePath, cloudPath, intrinsicsPath;
  cv::Rect roi;  // searched (empty: the whole image)
  vision::SeamMethod method = vision::SeamMethod::Default;
  QString methodText;  // as the summary names it
  // A stereo pair's seam (imagePath the left image, cloudPath the right, intrinsicsPath the calibration): `seam`
  // holds its chains (rectified left pixels), triangulated points (as `lifted`), fit and points; no cloud.
  bool stereo = false;
  vision::StereoSeam stereoSeam;
  QImage rectifiedLeft;     // the image the chains are drawn over
  double minSeamShare = 0;  // the run's min_seam_fraction (the rejected chains' reason)
  vision::MonoSeam seam;
  std::vector<double> residualsMm;  // of seam.fitted to the curve, in order along it
  CloudPtr cloud;                   // the frame's points
};

class SeamPage : public QWidget {
  Q_OBJECT

 public:
  // What the seam is found in: one frame (image, organised cloud, intrinsics; seed 001) or a stereo pair (left,
  // right, stereo.yaml; seed 004), as `seam --image` or `seam --left --right --stereo`.
  enum class Source { Frame, StereoPair };
  // How the region of interest is chosen.
  enum class RoiMode { WholeImage, Drawn, GreyRule };

  explicit SeamPage(QWidget* parent = nullptr);
  ~SeamPage() override;

  // The frame's files, as the fields hold them (setting the image proposes its PREFIX.pcd and PREFIX.yaml).
  void setImageFile(const QString& path);
  void setCloudFile(const QString& path);
  void setIntrinsicsFile(const QString& path);
  QString imageFile() const;
  QString cloudFile() const;
  QString intrinsicsFile() const;
  // The form, and a stereo pair's files (left, right, stereo.yaml; the left proposes the other two).
  void setSource(Source source);
  Source source() const;
  void setStereoFiles(const QString& left, const QString& right, const QString& stereo);

  // The region of interest: the mode, and the rectangle (drawn, set here, or the grey rule's; empty for the
  // whole image). setRoi chooses RoiMode::Drawn, as drawing does.
  void setRoiMode(RoiMode mode);
  RoiMode roiMode() const;
  void setRoi(const QRect& pixels);
  QRect roi() const;
  // The grey-level rule's image taken at high exposure (the CLI's --roi-image; empty: the frame's image itself).
  void setRoiImageFile(const QString& path);
  QString roiImageFile() const;

  StagePanel* seamParameters() const { return seamParams_; }      // the frame's (monoSeamDecl)
  StagePanel* stereoParameters() const { return stereoParams_; }  // the pair's (stereoSeamDecl)
  StagePanel* fitParameters() const { return fitParams_; }
  ImageOverlayView* imageView() const { return imageView_; }
  CloudView* view() const { return view_; }
  SeriesChart* residualChart() const { return residualChart_; }
  QToolButton* drawRoiButton() const { return drawButton_; }

  // Starts the seam on a worker thread; finished() follows.
  void run();
  void cancel();
  bool isRunning() const;
  // The live preview: whether one is computing or waiting, and how many have been shown.
  bool isPreviewing() const;
  int previewCount() const { return previewsShown_; }
  // Whether the last preview reused the gradients of the one before (only a threshold, the linking or the ROI
  // within the same crop changed).
  bool previewReusedGradients() const { return lastEdges_ && lastEdges_->reused_gradients; }
  // The edge pixels of the last preview (over the whole image, CV_8U) and its chains' count.
  const cv::Mat& previewEdges() const { return previewEdges_; }
  std::size_t previewChainCount() const { return previewChains_; }

  // The shown seam (null before the first success); a failure keeps it.
  const SeamPageResult* result() const { return result_.get(); }
  QString statusText() const;
  QString summaryText() const;
  QString previewText() const;
  // The numbers as the summary shows them (the same formatting), for the tests' comparison with the CLI.
  static QString chainCountText(std::size_t chains);
  static QString rmsText(double rmsMm);

  // Writes the seam's points (CSV x,y,z) atomically; false and the message in the status line on error.
  bool saveSeamTo(const QString& path);

  // The page as shown, with the 3-D view's OpenGL content.
  QImage renderToImage();

 signals:
  void finished(bool ok);
  void previewShown();
  // "Make plan…": plan on the frame's cloud with the seam's points (camera frame, mm).
  void planRequested(const QString& cloudPath, const std::vector<Eigen::Vector3d>& seam);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void updateButtons();
  void setStatus(const QString& text, bool error);
  void schedulePreview();
  void startPreview();
  void onFinished(std::shared_ptr<SeamPageResult> result, const QString& error);
  void showResult();
  void showRoi();
  void writeLegends();
  void writeSummary();
  void browseSave();
  // The ROI a run or preview uses on an image of `size`, or a message why there is none.
  bool roiFor(const cv::Size& size, cv::Rect& roi, QString& why) const;
  // The image the preview and the ROI are on (the frame's, or the pair's left) and the source's parameters.
  QString previewImageFile() const;
  StagePanel* activeParams() const;
  void runStereo();

  FrameFileRows* files_ = nullptr;
  FrameFileRows* stereoFiles_ = nullptr;
  QComboBox* sourceCombo_ = nullptr;
  QStackedWidget* fileStack_ = nullptr;
  StagePanel* stereoParams_ = nullptr;
  QImage previewDisplay_;  // the preview's image as shown (the view may show a rectified left image instead)
  QComboBox* roiCombo_ = nullptr;
  QLineEdit* roiImageEdit_ = nullptr;
  QToolButton* drawButton_ = nullptr;
  QLabel* roiLabel_ = nullptr;
  StagePanel* seamParams_ = nullptr;
  StagePanel* fitParams_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QPushButton* planButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* preview_ = nullptr;
  QLabel* legend_ = nullptr;
  QLabel* viewLegend_ = nullptr;
  ImageOverlayView* imageView_ = nullptr;
  CloudView* view_ = nullptr;
  SeriesChart* residualChart_ = nullptr;

  JobRunner jobs_;         // the seam
  JobRunner previewJobs_;  // the live preview
  bool previewPending_ = false;
  int previewsShown_ = 0;
  std::shared_ptr<const cv::Mat> image_;  // the image the preview last read, and its path
  QString imagePath_;
  QRect drawnRoi_;     // drawn or set (RoiMode::Drawn)
  QRect greyRoi_;      // the grey rule's on image_ (RoiMode::GreyRule; empty until computed)
  QString greyError_;  // why the grey rule found none
  std::shared_ptr<const vision::SeamEdges> lastEdges_;  // the last preview's, on image_ (its gradients are reused)
  cv::Mat previewEdges_;
  std::size_t previewChains_ = 0;
  std::shared_ptr<SeamPageResult> result_;
};

}  // namespace wb
