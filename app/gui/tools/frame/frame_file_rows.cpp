#include "app/gui/tools/frame/frame_file_rows.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>

namespace wb {

FrameFileRows::FrameFileRows(const QString& namePrefix, const Texts& texts, QWidget* parent, Kind kind)
    : QObject(parent), parent_(parent), prefix_(namePrefix), kind_(kind) {
  form_ = new QFormLayout;
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  const QString images = tr("Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)");
  if (kind == Kind::StereoPair) {
    imageEdit_ = addFileRow(QStringLiteral("Left"), tr("Left image:"), tr("the left camera's image"), texts.imageTip,
                            tr("Open the left image"), images);
    cloudEdit_ = addFileRow(QStringLiteral("Right"), tr("Right image:"), texts.cloudPlaceholder, texts.cloudTip,
                            tr("Open the right image"), images);
    intrinsicsEdit_ = addFileRow(QStringLiteral("Stereo"), tr("Calibration:"), texts.intrinsicsPlaceholder,
                                 texts.intrinsicsTip, tr("Open the stereo calibration"),
                                 tr("Stereo calibrations (*.yaml *.yml *.xml *.json);;All files (*)"));
    connect(imageEdit_, &QLineEdit::textChanged, this,
            [this](const QString& text) { proposeFrameFiles(text.trimmed()); });
    return;
  }
  imageEdit_ = addFileRow(QStringLiteral("Image"), tr("Image:"), tr("grey or colour image, 8- or 16-bit"),
                          texts.imageTip, tr("Open an image"), images);
  cloudEdit_ = addFileRow(QStringLiteral("Cloud"), tr("Cloud or depth:"), texts.cloudPlaceholder, texts.cloudTip,
                          tr("Open the frame's cloud or depth image"),
                          tr("Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)"));
  intrinsicsEdit_ =
      addFileRow(QStringLiteral("Intrinsics"), tr("Intrinsics:"), texts.intrinsicsPlaceholder, texts.intrinsicsTip,
                 tr("Open the camera intrinsics"), tr("Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)"));
  connect(imageEdit_, &QLineEdit::textChanged, this,
          [this](const QString& text) { proposeFrameFiles(text.trimmed()); });
}

QLineEdit* FrameFileRows::addFileRow(const QString& field, const QString& label, const QString& placeholder,
                                     const QString& tip, const QString& dialogTitle, const QString& filter,
                                     QFormLayout* form) {
  auto* edit = new QLineEdit(parent_);
  edit->setObjectName(prefix_ + field + QStringLiteral("Edit"));
  edit->setPlaceholderText(placeholder);
  edit->setToolTip(tip);
  edit->setMinimumWidth(120);
  auto* button = new QPushButton(tr("Browse…"), parent_);
  button->setObjectName(prefix_ + field + QStringLiteral("BrowseButton"));
  connect(button, &QPushButton::clicked, this,
          [this, edit, dialogTitle, filter] { browse(edit, dialogTitle, filter); });
  connect(edit, &QLineEdit::textChanged, this, &FrameFileRows::changed);
  auto* row = new QHBoxLayout;
  row->addWidget(edit, 1);
  row->addWidget(button);
  (form ? form : form_)->addRow(label, row);
  edits_ << edit;
  return edit;
}

void FrameFileRows::setImageFile(const QString& path) { imageEdit_->setText(path); }
void FrameFileRows::setCloudFile(const QString& path) { cloudEdit_->setText(path); }
void FrameFileRows::setIntrinsicsFile(const QString& path) { intrinsicsEdit_->setText(path); }
QString FrameFileRows::imageFile() const { return imageEdit_->text().trimmed(); }
QString FrameFileRows::cloudFile() const { return cloudEdit_->text().trimmed(); }
QString FrameFileRows::intrinsicsFile() const { return intrinsicsEdit_->text().trimmed(); }

void FrameFileRows::setReadOnly(bool readOnly) {
  for (QLineEdit* e : edits_) e->setReadOnly(readOnly);
}

void FrameFileRows::proposeFrameFiles(const QString& imagePath) {
  // Only fields the user has not typed into: empty, or the previous proposal.
  const bool cloudFree = cloudFile().isEmpty() || cloudFile() == proposedCloud_;
  const bool intrinsicsFree = intrinsicsFile().isEmpty() || intrinsicsFile() == proposedIntrinsics_;
  if (!cloudFree || !intrinsicsFree) return;
  const QFileInfo info(imagePath);
  QString prefix = info.dir().filePath(info.completeBaseName());
  QString cloud = prefix + QStringLiteral(".pcd"), intrinsics = prefix + QStringLiteral(".yaml");
  if (kind_ == Kind::StereoPair) {
    // left.png: right.png and stereo.yaml; PREFIX_left.png: PREFIX_right.png and PREFIX_stereo.yaml.
    const QString base = info.completeBaseName();
    const QString stem = base.endsWith(QStringLiteral("left")) ? base.left(base.size() - 4) : QString();
    cloud = stem.isNull() ? QString() : info.dir().filePath(stem + QStringLiteral("right.") + info.suffix());
    intrinsics = stem.isNull() ? QString() : info.dir().filePath(stem + QStringLiteral("stereo.yaml"));
  }
  const bool both = !imagePath.isEmpty() && info.isFile() && !cloud.isEmpty() && QFileInfo(cloud).isFile() &&
                    QFileInfo(intrinsics).isFile();
  proposedCloud_ = both ? cloud : QString();
  proposedIntrinsics_ = both ? intrinsics : QString();
  cloudEdit_->setText(proposedCloud_);
  intrinsicsEdit_->setText(proposedIntrinsics_);
}

void FrameFileRows::browse(QLineEdit* edit, const QString& title, const QString& filter) {
  const QString start = edit->text().isEmpty() ? QFileInfo(imageFile()).absolutePath() : edit->text();
  const QString path = QFileDialog::getOpenFileName(parent_, title, start, filter);
  if (!path.isEmpty()) edit->setText(path);
}

}  // namespace wb
