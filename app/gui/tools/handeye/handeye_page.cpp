#include "app/gui/tools/handeye/handeye_page.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <QEvent>

#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "calibration/handeye/handeye_images.h"
#include "calibration/handeye/handeye_io.h"
#include "calibration/handeye/handeye_points.h"
#include "calibration/pose/pose_csv.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"

namespace wb {

// ---- The 3D view of the frames ---------------------------------------------

class FramesView : public QVTKOpenGLNativeWidget {
 public:
  explicit FramesView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
    window_->SetMultiSamples(0);  // costs much on Mesa, buys little for a few axes
    setRenderWindow(window_);
    window_->AddRenderer(renderer_);
    renderer_->GradientBackgroundOn();
    renderer_->SetBackground(0.09, 0.10, 0.12);
    renderer_->SetBackground2(0.27, 0.29, 0.33);
    setMinimumSize(320, 240);
  }

  struct Frame {
    calib::Pose pose;
    double length;
    bool labels;
  };

  // The caption is a label under the view (the page's framesCaption): a
  // text actor in the view was cut off at its right edge in a narrow window.
  void setFrames(const std::vector<Frame>& frames) {
    for (auto& a : axes_) renderer_->RemoveActor(a);
    axes_.clear();
    for (const auto& f : frames) {
      vtkNew<vtkAxesActor> a;
      vtkNew<vtkTransform> t;
      const Eigen::Matrix4d m = f.pose.matrix();
      double e[16];
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) e[r * 4 + c] = m(r, c);
      t->SetMatrix(e);
      a->SetUserTransform(t);
      a->SetTotalLength(f.length, f.length, f.length);
      a->SetShaftTypeToCylinder();
      a->SetCylinderRadius(0.03);
      if (f.labels) {
        // Fixed-size axis letters: the default scales them with the view and they swamp it.
        for (vtkCaptionActor2D* c :
             {a->GetXAxisCaptionActor2D(), a->GetYAxisCaptionActor2D(), a->GetZAxisCaptionActor2D()}) {
          c->GetTextActor()->SetTextScaleModeToNone();
          c->GetCaptionTextProperty()->SetFontSize(14);
          c->GetCaptionTextProperty()->BoldOff();
          c->GetCaptionTextProperty()->ShadowOff();
        }
      } else {
        a->AxisLabelsOff();
      }
      renderer_->AddActor(a);
      axes_.emplace_back(a);
    }
    // Fit to the frames themselves: vtkAxesActor's own bounds include its
    // label actors and come out far too large.
    double b[6] = {1e30, -1e30, 1e30, -1e30, 1e30, -1e30};
    for (const auto& f : frames)
      for (int k = 0; k < 3; ++k) {
        const double c = f.pose.translation()[k];
        b[2 * k] = std::min(b[2 * k], c - f.length);
        b[2 * k + 1] = std::max(b[2 * k + 1], c + f.length);
      }
    auto* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(1, -1.6, 1.2);  // an isometric view from the front right, z up
    camera->SetViewUp(0, 0, 1);
    if (!frames.empty()) {
      renderer_->ResetCamera(b);
      camera->Zoom(1.2);  // ResetCamera leaves a wide margin around the bounding sphere
    }
    window_->Render();
  }

  QImage image() { return grabFramebuffer(); }

 private:
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  std::vector<vtkSmartPointer<vtkAxesActor>> axes_;
};

// ---- The residual bar chart -------------------------------------------------

class ResidualChart : public QWidget {
  Q_DECLARE_TR_FUNCTIONS(wb::ResidualChart)  // no Q_OBJECT; without this tr() is QWidget::tr

 public:
  explicit ResidualChart(QWidget* parent) : QWidget(parent) { setMinimumHeight(140); }

  void setResiduals(const std::vector<calib::PoseResidual>& r) {
    residuals_ = r;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const QRect plot = rect().adjusted(48, 20, -10, -24);
    p.setPen(palette().text().color());
    p.drawText(QRect(0, 0, width(), 18), Qt::AlignCenter, tr("Translation residual per pose (mm); outliers in red"));
    if (residuals_.empty()) return;
    double top = 0;
    for (const auto& r : residuals_) top = std::max(top, r.translation_mm);
    top = top > 0 ? top * 1.1 : 1;
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    p.drawLine(plot.bottomLeft(), plot.topLeft());
    p.drawText(QRect(0, plot.top() - 8, 44, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(top, 'g', 3));
    p.drawText(QRect(0, plot.bottom() - 8, 44, 16), Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("0"));
    const double w = double(plot.width()) / residuals_.size();
    for (std::size_t i = 0; i < residuals_.size(); ++i) {
      const double h = residuals_[i].translation_mm / top * plot.height();
      const QRectF bar(plot.left() + i * w + w * 0.15, plot.bottom() - h, w * 0.7, h);
      p.fillRect(bar, residuals_[i].outlier ? QColor(220, 60, 50) : QColor(70, 130, 200));
      if (residuals_.size() <= 40)
        p.drawText(QRectF(plot.left() + i * w, plot.bottom() + 2, w, 18), Qt::AlignCenter,
                   QString::number(residuals_[i].index >= 0 ? residuals_[i].index + 1 : int(i) + 1));
    }
  }

 private:
  std::vector<calib::PoseResidual> residuals_;
};

// ---- The pendant values ------------------------------------------------------

// A table whose Ctrl+C copies the selected cells (tab between columns, a new
// line between rows), so that a number or a whole frame goes into a pendant
// or a program as shown.
class CopyTable : public QTableWidget {
 public:
  using QTableWidget::QTableWidget;

 protected:
  void keyPressEvent(QKeyEvent* event) override {
    if (!event->matches(QKeySequence::Copy)) {
      QTableWidget::keyPressEvent(event);
      return;
    }
    QModelIndexList cells = selectedIndexes();
    if (cells.isEmpty()) return;
    std::sort(cells.begin(), cells.end());  // row by row, then by column
    QString text;
    int row = cells.front().row();
    bool first = true;
    for (const QModelIndex& c : cells) {
      if (isColumnHidden(c.column())) continue;
      if (c.row() != row) {
        text += QLatin1Char('\n');
        row = c.row();
        first = true;
      }
      if (!first) text += QLatin1Char('\t');
      text += c.data().toString();
      first = false;
    }
    QGuiApplication::clipboard()->setText(text);
    event->accept();
  }
};

namespace {

// One row of the pendant box: a vendor's convention, the column heads and the
// decimals of its position and its rotation values.
struct PendantConvention {
  PoseConvention convention;
  const char* label;
  std::vector<const char*> names;
  bool metres;           // UR: metres and radians
  int rotationDecimals;  // 4 for degrees, 6 for quaternions and radians
};

const std::vector<PendantConvention>& pendantConventions() {
  static const std::vector<PendantConvention> all = {
      {PoseConvention::Kuka,
       QT_TRANSLATE_NOOP("wb::HandEyePage", "KUKA (X, Y, Z, A, B, C)"),
       {"X", "Y", "Z", "A", "B", "C"},
       false,
       4},
      {PoseConvention::Rpy,
       QT_TRANSLATE_NOOP("wb::HandEyePage", "Fanuc, Yaskawa (X, Y, Z, W, P, R)"),
       {"X", "Y", "Z", "W", "P", "R"},
       false,
       4},
      {PoseConvention::Quaternion,
       QT_TRANSLATE_NOOP("wb::HandEyePage", "ABB (X, Y, Z, q1, q2, q3, q4)"),
       {"X", "Y", "Z", "q1", "q2", "q3", "q4"},
       false,
       6},
      {PoseConvention::UR,
       QT_TRANSLATE_NOOP("wb::HandEyePage", "UR (X, Y, Z, RX, RY, RZ as in p[…])"),
       {"X", "Y", "Z", "RX", "RY", "RZ"},
       true,
       6},
  };
  return all;
}

std::optional<PoseConvention> conventionOf(const QString& name) {
  if (name == QLatin1String("auto")) return std::nullopt;
  return parsePoseConvention(name.toStdString(), "convention");
}

}  // namespace

// ---- The page ---------------------------------------------------------------

HandEyePage::HandEyePage(QWidget* parent) : QWidget(parent) { buildUi(); }

HandEyePage::~HandEyePage() { jobs_.cancelAndWait(); }

void HandEyePage::buildUi() {
  inputs_ = new QGroupBox(tr("Inputs"), this);
  auto* inputs = inputs_;
  auto* form = new QFormLayout(inputs);
  setupBox_ = new QComboBox(inputs);
  setupBox_->setObjectName(QStringLiteral("setupBox"));
  setupBox_->addItem(tr("Eye-in-hand (camera on the flange)"), QStringLiteral("eye-in-hand"));
  setupBox_->addItem(tr("Eye-to-hand (camera fixed, target on the flange)"), QStringLiteral("eye-to-hand"));
  form->addRow(tr("Setup"), setupBox_);

  auto fileRow = [&](QLineEdit*& edit, const char* name, void (HandEyePage::*browse)()) {
    auto* row = new QHBoxLayout;
    edit = new QLineEdit(inputs);
    edit->setObjectName(QString::fromLatin1(name));
    auto* button = new QPushButton(tr("Browse…"), inputs);
    connect(button, &QPushButton::clicked, this, browse);
    row->addWidget(edit);
    row->addWidget(button);
    return row;
  };
  form->addRow(tr("Robot poses (base_T_gripper)"), fileRow(robotEdit_, "robotEdit", &HandEyePage::browseRobot));
  targetKindBox_ = new QComboBox(inputs);
  targetKindBox_->setObjectName(QStringLiteral("targetKindBox"));
  targetKindBox_->addItem(tr("Target poses (camera_T_target CSV)"));
  targetKindBox_->addItem(tr("Images (list file)"));
  targetKindBox_->addItem(tr("3-D features (CSV)"));
  form->addRow(tr("Observations"), targetKindBox_);
  form->addRow(tr("Observation file"), fileRow(targetEdit_, "targetEdit", &HandEyePage::browseTarget));
  gridEdit_ = new QLineEdit(QStringLiteral("modified:10x10:25.4"), inputs);
  gridEdit_->setObjectName(QStringLiteral("gridEdit"));
  gridEdit_->setToolTip(tr("KIND:ROWSxCOLS:PITCH_MM with KIND circles, acircles, modified, chessboard or charuco"));
  form->addRow(tr("Grid (images)"), gridEdit_);
  intrinsicsEdit_ = new QLineEdit(inputs);
  intrinsicsEdit_->setObjectName(QStringLiteral("intrinsicsEdit"));
  intrinsicsEdit_->setPlaceholderText(tr("fx,fy,cx,cy[,k1,k2,p1,p2,k3] or a YAML file; empty: calibrate"));
  form->addRow(tr("Intrinsics (images)"), intrinsicsEdit_);
  skipBox_ = new QCheckBox(tr("Skip images without the target"), inputs);
  skipBox_->setObjectName(QStringLiteral("skipUndetectedBox"));
  skipBox_->setToolTip(tr("Leave out the images in which the target is not found instead of stopping"));
  form->addRow(QString(), skipBox_);
  conventionBox_ = new QComboBox(inputs);
  conventionBox_->setObjectName(QStringLiteral("conventionBox"));
  for (const char* c : {"auto", "quat", "kuka", "rpy", "ur", "matrix"}) conventionBox_->addItem(QString::fromLatin1(c));
  conventionBox_->setToolTip(
      tr("quat/abb: qw,qx,qy,qz; kuka: Rz(A) Ry(B) Rx(C); rpy (fanuc, yaskawa): "
         "Rz(R) Ry(P) Rx(W); ur: metres and rotation vector; matrix: m00..m33"));
  form->addRow(tr("Robot convention"), conventionBox_);
  previewLabel_ = new QLabel(inputs);
  previewLabel_->setObjectName(QStringLiteral("previewLabel"));
  previewLabel_->setWordWrap(true);
  previewLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(tr("First pose"), previewLabel_);

  auto* buttons = new QHBoxLayout;
  runButton_ = new QPushButton(tr("Calibrate"), this);
  runButton_->setObjectName(QStringLiteral("runButton"));
  cancelButton_ = new QPushButton(tr("Cancel"), this);
  cancelButton_->setEnabled(false);
  saveButton_ = new QPushButton(tr("Save JSON…"), this);
  saveButton_->setObjectName(QStringLiteral("saveButton"));
  saveButton_->setEnabled(false);
  exportButton_ = new QPushButton(tr("Export frames…"), this);
  exportButton_->setObjectName(QStringLiteral("exportButton"));
  exportButton_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  for (QWidget* w : {static_cast<QWidget*>(runButton_), static_cast<QWidget*>(cancelButton_),
                     static_cast<QWidget*>(saveButton_), static_cast<QWidget*>(exportButton_)})
    buttons->addWidget(w);
  buttons->addWidget(progress_, 1);

  summaryLabel_ = makeMessageLabel(QStringLiteral("summaryLabel"), this);
  warningsLabel_ = makeMessageLabel(QStringLiteral("warningsLabel"), this, MessageTone::Warning);

  table_ = new QTableWidget(0, 5, this);
  table_->setObjectName(QStringLiteral("residualTable"));
  table_->setHorizontalHeaderLabels(
      {tr("Pose"), tr("Rotation (deg)"), tr("Translation (mm)"), tr("Normalised"), tr("Outlier")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Takes the height left over; its own wish (a dozen rows) squeezed the inputs in a short window.
  table_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
  table_->setMinimumHeight(100);
  // The tool and the frame as a pendant takes them, in the chosen vendor's convention.
  auto* pendant = new QGroupBox(tr("For the robot"), this);
  auto* pendantLayout = new QVBoxLayout(pendant);
  pendantBox_ = new QComboBox(pendant);
  pendantBox_->setObjectName(QStringLiteral("pendantBox"));
  for (const auto& p : pendantConventions()) pendantBox_->addItem(tr(p.label));
  pendantBox_->setToolTip(
      tr("KUKA: R = Rz(A) Ry(B) Rx(C); Fanuc, Yaskawa: R = Rz(R) Ry(P) Rx(W); ABB: quaternion, q1 the scalar part; "
         "UR: metres and rotation vector in radians. Select cells and press Ctrl+C to copy them."));
  pendantTable_ = new CopyTable(0, 8, pendant);
  pendantTable_->setObjectName(QStringLiteral("pendantTable"));
  pendantTable_->verticalHeader()->setVisible(false);
  pendantTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  pendantTable_->horizontalHeader()->setStretchLastSection(true);
  // Every number in full, never behind a scroll bar: the table is as wide as
  // its columns and as high as its two rows.
  pendantTable_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  pendantTable_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  pendantTable_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  pendantTable_->setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Fixed);
  pendantTable_->setFixedHeight(pendantTable_->horizontalHeader()->sizeHint().height() +
                                2 * pendantTable_->verticalHeader()->defaultSectionSize() +
                                2 * pendantTable_->frameWidth());
  pendantLayout->addWidget(pendantBox_);
  pendantLayout->addWidget(pendantTable_);
  chart_ = new ResidualChart(this);
  chart_->setObjectName(QStringLiteral("residualChart"));
  frames_ = new FramesView(this);
  frames_->setObjectName(QStringLiteral("framesView"));
  framesCaption_ = new QLabel(this);
  framesCaption_->setObjectName(QStringLiteral("framesCaption"));
  framesCaption_->setWordWrap(true);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(inputs);
  leftLayout->addLayout(buttons);
  leftLayout->addWidget(summaryLabel_);
  leftLayout->addWidget(warningsLabel_);
  leftLayout->addWidget(pendant);
  leftLayout->addWidget(table_, 1);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(frames_, 1);
  rightLayout->addWidget(framesCaption_);
  rightLayout->addWidget(chart_);  // here rather than on the left, which a short window squeezed
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({550, 450});  // room for the chart's title and the view; more space is shared out evenly
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(splitter);

  connect(runButton_, &QPushButton::clicked, this, &HandEyePage::run);
  connect(cancelButton_, &QPushButton::clicked, this, &HandEyePage::cancel);
  connect(&jobs_, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) { onFinished(nullptr, message); });
  connect(&jobs_, &JobRunner::cancelled, this, [this] { onFinished(nullptr, tr("Cancelled.")); });
  connect(robotEdit_, &QLineEdit::editingFinished, this, &HandEyePage::updatePreview);
  connect(conventionBox_, &QComboBox::currentTextChanged, this, &HandEyePage::updatePreview);
  // Any change of an input makes the shown result someone else's.
  for (QComboBox* box : {setupBox_, targetKindBox_, conventionBox_})
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this, &HandEyePage::clearResult);
  for (QLineEdit* edit : {robotEdit_, targetEdit_, gridEdit_, intrinsicsEdit_})
    connect(edit, &QLineEdit::textChanged, this, &HandEyePage::clearResult);
  connect(skipBox_, &QCheckBox::toggled, this, &HandEyePage::clearResult);
  connect(targetKindBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, &HandEyePage::updateImageInputs);
  connect(pendantBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, &HandEyePage::showPendantValues);
  connect(saveButton_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save the hand-eye result"), proposedSavePath(robotEdit_->text(), QStringLiteral("handeye.json")),
        tr("JSON (*.json)"));
    if (path.isEmpty()) return;
    try {
      saveJson(path);
    } catch (const InputError& e) {
      warningsLabel_->setText(QString::fromStdString(e.what()));
    }
  });
  connect(exportButton_, &QPushButton::clicked, this, [this] {
    const QString prefix =
        QFileDialog::getSaveFileName(this, tr("Export prefix (writes .yaml and vendor files)"),
                                     proposedSavePath(robotEdit_->text(), QStringLiteral("handeye")));
    if (prefix.isEmpty()) return;
    try {
      exportFrames(prefix);
    } catch (const InputError& e) {
      warningsLabel_->setText(QString::fromStdString(e.what()));
    }
  });
  updatePreview();
  updateImageInputs();
  showPendantValues();  // the column heads of the first convention
}

void HandEyePage::setSetup(calib::HandEyeSetup setup) {
  setupBox_->setCurrentIndex(setup == calib::HandEyeSetup::kEyeInHand ? 0 : 1);
}
void HandEyePage::setRobotFile(const QString& path) {
  robotEdit_->setText(path);
  updatePreview();
}
void HandEyePage::setTargetFile(const QString& path, TargetKind kind) {
  targetEdit_->setText(path);
  targetKindBox_->setCurrentIndex(static_cast<int>(kind));
}
void HandEyePage::setConvention(const QString& name) {
  const int i = conventionBox_->findText(name);
  if (i >= 0) conventionBox_->setCurrentIndex(i);
  updatePreview();
}
void HandEyePage::setGrid(const QString& grid) { gridEdit_->setText(grid); }
void HandEyePage::setIntrinsics(const QString& intrinsics) { intrinsicsEdit_->setText(intrinsics); }
void HandEyePage::setSkipUndetected(bool skip) { skipBox_->setChecked(skip); }
QString HandEyePage::posePreview() const { return previewLabel_->text(); }
bool HandEyePage::isRunning() const { return jobs_.isBusy(); }

void HandEyePage::updateImageInputs() {
  const bool images = static_cast<TargetKind>(targetKindBox_->currentIndex()) == TargetKind::Images;
  auto* form = static_cast<QFormLayout*>(inputs_->layout());
  for (QWidget* w :
       {static_cast<QWidget*>(gridEdit_), static_cast<QWidget*>(intrinsicsEdit_), static_cast<QWidget*>(skipBox_)}) {
    w->setEnabled(images);
    if (QWidget* label = form->labelForField(w)) label->setEnabled(images);
  }
}

void HandEyePage::clearResult() {
  ++inputsVersion_;  // a run under way drops its result when it arrives
  const bool had = result_ != nullptr;
  result_.reset();
  robotPoses_.clear();
  saveButton_->setEnabled(false);
  exportButton_->setEnabled(false);
  if (!jobs_.isBusy()) {  // else the run's "Calibrating…" and its bar stay
    progress_->setValue(0);
    summaryLabel_->setText(had ? tr("The inputs changed: press Calibrate for a new result.") : QString());
  }
  warningsLabel_->clear();
  table_->setRowCount(0);
  pendantTable_->setRowCount(0);
  chart_->setResiduals({});
  frames_->setFrames({});
  framesCaption_->clear();
}

void HandEyePage::browseRobot() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Robot poses"), QString(), tr("CSV (*.csv *.txt)"));
  if (!path.isEmpty()) setRobotFile(path);
}
void HandEyePage::browseTarget() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Observations"));
  if (!path.isEmpty()) targetEdit_->setText(path);
}

// Decodes the first robot pose with the chosen convention: the flange's z axis
// and position in the base tell at a glance whether the convention is right.
void HandEyePage::updatePreview() {
  const QString path = robotEdit_->text();
  if (path.isEmpty()) {
    previewLabel_->setText(tr("(no robot file)"));
    return;
  }
  try {
    const calib::PoseCsv csv = calib::readPoseCsv(path.toStdString(), conventionOf(conventionBox_->currentText()));
    const calib::Pose& p = csv.poses.front();
    const Eigen::Vector3d t = p.translation(), z = p.linear().col(2);
    const auto rpy = poseToValues(p, PoseConvention::Rpy);
    const auto q = poseToValues(p, PoseConvention::Quaternion);
    setMessageTone(previewLabel_, MessageTone::Plain);
    previewLabel_->setText(
        tr("%1 poses read as %2. Pose 1 (line %3): position (%4, %5, %6) mm; flange z axis in the base (%7, %8, %9); "
           "quaternion (%10, %11, %12, %13); W, P, R (%14, %15, %16) deg.")
            .arg(csv.poses.size())
            .arg(QString::fromStdString(poseConventionName(csv.convention)))
            .arg(csv.lines.front())
            .arg(fixedText(t.x(), 2), fixedText(t.y(), 2), fixedText(t.z(), 2))
            .arg(fixedText(z.x(), 3), fixedText(z.y(), 3), fixedText(z.z(), 3))
            .arg(fixedText(q[3], 4), fixedText(q[4], 4), fixedText(q[5], 4), fixedText(q[6], 4))
            .arg(fixedText(rpy[3], 2), fixedText(rpy[4], 2), fixedText(rpy[5], 2)));
  } catch (const std::exception& e) {
    setMessage(previewLabel_, QString::fromStdString(e.what()), MessageTone::Error);
  }
}

void HandEyePage::run() {
  if (jobs_.isBusy()) return;
  // Everything the worker needs, copied from the controls on this thread.
  const std::string robot = robotEdit_->text().toStdString(), target = targetEdit_->text().toStdString();
  const std::string setupText = setupBox_->currentData().toString().toStdString();
  const std::string convention = conventionBox_->currentText().toStdString();
  const std::string grid = gridEdit_->text().toStdString(), intrinsics = intrinsicsEdit_->text().toStdString();
  const auto kind = static_cast<TargetKind>(targetKindBox_->currentIndex());
  const bool skipUndetected = skipBox_->isChecked();
  const int version = inputsVersion_;
  inputs_->setEnabled(false);  // the result belongs to these inputs
  runButton_->setEnabled(false);
  cancelButton_->setEnabled(true);
  progress_->setValue(0);
  summaryLabel_->setText(tr("Calibrating…"));
  warningsLabel_->clear();

  jobs_.start(tr("Calibrating…"),
              [this, robot, target, setupText, convention, grid, intrinsics, kind, skipUndetected,
               version](Progress& progress) -> JobRunner::Finish {
                std::shared_ptr<calib::HandEyeResult> result;
                calib::PoseList poses;
                const calib::HandEyeSetup setup = calib::parseSetup(setupText, "setup");
                std::optional<PoseConvention> conv;
                if (convention != "auto") conv = parsePoseConvention(convention, "convention");
                if (robot.empty()) throwInput("", "choose the robot pose file");
                if (target.empty()) throwInput("", "choose the observation file");
                const calib::PoseCsv robotCsv = calib::readPoseCsv(robot, conv);
                poses = robotCsv.poses;
                if (kind == TargetKind::PoseCsv) {
                  calib::HandEyeData data;
                  data.setup = setup;
                  data.base_T_gripper = robotCsv.poses;
                  data.camera_T_target = calib::readPoseCsv(target).poses;
                  data.source = robot;
                  result = std::make_shared<calib::HandEyeResult>(calib::solveHandEye(data, {}, progress));
                } else if (kind == TargetKind::Images) {
                  calib::ImageHandEyeData data;
                  data.setup = setup;
                  data.base_T_gripper = robotCsv.poses;
                  data.image_paths = calib::readImageList(target, &data.list_lines);
                  data.grid = calib::parseGridSpec(grid, "grid");
                  if (!intrinsics.empty()) data.intrinsics = calib::parseIntrinsics(intrinsics, "intrinsics");
                  data.skip_undetected = skipUndetected;
                  data.source = target;
                  result =
                      std::make_shared<calib::HandEyeResult>(calib::solveHandEyeFromImages(data, {}, progress).result);
                } else {
                  const auto obs = calib::readPointObservationsCsv(target, robotCsv.poses.size());
                  result = std::make_shared<calib::HandEyeResult>(
                      calib::solveHandEyeFromPoints(setup, robotCsv.poses, obs, {}, target, progress).result);
                }
                return [this, result, poses, version] {
                  if (version != inputsVersion_) {
                    onFinished(nullptr, tr("the inputs changed during the run; press Calibrate again."));
                    return;
                  }
                  robotPoses_ = poses;
                  onFinished(result, QString());
                };
              });
}

void HandEyePage::cancel() { jobs_.cancel(); }

void HandEyePage::onFinished(std::shared_ptr<calib::HandEyeResult> result, QString error) {
  inputs_->setEnabled(true);
  runButton_->setEnabled(true);
  cancelButton_->setEnabled(false);
  progress_->setValue(result ? 1000 : 0);
  lastError_ = error;
  if (!result) {
    summaryLabel_->setText(tr("Not calibrated: %1").arg(error));
    emit finished(false);
    return;
  }
  result_ = std::move(result);
  showResult();
  emit finished(true);
}

void HandEyePage::showResult() {
  const calib::HandEyeResult& r = *result_;
  const bool eih = r.setup == calib::HandEyeSetup::kEyeInHand;
  const Eigen::Vector3d t = r.hand_eye.translation();
  const auto& st = r.hand_eye_std.std_translation_mm;
  const auto& sr = r.hand_eye_std.std_rotation_deg;
  QString text =
      tr("<b>%1</b> = translation (%2, %3, %4) mm, rotation %5 deg. Method %6. Residual RMS %7 deg, %8 mm over %9 "
         "poses, %10 outliers.<br>One sigma: translation (%11, %12, %13) mm, rotation (%14, %15, %16) deg.")
          .arg(QString::fromLatin1(calib::handEyeKey(r.setup)))
          .arg(fixedText(t.x(), 2), fixedText(t.y(), 2), fixedText(t.z(), 2))
          .arg(fixedText(calib::rotationAngleDeg(r.hand_eye.linear()), 3))
          .arg(QString::fromStdString(r.method))
          .arg(fixedText(r.rms_rotation_deg, 4), fixedText(r.rms_translation_mm, 3))
          .arg(r.residuals.size() - r.outliers)
          .arg(r.outliers)
          .arg(fixedText(st.x(), 3), fixedText(st.y(), 3), fixedText(st.z(), 3))
          .arg(fixedText(sr.x(), 4), fixedText(sr.y(), 4), fixedText(sr.z(), 4));
  if (r.reprojection_rms_px >= 0) text += tr("<br>Reprojection RMS %1 px.").arg(fixedText(r.reprojection_rms_px, 3));
  if (r.point_rms_mm >= 0) text += tr("<br>3-D point RMS %1 mm.").arg(fixedText(r.point_rms_mm, 3));
  summaryLabel_->setText(text);
  QStringList warnings;
  for (const auto& w : r.warnings) warnings << QString::fromStdString(w);
  warningsLabel_->setText(warnings.join(QStringLiteral("\n")));

  table_->setRowCount(static_cast<int>(r.residuals.size()));
  for (std::size_t i = 0; i < r.residuals.size(); ++i) {
    const auto& p = r.residuals[i];
    const QStringList cells = {QString::number(p.index >= 0 ? p.index + 1 : int(i) + 1), fixedText(p.rotation_deg, 4),
                               fixedText(p.translation_mm, 3), fixedText(p.normalized, 2),
                               p.outlier ? tr("yes") : tr("no")};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignCenter);
      if (p.outlier) item->setBackground(QColor(255, 190, 180));
      table_->setItem(static_cast<int>(i), c, item);
    }
  }
  chart_->setResiduals(r.residuals);

  // Frames: base, every flange pose, the camera and the target.
  std::vector<FramesView::Frame> frames;
  double reach = 0;
  for (const auto& A : robotPoses_) reach = std::max(reach, A.translation().norm());
  const double big = std::max(reach * 0.15, 50.0), small = big * 0.35;
  frames.push_back({calib::Pose::Identity(), big, true});
  for (std::size_t i = 0; i < robotPoses_.size(); ++i) {
    const calib::Pose& A = robotPoses_[i];
    frames.push_back({A, small, false});
    if (eih)
      frames.push_back({A * r.hand_eye, small * 0.8, false});  // the camera rides on the flange
    else
      frames.push_back({A * r.world, small * 0.8, false});  // the target rides on the flange
  }
  frames.push_back({eih ? r.world : r.hand_eye, big * 0.7, true});  // the fixed target or camera
  frames_->setFrames(frames);
  framesCaption_->setText(eih ? tr("base (large), flange poses and camera at each pose (small), target")
                              : tr("base (large), flange poses and target at each pose (small), camera"));
  showPendantValues();
  saveButton_->setEnabled(true);
  exportButton_->setEnabled(true);
}

// The tool (on the flange) and the frame (in the base) in the chosen vendor's
// convention, from poseToValues: the same numbers as the exported files.
void HandEyePage::showPendantValues() {
  pendantTable_->clearContents();
  const PendantConvention& pc = pendantConventions()[std::max(pendantBox_->currentIndex(), 0)];
  const QString length = pc.metres ? tr("m") : tr("mm");
  const QString angle = pc.convention == PoseConvention::Quaternion ? QString() : pc.metres ? tr("rad") : tr("deg");
  QStringList heads = {tr("Transform")};
  for (std::size_t k = 0; k < pc.names.size(); ++k) {
    const QString unit = k < 3 ? length : angle;
    heads << (unit.isEmpty() ? QString::fromLatin1(pc.names[k])
                             : QStringLiteral("%1 (%2)").arg(QString::fromLatin1(pc.names[k]), unit));
  }
  while (heads.size() < pendantTable_->columnCount()) heads << QString();
  pendantTable_->setHorizontalHeaderLabels(heads);
  for (int c = 1; c < pendantTable_->columnCount(); ++c)
    pendantTable_->setColumnHidden(c, c > static_cast<int>(pc.names.size()));
  if (!result_) {
    pendantTable_->setRowCount(0);
    pendantTable_->resizeColumnsToContents();
    pendantTable_->updateGeometry();
    return;
  }
  const calib::HandEyeResult& r = *result_;
  const bool eih = r.setup == calib::HandEyeSetup::kEyeInHand;
  struct Row {
    QString name;
    const calib::Pose& pose;
  };
  const Row rows[] = {
      {tr("Tool %1").arg(QString::fromLatin1(eih ? calib::handEyeKey(r.setup) : calib::worldKey(r.setup))),
       eih ? r.hand_eye : r.world},
      {tr("Frame %1").arg(QString::fromLatin1(eih ? calib::worldKey(r.setup) : calib::handEyeKey(r.setup))),
       eih ? r.world : r.hand_eye}};
  pendantTable_->setRowCount(2);
  for (int i = 0; i < 2; ++i) {
    pendantTable_->setItem(i, 0, new QTableWidgetItem(rows[i].name));
    const std::vector<double> v = poseToValues(rows[i].pose, pc.convention);
    for (std::size_t k = 0; k < v.size(); ++k) {
      const int decimals = k < 3 ? (pc.metres ? 6 : 3) : pc.rotationDecimals;
      auto* item = new QTableWidgetItem(fixedText(v[k], decimals));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      pendantTable_->setItem(i, static_cast<int>(k) + 1, item);
    }
  }
  pendantTable_->resizeColumnsToContents();
  pendantTable_->updateGeometry();
}

QImage HandEyePage::renderToImage() {
  QImage image = grab().toImage();
  QPainter painter(&image);
  painter.drawImage(frames_->mapTo(this, QPoint(0, 0)), frames_->image());
  return image;
}

void HandEyePage::saveJson(const QString& path) const {
  if (!result_) throwInput(path.toStdString(), "nothing to save: run the calibration first");
  writeFileAtomically(path.toStdString(), calib::handEyeResultToJson(*result_).dump(2) + "\n");
}

QStringList HandEyePage::exportFrames(const QString& prefix) const {
  if (!result_) throwInput(prefix.toStdString(), "nothing to export: run the calibration first");
  const std::string p = prefix.toStdString();
  const std::vector<std::pair<std::string, std::string>> files = {{p + ".yaml", calib::handEyeOpenCvYaml(*result_)},
                                                                  {p + "_abb.txt", calib::handEyeAbbText(*result_)},
                                                                  {p + "_kuka.txt", calib::handEyeKukaText(*result_)},
                                                                  {p + "_fanuc.txt", calib::handEyeFanucText(*result_)},
                                                                  {p + "_ur.txt", calib::handEyeUrText(*result_)}};
  QStringList written;
  for (const auto& [path, text] : files) {
    writeFileAtomically(path, text);
    written << QString::fromStdString(path);
  }
  return written;
}

void HandEyePage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateTexts(this);
  QWidget::changeEvent(event);
}

}  // namespace wb
