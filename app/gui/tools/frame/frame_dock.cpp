#include "app/gui/tools/frame/frame_dock.h"

#include <QAction>
#include <QEvent>
#include <QFileInfo>
#include <QMainWindow>
#include <algorithm>

#include "algorithms/vision/frame_io.h"
#include "app/gui/tools/frame/frame_files.h"
#include "app/gui/tools/frame/frame_view.h"
#include "widgets/job_runner.h"
#include "widgets/view/cloud_view.h"

namespace wb {

namespace {

constexpr int kDockWidthPx = 640;  // the widest it starts, beside the 3-D view

}  // namespace

FrameDock::FrameDock(CloudView* cloudView, QWidget* parent) : QDockWidget(parent), cloudView_(cloudView) {
  setObjectName(QStringLiteral("frameDock"));
  setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
  frameView_ = new FrameView(this);
  setWidget(frameView_);
  openAction_ = new QAction(this);
  openAction_->setObjectName(QStringLiteral("openFrameAction"));
  jobs_ = new JobRunner(this);
  frameView_->followJobs(jobs_);
  connect(frameView_, &FrameView::failed, this, &FrameDock::failed);

  // A pixel clicked in the image: its point marked in the 3-D view.
  connect(frameView_, &FrameView::pointClicked, this, [this](const Eigen::Vector3d& p) {
    Overlay overlay;
    overlay.on_top = true;  // the point lies in the surface
    const double extent = cloudView_->bounds().extent();
    overlay.markers.push_back({p, std::max(0.5, 0.012 * extent), QColor(255, 60, 60)});
    cloudView_->setOverlay(QLatin1String(kPixelOverlay), overlay);
  });
  // A point picked in the 3-D view: its pixel marked in the image.
  connect(cloudView_, &CloudView::measurementChanged, this, [this] {
    if (!cloudView_->pickedPoints().empty()) frameView_->markPoint(cloudView_->pickedPoints().back());
  });
  connect(jobs_, &JobRunner::failed, this, [this](const QString& message) { emit failed(jobs_->what(), message); });
  retranslate();
}

FrameDock::~FrameDock() = default;

void FrameDock::retranslate() {
  setWindowTitle(tr("Frame"));
  openAction_->setText(tr("Open &frame…"));
  openAction_->setToolTip(
      tr("A camera frame (image, organised cloud or depth image, intrinsics) or a stereo pair, shown beside the "
         "3-D view; the frame's cloud becomes the scan"));
}

void FrameDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDockWidget::changeEvent(event);
}

void FrameDock::expectFrame(const QString& cloudPath, PendingFrame frame) {
  expectedPath_ = cloudPath;
  expected_ = std::move(frame);
}

void FrameDock::onCloudShown(const QString& path) {
  PendingFrame expected = std::move(expected_);
  expected_.reset();
  if (expected && *expected && QFileInfo(path) == QFileInfo(expectedPath_)) {
    showFrame(*expected);
    return;
  }
  if (frameView_->isStereo()) return;
  // Another scan: this frame's image no longer belongs to what the 3-D view shows.
  frameView_->clear();
  cloudView_->removeOverlay(QLatin1String(kPixelOverlay));
  hide();
}

void FrameDock::showFrame(std::shared_ptr<const vision::Frame> frame) {
  cloudView_->removeOverlay(QLatin1String(kPixelOverlay));
  frameView_->setFrame(std::move(frame));
  showDock();
}

void FrameDock::openStereo(const FrameFiles& files) {
  const std::string left = files.left.toStdString(), right = files.right.toStdString(),
                    stereo = files.stereo.toStdString();
  const QString calibration = files.stereo;
  jobs_->start(files.stereo, [this, left, right, stereo, calibration](Progress& progress) -> JobRunner::Finish {
    progress.setStep("reading the stereo pair");
    auto pair = std::make_shared<vision::StereoPair>(vision::readStereoPair(left, right, stereo));
    progress.setProgress(1);
    return [this, pair, calibration] {
      cloudView_->removeOverlay(QLatin1String(kPixelOverlay));
      frameView_->setStereo(*pair, calibration);
      showDock();
    };
  });
}

void FrameDock::showDock() {
  if (isVisible()) {
    raise();
    return;
  }
  // The first time: half the 3-D view's width (at most kDockWidthPx), so that both stay usable.
  const int width = std::min(kDockWidthPx, cloudView_->width() / 2);
  show();
  raise();
  if (sized_) return;
  sized_ = true;
  if (auto* window = qobject_cast<QMainWindow*>(parentWidget())) window->resizeDocks({this}, {width}, Qt::Horizontal);
}

}  // namespace wb
