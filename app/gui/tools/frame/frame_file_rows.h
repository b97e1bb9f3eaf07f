#pragma once
// The files of a camera frame as a tool page chooses them (the segment page,
// the seam page): the image, the organised cloud or depth image and the
// intrinsics, each a line edit with "Browse…" in one form. Setting the image
// proposes PREFIX.pcd and PREFIX.yaml beside PREFIX.png when both exist and
// the two fields are empty or hold the previous proposal (never what the user
// typed). A page adds its own file rows (the segment page's network) with
// addFileRow. Object names are the page's prefix and the field:
// "<prefix>ImageEdit", "<prefix>ImageBrowseButton", "<prefix>CloudEdit", ...
//
// Kind::StereoPair holds a stereo pair's files instead (the seam page's
// stereo form): the left image, the right image and the calibration
// (stereo.yaml), fields "Left", "Right" and "Stereo"; setting the left image
// proposes the right image and the calibration beside it as the simulator
// and File > Open frame name them (left.png: right.png and stereo.yaml;
// PREFIX_left.png: PREFIX_right.png and PREFIX_stereo.yaml). imageFile(),
// cloudFile() and intrinsicsFile() are then the left, right and calibration.
#include <QObject>
#include <QString>

class QFormLayout;
class QLineEdit;
class QWidget;

namespace wb {

class FrameFileRows : public QObject {
  Q_OBJECT

 public:
  // The page's texts for the three rows (tr() in the page, so that lupdate files them under it).
  struct Texts {
    QString imageTip;
    QString cloudPlaceholder, cloudTip;
    QString intrinsicsPlaceholder, intrinsicsTip;
  };

  enum class Kind { Frame, StereoPair };

  FrameFileRows(const QString& namePrefix, const Texts& texts, QWidget* parent, Kind kind = Kind::Frame);

  QFormLayout* form() const { return form_; }
  // Another file row, in this form or in `form`; `field` names it ("Model": "<prefix>ModelEdit").
  QLineEdit* addFileRow(const QString& field, const QString& label, const QString& placeholder, const QString& tip,
                        const QString& dialogTitle, const QString& filter, QFormLayout* form = nullptr);

  void setImageFile(const QString& path);
  void setCloudFile(const QString& path);
  void setIntrinsicsFile(const QString& path);
  QString imageFile() const;
  QString cloudFile() const;
  QString intrinsicsFile() const;
  // While a page runs, its files stay as they were.
  void setReadOnly(bool readOnly);

 signals:
  // Any field's text changed (by typing, Browse… or a proposal).
  void changed();

 private:
  void proposeFrameFiles(const QString& imagePath);
  void browse(QLineEdit* edit, const QString& title, const QString& filter);

  QWidget* parent_ = nullptr;
  QString prefix_;
  Kind kind_ = Kind::Frame;
  QFormLayout* form_ = nullptr;
  QLineEdit* imageEdit_ = nullptr;
  QLineEdit* cloudEdit_ = nullptr;
  QLineEdit* intrinsicsEdit_ = nullptr;
  QList<QLineEdit*> edits_;
  QString proposedCloud_, proposedIntrinsics_;  // what proposeFrameFiles last filled in
};

}  // namespace wb
