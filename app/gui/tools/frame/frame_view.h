#pragma once
// The image view of a camera frame beside the 3-D view (issue 14 item 5):
// the frame's image in an ImageOverlayView (zoom, pan, and the masks, edges
// and chains later stages draw over it), with a line under it that says what
// is under the cursor: the pixel (u, v) and its 3-D point from the frame's
// organised cloud (x, y, z mm in the camera frame), or "no depth". A click on
// a pixel marks it and emits its point; markPoint marks the pixel a 3-D point
// projects to through the frame's intrinsics.
//
// A stereo pair is shown left and right side by side; "Rectified" remaps
// both through cv::stereoRectify of the pair's calibration (on a JobRunner)
// and draws horizontal lines across both every kEpipolarSpacingPx pixels,
// along which a point of one image lies in the other when the rectification
// is right.
#include <Eigen/Core>
#include <QMetaType>
#include <QPoint>
#include <QPointF>
#include <QWidget>
#include <memory>
#include <optional>

#include "algorithms/vision/frame.h"
#include "algorithms/vision/frame_io.h"

class QCheckBox;
class QLabel;
class QProgressBar;
class QToolButton;

namespace wb {

class ImageOverlayView;
class JobRunner;

class FrameView : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kEpipolarSpacingPx = 40;

  explicit FrameView(QWidget* parent = nullptr);
  ~FrameView() override;

  // A frame: its image shown and fitted, the marks gone.
  void setFrame(std::shared_ptr<const vision::Frame> frame);
  // A stereo pair, as read (not rectified); `calibrationFile` (its stereo.yaml) names it when it does not rectify.
  void setStereo(const vision::StereoPair& pair, const QString& calibrationFile);
  void clear();

  ImageOverlayView* imageView() const { return view_; }
  std::shared_ptr<const vision::Frame> frame() const { return frame_; }
  bool isStereo() const { return stereo_ != nullptr; }

  // The frame's 3-D point at pixel (u, v) (camera frame, mm); nullopt outside the image or without depth.
  std::optional<Eigen::Vector3f> pointAt(int u, int v) const;
  // What the readout says about pixel (u, v), as hovering it does.
  void hoverPixel(int u, int v);
  // As a click on pixel (u, v): marks it and emits pointClicked when it has depth.
  void clickPixel(int u, int v);
  // Marks the pixel `p` (camera frame, mm) projects to through the intrinsics; false
  // (and no mark) when it is behind the camera or outside the image.
  bool markPoint(const Eigen::Vector3d& p);

  // The pixel and point last hovered or clicked (the readout's), and the marked pixel (OpenCV coordinates).
  std::optional<QPoint> shownPixel() const { return shownPixel_; }
  std::optional<Eigen::Vector3f> shownPoint() const { return shownPoint_; }
  std::optional<QPointF> markedPixel() const;
  QString readoutText() const;

  // Stereo: the "Rectified" box, whether the rectified pair is shown, and the epipolar lines drawn.
  QCheckBox* rectifiedBox() const { return rectifiedBox_; }
  bool showsRectified() const { return showsRectified_; }
  int epipolarLineCount() const;

  // A progress bar and Cancel under the image while `runner` (the view's own, or the dock's reading) is busy.
  void followJobs(JobRunner* runner);
  QProgressBar* progressBar() const { return progress_; }

 signals:
  // A click on a pixel with depth: its point (camera frame, mm).
  void pointClicked(const Eigen::Vector3d& point);
  // A stereo rectification failed (the calibration does not rectify); the raw pair stays.
  void failed(const QString& what, const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void showReadout();
  void showStereo(bool rectified);
  void rectify();

  ImageOverlayView* view_ = nullptr;
  QLabel* readout_ = nullptr;
  QCheckBox* rectifiedBox_ = nullptr;
  JobRunner* jobs_ = nullptr;
  JobRunner* busyRunner_ = nullptr;  // the runner the progress bar shows
  QProgressBar* progress_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
  std::shared_ptr<const vision::Frame> frame_;
  std::shared_ptr<const vision::StereoPair> stereo_;
  QString calibrationFile_;
  cv::Mat rectifiedLeft_, rectifiedRight_;
  bool showsRectified_ = false;
  std::optional<QPoint> shownPixel_;
  std::optional<Eigen::Vector3f> shownPoint_;
  bool shownClicked_ = false;                   // the readout is the clicked pixel, not only hovered
  std::optional<Eigen::Vector3d> markedPoint_;  // the 3-D point whose pixel is marked
  QPoint pressPos_;
  bool pressed_ = false;
};

}  // namespace wb

Q_DECLARE_METATYPE(Eigen::Vector3d)
