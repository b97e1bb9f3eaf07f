// MainWindow's frame dock and File > Open frame… (issue 14 item 5), beside
// main_window.cpp so that the window's own file stays as it was.
#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStatusBar>

#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"
#include "app/gui/cloud_loader.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/frame/frame_dock.h"
#include "app/gui/tools/frame/frame_files.h"

namespace wb {

void MainWindow::createFrameDock() {
  frameDock_ = new FrameDock(view_, this);
  // Right of the 3-D view, left of the workbench; hidden until a frame is opened.
  addDockWidget(Qt::RightDockWidgetArea, frameDock_);
  splitDockWidget(frameDock_, workbenchDock_, Qt::Horizontal);
  frameDock_->hide();
  fileMenu_->insertAction(recentMenu_->menuAction(), frameDock_->openAction());
  connect(frameDock_->openAction(), &QAction::triggered, this, &MainWindow::openFrameDialog);
  connect(frameDock_, &FrameDock::failed, this, &MainWindow::onLoadFailed);
  connect(this, &MainWindow::cloudShown, frameDock_, &FrameDock::onCloudShown);
}

void MainWindow::openFrameDialog() {
  const QString dir = QSettings().value(QStringLiteral("lastOpenDir")).toString();
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open frame"), dir, tr("Frames and stereo pairs (*.png *.pcd *.yaml *.tif *.tiff);;All files (*)"));
  if (!path.isEmpty()) openFrame(path);
}

void MainWindow::openFrame(const QString& path) {
  FrameFiles files;
  try {
    files = findFrameFiles(path);
  } catch (const InputError& error) {
    onLoadFailed(path, QString::fromStdString(error.what()));
    return;
  }
  if (files.isStereo()) {
    frameDock_->openStereo(files);
    return;
  }
  // A part not found by name: asked for, or (without dialogs) reported.
  const QString folder = QFileInfo(path).isDir() ? path : QFileInfo(path).absolutePath();
  auto ask = [&](QString& file, const QString& what, const QString& filter) {
    if (!file.isEmpty()) return true;
    if (showErrorDialogs_) file = QFileDialog::getOpenFileName(this, what, folder, filter);
    if (file.isEmpty())
      statusBar()->showMessage(tr("%1 not opened: a part of the frame was not found by name (NAME.png, NAME.pcd or "
                                  "NAME_depth.png, NAME.yaml) and none was chosen.")
                                   .arg(QFileInfo(path).fileName()),
                               10000);
    return !file.isEmpty();
  };
  if (!ask(files.image, tr("The frame's image"), tr("Images (*.png *.tif *.tiff *.jpg *.bmp);;All files (*)")) ||
      !ask(files.cloud, tr("The frame's organised cloud or depth image"),
           tr("Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)")) ||
      !ask(files.intrinsics, tr("The frame's intrinsics"), tr("Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)")))
    return;
  if (!confirmDropLayers(files.cloud)) {
    statusBar()->showMessage(tr("%1 not opened; the layers of %2 stay.")
                                 .arg(QFileInfo(files.image).fileName(), QFileInfo(currentFile()).fileName()),
                             10000);
    return;
  }
  // Read on the loader's worker thread; the scan is the frame's organised cloud (each point keeps its pixel).
  auto frame = std::make_shared<std::shared_ptr<const vision::Frame>>();
  frameDock_->expectFrame(files.cloud, frame);
  pendingJob_ = PendingJob::File;
  const std::string image = files.image.toStdString(), cloud = files.cloud.toStdString(),
                    intrinsics = files.intrinsics.toStdString();
  loader_->run(files.cloud, [frame, image, cloud, intrinsics](Progress& progress) -> std::shared_ptr<const Cloud> {
    progress.setStep("reading the frame");
    auto read = std::make_shared<vision::Frame>(vision::readFrame(image, cloud, intrinsics));
    progress.checkCancelled();
    std::shared_ptr<const Cloud> points = vision::frameCloud(*read);
    *frame = read;  // the GUI thread reads it after the scan is shown
    return points;
  });
}

}  // namespace wb
