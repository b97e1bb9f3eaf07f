#pragma once
// The frame's dock beside the 3-D view (issue 14 item 5): a FrameView linked
// to the main window's CloudView. A click on a pixel with depth marks its
// point in the 3-D view (overlay kPixelOverlay); a point picked in the 3-D
// view marks its pixel in the image (through the frame's intrinsics). Hidden
// until a frame or a stereo pair is shown; a scan opened otherwise takes the
// frame's image away (a stereo pair stays: it is not a scan).
#include <QDockWidget>
#include <QString>
#include <memory>

#include "algorithms/vision/frame.h"

class QAction;

namespace wb {

class CloudView;
class FrameView;
class JobRunner;
struct FrameFiles;

class FrameDock : public QDockWidget {
  Q_OBJECT

 public:
  static constexpr const char* kPixelOverlay = "framePixel";
  // The frame a load will make: filled on the worker thread before the scan is shown.
  using PendingFrame = std::shared_ptr<std::shared_ptr<const vision::Frame>>;

  FrameDock(CloudView* cloudView, QWidget* parent = nullptr);
  ~FrameDock() override;

  FrameView* frameView() const { return frameView_; }
  // File > Open frame…, translated here; the window connects it.
  QAction* openAction() const { return openAction_; }

  // The scan `cloudPath` about to be loaded is this frame's cloud: when it is shown, so is the frame.
  void expectFrame(const QString& cloudPath, PendingFrame frame);
  // A scan is shown (MainWindow::cloudShown): the expected frame's, or another.
  void onCloudShown(const QString& path);
  // Reads a stereo pair on a worker thread and shows it; failed() names the file and the problem.
  void openStereo(const FrameFiles& files);
  void showFrame(std::shared_ptr<const vision::Frame> frame);

 signals:
  void failed(const QString& what, const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void showDock();

  CloudView* cloudView_ = nullptr;
  FrameView* frameView_ = nullptr;
  QAction* openAction_ = nullptr;
  JobRunner* jobs_ = nullptr;
  QString expectedPath_;
  PendingFrame expected_;
  bool sized_ = false;  // given its width the first time it was shown
};

}  // namespace wb
