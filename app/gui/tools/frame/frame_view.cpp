#include "app/gui/tools/frame/frame_view.h"

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "algorithms/vision/stereo_seam.h"
#include "app/gui/tools/frame/frame_image.h"
#include "widgets/job_runner.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/view/image_overlay_view.h"

namespace wb {

namespace {

// A click that moves less than this (screen pixels) is a click, not a pan.
constexpr int kClickSlopPx = 3;

QString mm(double v) { return fixedText(v, 2); }

// Left and right side by side in one picture, the left one's pixels at the same coordinates.
QImage sideBySide(const cv::Mat& left, const cv::Mat& right) {
  const QImage l = displayImage(left), r = displayImage(right);
  QImage both(l.width() + r.width(), std::max(l.height(), r.height()), QImage::Format_RGB888);
  both.fill(Qt::black);
  QPainter painter(&both);
  painter.drawImage(0, 0, l);
  painter.drawImage(l.width(), 0, r);
  return both;
}

}  // namespace

FrameView::FrameView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("frameView"));
  qRegisterMetaType<Eigen::Vector3d>();  // for QSignalSpy and queued connections
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  view_ = new ImageOverlayView(this);
  view_->setObjectName(QStringLiteral("frameImageView"));
  view_->setMinimumSize(240, 200);
  view_->viewport()->setMouseTracking(true);
  view_->viewport()->installEventFilter(this);
  layout->addWidget(view_, 1);
  auto* row = new QHBoxLayout;
  readout_ = makeMessageLabel(QStringLiteral("frameReadout"), this);
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  row->addWidget(readout_, 1);
  rectifiedBox_ = new QCheckBox(this);
  rectifiedBox_->setObjectName(QStringLiteral("rectifiedBox"));
  rectifiedBox_->hide();
  row->addWidget(rectifiedBox_);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("frameProgress"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(160);
  progress_->setFormat(QStringLiteral("%p%"));
  progress_->hide();
  row->addWidget(progress_);
  cancelButton_ = new QToolButton(this);
  cancelButton_->setObjectName(QStringLiteral("frameCancelButton"));
  cancelButton_->hide();
  connect(cancelButton_, &QToolButton::clicked, this, [this] {
    if (busyRunner_) busyRunner_->cancel();
  });
  row->addWidget(cancelButton_);
  layout->addLayout(row);
  jobs_ = new JobRunner(this);
  followJobs(jobs_);
  connect(rectifiedBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (!stereo_) return;
    if (!on) {
      jobs_->cancel();
      showStereo(false);
    } else if (!rectifiedLeft_.empty()) {
      showStereo(true);
    } else {
      rectify();
    }
  });
  connect(jobs_, &JobRunner::started, this, [this] { setMessage(readout_, tr("Rectifying…"), MessageTone::Plain); });
  connect(jobs_, &JobRunner::failed, this, [this](const QString& message) {
    const QSignalBlocker block(rectifiedBox_);
    rectifiedBox_->setChecked(false);
    setMessage(readout_, message, MessageTone::Error);
    emit failed(jobs_->what(), message);
  });
  connect(jobs_, &JobRunner::cancelled, this, [this] {
    const QSignalBlocker block(rectifiedBox_);
    rectifiedBox_->setChecked(showsRectified_);
    showReadout();
  });
  retranslate();
}

FrameView::~FrameView() = default;

void FrameView::followJobs(JobRunner* runner) {
  connect(runner, &JobRunner::busyChanged, this, [this, runner](bool busy) {
    if (busy) busyRunner_ = runner;
    if (busyRunner_ != runner) return;
    progress_->setVisible(busy);
    cancelButton_->setVisible(busy);
    if (busy) progress_->setValue(0);
  });
  connect(runner, &JobRunner::progressChanged, this, [this, runner](int permille) {
    if (busyRunner_ == runner) progress_->setValue(permille);
  });
  // The library's step names are English: the tooltip only, as in the main window's status bar.
  connect(runner, &JobRunner::stepChanged, progress_, &QProgressBar::setToolTip);
}

void FrameView::retranslate() {
  rectifiedBox_->setText(tr("Rectified"));
  cancelButton_->setText(tr("Cancel"));
  rectifiedBox_->setToolTip(
      tr("Both images remapped through the pair's calibration (cv::stereoRectify), with horizontal lines every %1 px: "
         "a point lies on the same line in both images when the rectification is right")
          .arg(kEpipolarSpacingPx));
  view_->setEmptyText(tr("Open a frame (File > Open frame…) or drop a folder holding one."));
  if (!jobs_->isBusy()) showReadout();
}

void FrameView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void FrameView::setFrame(std::shared_ptr<const vision::Frame> frame) {
  jobs_->cancel();
  stereo_.reset();
  rectifiedLeft_ = rectifiedRight_ = cv::Mat();
  showsRectified_ = false;
  rectifiedBox_->hide();
  frame_ = std::move(frame);
  shownPixel_.reset();
  shownPoint_.reset();
  markedPoint_.reset();
  if (frame_)
    view_->setImage(displayImage(frame_->image));
  else
    view_->clear();
  showReadout();
}

void FrameView::setStereo(const vision::StereoPair& pair, const QString& calibrationFile) {
  setFrame(nullptr);
  stereo_ = std::make_shared<const vision::StereoPair>(pair);
  calibrationFile_ = calibrationFile;
  {
    const QSignalBlocker block(rectifiedBox_);
    rectifiedBox_->setChecked(false);
  }
  rectifiedBox_->show();
  showStereo(false);
}

void FrameView::clear() { setFrame(nullptr); }

void FrameView::showStereo(bool rectified) {
  showsRectified_ = rectified;
  if (rectified)
    view_->setImage(sideBySide(rectifiedLeft_, rectifiedRight_));
  else
    view_->setImage(sideBySide(stereo_->left, stereo_->right));
  if (rectified) {
    QVector<QLineF> lines;
    const double width = view_->image().width();
    for (int y = kEpipolarSpacingPx / 2; y < view_->image().height(); y += kEpipolarSpacingPx)
      lines << QLineF(-0.5, y, width - 0.5, y);
    view_->setLines(lines);
  }
  shownPixel_.reset();
  showReadout();
}

void FrameView::rectify() {
  const std::shared_ptr<const vision::StereoPair> pair = stereo_;
  const std::string source = calibrationFile_.toStdString();
  jobs_->start(calibrationFile_, [this, pair, source](Progress& progress) -> JobRunner::Finish {
    progress.setStep("rectifying");
    const vision::Rectification r = vision::rectifyStereo(pair->calibration, pair->left.size(), source);
    progress.checkCancelled();
    progress.setProgress(0.5);
    cv::Mat left, right;
    cv::remap(pair->left, left, r.map1x, r.map1y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::remap(pair->right, right, r.map2x, r.map2y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    progress.setProgress(1);
    return [this, pair, left, right] {
      if (pair != stereo_) return;
      rectifiedLeft_ = left;
      rectifiedRight_ = right;
      if (rectifiedBox_->isChecked()) showStereo(true);
    };
  });
}

int FrameView::epipolarLineCount() const { return int(view_->lines().size()); }

std::optional<Eigen::Vector3f> FrameView::pointAt(int u, int v) const {
  if (!frame_ || u < 0 || v < 0 || u >= int(frame_->points.width) || v >= int(frame_->points.height))
    return std::nullopt;
  const pcl::PointXYZ& p = frame_->points.at(u, v);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return std::nullopt;
  return Eigen::Vector3f(p.x, p.y, p.z);
}

void FrameView::hoverPixel(int u, int v) {
  const QImage& image = view_->image();
  if (image.isNull() || u < 0 || v < 0 || u >= image.width() || v >= image.height()) {
    if (shownClicked_ || !shownPixel_) return;  // the clicked pixel's readout stays when the cursor leaves
    shownPixel_.reset();
    shownPoint_.reset();
  } else {
    shownPixel_ = QPoint(u, v);
    shownPoint_ = pointAt(u, v);
    shownClicked_ = false;
  }
  showReadout();
}

void FrameView::clickPixel(int u, int v) {
  if (!frame_ || u < 0 || v < 0 || u >= frame_->image.cols || v >= frame_->image.rows) return;
  shownPixel_ = QPoint(u, v);
  shownPoint_ = pointAt(u, v);
  shownClicked_ = true;
  markedPoint_.reset();
  view_->setMarker(QPointF(u, v));
  showReadout();
  if (shownPoint_) emit pointClicked(shownPoint_->cast<double>());
}

bool FrameView::markPoint(const Eigen::Vector3d& p) {
  if (!frame_ || !(p.z() > 0)) return false;
  const Eigen::Vector2d uv = frame_->intrinsics.project(p);
  if (!(uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() < frame_->image.cols - 0.5 && uv.y() < frame_->image.rows - 0.5))
    return false;
  markedPoint_ = p;
  shownPixel_.reset();  // the readout says what was picked, until the cursor moves over the image
  shownPoint_.reset();
  shownClicked_ = false;
  view_->setMarker(QPointF(uv.x(), uv.y()));
  showReadout();
  return true;
}

std::optional<QPointF> FrameView::markedPixel() const { return view_->marker(); }

QString FrameView::readoutText() const { return readout_->text(); }

void FrameView::showReadout() {
  QString text;
  if (stereo_) {
    const int w = stereo_->left.cols;
    if (shownPixel_) {
      const bool left = shownPixel_->x() < w;
      const int u = left ? shownPixel_->x() : shownPixel_->x() - w;
      text = (left ? tr("Left image: u %1, v %2") : tr("Right image: u %1, v %2")).arg(u).arg(shownPixel_->y());
    } else {
      text = showsRectified_ ? tr("Rectified pair: a point lies on the same green line in both images.")
                             : tr("Stereo pair as read; tick Rectified to check the calibration.");
    }
  } else if (!frame_) {
    text = QString();
  } else if (markedPoint_ && !shownPixel_) {
    const Eigen::Vector3d& p = *markedPoint_;
    const QPointF uv = *view_->marker();
    text = tr("3-D point (%1, %2, %3) mm at pixel u %4, v %5")
               .arg(mm(p.x()), mm(p.y()), mm(p.z()), fixedText(uv.x(), 1), fixedText(uv.y(), 1));
  } else if (!shownPixel_) {
    text = tr("Hover over a pixel for its 3-D point; click to mark it in the 3-D view.");
  } else if (!shownPoint_) {
    text = tr("u %1, v %2: no depth").arg(shownPixel_->x()).arg(shownPixel_->y());
  } else {
    const Eigen::Vector3f& p = *shownPoint_;
    text = tr("u %1, v %2: x %3, y %4, z %5 mm")
               .arg(shownPixel_->x())
               .arg(shownPixel_->y())
               .arg(mm(p.x()), mm(p.y()), mm(p.z()));
  }
  setMessage(readout_, text, MessageTone::Plain);
}

bool FrameView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_->viewport()) return QWidget::eventFilter(watched, event);
  auto pixelUnder = [this](const QPoint& pos) {
    const QPointF p = view_->pixelAt(pos);
    return QPoint(int(std::floor(p.x() + 0.5)), int(std::floor(p.y() + 0.5)));
  };
  switch (event->type()) {
    case QEvent::MouseMove: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (!(mouse->buttons() & Qt::LeftButton)) {
        const QPoint px = pixelUnder(mouse->pos());
        hoverPixel(px.x(), px.y());
      }
      break;
    }
    case QEvent::MouseButtonPress: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::LeftButton) {
        pressPos_ = mouse->pos();
        pressed_ = true;
      }
      break;
    }
    case QEvent::MouseButtonRelease: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::LeftButton && pressed_ &&
          (mouse->pos() - pressPos_).manhattanLength() <= kClickSlopPx) {
        const QPoint px = pixelUnder(mouse->pos());
        clickPixel(px.x(), px.y());
      }
      pressed_ = false;
      break;
    }
    case QEvent::Leave:
      hoverPixel(-1, -1);
      break;
    default:
      break;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace wb
